#pragma once
// Robots from URDF files (robot: {urdf: path, base_link, tip_link}); see docs/robots.md. Reading
// URDF needs urdfdom, an optional dependency (SEXTIC_WITH_URDF): the sextic_urdf library provides
// load_urdf() and register_backends() installs it as the loader scenario files use.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sextic/model/link_geometry.hpp"
#include "sextic/model/robot.hpp"

namespace sextic {

// A chain read from URDF and the collision geometry of its links: cylinders as their bounding
// capsules (the segment along the axis, the cylinder's radius), spheres as spheres, boxes as
// box_capsule(); `mesh_links` lists the links whose collision geometry is a mesh (which needs
// capsules given in the scenario).
struct UrdfRobot {
  std::string name;  // the URDF's robot name
  Robot robot;
  std::vector<LinkShape> shapes;
  std::vector<std::string> mesh_links;
  // Every URDF link that moves with a link of the chain (the chain's links, and the links fixed to
  // them off the chain, such as a hand and its fingers beyond the tip, whose shapes are the chain
  // link's): (URDF link, chain link).
  std::vector<std::pair<std::string, std::string>> rigid_links;
};

// The chain from base_link to tip_link: joints (revolute, continuous, fixed; lengths converted
// from metres to mm), position and velocity limits, and the links' collision geometry. Throws
// std::invalid_argument with a message naming the file, link or joint on any problem.
using UrdfLoader = std::function<UrdfRobot(const std::filesystem::path& file, const std::string& base_link,
                                           const std::string& tip_link)>;

// The loader scenario files use; empty when this build has no URDF support.
const UrdfLoader& urdf_loader();
void set_urdf_loader(UrdfLoader loader);

// urdfdom's reader (defined in sextic_urdf): the whole model, or only its chain.
UrdfRobot load_urdf_model(const std::filesystem::path& file, const std::string& base_link, const std::string& tip_link);
Robot load_urdf(const std::filesystem::path& file, const std::string& base_link, const std::string& tip_link);

}  // namespace sextic
