// The shipped robots' forward kinematics against Orocos KDL (kdl_parser reads the same URDF):
// every link frame's origin and the tool point on 1,000 random poses per robot within the limits.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "sextic/config/urdf.hpp"

using namespace sextic;

namespace {

void compare(const std::string& file, const std::string& base, const std::string& tip) {
  const std::string path = std::string(SEXTIC_SOURCE_DIR) + "/configs/robots/" + file;
  KDL::Tree tree;
  REQUIRE(kdl_parser::treeFromFile(path, tree));
  KDL::Chain chain;
  REQUIRE(tree.getChain(base, tip, chain));
  const Robot robot = load_urdf(path, base, tip);
  REQUIRE(robot.dof() == chain.getNrOfJoints());
  KDL::ChainFkSolverPos_recursive solver(chain);
  std::mt19937 rng(2024);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    KDL::JntArray q(chain.getNrOfJoints());
    std::vector<double> angles(robot.dof());
    for (std::size_t j = 0; j < robot.dof(); ++j) {
      const auto& limit = robot.joint_limits()[j];
      std::uniform_real_distribution<double> pick(limit ? limit->lower : -3.14159, limit ? limit->upper : 3.14159);
      angles[j] = q(static_cast<unsigned>(j)) = pick(rng);
    }
    std::vector<Rigid> frames(robot.dof());
    robot.forward_kinematics(angles, frames);
    // KDL's segment s ends at the child link of the chain's s-th joint (fixed ones included);
    // links()[s + 1] is the same link.
    for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
      KDL::Frame expected;
      REQUIRE(solver.JntToCart(q, expected, static_cast<int>(s) + 1) >= 0);
      const Rigid got = robot.link_pose(frames, s + 1);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(got.translation[i] - 1000.0 * expected.p(i)));
        for (int k = 0; k < 3; ++k) worst = std::max(worst, 1000.0 * std::abs(got.rotation(i, k) - expected.M(i, k)));
      }
    }
    KDL::Frame tool;
    solver.JntToCart(q, tool);
    const Vec3 tip_point = robot.end_effector(angles);
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(tip_point[i] - 1000.0 * tool.p(i)));
  }
  INFO(file << ": largest difference " << worst << " mm (rotations scaled by 1 m)");
  CHECK(worst <= 1e-9);
}

}  // namespace

TEST_CASE("kdl: Franka Panda forward kinematics") { compare("panda.urdf", "panda_link0", "panda_link8"); }
TEST_CASE("kdl: UR5e forward kinematics") { compare("ur5e.urdf", "base_link", "flange"); }
TEST_CASE("kdl: KUKA iiwa 7 forward kinematics") { compare("iiwa7.urdf", "iiwa_link_0", "iiwa_link_ee"); }
