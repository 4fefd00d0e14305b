// The fast evaluation (batched kinematics, closed-form limits, early exits) against the
// straightforward reference (4x4 transforms, std::sin/cos, generic root finding, every sample).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "model/fast_sincos.hpp"
#include "sextic/collision/checker.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "oracles/reference.hpp"
#include "sextic/problem/sextic_joint.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;

namespace {

Scenario with_standard_dh(Scenario s) {
  // The same rows read in the standard convention: a different arm, to exercise that code path.
  s.robot = Robot(s.robot.rows(), DhConvention::standard, s.robot.joint_limits());
  s.name += "-standard";
  return s;
}

struct Counts {
  int feasible = 0, limits = 0, collision = 0, borderline = 0;
};

Counts compare_on_random_g(const Scenario& scenario, int trials, std::uint64_t seed) {
  const TrajectoryProblem problem(scenario);
  std::mt19937_64 rng(seed);
  Counts counts;
  std::vector<double> g(problem.dimension());
  for (int trial = 0; trial < trials; ++trial) {
    // Up to twice beyond the bounds (limits fail), within them, and near the middle (feasible).
    for (std::size_t j = 0; j < g.size(); ++j) {
      const double spread = trial % 3 == 0 ? 2.0 : trial % 3 == 1 ? 1.0 : 0.15;
      const double mid = 0.5 * (problem.lower()[j] + problem.upper()[j]),
                   half = 0.5 * (problem.upper()[j] - problem.lower()[j]);
      g[j] = std::uniform_real_distribution<double>(mid - spread * half, mid + spread * half)(rng);
    }
    const double fast = problem.fitness(g);
    const ReferenceMetrics ref = reference_evaluate(scenario, problem.checker(), g, true);
    INFO(scenario.name << " trial " << trial);
    // The fast path's metrics: constrained() walks the same samples without early exit.
    std::vector<double> constraints(problem.constraint_count());
    double constrained_fitness = 0.0;
    const double cost = problem.constraints(g, constraints, {}, &constrained_fitness);
    CHECK(fast == constrained_fitness);
    CHECK(problem.cost(g) == cost);
    CHECK(cost == Approx(scenario.weights.n1 * ref.f_theta + scenario.weights.n2 * ref.f_c).epsilon(1e-11));
    bool limits = true, near_limit = false;
    double max_velocity = 0.0, max_acceleration = 0.0;
    for (std::size_t j = 0; j < g.size(); ++j) {
      const SexticJoint joint(scenario.start[j], scenario.goal[j], scenario.duration, g[j]);
      const double v = joint.max_abs_velocity().value / scenario.velocity_limit[j];
      const double a = joint.max_abs_acceleration().value / scenario.acceleration_limit[j];
      max_velocity = std::max(max_velocity, joint.max_abs_velocity().value);
      max_acceleration = std::max(max_acceleration, joint.max_abs_acceleration().value);
      limits = limits && v <= 1.0 && a <= 1.0;
      near_limit = near_limit || std::abs(v - 1.0) < 1e-9 || std::abs(a - 1.0) < 1e-9;
      // The position limit over [0, T] (the generated scenarios limit every joint to [-pi, pi]), by
      // the closed form; the reference finds the velocity's roots.
      if (const auto& l = problem.position_limit(j)) {
        const double p = joint.max_abs_deviation(l->centre).value / l->half;
        limits = limits && p <= 1.0;
        near_limit = near_limit || std::abs(p - 1.0) < 1e-9;
      }
    }
    CHECK(max_velocity == Approx(ref.max_velocity).epsilon(1e-11));
    CHECK(max_acceleration == Approx(ref.max_acceleration).epsilon(1e-11));
    // Clearances come from iterative minimizers (FCL's GJK stops at about 1e-6 mm), so inputs that
    // differ by rounding give values within their tolerance.
    CHECK(-constraints[0] == Approx(ref.min_clearance).epsilon(1e-8).margin(1e-5));
    // Verdicts agree unless the point is within rounding of a limit or of contact.
    if (std::abs(ref.min_clearance) < 1e-6 || near_limit) {
      ++counts.borderline;
      continue;
    }
    CHECK(limits == ref.within_limits);
    if (ref.fitness != 0.0)
      CHECK(fast == Approx(ref.fitness).epsilon(1e-12));
    else
      CHECK(fast == 0.0);
    counts.feasible += fast < 0.0;
    counts.limits += !limits;
    counts.collision += ref.collision;
    // And evaluate(), all metrics, gives the fast fitness to the last bit (the paper scenario:
    // elsewhere its certification of wild G can take seconds).
    if (scenario.name == "paper" && trial < 40) {
      const Evaluation e = problem.evaluate(g);
      CHECK(e.fitness == fast);
      CHECK(e.first_collision.has_value() == ref.collision);
    }
  }
  return counts;
}

}  // namespace

TEST_CASE("fast fitness equals evaluate() and the reference implementation on random G") {
  std::vector<Scenario> scenarios{paper_scenario(), with_standard_dh(paper_scenario())};
  for (const char* name : {"gen01", "gen02", "gen05", "gen11", "gen17", "gen24"})
    scenarios.push_back(load_scenario(std::string(SEXTIC_SOURCE_DIR) + "/configs/generated/" + name + ".yaml"));
  // Without the FCL back end, the scenarios that name its checker are left out.
  std::erase_if(scenarios, [](const Scenario& s) { return !CheckerRegistry::instance().find(s.collision); });
  std::vector<std::string> checkers{"superquadric_conservative"};
  if (sextic_test::has_backend("fcl")) checkers.insert(checkers.begin(), "fcl");
  for (const std::string& checker : checkers) {
    Scenario s = paper_scenario();
    s.collision = checker;
    s.name += std::string("-") + checker;
    scenarios.push_back(s);
  }
  Counts total;
  std::uint64_t seed = 1;
  for (const Scenario& s : scenarios) {
    if (s.collision_time == CollisionTime::continuous) continue;  // the reference samples only
    const Counts c = compare_on_random_g(s, 100, seed++);
    total.feasible += c.feasible, total.limits += c.limits, total.collision += c.collision,
        total.borderline += c.borderline;
  }
  // The comparison covered every outcome.
  INFO("feasible " << total.feasible << ", limits " << total.limits << ", collision " << total.collision
                   << ", borderline " << total.borderline);
  CHECK(total.feasible > 20);
  CHECK(total.limits > 50);
  CHECK(total.collision > 50);
  CHECK(total.borderline < 5);
}

TEST_CASE("batched kinematics equal the per-pose kinematics to the last bit") {
  for (const Scenario& s : {paper_scenario(), with_standard_dh(paper_scenario())}) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> angle(-7.0, 7.0);
    JointBatch q;
    q.samples = kBatchSamples;
    for (std::size_t j = 0; j < s.robot.dof(); ++j)
      for (std::size_t k = 0; k < kBatchSamples; ++k)
        q.q[j][k] = k == 3 ? 2e5 * angle(rng) : angle(rng);  // one beyond the fast sincos range
    ArmBatch batch;
    s.robot.arm_points(q, batch);
    ArmBatch with_axes;
    AxisBatch axes;
    s.robot.arm_points(q, with_axes, axes);
    std::vector<Vec3> points(s.robot.arm_point_count()), gathered(points.size());
    std::vector<double> pose(s.robot.dof());
    for (std::size_t k = 0; k < kBatchSamples; ++k) {
      for (std::size_t j = 0; j < pose.size(); ++j) pose[j] = q.q[j][k];
      s.robot.arm_points(pose, points);
      batch.gather(k, gathered);
      std::vector<Rigid> frames(s.robot.dof());
      std::vector<Vec3> axis_points(s.robot.dof()), axis_dirs(s.robot.dof());
      s.robot.forward_kinematics(pose, frames);
      s.robot.joint_axes(frames, axis_points, axis_dirs);
      for (std::size_t j = 0; j < pose.size(); ++j) {
        CHECK((axes.axis_point(j, k) - axis_points[j]).norm() < 1e-9);
        CHECK((axes.axis_direction(j, k) - axis_dirs[j]).norm() < 1e-12);
      }
      for (std::size_t p = 0; p < points.size(); ++p) {
        CHECK(with_axes.point(p, k) == gathered[p]);
        CHECK(points[p] == gathered[p]);
        CHECK((batch.bounds[p].lo.array() <= points[p].array()).all());
        CHECK((batch.bounds[p].hi.array() >= points[p].array()).all());
      }
    }
  }
}

TEST_CASE("the branch-free sincos is within 2.5 ulp of the correctly rounded values") {
  // Against long double sinl/cosl (64-bit mantissa on x86-64), over the range where it is used.
  std::mt19937_64 rng(8);
  double worst = 0.0;
  for (const double range : {1.0, 10.0, 1e3, sextic::detail::kFastSincosRange}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = angle(rng);
      double s = 0.0, c = 0.0;
      sextic::detail::fast_sincos(x, s, c);
      const long double ls = sinl(x), lc = cosl(x);
      auto ulps = [](double value, long double exact) {
        const double rounded = static_cast<double>(exact);
        const double ulp = std::nextafter(std::abs(rounded), INFINITY) - std::abs(rounded);
        return static_cast<double>(std::abs(static_cast<long double>(value) - exact)) / ulp;
      };
      worst = std::max({worst, ulps(s, ls), ulps(c, lc)});
    }
  }
  CHECK(worst < 2.5);
  CHECK(worst > 0.0);  // the comparison is at the last bit, not trivially exact
}

TEST_CASE("the fitness's closed-form limit bounds hold the exact maxima and keep limit_maxima()'s verdict") {
  // The bounds TrajectoryProblem::within_limits() skips the exact maxima with (from the factored
  // form of the sextic's derivatives): |qd| <= T^4/16 (|a| + |c|), |qdd| <= T^3/2 (|a| + |c|), with
  // a = 30 D / T^5 and c = 3 G T.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const double T = 0.5 + 19.5 * std::abs(unit(rng)), D = 3.0 * unit(rng);
    // G from nothing up to far past the quintic's scale (30 D / T^6).
    const double G = unit(rng) * std::pow(10.0, 3.0 * unit(rng)) * 30.0 / std::pow(T, 6.0);
    const SexticJoint joint(0.1, 0.1 + D, T, trial % 10 == 0 ? 0.0 : G);
    const double scale = std::abs(30.0 * D / std::pow(T, 5.0)) + std::abs(3.0 * (trial % 10 == 0 ? 0.0 : G) * T);
    INFO("T " << T << " D " << D << " G " << G);
    CHECK(joint.max_abs_velocity().value <= std::pow(T, 4.0) / 16.0 * scale * (1.0 + 1e-12));
    CHECK(joint.max_abs_acceleration().value <= std::pow(T, 3.0) / 2.0 * scale * (1.0 + 1e-12));
  }
  // The verdict: with no obstacles the fitness is negative exactly when limit_maxima() finds every
  // joint within, for limits just below, at and just above the exact maxima and far above them.
  Scenario s = paper_scenario();
  s.obstacles.clear();
  const std::vector<double> g{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
  int within = 0, over = 0;
  for (const double factor : {1.0 - 1e-12, 1.0, 1.0 + 1e-12, 1.0 + 1e-7, 1.5, 10.0, 1e3}) {
    for (int which = 0; which < 2; ++which) {
      Scenario t = s;
      for (std::size_t j = 0; j < g.size(); ++j) {
        const SexticJoint joint(s.start[j], s.goal[j], s.duration, g[j]);
        (which == 0 ? t.velocity_limit : t.acceleration_limit)[j] =
            factor * (which == 0 ? joint.max_abs_velocity() : joint.max_abs_acceleration()).value;
      }
      const TrajectoryProblem problem(t);
      const bool exact = problem.limit_maxima(g, true).within;
      INFO("factor " << factor << (which == 0 ? " velocity" : " acceleration"));
      CHECK((problem.fitness(g) < 0.0) == exact);
      (exact ? within : over) += 1;
    }
  }
  CHECK(within == 12);  // at the maximum is within (max <= limit); just below it is not
  CHECK(over == 2);
}
