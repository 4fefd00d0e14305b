#include "oracles/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "sextic/problem/sextic_joint.hpp"

namespace sextic {
namespace {

using Mat4 = Eigen::Matrix4d;

Mat4 rot_x(double angle) {
  Mat4 m = Mat4::Identity();
  m(1, 1) = std::cos(angle), m(1, 2) = -std::sin(angle);
  m(2, 1) = std::sin(angle), m(2, 2) = std::cos(angle);
  return m;
}
Mat4 rot_z(double angle) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = std::cos(angle), m(0, 1) = -std::sin(angle);
  m(1, 0) = std::sin(angle), m(1, 1) = std::cos(angle);
  return m;
}
Mat4 translation(double x, double y, double z) {
  Mat4 m = Mat4::Identity();
  m(0, 3) = x, m(1, 3) = y, m(2, 3) = z;
  return m;
}

}  // namespace

std::vector<Vec3> reference_arm_points(const Robot& robot, std::span<const double> q) {
  std::vector<Vec3> points{Vec3::Zero()};
  Mat4 pose = Mat4::Identity();
  for (std::size_t i = 0; i < robot.dof(); ++i) {
    const DhRow& row = robot.rows()[i];
    const double theta = q[i] + row.offset;
    if (robot.convention() == DhConvention::modified)
      pose = pose * rot_x(row.alpha) * translation(row.a, 0, 0) * rot_z(theta) * translation(0, 0, row.d);
    else
      pose = pose * rot_z(theta) * translation(0, 0, row.d) * translation(row.a, 0, 0) * rot_x(row.alpha);
    if (std::find(robot.arm_frames().begin(), robot.arm_frames().end(), i + 1) != robot.arm_frames().end())
      points.emplace_back(pose(0, 3), pose(1, 3), pose(2, 3));
  }
  return points;
}

ReferenceMetrics reference_evaluate(const Scenario& s, const CollisionChecker& checker, std::span<const double> g,
                                    bool measure_clearance) {
  ReferenceMetrics m;
  const std::size_t n = s.robot.dof();
  std::vector<SexticJoint> joints;
  for (std::size_t j = 0; j < n; ++j) {
    joints.emplace_back(s.start[j], s.goal[j], s.duration, g[j]);
    const double v = joints[j].velocity_polynomial().max_abs(0.0, s.duration).value;
    const double a = joints[j].acceleration_polynomial().max_abs(0.0, s.duration).value;
    m.max_velocity = std::max(m.max_velocity, v);
    m.max_acceleration = std::max(m.max_acceleration, a);
    if (v > s.velocity_limit[j] || a > s.acceleration_limit[j]) m.within_limits = false;
    // The position limit over [0, T]: the angle at the ends and where the velocity's generic roots
    // are, against the limit itself.
    const auto& limit = s.robot.joint_limits()[j];
    if (limit && s.position_limits == PositionLimits::continuous) {
      std::vector<double> q{s.start[j], s.goal[j]};
      for (const double t : joints[j].velocity_polynomial().real_roots(0.0, s.duration))
        q.push_back(joints[j].position(t));
      for (const double angle : q)
        if (angle < limit->lower || angle > limit->upper) m.within_limits = false;
    }
  }
  m.min_clearance = std::numeric_limits<double>::infinity();
  std::vector<double> q(n), previous(n);
  std::vector<Vec3> previous_points;
  for (std::size_t k = 0; k < s.samples; ++k) {
    const double t =
        k + 1 == s.samples ? s.duration : s.duration * static_cast<double>(k) / static_cast<double>(s.samples - 1);
    for (std::size_t j = 0; j < n; ++j) q[j] = joints[j].position(t);
    const std::vector<Vec3> points = reference_arm_points(s.robot, q);
    if (checker.in_collision(points)) m.collision = true;
    if (measure_clearance) m.min_clearance = std::min(m.min_clearance, checker.clearance(points).clearance);
    if (k > 0) {
      for (std::size_t j = 0; j < n; ++j) m.f_theta += std::abs(q[j] - previous[j]);
      m.f_c += (points.back() - previous_points.back()).norm();
    }
    previous = q;
    previous_points = points;
  }
  const double cost = s.weights.n1 * m.f_theta + s.weights.n2 * m.f_c;
  m.fitness = m.within_limits && !m.collision ? -1.0 / std::max(cost, 1e-12) : 0.0;
  return m;
}

}  // namespace sextic
