// URDF robots: urdfdom reads the chain; poses derived by hand, errors name the file and link.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <vector>

#include "sextic/problem/scenario.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/urdf.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;

namespace {
std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sextic_test_urdf";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// A base, a revolute joint about z lifted 0.3 m, an elbow about y 0.4 m further up (turned by a
// yaw of 90 deg, so its y axis is the base's -x), a fixed tool 0.1 m along the last link's z, and
// a prismatic joint off the chain.
const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tool"/><link name="slider"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="10"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.4" rpy="0 0 1.5707963267948966"/><axis xyz="0 1 0"/>
    <limit velocity="2.5" effort="10"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="tool"/>
    <origin xyz="0 0 0.1"/></joint>
  <joint name="p" type="prismatic"><parent link="l2"/><child link="slider"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" velocity="1" effort="1"/></joint>
</robot>)";
}  // namespace

TEST_CASE("urdf: a chain read by urdfdom, poses by hand") {
  const auto file = write("arm.urdf", kArm);
  const Robot robot = load_urdf(file, "base", "tool");
  REQUIRE(robot.dof() == 2);
  CHECK(robot.joint_limits()[0]->lower == -2);
  CHECK(!robot.joint_limits()[1]);
  CHECK(*robot.velocity_limits()[0] == 1.5);
  CHECK(*robot.velocity_limits()[1] == 2.5);
  // q = 0: straight up, 300 + 400 + 100 mm.
  const Vec3 up = robot.end_effector(std::array<double, 2>{0, 0});
  CHECK(up.x() == Approx(0).margin(1e-9));
  CHECK(up.y() == Approx(0).margin(1e-9));
  CHECK(up.z() == Approx(800).margin(1e-9));
  // q2 = 90 deg about the elbow's y (the base's -x): the last 100 mm point along z x ... Rot(-x,
  // 90 deg) maps z to +y.
  const Vec3 bent = robot.end_effector(std::array<double, 2>{0, std::numbers::pi / 2});
  CHECK(bent.x() == Approx(0).margin(1e-9));
  CHECK(bent.y() == Approx(100).margin(1e-9));
  CHECK(bent.z() == Approx(700).margin(1e-9));
  // q1 = 90 deg as well turns that +y into -x.
  const Vec3 turned = robot.end_effector(std::array<double, 2>{std::numbers::pi / 2, std::numbers::pi / 2});
  CHECK(turned.x() == Approx(-100).margin(1e-9));
  CHECK(turned.y() == Approx(0).margin(1e-9));
}

TEST_CASE("urdf: bad requests are input errors naming the field, file and link") {
  const auto file = write("arm.urdf", kArm);
  CHECK_THROWS_WITH(load_urdf(file, "base", "nowhere"), Catch::Contains("no link 'nowhere'"));
  CHECK_THROWS_WITH(load_urdf(file, "base", "slider"), Catch::Contains("joint 'p' is not revolute"));
  CHECK_THROWS_WITH(load_urdf(file, "tool", "base"), Catch::Contains("'tool' is not an ancestor of 'base'"));
  CHECK_THROWS_WITH(load_urdf(write("bad.urdf", "<robot><link></robot>"), "a", "b"),
                    Catch::Contains("is not a valid URDF file"));
  // Through a scenario: the file is found relative to the scenario's directory, and a missing link
  // is reported at robot.urdf.
  const std::string scenario = R"(robot: {urdf: arm.urdf, base_link: base, tip_link: missing}
motion: {start: [0, 0], goal: [1, 1], duration: 5}
limits: {velocity: 1, acceleration: 1}
bounds: {lower: -1, upper: 1}
)";
  const auto path = write("scenario.yaml", scenario);
  try {
    load_scenario(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("scenario.yaml:1:15: robot.urdf:") && Catch::Contains("no link 'missing'"));
  }
  const auto good = write("good.yaml", R"(robot: {urdf: arm.urdf, base_link: base, tip_link: tool}
motion: {start: [0, 0], goal: [1, 1], duration: 5}
limits: {velocity: 1, acceleration: 1}
bounds: {lower: -1, upper: 1}
)");
  CHECK(load_scenario(good).robot.dof() == 2);
  // A device or a missing file is refused before anything reads it (no endless read of /dev/zero).
  CHECK_THROWS_WITH(load_urdf("/dev/zero", "base", "tool"), Catch::Contains("/dev/zero: is not a regular file"));
  CHECK_THROWS_WITH(load_urdf(file.string() + ".missing", "base", "tool"), Catch::Contains("cannot open the file"));
}

// The shipped URDF files encode the manufacturers' DH tables (cited in each file): the chain read
// from the file and the table's own DH kinematics agree on random poses.
TEST_CASE("urdf: the shipped robots' files match their manufacturers' DH tables") {
  const double p = std::numbers::pi / 2;
  struct Case {
    const char* file;
    const char* base;
    const char* tip;
    Robot dh;
  };
  const std::string dir = std::string(SEXTIC_SOURCE_DIR) + "/configs/robots/";
  std::vector<Case> cases;
  // Franka (modified): rows a(i-1), alpha(i-1), d(i); the flange d = 107 mm is the 8th row's.
  cases.push_back({"panda.urdf", "panda_link0", "panda_link8",
                   Robot({{0, 0, 333, 0},
                          {0, -p, 0, 0},
                          {0, p, 316, 0},
                          {82.5, p, 0, 0},
                          {-82.5, -p, 384, 0},
                          {0, p, 0, 0},
                          {88, p, 107, 0}},
                         DhConvention::modified)});
  // Universal Robots (standard).
  cases.push_back(
      {"ur5e.urdf", "base_link", "flange",
       Robot(
           {{0, p, 162.5, 0}, {-425, 0, 0, 0}, {-392.2, 0, 0, 0}, {0, p, 133.3, 0}, {0, -p, 99.7, 0}, {0, 0, 99.6, 0}},
           DhConvention::standard)});
  // KUKA LBR iiwa 7 R800 (standard).
  cases.push_back({"iiwa7.urdf", "iiwa_link_0", "iiwa_link_ee",
                   Robot({{0, -p, 340, 0},
                          {0, p, 0, 0},
                          {0, p, 400, 0},
                          {0, -p, 0, 0},
                          {0, -p, 400, 0},
                          {0, p, 0, 0},
                          {0, 0, 126, 0}},
                         DhConvention::standard)});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (const Case& c : cases) {
    const Robot urdf = load_urdf(dir + c.file, c.base, c.tip);
    REQUIRE(urdf.dof() == c.dh.dof());
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> q(urdf.dof());
      for (double& v : q) v = angle(rng);
      const Vec3 a = urdf.end_effector(q), b = c.dh.end_effector(q);
      INFO(c.file);
      CHECK((a - b).norm() < 1e-9);
    }
  }
  // By hand at q = 0: the Panda's flange is 88 mm forward, 333 + 316 + 384 - 107 = 926 mm up.
  const Vec3 flange =
      load_urdf(dir + "panda.urdf", "panda_link0", "panda_link8").end_effector(std::vector<double>(7, 0.0));
  CHECK((flange - Vec3(88, 0, 926)).norm() < 1e-9);
}

namespace {
// The arm of kArm with collision geometry: a cylinder on l1 (0.2 m long, r 0.05, centred 0.1 m up
// its z), a sphere on l2, a box on the tool (0.02 x 0.3 x 0.04: longest along y) and a mesh on the
// slider (off the chain: not read).
std::string arm_with_geometry(const std::string& l2_geometry = "<sphere radius=\"0.03\"/>") {
  std::string text = kArm;
  auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("<link name=\"l1\"/>",
          "<link name=\"l1\"><collision><origin xyz=\"0 0 0.1\"/><geometry><cylinder radius=\"0.05\" "
          "length=\"0.2\"/></geometry></collision></link>");
  replace("<link name=\"l2\"/>", "<link name=\"l2\"><collision><origin xyz=\"0 0 0.2\"/><geometry>" + l2_geometry +
                                     "</geometry></collision></link>");
  replace("<link name=\"tool\"/>",
          "<link name=\"tool\"><collision><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><geometry><box size=\"0.02 0.3 "
          "0.04\"/></geometry></collision></link>");
  replace("<link name=\"slider\"/>",
          "<link name=\"slider\"><collision><geometry><mesh filename=\"slider.stl\"/></geometry></collision></link>");
  return text;
}
std::string scenario_on(const std::filesystem::path& urdf, const std::string& extra) {
  return "name: u\nrobot:\n  urdf: " + urdf.string() + "\n  base_link: base\n  tip_link: tool\n" + extra +
         "motion: {start: [0, 0], goal: [0.5, 0.5], duration: 10, samples: 11}\n"
         "limits: {velocity: 1, acceleration: 1}\nobstacles: []\nbounds: {lower: -1e-4, upper: 1e-4}\n";
}
}  // namespace

TEST_CASE("urdf: collision cylinders become capsules, spheres stay, boxes get their bounding capsule") {
  const auto file = write("arm_geometry.urdf", arm_with_geometry());
  const UrdfRobot model = load_urdf_model(file, "base", "tool");
  REQUIRE(model.shapes.size() == 3);
  CHECK(model.mesh_links.empty());  // the slider is not on the chain
  // The cylinder: its axis segment from 0 to 200 mm up l1's z, radius 50 mm.
  CHECK(model.shapes[0].link == "l1");
  CHECK((model.shapes[0].from - Vec3(0, 0, 0)).norm() < 1e-9);
  CHECK((model.shapes[0].to - Vec3(0, 0, 200)).norm() < 1e-9);
  CHECK(model.shapes[0].radius == Approx(50));
  CHECK(model.shapes[1].from == model.shapes[1].to);
  CHECK(model.shapes[1].radius == Approx(30));
  // The box: along y (its longest side, 300 mm), radius half the x-z diagonal, sqrt(20^2 + 40^2) / 2.
  CHECK((model.shapes[2].from - Vec3(0, -150, 0)).norm() < 1e-9);
  CHECK((model.shapes[2].to - Vec3(0, 150, 0)).norm() < 1e-9);
  CHECK(model.shapes[2].radius == Approx(std::sqrt(20.0 * 20.0 + 40.0 * 40.0) / 2));
  // As a scenario: three capsules at the poses by hand (q = 0: l1 from the 300 mm joint, l2's
  // sphere 400 + 200 mm up, the tool's box 100 mm above l2).
  const Scenario s = parse_scenario(scenario_on(file, ""), "u.yaml");
  REQUIRE(s.capsules.size() == 3);
  std::vector<Vec3> points(s.robot.arm_point_count());
  s.robot.arm_points(std::vector<double>{0.0, 0.0}, points);
  CHECK((points[s.capsules[0].a] - Vec3(0, 0, 300)).norm() < 1e-9);
  CHECK((points[s.capsules[0].b] - Vec3(0, 0, 500)).norm() < 1e-9);
  CHECK((points[s.capsules[1].a] - Vec3(0, 0, 900)).norm() < 1e-9);
  // l2 is yawed by 90 deg: the box's y is the base's -x.
  CHECK((points[s.capsules[2].a] - Vec3(150, 0, 800)).norm() < 1e-9);
  CHECK((points[s.capsules[2].b] - Vec3(-150, 0, 800)).norm() < 1e-9);
  // link_radius selects the polyline: no capsules.
  CHECK(parse_scenario(scenario_on(file, "  link_radius: 20\n"), "u.yaml").capsules.empty());
  // Padding grows them all.
  CHECK(parse_scenario(scenario_on(file, "  padding: 10\n"), "u.yaml").capsules[0].radius == Approx(60));
}

TEST_CASE("urdf: a mesh on the chain needs robot.capsules for its link") {
  const auto file = write("arm_mesh.urdf", arm_with_geometry("<mesh filename=\"l2.stl\"/>"));
  const UrdfRobot model = load_urdf_model(file, "base", "tool");
  REQUIRE(model.mesh_links == std::vector<std::string>{"l2"});
  try {
    parse_scenario(scenario_on(file, ""), "u.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("robot.urdf") && Catch::Contains("link 'l2' has mesh collision geometry"));
  }
  // Capsules given for l2 replace its mesh; the other links keep the URDF's.
  const Scenario s = parse_scenario(
      scenario_on(file, "  capsules:\n    - {link: l2, from: [0, 0, 0], to: [0, 0, 100], radius: 25}\n"), "u.yaml");
  REQUIRE(s.capsules.size() == 3);
  CHECK(s.capsules[0].link == "l1");
  CHECK(s.capsules[1].link == "tool");
  CHECK(s.capsules[2].link == "l2");
  CHECK(s.capsules[2].radius == 25);
  // Or the polyline, which reads no collision geometry.
  CHECK(parse_scenario(scenario_on(file, "  geometry: polyline\n"), "u.yaml").capsules.empty());
}

TEST_CASE("urdf: the shipped robots' capsules load, and no self-collision pair touches at the shelf motion's ends") {
  const Scenario s = load_scenario(std::string(SEXTIC_SOURCE_DIR) + "/configs/panda_shelf_capsules.yaml");
  // 9 capsules on the arm's links, 5 on the hand and fingers (panda_link8's).
  CHECK(s.capsules.size() == 14);
  // Not adjacent, not allowed: 13 pairs among the arm's links, and the hand's 5 capsules against
  // the 6 of links 0, 1, 2, 3 and 5 (link5 has two).
  CHECK(s.self_pairs.size() == 13 + 5 * 6);
  const TrajectoryProblem problem(s);
  CHECK_FALSE(problem.endpoint_collision().has_value());
}

TEST_CASE("urdf: the Panda's hand and fingers hang from the flange, enclosing MotionBenchMaker's spheres") {
  const UrdfRobot panda = load_urdf_model(std::string(SEXTIC_SOURCE_DIR) + "/configs/robots/panda.urdf",
                                          "panda_link0", "panda_link8");
  std::vector<LinkShape> hand;
  for (const LinkShape& s : panda.shapes)
    if (s.link == "panda_link8") hand.push_back(s);
  REQUIRE(hand.size() == 5);
  // By hand: the hand frame is the flange's turned by -45 degrees about its z, so a point (0, y, z)
  // of the hand is (y / sqrt 2, y / sqrt 2, z) in the flange's frame (mm). The hand's rows run
  // across it, y from -75 to 75 mm, at z = 10, 30, 50 mm (radii 28, 26, 24: the spheres'); each
  // finger hangs at y = +-65, z = 58.4 and runs from its sphere at (0, +-15, 22) to the one at
  // (0, +-8, 44) in its frame (radius 12).
  const double c = std::sqrt(0.5);
  auto in_flange = [&](double y, double z) { return Vec3(c * y, c * y, z); };
  auto ends_are = [&](const LinkShape& s, const Vec3& p, const Vec3& q) {
    return ((s.from - p).norm() < 1e-9 && (s.to - q).norm() < 1e-9) ||
           ((s.from - q).norm() < 1e-9 && (s.to - p).norm() < 1e-9);
  };
  const std::array<double, 3> row_z{10, 30, 50}, row_r{28, 26, 24};
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(ends_are(hand[i], in_flange(-75, row_z[i]), in_flange(75, row_z[i])));
    CHECK(hand[i].radius == Approx(row_r[i]).epsilon(1e-12));
  }
  CHECK(ends_are(hand[3], in_flange(65 + 15, 58.4 + 22), in_flange(65 + 8, 58.4 + 44)));
  CHECK(ends_are(hand[4], in_flange(-65 - 15, 58.4 + 22), in_flange(-65 - 8, 58.4 + 44)));
  CHECK(hand[3].radius == Approx(12).epsilon(1e-12));
  CHECK(hand[4].radius == Approx(12).epsilon(1e-12));
  // Independently, from the spherized model itself: each of its hand's and fingers' 22 spheres
  // (in the flange's frame too) lies inside one of these capsules.
  const UrdfRobot spherized =
      load_urdf_model(std::string(SEXTIC_SOURCE_DIR) + "/data/motionbenchmaker/panda/panda_spherized.urdf",
                      "panda_link0", "panda_link8");
  std::size_t spheres = 0;
  for (const LinkShape& ball : spherized.shapes) {
    if (ball.link != "panda_link8") continue;
    ++spheres;
    REQUIRE(ball.from == ball.to);
    const bool enclosed = std::any_of(hand.begin(), hand.end(), [&](const LinkShape& capsule) {
      const double gap = segment_pair_distance(capsule.from, capsule.to, ball.from, ball.from).distance;
      return gap + ball.radius <= capsule.radius + 1e-9;
    });
    INFO("sphere at " << ball.from.transpose() << ", radius " << ball.radius);
    CHECK(enclosed);
  }
  CHECK(spheres == 22);
  // The flange itself carries none; its attached links are known by name.
  const auto& rigid = panda.rigid_links;
  for (const char* link : {"panda_hand", "panda_leftfinger", "panda_rightfinger"})
    CHECK(std::find(rigid.begin(), rigid.end(), std::pair<std::string, std::string>(link, "panda_link8")) !=
          rigid.end());
}

TEST_CASE("urdf: a DOCTYPE, a closed loop and a moving mimic joint are refused with the reason (issue 28)") {
  const std::string arm = kArm;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = arm;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  // A DTD: refused by name, at its line (urdfdom would only say there is no robot element).
  CHECK_THROWS_WITH(load_urdf(write("doctype.urdf", with("<robot name=\"arm\">",
                                                          "<!DOCTYPE robot [<!ENTITY x \"y\">]>\n<robot name=\"arm\">")),
                              "base", "tool"),
                    Catch::Contains("line 2: a <!DOCTYPE> declaration is refused"));
  // A second parent for l2 (the loop base -> l1 -> l2 <- base).
  CHECK_THROWS_WITH(load_urdf(write("loop.urdf", with("<joint name=\"j3\"", "<joint name=\"j0\" type=\"fixed\">"
                                                                           "<parent link=\"base\"/><child link=\"l2\"/></joint>\n"
                                                                           "  <joint name=\"j3\"")),
                              "base", "tool"),
                    Catch::Contains("link 'l2' is the child of two joints") && Catch::Contains("'j0'") &&
                        Catch::Contains("'j2'"));
  // A joint joining a link to itself, and a cycle l1 -> l2 -> l1: refused before urdfdom builds its
  // tree, whose shared pointers would never be freed (fuzz_urdf found the leak).
  CHECK_THROWS_WITH(load_urdf(write("self.urdf", with("<child link=\"l1\"/>", "<child link=\"base\"/>")), "base",
                              "tool"),
                    Catch::Contains("joint 'j1' joins link 'base' to itself: a closed loop"));
  CHECK_THROWS_WITH(load_urdf(write("cycle.urdf", with("<parent link=\"base\"/><child link=\"l1\"/>",
                                                       "<parent link=\"l2\"/><child link=\"l1\"/>")),
                              "base", "tool"),
                    Catch::Contains("form a closed loop of links") && Catch::Contains("'j1'") &&
                        Catch::Contains("'j2'") && Catch::Contains("is its own ancestor"));
  // The same loops in XML that urdfdom's reader (TinyXML 1) accepts and a stricter one refuses: an
  // unquoted attribute, "--" inside a comment. Checked on a stricter reader's tree, these reached
  // urdfdom unchecked and the walk from the tip never ended (fuzz_urdf). j2 joining l2 to itself
  // leaves l2 on the walk from the tool (the fuzzer's case); the cycle is l1 -> l2 -> l1.
  for (const std::string& lenient : {std::string("<robot name=arm>"),
                                     std::string("<!-- lenient -- XML -->\n<robot name=\"arm\">")}) {
    INFO(lenient);
    const auto loose = [&](const std::string& from, const std::string& to) {
      std::string text = with(from, to);
      const std::string robot = "<robot name=\"arm\">";
      return text.replace(text.find(robot), robot.size(), lenient);
    };
    CHECK(load_urdf(write("lenient.urdf", loose("<robot", "<robot")), "base", "tool").dof() == 2);
    CHECK_THROWS_WITH(load_urdf(write("lenient_self.urdf", loose("<parent link=\"l1\"/><child link=\"l2\"/>",
                                                                 "<parent link=\"l2\"/><child link=\"l2\"/>")),
                                "base", "tool"),
                      Catch::Contains("joint 'j2' joins link 'l2' to itself: a closed loop"));
    CHECK_THROWS_WITH(load_urdf(write("lenient_cycle.urdf", loose("<parent link=\"base\"/><child link=\"l1\"/>",
                                                                  "<parent link=\"l2\"/><child link=\"l1\"/>")),
                                "base", "tool"),
                      Catch::Contains("form a closed loop of links") && Catch::Contains("is its own ancestor"));
  }
  // j2 mimicking j1: not an independent variable.
  CHECK_THROWS_WITH(load_urdf(write("mimic.urdf", with("<limit velocity=\"2.5\" effort=\"10\"/></joint>",
                                                       "<limit velocity=\"2.5\" effort=\"10\"/><mimic joint=\"j1\"/></joint>")),
                              "base", "tool"),
                    Catch::Contains("joint 'j2' mimics joint 'j1'"));
  // A fixed joint carrying <mimic> moves nothing and stays fine.
  CHECK(load_urdf(write("fixed_mimic.urdf", with("<origin xyz=\"0 0 0.1\"/></joint>",
                                                 "<origin xyz=\"0 0 0.1\"/><mimic joint=\"j1\"/></joint>")),
                  "base", "tool")
            .dof() == 2);
  // urdfdom's own reason is in the message, and nothing of it on the console.
  CHECK_THROWS_WITH(load_urdf(write("orphan.urdf", with("<child link=\"l1\"/>", "<child link=\"nowhere\"/>")), "base", "tool"),
                    Catch::Contains("is not a valid URDF file (urdfdom: "));
}
