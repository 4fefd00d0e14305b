// The fcl checker against FCL's own API (built only with SEXTIC_WITH_FCL); the tests that use the
// checker by name are in test_collision.cpp.
#include <catch2/catch.hpp>

#include <array>
#include <memory>
#include <random>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "sextic/collision/fcl_checker.hpp"

using namespace sextic;

TEST_CASE("the fcl checker's distances agree with FCL's own GJK distance") {
  // Its clearances come from the exact distance functions; FCL's GJK (libccd) is the independent
  // reference, for capsules against rotated boxes, spheres and cylinders that they do not touch.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-500, 500), angle(-3, 3), size(40, 300);
  int compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    const Vec3 center(coordinate(rng) * 0.3, coordinate(rng) * 0.3, coordinate(rng) * 0.3);
    Obstacle obstacle;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    switch (trial % 3) {
      case 0: {
        const Vec3 dims(size(rng), size(rng), size(rng));
        obstacle = Box{center, dims, rotation};
        geometry = std::make_shared<fcl::Boxd>(dims);
        break;
      }
      case 1: {
        const double r = 0.5 * size(rng);
        obstacle = Sphere{center, r};
        geometry = std::make_shared<fcl::Sphered>(r);
        break;
      }
      default: {
        const double r = 0.3 * size(rng), length = size(rng);
        obstacle = Cylinder{center, r, length, rotation};
        geometry = std::make_shared<fcl::Cylinderd>(r, length);
        break;
      }
    }
    const double radius = trial % 2 ? 10.0 : 0.0;
    const std::array<Vec3, 2> link{Vec3(coordinate(rng), coordinate(rng), coordinate(rng)),
                                   Vec3(coordinate(rng), coordinate(rng), coordinate(rng))};
    fcl::Transform3d obstacle_pose = fcl::Transform3d::Identity();
    obstacle_pose.linear() = std::holds_alternative<Sphere>(obstacle) ? Mat3::Identity() : rotation;
    obstacle_pose.translation() = center;
    const Vec3 axis = link[1] - link[0];
    fcl::Transform3d link_pose = fcl::Transform3d::Identity();
    link_pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
    link_pose.translation() = 0.5 * (link[0] + link[1]);
    const auto capsule = std::make_shared<fcl::Capsuled>(radius, axis.norm());
    fcl::CollisionObjectd a(capsule, link_pose), b(geometry, obstacle_pose);
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    fcl::distance(&a, &b, request, result);
    if (result.min_distance < 1.0) continue;  // touching or nearly: GJK's depth is not compared
    const FclChecker checker(World{{obstacle}, radius});
    INFO("trial " << trial);
    CHECK(checker.clearance(link).clearance == Approx(result.min_distance).margin(1e-3));
    ++compared;
  }
  CHECK(compared > 300);
}
