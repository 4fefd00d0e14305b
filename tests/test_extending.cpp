// docs/extending.md's "A problem form", followed: a form written from the recipe alone (an adapter
// over the problem's primitives that records each point through the Objective), checked against
// the problem and the built-in constrained form.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "sextic/config/scenario_reader.hpp"
#include "sextic/forms/constrained_form.hpp"
#include "sextic/optimizers/objective.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/thread_pool.hpp"

using namespace sextic;

namespace {

// The worst constraint form: the cost and the largest c_i (one aggregated constraint, feasible when
// <= 0), for solvers that take a single inequality.
class WorstConstraintForm {
 public:
  explicit WorstConstraintForm(Objective& objective)
      : objective_(objective), c_(objective.problem().constraint_count()) {}
  // Returns the cost; `worst` is max_i c_i.
  double evaluate(std::span<const double> x, double& worst) {
    std::vector<double> clamped;
    const auto admitted = objective_.admit(x, clamped);
    if (!admitted) {
      worst = std::numeric_limits<double>::infinity();
      return std::numeric_limits<double>::infinity();
    }
    x = *admitted;
    double fitness = 0.0;
    const double cost = objective_.problem().constraints(x, c_, {}, &fitness);
    objective_.record_evaluation(x, fitness);
    worst = *std::max_element(c_.begin(), c_.end());
    return cost;
  }

 private:
  Objective& objective_;
  std::vector<double> c_;
};

}  // namespace

TEST_CASE("a problem form written from docs/extending.md agrees with the problem and counts its evaluations") {
  const TrajectoryProblem problem(paper_scenario());
  ThreadPool pool(1);
  Objective mine(problem, Budget{}, pool), builtin(problem, Budget{}, pool);
  WorstConstraintForm form(mine);
  ConstrainedForm reference(builtin);
  std::vector<double> c(reference.constraint_count());

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t feasible = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> g(problem.dimension());
    for (std::size_t j = 0; j < g.size(); ++j)
      g[j] = problem.lower()[j] + unit(rng) * (problem.upper()[j] - problem.lower()[j]);
    if (trial == 0)
      g = {0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};  // the paper's G: feasible
    double worst = 0.0;
    const double cost = form.evaluate(g, worst);
    CHECK(cost == reference.evaluate(g, c));
    CHECK(worst == *std::max_element(c.begin(), c.end()));
    // The aggregated constraint says feasible exactly when the problem does.
    const Evaluation e = problem.evaluate(g);
    CHECK((worst <= 0.0) == e.feasible);
    feasible += e.feasible ? 1 : 0;
  }
  CHECK(feasible >= 1);
  // Every point counted once and the best one tracked, exactly as the built-in form does.
  CHECK(mine.evaluations() == 50);
  CHECK(mine.best_fitness() == builtin.best_fitness());
  CHECK(mine.best_fitness() < 0.0);

  // A point with a NaN is refused, not evaluated.
  double worst = 0.0;
  const std::vector<double> bad{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0};
  CHECK(form.evaluate(bad, worst) == std::numeric_limits<double>::infinity());
  CHECK(worst == std::numeric_limits<double>::infinity());
}
