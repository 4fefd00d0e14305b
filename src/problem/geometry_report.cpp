#include "sextic/problem/geometry_report.hpp"

#include <stdexcept>

#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {
namespace {

// f(k, t, arm) at every sample of x's motion.
template <class F>
void each_sample(const TrajectoryProblem& problem, std::span<const double> x, F&& f) {
  const Robot& robot = problem.scenario().robot;
  const Trajectory trajectory = problem.trajectory(x);
  std::vector<double> q(problem.joints());
  std::vector<Vec3> arm(robot.arm_point_count());
  const std::vector<double> times = problem.sample_times(x);
  for (std::size_t k = 0; k < times.size(); ++k) {
    trajectory.positions(times[k], q);
    robot.arm_points(q, arm);
    f(k, times[k], std::span<const Vec3>(arm));
  }
}

}  // namespace

ExactClosest exact_closest(const TrajectoryProblem& problem, std::span<const double> x) {
  ExactClosest closest;
  each_sample(problem, x,
              [&](std::size_t k, double t, std::span<const Vec3> arm) { problem.exact_pose(arm, k, t, closest); });
  return closest;
}

DistanceProfile distance_profile(const TrajectoryProblem& problem, std::span<const double> x) {
  const std::vector<LinkCapsule>& capsules = problem.capsules();
  const std::vector<Obstacle>& obstacles = problem.scenario().obstacles;
  DistanceProfile profile;
  profile.distance.resize(capsules.size());
  profile.obstacle.resize(capsules.size());
  each_sample(problem, x, [&](std::size_t, double, std::span<const Vec3> arm) {
    for (std::size_t i = 0; i < capsules.size(); ++i) {
      const Vec3 &a = arm[capsules[i].a], &b = arm[capsules[i].b];
      double d = std::numeric_limits<double>::infinity();
      int which = -1;
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        const double v = segment_signed_distance(obstacles[o], a, b, 1e-6) - capsules[i].radius;
        if (v < d) {
          d = v;
          which = static_cast<int>(o);
        }
      }
      profile.distance[i].push_back(d);
      profile.obstacle[i].push_back(which);
    }
  });
  return profile;
}

ClosestPoints closest_points(const TrajectoryProblem& problem, std::span<const double> x, double t, int link,
                             int obstacle) {
  const Scenario& s = problem.scenario();
  if (link < 0 || static_cast<std::size_t>(link) >= problem.capsules().size() || obstacle < 0 ||
      static_cast<std::size_t>(obstacle) >= s.obstacles.size())
    throw std::invalid_argument("closest_points: no such capsule or obstacle");
  std::vector<double> q(problem.joints());
  std::vector<Vec3> arm(s.robot.arm_point_count());
  problem.trajectory(x).positions(t, q);
  s.robot.arm_points(q, arm);
  const Obstacle& o = s.obstacles[static_cast<std::size_t>(obstacle)];
  const LinkCapsule& capsule = problem.capsules()[static_cast<std::size_t>(link)];
  const Vec3 &a = arm[capsule.a], &b = arm[capsule.b];
  const SegmentDistance sd = closest_on_segment(o, a, b, 1e-6);
  const Vec3 p = a + sd.s * (b - a);
  return {p, p - signed_distance(o, p) * signed_distance_gradient(o, p)};
}

}  // namespace sextic
