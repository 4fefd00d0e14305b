#include "sextic/robot.hpp"

#include <cmath>
#include <stdexcept>

namespace sextic {
namespace {

Rigid rot_x(double angle) {
  Rigid r;
  r.rotation = Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix();
  return r;
}
Rigid trans(double x, double y, double z) {
  Rigid r;
  r.translation = Vec3(x, y, z);
  return r;
}
}  // namespace

Robot::Robot(std::vector<DhRow> rows, DhConvention convention,
             std::vector<std::optional<JointLimit>> limits)
    : rows_(std::move(rows)), convention_(convention), limits_(std::move(limits)) {
  if (rows_.empty()) throw std::invalid_argument("a robot needs at least one joint");
  if (rows_.size() > kMaxJoints)
    throw std::invalid_argument("at most " + std::to_string(kMaxJoints) + " joints are supported");
  if (limits_.empty()) limits_.resize(rows_.size());
  if (limits_.size() != rows_.size())
    throw std::invalid_argument("joint limits must have one entry per joint");
  before_.reserve(rows_.size());
  after_.reserve(rows_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const DhRow& row = rows_[i];
    cos_alpha_.push_back(std::cos(row.alpha));
    sin_alpha_.push_back(std::sin(row.alpha));
    if (convention_ == DhConvention::modified) {
      before_.push_back(rot_x(row.alpha) * trans(row.a, 0.0, 0.0));
      after_.push_back(trans(0.0, 0.0, row.d));
    } else {
      before_.push_back(Rigid{});
      after_.push_back(trans(0.0, 0.0, row.d) * trans(row.a, 0.0, 0.0) * rot_x(row.alpha));
    }
    // In both conventions the origin of frame i sits sqrt(a^2 + d^2) from that of frame i-1,
    // whatever the joint angle, so zero-length links are known here once.
    if (std::hypot(row.a, row.d) > 1e-12) arm_frames_.push_back(i + 1);
  }
}

void Robot::forward_kinematics(std::span<const double> q, std::span<Rigid> frames) const {
  // The link transform in closed form, so each joint costs one sin/cos pair and one 3x3 product:
  //   modified: RotX(alpha) TransX(a) RotZ(t) TransZ(d) = [RotX(alpha) RotZ(t) | (a, -d sin alpha, d cos alpha)]
  //   standard: RotZ(t) TransZ(d) TransX(a) RotX(alpha) = [RotZ(t) RotX(alpha) | (a cos t, a sin t, d)]
  Rigid pose;
  Rigid link;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const DhRow& row = rows_[i];
    const double theta = q[i] + row.offset;
    const double c = std::cos(theta), s = std::sin(theta);
    const double ca = cos_alpha_[i], sa = sin_alpha_[i];
    if (convention_ == DhConvention::modified) {
      link.rotation << c, -s, 0.0, ca * s, ca * c, -sa, sa * s, sa * c, ca;
      link.translation << row.a, -row.d * sa, row.d * ca;
    } else {
      link.rotation << c, -s * ca, s * sa, s, c * ca, -c * sa, 0.0, sa, ca;
      link.translation << row.a * c, row.a * s, row.d;
    }
    pose = i == 0 ? link : pose * link;
    frames[i] = pose;
  }
}

void Robot::arm_points(std::span<const double> q, std::span<Vec3> points) const {
  std::array<Rigid, kMaxJoints> frames;
  forward_kinematics(q, std::span<Rigid>(frames.data(), rows_.size()));
  points[0] = Vec3::Zero();
  for (std::size_t k = 0; k < arm_frames_.size(); ++k)
    points[k + 1] = frames[arm_frames_[k] - 1].translation;
}

Vec3 Robot::end_effector(std::span<const double> q) const {
  std::array<Rigid, kMaxJoints> frames;
  forward_kinematics(q, std::span<Rigid>(frames.data(), rows_.size()));
  return frames[rows_.size() - 1].translation;
}

void Robot::joint_axes(std::span<const Rigid> frames, std::span<Vec3> axis_points,
                       std::span<Vec3> axis_directions) const {
  Rigid parent;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    // Joint j turns about the z axis of parent * Before_j, through that frame's origin.
    const Rigid axis_frame = parent * before_[j];
    axis_points[j] = axis_frame.translation;
    axis_directions[j] = axis_frame.rotation.col(2);
    parent = frames[j];
  }
}

std::vector<double> Robot::joint_reach() const {
  // Every arm point is a convex combination of frame origins; frame k's origin is reached from
  // joint j's axis through the a and d offsets of rows j..k, in either convention.
  std::vector<double> reach(rows_.size(), 0.0);
  double sum = 0.0;
  for (std::size_t j = rows_.size(); j-- > 0;) {
    sum += std::abs(rows_[j].a) + std::abs(rows_[j].d);
    reach[j] = sum;
  }
  return reach;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> Robot::position_jacobian(std::span<const double> q,
                                                                  std::size_t frame) const {
  if (frame < 1 || frame > rows_.size()) throw std::out_of_range("frame index out of range");
  std::array<Rigid, kMaxJoints> frames;
  forward_kinematics(q, std::span<Rigid>(frames.data(), rows_.size()));
  const Vec3 p = frames[frame - 1].translation;
  std::array<Vec3, kMaxJoints> points, directions;
  joint_axes(std::span<const Rigid>(frames.data(), rows_.size()), points, directions);
  Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(rows_.size()));
  for (std::size_t j = 0; j < frame; ++j)
    jacobian.col(static_cast<Eigen::Index>(j)) = directions[j].cross(p - points[j]);
  return jacobian;
}

}  // namespace sextic
