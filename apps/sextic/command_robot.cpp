// `sextic robot pairs CONFIG`: how often each self-collision pair of a robot's capsules is in
// contact over random poses within the joint limits, and the pairs that never are (the role of
// MoveIt Setup Assistant's "never in collision" sampling): candidates for robot.self_collision.allowed.
// `sextic fk CONFIG --q ...`: the tool point, every frame and every link of the robot at a pose, for
// placing obstacles and checking a model.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/support/random.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace sextic::cli {
namespace {

struct PairsArgs {
  std::string config;
  std::string samples = "10000";
  std::string seed = "1";
};

int run_pairs(const PairsArgs& args) {
  const Scenario s = load_scenario(args.config);
  if (s.capsules.empty())
    throw InputError(
        {args.config, 0, 0}, "robot",
        "has no capsules (robot.capsules or a URDF with collision geometry): there are no pairs to sample");
  const std::int64_t samples = parse_whole(args.samples, "--samples", 1, 100'000'000);
  Random random(parse_seed(args.seed, "--seed"));
  // Every pair the self-collision test could check: allowed pairs are ignored here.
  Robot robot = s.robot;
  const std::vector<CapsulePair> pairs = self_collision_pairs(robot, s.capsules, {});
  const std::size_t n = robot.dof();
  std::vector<double> q(n);
  std::vector<Vec3> arm(robot.arm_point_count());
  std::vector<std::int64_t> contacts(pairs.size(), 0);
  for (std::int64_t k = 0; k < samples; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      const auto& limit = robot.joint_limits()[j];
      q[j] = limit ? random.uniform(limit->lower, limit->upper) : random.uniform(-std::numbers::pi, std::numbers::pi);
    }
    robot.arm_points(q, arm);
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const LinkCapsule &u = s.capsules[pairs[p][0]], &v = s.capsules[pairs[p][1]];
      if (segment_pair_distance(arm[u.a], arm[u.b], arm[v.a], arm[v.b]).distance <= u.radius + v.radius) ++contacts[p];
    }
  }
  // By link pair: a pair of links is in contact when any of their capsules are.
  std::vector<std::pair<std::string, std::string>> order;
  std::vector<std::int64_t> worst;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    std::pair<std::string, std::string> links{s.capsules[pairs[p][0]].link, s.capsules[pairs[p][1]].link};
    const auto it = std::find(order.begin(), order.end(), links);
    if (it == order.end()) {
      order.push_back(links);
      worst.push_back(contacts[p]);
    } else {
      worst[static_cast<std::size_t>(it - order.begin())] =
          std::max(worst[static_cast<std::size_t>(it - order.begin())], contacts[p]);
    }
  }
  std::cout << "# " << samples << " random poses within the joint limits (seed " << args.seed << "), " << pairs.size()
            << " capsule pairs on " << order.size() << " link pairs not adjacent\n";
  std::cout << "# link pair: poses in contact (largest over the pairs' capsules)\n";
  for (std::size_t i = 0; i < order.size(); ++i)
    std::cout << "#   " << order[i].first << " - " << order[i].second << ": " << worst[i] << "\n";
  std::cout << "# never in contact (candidates for robot.self_collision.allowed; a pair that never\n"
            << "# touches in the sample can still touch in a pose it missed):\n"
            << "self_collision:\n  allowed:\n";
  for (std::size_t i = 0; i < order.size(); ++i)
    if (worst[i] == 0) std::cout << "    - [" << order[i].first << ", " << order[i].second << "]\n";
  return 0;
}

struct FkArgs {
  std::string config;
  std::string q;
  bool json = false;
};

nlohmann::json pose_json(const Rigid& pose) {
  return {{"origin", json_of(pose.translation)}, {"rotation", json_of(pose.rotation)}};
}

// Roll, pitch, yaw (rad) of R = Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy.
Vec3 rpy(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) > 1.0 - 1e-12) return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};  // gimbal lock
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

int run_fk(const FkArgs& args) {
  const Scenario s = load_scenario(args.config);
  const Robot& robot = s.robot;
  const std::size_t n = robot.dof();
  const std::vector<double> q =
      args.q.empty() ? s.start : parse_vector(args.q, n, "--q", "one angle per joint, in rad, in the robot's order");
  std::vector<Rigid> frames(n);
  robot.forward_kinematics(q, frames);
  const Vec3 tool = robot.end_effector(q);
  if (args.json) {
    nlohmann::json out{{"q", q}, {"tool", json_of(tool)}};
    nlohmann::json fj = nlohmann::json::array(), lj = nlohmann::json::array();
    for (std::size_t f = 0; f < n; ++f) fj.push_back(pose_json(frames[f]));
    for (std::size_t i = 0; i < robot.links().size(); ++i) {
      nlohmann::json link = pose_json(robot.link_pose(frames, i));
      link["name"] = robot.links()[i].name;
      link["frame"] = robot.links()[i].frame;
      lj.push_back(link);
    }
    out["frames"] = fj;
    out["links"] = lj;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  auto xyz = [](const Vec3& v) { return format_vector({v.x(), v.y(), v.z()}); };
  std::cout << "q            " << format_vector(q) << " rad" << (args.q.empty() ? " (motion.start)" : "") << "\n";
  std::cout << "tool point   " << xyz(tool) << " mm (base frame)\n";
  for (std::size_t f = 0; f < n; ++f)
    std::cout << "frame " << f + 1 << "      origin " << xyz(frames[f].translation) << " mm, rpy "
              << xyz(rpy(frames[f].rotation)) << " rad\n";
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const Rigid pose = robot.link_pose(frames, i);
    std::cout << "link " << robot.links()[i].name << " (frame " << robot.links()[i].frame << ")  origin "
              << xyz(pose.translation) << " mm, rpy " << xyz(rpy(pose.rotation)) << " rad\n";
  }
  return 0;
}

}  // namespace

CommandRunner add_fk_command(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  CLI::App* sub = app.add_subcommand("fk", "The tool point, every frame and every link of a scenario's robot at a pose");
  sub->add_option("config", args->config, "Scenario YAML")->required();
  sub->add_option("--q", args->q, "Joint angles, comma-separated (expressions allowed), rad; default motion.start");
  sub->add_flag("--json", args->json, "Print one JSON object: q, tool, frames[] and links[] with origin (mm) and rotation");
  return [args]() { return run_fk(*args); };
}

CommandRunner add_robot_command(CLI::App& app) {
  auto args = std::make_shared<PairsArgs>();
  CLI::App* sub = app.add_subcommand("robot", "Robot tools");
  CLI::App* pairs = sub->add_subcommand("pairs", "Sample a robot's self-collision pairs over random poses");
  pairs->add_option("config", args->config, "Scenario YAML whose robot has capsules")->required();
  pairs->add_option("--samples", args->samples, "Random poses (default 10000)");
  pairs->add_option("--seed", args->seed, "Seed (default 1)");
  sub->require_subcommand(1);
  return [args]() { return run_pairs(*args); };
}

}  // namespace sextic::cli
