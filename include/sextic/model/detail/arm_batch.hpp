#pragma once
// The arm at a block of consecutive time samples, stored as structure of arrays (one array per
// coordinate of each polyline point, indexed by sample). Kinematics and the first stage of the
// collision tests then run as vector loops across samples; see docs/performance.md.

#include <cstddef>
#include <span>

#include "sextic/model/aabb.hpp"
#include "sextic/model/robot.hpp"

namespace sextic {

// Samples per block: a multiple of every vector width, and small enough to live on the stack.
inline constexpr std::size_t kBatchSamples = 32;

// The blocks that hold `samples` time samples.
inline constexpr std::size_t block_count(std::size_t samples) noexcept {
  return (samples + kBatchSamples - 1) / kBatchSamples;
}

// The lanes that hold a block's `samples` in whole vectors of 8: vector loops that only need the
// valid samples stop there (the lanes past it are filler, copies of the last sample).
inline constexpr std::size_t vector_lanes(std::size_t samples) noexcept {
  static_assert(kBatchSamples % 8 == 0);
  const std::size_t lanes = (samples + 7) / 8 * 8;
  return lanes < 8 ? 8 : lanes > kBatchSamples ? kBatchSamples : lanes;
}

// Joint angles q[j][k] of joint j at sample k of the block.
struct JointBatch {
  std::size_t samples = 0;  // valid samples; lanes beyond hold finite filler
  alignas(64) double q[kMaxJoints][kBatchSamples];
};

struct ArmBatch {
  std::size_t samples = 0;  // valid samples (<= kBatchSamples)
  std::size_t points = 0;   // arm points, Robot::arm_point_count()
  alignas(64) double x[kMaxArmPoints][kBatchSamples];
  alignas(64) double y[kMaxArmPoints][kBatchSamples];
  alignas(64) double z[kMaxArmPoints][kBatchSamples];
  // Bounds of each point over the block's samples (lanes past `samples` repeat the last one). With
  // geometry points (capsules) the polyline's points get the whole space: no link uses them.
  Aabb bounds[kMaxArmPoints];

  Vec3 point(std::size_t p, std::size_t k) const { return {x[p][k], y[p][k], z[p][k]}; }
  // The polyline at sample k, as Robot::arm_points() gives it.
  void gather(std::size_t k, std::span<Vec3> out) const {
    for (std::size_t p = 0; p < points; ++p) out[p] = point(p, k);
  }
};

// The joint axes at a block of samples, as Robot::joint_axes() gives them: joint j turns about
// direction dir[j][.][k] through point[j][.][k] (base frame) at sample k.
struct AxisBatch {
  alignas(64) double point[kMaxJoints][3][kBatchSamples];
  alignas(64) double dir[kMaxJoints][3][kBatchSamples];

  Vec3 axis_point(std::size_t j, std::size_t k) const { return {point[j][0][k], point[j][1][k], point[j][2][k]}; }
  Vec3 axis_direction(std::size_t j, std::size_t k) const { return {dir[j][0][k], dir[j][1][k], dir[j][2][k]}; }
};

// The bounds of the link between points a and b over the block's samples, grown by `margin`.
inline Aabb link_bounds(const ArmBatch& batch, std::size_t a_point, std::size_t b_point, double margin) {
  const Aabb& a = batch.bounds[a_point];
  const Aabb& b = batch.bounds[b_point];
  return {a.lo.cwiseMin(b.lo).array() - margin, a.hi.cwiseMax(b.hi).array() + margin};
}

}  // namespace sextic
