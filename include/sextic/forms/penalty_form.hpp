#pragma once
// The smoothed penalty form, for gradient-based solvers on a problem with smooth terms
// (sextic/problem/smooth_terms.hpp):
//   P(x) = smoothed cost + weight * [ sum_i relu(margin - d_i)^2 + sum_i (limit_scale relu(q_i/L_i - 1))^2 ]
// with its exact gradient, and the continuation that raises the weight until the problem judges the
// solution feasible. Each value counts as one evaluation of the Objective, recorded by the point's
// exact fitness, so the best point and the history mean the same for every solver.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/problem/smooth_terms.hpp"
#include "sextic/support/options.hpp"

namespace sextic {

struct PenaltySettings {
  double weight = 1.0;            // multiplies every penalty term
  double margin = 1.0;            // separations below this are penalized (the problem's length unit)
  double limit_scale = 100.0;     // a limit exceeded by 1 % costs as much as a separation 1 unit short
  std::vector<double> smoothing;  // the problem's smoothing widths (SmoothTerms::smoothing_names());
                                  // empty: the problem's defaults
};

struct ContinuationSettings {
  double growth = 10.0;  // factor by which the weight grows per round
  std::int64_t max_rounds = 8;
};

// The options of the penalty form and its continuation (penalty, penalty_growth, max_rounds, margin,
// smooth_angle, smooth_length), shared by the back ends that use it.
std::vector<OptionSpec> penalty_options();
PenaltySettings penalty_settings(const Options& options);
ContinuationSettings continuation_settings(const Options& options);

class PenaltyForm {
 public:
  // Throws std::logic_error when the objective's problem has no smooth terms.
  PenaltyForm(Objective& objective, PenaltySettings settings);
  static bool available(const Problem& problem) noexcept;

  // The penalty at x, and its gradient unless `gradient` is empty.
  double value(std::span<const double> x, std::span<double> gradient);

 private:
  Objective& objective_;
  const SmoothTerms& terms_;
  PenaltySettings settings_;
};

// Minimizes the penalty form by `solve`, raising the weight by `growth` until the problem judges the
// solution feasible, max_rounds have run, or the budget is spent. `solve(settings, x)` starts at x
// and leaves its solution there; it returns its own stop reason.
StopReason penalty_continuation(Objective& objective, const ContinuationSettings& continuation,
                                PenaltySettings settings, std::vector<double>& x,
                                const std::function<StopReason(const PenaltySettings&, std::vector<double>&)>& solve);

}  // namespace sextic
