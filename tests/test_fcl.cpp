// The fcl checker against FCL's own API (built only with SEXTIC_WITH_FCL); the tests that use the
// checker by name are in test_collision.cpp.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "sextic/collision/fcl_checker.hpp"

using namespace sextic;

namespace {

// A rotated box, sphere or cylinder (kind 0, 1, 2) near the origin, as Sextic and FCL each take it.
struct TestShape {
  Obstacle obstacle;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
};
TestShape random_shape(std::mt19937_64& rng, int kind, std::uniform_real_distribution<double>& coordinate) {
  std::uniform_real_distribution<double> angle(-3, 3), size(40, 300);
  const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
  const Vec3 center(coordinate(rng) * 0.3, coordinate(rng) * 0.3, coordinate(rng) * 0.3);
  TestShape shape;
  shape.pose.linear() = rotation;
  shape.pose.translation() = center;
  switch (kind) {
    case 0: {
      const Vec3 dims(size(rng), size(rng), size(rng));
      shape.obstacle = Box{center, dims, rotation};
      shape.geometry = std::make_shared<fcl::Boxd>(dims);
      break;
    }
    case 1: {
      const double r = 0.5 * size(rng);
      shape.obstacle = Sphere{center, r};
      shape.geometry = std::make_shared<fcl::Sphered>(r);
      shape.pose.linear() = Mat3::Identity();
      break;
    }
    default: {
      const double r = 0.3 * size(rng), length = size(rng);
      shape.obstacle = Cylinder{center, r, length, rotation};
      shape.geometry = std::make_shared<fcl::Cylinderd>(r, length);
      break;
    }
  }
  return shape;
}

// The pose of FCL's capsule along the link [a, b] (z along the link, centred), as the checker places it.
fcl::Transform3d link_pose(const std::array<Vec3, 2>& link) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), link[1] - link[0]).toRotationMatrix();
  pose.translation() = 0.5 * (link[0] + link[1]);
  return pose;
}

// FCL's own verdict on the capsule of `radius` around the link, against the shape.
bool fcl_collides(const std::array<Vec3, 2>& link, double radius, const TestShape& shape) {
  fcl::CollisionObjectd a(std::make_shared<fcl::Capsuled>(radius, (link[1] - link[0]).norm()), link_pose(link));
  fcl::CollisionObjectd b(shape.geometry, shape.pose);
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

}  // namespace

TEST_CASE("the fcl checker's distances agree with FCL's own GJK distance") {
  // Its clearances come from the exact distance functions; FCL's GJK (libccd) is the independent
  // reference, for capsules against rotated boxes, spheres and cylinders that they do not touch.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-500, 500);
  int compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const TestShape shape = random_shape(rng, trial % 3, coordinate);
    const double radius = trial % 2 ? 10.0 : 0.0;
    const std::array<Vec3, 2> link{Vec3(coordinate(rng), coordinate(rng), coordinate(rng)),
                                   Vec3(coordinate(rng), coordinate(rng), coordinate(rng))};
    const auto capsule = std::make_shared<fcl::Capsuled>(radius, (link[1] - link[0]).norm());
    fcl::CollisionObjectd a(capsule, link_pose(link)), b(shape.geometry, shape.pose);
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    fcl::distance(&a, &b, request, result);
    if (result.min_distance < 1.0) continue;  // touching or nearly: GJK's depth is not compared
    const FclChecker checker(World{{shape.obstacle}, radius});
    INFO("trial " << trial);
    CHECK(checker.clearance(link).clearance == Approx(result.min_distance).margin(1e-3));
    ++compared;
  }
  CHECK(compared > 300);
}

TEST_CASE("the fcl checker's capsules: contact as FCL's collide() says, right at the surface too") {
  // The contact test skips FCL where a closed-form bound puts the link more than a micrometre away.
  // Each segment's exact distance d to a rotated box, sphere or cylinder (closed form; Brent's
  // search to 1e-9 mm for the cylinder) sets the capsule's radius d - delta: apart by delta, or
  // overlapping when delta < 0, from 1 mm to 0.1 um either side. The reference is FCL's own
  // collide() on the same capsule: a bound above the distance, or a threshold below FCL's
  // tolerance, would skip a contact.
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> coordinate(-400, 400);
  int compared = 0, contacts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const TestShape shape = random_shape(rng, trial % 3, coordinate);
    const Obstacle& obstacle = shape.obstacle;
    const std::array<Vec3, 2> link{Vec3(coordinate(rng), coordinate(rng), coordinate(rng)),
                                   Vec3(coordinate(rng), coordinate(rng), coordinate(rng))};
    const double d = segment_signed_distance(obstacle, link[0], link[1], 1e-9);
    const double bound = segment_distance_lower_bound(obstacle, link[0], link[1]);
    INFO("trial " << trial << ", " << shape_name(obstacle) << ", distance " << d << ", bound " << bound);
    if (std::holds_alternative<Cylinder>(obstacle))
      CHECK(bound <= d + 1e-9);
    else if (d > 0.0)
      CHECK(bound == d);  // exact apart
    else
      CHECK(bound <= 0.0);
    if (!(d > 2.0)) continue;
    for (const double delta : {1.0, 0.05, 0.01, 2e-3, 1.5e-3, 5e-4, 1e-4, -1e-4, -5e-4, -1e-3, -0.01, -1.0}) {
      const double radius = d - delta;
      const bool fcl_says = fcl_collides(link, radius, shape);
      INFO("delta " << delta);
      CHECK(FclChecker(World{{obstacle}, radius}).in_collision(link) == fcl_says);
      CHECK(fcl_says == (delta < 0.0));  // FCL itself, 0.1 um from the surface
      ++compared;
      contacts += fcl_says ? 1 : 0;
    }
  }
  CHECK(compared > 3000);
  CHECK(contacts > 1200);
}

TEST_CASE("the fcl checker's capsules: a link nearly parallel to a cylinder's axis, as FCL says") {
  // Segments within 1e-6 rad of parallel are taken for parallel by segment_pair_distance(), which
  // the cylinder's bound uses: a 4 m link tilted 9e-7 rad toward the axis is measured from its far
  // end, 3.6 um too far, unless the bound allows for it. Radii set as above, against FCL's collide().
  const Mat3 rotation = rotation_from_rpy(0.4, -0.3, 1.1);
  const Vec3 center(100, -50, 30), axis = rotation.col(2), side = rotation.col(0);
  const double r = 40.0, length = 5000.0, gap = 5.0;
  TestShape shape{Cylinder{center, r, length, rotation}, std::make_shared<fcl::Cylinderd>(r, length)};
  shape.pose.linear() = rotation;
  shape.pose.translation() = center;
  const Obstacle& obstacle = shape.obstacle;
  int compared = 0;
  for (const double tilt : {0.0, 3e-7, 9e-7, 3e-6}) {
    const std::array<Vec3, 2> link{center + (r + gap) * side - 2000.0 * axis,
                                   center + (r + gap - 4000.0 * tilt) * side + 2000.0 * axis};
    const double d = segment_signed_distance(obstacle, link[0], link[1], 1e-9);
    INFO("tilt " << tilt << ", distance " << d);
    CHECK(d == Approx(gap - 4000.0 * tilt).margin(1e-6));
    CHECK(segment_distance_lower_bound(obstacle, link[0], link[1]) <= d + 1e-9);
    for (const double delta : {0.01, 2e-3, 5e-4, -1e-4, -5e-4, -1e-3, -0.01}) {
      const double radius = d - delta;
      const bool fcl_says = fcl_collides(link, radius, shape);
      INFO("delta " << delta);
      CHECK(FclChecker(World{{obstacle}, radius}).in_collision(link) == fcl_says);
      CHECK(fcl_says == (delta < 0.0));
      ++compared;
    }
  }
  CHECK(compared == 28);
}

TEST_CASE("the fcl checker's spheres: contact as FCL's GJK says, clearance <= 0 to the bit, steps as link by link") {
  // A robot of spheres (links whose two ends are one point, tested in closed form and in vector
  // loops) with one capsule among them (FCL's narrow phase), against rotated boxes, spheres and
  // cylinders. The independent reference for contact is FCL's own collide() on a sphere, away from
  // the surface (where GJK's tolerance decides); clearance() and segment_distance() are the
  // scalar expressions the loops must match.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coordinate(-350, 350), angle(-3, 3), size(40, 200), radius(5, 40);
  std::vector<Obstacle> obstacles;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;
  std::vector<fcl::Transform3d> poses;
  for (int i = 0; i < 9; ++i) {
    const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    const Vec3 center(coordinate(rng) * 0.6, coordinate(rng) * 0.6, coordinate(rng) * 0.6);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = center;
    if (i % 3 == 0) {
      const Vec3 dims(size(rng), size(rng), size(rng));
      obstacles.push_back(Box{center, dims, rotation});
      geometry.push_back(std::make_shared<fcl::Boxd>(dims));
      pose.linear() = rotation;
    } else if (i % 3 == 1) {
      const double r = 0.4 * size(rng);
      obstacles.push_back(Sphere{center, r});
      geometry.push_back(std::make_shared<fcl::Sphered>(r));
    } else {
      const double r = 0.3 * size(rng), length = size(rng);
      obstacles.push_back(Cylinder{center, r, length, rotation});
      geometry.push_back(std::make_shared<fcl::Cylinderd>(r, length));
      pose.linear() = rotation;
    }
    poses.push_back(pose);
  }
  World world{obstacles, 0.0};
  constexpr std::size_t kSpheres = 7;
  for (std::size_t k = 0; k < kSpheres; ++k) world.capsules.push_back({k, k, radius(rng), "s" + std::to_string(k % 4)});
  world.capsules.push_back({kSpheres, kSpheres + 1, 15.0, "capsule"});
  const FclChecker checker(world);
  const ArmLinks links(world);
  // The same robot and obstacles with 60 far boxes after them: more obstacles than the spheres'
  // loops take, so every link goes through the scalar path (and the obstacle tree).
  World far = world;
  for (int i = 0; i < 60; ++i) far.obstacles.push_back(Box{Vec3(1e5 + 300.0 * i, 1e5, 1e5), Vec3(50, 50, 50)});
  const FclChecker scalar(far);
  int agreed = 0, hits = 0, frees = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> arm(kSpheres + 2);
    for (Vec3& p : arm) p = Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
    const PoseClearance clearance = checker.clearance(arm);
    const bool hit = checker.in_collision(arm);
    REQUIRE(hit == (clearance.clearance <= 0.0));
    const PoseClearance expected_clearance = scalar.clearance(arm);
    CHECK(clearance.clearance == expected_clearance.clearance);
    CHECK(clearance.link == expected_clearance.link);
    CHECK(clearance.obstacle == expected_clearance.obstacle);
    CHECK(hit == scalar.in_collision(arm));
    for (const double cutoff : {0.0, 25.0, clearance.clearance + 1.0}) {
      const PoseClearance below = checker.clearance_below(arm, cutoff);
      if (clearance.clearance < cutoff) {  // then it is the clearance itself
        CHECK(below.clearance == clearance.clearance);
        CHECK(below.link == clearance.link);
        CHECK(below.obstacle == clearance.obstacle);
      } else {
        CHECK(below.clearance >= cutoff);
      }
    }
    (hit ? hits : frees) += 1;
    // FCL's verdict, sphere by sphere, where no sphere is within 1e-3 mm of a surface.
    bool fcl_hit = false, near_surface = false;
    for (std::size_t k = 0; k < kSpheres; ++k)
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        const double d = signed_distance(obstacles[o], arm[k]) - world.capsules[k].radius;
        near_surface = near_surface || std::abs(d) < 1e-3;
        fcl::Transform3d at = fcl::Transform3d::Identity();
        at.translation() = arm[k];
        fcl::CollisionObjectd sphere(std::make_shared<fcl::Sphered>(world.capsules[k].radius), at),
            shape(geometry[o], poses[o]);
        fcl::CollisionRequestd request;
        request.gjk_solver_type = fcl::GST_LIBCCD;
        fcl::CollisionResultd result;
        fcl::collide(&sphere, &shape, request, result);
        fcl_hit = fcl_hit || result.isCollision();
      }
    const FclChecker capsule_only(World{obstacles, 15.0});
    fcl_hit = fcl_hit || capsule_only.in_collision(std::vector<Vec3>{arm[kSpheres], arm[kSpheres + 1]});
    if (!near_surface) {
      CHECK(hit == fcl_hit);
      ++agreed;
    }
    // The step: each link's distance over its speed, in link order, as time_lower_bound() computes
    // it from segment_distance() (the spheres' come from the vector loops).
    std::vector<double> speed(world.capsules.size());
    for (double& s : speed) s = size(rng) * (trial % 5 == 0 ? 0.0 : 1.0);
    const LinkSpeeds speeds{speed, {}, 300.0};
    double expected = std::numeric_limits<double>::infinity();
    links.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t g) {
      if (!(speed[link] > 0.0)) return;
      const double reach = speed[link] * expected;
      const double d = checker.segment_distance(arm[i], arm[j], nullptr, g, reach);
      if (d < reach) expected = std::min(expected, time_to_cover(d - 1e-3, speed[link]));
    });
    CHECK(checker.time_lower_bound(arm, speeds) == expected);
    CHECK(scalar.time_lower_bound(arm, speeds) == expected);
  }
  CHECK(agreed > 250);
  CHECK(hits > 30);
  CHECK(frees > 30);
  std::vector<Vec3> bad(kSpheres + 2, Vec3(1000, 1000, 1000));
  bad[kSpheres - 1].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(checker.in_collision(bad), std::invalid_argument);
  CHECK_THROWS_AS(checker.time_lower_bound(bad, LinkSpeeds{{}, {}, 1.0}), std::invalid_argument);
}

TEST_CASE("the fcl checker's spheres among many obstacles: a repeated pose's distances reused, to the bit") {
  // A spherized robot's shape: 48 spheres in 6 clusters (links) along a chain, among 22 obstacles
  // (long boards, some rotated, boxes, spheres, cylinders) in a 1.4 m cube, at poses from clear to
  // deep in contact. The clearance remembers the spheres' distances of its pose, and the time bound
  // and clearance_below() at that pose reuse them; each sphere's own distance is seen through a time
  // bound with that sphere alone moving. The reference is the same robot and obstacles with 60 far
  // boxes after them, whose links take the scalar path (segment_distance() through the obstacle
  // tree). Two checkers asked in turn at one pose must not see each other's values.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> unit(-1, 1), angle(-3, 3), radius(8, 45);
  std::vector<Obstacle> obstacles;
  for (int i = 0; i < 22; ++i) {
    const Vec3 center = 700.0 * Vec3(unit(rng), unit(rng), unit(rng));
    const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    if (i < 12)
      obstacles.push_back(Box{center, Vec3(500 + 100 * unit(rng), 20, 250), i % 2 ? rotation : Mat3::Identity()});
    else if (i < 16)
      obstacles.push_back(Box{center, Vec3(80, 60, 120) * (1.5 + unit(rng)), rotation});
    else if (i < 19)
      obstacles.push_back(Sphere{center, 60 + 30 * unit(rng)});
    else
      obstacles.push_back(Cylinder{center, 40 + 20 * unit(rng), 200 + 80 * unit(rng), rotation});
  }
  constexpr std::size_t kClusters = 6, kPerCluster = 8, kSpheres = kClusters * kPerCluster;
  World world{obstacles, 0.0};
  for (std::size_t k = 0; k < kSpheres; ++k)
    world.capsules.push_back({k, k, radius(rng), "link" + std::to_string(k / kPerCluster)});
  World far = world;
  for (int i = 0; i < 60; ++i) far.obstacles.push_back(Box{Vec3(1e5 + 300.0 * i, 1e5, 1e5), Vec3(50, 50, 50)});
  World moved = world;  // the same robot, other obstacles
  for (Obstacle& o : moved.obstacles) std::visit([](auto& shape) { shape.center += Vec3(35, -20, 10); }, o);
  World moved_far = moved;
  moved_far.obstacles = far.obstacles;
  for (std::size_t o = 0; o < moved.obstacles.size(); ++o) moved_far.obstacles[o] = moved.obstacles[o];
  const FclChecker checker(world), scalar(far), other(moved), other_scalar(moved_far);
  REQUIRE(checker.time_bound_clears_contact());
  REQUIRE(checker.clearance_decides_contact());
  int clear = 0, touching = 0;
  std::vector<Vec3> previous;
  for (int trial = 0; trial < 250; ++trial) {
    // A chain of clusters: each 100 to 200 mm from the last, its spheres within 60 mm of its centre.
    std::vector<Vec3> arm(kSpheres);
    Vec3 at = 300.0 * Vec3(unit(rng), unit(rng), unit(rng));
    for (std::size_t cluster = 0; cluster < kClusters; ++cluster) {
      at += (150.0 + 50.0 * unit(rng)) * Vec3(unit(rng), unit(rng), unit(rng)).normalized();
      for (std::size_t k = 0; k < kPerCluster; ++k)
        arm[cluster * kPerCluster + k] = at + 60.0 * Vec3(unit(rng), unit(rng), unit(rng));
    }
    std::vector<double> speed(kSpheres);
    for (double& v : speed) v = 100.0 + 900.0 * std::abs(unit(rng));
    const LinkSpeeds speeds{speed, {}, 1000.0};
    auto same = [](const PoseClearance& a, const PoseClearance& b) {
      CHECK(std::bit_cast<std::uint64_t>(a.clearance) == std::bit_cast<std::uint64_t>(b.clearance));
      CHECK(a.link == b.link);
      CHECK(a.obstacle == b.obstacle);
    };
    // This pose, the last trial's pose (a pose the kept distances are not for: no stale values),
    // this one twice; at each, the other checker at the same pose in between, then
    // clearance_below() and the time bound, which take the kept distances.
    for (const std::vector<Vec3>* pose : {&arm, previous.empty() ? &arm : &previous, &arm, &arm}) {
      const PoseClearance expected = scalar.clearance(*pose);
      same(checker.clearance(*pose), expected);
      same(other.clearance(*pose), other_scalar.clearance(*pose));
      same(checker.clearance(*pose), expected);
      for (const double cutoff : {-40.0, 0.0, 30.0, expected.clearance + 1.0}) {
        const PoseClearance below = checker.clearance_below(*pose, cutoff);
        if (expected.clearance < cutoff)
          same(below, expected);
        else
          CHECK(below.clearance >= cutoff);
      }
      CHECK(checker.time_lower_bound(*pose, speeds) == scalar.time_lower_bound(*pose, speeds));
      CHECK(checker.in_collision(*pose) == (expected.clearance <= 0.0));
    }
    // Each sphere's own distance, seen through a time bound with only that sphere moving.
    for (std::size_t k = 0; k < kSpheres; ++k) {
      std::vector<double> one(kSpheres, 0.0);
      one[k] = 500.0;
      const LinkSpeeds alone{one, {}, 500.0};
      CHECK(checker.time_lower_bound(arm, alone) == scalar.time_lower_bound(arm, alone));
    }
    (scalar.clearance(arm).clearance > 0.0 ? clear : touching) += 1;
    previous = arm;
  }
  CHECK(clear > 25);
  CHECK(touching > 25);
}
