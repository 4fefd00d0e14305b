#include <catch2/catch.hpp>

#include <array>
#include <numbers>
#include <random>

#include "sextic/model/robot.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;
using std::numbers::pi;

namespace {
void check_point(const Vec3& got, const Vec3& expected) {
  CHECK(got.x() == Approx(expected.x()).margin(1e-9));
  CHECK(got.y() == Approx(expected.y()).margin(1e-9));
  CHECK(got.z() == Approx(expected.z()).margin(1e-9));
}
}  // namespace

TEST_CASE("paper robot (modified DH): frame origins derived by hand") {
  const Robot robot = paper_scenario().robot;
  REQUIRE(robot.dof() == 6);
  // Row 2 has a = d = 0: its frame coincides with frame 1 and adds no link.
  REQUIRE(robot.arm_point_count() == 6);
  std::array<Rigid, 6> frames;
  // q = 0. By hand: o1 = (0,0,144); R2 = RotX(90) RotZ(-90) = [[0,1,0],[0,0,-1],[-1,0,0]];
  // o3 = o1 - 264 R2 x = (0,0,408); o4 = o3 - 236 R2 x + 106 R2 RotZ(-90) z = (0,-106,644);
  // R4 = [[-1,0,0],[0,0,-1],[0,-1,0]]; o5 = o4 + 114 R4 RotX(90) z = (0,-106,758);
  // R5 = diag(-1,-1,1); o6 = o5 + 67 R5 RotX(-90) z = (0,-173,758).
  const std::array<double, 6> zero{};
  robot.forward_kinematics(zero, frames);
  check_point(frames[0].translation, {0, 0, 144});
  check_point(frames[1].translation, {0, 0, 144});
  check_point(frames[2].translation, {0, 0, 408});
  check_point(frames[3].translation, {0, -106, 644});
  check_point(frames[4].translation, {0, -106, 758});
  check_point(frames[5].translation, {0, -173, 758});
  Mat3 r4;
  r4 << -1, 0, 0, 0, 0, -1, 0, -1, 0;
  CHECK((frames[3].rotation - r4).norm() < 1e-12);
  CHECK((frames[4].rotation - Vec3(-1, -1, 1).asDiagonal().toDenseMatrix()).norm() < 1e-12);

  // q1 = pi/2 turns the whole arm about the base z axis: (x, y, z) -> (-y, x, z).
  const std::array<double, 6> turned{pi / 2, 0, 0, 0, 0, 0};
  check_point(robot.end_effector(turned), {173, 0, 758});
  // q2 = pi/2 (so theta2 = 0), by hand:
  // R2 = RotX(90) = [[1,0,0],[0,0,-1],[0,1,0]], so o3 = o1 - 264 x = (-264, 0, 144).
  const std::array<double, 6> shoulder{0, pi / 2, 0, 0, 0, 0};
  robot.forward_kinematics(shoulder, frames);
  check_point(frames[2].translation, {-264, 0, 144});
  check_point(frames[3].translation, {-500, -106, 144});
}

TEST_CASE("standard DH: planar and spatial arms derived by hand") {
  const Robot planar({{100, 0, 0, 0}, {50, 0, 0, 0}}, DhConvention::standard);
  std::array<Vec3, 3> points;
  planar.arm_points(std::array<double, 2>{0, 0}, points);
  check_point(points[1], {100, 0, 0});
  check_point(points[2], {150, 0, 0});
  planar.arm_points(std::array<double, 2>{pi / 2, -pi / 2}, points);
  check_point(points[1], {0, 100, 0});
  check_point(points[2], {50, 100, 0});

  // Row 1: d = 10, alpha = 90 deg; row 2: a = 20. With q2 = 90 deg: frame 2 = (0, 0, 10) +
  // RotX(90) RotZ(90) (20, 0, 0) = (0, 0, 30).
  const Robot spatial({{0, pi / 2, 10, 0}, {20, 0, 0, 0}}, DhConvention::standard);
  check_point(spatial.end_effector(std::array<double, 2>{0, pi / 2}), {0, 0, 30});
  check_point(spatial.end_effector(std::array<double, 2>{pi / 2, 0}), {0, 20, 10});
  // The offset adds to the joint angle.
  const Robot offset({{0, pi / 2, 10, pi / 2}, {20, 0, 0, 0}}, DhConvention::standard);
  check_point(offset.end_effector(std::array<double, 2>{0, 0}), {0, 20, 10});
}

TEST_CASE("position Jacobian matches central finite differences") {
  const Robot robot = paper_scenario().robot;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(-pi, pi);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<double, 6> q;
    for (double& v : q) v = angle(rng);
    for (std::size_t frame = 1; frame <= 6; ++frame) {
      const auto jacobian = robot.position_jacobian(q, frame);
      std::array<Rigid, 6> plus, minus;
      for (std::size_t j = 0; j < 6; ++j) {
        auto qp = q, qm = q;
        const double h = 1e-6;
        qp[j] += h;
        qm[j] -= h;
        robot.forward_kinematics(qp, plus);
        robot.forward_kinematics(qm, minus);
        const Vec3 fd = (plus[frame - 1].translation - minus[frame - 1].translation) / (2 * h);
        CHECK((jacobian.col(static_cast<Eigen::Index>(j)) - fd).norm() < 1e-5 * (1.0 + fd.norm()));
      }
    }
  }
}
