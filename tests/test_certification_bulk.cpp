// Continuous-time certification clears whole intervals between samples in bulk and steps through
// the rest. Adversarial grazing cases: a sphere placed where a link passes between two samples,
// so that the samples are clear, either touching the arm more deeply than the tolerance (must not
// be certified) or missing it by a hair (must be certified: nothing comes within reach).

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "cli_helpers.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;

namespace {

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * d)).norm();
}

struct Arm {
  const Scenario& scenario;
  Trajectory trajectory;
  std::array<Vec3, kMaxJoints + 1> at(double t) const {
    std::array<double, kMaxJoints> q{};
    trajectory.positions(t, std::span<double>(q.data(), scenario.robot.dof()));
    std::array<Vec3, kMaxJoints + 1> points;
    scenario.robot.arm_points(std::span<const double>(q.data(), scenario.robot.dof()),
                              std::span<Vec3>(points.data(), scenario.robot.arm_point_count()));
    return points;
  }
  // Distance from c to the arm's polyline at time t.
  double distance(const Vec3& c, double t) const {
    const auto p = at(t);
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < scenario.robot.arm_point_count(); ++i)
      d = std::min(d, point_segment_distance(c, p[i], p[i + 1]));
    return d;
  }
};

}  // namespace

TEST_CASE("certification in bulk: grazing contacts between samples are caught, hair's-breadth misses are certified") {
  std::vector<std::string> checkers{"superquadric"};
  if (sextic_test::has_backend("fcl")) checkers.push_back("fcl");
  for (const std::string& checker : checkers) {
    Scenario base = paper_scenario();
    base.collision = checker;
    base.link_radius = 0.0;
    const double tol = base.certify_tolerance;
    const TrajectoryProblem reference(base);
    const std::span<const double> times = reference.sample_times();
    const std::size_t points = base.robot.arm_point_count();
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> gd(-3e-5, 3e-5), unit(0.0, 1.0);
    int caught = 0, certified = 0, missed_by_samples = 0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> g(6);
      for (double& v : g) v = gd(rng);
      const Arm arm{base, reference.trajectory(g)};
      // A point in the middle of a link of some length, halfway between two samples.
      const std::size_t k = 10 + static_cast<std::size_t>(unit(rng) * 80);
      const double t = 0.5 * (times[k] + times[k + 1]);
      const auto p = arm.at(t);
      std::size_t link = 1 + static_cast<std::size_t>(unit(rng) * static_cast<double>(points - 2));
      while ((p[link + 1] - p[link]).norm() < 50.0) link = (link + 1) % (points - 1);
      const Vec3 a = p[link], b = p[link + 1];
      const Vec3 point = 0.5 * (a + b);
      const Vec3 velocity = (0.5 * (arm.at(t + 1e-6)[link] + arm.at(t + 1e-6)[link + 1]) - point) / 1e-6;
      // Off the link, across its motion: the link sweeps past the centre around time t.
      Vec3 across = (b - a).cross(velocity);
      if (across.norm() < 1e-9) continue;
      const Vec3 centre = point + 8.0 * across.normalized();
      // The arm's closest approach to the centre over [0, T], densely, refined around its minimum.
      double closest = std::numeric_limits<double>::infinity(), when = 0.0;
      for (int i = 0; i <= 20000; ++i) {
        const double ti = base.duration * i / 20000.0;
        if (const double d = arm.distance(centre, ti); d < closest) closest = d, when = ti;
      }
      const double step = base.duration / 20000.0;
      for (int i = -2000; i <= 2000; ++i) {
        const double ti = std::clamp(when + step * i / 1000.0, 0.0, base.duration);
        closest = std::min(closest, arm.distance(centre, ti));
      }
      for (const double depth : {1.5 * tol, 3.0 * tol, -0.05, -0.5}) {
        Scenario s = base;
        s.obstacles = {Sphere{centre, closest + depth}};
        const TrajectoryProblem problem(s);
        bool samples_clear = true;
        for (std::size_t i = 0; i < times.size(); ++i)
          samples_clear = samples_clear && arm.distance(centre, times[i]) > closest + depth;
        if (depth > 0 && samples_clear) ++missed_by_samples;
        const Certification bulk = problem.certify(g);
        const Certification stepwise = problem.certify(g, true);
        INFO(checker << " trial " << trial << " depth " << depth << " closest " << closest << " at " << when);
        if (depth > 0) {
          // A contact deeper than the tolerance: neither may call it free.
          CHECK_FALSE(bulk.collision_free);
          CHECK_FALSE(stepwise.collision_free);
          caught += !bulk.collision_free;
        } else {
          // Nothing comes within the sphere (the dense minimum is above the true one by far less
          // than these margins): both must certify it.
          CHECK(bulk.collision_free);
          CHECK(stepwise.collision_free);
          certified += bulk.collision_free;
        }
      }
    }
    INFO(checker);
    CHECK(caught >= 30);
    CHECK(certified >= 30);
    CHECK(missed_by_samples >= 15);  // most contacts fall between samples: the cases are adversarial
  }
}

TEST_CASE("certification in bulk agrees with the step-by-step check on the paper scenario's motions") {
  Scenario s = paper_scenario();
  const TrajectoryProblem problem(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> gd(-3e-5, 3e-5);
  int free = 0, contact = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::vector<double> g(6);
    for (double& v : g) v = gd(rng);
    const Certification bulk = problem.certify(g), stepwise = problem.certify(g, true);
    // They check different times, so they may differ only where the deepest contact is within the
    // tolerance; check that it never happens on these motions.
    CHECK(bulk.collision_free == stepwise.collision_free);
    (bulk.collision_free ? free : contact)++;
    // Bulk checks far fewer times, and only where a link comes near the box.
    if (bulk.collision_free) CHECK(bulk.steps <= stepwise.steps);
  }
  CHECK(free > 10);
  CHECK(contact > 10);
}
