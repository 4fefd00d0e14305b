#pragma once
// A serial chain of revolute joints: either a general chain (each joint a fixed transform, xyz + rpy
// as in URDF, then a rotation about its axis; fixed joints fold into the next one) or, as one way
// to write such a chain, Denavit–Hartenberg rows:
//   modified (Craig):  T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i + offset_i) TransZ(d_i)
//   standard:          T_i = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i)
// Both are written as T_i = Before_i * RotZ(q_i + offset_i) * After_i with constant Before/After,
// so one kinematics loop serves either convention.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sextic {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Joint vectors live in fixed-size stack buffers on the hot path; this is their capacity.
inline constexpr std::size_t kMaxJoints = 16;
// Points of the arm: the polyline's (the base, one per moving frame, and a tool point), then the
// ends of the links' capsules and the centres of their spheres (Robot::set_geometry_points()).
// 128: a spherized model of a whole arm and hand (MotionBenchMaker's Panda has 59 spheres).
inline constexpr std::size_t kMaxArmPoints = 128;

struct JointBatch;  // arm_batch.hpp
struct ArmBatch;
struct AxisBatch;

enum class DhConvention { modified, standard };

struct DhRow {
  double a = 0.0;       // mm
  double alpha = 0.0;   // rad
  double d = 0.0;       // mm
  double offset = 0.0;  // rad, added to the joint angle
};

struct JointLimit {
  double lower = 0.0;
  double upper = 0.0;
};

// A rigid transform: x -> rotation * x + translation.
struct Rigid {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  Rigid operator*(const Rigid& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  Vec3 operator*(const Vec3& x) const { return rotation * x + translation; }
};

enum class JointType { revolute, continuous, fixed };

// A point fixed in a moving frame of the robot: `frame` 0 is the base, i the frame of
// forward_kinematics()'s frames[i - 1]; `local` is the point in that frame (mm).
struct FramePoint {
  std::size_t frame = 0;
  Vec3 local = Vec3::Zero();
};

// The geometry points grouped by frame, for the batched kinematics (Robot::set_geometry_points()).
struct PlacedPoints {
  struct Entry {
    std::size_t slot = 0;  // the arm point it is
    int axis = -1;         // the one axis of its frame it lies on (its other coordinates 0), or -1
    Vec3 local = Vec3::Zero();
  };
  std::vector<Entry> entries;      // by frame, then in the given order
  std::vector<std::size_t> begin;  // frame f's entries are [begin[f], begin[f + 1])
  std::size_t count(std::size_t frame) const noexcept {
    return frame + 1 < begin.size() ? begin[frame + 1] - begin[frame] : 0;
  }
};

// One joint of a general chain: the child frame is parent * origin * Rot(axis, q).
struct ChainJoint {
  std::string name;
  JointType type = JointType::revolute;
  Rigid origin;                              // the joint frame in the parent link's frame at q = 0 (mm)
  Vec3 axis = Vec3::UnitZ();                 // in the joint frame; normalized by the Robot
  std::string child;                         // the child link's name (for geometry and messages)
  std::optional<JointLimit> limit;           // rad; revolute joints
  std::optional<double> velocity_limit;      // rad/s
  std::optional<double> acceleration_limit;  // rad/s^2
};

class Robot {
 public:
  Robot() = default;
  Robot(std::vector<DhRow> rows, DhConvention convention, std::vector<std::optional<JointLimit>> limits = {});
  // A general chain from the base link; `tool` places the tool point (the end effector) in the
  // last joint's child frame. `base` names the base link.
  explicit Robot(std::vector<ChainJoint> joints, Rigid tool = {}, std::string base = "base");

  std::size_t dof() const noexcept { return dh_ ? rows_.size() : before_.size(); }
  bool is_dh() const noexcept { return dh_; }
  DhConvention convention() const noexcept { return convention_; }
  const std::vector<DhRow>& rows() const noexcept { return rows_; }
  // The chain as given (a DH robot gives its rows as a chain: origin_i = After_{i-1} Before_i
  // RotZ(offset_i), axis z, tool After_n), moving and fixed joints alike.
  const std::vector<ChainJoint>& joints() const noexcept { return joints_; }
  const Rigid& tool() const noexcept { return tool_; }
  // Per moving joint (from a chain's joints; empty for DH robots).
  const std::vector<std::optional<double>>& velocity_limits() const noexcept { return velocity_limits_; }
  const std::vector<std::optional<double>>& acceleration_limits() const noexcept { return acceleration_limits_; }
  // Where each link sits: `frame` is the moving frame it is fixed to (0 the base, i the child of
  // moving joint i), `offset` the link frame in that frame. The base link first.
  struct LinkPlacement {
    std::string name;
    std::size_t frame = 0;
    Rigid offset;
  };
  const std::vector<LinkPlacement>& links() const noexcept { return links_; }
  // The pose of link `index` (of links()) in the base frame, from the frames of
  // forward_kinematics().
  Rigid link_pose(std::span<const Rigid> frames, std::size_t index) const;
  const std::vector<std::optional<JointLimit>>& joint_limits() const noexcept { return limits_; }

  // frames[i] = pose of frame i+1 in the base frame, for i = 0..dof-1. For a general chain frame i
  // is the child frame of moving joint i turned so that its axis is z (links() says where the
  // links are in it).
  void forward_kinematics(std::span<const double> q, std::span<Rigid> frames) const;

  // The arm's points: first the polyline (the base origin, then the origin of every frame whose
  // link has non-zero length: a link of zero length adds no segment), polyline_point_count() of
  // them, then the geometry points (capsule ends, sphere centres) in the order given to
  // set_geometry_points(). Their number is arm_point_count().
  std::size_t polyline_point_count() const noexcept { return arm_frames_.size() + 1; }
  std::size_t arm_point_count() const noexcept { return arm_frames_.size() + 1 + geometry_points_.size(); }
  // Points fixed in the robot's frames that follow the polyline's in arm_points(); throws
  // std::invalid_argument when a frame is out of range or there are more than kMaxArmPoints in all.
  void set_geometry_points(std::vector<FramePoint> points);
  const std::vector<FramePoint>& geometry_points() const noexcept { return geometry_points_; }
  // How many of the leading joints move arm point i (joint j moves it when j < this).
  std::size_t moving_joints(std::size_t point) const noexcept;
  void arm_points(std::span<const double> q, std::span<Vec3> points) const;
  // The same for a block of samples at once (vectorized across samples); the points agree with
  // arm_points() to the last bit.
  void arm_points(const JointBatch& q, ArmBatch& out) const;
  // The same with every joint's axis (for Jacobians; see joint_axes()).
  void arm_points(const JointBatch& q, ArmBatch& out, AxisBatch& axes) const;

  // Which frame (1-based) each polyline point after the base is; useful for naming links. The
  // tool point of a chain, when it is not at frame dof()'s origin, is dof() + 1.
  const std::vector<std::size_t>& arm_frames() const noexcept { return arm_frames_; }

  Vec3 end_effector(std::span<const double> q) const;
  // The tool point in frame dof() (zero for DH robots: the end effector is that frame's origin).
  const Vec3& tool_point() const noexcept { return tool_point_; }

  // reach[j] bounds the distance from joint j's axis to any point of the arm it moves:
  // the sum of |a| + |d| over rows j.. n (for a chain, of the frame offsets after joint j and the
  // tool point's), plus the farthest geometry point's offset from its frame. So no arm point moves
  // faster than sum_j |qd_j| reach[j].
  std::vector<double> joint_reach() const;
  // The same per arm point: element [point * dof() + j] bounds the distance from joint j's axis to
  // arm point `point` (0 where joint j does not move it): the offsets from joint j to the point's
  // frame, plus the point's offset in it. Continuous-time certification bounds each link's speed
  // with it (docs/collision.md).
  std::vector<double> point_reach() const;

  // Joint j turns about axis_directions[j] through axis_points[j] (base frame), and moves every
  // frame after it: d(frame k origin)/dq_j = dir_j x (origin_k - point_j) for j < k.
  void joint_axes(std::span<const Rigid> frames, std::span<Vec3> axis_points, std::span<Vec3> axis_directions) const;

  // Position Jacobian (3 x dof, mm/rad) of the origin of frame `frame` (1-based).
  Eigen::Matrix<double, 3, Eigen::Dynamic> position_jacobian(std::span<const double> q, std::size_t frame) const;

 private:
  std::vector<DhRow> rows_;
  bool dh_ = true;
  DhConvention convention_ = DhConvention::modified;
  std::vector<ChainJoint> joints_;
  Rigid tool_;
  Vec3 tool_point_ = Vec3::Zero();
  std::vector<std::optional<double>> velocity_limits_, acceleration_limits_;
  std::vector<LinkPlacement> links_;
  std::vector<std::optional<JointLimit>> limits_;
  std::vector<Rigid> before_;
  std::vector<Rigid> after_;
  std::vector<double> cos_alpha_, sin_alpha_;
  std::vector<std::size_t> arm_frames_;
  std::vector<FramePoint> geometry_points_;
  PlacedPoints placed_;
  std::vector<double> frame_reach() const;  // joint_reach() over the polyline's points
};

}  // namespace sextic
