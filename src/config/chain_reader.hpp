#pragma once
// Reading a robot written as a general chain (robot.joints) from a scenario file.

#include <yaml-cpp/yaml.h>

#include "config/yaml_reader.hpp"
#include "sextic/model/robot.hpp"

namespace sextic::detail {

// robot.joints (and robot.tool, robot.base): throws InputError naming the field.
Robot read_chain_robot(const Reader& r, const YAML::Node& robot);

// A transform {xyz: [mm], rpy: [rad]} (both optional).
Rigid read_pose(const Reader& r, const YAML::Node& node, const std::string& field);

}  // namespace sextic::detail
