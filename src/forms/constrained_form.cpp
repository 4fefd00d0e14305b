#include "sextic/forms/constrained_form.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace sextic {

double ConstrainedForm::evaluate(std::span<const double> x, std::span<double> c) {
  std::vector<double> clamped;
  const auto admitted = objective_.admit(x, clamped);
  if (!admitted) {
    std::fill(c.begin(), c.end(), std::numeric_limits<double>::infinity());
    return std::numeric_limits<double>::infinity();
  }
  x = *admitted;
  double fitness = 0.0;
  const double cost = objective_.problem().constraints(x, c, {}, &fitness);
  objective_.record_evaluation(x, fitness);
  return cost;
}

}  // namespace sextic
