#include "sextic/collision/self_collision.hpp"

#include "support/vector_versions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sextic/model/obstacle_tree.hpp"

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
  std::vector<std::string> names;
  for (const LinkCapsule& c : capsules_) {
    auto it = std::find(names.begin(), names.end(), c.link);
    group_of_.push_back(static_cast<std::size_t>(it - names.begin()));
    if (it == names.end()) names.push_back(c.link);
  }
  groups_ = names.size();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t g0 = std::min(group_of_[pairs_[p][0]], group_of_[pairs_[p][1]]);
    const std::size_t g1 = std::max(group_of_[pairs_[p][0]], group_of_[pairs_[p][1]]);
    auto it = std::find_if(blocks_.begin(), blocks_.end(), [&](const Block& b) { return b.g0 == g0 && b.g1 == g1; });
    if (it == blocks_.end()) it = blocks_.insert(blocks_.end(), Block{g0, g1, {}});
    it->pairs.push_back(p);
  }
}

void SelfCollisionChecker::group_boxes(std::span<const Vec3> arm, std::vector<Aabb>& boxes) const {
  const double inf = std::numeric_limits<double>::infinity();
  boxes.assign(groups_, Aabb{Vec3::Constant(inf), Vec3::Constant(-inf)});
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    const LinkCapsule& k = capsules_[c];
    Aabb& box = boxes[group_of_[c]];
    box.lo = box.lo.cwiseMin((arm[k.a].cwiseMin(arm[k.b]).array() - k.radius).matrix());
    box.hi = box.hi.cwiseMax((arm[k.a].cwiseMax(arm[k.b]).array() + k.radius).matrix());
  }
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
  if (inner_->in_collision(arm)) return true;
  // self_clearance(arm).clearance <= 0, block by block up to the first contact: two links whose
  // boxes (grown by the radii) are apart hold no pair in contact; within a block, a pair whose
  // midpoint bound (a lower bound on the segments' distance, to rounding) leaves room for both
  // radii cannot be in contact either. The rest get the exact distance: the verdict is the exact
  // test's.
  thread_local std::vector<Aabb> boxes;
  group_boxes(arm, boxes);
  for (const Block& block : blocks_) {
    if (ObstacleTree::gap(boxes[block.g0], boxes[block.g1]) > 1e-6) continue;
    for (const std::size_t index : block.pairs) {
      const CapsulePair& p = pairs_[index];
      const LinkCapsule& a = capsules_[p[0]];
      const LinkCapsule& b = capsules_[p[1]];
      const Vec3 &a0 = arm[a.a], &a1 = arm[a.b], &b0 = arm[b.a], &b1 = arm[b.b];
      if (segment_pair_distance_lower_bound(a0, a1, b0, b1) - a.radius - b.radius > 1e-6) continue;
      if (segment_pair_distance(a0, a1, b0, b1).distance - a.radius - b.radius <= 0.0) return true;
    }
  }
  return false;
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
  // The least time over the pairs, whatever their order (a minimum), so block by block: two links
  // whose boxes (grown by the radii) are farther apart than their fastest pair covers before `best`
  // hold no pair that could lower it.
  thread_local std::vector<Aabb> boxes;
  group_boxes(arm, boxes);
  auto rate_of = [&](std::size_t p) { return p < speeds.pair.size() ? speeds.pair[p] : 2.0 * speeds.any_point; };
  for (const Block& block : blocks_) {
    double fastest = 0.0;
    for (const std::size_t p : block.pairs) fastest = std::max(fastest, rate_of(p));
    if (!(fastest > 0.0)) continue;
    if (ObstacleTree::gap(boxes[block.g0], boxes[block.g1]) > fastest * best + 1e-6) continue;
    for (const std::size_t p : block.pairs) {
      const double rate = rate_of(p);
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
