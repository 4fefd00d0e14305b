#include "sextic/collision/self_collision.hpp"

#include "collision/sphere_kernels.hpp"
#include "support/vector_versions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sextic/model/obstacle_tree.hpp"
#include "sextic/model/robot.hpp"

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
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    members_.push_back({static_cast<std::uint32_t>(capsules_[c].a), static_cast<std::uint32_t>(capsules_[c].b),
                        static_cast<std::uint32_t>(group_of_[c]), capsules_[c].radius});
    const bool sphere = capsules_[c].a == capsules_[c].b;
    sphere_of_.push_back(sphere ? static_cast<std::int32_t>(sphere_point_.size()) : -1);
    if (sphere) {
      sphere_point_.push_back(static_cast<std::uint32_t>(capsules_[c].a));
      sphere_radius_.push_back(capsules_[c].radius);
    }
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t g0 = std::min(group_of_[pairs_[p][0]], group_of_[pairs_[p][1]]);
    const std::size_t g1 = std::max(group_of_[pairs_[p][0]], group_of_[pairs_[p][1]]);
    auto it = std::find_if(blocks_.begin(), blocks_.end(), [&](const Block& b) { return b.g0 == g0 && b.g1 == g1; });
    if (it == blocks_.end()) it = blocks_.insert(blocks_.end(), Block{g0, g1, {}, {}, {}, {}});
    it->pairs.push_back(p);
    const LinkCapsule& a = capsules_[pairs_[p][0]];
    const LinkCapsule& b = capsules_[pairs_[p][1]];
    // Two spheres, when all the robot's spheres fit the arrays the loops gather them into.
    if (a.a == a.b && b.a == b.b && sphere_point_.size() <= kMaxArmPoints) {
      it->slot.push_back(static_cast<std::int32_t>(it->spheres.pair.size()));
      it->spheres.pair.push_back(p);
      it->spheres.reach.push_back(a.radius + b.radius);
    } else {
      it->slot.push_back(-1);
      it->others.push_back(p);
    }
  }
  // Rows: runs of a block's sphere pairs with one first sphere and side-by-side second ones (the
  // pairs come capsule by capsule, so a spherized link's spheres against another link's form one;
  // spheres listed out of order make rows of one pair, slower but the same).
  for (Block& block : blocks_) {
    Block::Spheres& spheres = block.spheres;
    for (std::size_t k = 0; k < spheres.pair.size(); ++k) {
      const auto centre = static_cast<std::uint32_t>(sphere_of_[pairs_[spheres.pair[k]][0]]);
      const auto other = static_cast<std::uint32_t>(sphere_of_[pairs_[spheres.pair[k]][1]]);
      if (!spheres.rows.empty() && spheres.rows.back().centre == centre &&
          spheres.rows.back().first + spheres.rows.back().count == other && spheres.rows.back().count < kMaxBlockSpheres)
        ++spheres.rows.back().count;
      else
        spheres.rows.push_back({centre, other, 1, static_cast<std::uint32_t>(k)});
    }
  }
}

namespace {
// The robot's spheres' centres side by side (by sphere number), gathered when first needed. A
// non-finite one keeps its pairs through the filters, and the exact test decides them.
struct Centres : sphere_kernels::Centres {
  bool gathered = false;
  void gather_once(std::span<const Vec3> arm, std::span<const std::uint32_t> point) {
    if (!gathered) gather(arm, point);
    gathered = true;
  }
};
}  // namespace

void SelfCollisionChecker::group_boxes(std::span<const Vec3> arm, std::vector<Aabb>& boxes) const {
  const double inf = std::numeric_limits<double>::infinity();
  boxes.assign(groups_, Aabb{Vec3::Constant(inf), Vec3::Constant(-inf)});
  // Coordinate by coordinate on the compact members_ (a sphere's two ends are one point, so its
  // min and max of the ends are that point: the same values).
  for (const Member& m : members_) {
    Aabb& box = boxes[m.group];
    const Vec3 &p = arm[m.a], &q = arm[m.b];
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = std::min(p[axis], q[axis]) - m.radius, hi = std::max(p[axis], q[axis]) + m.radius;
      box.lo[axis] = std::min(box.lo[axis], lo);
      box.hi[axis] = std::max(box.hi[axis], hi);
    }
  }
}

PoseClearance SelfCollisionChecker::self_clearance(std::span<const Vec3> arm) const {
  return self_clearance_below(arm, std::numeric_limits<double>::infinity());
}

PoseClearance SelfCollisionChecker::self_clearance_below(std::span<const Vec3> arm, double cutoff) const {
  // The gaps of the pairs that may lie below the cutoff, the spheres' rows from the vector loop
  // (the scalar expression's bits), and the least of them, the first in pair order of equals. A pair
  // left out has a gap of at least the cutoff, so it could never be the least below it: the
  // result is self_clearance()'s whenever that is below the cutoff. Left out, with margins far
  // above the rounding: two links whose boxes (grown by the radii) are farther apart than the
  // cutoff (or apart at all, for a cutoff below 0), sphere pairs whose centres are farther apart
  // than their radii plus the cutoff, and other pairs whose midpoint bound leaves room for it.
  const double inf = std::numeric_limits<double>::infinity();
  // The least gap computed, the lowest pair index among equals, as one scan of every pair in pair
  // order would find it (the pairs left out count as infinitely far, which is never below).
  PoseClearance best;
  std::size_t best_pair = SIZE_MAX;
  auto consider = [&](std::size_t p, double gap) {
    if (gap < best.clearance || (best_pair != SIZE_MAX && gap == best.clearance && p < best_pair)) {
      best = {gap, static_cast<int>(pairs_[p][0]), -1, static_cast<int>(pairs_[p][1])};
      best_pair = p;
    }
  };
  thread_local std::vector<Aabb> boxes;
  const bool bounded = cutoff < inf;
  if (bounded) group_boxes(arm, boxes);
  const auto& kernels = sphere_kernels::kernels();
  Centres c;
  alignas(64) std::array<double, kMaxBlockSpheres> row_gap, reach;
  alignas(64) std::array<std::int64_t, kMaxBlockSpheres> near;
  for (const Block& block : blocks_) {
    // (Boxes that overlap bound nothing: a pair's overlap can be deeper than theirs.)
    if (bounded && ObstacleTree::gap(boxes[block.g0], boxes[block.g1]) > std::max(cutoff, 0.0) + 1e-6) continue;
    const Block::Spheres& spheres = block.spheres;
    if (!spheres.rows.empty()) c.gather_once(arm, sphere_point_);
    for (const Block::Spheres::Row& row : spheres.rows) {
      const double* x = c.x.data() + row.first;
      const double* y = c.y.data() + row.first;
      const double* z = c.z.data() + row.first;
      if (bounded) {
        // Within the radii plus the cutoff (none below 0: a pair it would leave gets the exact gap).
        for (std::size_t k = 0; k < row.count; ++k) reach[k] = std::max(spheres.reach[row.at + k] + cutoff, 0.0);
        const double centre[3] = {c.x[row.centre], c.y[row.centre], c.z[row.centre]};
        if (!kernels.row_within(centre, x, y, z, reach.data(), row.count, near.data())) continue;
      }
      const double centre[4] = {c.x[row.centre], c.y[row.centre], c.z[row.centre], sphere_radius_[row.centre]};
      kernels.row_gaps(centre, x, y, z, sphere_radius_.data() + row.first, row.count, row_gap.data());
      for (std::size_t k = 0; k < row.count; ++k) consider(spheres.pair[row.at + k], row_gap[k]);
    }
    for (const std::size_t index : block.others) {
      const LinkCapsule& a = capsules_[pairs_[index][0]];
      const LinkCapsule& b = capsules_[pairs_[index][1]];
      if (bounded && segment_pair_distance_lower_bound(arm[a.a], arm[a.b], arm[b.a], arm[b.b]) - a.radius -
                             b.radius >
                         cutoff + 1e-6)
        continue;
      consider(index, segment_pair_distance(arm[a.a], arm[a.b], arm[b.a], arm[b.b]).distance - a.radius - b.radius);
    }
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
  // Pairs of spheres (both links' ends one point each, as a spherized robot's) go through a vector
  // loop first (sphere_kernels: centres within the two radii), the rest through the midpoint bound.
  thread_local std::vector<Aabb> boxes;
  group_boxes(arm, boxes);
  alignas(64) std::array<std::int64_t, kMaxBlockSpheres> near;
  const auto& kernels = sphere_kernels::kernels();
  auto touch = [&](std::size_t index) {
    const CapsulePair& p = pairs_[index];
    const LinkCapsule& a = capsules_[p[0]];
    const LinkCapsule& b = capsules_[p[1]];
    return segment_pair_distance(arm[a.a], arm[a.b], arm[b.a], arm[b.b]).distance - a.radius - b.radius <= 0.0;
  };
  Centres c;
  for (const Block& block : blocks_) {
    if (ObstacleTree::gap(boxes[block.g0], boxes[block.g1]) > 1e-6) continue;
    const Block::Spheres& spheres = block.spheres;
    if (!spheres.rows.empty()) c.gather_once(arm, sphere_point_);
    for (const Block::Spheres::Row& row : spheres.rows) {
      const double centre[3] = {c.x[row.centre], c.y[row.centre], c.z[row.centre]};
      if (!kernels.row_within(centre, c.x.data() + row.first, c.y.data() + row.first, c.z.data() + row.first,
                              spheres.reach.data() + row.at, row.count, near.data()))
        continue;
      for (std::size_t k = 0; k < row.count; ++k)
        if (near[k] != 0 && touch(spheres.pair[row.at + k])) return true;
    }
    for (const std::size_t index : block.others) {
      const CapsulePair& p = pairs_[index];
      const LinkCapsule& a = capsules_[p[0]];
      const LinkCapsule& b = capsules_[p[1]];
      if (segment_pair_distance_lower_bound(arm[a.a], arm[a.b], arm[b.a], arm[b.b]) - a.radius - b.radius > 1e-6)
        continue;
      if (touch(index)) return true;
    }
  }
  return false;
}

// The pairs matter only below the obstacles' clearance (a tie keeps the obstacles').
PoseClearance SelfCollisionChecker::clearance(std::span<const Vec3> arm) const {
  const PoseClearance obstacles = inner_->clearance(arm);
  const PoseClearance self = self_clearance_below(arm, obstacles.clearance);
  return self.clearance < obstacles.clearance ? self : obstacles;
}

PoseClearance SelfCollisionChecker::clearance_below(std::span<const Vec3> arm, double cutoff) const {
  // Neither part matters at or above the cutoff (the obstacles' value may then be above their least).
  const PoseClearance obstacles = inner_->clearance_below(arm, cutoff);
  const PoseClearance self = self_clearance_below(arm, std::min(cutoff, obstacles.clearance));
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
  const auto& kernels = sphere_kernels::kernels();
  thread_local std::vector<double> reach_at_start;
  thread_local std::vector<std::int64_t> near;
  Centres c;
  for (const Block& block : blocks_) {
    double fastest = 0.0;
    for (const std::size_t p : block.pairs) fastest = std::max(fastest, rate_of(p));
    if (!(fastest > 0.0)) continue;
    if (ObstacleTree::gap(boxes[block.g0], boxes[block.g1]) > fastest * best + 1e-6) continue;
    // The block's sphere pairs that might lower `best` as it is now (within their reach, with 1e-3 mm
    // to spare), in a vector loop: `best` only falls along the block, so a pair it drops would fail
    // the midpoint bound below as well, and the rest go through the loop below unchanged.
    const Block::Spheres& spheres = block.spheres;
    const bool filtered = std::isfinite(best) && !spheres.pair.empty();
    if (filtered) {
      c.gather_once(arm, sphere_point_);
      reach_at_start.resize(spheres.pair.size());
      near.resize(spheres.pair.size());
      for (std::size_t k = 0; k < spheres.pair.size(); ++k)
        reach_at_start[k] = rate_of(spheres.pair[k]) * best + spheres.reach[k] + 1e-3;
      bool any = false;
      for (const Block::Spheres::Row& row : spheres.rows) {
        const double centre[3] = {c.x[row.centre], c.y[row.centre], c.z[row.centre]};
        any = kernels.row_within(centre, c.x.data() + row.first, c.y.data() + row.first, c.z.data() + row.first,
                                 reach_at_start.data() + row.at, row.count, near.data() + row.at) ||
              any;
      }
      if (!any && block.others.empty()) continue;
    }
    for (std::size_t n = 0; n < block.pairs.size(); ++n) {
      const std::size_t p = block.pairs[n];
      if (filtered && block.slot[n] >= 0 && near[static_cast<std::size_t>(block.slot[n])] == 0) continue;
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
