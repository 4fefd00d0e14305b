// The richer trajectory families (polynomial, bspline), the free duration and the jerk limits:
// end conditions, k = 1 against the paper's sextic, exact maxima against dense sampling, gradients
// against central differences, and the config section.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sextic/forms/penalty_form.hpp"
#include "sextic/forms/sample_constraints_form.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_arm_yaml.hpp"

using namespace sextic;

namespace {

const std::vector<double> kStart{0.0, -0.4, 0.3, 1.0, -0.2, 0.5};
const std::vector<double> kGoal{1.2, 0.4, -0.5, 0.2, 0.9, -0.6};
const std::string kSexticBounds = "bounds: {lower: -12e-5, upper: 12e-5}\n";

PiecewiseParameterization family(FamilyKind kind, std::size_t k, double tmin, double tmax) {
  return PiecewiseParameterization({kind, k}, kStart, kGoal, tmin, tmax, 101);
}

std::vector<double> random_point(const Parameterization& p, std::mt19937_64& rng, double amplitude, double t) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<double> x(p.dimension());
  for (double& v : x) v = u(rng);
  if (p.free_duration()) x.back() = t;
  return x;
}

// A scenario of the paper's arm and box with the given trajectory section and extra lines.
Scenario scenario_with(const std::string& trajectory, const std::string& duration = "10",
                       const std::string& extra_limits = "", const std::string& fitness = "") {
  const std::string yaml = std::string(sextic_test::kPaperArmYaml) + R"(motion:
  start: [0, 0, 0, 0, 0, 0]
  goal: [2*pi/5, pi/5, -pi/5, pi/5, 0, pi/10]
  duration: )" + duration + R"(
limits:
  velocity: 0.5
  acceleration: 0.4
)" + extra_limits + fitness +
                           R"(
obstacles:
  - {type: box, center: [-150, 300, 400], size: [100, 200, 400]}
)" + trajectory;
  return parse_scenario(yaml, "family.yaml");
}

// Full precision, so that a limit written into a config is the number meant.
std::string num(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

TEST_CASE("every family meets the end conditions for any coefficients") {
  std::mt19937_64 rng(3);
  for (auto kind : {FamilyKind::polynomial, FamilyKind::bspline})
    for (std::size_t k : {1u, 2u, 4u, 8u}) {
      const auto p = family(kind, k, 4.0, 12.0);
      for (int trial = 0; trial < 20; ++trial) {
        const auto x = random_point(p, rng, 1.0, 4.0 + trial * 0.4);
        const Trajectory t = p.trajectory(x);
        const double T = x.back();
        REQUIRE(t.duration() == T);
        for (std::size_t j = 0; j < 6; ++j) {
          INFO("kind " << int(kind) << " k " << k << " joint " << j);
          CHECK(t.position(j, 0.0) == Approx(kStart[j]).margin(1e-12));
          CHECK(t.position(j, T) == Approx(kGoal[j]).margin(1e-12));
          for (double end : {0.0, T}) {
            CHECK(t.velocity(j, end) == Approx(0.0).margin(1e-11));
            CHECK(t.acceleration(j, end) == Approx(0.0).margin(1e-10));
          }
          // The samples are the motion's values (the same pieces, evaluated once).
          JointBatch q;
          p.sample_block(x, 40, 8, q);
          for (std::size_t s = 0; s < 8; ++s)
            CHECK(q.q[j][s] == Approx(t.position(j, p.sample_time(40 + s, x))).margin(1e-12));
        }
      }
    }
}

TEST_CASE("polynomial with one coefficient is the paper's sextic: c = G T^6 / 64") {
  const double T = 10.0;
  std::vector<double> times(101);
  for (std::size_t k = 0; k < 101; ++k) times[k] = k == 100 ? T : T * static_cast<double>(k) / 100.0;
  const SexticParameterization sextic(kStart, kGoal, T, times);
  const auto poly = family(FamilyKind::polynomial, 1, T, T);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-8e-5, 8e-5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> g(6), c(6);
    for (std::size_t j = 0; j < 6; ++j) c[j] = (g[j] = u(rng)) * std::pow(T, 6) / 64.0;
    JointBatch a, b;
    sextic.sample_block(g, 0, 32, a);
    poly.sample_block(c, 0, 32, b);
    for (std::size_t j = 0; j < 6; ++j) {
      for (std::size_t s = 0; s < 32; ++s) CHECK(b.q[j][s] == Approx(a.q[j][s]).margin(1e-12));
      CHECK(poly.max_velocity(c, j).value == Approx(sextic.max_velocity(g, j).value).epsilon(1e-10));
      CHECK(poly.max_acceleration(c, j).value == Approx(sextic.max_acceleration(g, j).value).epsilon(1e-10));
      CHECK(poly.max_jerk(c, j).value == Approx(sextic.max_jerk(g, j).value).epsilon(1e-10));
    }
  }
}

TEST_CASE("exact maxima of velocity, acceleration and jerk bound a dense sampling and are attained") {
  std::mt19937_64 rng(9);
  const SexticParameterization sextic(kStart, kGoal, 10.0, std::vector<double>{0.0, 10.0});
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<const Parameterization*> families;
    const auto poly8 = family(FamilyKind::polynomial, 8, 5.0, 15.0);
    const auto poly3 = family(FamilyKind::polynomial, 3, 10.0, 10.0);
    const auto spline = family(FamilyKind::bspline, 6, 5.0, 15.0);
    for (const Parameterization* p :
         {static_cast<const Parameterization*>(&poly8), static_cast<const Parameterization*>(&poly3),
          static_cast<const Parameterization*>(&spline), static_cast<const Parameterization*>(&sextic)}) {
      const bool is_sextic = p == &sextic;
      std::vector<double> x = is_sextic ? std::vector<double>(6) : random_point(*p, rng, 0.8, 5.0 + trial);
      if (is_sextic)
        for (double& g : x) g = std::uniform_real_distribution<double>(-1e-4, 1e-4)(rng);
      const Trajectory t = p->trajectory(x);
      const double T = t.duration();
      constexpr int N = 100000;
      for (std::size_t j = 0; j < 6; ++j) {
        double v = 0.0, a = 0.0, jk = 0.0;
        for (int s = 0; s <= N; ++s) {
          const double time = T * s / N;
          v = std::max(v, std::abs(t.velocity(j, time)));
          a = std::max(a, std::abs(t.acceleration(j, time)));
          jk = std::max(jk, std::abs(t.jerk(j, time)));
        }
        const auto mv = p->max_velocity(x, j), ma = p->max_acceleration(x, j), mj = p->max_jerk(x, j);
        INFO("trial " << trial << " joint " << j << " sextic " << is_sextic);
        // The sampled maximum is below the exact one and within the sampling error (h^2 curvature).
        CHECK(mv.value >= v * (1 - 1e-12));
        CHECK(mv.value <= v * (1 + 1e-6) + 1e-12);
        CHECK(ma.value >= a * (1 - 1e-12));
        CHECK(ma.value <= a * (1 + 1e-6) + 1e-12);
        // The jerk of a B-spline has kinks at the knots, where the maximum may sit: still sampled there.
        CHECK(mj.value >= jk * (1 - 1e-12));
        CHECK(mj.value <= jk * (1 + 1e-5) + 1e-12);
        // The one-chain path limit_maxima uses gives the same maxima.
        const JointMaxima all = p->joint_maxima(x, j);
        CHECK(all.velocity.value == Approx(mv.value).epsilon(1e-12));
        CHECK(all.acceleration.value == Approx(ma.value).epsilon(1e-12));
        CHECK(all.jerk.value == Approx(mj.value).epsilon(1e-12));
        // ... and attained where reported.
        CHECK(std::abs(t.velocity(j, mv.at)) == Approx(mv.value).epsilon(1e-12));
        CHECK(std::abs(t.jerk(j, mj.at)) == Approx(mj.value).epsilon(1e-9));
      }
    }
  }
}

namespace {

// Penalty value and gradient through the form adapter, and the max relative error against central
// differences with steps relative to each variable's bound range.
double penalty(const TrajectoryProblem& problem, const std::vector<double>& x, std::span<double> gradient) {
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  PenaltySettings settings;
  settings.weight = 3.0;
  settings.margin = 40.0;
  return PenaltyForm(objective, settings).value(x, gradient);
}

double gradient_error(const TrajectoryProblem& problem, const std::vector<double>& x) {
  std::vector<double> analytic(x.size());
  (void)penalty(problem, x, analytic);
  double diff = 0.0, norm = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double h = 1e-6 * (problem.upper()[j] - problem.lower()[j]);
    auto plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    const double fd = (penalty(problem, plus, {}) - penalty(problem, minus, {})) / (2 * h);
    diff += (analytic[j] - fd) * (analytic[j] - fd);
    norm += fd * fd;
  }
  return std::sqrt(diff / norm);
}

}  // namespace

TEST_CASE("penalty gradients in the new variables, T included, match central differences") {
  std::mt19937_64 rng(21);
  const std::string jerk = "  jerk: 0.5\n";
  const std::string n3 = "fitness: {n1: 1, n2: 0.005, n3: 0.2}\n";
  for (const std::string trajectory :
       {"trajectory: {type: polynomial, free_coefficients: 3}\n", "trajectory: {type: bspline, control_points: 4}\n"}) {
    const TrajectoryProblem problem(scenario_with(trajectory, "{min: 6, max: 14}", jerk, n3));
    REQUIRE(problem.dimension() == 6 * (trajectory.find("bspline") != std::string::npos ? 4 : 3) + 1);
    REQUIRE(problem.limit_count() == 18);
    for (int trial = 0; trial < 6; ++trial) {
      // Limits violated on some trials (short T) and met on others (long T).
      const auto x = random_point(problem.parameterization(), rng, 0.4, 6.5 + trial * 1.3);
      INFO(trajectory << " trial " << trial);
      CHECK(gradient_error(problem, x) < 1e-5);
    }
  }
}

TEST_CASE("per-sample constraint Jacobian with a free duration and jerk limits matches central differences") {
  const TrajectoryProblem problem(scenario_with("trajectory: {type: polynomial, free_coefficients: 2}\n",
                                                "{min: 5, max: 15}", "  jerk: [0.3, 0.3, 0.3, 0.3, 0.3, 0.3]\n"));
  const std::size_t n = problem.dimension(), m = problem.separation_count() + problem.limit_count();
  std::mt19937_64 rng(2);
  const auto x = random_point(problem.parameterization(), rng, 0.3, 7.0);
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  SampleConstraintsForm form(objective, SampleConstraintSettings{});
  std::vector<double> values(m), jacobian(m * n), grad(n), plus(m), minus(m);
  (void)form.evaluate(x, values, jacobian, grad);
  double worst = 0.0;
  std::vector<double> fd(m * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * (problem.upper()[j] - problem.lower()[j]);
    auto xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double cp = form.evaluate(xp, plus, {}, {}), cm = form.evaluate(xm, minus, {}, {});
    CHECK(grad[j] == Approx((cp - cm) / (2 * h)).epsilon(1e-5).margin(1e-9));
    for (std::size_t i = 0; i < m; ++i) fd[i * n + j] = (plus[i] - minus[i]) / (2 * h);
  }
  for (std::size_t i = 0; i < m; ++i) {
    double diff = 0.0, norm = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      diff += std::pow(jacobian[i * n + j] - fd[i * n + j], 2);
      norm += std::pow(fd[i * n + j], 2);
    }
    if (norm > 0.0) worst = std::max(worst, std::sqrt(diff / norm));
  }
  CHECK(worst < 1e-5);
}

TEST_CASE("free duration: positions do not move with T, derivatives scale as 1/T^order") {
  const TrajectoryProblem problem(scenario_with("trajectory: {type: polynomial, free_coefficients: 2}\n",
                                                "{min: 5, max: 20}", "", "fitness: {n3: 0.01}\n"));
  std::vector<double> x(13, 0.0);
  x[2] = 0.3;
  x[12] = 8.0;
  const Evaluation a = problem.evaluate(x);
  x[12] = 16.0;
  const Evaluation b = problem.evaluate(x);
  CHECK(b.f_theta == a.f_theta);
  CHECK(b.f_c == a.f_c);
  CHECK(b.duration == 16.0);
  CHECK(b.max_velocity == Approx(a.max_velocity / 2).epsilon(1e-12));
  CHECK(b.max_acceleration == Approx(a.max_acceleration / 4).epsilon(1e-12));
  CHECK(b.max_jerk == Approx(a.max_jerk / 8).epsilon(1e-12));
  CHECK(b.cost == Approx(a.cost + 0.01 * 8.0).epsilon(1e-14));
  CHECK(problem.cost(x) == Approx(b.cost).epsilon(1e-14));
  // The quintic at 8 s is within 0.5 rad/s (15/8 |D|/T = 0.294) but not at 5 s... (checked by the limits)
  x[2] = 0.0;
  x[12] = 5.0;
  CHECK(problem.evaluate(x).max_velocity == Approx(15.0 / 8.0 * (2 * M_PI / 5) / 5.0).epsilon(1e-12));
}

TEST_CASE("jerk limits: part of feasibility, the constraints and the fitness") {
  // The quintic's peak jerk is 60 |D| / T^3 (at both ends); joint 1 has D = 2 pi / 5.
  const double peak = 60.0 * (2 * M_PI / 5) / 1000.0;
  const std::vector<double> quintic(6, 0.0);
  const TrajectoryProblem loose(scenario_with(kSexticBounds, "10", "  jerk: " + num(peak * 1.01) + "\n"));
  const TrajectoryProblem tight(scenario_with(kSexticBounds, "10", "  jerk: " + num(peak * 0.99) + "\n"));
  const Evaluation e = loose.evaluate(quintic);
  CHECK(e.max_jerk == Approx(peak).epsilon(1e-12));
  CHECK(e.within_jerk_limit);
  CHECK_FALSE(tight.evaluate(quintic).within_jerk_limit);
  std::vector<double> c(tight.constraint_count());
  REQUIRE(c.size() == 19);
  (void)tight.constraints(quintic, c, {}, nullptr);
  CHECK(c[13] == Approx(1.0 / 0.99 - 1.0).epsilon(1e-9));
  // The paper's G avoids the box: feasible with loose jerk limits, not with a jerk limit below its peak.
  const std::vector<double> paper{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
  const Evaluation p = loose.evaluate(paper);
  REQUIRE(p.max_jerk > 0.0);
  const TrajectoryProblem below(scenario_with(kSexticBounds, "10", "  jerk: " + num(p.max_jerk * 0.999) + "\n"));
  const TrajectoryProblem above(scenario_with(kSexticBounds, "10", "  jerk: " + num(p.max_jerk * 1.001) + "\n"));
  CHECK(above.fitness(paper) < 0.0);
  CHECK(below.fitness(paper) == 0.0);
  CHECK_FALSE(below.evaluate(paper).feasible);
}

TEST_CASE("the trajectory section: defaults, bounds and errors") {
  const Scenario s = scenario_with("trajectory: {type: polynomial, free_coefficients: 4}\n", "{min: 4, max: 12}");
  REQUIRE(s.lower.size() == 25);
  CHECK(s.upper[0] == Approx(0.5 * 12 / 3.434));
  CHECK(s.lower[24] == 4.0);
  CHECK(s.upper[24] == 12.0);
  const Scenario b =
      scenario_with("trajectory:\n  type: bspline\n  control_points: 2\n  bounds: {lower: [-1, -2], upper: 1}\n");
  REQUIRE(b.lower.size() == 12);
  CHECK(b.lower[1] == -2.0);
  CHECK(b.lower[3] == -2.0);
  CHECK(b.upper[3] == 1.0);
  auto error_of = [](auto make) {
    try {
      make();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of([] { scenario_with("trajectory: {type: spline}\n"); }),
             Catch::Contains("trajectory.type: 'spline' is not one of: sextic, polynomial, bspline"));
  CHECK_THAT(error_of([] { scenario_with("trajectory: {type: polynomial, free_coefficients: 0}\n"); }),
             Catch::Contains("trajectory.free_coefficients: expected 1 to 11, got 0"));
  CHECK_THAT(error_of([] { scenario_with("trajectory: {type: polynomial, control_points: 3}\n"); }),
             Catch::Contains("trajectory.control_points: does not apply to trajectory type polynomial"));
  CHECK_THAT(error_of([] { scenario_with("bounds: {lower: -1, upper: 1}\n", "{min: 4, max: 12}"); }),
             Catch::Contains("motion.duration: a free duration needs trajectory type polynomial or bspline"));
  CHECK_THAT(error_of([] { scenario_with("", "{min: 4, max: 4}"); }),
             Catch::Contains("motion.duration: max must be above min"));
  CHECK_THAT(error_of([] {
               scenario_with("bounds: {lower: -1, upper: 1}\ntrajectory: {type: bspline, control_points: 3}\n");
             }),
             Catch::Contains("bounds: bounds of G apply to the sextic trajectory only"));
  CHECK_THAT(error_of([] { scenario_with("bounds: {lower: -1, upper: 1}\n", "10", "  jerk: -1\n"); }),
             Catch::Contains("limits.jerk: must be positive"));
}

namespace {

// max |g| over [-1, 1] of a polynomial (increasing powers) in long double: the ends and the
// critical points, found where g' changes sign on a grid and bisected. Independent of the
// library's root finders and of the Bernstein search.
long double oracle_polynomial_max_abs(const std::vector<long double>& g) {
  auto eval = [](const std::vector<long double>& p, long double v) {
    long double s = 0.0L;
    for (std::size_t e = p.size(); e-- > 0;) s = s * v + p[e];
    return s;
  };
  std::vector<long double> d;
  for (std::size_t e = 1; e < g.size(); ++e) d.push_back(static_cast<long double>(e) * g[e]);
  long double best = std::max(std::fabs(eval(g, -1.0L)), std::fabs(eval(g, 1.0L)));
  if (d.empty()) return best;
  constexpr int grid = 3000;
  long double lo = -1.0L, dlo = eval(d, lo);
  for (int s = 1; s <= grid; ++s) {
    const long double hi = -1.0L + 2.0L * s / grid, dhi = eval(d, hi);
    if ((dlo < 0.0L) != (dhi < 0.0L)) {
      long double a = lo, b = hi;
      for (int i = 0; i < 70; ++i) {
        const long double m = 0.5L * (a + b);
        if ((eval(d, m) < 0.0L) == (dlo < 0.0L))
          a = m;
        else
          b = m;
      }
      best = std::max(best, std::fabs(eval(g, 0.5L * (a + b))));
    }
    lo = hi;
    dlo = dhi;
  }
  return best;
}

}  // namespace

TEST_CASE("joint_maxima of the polynomial family up to degree 14 agree with a long-double oracle") {
  // k = 9 gives position pieces of degree 14. The oracle differentiates the trajectory's position
  // polynomial itself (in long double), so the family's tables and power forms are checked too.
  std::mt19937_64 rng(41);
  int checked = 0;
  for (std::size_t k : {2u, 4u, 6u, 8u, 9u}) {
    const auto p = family(FamilyKind::polynomial, k, 4.0, 12.0);
    for (int trial = 0; trial < 30; ++trial) {
      const std::vector<double> x = random_point(p, rng, trial % 2 ? 0.8 : 0.05, 4.0 + trial % 9);
      const Trajectory t = p.trajectory(x);
      for (std::size_t j = 0; j < 6; ++j) {
        const JointMaxima m = p.joint_maxima(x, j);
        const MotionPiece& piece = t.pieces(j).front();
        std::vector<long double> g;
        for (int e = 0; e <= piece.position.degree(); ++e) g.push_back(piece.position.coefficient(e));
        long double scale = 1.0L;
        for (int order = 1; order <= 3; ++order) {
          std::vector<long double> next;
          for (std::size_t e = 1; e < g.size(); ++e) next.push_back(static_cast<long double>(e) * g[e]);
          g = next;
          scale *= piece.scale;
          const double reference = static_cast<double>(oracle_polynomial_max_abs(g) * scale);
          const PolynomialExtremum& got = order == 1 ? m.velocity : order == 2 ? m.acceleration : m.jerk;
          INFO("k " << k << " trial " << trial << " joint " << j << " order " << order);
          CHECK(got.value == Approx(reference).epsilon(1e-12));
          const double attained = order == 1   ? t.velocity(j, got.at)
                                  : order == 2 ? t.acceleration(j, got.at)
                                               : t.jerk(j, got.at);
          CHECK(std::abs(attained) == Approx(got.value).epsilon(1e-12));
          ++checked;
        }
      }
    }
  }
  CHECK(checked == 5 * 30 * 6 * 3);
}
