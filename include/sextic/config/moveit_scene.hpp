#pragma once
// MoveIt's .scene text format (what MoveIt's "export scene" writes): collision objects made of
// boxes, spheres and cylinders with poses, in metres. Read as obstacles in mm; see docs/robots.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sextic/model/obstacle.hpp"

namespace sextic {

// Throws InputError at the file's line and column on anything it cannot read (cones, meshes and
// planes are reported as unsupported, naming the object).
std::vector<Obstacle> parse_moveit_scene(std::string_view text, const std::string& source);
std::vector<Obstacle> load_moveit_scene(const std::filesystem::path& path);

}  // namespace sextic
