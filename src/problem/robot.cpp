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
// Before * RotZ(theta) * After, with RotZ written out so the hot loop does one sin/cos pair.
Rigid joint_transform(const Rigid& before, double theta, const Rigid& after) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  Mat3 rz;
  rz << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  const Mat3 r = before.rotation * rz;
  return {r * after.rotation, r * after.translation + before.translation};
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
  Rigid pose;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    pose = pose * joint_transform(before_[i], q[i] + rows_[i].offset, after_[i]);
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
