// `sextic scenarios generate --robot R --scene S` (issue 18) and the scene placement it uses
// (`scene: {file, offset}`): the rules docs/robots.md states, checked on generated problems and on
// the committed configs/robot-scenes files.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>
#include <fstream>

#include "cli_helpers.hpp"
#include "sextic/bench/robot_scene_generator.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/config/moveit_scene.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace fs = std::filesystem;
using namespace sextic;
using sextic_test::run_sextic;

namespace {

const fs::path source_dir = SEXTIC_SOURCE_DIR;

// A one-box scene file and a scenario (the paper arm) that places it with `scene_line`.
Scenario scenario_with_scene(const fs::path& dir, const std::string& scene_line) {
  std::ofstream(dir / "one.scene") << "one\n* b\n1\nbox\n0.1 0.2 0.3\n0.5 0 0.25\n0 0 0 1\n.\n";
  std::string yaml = sextic_test::paper_yaml();
  yaml = yaml.substr(0, yaml.find("obstacles:")) + scene_line + "\n" + yaml.substr(yaml.find("bounds:"));
  const fs::path file = dir / "s.yaml";
  std::ofstream(file) << yaml;
  return load_scenario(file);
}

// The smallest exact distance (mm) from the arm at q to the scenario's obstacles: its polyline less
// the link radius, or its capsules less their radii.
double clearance(const Scenario& s, const std::vector<double>& q) {
  std::vector<Vec3> arm(s.robot.arm_point_count());
  s.robot.arm_points(q, arm);
  double smallest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : s.obstacles) {
    if (s.capsules.empty())
      for (std::size_t k = 0; k + 1 < arm.size(); ++k)
        smallest = std::min(smallest, segment_signed_distance(o, arm[k], arm[k + 1]) - s.link_radius);
    for (const LinkCapsule& c : s.capsules)
      smallest = std::min(smallest, segment_signed_distance(o, arm[c.a], arm[c.b]) - c.radius);
  }
  return smallest;
}

// The smallest gap (mm) between the self-collision pairs' capsules at q (+inf without pairs).
double self_gap(const Scenario& s, const std::vector<double>& q) {
  std::vector<Vec3> arm(s.robot.arm_point_count());
  s.robot.arm_points(q, arm);
  double smallest = std::numeric_limits<double>::infinity();
  for (const CapsulePair& p : s.self_pairs) {
    const LinkCapsule &u = s.capsules[p[0]], &v = s.capsules[p[1]];
    smallest = std::min(smallest,
                        segment_pair_distance(arm[u.a], arm[u.b], arm[v.a], arm[v.b]).distance - u.radius - v.radius);
  }
  return smallest;
}

bool within_limits(const Scenario& s, const std::vector<double>& q) {
  for (std::size_t j = 0; j < q.size(); ++j) {
    const auto& limit = s.robot.joint_limits()[j];
    if (limit && (q[j] < limit->lower || q[j] > limit->upper)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("scene: {file, offset} moves every object of the scene by the offset in mm") {
  const fs::path dir = sextic_test::temp_dir("scene_offset");
  const Scenario plain = scenario_with_scene(dir, "scene: one.scene");
  REQUIRE(plain.obstacles.size() == 1);
  CHECK(std::get<Box>(plain.obstacles[0]).center.isApprox(Vec3(500, 0, 250)));
  const Scenario moved = scenario_with_scene(dir, "scene: {file: one.scene, offset: [400, -30, -300]}");
  REQUIRE(moved.obstacles.size() == 1);
  const Box& box = std::get<Box>(moved.obstacles[0]);
  CHECK(box.center.isApprox(Vec3(900, -30, -50)));
  CHECK(box.size.isApprox(Vec3(100, 200, 300)));
  // Without an offset the map form is the plain one.
  CHECK(std::get<Box>(scenario_with_scene(dir, "scene: {file: one.scene}").obstacles[0])
            .center.isApprox(Vec3(500, 0, 250)));

  CHECK_THROWS_WITH(scenario_with_scene(dir, "scene: {file: one.scene, offset: [1, 2]}"),
                    Catch::Contains("scene.offset: expected 3 coordinates, got 2"));
  CHECK_THROWS_WITH(scenario_with_scene(dir, "scene: {file: one.scene, shift: [1, 2, 3]}"),
                    Catch::Contains("scene.shift"));
  CHECK_THROWS_WITH(scenario_with_scene(dir, "scene: {offset: [1, 2, 3]}"), Catch::Contains("scene.file"));
  CHECK_THROWS_WITH(scenario_with_scene(dir, "scene: {file: none.scene}"), Catch::Contains("scene.file: cannot read"));
  CHECK_THROWS_WITH(scenario_with_scene(dir, "scene: {file: one.scene, offset: [999999.9, 0, 0]}"),
                    Catch::Contains("scene.offset: moves an object of the scene out of the workspace"));
  fs::remove_all(dir);
}

TEST_CASE("scenarios generate --robot/--scene: unknown or missing names are one line listing the valid ones, exit 2") {
  const fs::path dir = sextic_test::temp_dir("robot_scene_args");
  const std::string out = " --out " + (dir / "out").string() + " --search-evaluations 200";
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {"--robot ur5 --scene shelf", "sextic: --robot: unknown name 'ur5'; one of: ur5e, panda, iiwa7\n"},
      {"--robot panda --scene kitchen",
       "sextic: --scene: unknown name 'kitchen'; one of: table, shelf, bookshelf, bin, cage\n"},
      {"--scene shelf", "--robot: --scene needs --robot (one of: ur5e, panda, iiwa7)"},
      {"--robot iiwa7", "--scene: --robot needs --scene (one of: table, shelf, bookshelf, bin, cage)"},
      {"--robot panda --scene shelf --library " + (dir / "nothing").string(),
       "--library: cannot read the shipped file"},
      {"--robot panda --scene shelf --count 0", "--count: must be in [1, 99]"},
      {"--robot panda --scene shelf --geometry mesh", "--geometry: 'mesh' is not one of: polyline, capsules"},
      {"--geometry capsules", "--geometry: --geometry needs --robot and --scene"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = run_sextic("scenarios generate " + c.args + out);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.says));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(!fs::exists(dir / "out"));
  }
  CHECK_THROWS_AS(bench::generate_robot_scene_scenarios({.robot = "kuka", .scene = "bin"}), InputError);
  fs::remove_all(dir);
}

TEST_CASE(
    "a generated robot-scene problem keeps the rules: clear ends in the task regions, the quintic blocked, best known "
    "feasible") {
  if (!sextic_test::has_backend("urdf") || !sextic_test::has_backend("nlopt") || !sextic_test::has_backend("ipopt"))
    return;  // not in this build
  const fs::path dir = sextic_test::temp_dir("robot_scene_generate");
  bench::RobotSceneSettings settings;
  settings.search_evaluations = 300;
  settings.ipopt_starts = 1;
  settings.library = source_dir / "configs";
  settings.out = dir / "out";

  struct Box3 {
    Vec3 lo, hi;
  };
  struct Case {
    std::string robot, scene;
    std::vector<Box3> start;  // mm: the tool point at the start lies in one of these (docs/robots.md)
    Vec3 offset;              // the scene's placement
    bool capsules = false;    // --geometry capsules
  };
  const std::vector<Case> cases{
      // Any shelf compartment: 550 to 820 mm out, |y| <= 370, from 20 mm above the bottom board
      // (z = -190) to 20 mm below the top (z = 990).
      {"panda", "shelf", {{{550, -370, -170}, {820, 370, 970}}}, Vec3::Zero()},
      // In the bin: inside its walls (x 350..750, |y| 250) by 20 mm and below its rim (z = 50).
      {"ur5e", "bin", {{{380, -220, -170}, {720, 220, 20}}}, Vec3::Zero()},
      // The cage moved by (400, 400, -300) mm: its back side at x = -350 and its right side at
      // y = -350, the roof at z = 1000; the tool point 50 to 250 mm inside one of the two sides.
      {"iiwa7", "cage", {{{-300, 0, 0}, {-100, 600, 900}}, {{0, -300, 0}, {600, -100, 900}}}, Vec3(400, 400, -300)},
      // The URDF's capsules with self-collision: the ends clear by each capsule's radius + 10 mm and
      // of self-collision by 10 mm.
      {"ur5e", "bin", {{{380, -220, -170}, {720, 220, 20}}}, Vec3::Zero(), true},
  };
  // Under AddressSanitizer (about 15 times slower here) the polyline case and the capsule case: the
  // two code paths; the plain build checks all four.
  const std::size_t step = sextic_test::under_asan() ? 3 : 1;
  for (std::size_t i = 0; i < cases.size(); i += step) {
    const Case& c = cases[i];
    CAPTURE(c.robot, c.scene);
    settings.robot = c.robot;
    settings.scene = c.scene;
    settings.threads = 1;
    settings.capsules = c.capsules;
    const auto one = bench::generate_robot_scene_scenarios(settings);
    REQUIRE(one.size() == 1);
    CHECK(one[0].name == c.robot + "-" + c.scene);
    const Scenario& s = one[0].scenario;
    // The paths in the text are relative to the output folder (the file is loaded from there below).
    CHECK_THAT(one[0].yaml,
               Catch::Contains("  urdf: ../") && Catch::Contains("/configs/robots/" + c.robot + ".urdf\n"));

    CHECK(within_limits(s, s.start));
    CHECK(within_limits(s, s.goal));
    CHECK(clearance(s, s.start) >= 10.0);
    CHECK(clearance(s, s.goal) >= 10.0);
    CHECK(s.capsules.empty() != c.capsules);
    CHECK(s.self_pairs.empty() != c.capsules);
    CHECK(self_gap(s, s.start) >= 10.0);
    CHECK(self_gap(s, s.goal) >= 10.0);
    CHECK((one[0].yaml.find("  self_collision:\n") != std::string::npos) == c.capsules);
    const Vec3 tool = s.robot.end_effector(s.start);
    CHECK(std::any_of(c.start.begin(), c.start.end(), [&](const Box3& b) {
      return (tool.array() >= b.lo.array() - 1e-9).all() && (tool.array() <= b.hi.array() + 1e-9).all();
    }));

    // Every object of the scene, moved by the offset.
    const auto shipped = load_moveit_scene(source_dir / "configs/scenes" / (c.scene + ".scene"));
    REQUIRE(s.obstacles.size() == shipped.size());
    for (std::size_t k = 0; k < shipped.size(); ++k)
      CHECK((obstacle_center(s.obstacles[k]) - obstacle_center(shipped[k]) - c.offset).norm() < 1e-9);

    const TrajectoryProblem problem(s);
    const std::vector<double> zero(problem.dimension(), 0.0);
    const Evaluation quintic = problem.evaluate(zero);
    CHECK(quintic.collision);
    CHECK(quintic.within_velocity_limit);
    CHECK(quintic.within_acceleration_limit);

    // The file as written, from its folder: the recorded G gives the recorded fitness, feasibly.
    fs::create_directories(settings.out);
    std::ofstream(settings.out / (one[0].name + ".yaml")) << one[0].yaml;
    const Scenario written = load_scenario(settings.out / (one[0].name + ".yaml"));
    REQUIRE(written.best_known);
    const std::string text = one[0].yaml;
    const auto at = text.find("  params: [") + 11;
    std::vector<double> params;
    std::stringstream list(text.substr(at, text.find(']', at) - at));
    for (std::string item; std::getline(list, item, ',');) params.push_back(std::stod(item));
    REQUIRE(params.size() == s.robot.dof());
    const Evaluation best = TrajectoryProblem(written).evaluate(params);
    CHECK(best.feasible);
    CHECK(best.fitness == *written.best_known);
    CHECK(best.fitness < 0.0);

    // Same seed, same text, whatever the thread count; another seed, another problem (under
    // AddressSanitizer only the 2-thread run: the other two run no other code).
    if (!sextic_test::under_asan()) CHECK(bench::generate_robot_scene_scenarios(settings)[0].yaml == one[0].yaml);
    settings.threads = 2;
    CHECK(bench::generate_robot_scene_scenarios(settings)[0].yaml == one[0].yaml);
    if (!sextic_test::under_asan()) {
      settings.seed = 8;
      CHECK(bench::generate_robot_scene_scenarios(settings)[0].yaml != one[0].yaml);
      settings.seed = 7;
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("the committed robot-scene problems: 15, clear ends, the quintic blocked, best known as recorded") {
  if (!sextic_test::has_backend("urdf")) return;  // not in this build
  std::size_t files = 0, checked = 0;
  // Under AddressSanitizer one problem of each robot (a different scene each); all 15 otherwise.
  const bool sample = sextic_test::under_asan();
  for (const std::string robot : {"ur5e", "panda", "iiwa7"})
    for (const std::string scene : {"table", "shelf", "bookshelf", "bin", "cage"}) {
      ++files;
      if (sample && files % 6 != 1) continue;
      ++checked;
      const fs::path path = source_dir / "configs/robot-scenes" / (robot + "-" + scene + ".yaml");
      CAPTURE(path);
      const Scenario s = load_scenario(path);
      CHECK(within_limits(s, s.start));
      CHECK(within_limits(s, s.goal));
      CHECK(clearance(s, s.start) >= 10.0);
      CHECK(clearance(s, s.goal) >= 10.0);
      // The URDF's capsules with self-collision on (scripts/generate_robot_scenes.sh).
      CHECK(!s.capsules.empty());
      CHECK(!s.self_pairs.empty());
      CHECK(self_gap(s, s.start) >= 10.0);
      CHECK(self_gap(s, s.goal) >= 10.0);
      const TrajectoryProblem problem(s);
      CHECK(problem.evaluate(std::vector<double>(problem.dimension(), 0.0)).collision);
      const std::string text = sextic_test::read_file(path);
      const auto at = text.find("  params: [") + 11;
      std::vector<double> params;
      std::stringstream list(text.substr(at, text.find(']', at) - at));
      for (std::string item; std::getline(list, item, ',');) params.push_back(std::stod(item));
      const Evaluation best = problem.evaluate(params);
      CHECK(best.feasible);
      REQUIRE(s.best_known);
      CHECK(best.fitness == *s.best_known);
    }
  CHECK(files == 15);
  CHECK(checked == (sample ? 3u : 15u));
}
