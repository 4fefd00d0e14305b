#pragma once
// The paper's collision test. A box of half-extents (a, b, c) about its centre is written as the
// superquadric ((x-x0)/a)^8 + ((y-y0)/b)^8 + ((z-z0)/c)^8 = 1 and a link is in collision when its
// segment meets that surface or lies inside it. The link radius r inflates every half-extent by r.
//
// Substituting the segment p(s) = A + s (B - A) gives a degree-8 polynomial in s that is a sum of
// eighth powers of affine functions, hence convex: it has a real root on [0, 1] or is negative at
// an endpoint exactly when its minimum over [0, 1] is at most 0. The test finds that minimum by
// safeguarded Newton steps on the (monotone) derivative, which is exact and cheaper than
// computing all eight roots.
//
// The exponent-8 surface lies inside the box and cuts its edges and corners (a corner is missed by
// up to 1 - 3^(-1/8) of the half-diagonal); the `exponent` and `scale` settings exist for the
// conservative variant that encloses the whole box.

#include <vector>

#include "sextic/collision.hpp"

namespace sextic {

class SuperquadricChecker final : public CollisionChecker {
 public:
  // scale multiplies every half-extent (after inflation by the link radius).
  explicit SuperquadricChecker(const World& world, double scale = 1.0, std::string name = "superquadric");

  std::string_view name() const noexcept override { return name_; }
  bool in_collision(std::span<const Vec3> arm) const override;
  PoseClearance clearance(std::span<const Vec3> arm) const override;

  // For one segment and one obstacle: the minimum over the segment of the inside-outside value
  // sum ((p - c) / h)^8 (at most 1 means contact) and the segment parameter where it is reached.
  struct SegmentMinimum {
    double value = 0.0;
    double s = 0.0;
  };
  SegmentMinimum segment_minimum(const Vec3& a, const Vec3& b, std::size_t obstacle) const;

  // The checker's clearance for one segment (mm, negative inside): at the segment's point deepest
  // in the superquadric's level sets, the first-order distance (F - 1) / |grad F| to the surface,
  // F = (inside-outside value)^(1/8). Exact on the faces' normals, an estimate near edges.
  double segment_clearance(const Vec3& a, const Vec3& b, std::size_t obstacle) const;

 private:
  struct Shape {
    Vec3 center;
    Vec3 half;      // inflated, scaled half-extents
    Vec3 inv_half;  // 1 / half
  };
  bool segment_hits(const Vec3& a, const Vec3& b, const Shape& shape) const;

  std::string name_;
  std::vector<Shape> shapes_;
};

}  // namespace sextic
