// Link geometry as capsules and self-collision: points fixed in the robot's frames, the capsule
// checkers against one checker per capsule, the segment–segment distance against dense sampling,
// hand-derived self-collision gaps, finite differences of the separations, and the scenario fields.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/model/link_geometry.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/error.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;

namespace {

// A three-joint arm: a vertical link1 (300 mm), then link2 and link3 (400 and 300 mm) turning about
// y; capsules on each link and a sphere at the tool.
std::string arm_yaml(const std::string& q, const std::string& extra_robot = "  self_collision: true\n",
                     const std::string& goal = "") {
  return "name: capsules\n"
         "robot:\n"
         "  joints:\n"
         "    - {axis: [0, 0, 1], limit: [-3.1, 3.1], velocity: 1, acceleration: 1}\n"
         "    - {xyz: [0, 0, 300], axis: [0, 1, 0], limit: [-3.1, 3.1], velocity: 1, acceleration: 1}\n"
         "    - {xyz: [400, 0, 0], axis: [0, 1, 0], limit: [-3.1, 3.1], velocity: 1, acceleration: 1}\n"
         "  tool: {xyz: [300, 0, 0]}\n"
         "  capsules:\n"
         "    - {link: link1, from: [0, 0, 0], to: [0, 0, 300], radius: 50}\n"
         "    - {link: link2, from: [0, 0, 0], to: [400, 0, 0], radius: 40}\n"
         "    - {link: link3, from: [0, 0, 0], to: [300, 0, 0], radius: 30}\n"
         "    - {link: link3, center: [300, 0, 0], radius: 60}\n" +
         extra_robot + "motion: {start: " + q + ", goal: " + (goal.empty() ? q : goal) +
         ", duration: 10, samples: 21}\n"
         "limits: {velocity: 1, acceleration: 1}\n"
         "obstacles: []\n"
         "bounds: {lower: -1e-4, upper: 1e-4}\n";
}

struct Recorded {
  double value = 0.0;
  std::vector<double> gradient;
};
struct RecordingSink final : SmoothTermsSink {
  std::size_t dimension = 0;
  std::map<std::size_t, Recorded> separations;
  void separation(std::size_t index, double distance, const double* gradient) override {
    Recorded r{distance, {}};
    if (gradient) r.gradient.assign(gradient, gradient + dimension);
    separations[index] = r;
  }
  void limits(std::span<const LimitTerm>) override {}
};

}  // namespace

TEST_CASE("geometry points follow their frames, in the batch and the scalar kinematics alike") {
  Scenario s = parse_scenario(arm_yaml("[0.3, -0.4, 1.1]"), "capsules.yaml");
  const Robot& robot = s.robot;
  REQUIRE(robot.polyline_point_count() == 4);  // base, link2's origin, link3's origin, tool
  REQUIRE(robot.arm_point_count() == 4 + 7);   // three capsules of two ends and a sphere's centre
  REQUIRE(s.capsules.size() == 4);
  CHECK(s.capsules[3].a == s.capsules[3].b);
  // Joint j moves a point of link k when j < k; link1's capsule turns with joint 1 only.
  CHECK(robot.moving_joints(s.capsules[0].a) == 1);
  CHECK(robot.moving_joints(s.capsules[1].b) == 2);
  CHECK(robot.moving_joints(s.capsules[3].a) == 3);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  JointBatch q;
  q.samples = kBatchSamples;
  for (std::size_t k = 0; k < kBatchSamples; ++k)
    for (std::size_t j = 0; j < 3; ++j) q.q[j][k] = angle(random);
  ArmBatch batch;
  robot.arm_points(q, batch);
  REQUIRE(batch.points == robot.arm_point_count());
  for (std::size_t k = 0; k < kBatchSamples; ++k) {
    const std::vector<double> qk{q.q[0][k], q.q[1][k], q.q[2][k]};
    std::vector<Vec3> points(robot.arm_point_count());
    robot.arm_points(qk, points);
    std::vector<Rigid> frames(3);
    robot.forward_kinematics(qk, frames);
    for (std::size_t p = 0; p < points.size(); ++p) {
      CHECK(batch.point(p, k) == points[p]);  // to the bit
    }
    // By hand: link1 turns about z, so its capsule stays on the z axis from 0 to 300 mm; link2's
    // ends are frames 2 and 3's origins, link3's sphere is the tool point.
    CHECK((points[s.capsules[0].a] - Vec3::Zero()).norm() == Approx(0.0).margin(1e-9));
    CHECK((points[s.capsules[0].b] - Vec3(0, 0, 300)).norm() == Approx(0.0).margin(1e-9));
    CHECK((points[s.capsules[1].a] - frames[1].translation).norm() == Approx(0.0).margin(1e-9));
    CHECK((points[s.capsules[3].a] - points[robot.polyline_point_count() - 1]).norm() == Approx(0.0).margin(1e-9));
    CHECK((points[s.capsules[2].a] - frames[2].translation).norm() == Approx(0.0).margin(1e-9));
    CHECK((points[s.capsules[1].b] - frames[2].translation).norm() == Approx(0.0).margin(1e-9));
  }
  // The speed bound reaches the geometry points: the sphere's centre is 300 mm past frame 3.
  const auto reach = robot.joint_reach();
  CHECK(reach[2] >= 300.0);
}

TEST_CASE("segment-segment distance: the minimum over a dense grid, never above it") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  auto point = [&] { return Vec3(u(random), u(random), u(random)); };
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a0 = point(), b0 = point();
    Vec3 a1 = point(), b1 = point();
    if (trial % 10 == 0) b1 = b0 + (a1 - a0);  // parallel
    if (trial % 17 == 0) a1 = a0;              // a point
    const SegmentPairDistance d = segment_pair_distance(a0, a1, b0, b1);
    const Vec3 p = a0 + d.s * (a1 - a0), q = b0 + d.t * (b1 - b0);
    CHECK((p - q).norm() == Approx(d.distance).margin(1e-9));
    double grid = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 200;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; j <= kSteps; ++j)
        grid = std::min(grid, (a0 + (i / double(kSteps)) * (a1 - a0) - b0 - (j / double(kSteps)) * (b1 - b0)).norm());
    CHECK(d.distance <= grid + 1e-9);
    // The grid's spacing is at most 1.8 mm along either segment.
    CHECK(d.distance >= grid - 2.0);
  }
}

TEST_CASE("self-collision: the hand-derived gap between link1 and link3's end sphere") {
  // q3 folds link3 back towards link1: its end is at x = 400 + 300 cos q3, z = 300 - 300 sin q3 (in
  // link1's reach), so the sphere (60 mm) is 400 + 300 cos q3 - 50 - 60 from link1's capsule. The
  // nearer pair wins over link3's own capsule (30 mm): its end is 20 mm farther out.
  for (const double q3 : {2.8, 2.9, 3.0}) {
    const TrajectoryProblem problem(parse_scenario(arm_yaml("[0, 0, " + std::to_string(q3) + "]"), "capsules.yaml"));
    const Evaluation e = problem.evaluate(std::vector<double>(3, 0.0));
    const double gap = 400.0 + 300.0 * std::cos(q3) - 110.0;
    CHECK(e.min_distance == Approx(gap).margin(1e-9));
    CHECK(e.min_clearance == Approx(gap).margin(1e-9));
    CHECK(e.min_clearance_link == 0);
    CHECK(e.min_clearance_other_link == 3);
    CHECK(e.min_clearance_obstacle == -1);
    CHECK(e.collision == (gap <= 0.0));
    if (gap <= 0.0) {
      REQUIRE(e.first_collision);
      CHECK(e.first_collision->other_link == 3);
      CHECK(e.first_collision->obstacle == -1);
    }
    // The constrained form's smallest clearance is the same pair's.
    std::vector<double> c(problem.constraint_count());
    problem.constraints(std::vector<double>(3, 0.0), c, {}, nullptr);
    CHECK(c[0] == Approx(-gap).margin(1e-9));
  }
  // Allowed pairs are not tested: with link1-link3 allowed nothing is left (every other pair is
  // adjacent), and the folded pose is free.
  const Scenario allowed =
      parse_scenario(arm_yaml("[0, 0, 3.0]", "  self_collision: {allowed: [[link3, link1]]}\n"), "capsules.yaml");
  CHECK(allowed.self_pairs.empty());
  const Evaluation e = TrajectoryProblem(allowed).evaluate(std::vector<double>(3, 0.0));
  CHECK_FALSE(e.collision);
  // Off (the default): no pairs.
  CHECK(parse_scenario(arm_yaml("[0, 0, 3.0]", ""), "capsules.yaml").self_pairs.empty());
  // On: exactly the two pairs of link1 and link3 (capsules 0-2 and 0-3).
  const Scenario on = parse_scenario(arm_yaml("[0, 0, 3.0]"), "capsules.yaml");
  REQUIRE(on.self_pairs.size() == 2);
  CHECK(on.self_pairs[0] == CapsulePair{0, 2});
  CHECK(on.self_pairs[1] == CapsulePair{0, 3});
}

TEST_CASE("self-collision: certification finds a contact between samples") {
  // Start and goal at q3 = 2.4: with G = 0 the arm stays put; G swings link3 towards link1 and back,
  // q3(t) = 2.4 + G t^3 (t - 10)^3, farthest at t = 5 where t^3 (t - 10)^3 = -15625.
  const std::string yaml = arm_yaml("[0, 0, 2.4]", "  self_collision: true\n", "[0, 0, 2.4]");
  Scenario s = parse_scenario(yaml, "capsules.yaml");
  s.samples = 3;
  s.lower.assign(3, -1.0);
  s.upper.assign(3, 1.0);
  const TrajectoryProblem problem(s);
  // q3(5) = 3.0: the sphere is 400 + 300 cos 3 - 110 = -7.0 mm from link1, at the middle sample
  // of three (t = 0, 5, 10).
  const double g_contact = (3.0 - 2.4) / -15625.0;
  const Evaluation hit = problem.evaluate(std::vector<double>{0.0, 0.0, g_contact});
  CHECK(hit.collision);
  CHECK_FALSE(hit.certified_collision_free);
  const Evaluation free = problem.evaluate(std::vector<double>(3, 0.0));
  CHECK_FALSE(free.collision);
  CHECK(free.certified_collision_free);
  // With 4 samples (0, 3.33, 6.67, 10) the peak falls between them: the samples see
  // q3 = 2.4 + 0.6 (10/3)^3 (20/3)^3 / 15625 = 2.82 (gap 4.9 mm: free), certification the peak.
  s.samples = 4;
  const TrajectoryProblem between(s);
  const Evaluation e = between.evaluate(std::vector<double>{0.0, 0.0, g_contact});
  CHECK_FALSE(e.first_collision.has_value());
  CHECK_FALSE(e.certified_collision_free);
}

TEST_CASE("self-collision separations and capsule separations: gradients match central differences") {
  // A motion with obstacles and self-collision; every separation's gradient against differences of
  // its value.
  const std::string yaml = arm_yaml("[0.2, 0.3, 2.2]", "  self_collision: true\n", "[-0.4, 0.1, 2.6]");
  std::string with_obstacles = yaml;
  with_obstacles.replace(
      with_obstacles.find("obstacles: []"), 13,
      "obstacles:\n  - {type: box, center: [500, 100, 150], size: [120, 80, 200], rpy: [0.1, 0.2, 0.3]}\n"
      "  - {type: sphere, center: [-200, 300, 400], radius: 90}");
  const TrajectoryProblem problem(parse_scenario(with_obstacles, "capsules.yaml"));
  const std::vector<double> g{0.3e-4, -0.2e-4, 0.5e-4};
  const std::vector<double> smoothing{1e-4, 1e-2};
  std::vector<double> cost_gradient(3, 0.0);
  SmoothTermsRequest request{smoothing, cost_gradient, true};
  RecordingSink sink;
  sink.dimension = 3;
  problem.smooth_terms(g, request, sink);
  REQUIRE(problem.separation_count() == 21 * (4 * 2 + 2));
  REQUIRE(sink.separations.size() == problem.separation_count());
  const double h = 1e-9;
  std::vector<RecordingSink> plus(3), minus(3);
  for (std::size_t j = 0; j < 3; ++j) {
    auto gp = g, gm = g;
    gp[j] += h;
    gm[j] -= h;
    SmoothTermsRequest values{smoothing, {}, false};
    plus[j].dimension = minus[j].dimension = 3;
    problem.smooth_terms(gp, values, plus[j]);
    problem.smooth_terms(gm, values, minus[j]);
  }
  std::size_t checked = 0;
  for (const auto& [index, r] : sink.separations)
    for (std::size_t j = 0; j < 3; ++j) {
      const double fd = (plus[j].separations.at(index).value - minus[j].separations.at(index).value) / (2 * h);
      // mm per unit of G (G is ~1e-5): gradients are ~1e6; the difference is good to ~1e-3 relative.
      CHECK(r.gradient[j] == Approx(fd).epsilon(2e-3).margin(1e2));
      ++checked;
    }
  CHECK(checked == 3 * problem.separation_count());
}

TEST_CASE("capsule checkers agree with one checker per capsule radius") {
  const std::vector<Obstacle> obstacles{Box{Vec3(300, 0, 200), Vec3(100, 200, 150), rotation_from_rpy(0.2, 0.1, 0.4)},
                                        Sphere{Vec3(-100, 250, 300), 80},
                                        Cylinder{Vec3(0, -300, 100), 40, 300, rotation_from_rpy(1.0, 0.0, 0.3)}};
  World world{obstacles, 0.0};
  world.capsules = {{0, 1, 20.0, "a"}, {2, 3, 45.0, "b"}, {4, 4, 60.0, "c"}, {1, 2, 20.0, "d"}};
  std::vector<std::string> names{"superquadric", "superquadric_conservative"};
  if (sextic_test::has_backend("fcl")) names.push_back("fcl");
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-450.0, 450.0);
  for (const std::string& name : names) {
    const auto checker = make_checker(name, world);
    std::map<double, std::unique_ptr<CollisionChecker>> single;
    for (const LinkCapsule& c : world.capsules)
      if (!single.count(c.radius)) single[c.radius] = make_checker(name, World{obstacles, c.radius});
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<Vec3> arm(5);
      for (Vec3& p : arm) p = Vec3(u(random), u(random), u(random) * 0.5 + 200.0);
      double expected = std::numeric_limits<double>::infinity();
      int expected_link = -1;
      bool hit = false;
      for (std::size_t k = 0; k < world.capsules.size(); ++k) {
        const LinkCapsule& c = world.capsules[k];
        const Vec3 link[2] = {arm[c.a], arm[c.b]};
        const PoseClearance one = single[c.radius]->clearance(std::span<const Vec3>(link, 2));
        if (one.clearance < expected) {
          expected = one.clearance;
          expected_link = static_cast<int>(k);
        }
        hit = hit || single[c.radius]->in_collision(std::span<const Vec3>(link, 2));
      }
      const PoseClearance got = checker->clearance(arm);
      CHECK(got.clearance == expected);
      CHECK(got.link == expected_link);
      CHECK(checker->in_collision(arm) == hit);
      CHECK(checker->clearance_lower_bound(arm) <= got.clearance);
    }
  }
}

TEST_CASE("self-collision checker: first_collision over a block is the first sample in contact") {
  World world{{}, 0.0};
  world.capsules = {{0, 1, 10.0, "a"}, {2, 3, 15.0, "b"}};
  world.self_pairs = {{0, 1}};
  const auto checker = make_checker("superquadric", world);
  ArmBatch batch;
  batch.samples = kBatchSamples;
  batch.points = 4;
  for (std::size_t k = 0; k < kBatchSamples; ++k) {
    // Two parallel segments approaching: the gap is 100 - 4 k mm less 25 mm of radii.
    const double y = 100.0 - 4.0 * static_cast<double>(k);
    const Vec3 points[4] = {Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(0, y, 0), Vec3(100, y, 0)};
    for (std::size_t p = 0; p < 4; ++p) {
      batch.x[p][k] = points[p].x();
      batch.y[p][k] = points[p].y();
      batch.z[p][k] = points[p].z();
    }
  }
  for (std::size_t p = 0; p < 4; ++p) {
    batch.bounds[p] = Aabb{batch.point(p, 0).cwiseMin(batch.point(p, kBatchSamples - 1)),
                           batch.point(p, 0).cwiseMax(batch.point(p, kBatchSamples - 1))};
  }
  // The gap 75 - 4 k is first at most 0 at k = 19.
  CHECK(checker->first_collision(batch) == 19);
  std::vector<Vec3> arm(4);
  batch.gather(18, arm);
  CHECK_FALSE(checker->in_collision(arm));
  CHECK(checker->clearance(arm).clearance == Approx(3.0));
  CHECK(checker->clearance(arm).other_link == 1);
  CHECK(checker->distance_lower_bound(arm) == Approx(1.5).margin(1e-5));  // half the gap
  CHECK(checker->contact_bounds().empty());
}

TEST_CASE("robot geometry fields: errors name the field") {
  auto error_of = [](const std::string& yaml) {
    try {
      parse_scenario(yaml, "capsules.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string yaml = arm_yaml("[0, 0, 0]");
  std::string bad_link = yaml;
  bad_link.replace(bad_link.find("link: link2"), 11, "link: lnk2 ");
  CHECK_THAT(error_of(bad_link),
             Catch::Contains("robot.capsules") && Catch::Contains("link 'lnk2' is not on the robot's chain"));
  std::string both = yaml;
  both.replace(both.find("  capsules:"), 11, "  link_radius: 10\n  capsules:");
  CHECK_THAT(error_of(both), Catch::Contains("robot.link_radius") && Catch::Contains("robot.padding"));
  CHECK_THAT(error_of(arm_yaml("[0, 0, 0]", "  self_collision: maybe\n")),
             Catch::Contains("robot.self_collision: expected true, false"));
  CHECK_THAT(error_of(arm_yaml("[0, 0, 0]", "  self_collision: {allowed: [[link1, link9]]}\n")),
             Catch::Contains("link 'link9' is not on the robot's chain"));
  CHECK_THAT(error_of(arm_yaml("[0, 0, 0]", "  self_collision: {allowed: [link1]}\n")),
             Catch::Contains("robot.self_collision.allowed[0]: expected a pair"));
  std::string sphere_and_ends = yaml;
  sphere_and_ends.replace(sphere_and_ends.find("center: [300, 0, 0]"), 19, "center: [300, 0, 0], from: [0, 0, 0]");
  CHECK_THAT(error_of(sphere_and_ends), Catch::Contains("not both"));
  // The polyline robots reject self-collision (their segments belong to no link) and padding.
  const std::string paper_like =
      "name: p\nrobot:\n  dh:\n    - {a: 0, alpha: 0, d: 100}\n    - {a: 200, alpha: 0, d: 0}\n"
      "  link_radius: 10\n  self_collision: true\n"
      "motion: {start: [0, 0], goal: [1, 1], duration: 10, samples: 11}\n"
      "limits: {velocity: 1, acceleration: 1}\nobstacles: []\n";
  CHECK_THAT(error_of(paper_like), Catch::Contains("robot.self_collision: needs capsules"));
  // Padding grows every capsule.
  std::string padded = yaml;
  padded.replace(padded.find("  capsules:"), 11, "  padding: 5\n  capsules:");
  const Scenario p = parse_scenario(padded, "capsules.yaml");
  CHECK(p.capsules[0].radius == 55.0);
  CHECK(p.capsules[3].radius == 65.0);
}

TEST_CASE("sextic robot pairs: contact counts over random poses, and the pairs never in contact") {
  using namespace sextic_test;
  const auto dir = temp_dir("robot_pairs");
  // The test arm with joint 2 held near 0: link1 against link3's capsule and sphere are its only
  // pairs. By hand, the sphere (60 mm) is at (400 + 300 cos q3, 0, 300 - 300 sin q3) and touches
  // link1's capsule (the z axis from 0 to 300 mm, 50 mm) when its distance to that segment is at
  // most 110 mm; link3's own capsule (30 mm) only touches where the sphere does. The expected
  // share of q3 uniform on [-3.1, 3.1], by a fine grid:
  std::string yaml = arm_yaml("[0, 0, 0]");
  const std::string limit = "limit: [-3.1, 3.1]";
  yaml.replace(yaml.find(limit, yaml.find(limit) + 1), limit.size(), "limit: [-1e-9, 1e-9]");
  std::ofstream(dir / "arm.yaml") << yaml;
  int inside = 0;
  constexpr int kGrid = 620000;
  for (int i = 0; i < kGrid; ++i) {
    const double q3 = -3.1 + 6.2 * (i + 0.5) / kGrid;
    const double x = 400.0 + 300.0 * std::cos(q3), z = 300.0 - 300.0 * std::sin(q3);
    const double dz = z > 300.0 ? z - 300.0 : z < 0.0 ? -z : 0.0;
    inside += std::hypot(x, dz) <= 110.0;
  }
  const double expected = 4000.0 * inside / kGrid, sd = std::sqrt(expected * (1.0 - expected / 4000.0));
  const RunResult r = run_sextic("robot pairs " + (dir / "arm.yaml").string() + " --samples 4000 --seed 3");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("4000 random poses") && Catch::Contains("2 capsule pairs on 1 link pairs"));
  const auto at = r.out.find("link1 - link3: ");
  REQUIRE(at != std::string::npos);
  const double contacts = std::stod(r.out.substr(at + 15));
  INFO("expected " << expected << " +- " << sd);
  CHECK(expected > 100.0);  // the case is not empty
  CHECK(std::abs(contacts - expected) < 5.0 * sd);
  CHECK_THAT(r.out, !Catch::Contains("- [link1, link3]"));
  // A robot without capsules is an error naming it.
  std::ofstream(dir / "paper.yaml") << paper_yaml();
  const RunResult bad = run_sextic("robot pairs " + (dir / "paper.yaml").string());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("robot: has no capsules"));
}

TEST_CASE("capsules on a chain whose last joint sits at the previous frame's origin: batch = scalar") {
  // Joint 3 has no offset and there is no tool: the polyline ends at frame 2's origin, before the
  // last frame, and the capsule ends still follow frame 3.
  const std::string yaml =
      "name: c\nrobot:\n  joints:\n"
      "    - {axis: [0, 0, 1]}\n    - {xyz: [0, 0, 300], axis: [0, 1, 0]}\n    - {axis: [1, 0, 0]}\n"
      "  capsules:\n    - {link: link3, from: [0, 0, 0], to: [200, 50, 0], radius: 20}\n"
      "    - {link: link2, from: [0, 0, -300], to: [0, 0, 0], radius: 30}\n"
      "motion: {start: [0, 0, 0], goal: [1, 1, 1], duration: 10, samples: 11}\n"
      "limits: {velocity: 1, acceleration: 1}\nobstacles: []\nbounds: {lower: -1e-4, upper: 1e-4}\n";
  const Scenario s = parse_scenario(yaml, "c.yaml");
  REQUIRE(s.robot.polyline_point_count() == 2);
  REQUIRE(s.robot.arm_point_count() == 6);
  JointBatch q;
  q.samples = kBatchSamples;
  std::mt19937 random(9);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (std::size_t k = 0; k < kBatchSamples; ++k)
    for (std::size_t j = 0; j < 3; ++j) q.q[j][k] = angle(random);
  ArmBatch batch;
  s.robot.arm_points(q, batch);
  for (std::size_t k = 0; k < kBatchSamples; ++k) {
    const std::vector<double> qk{q.q[0][k], q.q[1][k], q.q[2][k]};
    std::vector<Vec3> points(s.robot.arm_point_count());
    s.robot.arm_points(qk, points);
    std::vector<Rigid> frames(3);
    s.robot.forward_kinematics(qk, frames);
    for (std::size_t p = 0; p < points.size(); ++p) CHECK(batch.point(p, k) == points[p]);
    // The first capsule's far end is link3's pose applied to (200, 50, 0) (the moving frame is turned
    // so that the joint's x axis is its z: the link's pose undoes that).
    REQUIRE(s.robot.links()[3].name == "link3");
    CHECK((points[s.capsules[0].b] - s.robot.link_pose(frames, 3) * Vec3(200, 50, 0)).norm() < 1e-9);
  }
}

TEST_CASE("robot.geometry: capsules with no capsules is an error; evaluate names a self-collision's two links") {
  const std::string chain = arm_yaml("[0, 0, 0]");
  std::string no_capsules =
      chain.substr(0, chain.find("  capsules:")) + "  geometry: capsules\n" + chain.substr(chain.find("motion:"));
  try {
    parse_scenario(no_capsules, "capsules.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("robot.geometry: the robot has no capsules"));
  }
  using namespace sextic_test;
  const auto dir = temp_dir("self_collision_report");
  std::ofstream(dir / "folded.yaml") << arm_yaml("[0, 0, 3.0]");
  const RunResult r = run_sextic("evaluate " + (dir / "folded.yaml").string() + " --params 0,0,0");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("capsule 0 (link1) with capsule 3 (link3) (self-collision)"));
  CHECK_THAT(r.out, Catch::Contains("to each other"));
}
