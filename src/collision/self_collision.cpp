#include "sextic/collision/self_collision.hpp"

#include "support/vector_versions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sextic {

namespace {

// Which lanes [0, lanes) of a block may hold a contact of two capsules: every point of a segment is
// within half its length of its midpoint, so segments whose midpoints are more than half their
// lengths plus `reach` apart stay more than `reach` apart. In vector loops without division, so
// that only the lanes left get the exact distance (the verdict stays the exact test's). With
// sums instead of midpoints: |(a0 + a1) - (b0 + b1)| > |a1 - a0| + |b1 - b0| + 2 reach. The
// factor 1 + 1e-9 on the squared limit and 1e-6 mm on the limit cover the rounding of these few
// operations (relative to the limit, and to the coordinates, for near-points of radius 0).
[[gnu::always_inline]] inline void may_touch_body(const ArmBatch& batch, const LinkCapsule& a, const LinkCapsule& b,
                                                  double reach, std::size_t lanes, double* near) {
  const double *ax0 = batch.x[a.a], *ay0 = batch.y[a.a], *az0 = batch.z[a.a];
  const double *ax1 = batch.x[a.b], *ay1 = batch.y[a.b], *az1 = batch.z[a.b];
  const double *bx0 = batch.x[b.a], *by0 = batch.y[b.a], *bz0 = batch.z[b.a];
  const double *bx1 = batch.x[b.b], *by1 = batch.y[b.b], *bz1 = batch.z[b.b];
  for (std::size_t k = 0; k < lanes; ++k) {
    const double ux = ax1[k] - ax0[k], uy = ay1[k] - ay0[k], uz = az1[k] - az0[k];
    const double vx = bx1[k] - bx0[k], vy = by1[k] - by0[k], vz = bz1[k] - bz0[k];
    const double dx = (ax0[k] + ax1[k]) - (bx0[k] + bx1[k]), dy = (ay0[k] + ay1[k]) - (by0[k] + by1[k]),
                 dz = (az0[k] + az1[k]) - (bz0[k] + bz1[k]);
    const double limit =
        std::sqrt(ux * ux + uy * uy + uz * uz) + std::sqrt(vx * vx + vy * vy + vz * vz) + 2.0 * reach + 1e-6;
    near[k] = dx * dx + dy * dy + dz * dz <= limit * limit * (1.0 + 1e-9) ? 1.0 : 0.0;
  }
}

using MayTouch = void (*)(const ArmBatch&, const LinkCapsule&, const LinkCapsule&, double, std::size_t, double*);

void may_touch_baseline(const ArmBatch& batch, const LinkCapsule& a, const LinkCapsule& b, double reach,
                        std::size_t lanes, double* near) {
  may_touch_body(batch, a, b, reach, lanes, near);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void may_touch_avx2(const ArmBatch& batch, const LinkCapsule& a,
                                                              const LinkCapsule& b, double reach, std::size_t lanes,
                                                              double* near) {
  may_touch_body(batch, a, b, reach, lanes, near);
}
__attribute__((target("arch=x86-64-v4"))) void may_touch_avx512(const ArmBatch& batch, const LinkCapsule& a,
                                                                const LinkCapsule& b, double reach, std::size_t lanes,
                                                                double* near) {
  may_touch_body(batch, a, b, reach, lanes, near);
}
#endif

MayTouch may_touch_version() { return SEXTIC_PICK_VERSION(may_touch); }

}  // namespace

SelfCollisionChecker::SelfCollisionChecker(std::unique_ptr<CollisionChecker> inner, const World& world)
    : inner_(std::move(inner)), capsules_(world.capsules), pairs_(world.self_pairs), may_touch_(may_touch_version()) {
  for (const CapsulePair& p : pairs_)
    if (p[0] >= capsules_.size() || p[1] >= capsules_.size() || p[0] == p[1])
      throw std::invalid_argument("a self-collision pair names no capsule of the arm");
}

PoseClearance SelfCollisionChecker::self_clearance(std::span<const Vec3> arm) const {
  PoseClearance best;
  for (const CapsulePair& p : pairs_) {
    const LinkCapsule& a = capsules_[p[0]];
    const LinkCapsule& b = capsules_[p[1]];
    const double gap = segment_pair_distance(arm[a.a], arm[a.b], arm[b.a], arm[b.b]).distance - a.radius - b.radius;
    if (gap < best.clearance) best = {gap, static_cast<int>(p[0]), -1, static_cast<int>(p[1])};
  }
  return best;
}

bool SelfCollisionChecker::in_collision(std::span<const Vec3> arm) const {
  return inner_->in_collision(arm) || self_clearance(arm).clearance <= 0.0;
}

PoseClearance SelfCollisionChecker::clearance(std::span<const Vec3> arm) const {
  const PoseClearance obstacles = inner_->clearance(arm);
  const PoseClearance self = self_clearance(arm);
  return self.clearance < obstacles.clearance ? self : obstacles;
}

PoseClearance SelfCollisionChecker::clearance_below(std::span<const Vec3> arm, double cutoff) const {
  const PoseClearance obstacles = inner_->clearance_below(arm, cutoff);
  const PoseClearance self = self_clearance(arm);
  return self.clearance < obstacles.clearance ? self : obstacles;
}

double SelfCollisionChecker::clearance_lower_bound(std::span<const Vec3> arm) const {
  return std::min(inner_->clearance_lower_bound(arm), self_clearance(arm).clearance);
}

double SelfCollisionChecker::distance_lower_bound(std::span<const Vec3> arm) const {
  const double self = self_clearance(arm).clearance;
  // The segment distance is exact to rounding; the margin keeps it a bound.
  return std::min(inner_->distance_lower_bound(arm), 0.5 * self - 1e-6);
}

double SelfCollisionChecker::time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const {
  double best = inner_->time_lower_bound(arm, speeds);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const double rate = p < speeds.pair.size() ? speeds.pair[p] : 2.0 * speeds.any_point;
    if (!(rate > 0.0)) continue;  // the two links move as one body: their gap does not change
    const LinkCapsule& a = capsules_[pairs_[p][0]];
    const LinkCapsule& b = capsules_[pairs_[p][1]];
    const Vec3 &a0 = arm[a.a], &a1 = arm[a.b], &b0 = arm[b.a], &b1 = arm[b.b];
    // A pair whose midpoints are too far apart to come within reach before `best` needs no exact
    // distance.
    const double reach = rate * best + a.radius + b.radius;
    if (segment_pair_distance_lower_bound(a0, a1, b0, b1) > reach + 1e-6) continue;
    // The segment distance is exact to rounding; the margin keeps it a bound.
    const double gap = segment_pair_distance(a0, a1, b0, b1).distance - a.radius - b.radius - 1e-6;
    best = std::min(best, time_to_cover(gap, rate));
  }
  return best;
}

std::size_t SelfCollisionChecker::first_collision(const ArmBatch& batch) const {
  std::size_t first = inner_->first_collision(batch);
  for (const CapsulePair& p : pairs_) {
    if (first == 0) break;
    const LinkCapsule& a = capsules_[p[0]];
    const LinkCapsule& b = capsules_[p[1]];
    const double reach = a.radius + b.radius;
    // Links whose boxes over the block stay apart by more than both radii never touch in it.
    if (!link_bounds(batch, a.a, a.b, reach).overlaps(link_bounds(batch, b.a, b.b, 0.0))) continue;
    // Lanes up to the earliest hit so far, in whole vectors (filler lanes are finite poses).
    alignas(64) double near[kBatchSamples];
    may_touch_(batch, a, b, reach, vector_lanes(first), near);
    for (std::size_t k = 0; k < first; ++k) {
      if (near[k] == 0.0) continue;
      const double d =
          segment_pair_distance(batch.point(a.a, k), batch.point(a.b, k), batch.point(b.a, k), batch.point(b.b, k))
              .distance;
      if (d - a.radius - b.radius <= 0.0) {  // self_clearance()'s expression: the same verdict
        first = k;
        break;
      }
    }
  }
  return first;
}

}  // namespace sextic
