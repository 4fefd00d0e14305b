// The batched kinematics: the arm's points (and joint axes) at a block of samples, per
// instruction set (sextic/model/detail/arm_batch.hpp).

#include "sextic/model/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/pose_blocks.hpp"
#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/support/instruction_set.hpp"
#include "support/vector_versions.hpp"

namespace sextic {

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

}  // namespace sextic
