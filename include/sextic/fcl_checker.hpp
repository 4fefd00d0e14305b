#pragma once
// Exact collision checking with FCL: each link is a capsule (the link radius around its segment; a
// radius of 0 is a plain segment) tested against the obstacles' true shapes. Obstacles sit in an
// FCL dynamic AABB tree, so a query visits only the obstacles whose boxes are near. Hit tests and
// distances between separated shapes come from libccd's GJK (accurate to about 1e-4 mm). For a link
// in contact the clearance is the depth of its deepest point (exact signed distance, less the link
// radius): FCL 0.7's EPA, which would give the penetration depth, can abort on an assertion.

#include <memory>

#include "sextic/collision.hpp"

namespace sextic {

class FclChecker final : public CollisionChecker {
 public:
  explicit FclChecker(const World& world);
  ~FclChecker() override;
  FclChecker(const FclChecker&) = delete;
  FclChecker& operator=(const FclChecker&) = delete;

  std::string_view name() const noexcept override { return "fcl"; }
  bool in_collision(std::span<const Vec3> arm) const override;
  double clearance_lower_bound(std::span<const Vec3> arm) const override;
  std::size_t first_collision(const ArmBatch& batch) const override;
  PoseClearance clearance(std::span<const Vec3> arm) const override;
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override;
  double distance_lower_bound(std::span<const Vec3> arm) const override;

  // Signed distance (mm) between one link segment (with the link radius) and all obstacles.
  double segment_distance(const Vec3& a, const Vec3& b, int* obstacle = nullptr) const;

 private:
  // FCL's narrow phase for one link capsule and one obstacle.
  bool link_hits(const Vec3& a, const Vec3& b, std::size_t obstacle) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sextic
