#pragma once
// Blocks of K poses and the per-joint steps on them, shared by the scalar kinematics (K = 1,
// robot.cpp) and the batched one (K = 32 samples, robot_batch.cpp): the same arithmetic, so both
// give the same bits.

#include <cstddef>

#include "model/fast_sincos.hpp"
#include "sextic/model/robot.hpp"

namespace sextic {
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


// Capsule ends mostly lie on an axis of their frame: the one axis (0, 1, 2) whose coordinate alone
// may be non-zero, or -1. Such a point takes one column of the rotation, a third of the work; the
// batch and the scalar kinematics both take this path, so they agree to the bit.
inline int single_axis(const Vec3& u) noexcept {
  const int nonzero = (u.x() != 0.0) + (u.y() != 0.0) + (u.z() != 0.0);
  if (nonzero > 1) return -1;
  return u.y() != 0.0 ? 1 : u.z() != 0.0 ? 2 : 0;
}

}  // namespace
}  // namespace sextic
