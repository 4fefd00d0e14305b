// The general serial chain: hand-derived poses, DH rows written as a chain, batch = scalar.
#include <catch2/catch.hpp>

#include <array>
#include <numbers>
#include <random>

#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/model/obstacle.hpp"
#include "sextic/model/robot.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;
using std::numbers::pi;

namespace {
void check_point_near(const Vec3& got, const Vec3& expected, double margin = 1e-9) {
  CHECK(got.x() == Approx(expected.x()).margin(margin));
  CHECK(got.y() == Approx(expected.y()).margin(margin));
  CHECK(got.z() == Approx(expected.z()).margin(margin));
}

ChainJoint joint(Vec3 xyz, Vec3 rpy, Vec3 axis, JointType type = JointType::revolute) {
  ChainJoint j;
  j.type = type;
  j.origin.translation = xyz;
  j.origin.rotation = rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
  j.axis = axis;
  return j;
}
}  // namespace

TEST_CASE("rotation_from_rpy follows URDF: RotZ(yaw) RotY(pitch) RotX(roll)") {
  // roll = 90 deg alone maps y to z; yaw = 90 deg alone maps x to y; together x -> y, y -> z.
  const Mat3 r = rotation_from_rpy(pi / 2, 0, pi / 2);
  check_point_near(r * Vec3::UnitX(), Vec3::UnitY());
  check_point_near(r * Vec3::UnitY(), Vec3::UnitZ());
  check_point_near(r * Vec3::UnitZ(), Vec3::UnitX());
  // pitch = 90 deg maps z to x.
  check_point_near(rotation_from_rpy(0, pi / 2, 0) * Vec3::UnitZ(), Vec3::UnitX());
}

TEST_CASE("chain: a planar arm with x axes, a fixed joint and a tool, derived by hand") {
  // Joint 1 turns about z at the base; joint 2 sits 300 mm up and turns about x; a fixed joint
  // adds 200 mm along the link's y; the tool is 100 mm further along y.
  std::vector<ChainJoint> joints{joint({0, 0, 0}, {0, 0, 0}, {0, 0, 1}), joint({0, 0, 300}, {0, 0, 0}, {1, 0, 0}),
                                 joint({0, 200, 0}, {0, 0, 0}, {0, 0, 1}, JointType::fixed)};
  Rigid tool;
  tool.translation = Vec3(0, 100, 0);
  const Robot robot(joints, tool);
  REQUIRE(robot.dof() == 2);
  REQUIRE(!robot.is_dh());
  // q = (90 deg, 90 deg): joint 1 turns y into -x; joint 2 about the (turned) x axis, which is y
  // in the base, turns the link's y into z. The tool is 300 up, then 300 along z: (0, 0, 600).
  check_point_near(robot.end_effector(std::array<double, 2>{pi / 2, pi / 2}), {0, 0, 600});
  // q = (90 deg, 0): the arm points along -x: (-300, 0, 300).
  check_point_near(robot.end_effector(std::array<double, 2>{pi / 2, 0}), {-300, 0, 300});
  // Polyline: base, frame 2 (300 up; frame 1 has no offset), the tool.
  REQUIRE(robot.arm_point_count() == 3);
  std::array<Vec3, 3> points;
  robot.arm_points(std::array<double, 2>{0, -pi / 2}, points);
  check_point_near(points[1], {0, 0, 300});
  check_point_near(points[2], {0, 0, 0});  // 300 along -z from (0, 0, 300)
  // The fixed joint's child link sits at frame 2 with the 200 mm offset, turned by Q^T.
  REQUIRE(robot.links().size() == 4);
  CHECK(robot.links()[3].frame == 2);
  std::array<Rigid, 2> frames;
  robot.forward_kinematics(std::array<double, 2>{0, 0}, frames);
  check_point_near(robot.link_pose(frames, 3).translation, {0, 200, 300});
  check_point_near(robot.link_pose(frames, 3).rotation * Vec3::UnitZ(), Vec3::UnitZ());
  // Reach: joint 1 moves points up to 300 + 300 mm away, joint 2 up to 300 mm.
  const auto reach = robot.joint_reach();
  CHECK(reach[0] == Approx(600));
  CHECK(reach[1] == Approx(300));
}

TEST_CASE("chain: DH rows written as a chain give the same end effector", "[chain]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-pi, pi);
  for (const DhConvention convention : {DhConvention::modified, DhConvention::standard}) {
    const Robot dh({{0, 0, 144, 0},
                    {0, pi / 2, 0, -pi / 2},
                    {264, 0, 0, 0},
                    {236, 0, 106, -pi / 2},
                    {0, pi / 2, 114, 0},
                    {0, -pi / 2, 67, 0.3}},
                   convention);
    const Robot chain(dh.joints(), dh.tool());
    for (int trial = 0; trial < 200; ++trial) {
      std::array<double, 6> q;
      for (double& v : q) v = angle(rng);
      check_point_near(chain.end_effector(q), dh.end_effector(q), 1e-9);
    }
  }
}

TEST_CASE("chain: the batched kinematics agree with the scalar ones to the last bit; axes by differences", "[chain]") {
  std::vector<ChainJoint> joints{joint({0, 0, 333}, {0, 0, 0}, {0, 0, 1}), joint({0, 0, 0}, {-pi / 2, 0, 0}, {0, 0, 1}),
                                 joint({0, -316, 0}, {pi / 2, 0, 0}, {0, 0, 1}),
                                 joint({82.5, 0, 0}, {pi / 2, 0, 0}, {0, 1, 1}),
                                 joint({-82.5, 384, 0}, {-pi / 2, 0.2, 0}, {1, 0, 0})};
  Rigid tool;
  tool.translation = Vec3(10, 20, 107);
  const Robot robot(joints, tool);
  JointBatch q;
  q.samples = kBatchSamples;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (std::size_t j = 0; j < robot.dof(); ++j)
    for (std::size_t k = 0; k < kBatchSamples; ++k) q.q[j][k] = angle(rng);
  ArmBatch batch, with_axes;
  AxisBatch axes;
  robot.arm_points(q, batch);
  robot.arm_points(q, with_axes, axes);
  const std::size_t points = robot.arm_point_count();
  REQUIRE(batch.points == points);
  for (std::size_t k = 0; k < kBatchSamples; ++k) {
    std::array<double, 5> pose;
    for (std::size_t j = 0; j < 5; ++j) pose[j] = q.q[j][k];
    std::vector<Vec3> scalar(points);
    robot.arm_points(pose, scalar);
    for (std::size_t p = 0; p < points; ++p) {
      CHECK(batch.point(p, k) == scalar[p]);
      CHECK(with_axes.point(p, k) == scalar[p]);
    }
    // d(tool)/dq_j = dir_j x (tool - point_j), against central differences.
    for (std::size_t j = 0; j < 5; ++j) {
      auto moved = pose;
      const double h = 1e-6;
      moved[j] += h;
      const Vec3 plus = robot.end_effector(moved);
      moved[j] -= 2 * h;
      const Vec3 minus = robot.end_effector(moved);
      const Vec3 expected = (plus - minus) / (2 * h);
      const Vec3 got = axes.axis_direction(j, k).cross(scalar.back() - axes.axis_point(j, k));
      check_point_near(got, expected, 1e-5);
    }
  }
}

TEST_CASE("scenario: a robot written as joints, with limits taken from the robot") {
  const Scenario s = parse_scenario(R"(
robot:
  joints:
    - {name: j1, xyz: [0, 0, 100], axis: [0, 0, 1], limit: [-2, 2], velocity: 1.5, acceleration: 4}
    - {name: j2, type: continuous, xyz: [0, 0, 200], rpy: [pi/2, 0, 0], axis: [0, 0, 1], velocity: 2, acceleration: 5}
  tool: {xyz: [0, 300, 0]}
  link_radius: 10
motion: {start: [0, 0], goal: [1, 1], duration: 5}
bounds: {lower: -1, upper: 1}
)",
                                    "chain.yaml");
  REQUIRE(s.robot.dof() == 2);
  CHECK(s.velocity_limit == std::vector<double>{1.5, 2});
  CHECK(s.acceleration_limit == std::vector<double>{4, 5});
  CHECK(s.robot.joint_limits()[0]->upper == 2);
  CHECK(!s.robot.joint_limits()[1]);
  // q = 0: up 300 mm; j2's frame has its z along -y of the base (roll 90 deg), the tool's
  // (0, 300, 0) in it is 300 mm up: (0, 0, 600).
  check_point_near(s.robot.end_effector(std::array<double, 2>{0, 0}), {0, 0, 600});
}

TEST_CASE("scenario: a chain's geometry is checked like DH rows, with the place of the fault") {
  auto chain = [](const std::string& robot) {
    return "robot:\n" + robot +
           "motion: {start: [0], goal: [1], duration: 5}\nlimits: {velocity: 1, acceleration: 1}\nbounds: {lower: -1, "
           "upper: 1}\n";
  };
  // No length at all: the polyline would be one point and miss every obstacle.
  CHECK_THROWS_WITH(
      parse_scenario(chain("  joints: [{type: revolute}]\n"), "c.yaml"),
      "c.yaml:2:11: robot.joints: the arm has no length: every joint origin and the tool point are at the base");
  CHECK_THROWS_WITH(
      parse_scenario(chain("  joints: [{axis: [1e200, 1e200, 1e200]}]\n  tool: {xyz: [0, 0, 1]}\n"), "c.yaml"),
      Catch::StartsWith("c.yaml:2:19: robot.joints[0].axis: the axis must be a finite direction"));
  CHECK_THROWS_WITH(parse_scenario(chain("  joints: [{xyz: [0, 0, 2e6]}]\n"), "c.yaml"),
                    Catch::StartsWith("c.yaml:2:25: robot.joints[0].xyz[2]: must be within the workspace"));
  CHECK_THROWS_WITH(
      parse_scenario(chain("  joints: [{type: revolute}]\n  tool: {xyz: [0, 0, 1]}\n  link_radius: 1e300\n"), "c.yaml"),
      Catch::StartsWith("c.yaml:4:16: robot.link_radius: must be within the workspace"));
  CHECK(parse_scenario(chain("  joints: [{type: revolute}]\n  tool: {xyz: [0, 0, 1]}\n"), "c.yaml").robot.dof() == 1);
}
