#pragma once
// The block walk over the time samples, shared by every evaluation path of the trajectory problem
// (fitness, cost, constraints, evaluate), so that they agree to the last bit.

#include <algorithm>
#include <array>
#include <cmath>

#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {

// Joints j0 .. j0 + J - 1 of a block: their increments |q(k) - q(k - 1)| for samples [from, accepted)
// added to sum in sample order. Each joint's sum is a chain of dependent additions; J joints at a
// time interleave J chains (each still added in sample order, so the same bits) instead of
// waiting on one.
template <std::size_t J>
inline void add_joint_increments(const JointBatch& q, std::size_t j0, std::size_t from, std::size_t accepted,
                                 std::size_t count, bool first_block, std::array<double, kMaxJoints>& sum,
                                 std::array<double, kMaxJoints>& previous) {
  double s[J], before[J];
  for (std::size_t i = 0; i < J; ++i) {
    s[i] = sum[j0 + i];
    before[i] = first_block ? q.q[j0 + i][0] : previous[j0 + i];
  }
  for (std::size_t k = from; k < accepted; ++k)
    for (std::size_t i = 0; i < J; ++i) {
      s[i] += std::abs(q.q[j0 + i][k] - before[i]);
      before[i] = q.q[j0 + i][k];
    }
  for (std::size_t i = 0; i < J; ++i) {
    sum[j0 + i] = s[i];
    previous[j0 + i] = q.q[j0 + i][count - 1];
  }
}

template <class Visit>
bool TrajectoryProblem::walk_blocks(std::span<const double> g, PathMetrics& path, Visit&& visit,
                                    std::span<ArmBatch> keep) const {
  constexpr std::size_t K = kBatchSamples;
  const std::size_t n = joints();
  const std::size_t m = motion_->samples();
  const Robot& robot = scenario_.robot;
  JointBatch q;
  ArmBatch own;
  std::array<double, kMaxJoints> previous{}, theta_sum{};
  double previous_tip[3] = {0.0, 0.0, 0.0};
  alignas(64) double step[K];
  for (std::size_t first = 0; first < m; first += K) {
    const std::size_t count = std::min(K, m - first);
    ArmBatch& arm = keep.empty() ? own : keep[first / K];
    sample_block(g, first, count, q);
    robot.arm_points(q, arm);
    const std::size_t accepted = visit(first, static_cast<const ArmBatch&>(arm));
    // The path metrics: joint increments summed per joint, then over joints; tip steps in order.
    const std::size_t from = first == 0 ? 1 : 0;
    std::size_t j = 0;
    for (; j + 4 <= n; j += 4) add_joint_increments<4>(q, j, from, accepted, count, first == 0, theta_sum, previous);
    for (; j + 2 <= n; j += 2) add_joint_increments<2>(q, j, from, accepted, count, first == 0, theta_sum, previous);
    for (; j < n; ++j) add_joint_increments<1>(q, j, from, accepted, count, first == 0, theta_sum, previous);
    const std::size_t tip = robot.polyline_point_count() - 1;  // the tool point, before any capsule ends
    for (std::size_t k = 0; k < K; ++k) {
      const double dx = arm.x[tip][k] - (k == 0 ? previous_tip[0] : arm.x[tip][k - 1]);
      const double dy = arm.y[tip][k] - (k == 0 ? previous_tip[1] : arm.y[tip][k - 1]);
      const double dz = arm.z[tip][k] - (k == 0 ? previous_tip[2] : arm.z[tip][k - 1]);
      step[k] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    for (std::size_t k = from; k < accepted; ++k) path.f_c += step[k];
    previous_tip[0] = arm.x[tip][count - 1];
    previous_tip[1] = arm.y[tip][count - 1];
    previous_tip[2] = arm.z[tip][count - 1];
    if (accepted < count) return false;
  }
  for (std::size_t j = 0; j < n; ++j) path.f_theta += theta_sum[j];
  return true;
}

template <class Visit>
bool TrajectoryProblem::walk_samples(std::span<const double> g, PathMetrics& path, Visit&& visit,
                                     std::span<ArmBatch> keep) const {
  std::array<Vec3, kMaxArmPoints> arm;
  return walk_blocks(g, path, [&](std::size_t first, const ArmBatch& batch) {
    const std::span<Vec3> view(arm.data(), batch.points);
    for (std::size_t k = 0; k < batch.samples; ++k) {
      batch.gather(k, view);
      if (!visit(first + k, std::span<const Vec3>(view))) return k;
    }
    return batch.samples;
  }, keep);
}

}  // namespace sextic
