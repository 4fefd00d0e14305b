#include "sextic/forms/constrained_form.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace sextic {

double ConstrainedForm::evaluate(std::span<const double> x, std::span<double> c) {
  if (objective_.refuse_non_finite(x)) {
    std::fill(c.begin(), c.end(), std::numeric_limits<double>::infinity());
    return std::numeric_limits<double>::infinity();
  }
  std::vector<double> clamped;
  x = objective_.clip_to_bounds(x, clamped);
  double fitness = 0.0;
  const double cost = objective_.problem().constraints(x, c, {}, &fitness);
  objective_.record_evaluation(x, fitness);
  return cost;
}

}  // namespace sextic
