// The robot model: DH rows or a general chain, its limits and geometry points, and the scalar
// kinematics (one pose). The batched kinematics (blocks of samples, per instruction set) are in
// robot_batch.cpp; both step through the poses of pose_blocks.hpp.

#include "sextic/model/robot.hpp"

#include "model/fast_sincos.hpp"
#include "model/pose_blocks.hpp"
#include "support/vector_versions.hpp"
#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/support/instruction_set.hpp"
#include "sextic/support/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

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

Robot::Robot(std::vector<DhRow> rows, DhConvention convention, std::vector<std::optional<JointLimit>> limits)
    : rows_(std::move(rows)), convention_(convention), limits_(std::move(limits)) {
  if (rows_.empty()) throw std::invalid_argument("a robot needs at least one joint");
  if (rows_.size() > kMaxJoints)
    throw std::invalid_argument("at most " + std::to_string(kMaxJoints) + " joints are supported");
  if (limits_.empty()) limits_.resize(rows_.size());
  if (limits_.size() != rows_.size()) throw std::invalid_argument("joint limits must have one entry per joint");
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
  // The same robot written as a chain, for reports and for checking one kinematics by the other.
  links_.push_back({"base", 0, Rigid{}});
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    ChainJoint joint;
    joint.name = "joint" + std::to_string(i + 1);
    joint.child = "link" + std::to_string(i + 1);
    Rigid offset;
    offset.rotation = Eigen::AngleAxisd(rows_[i].offset, Vec3::UnitZ()).toRotationMatrix();
    joint.origin = (i == 0 ? Rigid{} : after_[i - 1]) * before_[i] * offset;
    joint.limit = limits_[i];
    joints_.push_back(joint);
    // The DH frame i is After_i past the joint's child frame; links are the DH frames.
    links_.push_back({joint.child, i + 1, Rigid{}});
  }
  tool_ = after_.back();
}

Robot::Robot(std::vector<ChainJoint> joints, Rigid tool, std::string base)
    : dh_(false), joints_(std::move(joints)), tool_(tool) {
  links_.push_back({std::move(base), 0, Rigid{}});
  // pending: the current link's frame in the last moving frame (or the base).
  Rigid pending;
  for (const ChainJoint& joint : joints_) {
    if (joint.type == JointType::fixed) {
      pending = pending * joint.origin;
      links_.push_back({joint.child, before_.size(), pending});
      continue;
    }
    const double norm = joint.axis.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
      throw std::invalid_argument("joint '" + joint.name + "' has no axis direction");
    const Vec3 axis = joint.axis / norm;
    // Turn the joint frame so that its axis is z: parent * origin * Rot(axis, q) =
    // parent * origin * Q * RotZ(q) * Q^T with Q z = axis, and Q^T moves into what follows.
    Mat3 q_align = Mat3::Identity();
    if (axis != Vec3::UnitZ()) q_align = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
    before_.push_back(pending * joint.origin * Rigid{q_align, Vec3::Zero()});
    after_.push_back(Rigid{});
    pending = Rigid{q_align.transpose(), Vec3::Zero()};
    links_.push_back({joint.child, before_.size(), pending});
    limits_.push_back(joint.type == JointType::revolute ? joint.limit : std::nullopt);
    velocity_limits_.push_back(joint.velocity_limit);
    acceleration_limits_.push_back(joint.acceleration_limit);
    if (before_.back().translation.norm() > 1e-12) arm_frames_.push_back(before_.size());
  }
  if (before_.empty()) throw std::invalid_argument("a robot needs at least one moving joint");
  if (before_.size() > kMaxJoints)
    throw std::invalid_argument("at most " + std::to_string(kMaxJoints) + " joints are supported");
  tool_point_ = (pending * tool_).translation;
  if (tool_point_.norm() > 1e-12) arm_frames_.push_back(before_.size() + 1);
  // A polyline of one point has no link to test: every obstacle would be missed.
  if (arm_frames_.empty())
    throw std::invalid_argument("the arm has no length: every joint origin and the tool point are at the base");
}

Rigid Robot::link_pose(std::span<const Rigid> frames, std::size_t index) const {
  const LinkPlacement& link = links_.at(index);
  return link.frame == 0 ? link.offset : frames[link.frame - 1] * link.offset;
}


void Robot::forward_kinematics(std::span<const double> q, std::span<Rigid> frames) const {
  PoseBlock<1> pose;
  for (std::size_t i = 0; i < dof(); ++i) {
    const double theta[1] = {q[i] + (dh_ ? rows_[i].offset : 0.0)};
    double c[1], s[1];
    sincos_block(theta, s, c);
    if (dh_)
      apply_link(pose, c, s, rows_[i], cos_alpha_[i], sin_alpha_[i], convention_, i == 0, true);
    else
      apply_chain_joint(pose, c, s, before_[i], i == 0, true);
    Rigid& frame = frames[i];
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) frame.rotation(r, col) = pose.r[3 * r + col][0];
      frame.translation[r] = pose.p[r][0];
    }
  }
}

void Robot::arm_points(std::span<const double> q, std::span<Vec3> points) const {
  std::array<Rigid, kMaxJoints> frames;
  const std::size_t n = dof();
  forward_kinematics(q, std::span<Rigid>(frames.data(), n));
  points[0] = Vec3::Zero();
  for (std::size_t k = 0; k < arm_frames_.size(); ++k) {
    const std::size_t frame = arm_frames_[k];
    if (frame <= n) {
      points[k + 1] = frames[frame - 1].translation;
    } else {  // the tool point, with the batch's arithmetic
      const Rigid& f = frames[n - 1];
      const Vec3& u = tool_point_;
      for (int r = 0; r < 3; ++r)
        points[k + 1][r] =
            f.rotation(r, 0) * u.x() + f.rotation(r, 1) * u.y() + f.rotation(r, 2) * u.z() + f.translation[r];
    }
  }
  // Frame by frame (placed_, with each point's axis found once), with the batch's arithmetic, as
  // for the tool point.
  if (geometry_points_.empty()) return;
  for (std::size_t e = placed_.begin[0]; e < placed_.begin[1]; ++e) points[placed_.entries[e].slot] = placed_.entries[e].local;
  for (std::size_t frame = 1; frame <= n; ++frame) {
    const Rigid& f = frames[frame - 1];
    for (std::size_t e = placed_.begin[frame]; e < placed_.begin[frame + 1]; ++e) {
      const PlacedPoints::Entry& p = placed_.entries[e];
      const Vec3& u = p.local;
      Vec3& out = points[p.slot];
      if (p.axis >= 0) {
        for (int r = 0; r < 3; ++r) out[r] = f.rotation(r, p.axis) * u[p.axis] + f.translation[r];
      } else {
        for (int r = 0; r < 3; ++r)
          out[r] = f.rotation(r, 0) * u.x() + f.rotation(r, 1) * u.y() + f.rotation(r, 2) * u.z() + f.translation[r];
      }
    }
  }
}

void Robot::set_geometry_points(std::vector<FramePoint> points) {
  for (const FramePoint& p : points) {
    if (p.frame > dof()) throw std::invalid_argument("a geometry point's frame is beyond the last joint");
    if (!p.local.allFinite()) throw std::invalid_argument("a geometry point is not finite");
  }
  if (polyline_point_count() + points.size() > kMaxArmPoints)
    throw std::invalid_argument("at most " + std::to_string(kMaxArmPoints - polyline_point_count()) +
                                " capsule ends and sphere centres are supported for this robot");
  geometry_points_ = std::move(points);
  placed_ = {};
  placed_.begin.assign(dof() + 2, 0);
  for (std::size_t frame = 0; frame <= dof(); ++frame) {
    placed_.begin[frame] = placed_.entries.size();
    for (std::size_t e = 0; e < geometry_points_.size(); ++e)
      if (geometry_points_[e].frame == frame)
        placed_.entries.push_back(
            {polyline_point_count() + e, single_axis(geometry_points_[e].local), geometry_points_[e].local});
  }
  placed_.begin[dof() + 1] = placed_.entries.size();
}

std::size_t Robot::moving_joints(std::size_t point) const noexcept {
  if (point == 0) return 0;
  if (point < polyline_point_count()) return std::min(arm_frames_[point - 1], dof());
  return geometry_points_[point - polyline_point_count()].frame;
}

Vec3 Robot::end_effector(std::span<const double> q) const {
  std::array<Rigid, kMaxJoints> frames;
  forward_kinematics(q, std::span<Rigid>(frames.data(), dof()));
  const Rigid& f = frames[dof() - 1];
  return dh_ ? f.translation : Vec3(f * tool_point_);
}

void Robot::joint_axes(std::span<const Rigid> frames, std::span<Vec3> axis_points,
                       std::span<Vec3> axis_directions) const {
  // Joint j turns about the z axis of parent * Before_j, through that frame's origin; only that
  // axis and origin are needed, not the whole product. Before_j is RotX(alpha) TransX(a) in the
  // modified convention (z axis (0, -sin alpha, cos alpha), origin (a, 0, 0)), the identity in the
  // standard one.
  if (!dh_) {  // joint j turns about the z axis of frame j + 1, through its origin
    for (std::size_t j = 0; j < dof(); ++j) {
      axis_directions[j] = frames[j].rotation.col(2);
      axis_points[j] = frames[j].translation;
    }
    return;
  }
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const Mat3 rotation = j == 0 ? Mat3::Identity() : frames[j - 1].rotation;
    const Vec3 origin = j == 0 ? Vec3::Zero() : frames[j - 1].translation;
    if (convention_ == DhConvention::modified) {
      axis_directions[j] = rotation * Vec3(0.0, -sin_alpha_[j], cos_alpha_[j]);
      axis_points[j] = origin + rotation.col(0) * rows_[j].a;
    } else {
      axis_directions[j] = rotation.col(2);
      axis_points[j] = origin;
    }
  }
}

std::vector<double> Robot::joint_reach() const {
  // A geometry point sits |local| from its frame's origin, which the sums below already reach.
  std::vector<double> reach = frame_reach();
  for (std::size_t j = 0; j < dof(); ++j) {
    double extra = 0.0;
    for (const FramePoint& p : geometry_points_)
      if (j < p.frame) extra = std::max(extra, p.local.norm());
    reach[j] += extra;
  }
  return reach;
}

std::vector<double> Robot::point_reach() const {
  const std::size_t n = dof();
  // to_frame[j * (n + 1) + f], j < f: from joint j's axis to frame f's origin, by the sums of
  // frame_reach() stopped at frame f (rows j..f-1 for DH; the frame offsets j+1..f-1 of a chain).
  std::vector<double> to_frame((n + 1) * (n + 1), 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double sum = 0.0;
    for (std::size_t f = j + 1; f <= n; ++f) {
      if (dh_)
        sum += std::abs(rows_[f - 1].a) + std::abs(rows_[f - 1].d);
      else if (f - 1 > j)
        sum += before_[f - 1].translation.norm();
      to_frame[j * (n + 1) + f] = sum;
    }
  }
  std::vector<double> reach(arm_point_count() * n, 0.0);
  auto place = [&](std::size_t point, std::size_t frame, double offset) {
    for (std::size_t j = 0; j < frame && j < n; ++j) reach[point * n + j] = to_frame[j * (n + 1) + frame] + offset;
  };
  for (std::size_t k = 0; k < arm_frames_.size(); ++k) {
    if (arm_frames_[k] <= n)
      place(k + 1, arm_frames_[k], 0.0);
    else  // the tool point, in frame n
      place(k + 1, n, tool_point_.norm());
  }
  for (std::size_t e = 0; e < geometry_points_.size(); ++e)
    place(polyline_point_count() + e, geometry_points_[e].frame, geometry_points_[e].local.norm());
  return reach;
}

std::vector<double> Robot::frame_reach() const {
  // Every arm point is a convex combination of frame origins; frame k's origin is reached from
  // joint j's axis through the a and d offsets of rows j..k, in either convention.
  std::vector<double> reach(dof(), 0.0);
  double sum = 0.0;
  if (!dh_) {  // frame k's origin is the offsets of joints j+1..k away from joint j's axis point
    sum = tool_point_.norm();
    for (std::size_t j = dof(); j-- > 0;) {
      reach[j] = sum;
      sum += before_[j].translation.norm();
    }
    return reach;
  }
  for (std::size_t j = rows_.size(); j-- > 0;) {
    sum += std::abs(rows_[j].a) + std::abs(rows_[j].d);
    reach[j] = sum;
  }
  return reach;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> Robot::position_jacobian(std::span<const double> q, std::size_t frame) const {
  if (frame < 1 || frame > dof()) throw std::out_of_range("frame index out of range");
  std::array<Rigid, kMaxJoints> frames;
  forward_kinematics(q, std::span<Rigid>(frames.data(), dof()));
  const Vec3 p = frames[frame - 1].translation;
  std::array<Vec3, kMaxJoints> points, directions;
  joint_axes(std::span<const Rigid>(frames.data(), dof()), points, directions);
  Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(dof()));
  for (std::size_t j = 0; j < frame; ++j)
    jacobian.col(static_cast<Eigen::Index>(j)) = directions[j].cross(p - points[j]);
  return jacobian;
}

}  // namespace sextic
