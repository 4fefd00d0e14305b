#include "sextic/bench/robot_scene_generator.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "bench/yaml_numbers.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/support/random.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace sextic::bench {
namespace {

using detail::list;
using detail::num;

struct RobotSpec {
  std::string name, base_link, tip_link;
  double link_radius;                // mm
  std::vector<double> acceleration;  // rad/s^2 per joint (URDF has none)
  std::string acceleration_note;
  std::vector<double> home;  // a pose within the limits
  // Self-collision pairs allowed with the capsules: those never in contact over 20,000 random poses
  // within the joint limits (`sextic robot pairs`, seed 1; docs/robots.md), plus the Panda's flange
  // against its forearm (configs/panda_shelf_capsules.yaml says why).
  std::string allowed_source;
  std::vector<std::array<const char*, 2>> allowed;
};

const std::vector<RobotSpec>& robots() {
  static const std::vector<RobotSpec> specs{
      {"ur5e",
       "base_link",
       "flange",
       45,
       std::vector<double>(6, 5.0),
       "not published by Universal Robots: an assumption (docs/robots.md)",
       std::vector<double>(6, 0.0),
       "never in contact over 20,000 random poses (`sextic robot pairs ../robots/ur5e-capsules.yaml --samples 20000`)",
       {{"base_link", "upper_arm_link"},
        {"base_link", "wrist_2_link"},
        {"shoulder_link", "wrist_2_link"},
        {"forearm_link", "wrist_2_link"},
        {"wrist_1_link", "wrist_3_link"}}},
      {"panda",
       "panda_link0",
       "panda_link8",
       50,
       {15, 7.5, 10, 12.5, 15, 20, 20},
       "Franka's published values (\"Limits for Panda\")",
       {0, 0, 0, -1.5, 0, 1.5, 0},
       "as configs/panda_shelf_capsules.yaml: never in contact over 20,000 random poses, and the flange (link7)\n"
       "    # against the forearm (link5), whose capsules overlap near joint 6's lower limit (docs/robots.md)",
       {{"panda_link0", "panda_link2"},
        {"panda_link0", "panda_link3"},
        {"panda_link0", "panda_link4"},
        {"panda_link1", "panda_link3"},
        {"panda_link1", "panda_link4"},
        {"panda_link2", "panda_link4"},
        {"panda_link2", "panda_link6"},
        {"panda_link3", "panda_link6"},
        {"panda_link3", "panda_link7"},
        {"panda_link4", "panda_link6"},
        {"panda_link4", "panda_link7"},
        {"panda_link4", "panda_link8"},
        {"panda_link5", "panda_link7"}}},
      {"iiwa7",
       "iiwa_link_0",
       "iiwa_link_ee",
       55,
       std::vector<double>(7, 5.0),
       "not published by KUKA: an assumption (docs/robots.md)",
       std::vector<double>(7, 0.0),
       "never in contact over 20,000 random poses (`sextic robot pairs ../robots/iiwa7-capsules.yaml --samples 20000`)",
       {{"iiwa_link_0", "iiwa_link_2"},
        {"iiwa_link_0", "iiwa_link_3"},
        {"iiwa_link_0", "iiwa_link_4"},
        {"iiwa_link_1", "iiwa_link_4"},
        {"iiwa_link_1", "iiwa_link_5"},
        {"iiwa_link_1", "iiwa_link_6"},
        {"iiwa_link_2", "iiwa_link_4"},
        {"iiwa_link_2", "iiwa_link_5"},
        {"iiwa_link_2", "iiwa_link_6"},
        {"iiwa_link_2", "iiwa_link_7"},
        {"iiwa_link_3", "iiwa_link_6"},
        {"iiwa_link_3", "iiwa_link_7"},
        {"iiwa_link_4", "iiwa_link_6"},
        {"iiwa_link_4", "iiwa_link_7"}}},
  };
  return specs;
}

// A box of tool-point positions (mm, the scene's own frame: the scene offset moves it too).
struct Region {
  std::string name;
  Vec3 lo, hi;
  bool contains(const Vec3& p) const { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); }
};

struct SceneSpec {
  std::string name;
  Vec3 offset;  // mm, the scene's placement (the robots' bases are at the origin)
  std::vector<Region> start_regions, goal_regions;
  bool distinct_regions;     // start and goal in different regions
  double min_tool_distance;  // mm between the start's and the goal's tool points
};

// Regions (mm) from the scenes' geometry (configs/scenes): a shelf's compartments are its inside
// from 50 mm behind the opening (x = 500) to 20 mm before the back (x = 840), 20 mm clear of each
// board, side and divider.
const std::vector<SceneSpec>& scenes() {
  const auto box = [](std::string name, Vec3 lo, Vec3 hi) { return Region{std::move(name), lo, hi}; };
  static const std::vector<Region> compartments{
      box("bottom left", {550, -370, -170}, {820, -30, 70}), box("bottom right", {550, 30, -170}, {820, 370, 70}),
      box("second row", {550, -370, 130}, {820, 370, 370}),  box("third row", {550, -370, 430}, {820, 370, 670}),
      box("top left", {550, -370, 730}, {820, -30, 970}),    box("top right", {550, 30, 730}, {820, 370, 970})};
  static const std::vector<Region> book_rows{box("bottom row", {550, -370, -170}, {820, 370, 70}),
                                             box("second row", {550, -370, 130}, {820, 370, 370}),
                                             box("top row", {550, -370, 430}, {820, 370, 970})};
  static const std::vector<Region> table_top{box("above the table", {350, -450, -170}, {850, 450, 50})};
  // Along the two sides nearest the robot once the cage is moved (below): the back (x = -750 in
  // the cage's frame, -350 in the robot's) and the right (y = -750; -350), 50 to 250 mm inside
  // them, up to 100 mm below the roof (z = 1300; 1000).
  static const std::vector<Region> cage_walls{box("along the back side", {-700, -400, 300}, {-500, 200, 1200}),
                                              box("along the right side", {-400, -700, 300}, {200, -500, 1200})};
  static const std::vector<SceneSpec> specs{
      // 30 to 250 mm above the top (z = -200), inside its edges by 50 mm.
      {"table", Vec3::Zero(), table_top, table_top, false, 300},
      {"shelf", Vec3::Zero(), compartments, compartments, true, 0},
      {"bookshelf", Vec3::Zero(), book_rows, book_rows, true, 0},
      // In the bin (inside its walls by 20 mm, below its rim at z = 50), then beside it.
      {"bin",
       Vec3::Zero(),
       {box("in the bin", {380, -220, -170}, {720, 220, 20})},
       {box("left of the bin", {250, 350, -150}, {700, 600, 250}),
        box("right of the bin", {250, -600, -150}, {700, -350, 250})},
       true,
       0},
      // The cage moved so that the robot stands in a corner, 350 mm from two sides, under a roof
      // at z = 1000: at the origin its posts (1.06 m away) and roof are out of every robot's reach.
      {"cage", Vec3(400, 400, -300), cage_walls, cage_walls, true, 0},
  };
  return specs;
}

template <class Spec>
const Spec& find_spec(const std::vector<Spec>& specs, const std::string& name, const char* flag) {
  for (const auto& s : specs)
    if (s.name == name) return s;
  std::string valid;
  for (const auto& s : specs) valid += (valid.empty() ? "" : ", ") + s.name;
  throw InputError({}, flag, "unknown name '" + name + "'; one of: " + valid);
}

std::size_t index_of(const auto& specs, const auto& spec) { return static_cast<std::size_t>(&spec - specs.data()); }

// Damped least squares on the tool point from q (clamped to [lo, hi] at every step); true when
// it ends within 1 mm of the target.
bool reach(const Robot& robot, const Vec3& target, std::vector<double>& q, const std::vector<double>& lo,
           const std::vector<double>& hi) {
  const std::size_t n = q.size();
  Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(3, n);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Vec3 p = robot.end_effector(q);
    const Vec3 e = target - p;
    if (e.norm() < 1.0) return true;
    for (std::size_t j = 0; j < n; ++j) {
      const double saved = q[j];
      q[j] += 1e-6;
      jacobian.col(static_cast<Eigen::Index>(j)) = (robot.end_effector(q) - p) / 1e-6;
      q[j] = saved;
    }
    // A damping of 20 mm keeps the steps short near singular poses.
    const Mat3 a = jacobian * jacobian.transpose() + 400.0 * Mat3::Identity();
    Eigen::VectorXd step = jacobian.transpose() * a.ldlt().solve(e);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.3) step *= 0.3 / largest;
    for (std::size_t j = 0; j < n; ++j) q[j] = std::clamp(q[j] + step(static_cast<Eigen::Index>(j)), lo[j], hi[j]);
  }
  return false;
}

struct Pose {
  std::vector<double> q;
  std::size_t region = 0;
  Vec3 tool;
};

class PoseSampler {
 public:
  PoseSampler(const Scenario& scenario, const SceneSpec& scene) : scenario_(scenario), scene_(scene) {
    const Robot& robot = scenario.robot;
    for (std::size_t j = 0; j < robot.dof(); ++j) {
      // Uniform within the joint limits, and within +-pi (the UR5e turns +-2 pi).
      const auto& limit = robot.joint_limits()[j];
      lo_.push_back(std::max(limit ? limit->lower : -std::numbers::pi, -std::numbers::pi));
      hi_.push_back(std::min(limit ? limit->upper : std::numbers::pi, std::numbers::pi));
    }
    arm_.resize(robot.arm_point_count());
  }

  // Clear of every obstacle by the link radius + 10 mm, by the exact distance (every checker then
  // sees the pose as free); with capsules, each capsule by its radius + 10 mm, and the
  // self-collision pairs' capsules from each other by 10 mm.
  bool clear(const std::vector<double>& q) {
    scenario_.robot.arm_points(q, arm_);
    if (scenario_.capsules.empty()) {
      for (const Obstacle& o : scenario_.obstacles)
        for (std::size_t k = 0; k + 1 < arm_.size(); ++k)
          if (segment_signed_distance(o, arm_[k], arm_[k + 1]) < scenario_.link_radius + 10.0) return false;
      return true;
    }
    const auto& capsules = scenario_.capsules;
    for (const Obstacle& o : scenario_.obstacles)
      for (const LinkCapsule& c : capsules)
        if (segment_signed_distance(o, arm_[c.a], arm_[c.b]) < c.radius + 10.0) return false;
    for (const CapsulePair& p : scenario_.self_pairs) {
      const LinkCapsule &u = capsules[p[0]], &v = capsules[p[1]];
      if (segment_pair_distance(arm_[u.a], arm_[u.b], arm_[v.a], arm_[v.b]).distance < u.radius + v.radius + 10.0)
        return false;
    }
    return true;
  }

  // A pose with the tool point in one of `regions` (not region `except`), or nothing after 500
  // tries.
  std::optional<Pose> draw(Random& random, const std::vector<Region>& regions, const std::string* except) {
    for (int tries = 0; tries < 500; ++tries) {
      const std::size_t r = random.below(regions.size());
      const Region& region = regions[r];
      Vec3 target;
      for (int k = 0; k < 3; ++k) target[k] = random.uniform(region.lo[k], region.hi[k]);
      std::vector<double> q(lo_.size());
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = random.uniform(lo_[j], hi_[j]);
      if (except && region.name == *except) continue;
      if (!reach(scenario_.robot, target + scene_.offset, q, lo_, hi_)) continue;
      const Vec3 tool = scenario_.robot.end_effector(q);
      if (!region.contains(tool - scene_.offset) || !clear(q)) continue;
      return Pose{q, r, tool};
    }
    return std::nullopt;
  }

 private:
  const Scenario& scenario_;
  const SceneSpec& scene_;
  std::vector<double> lo_, hi_;
  std::vector<Vec3> arm_;
};

std::string relative_path(const std::filesystem::path& target, const std::filesystem::path& folder) {
  const auto from = std::filesystem::absolute(folder).lexically_normal();
  return std::filesystem::absolute(target).lexically_normal().lexically_relative(from).generic_string();
}

struct Paths {
  std::string urdf, scene;
};

std::string yaml_of(const std::string& name, const std::string& comment, const RobotSpec& robot, const SceneSpec& scene,
                    const Paths& paths, const std::vector<double>& start, const std::vector<double>& goal,
                    const std::string& best, bool capsules) {
  std::ostringstream y;
  y << comment << "name: " << name << "\n\n"
    << "robot:\n  urdf: " << paths.urdf << "\n  base_link: " << robot.base_link << "\n  tip_link: " << robot.tip_link;
  if (capsules) {
    // The URDF's collision capsules (no link_radius: robot.geometry is then capsules) and
    // self-collision between the links that are not adjacent, but for the allowed pairs.
    y << "\n  self_collision:\n    # Allowed: " << robot.allowed_source << ".\n    allowed:\n";
    for (const auto& [a, b] : robot.allowed) y << "      - [" << a << ", " << b << "]\n";
    y << "\n";
  } else {
    y << "\n  link_radius: " << num(robot.link_radius) << "\n\n";
  }
  y << "motion:\n  start: " << list(start) << "\n  goal: " << list(goal) << "\n  duration: 10\n  samples: 101\n\n"
    << "limits:\n  # Velocities from the URDF; accelerations " << robot.acceleration_note << ".\n"
    << "  acceleration: " << list(robot.acceleration) << "\n\n"
    << "fitness:\n  n1: 1\n  n2: 0.005\n\n";
  if (scene.offset == Vec3::Zero())
    y << "scene: " << paths.scene << "\n\n";
  else
    y << "scene: {file: " << paths.scene << ", offset: " << list({scene.offset.x(), scene.offset.y(), scene.offset.z()})
      << "}\n\n";
  y << "bounds:\n  lower: -12e-5\n  upper: 12e-5\n\ncollision: superquadric\n\n" << best;
  return y.str();
}

}  // namespace

const std::vector<std::string>& robot_scene_robots() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& r : robots()) out.push_back(r.name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& robot_scene_scenes() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& s : scenes()) out.push_back(s.name);
    return out;
  }();
  return names;
}

std::vector<GeneratedScenario> generate_robot_scene_scenarios(const RobotSceneSettings& settings,
                                                              const std::function<void(const std::string&)>& log) {
  const RobotSpec& robot = find_spec(robots(), settings.robot, "--robot");
  const SceneSpec& scene = find_spec(scenes(), settings.scene, "--scene");
  const auto urdf_file = settings.library / "robots" / (robot.name + ".urdf");
  const auto scene_file = settings.library / "scenes" / (scene.name + ".scene");
  for (const auto& file : {urdf_file, scene_file})
    if (!std::filesystem::is_regular_file(file))
      throw InputError(
          {}, "--library",
          "cannot read the shipped file " + file.string() + " (run from the repository's root, or give --library)");
  // The written files name the URDF and the scene relative to their folder; the generator itself
  // reads them by absolute paths (the folder need not exist yet).
  const Paths written{relative_path(urdf_file, settings.out), relative_path(scene_file, settings.out)};
  const Paths absolute{std::filesystem::absolute(urdf_file).lexically_normal().string(),
                       std::filesystem::absolute(scene_file).lexically_normal().string()};
  const std::uint64_t pair_seed =
      Random::derive(settings.seed, 100 * index_of(robots(), robot) + index_of(scenes(), scene));
  const std::string source = (settings.out / "generated.yaml").string();

  std::vector<GeneratedScenario> out;
  for (std::size_t i = 0; i < settings.count; ++i) {
    const std::string name =
        robot.name + "-" + scene.name + (settings.count == 1 ? "" : (i < 9 ? "-0" : "-") + std::to_string(i + 1));
    Random random(Random::derive(pair_seed, i));
    // The robot and the placed scene, for drawing poses.
    const Scenario base = parse_scenario(
        yaml_of(name, "", robot, scene, absolute, robot.home, robot.home, "", settings.capsules), source);
    PoseSampler sampler(base, scene);
    bool kept = false;
    for (int attempt = 0; attempt < 200 && !kept; ++attempt) {
      const auto start = sampler.draw(random, scene.start_regions, nullptr);
      if (!start) continue;
      const std::string* except = scene.distinct_regions ? &scene.start_regions[start->region].name : nullptr;
      const auto goal = sampler.draw(random, scene.goal_regions, except);
      if (!goal || (goal->tool - start->tool).norm() < scene.min_tool_distance) continue;

      const std::string comment =
          "# Generated by `sextic scenarios generate --robot " + robot.name + " --scene " + scene.name +
          (settings.capsules ? " --geometry capsules" : "") + " --seed " + std::to_string(settings.seed) +
          (settings.count == 1 ? "" : " --count " + std::to_string(settings.count)) +
          "`;\n# see docs/robots.md, \"Robot and scene problems\". Lengths mm, angles rad, time s.\n# The tool point "
          "goes from " +
          scene.start_regions[start->region].name + " to " + scene.goal_regions[goal->region].name + ".\n";
      const Scenario scenario = parse_scenario(
          yaml_of(name, comment, robot, scene, absolute, start->q, goal->q, "", settings.capsules), source);
      const TrajectoryProblem problem(scenario);
      const std::vector<double> zero(problem.dimension(), 0.0);
      if (!problem.evaluate(zero).collision) continue;  // the quintic must be blocked by the scene

      const BestKnownSearch best = search_best_known(problem, settings.search_evaluations, settings.ipopt_starts,
                                                     Random::derive(pair_seed, 1000 + i), settings.threads);
      if (best.params.empty()) continue;  // no feasible G found: draw again
      const std::string record = best_known_yaml(best);
      GeneratedScenario g{
          name, yaml_of(name, comment, robot, scene, written, start->q, goal->q, record, settings.capsules), {}};
      g.scenario = parse_scenario(
          yaml_of(name, comment, robot, scene, absolute, start->q, goal->q, record, settings.capsules), source);
      if (log)
        log(name + ": " + scene.start_regions[start->region].name + " -> " + scene.goal_regions[goal->region].name +
            ", best known " + num(best.fitness) + " (" + best.method + "; attempt " + std::to_string(attempt + 1) +
            ")");
      out.push_back(std::move(g));
      kept = true;
    }
    if (!kept) throw std::runtime_error("could not generate a scenario " + name + " in 200 attempts");
  }
  return out;
}

}  // namespace sextic::bench
