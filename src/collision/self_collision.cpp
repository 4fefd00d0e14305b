#include "sextic/collision/self_collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sextic {

SegmentPairDistance segment_pair_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // Minimize |a0 + s u - b0 - t v|^2 over the unit square: the unconstrained optimum in s clamped,
  // t from it clamped, then s again from the clamped t (exact for this convex quadratic).
  const Vec3 u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double uu = u.squaredNorm(), vv = v.squaredNorm(), uv = u.dot(v), uw = u.dot(w), vw = v.dot(w);
  double s = 0.0, t = 0.0;
  if (uu <= 0.0 && vv <= 0.0) {
    // two points
  } else if (uu <= 0.0) {
    t = std::clamp(vw / vv, 0.0, 1.0);
  } else if (vv <= 0.0) {
    s = std::clamp(-uw / uu, 0.0, 1.0);
  } else {
    const double denominator = uu * vv - uv * uv;  // >= 0; 0 when parallel
    s = denominator > 1e-12 * uu * vv ? std::clamp((uv * vw - vv * uw) / denominator, 0.0, 1.0) : 0.0;
    t = (uv * s + vw) / vv;
    if (t < 0.0) {
      t = 0.0;
      s = std::clamp(-uw / uu, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = std::clamp((uv - uw) / uu, 0.0, 1.0);
    }
  }
  return {(w + s * u - t * v).norm(), s, t};
}

SelfCollisionChecker::SelfCollisionChecker(std::unique_ptr<CollisionChecker> inner, const World& world)
    : inner_(std::move(inner)), capsules_(world.capsules), pairs_(world.self_pairs) {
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

std::size_t SelfCollisionChecker::first_collision(const ArmBatch& batch) const {
  std::size_t first = inner_->first_collision(batch);
  for (const CapsulePair& p : pairs_) {
    if (first == 0) break;
    const LinkCapsule& a = capsules_[p[0]];
    const LinkCapsule& b = capsules_[p[1]];
    const double reach = a.radius + b.radius;
    // Links whose boxes over the block stay apart by more than both radii never touch in it.
    if (!link_bounds(batch, a.a, a.b, reach).overlaps(link_bounds(batch, b.a, b.b, 0.0))) continue;
    for (std::size_t k = 0; k < first; ++k) {
      const double d = segment_pair_distance(batch.point(a.a, k), batch.point(a.b, k), batch.point(b.a, k),
                                             batch.point(b.b, k))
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
