#pragma once
// The distance between two segments: the geometry of self-collision (two capsules' gap is it less
// both radii), used by the self-collision checker, the exact reports and the smooth terms alike.
// Inline: the self-collision checker's pair loop calls it for every pair that its prefilter keeps.

#include <algorithm>

#include "sextic/model/robot.hpp"

namespace sextic {

// A lower bound on the distance between segments [a0, a1] and [b0, b1], from their midpoints: every
// point of a segment is within half its length of its midpoint (exact for two points).
inline double segment_pair_distance_lower_bound(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  return 0.5 * (((a0 + a1) - (b0 + b1)).norm() - (a1 - a0).norm() - (b1 - b0).norm());
}

// The closest points of segments [a0, a1] and [b0, b1]: a0 + s (a1 - a0) and b0 + t (b1 - b0).
struct SegmentPairDistance {
  double distance = 0.0;
  double s = 0.0;
  double t = 0.0;
};
inline SegmentPairDistance segment_pair_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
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

}  // namespace sextic
