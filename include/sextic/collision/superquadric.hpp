#pragma once
// The paper's collision test. A shape is written as a superquadric in its local frame,
//   sum_k (x_k / h_k)^(e_k) = 1,
// with exponents per shape: a box (8, 8, 8) with h = half side lengths (the paper's eq. 4), a sphere
// (2, 2, 2), a cylinder (2, 2, 8) with h = (r, r, length/2) (the paper's eq. 2 with m = 1, p = 4).
// A link is in collision when its segment meets that surface or lies inside it. The link radius r
// inflates every h_k by r, as the paper describes; capsules of several radii see one inflated copy
// of the shapes per radius.
//
// Substituting the segment p(s) = A + s (B - A) gives a sum of even powers of affine functions of s,
// hence a convex function: it has a value at most 1 on [0, 1] exactly when the segment meets the
// surface or an endpoint lies inside. The test finds its minimum by safeguarded Newton steps on the
// (monotone) derivative, which is exact and cheaper than computing all eight roots.
//
// The box and cylinder surfaces lie inside their shapes and cut edges and corners. The
// `superquadric_conservative` checker scales every h by the factor that makes the surface enclose
// the whole shape (3^(1/8) for a box, whose corner (1, 1, 1) gives 3 = s^8).

#include <array>
#include <string>
#include <vector>

#include "sextic/collision/checker.hpp"
#include "sextic/model/obstacle_tree.hpp"

namespace sextic {

class SuperquadricChecker final : public CollisionChecker {
 public:
  // conservative: scale every shape so that its superquadric encloses it.
  explicit SuperquadricChecker(const World& world, bool conservative = false);

  std::string_view name() const noexcept override { return name_; }
  bool in_collision(std::span<const Vec3> arm) const override;
  double clearance_lower_bound(std::span<const Vec3> arm) const override;
  PoseClearance clearance(std::span<const Vec3> arm) const override;
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override;
  double distance_lower_bound(std::span<const Vec3> arm) const override;
  // Each link's distance bound over its own speed.
  double time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const override;
  // Each link's distance there is to a box containing the surface in_collision() tests.
  bool time_bound_clears_contact() const override { return true; }
  double link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const override;
  std::span<const Aabb> contact_bounds() const override { return contact_bounds_; }
  std::size_t first_collision(const ArmBatch& batch) const override;

  // For one segment and one obstacle: the minimum over the segment of the inside-outside value
  // sum (x_k / h_k)^(e_k) (at most 1 means contact) and the segment parameter where it is reached.
  struct SegmentMinimum {
    double value = 0.0;
    double s = 0.0;
  };
  // `group` is the radius group of the link (ArmLinks; 0 for the polyline).
  SegmentMinimum segment_minimum(const Vec3& a, const Vec3& b, std::size_t obstacle, std::size_t group = 0) const;

  // The checker's clearance for one segment (mm, negative inside): at the segment's point deepest
  // in the level sets, one Newton step towards the surface, (F - 1) / |grad F|, with F = phi^(1/e)
  // for equal exponents e (exact along a face normal and for spheres) and F = phi otherwise (then
  // bounded below by minus the largest half-extent).
  double segment_clearance(const Vec3& a, const Vec3& b, std::size_t obstacle, std::size_t group = 0) const;

  // The factor by which the conservative variant scales a shape's half-extents.
  static double conservative_scale(const Obstacle& obstacle);

  // The superquadric the checker tests for one obstacle, sum |x_k / h_k|^(e_k) = 1 in the shape's
  // frame: its half-extents grown by `radius` (a link's) and scaled by conservative_scale() for the
  // conservative variant. For drawing it as the checker sees it.
  struct Surface {
    Vec3 half = Vec3::Zero();
    std::array<int, 3> exponent{};
  };
  static Surface surface(const Obstacle& obstacle, double radius, bool conservative);
  ClearanceMeasure measure() const noexcept override {
    return conservative_ ? ClearanceMeasure::conservative : ClearanceMeasure::approximate;
  }

 private:
  struct Shape {
    Vec3 center;
    Mat3 to_local;  // base -> local rotation
    Vec3 half;      // inflated, scaled half-extents
    Vec3 inv_half;
    std::array<int, 3> exponent;
    Obstacle bound;     // a shape containing the superquadric, for distance lower bounds
    Aabb world_bounds;  // of `bound`, in the base frame
  };
  bool segment_hits(const Vec3& a, const Vec3& b, const Shape& shape) const;
  // segment_hits() after its bounding-box test: the minimum of the inside-outside function.
  static bool segment_meets_surface(const Vec3& local_a, const Vec3& local_b, const Shape& shape);

  // The first collision of one link over a block with one shape (first_collision()'s body).
  void first_collision_with(const ArmBatch& batch, std::size_t a, std::size_t b, const Shape& shape,
                            std::size_t& first) const;
  // A lower bound on segment_clearance(a, b, shape): the bound clearance_below() prunes pairs with.
  static double pair_bound(const Vec3& a, const Vec3& b, const Shape& shape);

  // The shapes inflated by one radius, with their trees.
  struct ShapeSet {
    std::vector<Shape> shapes;
    // Over the cubes centre +- 2 |half|, which hold each shape's `bound` (the hit test and the
    // distance bound prune by them).
    ObstacleTree tree;
    // For clearance() and its bounds: the shapes of equal exponents (boxes, spheres) in cubes centre +- |half|, and
    // slope >= max |half| / min half over them. Their clearance is at least (r/R) d - r at distance
    // d from the centre (r, R: in- and circumradius), so a shape whose cube is `slope * c` away
    // cannot have a clearance below c > 0. Cylinders have no such bound and are always measured.
    ObstacleTree gauge_tree;
    std::vector<std::size_t> gauge_shapes;  // tree leaf -> shape index
    std::vector<std::size_t> other_shapes;
    double slope = 1.0;
  };
  // The clearance loops of clearance(), clearance_lower_bound() and clearance_below() for one link.
  void link_clearance(const Vec3& a, const Vec3& b, std::size_t link, std::size_t group, PoseClearance& best) const;
  double link_lower_bound(const Vec3& a, const Vec3& b, const ShapeSet& set, double bound) const;
  // distance_lower_bound()'s search for one link: the least distance to a shape's box below
  // `cutoff` (less 1e-3 mm), or `cutoff`.
  double link_distance_bound(const Vec3& a, const Vec3& b, const ShapeSet& set, double cutoff) const;
  void link_clearance_below(const Vec3& a, const Vec3& b, std::size_t link, std::size_t group, double cutoff,
                            PoseClearance& best, std::vector<std::size_t>& near) const;

  std::string name_;
  bool conservative_ = false;
  ArmLinks links_;
  std::vector<ShapeSet> sets_;        // one per radius group of links_
  std::vector<Aabb> contact_bounds_;  // each shape's world_bounds at the largest radius
};

}  // namespace sextic
