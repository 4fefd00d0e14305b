#include "sextic/forms/penalty_form.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace sextic {
namespace {

double relu(double x) { return x > 0.0 ? x : 0.0; }

class PenaltySink final : public SmoothTermsSink {
 public:
  PenaltySink(const PenaltySettings& settings, std::span<double> gradient) : s_(settings), gradient_(gradient) {}
  void separation(std::size_t, double d, const double* dd) override {
    const double v = relu(s_.margin - d);
    if (v <= 0.0) return;
    sum += v * v;
    if (dd)
      for (std::size_t j = 0; j < gradient_.size(); ++j) gradient_[j] -= s_.weight * 2.0 * v * dd[j];
  }
  void limits(std::span<const LimitTerm> block) override {
    double block_sum = 0.0;
    for (const LimitTerm& t : block) {
      const double over = s_.limit_scale * relu(t.value / t.limit - 1.0);
      block_sum += over * over;
      if (over > 0.0)
        for (std::size_t i = 0; i < t.variables.size(); ++i)
          gradient_[t.variables[i]] += s_.weight * 2.0 * over * s_.limit_scale / t.limit * t.derivatives[i];
    }
    sum += block_sum;
  }
  double sum = 0.0;

 private:
  const PenaltySettings& s_;
  std::span<double> gradient_;
};

}  // namespace

std::vector<OptionSpec> penalty_options() {
  return {
      {"penalty", OptionType::real, 1.0, "initial weight of the penalty terms", {}, 1e-12, 1e12},
      {"penalty_growth", OptionType::real, 10.0, "factor by which the weight grows per round", {}, 1.0, 1e6},
      {"max_rounds", OptionType::integer, std::int64_t{8}, "penalty rounds at most", {}, 1, 1000},
      {"margin", OptionType::real, 1.0, "mm: clearance below this is penalized", {}, 0, 1e6},
      {"smooth_angle", OptionType::real, 1e-4, "rad: smoothing of |dq| in f_theta", {}, 1e-12, 1},
      {"smooth_length", OptionType::real, 1e-2, "mm: smoothing of |dp| in f_c", {}, 1e-12, 100},
  };
}

PenaltySettings penalty_settings(const Options& options) {
  PenaltySettings s;
  s.weight = options.real("penalty");
  s.margin = options.real("margin");
  s.smoothing = {options.real("smooth_angle"), options.real("smooth_length")};
  return s;
}

ContinuationSettings continuation_settings(const Options& options) {
  return {options.real("penalty_growth"), options.integer("max_rounds")};
}

PenaltyForm::PenaltyForm(Objective& objective, PenaltySettings settings)
    : objective_(objective), terms_(required_smooth_terms(objective.problem())), settings_(std::move(settings)) {
  if (settings_.smoothing.empty()) settings_.smoothing = terms_.default_smoothing();
  if (settings_.smoothing.size() != terms_.smoothing_names().size())
    throw std::invalid_argument("the penalty form needs one smoothing width per smoothed part of the cost");
}

bool PenaltyForm::available(const Problem& problem) noexcept { return problem.smooth_side() != nullptr; }

double PenaltyForm::value(std::span<const double> x, std::span<double> gradient) {
  std::vector<double> clamped;
  const auto admitted = objective_.admit(x, clamped);
  if (!admitted) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    return std::numeric_limits<double>::infinity();
  }
  x = *admitted;
  const bool want = !gradient.empty();
  if (want) std::fill(gradient.begin(), gradient.end(), 0.0);
  PenaltySink sink(settings_, gradient);
  SmoothTermsRequest request;
  request.smoothing = settings_.smoothing;
  request.cost_gradient = gradient;  // the cost's gradient and the penalty's share one array
  request.term_gradients = want;
  request.skip_separations_above = settings_.margin;  // relu(margin - d) is 0 beyond it
  const double cost = terms_.smooth_terms(x, request, sink);
  const double value = cost + settings_.weight * sink.sum;
  objective_.record_evaluation(x, objective_.problem().fitness(x));
  return value;
}

StopReason penalty_continuation(Objective& objective, const ContinuationSettings& continuation,
                                PenaltySettings settings, std::vector<double>& x,
                                const std::function<StopReason(const PenaltySettings&, std::vector<double>&)>& solve) {
  StopReason status;
  for (std::int64_t round = 1; round <= continuation.max_rounds; ++round) {
    status = solve(settings, x);
    if (objective.done()) return status;
    // Judged by the problem, whatever was optimized.
    if (objective.feasible(x))
      return {status.cause, "feasible after " + std::to_string(round) + " round(s): " + status.name()};
    if (objective.done()) return status;
    settings.weight *= continuation.growth;
  }
  return {StopCause::iteration_limit,
          "infeasible after " + std::to_string(continuation.max_rounds) + " round(s): " + status.name()};
}

}  // namespace sextic
