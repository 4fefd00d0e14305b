#pragma once
// Obstacles in the robot's base frame (mm). Every shape has a centre and a rotation (local to base);
// the exact signed distance functions here are the reference the checkers are tested against.

#include <variant>
#include <vector>

#include "sextic/model/aabb.hpp"
#include "sextic/model/robot.hpp"

namespace sextic {

// A box given by its centre, full side lengths along its local axes, and orientation.
struct Box {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Ones();
  Mat3 rotation = Mat3::Identity();
  Vec3 half_extents() const { return 0.5 * size; }
};

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 1.0;
};

// A capped cylinder whose axis is its local z axis.
struct Cylinder {
  Vec3 center = Vec3::Zero();
  double radius = 1.0;
  double length = 1.0;
  Mat3 rotation = Mat3::Identity();
};

using Obstacle = std::variant<Box, Sphere, Cylinder>;

// Rotation from roll, pitch, yaw (rad) about the fixed x, y, z axes: Rz(yaw) Ry(pitch) Rx(roll).
Mat3 rotation_from_rpy(double roll, double pitch, double yaw);

const char* shape_name(const Obstacle& obstacle);
Vec3 obstacle_center(const Obstacle& obstacle);
// An axis-aligned box containing the obstacle.
Aabb obstacle_bounds(const Obstacle& obstacle);

// Exact signed distance (mm) from a point to the shape: negative inside.
double signed_distance(const Obstacle& obstacle, const Vec3& p);

// Gradient of signed_distance at p (unit length away from the surface; one face normal where the
// distance is not differentiable inside a box or cylinder).
Vec3 signed_distance_gradient(const Obstacle& obstacle, const Vec3& p);

struct SegmentDistance {
  double distance = 0.0;
  double s = 0.0;  // where on the segment, a + s (b - a)
};

// Exact signed distance from the segment [a, b] to the shape, minimized over the segment: in closed
// form for spheres and boxes (tolerance unused), and for cylinders by Brent's search to `tolerance`
// mm (the signed distance of a convex set is convex along the segment).
double segment_signed_distance(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance = 1e-9);

// The same minimum with its derivatives with respect to the segment's endpoints. Where the minimum
// sits on a kink of the distance along the segment (inside a box, where two faces are equally
// near), the value still moves smoothly with the endpoints: its derivative blends the two sides'
// gradients with weights from their slopes along the segment.
struct SegmentDistanceGradient {
  double distance = 0.0;
  double s = 0.0;
  Vec3 d_a = Vec3::Zero();
  Vec3 d_b = Vec3::Zero();
};
SegmentDistanceGradient segment_distance_gradient(const Obstacle& obstacle, const Vec3& a, const Vec3& b);

SegmentDistance closest_on_segment(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance = 1e-9);

// A lower bound on the distance from the segment [a, b] to the shape, at most 0 where they meet, in
// closed form: exact for spheres and boxes; for a cylinder the distance to the capsule of its radius
// around its axis (which holds it), less 1e-6 of both lengths (segment_pair_distance()'s allowance
// for nearly parallel segments). A filter before costlier exact tests.
double segment_distance_lower_bound(const Obstacle& obstacle, const Vec3& a, const Vec3& b);

}  // namespace sextic
