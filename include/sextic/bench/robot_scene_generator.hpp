#pragma once
// `sextic scenarios generate --robot R --scene S`: problems for the shipped robots
// (configs/robots) in the shipped scenes (configs/scenes). docs/robots.md, "Robot and scene
// problems", states the rules.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sextic/bench/bench.hpp"

namespace sextic::bench {

struct RobotSceneSettings {
  std::string robot;  // one of robot_scene_robots()
  std::string scene;  // one of robot_scene_scenes()
  std::size_t count = 1;
  std::uint64_t seed = 7;
  // Evaluations for each of the best-known searches (GA, CRS2, Ipopt).
  std::int64_t search_evaluations = 4000;
  std::int64_t ipopt_starts = 4;
  std::size_t threads = 1;
  // The arm's geometry in the written problems: the polyline through the joint frames with the
  // robot's link_radius (false), or the URDF's collision capsules with self-collision on, but for
  // each robot's allowed pairs (true).
  bool capsules = false;
  // Holds robots/<robot>.urdf and scenes/<scene>.scene.
  std::filesystem::path library = "configs";
  // The folder the files will be written to: their paths to the URDF and the scene are relative
  // to it.
  std::filesystem::path out = "configs/robot-scenes";
};

const std::vector<std::string>& robot_scene_robots();  // ur5e, panda, iiwa7
const std::vector<std::string>& robot_scene_scenes();  // table, shelf, bookshelf, bin, cage

// Throws InputError (field --robot or --scene, listing the valid names) for an unknown name, before
// any work. Each problem: start and goal within the joint limits with the tool point in the
// scene's task regions, both poses clear of the scene by the link radius + 10 mm (exact distance;
// with capsules each capsule by its radius + 10 mm, and the self-collision pairs by 10 mm),
// the quintic (G = 0) colliding, and a best-known value from fixed-seed searches. Names are
// "<robot>-<scene>" (count 1) or "<robot>-<scene>-01", ... The same settings give the same text
// whatever `threads`.
std::vector<GeneratedScenario> generate_robot_scene_scenarios(const RobotSceneSettings& settings,
                                                              const std::function<void(const std::string&)>& log = {});

}  // namespace sextic::bench
