// Joint position limits over the whole motion: the sextic's closed-form extremes against a hand
// derivation and dense sampling, the families' Bernstein search against dense sampling, gradients
// against central differences, the fitness / evaluation / constraints on a motion that leaves its
// limit between the samples, the `limits.position: ends` opt-out, and the field's errors.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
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

// max |q(t) - centre| over `points` evenly spaced times of [0, T], both ends included.
double dense_deviation(const Trajectory& motion, std::size_t j, double centre, int points) {
  double best = 0.0;
  for (int k = 0; k <= points; ++k) {
    const double t = k == points ? motion.duration() : motion.duration() * k / points;
    best = std::max(best, std::abs(motion.position(j, t) - centre));
  }
  return best;
}

// The paper's arm with a joint limit on joint 1 only (the others unlimited), no obstacles; joint
// 1 goes from 0 to 1 rad in T = 1 s, the others stay at 0.
std::string one_joint_yaml(const std::string& limits, std::size_t samples = 3) {
  return std::string(sextic_test::kPaperArmYaml) + R"(  joint_limits: [[-0.01, 1.01], null, null, null, null, null]
motion:
  start: [0, 0, 0, 0, 0, 0]
  goal: [1, 0, 0, 0, 0, 0]
  duration: 1
  samples: )" +
         std::to_string(samples) + R"(
limits:
  velocity: 100
  acceleration: 1000
)" + limits +
         R"(
bounds: {lower: -30, upper: 30}
)";
}

// The paper's arm and box, every joint limited to a band that the motions below leave in the
// middle of [0, T] for some G (and stay inside for others), with the given trajectory section.
Scenario banded(const std::string& trajectory, const std::string& duration = "10") {
  return parse_scenario(
      std::string(sextic_test::kPaperArmYaml) +
          R"(  joint_limits: [[-0.3, 1.5], [-0.2, 0.8], [-0.9, 0.25], [-0.3, 0.9], [-0.35, 0.35], [-0.2, 0.5]]
motion:
  start: [0, 0, 0, 0, 0, 0]
  goal: [2*pi/5, pi/5, -pi/5, pi/5, 0, pi/10]
  duration: )" +
          duration + R"(
limits:
  velocity: 0.5
  acceleration: 0.4
obstacles:
  - {type: box, center: [-150, 300, 400], size: [100, 200, 400]}
)" + trajectory,
      "banded.yaml");
}

InputError parse_error(const std::string& text) {
  try {
    (void)parse_scenario(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError");
  return InputError({}, "", "");
}

}  // namespace

TEST_CASE("sextic position extremes: the hand-derived case") {
  // q0 = 0, qf = 1, T = 1: q = 10t^3 - 15t^4 + 6t^5 + G t^3 (t - 1)^3, and qd vanishes inside
  // only at t* = T/2 - 5 D / (G T^5) = 1/2 - 1/4 = 1/4 for G = 20, where
  //   q(1/4) = 10/64 - 15/256 + 6/1024 + 20 (-3/16)^3 = 0.103515625 - 0.1318359375 = -0.0283203125
  // (every term exact in binary). For G = -20 the mirror image: t* = 3/4, q = 1.0283203125.
  const SexticJoint dip(0.0, 1.0, 1.0, 20.0), rise(0.0, 1.0, 1.0, -20.0);
  const auto m = dip.max_abs_deviation(0.5);
  CHECK(m.at == 0.25);
  CHECK(m.value == Approx(0.5283203125).epsilon(1e-15));
  CHECK(dip.position(0.25) == Approx(-0.0283203125).epsilon(1e-14));
  const auto r = rise.max_abs_deviation(0.5);
  CHECK(r.at == 0.75);
  CHECK(r.value == Approx(0.5283203125).epsilon(1e-15));
  // G = 5: t* = 1/2 - 1 is outside (0, T), the motion is monotone and the ends are the extremes
  // (the earlier wins the tie at the centre 0.5, taken exactly).
  const auto ends = SexticJoint(0.0, 1.0, 1.0, 5.0).max_abs_deviation(0.5);
  CHECK(ends.at == 0.0);
  CHECK(ends.value == 0.5);
  const auto goal = SexticJoint(0.0, 1.0, 1.0, 5.0).max_abs_deviation(0.25);
  CHECK(goal.at == 1.0);
  CHECK(goal.value == 0.75);
  // G = 0 (the quintic) and D = 0 with G != 0 (t* = T/2 exactly).
  CHECK(SexticJoint(0.3, 0.3, 2.0, 0.0).max_abs_deviation(0.0).value == 0.3);
  const auto still = SexticJoint(0.0, 0.0, 2.0, 1.0).max_abs_deviation(0.0);
  CHECK(still.at == 1.0);
  CHECK(still.value == Approx(1.0).epsilon(1e-15));  // |G (T/2)^6| with T/2 = 1
}

TEST_CASE("sextic position extremes bound 1e5 samples and are attained") {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double q0 = 2.0 * u(rng), qf = 2.0 * u(rng), T = 7.0 + 5.0 * u(rng);
    // G such that its bump adds up to 3 rad: interior extremes on most trials.
    const double g = 3.0 * u(rng) / std::pow(T / 2.0, 6), centre = u(rng);
    const SexticJoint joint(q0, qf, T, g);
    const auto m = joint.max_abs_deviation(centre);
    const std::vector<double> start{q0}, goal{qf};
    const SexticParameterization p(start, goal, T, {0.0, T});
    const double dense = dense_deviation(p.trajectory(std::vector<double>{g}), 0, centre, 100000);
    INFO("trial " << trial << " q0 " << q0 << " qf " << qf << " T " << T << " G " << g << " centre " << centre);
    // Never below a sample (to rounding), and above the best sample by no more than the curvature
    // allows over half a sample spacing: |q''| (dt/2)^2 / 2 with |q''| < 100 rad/s^2 here.
    const double dt = T / 100000;
    CHECK(m.value >= dense - 1e-12);
    CHECK(m.value - dense <= 100.0 * dt * dt / 8 + 1e-12);
    CHECK(std::abs(joint.position(m.at) - centre) == Approx(m.value).epsilon(1e-12));
    CHECK(p.max_position_deviation(std::vector<double>{g}, 0, centre).value == m.value);
  }
}

TEST_CASE("family position extremes: the Bernstein search against 1e5 samples and the velocity's roots") {
  const std::vector<double> start{0.0, -0.4, 0.3, 1.0, -0.2, 0.5}, goal{1.2, 0.4, -0.5, 0.2, 0.9, -0.6};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  using Kind = FamilyKind;
  for (const auto& [kind, k] : std::vector<std::pair<Kind, std::size_t>>{{Kind::polynomial, 1},
                                                                         {Kind::polynomial, 4},
                                                                         {Kind::polynomial, 9},
                                                                         {Kind::bspline, 2},
                                                                         {Kind::bspline, 6}}) {
    const PiecewiseParameterization p({kind, k}, start, goal, 6.0, 14.0, 101);
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<double> x(p.dimension());
      for (double& v : x) v = 0.8 * u(rng);
      x.back() = 10.0 + 3.0 * u(rng);
      const Trajectory motion = p.trajectory(x);
      for (std::size_t j = 0; j < 6; ++j) {
        const double centre = 0.5 * u(rng);
        const auto m = p.max_position_deviation(x, j, centre);
        const double dense = dense_deviation(motion, j, centre, 100000);
        const auto [low, high] = position_range(motion, j);
        INFO((kind == Kind::polynomial ? "polynomial k " : "bspline m ") << k << " trial " << trial << " joint " << j);
        const double dt = motion.duration() / 100000;
        CHECK(m.value >= dense - 1e-12);
        CHECK(m.value - dense <= 50.0 * dt * dt + 1e-12);
        // The same extreme from the velocity's roots (another root finder).
        CHECK(m.value == Approx(std::max(high - centre, centre - low)).epsilon(1e-12));
        CHECK(std::abs(motion.position(j, m.at) - centre) == Approx(m.value).epsilon(1e-11));
      }
    }
  }
}

TEST_CASE("polynomial with one coefficient: the same position extremes as the sextic's closed form") {
  // c = G T^6 / 64 makes the family's motion the sextic's (test_families.cpp).
  const std::vector<double> start{0.2, -0.1}, goal{1.1, -0.9};
  const double T = 8.0;
  const PiecewiseParameterization family({FamilyKind::polynomial, 1}, start, goal, T, T, 51);
  const SexticParameterization sextic(start, goal, T, {0.0, T});
  for (const double g : {-6e-5, -1e-5, 0.0, 2e-5, 9e-5}) {
    const std::vector<double> gs{g, -g}, cs{g * std::pow(T, 6) / 64.0, -g * std::pow(T, 6) / 64.0};
    for (std::size_t j = 0; j < 2; ++j)
      for (const double centre : {-0.5, 0.0, 0.4}) {
        const auto a = sextic.max_position_deviation(gs, j, centre), b = family.max_position_deviation(cs, j, centre);
        CHECK(a.value == Approx(b.value).epsilon(1e-12));
        CHECK(a.at == Approx(b.at).margin(1e-6));
      }
  }
}

TEST_CASE("a motion that leaves its position limit between the samples is infeasible, and says which joint") {
  // Samples at 0, T/2, T: q1 = 0, 0.1875, 1, all inside [-0.01, 1.01]; the motion dips to
  // -0.0283203125 at t = 1/4 (the hand-derived case above).
  const std::vector<double> dip{20, 0, 0, 0, 0, 0};
  const TrajectoryProblem problem(parse_scenario(one_joint_yaml(""), "dip.yaml"));
  REQUIRE(problem.checks_positions());
  CHECK(problem.fitness(dip) == 0.0);
  CHECK(!problem.feasible(dip));
  const Evaluation e = problem.evaluate(dip);
  CHECK(!e.within_position_limit);
  CHECK(!e.feasible);
  CHECK(e.fitness == 0.0);
  CHECK(e.within_velocity_limit);
  CHECK(e.within_acceleration_limit);
  CHECK(!e.collision);
  CHECK(e.position_limit_joints == std::vector<std::size_t>{0});
  CHECK(e.min_position_per_joint[0] == Approx(-0.0283203125).epsilon(1e-13));
  CHECK(e.max_position_per_joint[0] == Approx(1.0).epsilon(1e-15));
  CHECK(e.min_position_per_joint[3] == 0.0);
  // The constraints: the paper's 1 + 2n, then one per joint, |q - 0.5| / 0.51 - 1 for joint 1 and
  // a constant -1 for the unlimited ones.
  REQUIRE(problem.constraint_count() == 1 + 12 + 6);
  std::vector<double> c(problem.constraint_count());
  double fitness = 1.0;
  (void)problem.constraints(dip, c, {}, &fitness);
  CHECK(fitness == 0.0);
  CHECK(c[13] == Approx(0.5283203125 / 0.51 - 1.0).epsilon(1e-13));
  CHECK(c[13] > 0.0);
  for (std::size_t j = 1; j < 6; ++j) CHECK(c[13 + j] == -1.0);
  // One smooth limit term more, for the one limited joint.
  CHECK(problem.limit_count() == 12 + 1);

  // A G whose extreme stays inside (t* outside (0, T): the ends are the extremes) is feasible.
  const std::vector<double> monotone{5, 0, 0, 0, 0, 0};
  CHECK(problem.fitness(monotone) < 0.0);
  const Evaluation ok = problem.evaluate(monotone);
  CHECK(ok.within_position_limit);
  CHECK(ok.feasible);
  CHECK(ok.position_limit_joints.empty());
  (void)problem.constraints(monotone, c, {}, &fitness);
  CHECK(fitness == ok.fitness);
  CHECK(c[13] == Approx(0.5 / 0.51 - 1.0).epsilon(1e-12));  // the ends: |1 - 0.5| / 0.51 - 1
}

TEST_CASE("an end exactly at its limit is within it, whatever the rounding of centre and half-range") {
  // Limits [0.1, 1.0] have no exact centre in binary; the goal sits on the upper limit.
  std::string yaml = one_joint_yaml("");
  yaml.replace(yaml.find("[-0.01, 1.01]"), 13, "[0.1, 1.0]");
  yaml.replace(yaml.find("start: [0, 0"), 12, "start: [0.1, 0");
  const TrajectoryProblem problem(parse_scenario(yaml, "edge.yaml"));
  // G = 5 with D = 0.9: t* = 1/2 - 4.5/5 < 0, monotone; the extremes are the ends, both on a limit.
  const std::vector<double> g{5, 0, 0, 0, 0, 0};
  CHECK(problem.fitness(g) < 0.0);
  CHECK(problem.evaluate(g).within_position_limit);
  // The constraint agrees, also where |end - centre| / half - 1 rounds to +2.2e-16: limits
  // [-0.9737, 0.1899] with the start on the upper and the goal on the lower limit.
  std::string edge = one_joint_yaml("");
  edge.replace(edge.find("[-0.01, 1.01]"), 13, "[-0.9737, 0.1899]");
  edge.replace(edge.find("start: [0, 0"), 12, "start: [0.1899, 0");
  edge.replace(edge.find("goal: [1, 0"), 11, "goal: [-0.9737, 0");
  const double centre = 0.5 * (-0.9737 + 0.1899), half = 0.5 * (0.1899 + 0.9737);
  REQUIRE(std::abs(0.1899 - centre) / half - 1.0 > 0.0);  // the rounding this case is about
  const TrajectoryProblem rounded(parse_scenario(edge, "edge.yaml"));
  std::vector<double> c(rounded.constraint_count());
  (void)rounded.constraints(g, c, {}, nullptr);  // G = 5, D = -1.1636: t* > T, monotone
  CHECK(c.back() <= 0.0);
  CHECK(rounded.fitness(g) < 0.0);
  CHECK(rounded.evaluate(g).within_position_limit);
}

TEST_CASE("limits.position: ends turns the check over the motion off (reported, not required)") {
  const std::vector<double> dip{20, 0, 0, 0, 0, 0};
  const TrajectoryProblem problem(parse_scenario(one_joint_yaml("  position: ends\n"), "ends.yaml"));
  CHECK(problem.scenario().position_limits == PositionLimits::ends);
  CHECK(!problem.checks_positions());
  CHECK(problem.fitness(dip) < 0.0);
  const Evaluation e = problem.evaluate(dip);
  CHECK(e.feasible);
  CHECK(!e.within_position_limit);  // the truth is still reported
  CHECK(e.position_limit_joints == std::vector<std::size_t>{0});
  // The constraint and smooth-term layouts are the ones without position limits.
  CHECK(problem.constraint_count() == 1 + 12);
  CHECK(problem.limit_count() == 12);
  // `continuous`, the default, written out.
  CHECK(TrajectoryProblem(parse_scenario(one_joint_yaml("  position: continuous\n"), "c.yaml")).fitness(dip) == 0.0);
  // The paper's robot has no position limits: nothing changes for it.
  const TrajectoryProblem paper(paper_scenario());
  CHECK(!paper.checks_positions());
  CHECK(paper.constraint_count() == 13);
}

TEST_CASE("limits.position: errors name the field") {
  const InputError bad = parse_error(one_joint_yaml("  position: sometimes\n"));
  CHECK(bad.field() == "limits.position");
  CHECK(bad.where().line == 20);
  CHECK_THAT(std::string(bad.what()),
             Catch::StartsWith("bad.yaml:20:") &&
                 Catch::Contains("limits.position: 'sometimes' is not one of: continuous, ends"));
  const InputError list = parse_error(one_joint_yaml("  position: [ends]\n"));
  CHECK(list.field() == "limits.position");
  CHECK_THAT(std::string(list.what()), Catch::Contains("expected a name"));
}

namespace {

double sample_constraints(const TrajectoryProblem& problem, const std::vector<double>& x, std::span<double> values,
                          std::span<double> jacobian) {
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  return SampleConstraintsForm(objective, SampleConstraintSettings{}).evaluate(x, values, jacobian, {});
}

double penalty(const TrajectoryProblem& problem, const std::vector<double>& x, std::span<double> gradient) {
  ThreadPool pool(1);
  Objective objective(problem, Budget{}, pool);
  PenaltySettings settings;
  settings.weight = 3.0;
  settings.margin = 40.0;
  return PenaltyForm(objective, settings).value(x, gradient);
}

}  // namespace

TEST_CASE("position limit terms: values and gradients match central differences") {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const std::string& trajectory :
       {std::string(), std::string("trajectory: {type: polynomial, free_coefficients: 3}\n"),
        std::string("trajectory: {type: bspline, control_points: 4}\n")}) {
    const bool sextic = trajectory.empty();
    const TrajectoryProblem problem(
        banded(sextic ? "bounds: {lower: -12e-5, upper: 12e-5}\n" : trajectory, sextic ? "10" : "{min: 8, max: 12}"));
    REQUIRE(problem.checks_positions());
    const std::size_t n = problem.dimension(), s = problem.separation_count(), m = s + problem.limit_count();
    REQUIRE(problem.limit_count() == 12 + 6);
    int violated = 0;
    for (int trial = 0; trial < 8; ++trial) {
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i)
        x[i] =
            0.5 * (problem.lower()[i] + problem.upper()[i]) + 0.5 * u(rng) * (problem.upper()[i] - problem.lower()[i]);
      std::vector<double> values(m), jacobian(m * n), plus(m), minus(m);
      (void)sample_constraints(problem, x, values, jacobian);
      // The position terms are the last six: 1 - max |q_j - centre_j| / half_j, by the exact maxima.
      for (std::size_t j = 0; j < 6; ++j) {
        const auto& l = *problem.position_limit(j);
        const double dev = problem.parameterization().max_position_deviation(x, j, l.centre).value;
        CHECK(values[s + 12 + j] == Approx(1.0 - dev / l.half).epsilon(1e-14));
        violated += values[s + 12 + j] < 0.0;
      }
      std::vector<double> fd(6 * n);
      for (std::size_t i = 0; i < n; ++i) {
        const double h = 1e-6 * (problem.upper()[i] - problem.lower()[i]);
        auto xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        (void)sample_constraints(problem, xp, plus, {});
        (void)sample_constraints(problem, xm, minus, {});
        for (std::size_t j = 0; j < 6; ++j) fd[j * n + i] = (plus[s + 12 + j] - minus[s + 12 + j]) / (2 * h);
      }
      for (std::size_t j = 0; j < 6; ++j) {
        double diff = 0.0, norm = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          diff += std::pow(jacobian[(s + 12 + j) * n + i] - fd[j * n + i], 2);
          norm += std::pow(fd[j * n + i], 2);
        }
        INFO((sextic ? "sextic" : trajectory) << " trial " << trial << " joint " << j);
        // An extreme at an end does not move with x: both are zero.
        if (norm == 0.0)
          CHECK(diff == 0.0);
        else
          CHECK(std::sqrt(diff / norm) < 1e-6);
      }
      // And the penalty form's gradient, which sums the violated terms.
      std::vector<double> analytic(n);
      (void)penalty(problem, x, analytic);
      double diff = 0.0, norm = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double h = 1e-6 * (problem.upper()[i] - problem.lower()[i]);
        auto xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        const double d = (penalty(problem, xp, {}) - penalty(problem, xm, {})) / (2 * h);
        diff += (analytic[i] - d) * (analytic[i] - d);
        norm += d * d;
      }
      CHECK(std::sqrt(diff / norm) < 1e-5);
    }
    // The band is tight enough that some trials break a position limit.
    CHECK(violated > 0);
  }
}
