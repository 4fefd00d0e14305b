#include "sextic/model/link_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sextic {
namespace {

const Robot::LinkPlacement* find_link(const Robot& robot, const std::string& name) {
  for (const Robot::LinkPlacement& link : robot.links())
    if (link.name == name) return &link;
  return nullptr;
}

std::string link_names(const Robot& robot) {
  std::string names;
  for (const Robot::LinkPlacement& link : robot.links()) names += (names.empty() ? "" : ", ") + link.name;
  return names;
}

}  // namespace

std::vector<LinkCapsule> attach_shapes(Robot& robot, const std::vector<LinkShape>& shapes) {
  std::vector<FramePoint> points;
  std::vector<LinkCapsule> capsules;
  const std::size_t first = robot.polyline_point_count();
  for (const LinkShape& shape : shapes) {
    const Robot::LinkPlacement* link = find_link(robot, shape.link);
    if (!link)
      throw std::invalid_argument("link '" + shape.link +
                                  "' is not on the robot's chain (its links: " + link_names(robot) + ")");
    LinkCapsule capsule{first + points.size(), first + points.size(), shape.radius, shape.link};
    points.push_back({link->frame, link->offset * shape.from});
    if (shape.to != shape.from) {
      capsule.b = first + points.size();
      points.push_back({link->frame, link->offset * shape.to});
    }
    capsules.push_back(capsule);
  }
  robot.set_geometry_points(std::move(points));
  return capsules;
}

std::vector<CapsulePair> self_collision_pairs(const Robot& robot, const std::vector<LinkCapsule>& capsules,
                                              const std::vector<std::pair<std::string, std::string>>& allowed) {
  for (const auto& [a, b] : allowed)
    for (const std::string* name : {&a, &b})
      if (!find_link(robot, *name))
        throw std::invalid_argument("link '" + *name +
                                    "' is not on the robot's chain (its links: " + link_names(robot) + ")");
  auto frame_of = [&](const LinkCapsule& c) { return find_link(robot, c.link)->frame; };
  std::vector<CapsulePair> pairs;
  for (std::size_t i = 0; i < capsules.size(); ++i)
    for (std::size_t j = i + 1; j < capsules.size(); ++j) {
      const std::size_t fi = frame_of(capsules[i]), fj = frame_of(capsules[j]);
      if ((fi > fj ? fi - fj : fj - fi) <= 1) continue;  // rigidly attached or adjacent
      const bool is_allowed = std::any_of(allowed.begin(), allowed.end(), [&](const auto& p) {
        return (p.first == capsules[i].link && p.second == capsules[j].link) ||
               (p.first == capsules[j].link && p.second == capsules[i].link);
      });
      if (!is_allowed) pairs.push_back({i, j});
    }
  return pairs;
}

LinkShape box_capsule(const std::string& link, const Rigid& pose, const Vec3& size) {
  Eigen::Index axis = 0;
  size.maxCoeff(&axis);
  double across = 0.0;
  for (Eigen::Index k = 0; k < 3; ++k)
    if (k != axis) across += size[k] * size[k];
  Vec3 half = Vec3::Zero();
  half[axis] = 0.5 * size[axis];
  return {link, pose * Vec3(-half), pose * half, 0.5 * std::sqrt(across)};
}

}  // namespace sextic
