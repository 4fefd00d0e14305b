// The MotionBenchMaker importer against the problem files read by hand (data/motionbenchmaker).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "cli_helpers.hpp"
#include "sextic/config/motionbenchmaker.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "sextic/support/error.hpp"

using namespace sextic;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(SEXTIC_SOURCE_DIR) / "data/motionbenchmaker/panda";

MbmImportSettings panda_settings(const fs::path& set, const fs::path& out) {
  MbmImportSettings s;
  s.set_dir = set;
  s.urdf = kData / "panda_spherized.urdf";
  s.srdf = kData / "panda.srdf";
  s.out = out;
  return s;
}

void write_all(const MbmImport& imported, const fs::path& out) {
  fs::create_directories(out);
  for (const auto& s : imported.valid) {
    std::ofstream(out / (s.name + ".yaml")) << s.yaml;
    std::ofstream(out / (s.name + ".scene")) << s.scene;
  }
}

}  // namespace

TEST_CASE("MotionBenchMaker: a box problem's objects, poses, start, goal and robot, as the files say") {
  if (!sextic_test::has_backend("urdf")) return;  // not in this build
  const fs::path out = sextic_test::temp_dir("mbm_box");
  const MbmImport imported = import_motionbenchmaker(panda_settings(kData / "box_panda", out));
  CHECK(imported.robot == "panda");
  // The chain of the request's group (panda_arm) in the SRDF.
  CHECK(imported.base_link == "panda_link0");
  CHECK(imported.tip_link == "panda_link8");
  REQUIRE(imported.valid.size() == 50);
  CHECK(imported.invalid.empty());
  CHECK(imported.valid[0].name == "box_panda-0001");
  write_all(imported, out);
  const Scenario s = load_scenario(out / "box_panda-0001.yaml");

  // scene0001.yaml: 7 objects, the first the can: a cylinder of dimensions [height 0.14, radius
  // 0.03] at (0.5408380884576693, 0.3580155146897772, -0.3762264457751537) m, turned about z by the
  // quaternion (0, 0, 0.07406844364750122, 0.9972531602635496): an angle of 2 asin(0.0740684...).
  REQUIRE(s.obstacles.size() == 7);
  const auto* can = std::get_if<Cylinder>(&s.obstacles[0]);
  REQUIRE(can);
  CHECK(can->radius == Approx(30.0).margin(1e-9));
  CHECK(can->length == Approx(140.0).margin(1e-9));
  CHECK((can->center - Vec3(540.8380884576693, 358.0155146897772, -376.2264457751537)).norm() < 1e-9);
  const double angle = 2.0 * std::asin(0.07406844364750122);
  CHECK((can->rotation * Vec3::UnitX() - Vec3(std::cos(angle), std::sin(angle), 0.0)).norm() < 1e-9);
  CHECK((can->rotation * Vec3::UnitZ() - Vec3::UnitZ()).norm() < 1e-9);
  // The second, "base": a box of full sizes 0.7 x 0.7 x 0.04 m.
  const auto* base = std::get_if<Box>(&s.obstacles[1]);
  REQUIRE(base);
  CHECK((base->size - Vec3(700, 700, 40)).norm() < 1e-9);
  CHECK((base->center - Vec3(569.9634262116842, 163.0262043531711, -486.2264457751538)).norm() < 1e-9);

  // request0001.yaml: the start by joint name (the fingers' joints are not on the chain), the goal
  // from the joint constraints.
  const std::vector<double> start{0, -0.785, 0, -2.356, 0, 1.571, 0.785};
  const std::vector<double> goal{
      0.4534448383669427, 1.7628, 0.1941262264518609, -0.8667848896139277, -0.3798524112731043, 2.606927984171601,
      -0.1898611792470702};
  CHECK(s.start == start);
  CHECK(s.goal == goal);

  // The whole robot: every one of the URDF's 59 collision spheres, the hand's and both fingers'
  // included (fixed to panda_link8 beyond the tip).
  const std::string urdf = sextic_test::read_file(kData / "panda_spherized.urdf");
  std::size_t spheres = 0;
  for (auto at = urdf.find("<sphere"); at != std::string::npos; at = urdf.find("<sphere", at + 1)) ++spheres;
  CHECK(spheres == 59);
  CHECK(s.capsules.size() == spheres);
  // Self-collision on, but for the SRDF's disabled pairs: link0-link1 is one ("Adjacent"); the hand
  // against link6 is another ("Never"), so panda_link6-panda_link8 (the hand moves with link8) is
  // allowed. panda_link1 and panda_link7 are not disabled: that pair is checked.
  CHECK_FALSE(s.self_pairs.empty());
  const std::string& yaml = imported.valid[0].yaml;
  CHECK_THAT(yaml, Catch::Contains("      - [panda_link0, panda_link1]\n") &&
                       Catch::Contains("      - [panda_link6, panda_link8]\n"));
  CHECK_THAT(yaml, !Catch::Contains("[panda_link1, panda_link7]"));
  // Solved means feasible and certified against the true shapes.
  CHECK(s.collision == "fcl");
  CHECK_THAT(yaml, Catch::Contains("collision_time: continuous\n") && Catch::Contains("  type: bspline\n"));
  // The straight line's shortest quintic duration, rounded up to 0.1 s, and four times it: joint 2
  // moves 2.5478 rad, and its peak velocity 15 D / (8 T) reaches the URDF's 2.3925 rad/s at
  // T = 1.9967 s (its acceleration, 10 D / (sqrt(3) T^2) = 7.5 rad/s^2, only at 1.4005 s).
  CHECK(s.duration == Approx(2.0));
  CHECK(s.duration_max == Approx(8.0));
  fs::remove_all(out);
}

TEST_CASE("MotionBenchMaker: a short line's longest duration is the robot's longest straight move") {
  if (!sextic_test::has_backend("urdf")) return;
  const fs::path out = sextic_test::temp_dir("mbm_duration");
  const MbmImport imported = import_motionbenchmaker(panda_settings(kData / "table_under_pick_panda", out));
  write_all(imported, out);
  const Scenario s = load_scenario((out / "table_under_pick_panda-0005.yaml").string());
  // The line is short: its shortest quintic is 0.6 s (rounded up), and four times that, 2.4 s, left
  // no time for the way under the table. The cap is the time in which joint 1 (as joint 3) crosses
  // its whole range [-2.9671, 2.9671] at the URDF's 2.3925 rad/s: 15 * 5.9342 / (8 * 2.3925) =
  // 4.6506 s, rounded up to 4.7 s (its acceleration, 10 D / (sqrt(3) T^2) = 15 rad/s^2, only at
  // 1.51 s).
  CHECK(s.duration == Approx(0.6));
  CHECK(s.duration_max == Approx(4.7));
  // A long line keeps four times its own (box_panda-0001 above: 2.0 and 8.0 s).
  fs::remove_all(out);
}

TEST_CASE("MotionBenchMaker: another robot's problems, by its own joint names, links and limits (the UR5e)") {
  if (!sextic_test::has_backend("urdf")) return;
  // Two problems in MotionBenchMaker's format for the shipped UR5e (no SRDF: base and tip given, and
  // its accelerations, which its data sheet does not publish): one box far from the arm, and one
  // around its base, which puts the start in collision.
  const fs::path root = sextic_test::temp_dir("mbm_ur5e"), set = root / "shelf_ur5e", out = root / "out";
  fs::create_directories(set);
  const std::string names = "[shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, "
                            "wrist_2_joint, wrist_3_joint]";
  auto scene = [](const std::string& position, const std::string& size) {
    return "world:\n  collision_objects:\n    - id: crate\n      primitive_poses:\n        - position: " + position +
           "\n          orientation: [0, 0, 0, 1]\n      primitives:\n        - type: box\n          dimensions: " +
           size + "\n";
  };
  const std::string request = "group_name: manipulator\nstart_state:\n  joint_state:\n    name: " + names +
                              "\n    position: [0, -1.5, 1.5, 0, 0, 0]\ngoal_constraints:\n  - joint_constraints:\n" +
                              "      - {joint_name: shoulder_pan_joint, position: 1.0}\n"
                              "      - {joint_name: shoulder_lift_joint, position: -1.2}\n"
                              "      - {joint_name: elbow_joint, position: 1.1}\n"
                              "      - {joint_name: wrist_1_joint, position: -0.5}\n"
                              "      - {joint_name: wrist_2_joint, position: 0.4}\n"
                              "      - {joint_name: wrist_3_joint, position: 0.3}\n";
  std::ofstream(set / "scene0001.yaml") << scene("[3, 3, 0.5]", "[0.2, 0.2, 0.2]");
  std::ofstream(set / "request0001.yaml") << request;
  std::ofstream(set / "scene0002.yaml") << scene("[0, 0, 0.05]", "[0.4, 0.4, 0.1]");
  std::ofstream(set / "request0002.yaml") << request;
  MbmImportSettings settings;
  settings.set_dir = set;
  settings.urdf = fs::path(SEXTIC_SOURCE_DIR) / "configs/robots/ur5e.urdf";
  settings.base_link = "base_link";
  settings.tip_link = "flange";
  settings.acceleration = {10, 10, 10, 10, 10, 10};
  settings.out = out;
  const MbmImport imported = import_motionbenchmaker(settings);
  CHECK(imported.robot == "ur5e");
  REQUIRE(imported.valid.size() == 1);
  REQUIRE(imported.invalid.size() == 1);
  CHECK(imported.invalid[0].problem == "shelf_ur5e-0002");
  CHECK_THAT(imported.invalid[0].reason, Catch::StartsWith("start in collision: ") && Catch::Contains("crate"));
  write_all(imported, out);
  const Scenario s = load_scenario((out / "shelf_ur5e-0001.yaml").string());
  CHECK(s.start == std::vector<double>{0, -1.5, 1.5, 0, 0, 0});
  CHECK(s.goal == std::vector<double>{1.0, -1.2, 1.1, -0.5, 0.4, 0.3});
  REQUIRE(s.obstacles.size() == 1);
  const auto* crate = std::get_if<Box>(&s.obstacles[0]);
  REQUIRE(crate);
  CHECK((crate->center - Vec3(3000, 3000, 500)).norm() < 1e-9);
  CHECK((crate->size - Vec3(200, 200, 200)).norm() < 1e-9);
  // The line: joint 1 moves 1 rad, and its acceleration sets the time: sqrt(10 * 1 / (sqrt(3) * 10))
  // = 0.7598 s -> 0.8 s (its velocity only 15 / (8 pi) = 0.597 s). The longest straight move: every
  // joint across [-2 pi, 2 pi] at pi rad/s, 15 * 4 pi / (8 pi) = 7.5 s, above 4 * 0.7598 s.
  CHECK(s.duration == Approx(0.8));
  CHECK(s.duration_max == Approx(7.5));
  fs::remove_all(root);
}

TEST_CASE("MotionBenchMaker: a problem whose goal is in collision is invalid, with the reason") {
  if (!sextic_test::has_backend("urdf")) return;
  const fs::path out = sextic_test::temp_dir("mbm_table");
  const MbmImport imported = import_motionbenchmaker(panda_settings(kData / "table_pick_panda", out));
  CHECK(imported.valid.size() == 49);
  REQUIRE(imported.invalid.size() == 1);
  CHECK(imported.invalid[0].problem == "table_pick_panda-0041");
  CHECK_THAT(imported.invalid[0].reason, Catch::StartsWith("goal in collision: ") &&
                                             Catch::Contains("(panda_link8) against Object3") &&
                                             Catch::EndsWith(" mm deep"));
}


TEST_CASE("MotionBenchMaker: the capsule Panda with its hand and fingers, its SRDF, and why it admits fewer problems") {
  if (!sextic_test::has_backend("urdf")) return;
  const fs::path out = sextic_test::temp_dir("mbm_capsules");
  MbmImportSettings settings = panda_settings(kData / "table_pick_panda", out);
  settings.urdf = fs::path(SEXTIC_SOURCE_DIR) / "configs/robots/panda.urdf";
  settings.srdf = fs::path(SEXTIC_SOURCE_DIR) / "configs/robots/panda.srdf";
  const MbmImport imported = import_motionbenchmaker(settings);
  CHECK(imported.valid.size() == 45);
  REQUIRE(imported.invalid.size() == 5);
  auto reason = [&](std::size_t i, const char* problem) {
    REQUIRE(imported.invalid[i].problem == problem);
    return imported.invalid[i].reason;
  };
  // The forearm's capsules are larger than the spherized model's spheres.
  CHECK_THAT(reason(0, "table_pick_panda-0003"), Catch::Contains("(panda_link5) against Object3"));
  // The shipped file has Franka's published limits, inside the spherized model's hard ones:
  // joint 4 at most -0.0698 rad, which these two goals pass.
  CHECK_THAT(reason(1, "table_pick_panda-0031"),
             Catch::StartsWith("goal: panda_joint4 = -0.0679638912") && Catch::Contains("[-3.0718, -0.0698]"));
  // The hand's first row of spheres swept into a capsule: the same contact as the spherized model's,
  // its sphere 3.62 mm inside Object3.
  CHECK_THAT(reason(2, "table_pick_panda-0041"),
             Catch::Contains("(panda_link8) against Object3, 3.62430969") && Catch::EndsWith(" mm deep"));
  CHECK_THAT(reason(3, "table_pick_panda-0049"), Catch::StartsWith("goal: panda_joint4 = 0.0166278810"));
  CHECK_THAT(reason(4, "table_pick_panda-0050"), Catch::Contains("(panda_link5) against table_top"));
  // The hand's and fingers' 5 capsules move with the flange and are checked against the arm's
  // capsules on links 0, 1, 2 and 5 (two on link 5): link 4 the SRDF disables, link 3 the scene's
  // allowed-collision matrix (it holds MotionBenchMaker's pairs: panda_hand against panda_link3),
  // links 6 and 7 are adjacent or the flange's own frame.
  write_all(imported, out);
  const Scenario s = load_scenario((out / (imported.valid.front().name + ".yaml")).string());
  std::size_t hand = 0, hand_pairs = 0;
  for (const LinkCapsule& c : s.capsules) hand += c.link == "panda_link8";
  for (const CapsulePair& p : s.self_pairs)
    hand_pairs += s.capsules[p[0]].link == "panda_link8" || s.capsules[p[1]].link == "panda_link8";
  CHECK(hand == 5);
  CHECK(hand_pairs == 5 * 5);
  fs::remove_all(out);
}
TEST_CASE("MotionBenchMaker: limits, meshes and missing joints are reported by problem, file and field") {
  if (!sextic_test::has_backend("urdf")) return;
  const fs::path dir = sextic_test::temp_dir("mbm_bad");
  const fs::path set = dir / "mine_panda";
  fs::create_directories(set);
  const std::string scene = sextic_test::read_file(kData / "box_panda/scene0001.yaml");
  const std::string request = sextic_test::read_file(kData / "box_panda/request0001.yaml");
  auto write_set = [&](const std::string& scene_text, const std::string& request_text) {
    std::ofstream(set / "scene0001.yaml") << scene_text;
    std::ofstream(set / "request0001.yaml") << request_text;
  };

  // A goal beyond the URDF's limit of joint 4 ([-3.1416, 0.0873]): invalid, not an error.
  write_set(scene, std::regex_replace(request, std::regex("position: -0.8667848896139277"), "position: 0.5"));
  MbmImport imported = import_motionbenchmaker(panda_settings(set, dir / "out"));
  CHECK(imported.valid.empty());
  REQUIRE(imported.invalid.size() == 1);
  CHECK(imported.invalid[0].problem == "mine_panda-0001");
  CHECK_THAT(imported.invalid[0].reason,
             Catch::StartsWith("goal: panda_joint4 = 0.5 is outside the URDF's limits [-3.1416, 0.0873]"));

  // A joint of the chain missing from the request: an input error naming the file.
  write_set(scene, std::regex_replace(request, std::regex("joint_name: panda_joint3"), "joint_name: panda_joint9"));
  CHECK_THROWS_WITH(import_motionbenchmaker(panda_settings(set, dir / "out")),
                    Catch::Contains("request0001.yaml") && Catch::Contains("has no joint 'panda_joint3'"));

  // A mesh: an input error at the object's line and field.
  write_set(
      std::regex_replace(scene, std::regex("    - id: Can1\n"), "    - id: Can1\n      meshes: [{vertices: []}]\n"),
      request);
  try {
    (void)import_motionbenchmaker(panda_settings(set, dir / "out"));
    FAIL("a mesh was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("scene0001.yaml:") &&
                                          Catch::Contains("world.collision_objects[0].meshes") &&
                                          Catch::Contains("only box, sphere and cylinder primitives are supported"));
  }
  fs::remove_all(dir);
}

TEST_CASE(
    "sextic scenarios import motionbenchmaker writes the scenarios, their scenes and invalid.jsonl, and the committed "
    "ones match") {
  if (!sextic_test::has_backend("urdf")) return;
  const fs::path out = sextic_test::temp_dir("mbm_cli");
  const std::string common =
      " --urdf " + (kData / "panda_spherized.urdf").string() + " --srdf " + (kData / "panda.srdf").string();
  const auto r = sextic_test::run_sextic("scenarios import motionbenchmaker " + (kData / "table_pick_panda").string() +
                                         common + " --out " + (out / "t").string());
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(
      r.out,
      Catch::Contains(
          "imported 50 problems of table_pick_panda for panda (panda_link0 to panda_link8): 49 valid, 1 invalid"));
  CHECK(fs::exists(out / "t/table_pick_panda-0001.yaml"));
  CHECK(fs::exists(out / "t/table_pick_panda-0001.scene"));
  CHECK_FALSE(fs::exists(out / "t/table_pick_panda-0041.yaml"));
  CHECK_THAT(sextic_test::read_file(out / "t/invalid.jsonl"),
             Catch::StartsWith("{\"problem\":\"table_pick_panda-0041\",\"reason\":\"goal in collision: "));
  // The committed scenarios are what the importer writes (scripts/import_motionbenchmaker.sh), but
  // for their folder: the same robot, objects and motion.
  const fs::path committed = fs::path(SEXTIC_SOURCE_DIR) / "configs/motionbenchmaker/panda/table_pick_panda";
  CHECK(sextic_test::read_file(committed / "table_pick_panda-0007.scene") ==
        sextic_test::read_file(out / "t/table_pick_panda-0007.scene"));
  CHECK(sextic_test::read_file(committed / "invalid.jsonl") == sextic_test::read_file(out / "t/invalid.jsonl"));
  const std::regex urdf_line("  urdf: [^\n]*\n");
  CHECK(std::regex_replace(sextic_test::read_file(committed / "table_pick_panda-0007.yaml"), urdf_line, "") ==
        std::regex_replace(sextic_test::read_file(out / "t/table_pick_panda-0007.yaml"), urdf_line, ""));

  // Bad input: a clear error and a non-zero exit, nothing written.
  const auto missing = sextic_test::run_sextic("scenarios import motionbenchmaker " + (out / "nowhere").string() +
                                               common + " --out " + (out / "u").string());
  CHECK(missing.exit_code != 0);
  CHECK_THAT(missing.err, Catch::Contains("is not a folder of MotionBenchMaker problems"));
  const auto acceleration =
      sextic_test::run_sextic("scenarios import motionbenchmaker " + (kData / "box_panda").string() + common +
                              " --acceleration 1,2 --out " + (out / "u").string());
  CHECK(acceleration.exit_code != 0);
  CHECK_THAT(acceleration.err, Catch::Contains("--acceleration needs 7 values (one per moving joint), got 2"));
  CHECK_FALSE(fs::exists(out / "u"));
  fs::remove_all(out);
}
