#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;

namespace {
const std::vector<double> kQuintic{0, 0, 0, 0, 0, 0};
using sextic_test::kPaperG;
}  // namespace

TEST_CASE("docs/problem.md reference table: the quintic collides") {
  const TrajectoryProblem problem(paper_scenario());
  const Evaluation e = problem.evaluate(kQuintic);
  CHECK(e.collision);
  CHECK_FALSE(e.feasible);
  CHECK(e.f_theta == Approx(3.4558).margin(1e-3));
  CHECK(e.f_c == Approx(1108.2).margin(0.5));
  CHECK(e.fitness == Approx(0.0).margin(1e-4));
  CHECK(e.max_velocity == Approx(0.35343).margin(1e-4));
  CHECK(e.max_acceleration == Approx(0.10883).margin(1e-4));
  // "~48 mm deep at t = 5 s" in exact distance, the forearm and wrist inside.
  CHECK(e.min_distance == Approx(-48.0).margin(1.0));
  CHECK(e.min_clearance < 0.0);
  CHECK(e.min_clearance_time == Approx(5.0));
  REQUIRE(e.first_collision);
  CHECK(e.first_collision->time > 4.1);
  CHECK(e.first_collision->time < 4.6);
  CHECK(problem.fitness(kQuintic) == 0.0);
}

TEST_CASE("docs/problem.md reference table: the paper's G is clear") {
  const TrajectoryProblem problem(paper_scenario());
  const Evaluation e = problem.evaluate(kPaperG);
  CHECK_FALSE(e.collision);
  CHECK(e.feasible);
  CHECK(e.f_theta == Approx(7.1007).margin(1e-3));
  CHECK(e.f_c == Approx(1151.16).margin(0.5));
  CHECK(e.fitness == Approx(-0.07778).margin(1e-4));
  CHECK(e.max_velocity == Approx(0.39587).margin(1e-4));
  CHECK(e.max_acceleration == Approx(0.20580).margin(1e-4));
  CHECK(e.min_distance == Approx(86.0).margin(1.0));
  CHECK(e.min_clearance > 0.0);
  CHECK(problem.fitness(kPaperG) == Approx(e.fitness).epsilon(1e-14));
}

TEST_CASE("the exact box is entered for t in about 4.2 .. 6.0 s by the quintic") {
  Scenario scenario = paper_scenario();
  const TrajectoryProblem problem(scenario);
  const auto traj = problem.trajectory(kQuintic);
  std::vector<double> inside;
  std::array<double, 6> q;
  std::array<Vec3, 6> arm;
  for (double t : problem.sample_times()) {
    traj.positions(t, q);
    scenario.robot.arm_points(q, arm);
    double d = 1e9;
    for (std::size_t i = 0; i + 1 < arm.size(); ++i)
      d = std::min(d, segment_signed_distance(scenario.obstacles[0], arm[i], arm[i + 1]));
    if (d < 0.0) inside.push_back(t);
  }
  REQUIRE_FALSE(inside.empty());
  CHECK(inside.front() == Approx(4.2).margin(0.15));
  CHECK(inside.back() == Approx(6.0).margin(0.15));
}

TEST_CASE("fitness() and evaluate() agree on random G, and limits short-circuit") {
  const TrajectoryProblem problem(paper_scenario());
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> g(-12e-5, 12e-5);
  int feasible = 0, limit_failures = 0, collisions = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> x(6);
    for (double& v : x) v = g(rng);
    const Evaluation e = problem.evaluate(x);
    CHECK(problem.fitness(x) == Approx(e.fitness).epsilon(1e-14));
    CHECK(e.feasible == (e.fitness < 0.0));
    CHECK(e.collision == (e.min_clearance <= 0.0));
    if (e.feasible) {
      ++feasible;
      CHECK(e.fitness == Approx(-1.0 / (e.f_theta + 0.005 * e.f_c)));
    }
    if (!e.within_velocity_limit || !e.within_acceleration_limit) ++limit_failures;
    if (e.collision) ++collisions;
  }
  CHECK(feasible > 0);
  CHECK(limit_failures > 0);
  CHECK(collisions > 0);
}

TEST_CASE("the problem counts evaluations and checks the dimension") {
  const TrajectoryProblem problem(paper_scenario());
  CHECK(problem.dimension() == 6);
  CHECK(problem.lower()[0] == Approx(-12e-5));
  CHECK(problem.upper()[5] == Approx(12e-5));
  (void)problem.fitness(kQuintic);
  (void)problem.evaluate(kPaperG);
  CHECK(problem.evaluation_count() == 2);
  CHECK_THROWS_WITH(problem.fitness(std::vector<double>{0.0}), Catch::Contains("expected 6 parameters"));
}

TEST_CASE("the constrained form's smallest clearance is evaluate()'s, with boxes, spheres and cylinders") {
  // c[0] prunes poses and pairs by a lower bound of the clearance; evaluate() measures every pair at
  // every sample. They must agree exactly, with few obstacles (a plain loop) and many (the tree).
  for (const int count : {3, 24}) {
    Scenario s = paper_scenario();
    std::mt19937_64 rng(static_cast<std::uint64_t>(count));
    s.obstacles = sextic_test::random_obstacles(count, rng);
    std::vector<std::string> checkers{"superquadric", "superquadric_conservative"};
    if (CheckerRegistry::instance().find("fcl")) checkers.push_back("fcl");
    for (const std::string& checker : checkers) {
      s.collision = checker;
      const TrajectoryProblem problem(s);
      std::vector<double> c(problem.constraint_count());
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      // 40 random G each; 8 under AddressSanitizer (about 15 times slower).
      const int trials = sextic_test::under_asan() ? 8 : 40;
      for (int trial = 0; trial < trials; ++trial) {
        std::vector<double> g(problem.dimension());
        for (std::size_t j = 0; j < g.size(); ++j)
          g[j] = problem.lower()[j] + unit(rng) * (problem.upper()[j] - problem.lower()[j]);
        problem.constraints(g, c, {}, nullptr);
        CAPTURE(count, checker, trial);
        CHECK(-c[0] == problem.evaluate(g).min_clearance);
      }
    }
  }
}

TEST_CASE("the joint-space path length of a straight joint-space motion is the distance from start to goal") {
  // G = 0 moves every joint by the same quintic s(t) from q0 to qf: q(t) = q0 + s(t) (qf - q0), a
  // straight line in joint space, so the samples' Euclidean steps add up to |qf - q0| (s is
  // monotone). Any other G is longer or equal.
  const Scenario s = paper_scenario();
  const TrajectoryProblem problem(s);
  double straight = 0.0;
  for (std::size_t j = 0; j < s.start.size(); ++j) straight += (s.goal[j] - s.start[j]) * (s.goal[j] - s.start[j]);
  straight = std::sqrt(straight);
  const Evaluation line = problem.evaluate(std::vector<double>(6, 0.0));
  CHECK(line.joint_path_length == Approx(straight).epsilon(1e-12));
  CHECK(line.joint_path_length <= line.f_theta + 1e-12);  // the L2 step is at most the L1 step
  const Evaluation paper = problem.evaluate(kPaperG);
  CHECK(paper.joint_path_length > straight);
  CHECK(paper.joint_path_length <= paper.f_theta);
}
