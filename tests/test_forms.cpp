#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "sextic/forms/constrained_form.hpp"
#include "sextic/forms/penalty_form.hpp"
#include "sextic/forms/sample_constraints_form.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;

namespace {

// The forms are adapters over an Objective; these evaluate one point without a budget.
double penalty(const TrajectoryProblem& problem, const std::vector<double>& g, const PenaltySettings& settings,
               std::span<double> gradient) {
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  return PenaltyForm(objective, settings).value(g, gradient);
}
double sample_constraints(const TrajectoryProblem& problem, const std::vector<double>& g, std::span<double> values,
                          std::span<double> jacobian, std::span<double> cost_gradient) {
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  return SampleConstraintsForm(objective, SampleConstraintSettings{}).evaluate(g, values, jacobian, cost_gradient);
}

using sextic_test::kPaperG;
using sextic_test::kBetweenSamples;

// max over components |analytic - central difference| / |central difference| (vector norm).
// A step of 1e-5 of the bound range: larger steps straddle the kinks where a link's deepest point
// changes from one pair of box faces to another, and the difference quotient stops being the derivative.
double kStep = 1e-5;
double gradient_error(const TrajectoryProblem& problem, const std::vector<double>& g, const PenaltySettings& settings) {
  std::vector<double> analytic(g.size());
  (void)penalty(problem, g, settings, analytic);
  std::vector<double> fd(g.size());
  for (std::size_t j = 0; j < g.size(); ++j) {
    const double h = kStep * (problem.upper()[j] - problem.lower()[j]);
    auto plus = g, minus = g;
    plus[j] += h;
    minus[j] -= h;
    fd[j] = (penalty(problem, plus, settings, {}) - penalty(problem, minus, settings, {})) / (2 * h);
  }
  double diff = 0.0, norm = 0.0;
  for (std::size_t j = 0; j < g.size(); ++j) {
    diff += (analytic[j] - fd[j]) * (analytic[j] - fd[j]);
    norm += fd[j] * fd[j];
  }
  return std::sqrt(diff / norm);
}

}  // namespace

TEST_CASE("smoothed penalty: analytic gradient matches central differences") {
  const TrajectoryProblem problem(paper_scenario());
  PenaltySettings settings;
  settings.weight = 3.0;
  SECTION("paper's G, clearance terms active (margin 100 mm, it is 86 mm away)") {
    settings.margin = 100.0;
    CHECK(gradient_error(problem, kPaperG, settings) < 1e-5);
  }
  SECTION("near contact: inside the box by a few mm") {
    settings.margin = 1.0;
    CHECK(gradient_error(problem, kBetweenSamples, settings) < 1e-5);
  }
  SECTION("limits violated: the envelope gradients of the exact maxima") {
    const std::vector<double> fast{0.0, 11e-5, 0.0, -9e-5, 0.0, 0.0};
    CHECK(gradient_error(problem, fast, settings) < 1e-5);
  }
  SECTION("random G") {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-4e-5, 4e-5);
    settings.margin = 30.0;
    for (int trial = 0; trial < 15; ++trial) {
      std::vector<double> g(6);
      for (double& v : g) v = u(rng);
      INFO("trial " << trial);
      CHECK(gradient_error(problem, g, settings) < 1e-5);
    }
  }
}

TEST_CASE("smoothed penalty reduces to the exact cost when nothing is violated") {
  const TrajectoryProblem problem(paper_scenario());
  PenaltySettings settings;
  settings.smoothing = {1e-9, 1e-9};
  const Evaluation e = problem.evaluate(kPaperG);
  CHECK(penalty(problem, kPaperG, settings, {}) == Approx(e.cost).epsilon(1e-7));
  // Inside the box: the clearance term adds (margin - d)^2 per sample and link.
  const Evaluation inside = problem.evaluate(kBetweenSamples);
  CHECK(penalty(problem, kBetweenSamples, settings, {}) > inside.cost + 8.0 * 8.0);
}

TEST_CASE("constrained form: exact objective, clearance and limit constraints") {
  const TrajectoryProblem problem(paper_scenario());
  std::vector<double> c(problem.constraint_count());
  REQUIRE(c.size() == 13);
  double fitness = 0.0;
  const double cost = problem.constraints(kPaperG, c, {}, &fitness);
  const Evaluation e = problem.evaluate(kPaperG);
  CHECK(cost == Approx(e.cost));
  CHECK(fitness == Approx(e.fitness));
  CHECK(c[0] == Approx(-e.min_clearance));
  CHECK(c[2] == Approx(e.max_velocity_per_joint[1] / 0.5 - 1.0));
  CHECK(c[8] == Approx(e.max_acceleration_per_joint[1] / 0.4 - 1.0));
  for (double v : c) CHECK(v < 0.0);
  (void)problem.constraints(std::vector<double>(6, 0.0), c, {}, &fitness);
  CHECK_FALSE(problem.feasible(std::vector<double>(6, 0.0)));
  CHECK(problem.feasible(kPaperG));
  CHECK(c[0] > 0.0);  // the quintic collides
  CHECK(fitness == 0.0);
}

TEST_CASE("per-sample constraints and their Jacobian match central differences") {
  const TrajectoryProblem problem(paper_scenario());
  const std::size_t m = problem.separation_count() + problem.limit_count(), n = 6;
  REQUIRE(m == 101 * 5 * 1 + 12);
  std::vector<double> values(m), jacobian(m * n), grad(n);
  (void)sample_constraints(problem, kPaperG, values, jacobian, grad);
  std::vector<double> plus(m), minus(m), fd(m * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double h = kStep * 24e-5;
    auto gp = kPaperG, gm = kPaperG;
    gp[j] += h;
    gm[j] -= h;
    const double cp = sample_constraints(problem, gp, plus, {}, {});
    const double cm = sample_constraints(problem, gm, minus, {}, {});
    CHECK(grad[j] == Approx((cp - cm) / (2 * h)).epsilon(1e-5));
    for (std::size_t i = 0; i < m; ++i) fd[i * n + j] = (plus[i] - minus[i]) / (2 * h);
  }
  // Each constraint's gradient (a row) against its difference quotients, relative to the row's norm.
  double worst = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    double diff = 0.0, norm = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      diff += std::pow(jacobian[i * n + j] - fd[i * n + j], 2);
      norm += std::pow(fd[i * n + j], 2);
    }
    if (norm > 0.0) worst = std::max(worst, std::sqrt(diff / norm));
  }
  CHECK(worst < 1e-5);
  CHECK(*std::min_element(values.begin(), values.begin() + 505) == Approx(86.05 - 1.0).margin(0.05));
}

namespace {
// A problem that is not a trajectory: minimize x0^2 + x1^2 subject to 1 - x0 - x1 <= 0 (minimum 0.5
// at x0 = x1 = 0.5), with its Jacobian; no smooth terms.
class Disc final : public Problem {
 public:
  std::size_t dimension() const noexcept override { return 2; }
  std::span<const double> lower() const noexcept override { return lo_; }
  std::span<const double> upper() const noexcept override { return hi_; }
  double cost(std::span<const double> x) const override { return x[0] * x[0] + x[1] * x[1]; }
  double fitness(std::span<const double> x) const override { return feasible(x) ? cost(x) : 10.0; }
  std::size_t constraint_count() const noexcept override { return 1; }
  bool has_constraint_jacobian() const noexcept override { return true; }
  double constraints(std::span<const double> x, std::span<double> c, std::span<double> jacobian,
                     double* fitness_out) const override {
    c[0] = 1.0 - x[0] - x[1];
    if (!jacobian.empty()) jacobian[0] = jacobian[1] = -1.0;
    if (fitness_out) *fitness_out = c[0] <= 0.0 ? cost(x) : 10.0;
    return cost(x);
  }

 private:
  std::vector<double> lo_{-2, -2}, hi_{2, 2};
};
}  // namespace

TEST_CASE("the forms are adapters over any Problem: the constrained form on a non-trajectory problem") {
  const Disc disc;
  ThreadPool pool(1);
  Objective objective(disc, Budget{}, pool);
  ConstrainedForm form(objective);
  REQUIRE(form.constraint_count() == 1);
  std::vector<double> c(1);
  CHECK(form.evaluate(std::vector<double>{0.5, 0.5}, c) == 0.5);
  CHECK(c[0] == 0.0);
  CHECK(form.evaluate(std::vector<double>{0.0, 0.0}, c) == 0.0);
  CHECK(c[0] == 1.0);
  // Counted by the Objective and recorded by the fitness the problem gives: the feasible point is best.
  CHECK(objective.evaluations() == 2);
  CHECK(objective.best_fitness() == 0.5);
  CHECK(objective.best_point() == std::vector<double>{0.5, 0.5});
  // Feasibility is the problem's (c <= 0 by default), not the sign of a fitness.
  CHECK(disc.feasible(std::vector<double>{1.0, 1.0}));
  CHECK_FALSE(disc.feasible(std::vector<double>{0.0, 0.0}));
  CHECK(objective.feasible(std::vector<double>{1.0, 1.0}));
  CHECK(objective.evaluations() == 3);
  // No smooth terms: the gradient forms say so instead of guessing.
  CHECK_FALSE(PenaltyForm::available(disc));
  CHECK_THROWS_AS(PenaltyForm(objective, PenaltySettings{}), std::logic_error);
  CHECK_THROWS_AS(SampleConstraintsForm(objective, SampleConstraintSettings{}), std::logic_error);
  // The trajectory problem has them, with its own smoothing widths by default.
  const TrajectoryProblem paper(paper_scenario());
  CHECK(PenaltyForm::available(paper));
  CHECK(paper.default_smoothing() == std::vector<double>{1e-4, 1e-2});
  CHECK(paper.smoothing_names().size() == 2);
}

TEST_CASE("the Objective owns the bounds: a point outside is evaluated, recorded and reported clamped, and counted") {
  // Issue 28: a Python solver's point outside objective.bounds was evaluated as it was and came out
  // as the run's (feasible) result, beating solvers that kept to the bounds.
  Scenario scenario = paper_scenario();
  scenario.infeasible = InfeasibleScore::graded;  // so that the clamped and the outside points score apart
  const TrajectoryProblem problem(scenario);
  ThreadPool pool(2);
  Objective objective(problem, Budget{}, pool);
  const auto lo = problem.lower(), hi = problem.upper();
  std::vector<double> outside(kPaperG.begin(), kPaperG.end()), clamped = outside;
  outside[1] = hi[1] * 3.0;  // 3.6e-4 where the bound is 1.2e-4
  outside[4] = lo[4] - 1e-6;
  clamped[1] = hi[1];
  clamped[4] = lo[4];
  const double expected = problem.fitness(clamped);
  REQUIRE(expected != problem.fitness(outside));

  CHECK(objective(outside) == expected);
  CHECK(objective.clipped_evaluations() == 1);
  CHECK(objective.best_point() == clamped);
  CHECK(objective.best_fitness() == expected);
  CHECK(objective.feasible(outside) == problem.feasible(clamped));
  CHECK(objective.clipped_evaluations() == 2);

  // In a batch, row by row; rows within the bounds keep their own bits, including a point on a
  // bound to rounding (within 1e-9 of the range), which is not clipped.
  std::vector<double> on_bound(kPaperG.begin(), kPaperG.end());
  on_bound[0] = std::nextafter(hi[0], 1.0);
  std::vector<double> fitness(3);
  objective.evaluate_batch({on_bound, outside, std::vector<double>(kPaperG.begin(), kPaperG.end())}, fitness);
  CHECK(fitness[0] == problem.fitness(on_bound));
  CHECK(fitness[1] == expected);
  CHECK(fitness[2] == problem.fitness(std::vector<double>(kPaperG.begin(), kPaperG.end())));
  CHECK(objective.clipped_evaluations() == 3);
  CHECK(objective.evaluations() == 5);

  // The forms too: their value and gradient are those of the clamped point.
  PenaltySettings settings;
  std::vector<double> gradient(6), reference_gradient(6);
  CHECK(PenaltyForm(objective, settings).value(outside, gradient) ==
        penalty(problem, clamped, settings, reference_gradient));
  CHECK(gradient == reference_gradient);
  std::vector<double> c(problem.constraint_count()), reference_c(c.size());
  ThreadPool one(1);
  Objective reference(problem, Budget{}, one);
  CHECK(ConstrainedForm(objective).evaluate(outside, c) == ConstrainedForm(reference).evaluate(clamped, reference_c));
  CHECK(c == reference_c);
  CHECK(objective.clipped_evaluations() == 5);
  CHECK(reference.clipped_evaluations() == 0);
}
