#pragma once
// Obstacles in the robot's base frame (mm).

#include <variant>
#include <vector>

#include "sextic/robot.hpp"

namespace sextic {

// An axis-aligned box given by its centre and full side lengths.
struct Box {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Ones();
  Vec3 half_extents() const { return 0.5 * size; }
};

using Obstacle = std::variant<Box>;

// Exact signed distance (mm) from a point to a box: negative inside.
double signed_distance(const Box& box, const Vec3& p);

// Exact signed distance from the segment [a, b] to the box, minimized over the segment. The signed
// distance of a convex set is convex, so along the segment it is a convex function of one variable
// and a golden-section search finds its minimum to `tolerance` mm.
double segment_signed_distance(const Box& box, const Vec3& a, const Vec3& b,
                               double tolerance = 1e-9);

}  // namespace sextic
