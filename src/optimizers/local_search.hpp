#pragma once
// Pieces shared by the NLopt and Ipopt back ends: variables scaled to the unit box and start points.
// (The penalty form and its continuation are in sextic/forms/penalty_form.hpp.)

#include <functional>
#include <string>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/support/random.hpp"

namespace sextic::detail {

// Solvers see u in [0, 1]^n; G = lower + u (upper - lower). G is of order 1e-4, which would
// wreck every solver's default steps and tolerances.
class UnitBox {
 public:
  explicit UnitBox(const Objective& objective);
  std::size_t size() const noexcept { return lower_.size(); }
  void to_problem(const double* u, std::vector<double>& g) const;
  std::vector<double> to_unit(std::span<const double> g) const;
  double range(std::size_t j) const noexcept { return range_[j]; }

 private:
  std::vector<double> lower_, range_;
};

// Option specs for where a local solve starts: quintic (G = 0, clamped into the bounds), center,
// random (from the seed), or given (`start_point`, comma-separated G).
std::vector<OptionSpec> start_options();
std::vector<double> start_point(const Objective& objective, const Options& options, Random& random);

}  // namespace sextic::detail
