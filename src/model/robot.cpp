#include "sextic/model/robot.hpp"

#include "model/fast_sincos.hpp"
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

namespace {

// A block of K poses, structure of arrays: r[3 * row + col][k], p[i][k].
template <std::size_t K>
struct PoseBlock {
  double r[9][K];
  double p[3][K];
};

// pose <- pose * link_i (or link_i itself for the first joint), from the cos/sin of the joint
// angles, for the first L lanes of the block. Plain loops over the block, so K = 1 (the scalar
// kinematics) and K = kBatchSamples (vectorized) run the same arithmetic in the same order and
// agree to the last bit. The
// closed-form link transforms:
//   modified: RotX(alpha) TransX(a) RotZ(t) TransZ(d) = [RotX(alpha) RotZ(t) | (a, -d sin alpha, d cos alpha)]
//   standard: RotZ(t) TransZ(d) TransX(a) RotX(alpha) = [RotZ(t) RotX(alpha) | (a cos t, a sin t, d)]
template <std::size_t K, std::size_t L = K>
[[gnu::always_inline]] inline void apply_link(PoseBlock<K>& pose, const double (&c)[K], const double (&s)[K],
                                              const DhRow& row, double ca, double sa, DhConvention convention,
                                              bool first, bool need_rotation) {
  const double a = row.a, d = row.d;
  if (convention == DhConvention::modified) {
    const double ty = -d * sa, tz = d * ca;
    if (first) {
      for (std::size_t k = 0; k < L; ++k) {
        pose.r[0][k] = c[k], pose.r[1][k] = -s[k], pose.r[2][k] = 0.0;
        pose.r[3][k] = ca * s[k], pose.r[4][k] = ca * c[k], pose.r[5][k] = -sa;
        pose.r[6][k] = sa * s[k], pose.r[7][k] = sa * c[k], pose.r[8][k] = ca;
        pose.p[0][k] = a, pose.p[1][k] = ty, pose.p[2][k] = tz;
      }
      return;
    }
    // Rows unrolled and the two cases in separate loops: no control flow inside, so they vectorize.
    if (!need_rotation) {
      for (std::size_t k = 0; k < L; ++k) {
        pose.p[0][k] = pose.r[0][k] * a + pose.r[1][k] * ty + pose.r[2][k] * tz + pose.p[0][k];
        pose.p[1][k] = pose.r[3][k] * a + pose.r[4][k] * ty + pose.r[5][k] * tz + pose.p[1][k];
        pose.p[2][k] = pose.r[6][k] * a + pose.r[7][k] * ty + pose.r[8][k] * tz + pose.p[2][k];
      }
      return;
    }
    for (std::size_t k = 0; k < L; ++k) {
      const double cs = ca * s[k], ss = sa * s[k], cc = ca * c[k], sc = sa * c[k];
#define SEXTIC_MODIFIED_ROW(i)                                                                      \
  {                                                                                                 \
    const double r0 = pose.r[3 * (i)][k], r1 = pose.r[3 * (i) + 1][k], r2 = pose.r[3 * (i) + 2][k]; \
    pose.p[i][k] = r0 * a + r1 * ty + r2 * tz + pose.p[i][k];                                       \
    pose.r[3 * (i)][k] = r0 * c[k] + r1 * cs + r2 * ss;                                             \
    pose.r[3 * (i) + 1][k] = r1 * cc + r2 * sc - r0 * s[k];                                         \
    pose.r[3 * (i) + 2][k] = r2 * ca - r1 * sa;                                                     \
  }
      SEXTIC_MODIFIED_ROW(0)
      SEXTIC_MODIFIED_ROW(1)
      SEXTIC_MODIFIED_ROW(2)
#undef SEXTIC_MODIFIED_ROW
    }
    return;
  }
  if (first) {
    for (std::size_t k = 0; k < L; ++k) {
      pose.r[0][k] = c[k], pose.r[1][k] = -s[k] * ca, pose.r[2][k] = s[k] * sa;
      pose.r[3][k] = s[k], pose.r[4][k] = c[k] * ca, pose.r[5][k] = -c[k] * sa;
      pose.r[6][k] = 0.0, pose.r[7][k] = sa, pose.r[8][k] = ca;
      pose.p[0][k] = a * c[k], pose.p[1][k] = a * s[k], pose.p[2][k] = d;
    }
    return;
  }
  if (!need_rotation) {
    for (std::size_t k = 0; k < L; ++k) {
      const double ac = a * c[k], as = a * s[k];
      pose.p[0][k] = pose.r[0][k] * ac + pose.r[1][k] * as + pose.r[2][k] * d + pose.p[0][k];
      pose.p[1][k] = pose.r[3][k] * ac + pose.r[4][k] * as + pose.r[5][k] * d + pose.p[1][k];
      pose.p[2][k] = pose.r[6][k] * ac + pose.r[7][k] * as + pose.r[8][k] * d + pose.p[2][k];
    }
    return;
  }
  for (std::size_t k = 0; k < L; ++k) {
    const double ac = a * c[k], as = a * s[k], cca = c[k] * ca, sca = s[k] * ca, ssa = s[k] * sa, csa = c[k] * sa;
#define SEXTIC_STANDARD_ROW(i)                                                                      \
  {                                                                                                 \
    const double r0 = pose.r[3 * (i)][k], r1 = pose.r[3 * (i) + 1][k], r2 = pose.r[3 * (i) + 2][k]; \
    pose.p[i][k] = r0 * ac + r1 * as + r2 * d + pose.p[i][k];                                       \
    pose.r[3 * (i)][k] = r0 * c[k] + r1 * s[k];                                                     \
    pose.r[3 * (i) + 1][k] = r1 * cca + r2 * sa - r0 * sca;                                         \
    pose.r[3 * (i) + 2][k] = r0 * ssa + r2 * ca - r1 * csa;                                         \
  }
    SEXTIC_STANDARD_ROW(0)
    SEXTIC_STANDARD_ROW(1)
    SEXTIC_STANDARD_ROW(2)
#undef SEXTIC_STANDARD_ROW
  }
}

// pose <- pose * before * RotZ(t) for a general chain (pose <- before * RotZ(t) for the first
// joint), from the cos/sin of the angles. Plain loops over the block, as apply_link.
template <std::size_t K, std::size_t L = K>
[[gnu::always_inline]] inline void apply_chain_joint(PoseBlock<K>& pose, const double (&c)[K], const double (&s)[K],
                                                     const Rigid& before, bool first, bool need_rotation) {
  const Mat3& b = before.rotation;
  const Vec3& t = before.translation;
  if (first) {
    for (std::size_t k = 0; k < L; ++k)
      for (int i = 0; i < 3; ++i) {
        pose.r[3 * i][k] = b(i, 0) * c[k] + b(i, 1) * s[k];
        pose.r[3 * i + 1][k] = b(i, 1) * c[k] - b(i, 0) * s[k];
        pose.r[3 * i + 2][k] = b(i, 2);
        pose.p[i][k] = t[i];
      }
    return;
  }
  const double b00 = b(0, 0), b01 = b(0, 1), b02 = b(0, 2), b10 = b(1, 0), b11 = b(1, 1), b12 = b(1, 2), b20 = b(2, 0),
               b21 = b(2, 1), b22 = b(2, 2), tx = t.x(), ty = t.y(), tz = t.z();
  if (!need_rotation) {
    for (std::size_t k = 0; k < L; ++k) {
      pose.p[0][k] = pose.r[0][k] * tx + pose.r[1][k] * ty + pose.r[2][k] * tz + pose.p[0][k];
      pose.p[1][k] = pose.r[3][k] * tx + pose.r[4][k] * ty + pose.r[5][k] * tz + pose.p[1][k];
      pose.p[2][k] = pose.r[6][k] * tx + pose.r[7][k] * ty + pose.r[8][k] * tz + pose.p[2][k];
    }
    return;
  }
  for (std::size_t k = 0; k < L; ++k) {
#define SEXTIC_CHAIN_ROW(i)                                                                         \
  {                                                                                                 \
    const double r0 = pose.r[3 * (i)][k], r1 = pose.r[3 * (i) + 1][k], r2 = pose.r[3 * (i) + 2][k]; \
    pose.p[i][k] = r0 * tx + r1 * ty + r2 * tz + pose.p[i][k];                                      \
    const double m0 = r0 * b00 + r1 * b10 + r2 * b20;                                               \
    const double m1 = r0 * b01 + r1 * b11 + r2 * b21;                                               \
    pose.r[3 * (i) + 2][k] = r0 * b02 + r1 * b12 + r2 * b22;                                        \
    pose.r[3 * (i)][k] = m0 * c[k] + m1 * s[k];                                                     \
    pose.r[3 * (i) + 1][k] = m1 * c[k] - m0 * s[k];                                                 \
  }
    SEXTIC_CHAIN_ROW(0)
    SEXTIC_CHAIN_ROW(1)
    SEXTIC_CHAIN_ROW(2)
#undef SEXTIC_CHAIN_ROW
  }
}

// cos and sin of the first L of K angles; the fast branch-free form unless an angle is beyond its
// range.
template <std::size_t K, std::size_t L = K>
[[gnu::always_inline]] inline void sincos_block(const double (&x)[K], double (&s)[K], double (&c)[K]) {
  int out_of_range = 0;
  for (std::size_t k = 0; k < L; ++k) out_of_range |= std::abs(x[k]) > detail::kFastSincosRange;
  if (!out_of_range) {
    for (std::size_t k = 0; k < L; ++k) detail::fast_sincos(x[k], s[k], c[k]);
  } else {
    for (std::size_t k = 0; k < L; ++k) detail::sincos(x[k], s[k], c[k]);
  }
}

}  // namespace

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

// The batched kinematics, compiled for several instruction sets (support/vector_versions.hpp);
// instruction_set() picks one at the first use (the widest the machine has, or SEXTIC_KINEMATICS).
// An explicit choice rather than target_clones, so that a test can force each version.

namespace {
// Per-point bounds over the block, lane-wise first so that the loops vectorize.
// Four lanes as a GCC vector: the min/max stay in registers (with arrays the compiler spilled them
// and reloaded them at another width, and those store-to-load stalls were most of the kinematics'
// time once capsule ends made the points many).
using Lanes4 = double __attribute__((vector_size(32)));
[[gnu::always_inline]] inline double lane_min(double a, double b) { return b < a ? b : a; }
[[gnu::always_inline]] inline double lane_max(double a, double b) { return b > a ? b : a; }

// Points before `first` get the whole space: with capsules no link uses the polyline's points, and
// their bounds were a fifth of the kinematics' time.
template <std::size_t L>
[[gnu::always_inline]] inline void point_bounds(ArmBatch& out, std::size_t first) {
  static_assert(L % 8 == 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < first; ++p) out.bounds[p] = Aabb{Vec3::Constant(-kInf), Vec3::Constant(kInf)};
  for (std::size_t p = first; p < out.points; ++p) {
    const double* coordinates[3] = {out.x[p], out.y[p], out.z[p]};
    for (int axis = 0; axis < 3; ++axis) {
      const double* v = coordinates[axis];
      Lanes4 lo0, lo1;
      std::memcpy(&lo0, v, sizeof lo0);
      std::memcpy(&lo1, v + 4, sizeof lo1);
      Lanes4 hi0 = lo0, hi1 = lo1;
      for (std::size_t k = 8; k < L; k += 8) {
        Lanes4 a, b;
        std::memcpy(&a, v + k, sizeof a);
        std::memcpy(&b, v + k + 4, sizeof b);
        lo0 = a < lo0 ? a : lo0;
        lo1 = b < lo1 ? b : lo1;
        hi0 = a > hi0 ? a : hi0;
        hi1 = b > hi1 ? b : hi1;
      }
      // min and max are exact: the order of the reduction changes no bound.
      lo0 = lo1 < lo0 ? lo1 : lo0;
      hi0 = hi1 > hi0 ? hi1 : hi0;
      out.bounds[p].lo[axis] = lane_min(lane_min(lo0[0], lo0[1]), lane_min(lo0[2], lo0[3]));
      out.bounds[p].hi[axis] = lane_max(lane_max(hi0[0], hi0[1]), lane_max(hi0[2], hi0[3]));
    }
  }
}

// Lanes past a block's samples repeat its last sample (JointBatch's filler), so only the
// vector_lanes() that hold samples are computed and the rest is copied from the last of them: the
// same bits, at a quarter of the work for a last block of up to 8 samples.
[[gnu::always_inline]] inline void fill_lanes(std::size_t lanes, std::size_t joints, ArmBatch& out, AxisBatch* axes) {
  if (lanes == kBatchSamples) return;
  for (std::size_t p = 0; p < out.points; ++p)
    for (double* v : {out.x[p], out.y[p], out.z[p]}) std::fill(v + lanes, v + kBatchSamples, v[lanes - 1]);
  if (!axes) return;
  for (std::size_t j = 0; j < joints; ++j)
    for (int e = 0; e < 3; ++e)
      for (double* v : {axes->point[j][e], axes->dir[j][e]}) std::fill(v + lanes, v + kBatchSamples, v[lanes - 1]);
}

// body<L>(args...) for L = the block's computed lanes, then the rest filled.
#define SEXTIC_DISPATCH_LANES(body, joints, ...)       \
  do {                                                 \
    const std::size_t lanes = vector_lanes(q.samples); \
    static_assert(kBatchSamples == 32);                \
    switch (lanes) {                                   \
      case 8: body<8>(__VA_ARGS__); break;             \
      case 16: body<16>(__VA_ARGS__); break;           \
      case 24: body<24>(__VA_ARGS__); break;           \
      default: body<32>(__VA_ARGS__); break;           \
    }                                                  \
    fill_lanes(lanes, joints, out, axes);              \
  } while (false)

// Capsule ends mostly lie on an axis of their frame: the one axis (0, 1, 2) whose coordinate alone
// may be non-zero, or -1. Such a point takes one column of the rotation, a third of the work; the
// batch and the scalar kinematics both take this path, so they agree to the bit.
inline int single_axis(const Vec3& u) noexcept {
  const int nonzero = (u.x() != 0.0) + (u.y() != 0.0) + (u.z() != 0.0);
  if (nonzero > 1) return -1;
  return u.y() != 0.0 ? 1 : u.z() != 0.0 ? 2 : 0;
}

// The geometry points (Robot::set_geometry_points()) fixed in the base.
template <std::size_t L>
[[gnu::always_inline]] inline void emit_base_points(const PlacedPoints& placed, ArmBatch& out) {
  for (std::size_t e = 0; e < placed.count(0); ++e) {
    const PlacedPoints::Entry& point = placed.entries[e];
    for (std::size_t k = 0; k < L; ++k) {
      out.x[point.slot][k] = point.local.x();
      out.y[point.slot][k] = point.local.y();
      out.z[point.slot][k] = point.local.z();
    }
  }
}

// The geometry points fixed in `frame`, from its pose (the tool point's arithmetic).
template <std::size_t K, std::size_t L>
[[gnu::always_inline]] inline void emit_frame_points(const PlacedPoints& placed, std::size_t frame,
                                                     const PoseBlock<K>& pose, ArmBatch& out) {
  if (frame + 1 >= placed.begin.size()) return;
  for (std::size_t e = placed.begin[frame]; e < placed.begin[frame + 1]; ++e) {
    const PlacedPoints::Entry& point = placed.entries[e];
    const std::size_t slot = point.slot;
    const Vec3& u = point.local;
    if (point.axis >= 0) {  // on one axis of the frame (or its origin): one column (see single_axis)
      const int axis = point.axis;
      const double w = u[axis];
      double* coordinates[3] = {out.x[slot], out.y[slot], out.z[slot]};
      for (int i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < L; ++k) coordinates[i][k] = pose.r[3 * i + axis][k] * w + pose.p[i][k];
      continue;
    }
    const double ux = u.x(), uy = u.y(), uz = u.z();
    for (std::size_t k = 0; k < L; ++k) {
      out.x[slot][k] = pose.r[0][k] * ux + pose.r[1][k] * uy + pose.r[2][k] * uz + pose.p[0][k];
      out.y[slot][k] = pose.r[3][k] * ux + pose.r[4][k] * uy + pose.r[5][k] * uz + pose.p[1][k];
      out.z[slot][k] = pose.r[6][k] * ux + pose.r[7][k] * uy + pose.r[8][k] * uz + pose.p[2][k];
    }
  }
}

// The same for a general chain: frame origins after each joint's fixed transform, the tool point
// after the last.
// Inlined into each version below, like batch_arm_points_body.
template <std::size_t L>
[[gnu::always_inline]] inline void batch_chain_points_body(const std::vector<Rigid>& before, const Vec3& tool,
                                                           const std::vector<std::size_t>& arm_frames,
                                                           const PlacedPoints& placed, const JointBatch& q,
                                                           ArmBatch& out, AxisBatch* axes) {
  constexpr std::size_t K = kBatchSamples;
  const std::size_t n = before.size();
  out.samples = q.samples;
  const std::size_t polyline = arm_frames.size() + 1;
  out.points = polyline + placed.entries.size();
  PoseBlock<K> pose;
  double c[K], s[K];
  for (std::size_t k = 0; k < L; ++k) out.x[0][k] = out.y[0][k] = out.z[0][k] = 0.0;
  emit_base_points<L>(placed, out);
  const bool last_rotation = placed.count(n) > 0;
  std::size_t point = 1;
  auto emit = [&](std::size_t frame, const double* px, const double* py, const double* pz) {
    if (point < polyline && arm_frames[point - 1] == frame) {
      for (std::size_t k = 0; k < L; ++k) {
        out.x[point][k] = px[k];
        out.y[point][k] = py[k];
        out.z[point][k] = pz[k];
      }
      ++point;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    sincos_block<K, L>(q.q[i], s, c);
    // The last frame's orientation matters only for the tool point.
    apply_chain_joint<K, L>(pose, c, s, before[i], i == 0, i + 1 < n || arm_frames.back() == n + 1 || last_rotation);
    if (axes)  // the joint turns about the z axis of its frame, through its origin
      for (int e = 0; e < 3; ++e)
        for (std::size_t k = 0; k < L; ++k) {
          axes->dir[i][e][k] = pose.r[3 * e + 2][k];
          axes->point[i][e][k] = pose.p[e][k];
        }
    emit(i + 1, pose.p[0], pose.p[1], pose.p[2]);
    emit_frame_points<K, L>(placed, i + 1, pose, out);
  }
  if (point < polyline) {
    double tx[K], ty[K], tz[K];
    const double ux = tool.x(), uy = tool.y(), uz = tool.z();
    for (std::size_t k = 0; k < L; ++k) {
      tx[k] = pose.r[0][k] * ux + pose.r[1][k] * uy + pose.r[2][k] * uz + pose.p[0][k];
      ty[k] = pose.r[3][k] * ux + pose.r[4][k] * uy + pose.r[5][k] * uz + pose.p[1][k];
      tz[k] = pose.r[6][k] * ux + pose.r[7][k] * uy + pose.r[8][k] * uz + pose.p[2][k];
    }
    emit(n + 1, tx, ty, tz);
  }
  point_bounds<L>(out, !placed.entries.empty() ? polyline : 0);
}

// Inlined into each version below, so that its loops are vectorized for that version's target.
template <std::size_t L>
[[gnu::always_inline]] inline void batch_arm_points_body(const std::vector<DhRow>& rows, DhConvention convention,
                                                         const std::vector<double>& cos_alpha,
                                                         const std::vector<double>& sin_alpha,
                                                         const std::vector<std::size_t>& arm_frames,
                                                         const PlacedPoints& placed, const JointBatch& q, ArmBatch& out,
                                                         AxisBatch* axes) {
  static_assert(kBatchSamples % 8 == 0);
  constexpr std::size_t K = kBatchSamples;
  const std::size_t n = rows.size();
  out.samples = q.samples;
  const std::size_t polyline = arm_frames.size() + 1;
  out.points = polyline + placed.entries.size();
  PoseBlock<K> pose;
  double theta[K], c[K], s[K];
  for (std::size_t k = 0; k < L; ++k) out.x[0][k] = out.y[0][k] = out.z[0][k] = 0.0;
  emit_base_points<L>(placed, out);
  const bool last_rotation = placed.count(n) > 0;
  std::size_t point = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double offset = rows[i].offset;
    for (std::size_t k = 0; k < L; ++k) theta[k] = q.q[i][k] + offset;
    // The last frame's orientation moves no polyline point; in the modified convention its angle
    // does not move its origin either.
    const bool last = i + 1 == n && !last_rotation;
    if (axes) {
      // Joint i's axis from the pose before it (see Robot::joint_axes).
      const double ca = cos_alpha[i], sa = sin_alpha[i], a = rows[i].a;
      for (int e = 0; e < 3; ++e)
        for (std::size_t k = 0; k < L; ++k) {
          if (i == 0) {
            const double unit_z = e == 2 ? 1.0 : 0.0;
            axes->dir[i][e][k] = convention == DhConvention::modified ? (e == 1 ? -sa : e == 2 ? ca : 0.0) : unit_z;
            axes->point[i][e][k] = convention == DhConvention::modified && e == 0 ? a : 0.0;
          } else if (convention == DhConvention::modified) {
            axes->dir[i][e][k] = pose.r[3 * e + 1][k] * -sa + pose.r[3 * e + 2][k] * ca;
            axes->point[i][e][k] = pose.p[e][k] + pose.r[3 * e][k] * a;
          } else {
            axes->dir[i][e][k] = pose.r[3 * e + 2][k];
            axes->point[i][e][k] = pose.p[e][k];
          }
        }
    }
    if (!(last && convention == DhConvention::modified && i > 0)) sincos_block<K, L>(theta, s, c);
    apply_link<K, L>(pose, c, s, rows[i], cos_alpha[i], sin_alpha[i], convention, i == 0, !last);
    if (point < polyline && arm_frames[point - 1] == i + 1) {
      for (std::size_t k = 0; k < L; ++k) {
        out.x[point][k] = pose.p[0][k];
        out.y[point][k] = pose.p[1][k];
        out.z[point][k] = pose.p[2][k];
      }
      ++point;
    }
    emit_frame_points<K, L>(placed, i + 1, pose, out);
  }
  point_bounds<L>(out, !placed.entries.empty() ? polyline : 0);
}

using BatchArmPoints = void (*)(const std::vector<DhRow>&, DhConvention, const std::vector<double>&,
                                const std::vector<double>&, const std::vector<std::size_t>&, const PlacedPoints&,
                                const JointBatch&, ArmBatch&, AxisBatch*);

void batch_arm_points_baseline(const std::vector<DhRow>& rows, DhConvention convention, const std::vector<double>& ca,
                               const std::vector<double>& sa, const std::vector<std::size_t>& frames,
                               const PlacedPoints& placed, const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_arm_points_body, rows.size(), rows, convention, ca, sa, frames, placed, q, out, axes);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void batch_arm_points_avx2(
    const std::vector<DhRow>& rows, DhConvention convention, const std::vector<double>& ca,
    const std::vector<double>& sa, const std::vector<std::size_t>& frames, const PlacedPoints& placed,
    const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_arm_points_body, rows.size(), rows, convention, ca, sa, frames, placed, q, out, axes);
}
__attribute__((target("arch=x86-64-v4"))) void batch_arm_points_avx512(
    const std::vector<DhRow>& rows, DhConvention convention, const std::vector<double>& ca,
    const std::vector<double>& sa, const std::vector<std::size_t>& frames, const PlacedPoints& placed,
    const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_arm_points_body, rows.size(), rows, convention, ca, sa, frames, placed, q, out, axes);
}
#endif

BatchArmPoints batch_version() { return SEXTIC_PICK_VERSION(batch_arm_points); }

void batch_arm_points(const std::vector<DhRow>& rows, DhConvention convention, const std::vector<double>& cos_alpha,
                      const std::vector<double>& sin_alpha, const std::vector<std::size_t>& arm_frames,
                      const PlacedPoints& placed, const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  static const BatchArmPoints version = batch_version();
  version(rows, convention, cos_alpha, sin_alpha, arm_frames, placed, q, out, axes);
}

using BatchChainPoints = void (*)(const std::vector<Rigid>&, const Vec3&, const std::vector<std::size_t>&,
                                  const PlacedPoints&, const JointBatch&, ArmBatch&, AxisBatch*);

void batch_chain_points_baseline(const std::vector<Rigid>& before, const Vec3& tool,
                                 const std::vector<std::size_t>& frames, const PlacedPoints& placed,
                                 const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_chain_points_body, before.size(), before, tool, frames, placed, q, out, axes);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void batch_chain_points_avx2(const std::vector<Rigid>& before,
                                                                       const Vec3& tool,
                                                                       const std::vector<std::size_t>& frames,
                                                                       const PlacedPoints& placed, const JointBatch& q,
                                                                       ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_chain_points_body, before.size(), before, tool, frames, placed, q, out, axes);
}
__attribute__((target("arch=x86-64-v4"))) void batch_chain_points_avx512(
    const std::vector<Rigid>& before, const Vec3& tool, const std::vector<std::size_t>& frames,
    const PlacedPoints& placed, const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  SEXTIC_DISPATCH_LANES(batch_chain_points_body, before.size(), before, tool, frames, placed, q, out, axes);
}
#endif

#undef SEXTIC_DISPATCH_LANES

BatchChainPoints chain_version() { return SEXTIC_PICK_VERSION(batch_chain_points); }

void batch_chain_points(const std::vector<Rigid>& before, const Vec3& tool, const std::vector<std::size_t>& arm_frames,
                        const PlacedPoints& placed, const JointBatch& q, ArmBatch& out, AxisBatch* axes) {
  static const BatchChainPoints version = chain_version();
  version(before, tool, arm_frames, placed, q, out, axes);
}
}  // namespace

void Robot::arm_points(const JointBatch& q, ArmBatch& out) const {
  if (!dh_) return batch_chain_points(before_, tool_point_, arm_frames_, placed_, q, out, nullptr);
  batch_arm_points(rows_, convention_, cos_alpha_, sin_alpha_, arm_frames_, placed_, q, out, nullptr);
}

void Robot::arm_points(const JointBatch& q, ArmBatch& out, AxisBatch& axes) const {
  if (!dh_) return batch_chain_points(before_, tool_point_, arm_frames_, placed_, q, out, &axes);
  batch_arm_points(rows_, convention_, cos_alpha_, sin_alpha_, arm_frames_, placed_, q, out, &axes);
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
  const std::size_t polyline = polyline_point_count();
  for (std::size_t e = 0; e < geometry_points_.size(); ++e) {
    const FramePoint& p = geometry_points_[e];
    if (p.frame == 0) {
      points[polyline + e] = p.local;
      continue;
    }
    const Rigid& f = frames[p.frame - 1];  // the batch's arithmetic, as for the tool point
    const Vec3& u = p.local;
    const int axis = single_axis(u);
    for (int r = 0; r < 3; ++r)
      points[polyline + e][r] =
          axis >= 0 ? f.rotation(r, axis) * u[axis] + f.translation[r]
                    : f.rotation(r, 0) * u.x() + f.rotation(r, 1) * u.y() + f.rotation(r, 2) * u.z() + f.translation[r];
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
