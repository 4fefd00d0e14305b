#pragma once
// Exact collision checking with FCL: each link is a capsule (the link radius around its segment, or
// the robot's own capsules; a radius of 0 is a plain segment) tested against the obstacles' true shapes. Pairs whose bounding
// boxes are apart are rejected first (per sample, and per block of samples in first_collision());
// FCL's narrow phase (libccd GJK) decides the rest. Clearances are the exact signed distance (less
// the link radius) from the shapes' distance functions: apart it agrees with FCL's GJK distance to
// GJK's tolerance at a fraction of the cost; in contact it is minus the depth of the link's deepest
// point, which FCL 0.7 cannot give safely (its EPA can abort on an assertion). A sphere (a link whose
// two ends are one point) needs no GJK: its hit test is its closed-form distance <= 0, and with up
// to 64 obstacles all the robot's spheres are tested, and measured, at once in vector loops
// (src/collision/sphere_kernels.hpp), with the scalar functions' values to the bit.

#include <memory>

#include "sextic/collision/checker.hpp"

namespace sextic {

class FclChecker final : public CollisionChecker {
 public:
  explicit FclChecker(const World& world);
  ~FclChecker() override;
  FclChecker(const FclChecker&) = delete;
  FclChecker& operator=(const FclChecker&) = delete;

  std::string_view name() const noexcept override { return "fcl"; }
  ClearanceMeasure measure() const noexcept override { return ClearanceMeasure::exact; }
  bool in_collision(std::span<const Vec3> arm) const override;
  double clearance_lower_bound(std::span<const Vec3> arm) const override;
  std::size_t first_collision(const ArmBatch& batch) const override;
  PoseClearance clearance(std::span<const Vec3> arm) const override;
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override;
  double distance_lower_bound(std::span<const Vec3> arm) const override;
  // Each link's distance bound over its own speed.
  double time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const override;
  // Only when every link is a sphere: their contact is decided by the distance the bound uses;
  // a capsule's by FCL's GJK, which agrees with it only to its tolerance.
  bool time_bound_clears_contact() const override;
  // The same, given obstacles: a sphere's contact is its clearance <= 0.
  bool clearance_decides_contact() const override;
  double link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const override;
  std::span<const Aabb> contact_bounds() const override { return contact_bounds_; }

  // Signed distance (mm) between one link segment (with the radius of radius group `group`, see
  // ArmLinks; the link radius for the polyline) and all obstacles.
  // The link's exact distance to the nearest obstacle, or `cutoff` when none is nearer (then
  // `obstacle` is left as it was).
  double segment_distance(const Vec3& a, const Vec3& b, int* obstacle = nullptr, std::size_t group = 0,
                          double cutoff = std::numeric_limits<double>::infinity()) const;

  // Its entry for the checker registry (added by register_backends()).
  static CheckerEntry registry_entry();

 private:
  // FCL's narrow phase for one link capsule and one obstacle.
  bool link_hits(const Vec3& a, const Vec3& b, std::size_t obstacle, double radius) const;
  // Whether any of the robot's spheres touches an obstacle (Impl::Spheres).
  bool spheres_hit(std::span<const Vec3> arm) const;
  // least[k] = the exact distance of sphere k (Impl::Spheres) to the nearest obstacle; the values
  // this thread remembered, for the same centres by a set of the same spheres and obstacles, again
  // (SphereSet::least_reusing()).
  void sphere_distances(std::span<const Vec3> arm, std::span<double> least, bool remember) const;
  // The obstacle segment_distance() names for sphere k at that distance.
  int nearest_obstacle(std::span<const Vec3> arm, std::size_t sphere, double distance) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Aabb> contact_bounds_;  // each obstacle's bounds grown by the largest link radius
};

}  // namespace sextic
