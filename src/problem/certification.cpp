// Continuous-time certification of a trajectory over [0, T] (docs/collision.md).

#include <algorithm>
#include <array>
#include <limits>

#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {

Certification TrajectoryProblem::certify(std::span<const double> g, bool measure_clearance) const {
  motion_->check(g);
  const std::size_t n = joints();
  const Scenario& s = scenario_;
  // The motion over [0, T] of x (T follows x with a free duration); for the sextic its polynomials
  // are SexticJoint's, to the bit.
  const Trajectory motion = motion_->trajectory(g);
  const double duration = motion.duration();
  Certification c;
  c.tolerance = s.certify_tolerance;
  for (std::size_t j = 0; j < n; ++j) {
    // The same maxima as limit_maxima(), without the accelerations' where they are separate work
    // (the sextic) and without the jerk: the bound needs the speeds only.
    const double speed =
        sextic_ ? sextic_->joint(j, g).max_abs_velocity().value : motion_->joint_maxima(g, j, false).velocity.value;
    c.speed_bound += speed * reach_[j];
  }
  c.min_clearance = std::numeric_limits<double>::infinity();
  std::array<double, kMaxJoints> q{};
  std::array<Vec3, kMaxArmPoints> arm;
  const std::size_t points = s.robot.arm_point_count();
  const std::span<const Vec3> arm_view(arm.data(), points);
  // Steps are at least tolerance / speed, so there are at most speed * T / tolerance of them. A
  // motion needing more than this many checks (an arm sweeping kilometres, e.g. for an absurd G) is
  // reported as not certified rather than checked for minutes.
  constexpr double kMaxSteps = 2e6;
  if (!(c.speed_bound * duration / c.tolerance <= kMaxSteps)) {
    c.collision_free = false;
    c.note = "not certified: the arm moves too far for the tolerance (more than 2e6 checks)";
    return c;
  }
  auto pose_at = [&](double t) {
    for (std::size_t j = 0; j < n; ++j) q[j] = motion.position(j, t);
    s.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
    ++c.steps;
  };
  // Conservative advancement over [from, to]: from each checked time the arm may move by its
  // distance lower bound (at least the tolerance) before the next. False at a contact. Two links
  // close at up to twice the speed of one point, so with self-collision the least step is half the
  // tolerance: no contact deeper than the tolerance falls between two checks either way.
  const double floor = s.self_pairs.empty() ? c.tolerance : 0.5 * c.tolerance;
  // Measuring through a contact, the step is also a tenth of the depth (kContactDepthStep): the arm
  // point's depth changes by at most the step's travel, so the deepest contact is reported within
  // 10 % (or the floor) of the true one, without stepping through a deep contact at the tolerance
  // (thousands of steps).
  auto advance = [&](double from, double to) {
    for (double t = from;;) {
      pose_at(t);
      double depth = 0.0;
      if (measure_clearance) {
        const PoseClearance pc = checker_->clearance(arm_view);
        if (pc.clearance < c.min_clearance) {
          c.min_clearance = pc.clearance;
          c.min_clearance_time = t;
        }
        depth = std::max(0.0, -pc.clearance);
      }
      if (checker_->in_collision(arm_view)) {
        if (!c.first_contact_time) c.first_contact_time = t;
        c.collision_free = false;
        if (!measure_clearance) return false;
      }
      if (t >= to) return c.collision_free;
      if (c.speed_bound <= 0.0) {  // the arm does not move: the first pose is every pose
        t = to;
        continue;
      }
      const double clearance = checker_->distance_lower_bound(arm_view);
      t = std::min(to, t + std::max({clearance, floor, kContactDepthStep * depth}) / c.speed_bound);
    }
  };
  const std::span<const Aabb> boxes = checker_->contact_bounds();
  if (measure_clearance || boxes.empty() || c.speed_bound <= 0.0) {
    advance(0.0, duration);
    return c;
  }

  // In bulk: at every time sample, G_k = the smallest gap between a link segment's bounding box and
  // a contact box (grown by the largest link radius) (a lower bound on how far any link is from contact). Between samples k-1 and k no
  // point moves faster than the speed bound V, so at time t a link is at least
  // max(G_(k-1) - V (t - t_(k-1)), G_k - V (t_k - t)) from contact, which stays positive over the
  // whole interval when G_(k-1) + G_k > V (t_k - t_(k-1)). Only the intervals that fail this are
  // advanced through step by step, with the guarantee of the sequential check.
  constexpr double kMargin = 1e-6;  // mm: far above the rounding of the gaps and of V h
  // The sample times follow T with a free duration.
  const std::size_t m = sample_times().size();
  auto time_at = [&](std::size_t k) { return motion_->sample_time(k, g); };
  JointBatch qb;
  ArmBatch ab;
  alignas(64) double gap[kBatchSamples];
  double previous_gap = 0.0;
  for (std::size_t first = 0; first < m; first += kBatchSamples) {
    const std::size_t count = std::min(kBatchSamples, m - first);
    sample_block(g, first, count, qb);
    s.robot.arm_points(qb, ab);
    // Squared gaps, the smallest over links and boxes, as vector loops across samples.
    for (std::size_t k = 0; k < kBatchSamples; ++k) gap[k] = std::numeric_limits<double>::infinity();
    for (const LinkCapsule& link : capsules_)
      for (const Aabb& box : boxes) {
        const double lx = box.lo.x(), ly = box.lo.y(), lz = box.lo.z();
        const double hx = box.hi.x(), hy = box.hi.y(), hz = box.hi.z();
        const double *ax = ab.x[link.a], *bx = ab.x[link.b], *ay = ab.y[link.a], *by = ab.y[link.b];
        const double *az = ab.z[link.a], *bz = ab.z[link.b];
        for (std::size_t k = 0; k < kBatchSamples; ++k) {
          const double dx = std::max(0.0, std::max(lx - std::max(ax[k], bx[k]), std::min(ax[k], bx[k]) - hx));
          const double dy = std::max(0.0, std::max(ly - std::max(ay[k], by[k]), std::min(ay[k], by[k]) - hy));
          const double dz = std::max(0.0, std::max(lz - std::max(az[k], bz[k]), std::min(az[k], bz[k]) - hz));
          gap[k] = std::min(gap[k], dx * dx + dy * dy + dz * dz);
        }
      }
    for (std::size_t k = 0; k < count; ++k) gap[k] = std::sqrt(gap[k]);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = first + k;
      if (i > 0 && !(previous_gap + gap[k] - kMargin > c.speed_bound * (time_at(i) - time_at(i - 1))) &&
          !advance(time_at(i - 1), time_at(i)))
        return c;
      previous_gap = gap[k];
    }
  }
  return c;
}

}  // namespace sextic
