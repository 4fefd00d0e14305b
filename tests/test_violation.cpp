// The graded measure of infeasibility (TrajectoryProblem::violation, fitness.infeasible: graded):
// limit excess against the quintic's closed-form maxima, penetration against a sphere placed on a
// link by hand, its monotonicity as the sphere moves off the link, the graded fitness's ordering,
// the paper's fitness unchanged by default, and the field's errors.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "sextic/config/scenario_reader.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/error.hpp"
#include "cli_helpers.hpp"
#include "paper_arm_yaml.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
using sextic_test::kPaperG;

namespace {

// The paper's arm, no obstacles: joint 0 moves 1 rad and joint 1 0.5 rad in T = 1 s.
Scenario moving(const std::string& limits, const std::string& fitness = "") {
  return parse_scenario(std::string(sextic_test::kPaperArmYaml) + R"(
motion:
  start: [0, 0, 0, 0, 0, 0]
  goal: [1, 0.5, 0, 0, 0, 0]
  duration: 1
limits:
)" + limits + fitness + R"(
bounds: {lower: -30, upper: 30}
)",
                        "moving.yaml");
}

// The paper's arm at rest at q = 0 (start = goal), with a sphere of radius 20 mm centred `offset`
// mm off the middle of its longest link segment, perpendicular to it; the fcl checker (exact).
struct RestingArm {
  Scenario scenario;
  double link_length = 0.0;
};

RestingArm resting(double offset, const std::string& fitness = "") {
  const std::string arm = std::string(sextic_test::kPaperArmYaml) + R"(
motion:
  start: [0, 0, 0, 0, 0, 0]
  goal: [0, 0, 0, 0, 0, 0]
  duration: 10
limits: {velocity: 1, acceleration: 1}
bounds: {lower: -1e-4, upper: 1e-4}
collision: fcl
)" + fitness;
  const Scenario bare = parse_scenario(arm, "resting.yaml");
  std::vector<Vec3> points(bare.robot.arm_point_count());
  const std::vector<double> q(6, 0.0);
  bare.robot.arm_points(q, points);
  std::size_t longest = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if ((points[i + 1] - points[i]).norm() > (points[longest + 1] - points[longest]).norm()) longest = i;
  const Vec3 a = points[longest], b = points[longest + 1];
  const Vec3 along = (b - a).normalized();
  const Vec3 across = along.unitOrthogonal();
  const Vec3 centre = 0.5 * (a + b) + offset * across;
  const std::string sphere = "obstacles:\n  - {type: sphere, radius: 20, center: [" + std::to_string(centre.x()) +
                             ", " + std::to_string(centre.y()) + ", " + std::to_string(centre.z()) + "]}\n";
  return {parse_scenario(arm + sphere, "resting.yaml"), (b - a).norm()};
}

}  // namespace

TEST_CASE("the violation's limit excess is 100 times the quintic's relative excess, by hand") {
  // The quintic (G = 0) from rest to rest over D in T: max |qd| = 15 D / (8 T), max |qdd| = 10 sqrt(3) D / (3 T^2).
  const double v0 = 15.0 / 8.0, a0 = 10.0 * std::sqrt(3.0) / 3.0;  // joint 0, D = 1, T = 1
  const std::vector<double> quintic(6, 0.0);
  {
    const TrajectoryProblem p(moving("  velocity: 1.5\n  acceleration: 10\n"));
    // Joint 0 is 25 % over the velocity limit; joint 1 (0.9375 rad/s) and both accelerations are within.
    CHECK(p.violation(quintic) == Approx(100.0 * (v0 / 1.5 - 1.0)).epsilon(1e-12));
    CHECK(p.violation(quintic) == Approx(25.0).epsilon(1e-12));
    CHECK(p.fitness(quintic) == 0.0);  // the paper's score by default
  }
  {
    const TrajectoryProblem p(moving("  velocity: 1.5\n  acceleration: 5\n"));
    CHECK(p.violation(quintic) == Approx(25.0 + 100.0 * (a0 / 5.0 - 1.0)).epsilon(1e-12));
    // Tighter limits give a larger violation, and evaluate() reports the same number.
    const TrajectoryProblem tighter(moving("  velocity: 1.2\n  acceleration: 5\n"));
    CHECK(tighter.violation(quintic) > p.violation(quintic));
    CHECK(tighter.evaluate(quintic).violation == tighter.violation(quintic));
  }
  {
    // Within every limit: 0, and the graded fitness is the paper's, to the bit.
    const TrajectoryProblem zero(moving("  velocity: 3\n  acceleration: 10\n"));
    const TrajectoryProblem graded(moving("  velocity: 3\n  acceleration: 10\n", "fitness: {infeasible: graded}\n"));
    CHECK(zero.violation(quintic) == 0.0);
    CHECK(zero.evaluate(quintic).violation == 0.0);
    CHECK(zero.fitness(quintic) < 0.0);
    CHECK(graded.fitness(quintic) == zero.fitness(quintic));
    CHECK(graded.evaluate(quintic).fitness == zero.evaluate(quintic).fitness);
  }
}

TEST_CASE("the violation's penetration is summed over the samples, and falls as the sphere moves off the link") {
  if (!sextic_test::has_backend("fcl")) return;
  const std::vector<double> rest(6, 0.0);
  // Centred on the link: the deepest point is 20 mm inside, at each of the 101 samples.
  const RestingArm on = resting(0.0);
  REQUIRE(on.link_length > 100.0);
  const TrajectoryProblem through(on.scenario);
  CHECK(through.violation(rest) == Approx(101 * 20.0).epsilon(1e-9));
  // Off the link by d: 20 - d inside, until it clears at d = 20.
  double previous = through.violation(rest);
  for (const double d : {5.0, 10.0, 15.0, 19.0}) {
    const TrajectoryProblem p(resting(d).scenario);
    INFO("offset " << d);
    CHECK(p.violation(rest) == Approx(101 * (20.0 - d)).epsilon(1e-6));
    CHECK(p.violation(rest) < previous);
    previous = p.violation(rest);
  }
  const TrajectoryProblem clear(resting(21.0).scenario);
  CHECK(clear.violation(rest) == 0.0);
  CHECK(clear.fitness(rest) < 0.0);

  // Graded: fitness 1 + V, so feasible < any infeasible, and nearer to feasible scores lower.
  const TrajectoryProblem graded_through(resting(0.0, "fitness: {infeasible: graded}\n").scenario);
  const TrajectoryProblem graded_near(resting(15.0, "fitness: {infeasible: graded}\n").scenario);
  const TrajectoryProblem graded_clear(resting(21.0, "fitness: {infeasible: graded}\n").scenario);
  CHECK(graded_through.fitness(rest) == Approx(1.0 + 101 * 20.0).epsilon(1e-9));
  CHECK(graded_through.evaluate(rest).fitness == graded_through.fitness(rest));
  CHECK(graded_near.fitness(rest) < graded_through.fitness(rest));
  CHECK(graded_clear.fitness(rest) < 0.0);
  CHECK(graded_clear.fitness(rest) == clear.fitness(rest));
  CHECK_FALSE(graded_through.feasible(rest));
  CHECK(graded_clear.feasible(rest));
  // The constrained form's fitness is the same number.
  std::vector<double> c(graded_through.constraint_count());
  double fitness = 0.0;
  graded_through.constraints(rest, c, {}, &fitness);
  CHECK(fitness == graded_through.fitness(rest));
}

TEST_CASE("a motion clear at the samples but not certified has a positive violation") {
  // kBetweenSamples passes inside the superquadric near t = 4.84 s, between two samples.
  const std::vector<double>& between = sextic_test::kBetweenSamples;
  const std::string continuous = sextic_test::edited_paper("collision: superquadric", "collision: superquadric\ncollision_time: continuous");
  const TrajectoryProblem samples(parse_scenario(sextic_test::paper_yaml(), "paper.yaml"));
  const TrajectoryProblem certified(parse_scenario(continuous, "paper.yaml"));
  CHECK(samples.violation(between) == 0.0);  // clear at every sample, and the samples are all it checks
  CHECK(samples.fitness(between) < 0.0);
  CHECK(certified.violation(between) > 0.0);
  CHECK(certified.fitness(between) == 0.0);
  // The paper's optimum is feasible either way.
  CHECK(certified.violation(kPaperG) == 0.0);
  // The quintic collides at samples: its violation counts them.
  const std::vector<double> quintic(6, 0.0);
  CHECK(samples.violation(quintic) > 0.0);
  CHECK(samples.evaluate(quintic).violation == samples.violation(quintic));
}

TEST_CASE("fitness.infeasible is zero or graded, and anything else is an error naming the field") {
  CHECK(moving("  velocity: 1\n  acceleration: 1\n").infeasible == InfeasibleScore::zero);
  CHECK(moving("  velocity: 1\n  acceleration: 1\n", "fitness: {infeasible: zero}\n").infeasible ==
        InfeasibleScore::zero);
  CHECK(moving("  velocity: 1\n  acceleration: 1\n", "fitness: {infeasible: graded}\n").infeasible ==
        InfeasibleScore::graded);
  try {
    moving("  velocity: 1\n  acceleration: 1\n", "fitness: {infeasible: deb}\n");
    FAIL("accepted fitness.infeasible: deb");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("fitness.infeasible"));
    CHECK_THAT(e.what(), Catch::Contains("zero, graded"));
    CHECK_THAT(e.what(), Catch::Contains("moving.yaml"));
  }
}
