#pragma once
// Self-collision: the arm's capsules tested against each other, pair by pair (World::self_pairs),
// added to any checker's obstacle test. The capsule–capsule test is exact (the distance between two
// segments, less both radii) whatever the checker, so the measure is the same for every checker.

#include <cstdint>
#include <memory>
#include <vector>

#include "sextic/collision/checker.hpp"
#include "sextic/model/segment_distance.hpp"

namespace sextic {

class SelfCollisionChecker final : public CollisionChecker {
 public:
  // `inner` tests the obstacles; world.capsules and world.self_pairs give the pairs. Throws
  // std::invalid_argument for a pair that names no capsule.
  SelfCollisionChecker(std::unique_ptr<CollisionChecker> inner, const World& world);

  std::string_view name() const noexcept override { return inner_->name(); }
  // The capsule pairs are measured exactly, so the obstacles' measure is the whole's.
  ClearanceMeasure measure() const noexcept override { return inner_->measure(); }
  bool in_collision(std::span<const Vec3> arm) const override;
  PoseClearance clearance(std::span<const Vec3> arm) const override;
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override;
  double clearance_lower_bound(std::span<const Vec3> arm) const override;
  // Two links close at up to twice the speed of one arm point, so the gap between them counts
  // half: certification's step (distance over the arm's speed bound) stays safe.
  double distance_lower_bound(std::span<const Vec3> arm) const override;
  // The obstacles' time and each pair's gap over its own rate (LinkSpeeds::pair).
  double time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const override;
  // The pairs' bound is their exact gap (less 1e-6 mm), or a lower bound on it.
  bool time_bound_clears_contact() const override { return inner_->time_bound_clears_contact(); }
  // A pair's contact is its exact gap <= 0, the gap its clearance reports.
  bool clearance_decides_contact() const override { return inner_->clearance_decides_contact(); }
  double link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const override {
    return inner_->link_distance_lower_bound(link, a, b);
  }
  // The obstacles' boxes: they bound the links' contacts with the obstacles only; the pairs'
  // contacts are anywhere, and callers that clear intervals with the boxes bound them themselves
  // (certification does, with the pairs' own gaps).
  std::span<const Aabb> contact_bounds() const override { return inner_->contact_bounds(); }
  std::size_t first_collision(const ArmBatch& batch) const override;

  // The least gap between the listed pairs (mm, less both radii; negative when they overlap),
  // with the pair as link and other_link.
  PoseClearance self_clearance(std::span<const Vec3> arm) const;
  // The same wherever that is below `cutoff`; otherwise a clearance of at least `cutoff` (+inf
  // when no pair's gap was measured). Cheaper: pairs that cannot be below it are not measured.
  PoseClearance self_clearance_below(std::span<const Vec3> arm, double cutoff) const;
  const CollisionChecker& inner() const noexcept { return *inner_; }

 private:
  std::unique_ptr<CollisionChecker> inner_;
  std::vector<LinkCapsule> capsules_;
  std::vector<CapsulePair> pairs_;
  // The capsules by the link they belong to (LinkCapsule::link), and the pairs by the two links
  // they join: a pose's per-link boxes clear a whole block of pairs at once (in_collision(),
  // time_lower_bound()), as for the spherized Panda's 59 spheres on 10 links.
  std::vector<std::size_t> group_of_;  // per capsule
  std::size_t groups_ = 0;
  // Per capsule, what group_boxes() reads, without the link's name.
  struct Member {
    std::uint32_t a = 0, b = 0, group = 0;
    double radius = 0.0;
  };
  std::vector<Member> members_;
  // The spheres (capsules whose two ends are one point), numbered in capsule order: each one's arm
  // point and radius, and each capsule's sphere number or -1.
  std::vector<std::uint32_t> sphere_point_;
  std::vector<double> sphere_radius_;
  std::vector<std::int32_t> sphere_of_;
  struct Block {
    std::size_t g0 = 0, g1 = 0;
    std::vector<std::size_t> pairs;  // indices into pairs_
    // The block's pairs of two spheres, as arrays for vector loops (in_collision(), time_lower_bound()),
    // and the others.
    struct Spheres {
      std::vector<std::size_t> pair;  // indices into pairs_
      std::vector<double> reach;      // the sum of the two radii
      // The same pairs as rows for the vector loops: sphere `centre` (a sphere number) against
      // spheres [first, first + count), pairs [at, at + count) of the lists above.
      struct Row {
        std::uint32_t centre = 0, first = 0, count = 0, at = 0;
      };
      std::vector<Row> rows;
    } spheres;
    std::vector<std::size_t> others;
    std::vector<std::int32_t> slot;  // per entry of `pairs`: its index in `spheres`, or -1
  };
  static constexpr std::size_t kMaxBlockSpheres = 256;  // the longest row
  std::vector<Block> blocks_;
  // Per group, the box of its capsules' ends grown by their radii, at `arm`.
  void group_boxes(std::span<const Vec3> arm, std::vector<Aabb>& boxes) const;
  // Which lanes of a block may hold a contact of two capsules (vector loops, in the instruction
  // set instruction_set() picks).
  void (*may_touch_)(const ArmBatch&, const LinkCapsule&, const LinkCapsule&, double, std::size_t, double*);
};

}  // namespace sextic
