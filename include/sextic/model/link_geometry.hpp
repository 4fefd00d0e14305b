#pragma once
// The arm's collision geometry: capsules between points of the arm (Robot::arm_points()), and the
// pairs of capsules tested against each other for self-collision. By default the capsules are the
// polyline's segments, each inflated by the scenario's link_radius (the paper's model); see
// docs/robots.md.

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sextic/model/robot.hpp"

namespace sextic {

// The segment between arm points a and b, inflated by `radius` (mm); a == b is a sphere. `link`
// names the robot link it belongs to (for messages and reports).
struct LinkCapsule {
  std::size_t a = 0;
  std::size_t b = 0;
  double radius = 0.0;
  std::string link;
};

// The polyline's segments [i, i + 1] of an arm of `points` polyline points, each with `radius`.
inline std::vector<LinkCapsule> polyline_capsules(std::size_t points, double radius) {
  std::vector<LinkCapsule> capsules;
  for (std::size_t i = 0; i + 1 < points; ++i) capsules.push_back({i, i + 1, radius, "segment " + std::to_string(i)});
  return capsules;
}

// Two capsules tested against each other (indices into the capsule list, first < second).
using CapsulePair = std::array<std::size_t, 2>;

// A capsule as a robot description gives it: the segment [from, to] in the frame of link `link`
// (mm), inflated by `radius`; from == to is a sphere.
struct LinkShape {
  std::string link;
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  double radius = 0.0;
};

// Fixes the shapes' ends to the robot's frames (Robot::set_geometry_points()) and returns their
// capsules, in the order given. Throws std::invalid_argument naming a link the chain does not have.
std::vector<LinkCapsule> attach_shapes(Robot& robot, const std::vector<LinkShape>& shapes);

// The self-collision pairs: every two capsules whose links are neither in the same moving frame
// (rigidly attached) nor joined by a single moving joint (adjacent), less the `allowed` pairs of
// link names (in either order). Throws std::invalid_argument for an allowed link the robot lacks.
std::vector<CapsulePair> self_collision_pairs(const Robot& robot, const std::vector<LinkCapsule>& capsules,
                                              const std::vector<std::pair<std::string, std::string>>& allowed);

// The bounding capsule of a box of the given size (mm): its segment along the longest side, the
// radius half the diagonal of the other two.
LinkShape box_capsule(const std::string& link, const Rigid& pose, const Vec3& size);

}  // namespace sextic
