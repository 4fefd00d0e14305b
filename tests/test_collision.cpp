#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "cli_helpers.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
using std::numbers::pi;

namespace {

const std::vector<double> kQuintic{0, 0, 0, 0, 0, 0};
using sextic_test::kPaperG;
using sextic_test::kBetweenSamples;

bool hits(const CollisionChecker& checker, const Vec3& a, const Vec3& b) {
  return checker.in_collision(std::array<Vec3, 2>{a, b});
}

TrajectoryProblem paper_with(const std::string& checker) {
  Scenario s = paper_scenario();
  s.collision = checker;
  return TrajectoryProblem(s);
}

}  // namespace

TEST_CASE("FCL and the superquadric agree on the paper scenario") {
  if (!sextic_test::has_backend("fcl")) return;  // not in this build
  const TrajectoryProblem fcl = paper_with("fcl");
  const TrajectoryProblem sq = paper_with("superquadric");
  CHECK(fcl.evaluate(kQuintic).collision);
  CHECK(sq.evaluate(kQuintic).collision);
  const Evaluation clear = fcl.evaluate(kPaperG);
  CHECK_FALSE(clear.collision);
  CHECK_FALSE(sq.evaluate(kPaperG).collision);
  // About 86 mm in exact distance, and FCL's distance is the exact one.
  CHECK(clear.min_clearance == Approx(86.05).margin(0.05));
  CHECK(clear.min_clearance == Approx(clear.min_distance).margin(1e-3));
  CHECK(fcl.fitness(kPaperG) == Approx(sq.fitness(kPaperG)));
}

TEST_CASE("on random segments and boxes, FCL and the superquadric differ only at edges and corners") {
  if (!sextic_test::has_backend("fcl")) return;  // not in this build
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), side(50.0, 400.0), angle(-pi, pi);
  int agree = 0, fcl_only = 0, conservative_extra = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Box box;
    box.center = Vec3(unit(rng), unit(rng), unit(rng)) * 100.0;
    box.size = Vec3(side(rng), side(rng), side(rng));
    box.rotation = trial % 2 ? rotation_from_rpy(angle(rng), angle(rng), angle(rng)) : Mat3::Identity();
    const World world{{box}, 0.0};
    const SuperquadricChecker sq(world, false), conservative(world, true);
    const auto fcl = make_checker("fcl", world);
    const Vec3 a = box.center + Vec3(unit(rng), unit(rng), unit(rng)) * 300.0;
    const Vec3 b = box.center + Vec3(unit(rng), unit(rng), unit(rng)) * 300.0;
    const double exact = segment_signed_distance(box, a, b, 1e-9);
    if (std::abs(exact) < 1e-3) continue;  // grazing: either answer is right to GJK's accuracy
    const bool f = hits(*fcl, a, b), s = hits(sq, a, b), c = hits(conservative, a, b);
    CHECK(f == (exact < 0.0));
    // The exponent-8 surface lies inside the box: a superquadric hit is always a real hit ...
    if (s) CHECK(f);
    // ... and the conservative surface encloses it: it never misses one.
    if (f) CHECK(c);
    if (c && !f) ++conservative_extra;
    if (f == s) {
      ++agree;
      continue;
    }
    ++fcl_only;
    // Where only FCL hits, the segment enters the box only where the surface leaves it: its
    // deepest point in the box has two coordinates beyond half the half-extent (an edge or corner
    // region), or lies within 0.3 mm of a face (where the surface is within 0.1% of the face).
    double best_s = 0.0, best = 1e300;
    for (int i = 0; i <= 20000; ++i) {
      const double t = i / 20000.0;
      const double d = signed_distance(box, a + t * (b - a));
      if (d < best) best = d, best_s = t;
    }
    const Vec3 u = (box.rotation.transpose() * (a + best_s * (b - a) - box.center)).cwiseQuotient(box.half_extents());
    const int large = (std::abs(u.x()) > 0.5) + (std::abs(u.y()) > 0.5) + (std::abs(u.z()) > 0.5);
    CHECK((large >= 2 || best > -0.3));
  }
  CHECK(agree > 3000);
  CHECK(fcl_only > 10);
  CHECK(conservative_extra > 10);
}

TEST_CASE("rotated boxes, spheres and cylinders against hand-computed distances") {
  struct Case {
    Obstacle shape;
    Vec3 a, b;
    double distance;  // by hand
  };
  const Mat3 yaw45 = rotation_from_rpy(0, 0, pi / 4);
  const std::vector<Case> cases{
      // A 200 x 200 x 100 box turned 45 deg about z has a corner on the x axis at 100 sqrt(2).
      {Box{Vec3::Zero(), Vec3(200, 200, 100), yaw45}, {200, 0, -500}, {200, 0, 500}, 200 - 100 * std::sqrt(2.0)},
      {Box{Vec3::Zero(), Vec3(200, 200, 100), yaw45}, {0, -500, 80}, {0, 500, 80}, 30.0},
      {Sphere{Vec3(100, 0, 0), 50}, {0, -100, 0}, {0, 100, 0}, 50.0},
      {Sphere{Vec3(100, 0, 0), 50}, {100, -100, 20}, {100, 100, 20}, -30.0},
      // Cylinder of radius 50 and length 200 along z: beside it, above its cap.
      {Cylinder{Vec3::Zero(), 50, 200, Mat3::Identity()}, {80, 0, -500}, {80, 0, 500}, 30.0},
      {Cylinder{Vec3::Zero(), 50, 200, Mat3::Identity()}, {-500, 0, 150}, {500, 0, 150}, 50.0},
      // Rolled 90 deg about x, its axis lies along y.
      {Cylinder{Vec3::Zero(), 50, 200, rotation_from_rpy(pi / 2, 0, 0)}, {0, -500, 80}, {0, 500, 80}, 30.0},
      {Cylinder{Vec3::Zero(), 50, 200, rotation_from_rpy(pi / 2, 0, 0)}, {-500, 130, 0}, {500, 130, 0}, 30.0},
  };
  for (const Case& c : cases) {
    INFO(shape_name(c.shape) << " " << c.a.transpose() << " -> " << c.b.transpose());
    CHECK(segment_signed_distance(c.shape, c.a, c.b) == Approx(c.distance).margin(1e-6));
    const World world{{c.shape}, 0.0};
    if (sextic_test::has_backend("fcl")) {
      // The clearance of a one-link arm is its segment's distance (FclChecker::segment_distance).
      const std::array<Vec3, 2> link{c.a, c.b};
      const auto fcl = make_checker("fcl", world);
      CHECK(fcl->clearance(link).clearance == Approx(c.distance).margin(1e-3));
      CHECK(hits(*fcl, c.a, c.b) == (c.distance < 0));
      // A link radius inflates the link: 20 mm less clearance.
      const auto thick = make_checker("fcl", World{{c.shape}, 20.0});
      CHECK(thick->clearance(link).clearance == Approx(c.distance - 20).margin(1e-3));
    }
    const SuperquadricChecker sq(world, false);
    const SuperquadricChecker conservative(world, true);
    if (c.distance > 0)
      CHECK_FALSE(hits(sq, c.a, c.b));
    else
      CHECK(hits(conservative, c.a, c.b));
  }
  // The sphere's superquadric is the sphere: its clearance is exact.
  const SuperquadricChecker sphere(World{{Sphere{Vec3(100, 0, 0), 50}}, 0.0});
  CHECK(sphere.clearance(std::array<Vec3, 2>{Vec3(0, -100, 0), Vec3(0, 100, 0)}).clearance ==
        Approx(50.0).margin(1e-9));
  CHECK(SuperquadricChecker::conservative_scale(Box{}) == Approx(std::pow(3.0, 0.125)));
  const double s = SuperquadricChecker::conservative_scale(Cylinder{});
  CHECK(std::pow(s, -2.0) + std::pow(s, -8.0) == Approx(1.0));
}

TEST_CASE("the certified check catches a collision between samples") {
  const TrajectoryProblem sq = paper_with("superquadric");
  const Evaluation e = sq.evaluate(kBetweenSamples);
  CHECK_FALSE(e.collision);  // clear at all 101 samples
  CHECK(e.feasible);
  CHECK(e.min_distance == Approx(-8.0).margin(0.5));  // the true box is already entered at the samples
  CHECK_FALSE(e.certified_collision_free);
  REQUIRE(e.certification.first_contact_time);
  CHECK(*e.certification.first_contact_time > 4.7);
  CHECK(*e.certification.first_contact_time < 4.9);
  CHECK(e.certification.min_clearance < 0.0);
  CHECK(e.certification.min_clearance_time == Approx(4.84).margin(0.05));
  if (sextic_test::has_backend("fcl")) {
    // The paper's G is certified free, by the same ~86 mm with FCL: the smallest clearance at the
    // checked times is never below the motion's (a dense sampling's, within its resolution) and,
    // on this motion, within 0.5 mm of it.
    const TrajectoryProblem fcl = paper_with("fcl");
    const Evaluation paper = fcl.evaluate(kPaperG);
    CHECK(paper.certified_collision_free);
    const Trajectory motion = fcl.trajectory(kPaperG);
    const Scenario& scenario = fcl.scenario();
    double dense = std::numeric_limits<double>::infinity();
    std::array<double, 6> q;
    std::array<Vec3, 8> arm;
    const std::span<Vec3> points(arm.data(), scenario.robot.arm_point_count());
    for (int k = 0; k <= 20000; ++k) {
      motion.positions(motion.duration() * k / 20000.0, q);
      scenario.robot.arm_points(q, points);
      dense = std::min(dense, fcl.checker().clearance(points).clearance);
    }
    // Between two of the 20,001 times no point moves more than V T / 20000.
    const double resolution = paper.certification.speed_bound * motion.duration() / 20000.0;
    CHECK(dense == Approx(85.67).margin(0.01));
    CHECK(paper.certification.min_clearance >= dense - resolution);
    CHECK(paper.certification.min_clearance <= dense + 0.5);
  }
  // With collision_time: continuous the fitness uses the certified check.
  Scenario continuous = paper_scenario();
  continuous.collision_time = CollisionTime::continuous;
  const TrajectoryProblem strict(continuous);
  CHECK(sq.fitness(kBetweenSamples) < 0.0);
  CHECK(strict.fitness(kBetweenSamples) == 0.0);
  CHECK_FALSE(strict.evaluate(kBetweenSamples).feasible);
  CHECK(strict.fitness(kPaperG) == Approx(sq.fitness(kPaperG)));
}

TEST_CASE("certification never reports free where dense sampling finds contact deeper than the tolerance") {
  if (!sextic_test::has_backend("fcl")) return;  // not in this build
  // Dense sampling (4001 times) against the box shrunk by the tolerance on every side: a contact
  // there is at least that deep in the true box, so certification on the true box must see it.
  Scenario scenario = paper_scenario();
  scenario.collision = "fcl";
  const TrajectoryProblem problem(scenario);
  const double tol = scenario.certify_tolerance;
  Box shrunk = std::get<Box>(scenario.obstacles[0]);
  shrunk.size -= Vec3::Constant(2 * tol);
  const auto deep = make_checker("fcl", World{{shrunk}, 0.0});
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> g(-3e-5, 3e-5);
  int contacts = 0, free = 0;
  std::array<double, 6> q;
  std::array<Vec3, 6> arm;
  for (int trial = 0; trial < 120; ++trial) {
    std::vector<double> x(6);
    for (double& v : x) v = g(rng);
    const auto trajectory = problem.trajectory(x);
    bool dense_contact = false;
    for (int k = 0; k <= 4000 && !dense_contact; ++k) {
      trajectory.positions(scenario.duration * k / 4000.0, q);
      scenario.robot.arm_points(q, arm);
      dense_contact = deep->in_collision(arm);
    }
    const Certification c = problem.certify(x);
    if (dense_contact) CHECK_FALSE(c.collision_free);
    (c.collision_free ? free : contacts)++;
  }
  CHECK(contacts > 10);
  CHECK(free > 10);
}

TEST_CASE("segment distances to boxes and cylinders: the true minimum along the segment") {
  // Against dense sampling of the exact point distance, over rotated boxes (closed form apart,
  // search in contact) and cylinders (search), and segments that miss, graze and cross them.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coordinate(-600, 600), angle(-3, 3);
  for (int trial = 0; trial < 3000; ++trial) {
    const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    const Obstacle box = trial % 2 ? Obstacle{Box{Vec3(-100, -50, 100), Vec3(300, 200, 500), rotation}}
                                   : Obstacle{Cylinder{Vec3(-100, -50, 100), 120.0, 400.0, rotation}};
    const Vec3 a(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 b = trial % 4 == 0 ? Vec3(a + Vec3(coordinate(rng), 0, 0) * 0.1)
                                  : Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
    const SegmentDistance closest = closest_on_segment(box, a, b, 1e-10);
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2000; ++k) sampled = std::min(sampled, signed_distance(box, a + (k / 2000.0) * (b - a)));
    INFO("trial " << trial);
    CHECK(closest.distance <= sampled + 1e-9);                            // no worse than any sample
    CHECK(closest.distance >= sampled - (b - a).norm() / 2000.0 - 1e-9);  // samples are 1-Lipschitz close
    CHECK(signed_distance(box, a + closest.s * (b - a)) == Approx(closest.distance).margin(1e-9));
  }
}
