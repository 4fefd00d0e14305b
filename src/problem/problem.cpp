#include "sextic/problem/problem.hpp"

#include <stdexcept>
#include <vector>

namespace sextic {

double Problem::constraints(std::span<const double> x, std::span<double>, std::span<double>, double* fitness) const {
  if (constraint_count() > 0) throw std::logic_error("a problem with constraints must compute them");
  if (fitness) *fitness = this->fitness(x);
  return cost(x);
}

bool Problem::feasible(std::span<const double> x) const {
  const std::size_t m = constraint_count();
  if (m == 0) return true;
  std::vector<double> c(m);
  constraints(x, c, {}, nullptr);
  for (double v : c)
    if (!(v <= 0.0)) return false;
  return true;
}

const SmoothTerms& required_smooth_terms(const Problem& problem) {
  const SmoothTerms* terms = problem.smooth_side();
  if (!terms) throw std::logic_error("this problem has no smooth terms: no penalty or per-sample form");
  return *terms;
}

}  // namespace sextic
