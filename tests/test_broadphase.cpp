// Many far-away obstacles must cost (next to) nothing: the broadphase keeps every evaluation path
// from testing a link against an obstacle that cannot matter (issue 13). The criterion is work
// done (obstacle_tests(), a count of link-obstacle narrow-phase tests), not time.

#include <catch2/catch.hpp>

#include <random>

#include "sextic/collision/checker.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;

namespace {

using sextic_test::kPaperG;

// `count` spheres of radius 50 mm on a grid 3 to 6 m from the base: the arm reaches under 1 m.
Scenario with_far_spheres(Scenario s, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const double x = 3000.0 + 100.0 * static_cast<double>(i % 30);
    const double y = -1500.0 + 100.0 * static_cast<double>((i / 30) % 30);
    const double z = 100.0 * static_cast<double>(i / 900);
    s.obstacles.push_back(Sphere{Vec3(x, y, z), 50.0});
  }
  return s;
}

struct CountingSink final : SmoothTermsSink {
  std::size_t separations = 0;
  double smallest = std::numeric_limits<double>::infinity();
  void separation(std::size_t, double distance, const double*) override {
    ++separations;
    smallest = std::min(smallest, distance);
  }
  void limits(std::span<const LimitTerm>) override {}
};

struct Work {
  std::uint64_t tests = 0;
  Evaluation evaluation;
  double fitness = 0.0;
  CountingSink sink;
};

Work run_everything(const Scenario& s) {
  const std::uint64_t before = obstacle_tests();
  Work w;
  const TrajectoryProblem problem(s);
  w.evaluation = problem.evaluate(kPaperG);  // clearance, exact distances, certification
  w.fitness = problem.fitness(kPaperG);
  std::vector<double> c(problem.constraint_count());
  problem.constraints(kPaperG, c, {}, nullptr);
  const std::array<double, 2> smoothing{1e-3, 1e-2};
  SmoothTermsRequest request;
  request.smoothing = smoothing;
  request.skip_separations_above = 100.0;
  problem.smooth_terms(kPaperG, request, w.sink);
  w.tests = obstacle_tests() - before;
  return w;
}

}  // namespace

TEST_CASE("far obstacles are not tested one by one, and change no result") {
  std::vector<std::string> checkers{"superquadric"};
  if (CheckerRegistry::instance().find("fcl")) checkers.push_back("fcl");
  for (const std::string& checker : checkers) {
    CAPTURE(checker);
    Scenario paper = paper_scenario();
    paper.collision = checker;
    constexpr std::size_t kFar = 600;
    const Work alone = run_everything(paper);
    const Work crowded = run_everything(with_far_spheres(paper, kFar));
    // Without a broadphase every far sphere is tested against every link at every sample and
    // certification step: hundreds of tests each. With one, none of them is (a few node boxes
    // apart, which are not link-obstacle tests).
    CHECK(alone.tests > 0);
    CHECK(crowded.tests < alone.tests + kFar);
    // The same numbers, to the bit: far spheres are farther than the paper's box.
    CHECK(crowded.evaluation.min_clearance == alone.evaluation.min_clearance);
    CHECK(crowded.evaluation.min_clearance_obstacle == alone.evaluation.min_clearance_obstacle);
    CHECK(crowded.evaluation.min_distance == alone.evaluation.min_distance);
    CHECK(crowded.evaluation.fitness == alone.evaluation.fitness);
    CHECK(crowded.evaluation.certification.steps == alone.evaluation.certification.steps);
    CHECK(crowded.evaluation.certification.min_clearance == alone.evaluation.certification.min_clearance);
    CHECK(crowded.fitness == alone.fitness);
    CHECK(crowded.sink.separations == alone.sink.separations);
    CHECK(crowded.sink.smallest == alone.sink.smallest);
  }
}

TEST_CASE("the obstacle tree finds every box a plain loop would") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> where(-2000.0, 2000.0), size(1.0, 300.0);
  auto random_box = [&] {
    const Vec3 lo(where(rng), where(rng), where(rng));
    return Aabb{lo, lo + Vec3(size(rng), size(rng), size(rng))};
  };
  for (const std::size_t count : {1, 2, 17, 100, 1000}) {
    std::vector<Aabb> boxes(count);
    for (auto& b : boxes) b = random_box();
    const ObstacleTree tree(boxes);
    CHECK(tree.active() == (count >= ObstacleTree::kMinObstacles));
    for (int q = 0; q < 200; ++q) {
      const Aabb query = random_box();
      std::vector<std::size_t> found, expected;
      tree.overlapping(query, [&](std::size_t i) { found.push_back(i); });
      for (std::size_t i = 0; i < count; ++i)
        if (boxes[i].overlaps(query)) expected.push_back(i);
      std::sort(found.begin(), found.end());
      CHECK(found == expected);
      // near(): every box closer than cutoff + shift is visited (others may be).
      const double cutoff = 0.5 * size(rng), shift = 10.0;
      std::vector<char> visited(count, 0);
      tree.near(query, shift, cutoff, [&](std::size_t i) { visited[i] = 1; });
      for (std::size_t i = 0; i < count; ++i) {
        const double gap = ObstacleTree::gap(boxes[i], query);
        if (gap == 0.0 || gap - shift < cutoff) CHECK(visited[i]);
      }
    }
    // The gap is the Euclidean distance between the boxes: boxes 3 and 4 apart along x and y.
    CHECK(ObstacleTree::gap(Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)}, Aabb{Vec3(4, 5, 0), Vec3(6, 6, 1)}) == 5.0);
  }
}

TEST_CASE("through the tree each checker gives what one checker per obstacle gives (to the bit)") {
  // 40 spheres and boxes around the arm (the tree is on) against 40 one-obstacle checkers (off).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> where(-700.0, 700.0), size(20.0, 150.0), angle(-3.0, 3.0);
  World world;
  world.link_radius = 10.0;
  for (int i = 0; i < 40; ++i) {
    const Vec3 c(where(rng), where(rng), where(rng));
    if (i % 2)
      world.obstacles.push_back(Sphere{c, size(rng)});
    else
      world.obstacles.push_back(
          Box{c, Vec3(size(rng), size(rng), size(rng)), rotation_from_rpy(angle(rng), angle(rng), angle(rng))});
  }
  const Robot robot = paper_scenario().robot;
  std::vector<std::string> checkers{"superquadric", "superquadric_conservative"};
  if (CheckerRegistry::instance().find("fcl")) checkers.push_back("fcl");
  for (const std::string& name : checkers) {
    CAPTURE(name);
    const auto all = make_checker(name, world);
    std::vector<std::unique_ptr<CollisionChecker>> single;
    for (const Obstacle& o : world.obstacles) single.push_back(make_checker(name, World{{o}, world.link_radius}));
    std::vector<Vec3> arm(robot.arm_point_count());
    int hits = 0;
    for (int pose = 0; pose < 300; ++pose) {
      std::vector<double> q(6);
      for (double& x : q) x = angle(rng);
      robot.arm_points(q, arm);
      PoseClearance expected;
      bool expected_hit = false;
      double expected_distance = std::numeric_limits<double>::infinity();
      double expected_lower = std::numeric_limits<double>::infinity();
      // The loop over links, then obstacles, that the checkers' plain path runs.
      for (std::size_t i = 0; i + 1 < arm.size(); ++i)
        for (std::size_t k = 0; k < single.size(); ++k) {
          const std::span<const Vec3> link(arm.data() + i, 2);
          const PoseClearance c = single[k]->clearance(link);
          if (c.clearance < expected.clearance) expected = {c.clearance, static_cast<int>(i), static_cast<int>(k)};
          expected_hit = expected_hit || single[k]->in_collision(link);
          expected_distance = std::min(expected_distance, single[k]->distance_lower_bound(link));
          expected_lower = std::min(expected_lower, single[k]->clearance_lower_bound(link));
        }
      const PoseClearance got = all->clearance(arm);
      CHECK(got.clearance == expected.clearance);
      CHECK(got.link == expected.link);
      CHECK(got.obstacle == expected.obstacle);
      CHECK(all->in_collision(arm) == expected_hit);
      CHECK(all->clearance_lower_bound(arm) == expected_lower);
      if (name != "fcl") CHECK(all->distance_lower_bound(arm) == expected_distance);
      // clearance_below() as a plain loop over the pairs runs it.
      const double cutoff = expected.clearance + 1.0;
      PoseClearance below;
      for (std::size_t i = 0; i + 1 < arm.size(); ++i)
        for (std::size_t k = 0; k < single.size(); ++k) {
          const std::span<const Vec3> link(arm.data() + i, 2);
          const PoseClearance c = single[k]->clearance_below(link, std::min(cutoff, below.clearance));
          if (c.clearance < below.clearance) below = {c.clearance, static_cast<int>(i), static_cast<int>(k)};
        }
      const PoseClearance got_below = all->clearance_below(arm, cutoff);
      CHECK(got_below.clearance == below.clearance);
      CHECK(got_below.obstacle == below.obstacle);
      // With no cutoff (a report's first pose): the first least clearance over every pair, and
      // link by link (each link then the first, searched with no least so far).
      constexpr double kNone = std::numeric_limits<double>::infinity();
      const PoseClearance got_unbounded = all->clearance_below(arm, kNone);
      CHECK(got_unbounded.clearance == expected.clearance);
      CHECK(got_unbounded.link == expected.link);
      CHECK(got_unbounded.obstacle == expected.obstacle);
      for (std::size_t i = 0; i + 1 < arm.size(); ++i) {
        const std::span<const Vec3> link(arm.data() + i, 2);
        PoseClearance least;
        for (std::size_t k = 0; k < single.size(); ++k) {
          const PoseClearance c = single[k]->clearance(link);
          if (c.clearance < least.clearance) least = {c.clearance, 0, static_cast<int>(k)};
        }
        const PoseClearance got_link = all->clearance_below(link, kNone);
        CHECK(got_link.clearance == least.clearance);
        CHECK(got_link.obstacle == least.obstacle);
      }
      hits += expected_hit;
    }
    CHECK(hits > 10);  // the poses test contact and clearance alike
    CHECK(hits < 290);
  }
}

TEST_CASE("a report in a world of each obstacle twice is the report of the world once (to the bit)") {
  // 12 obstacles take the plain loops; the same 12 twice (24, the second copies after the first)
  // take the trees: the bulk certification's box gaps, the checkers' searches (16 boxes and spheres
  // for the superquadric's), at a report's first pose with no cutoff too. A copy changes no least
  // and, coming later, no index.
  std::mt19937_64 rng(23);
  Scenario once = paper_scenario();
  once.obstacles = sextic_test::random_obstacles(12, rng);
  Scenario twice = once;
  twice.obstacles.insert(twice.obstacles.end(), once.obstacles.begin(), once.obstacles.end());
  std::uniform_real_distribution<double> scale(-1.5, 1.5), any(-1e-4, 1e-4);
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 24; ++i) {
    std::vector<double> g = kPaperG;
    for (double& x : g) x = i % 2 ? x * scale(rng) : any(rng);
    points.push_back(g);
  }
  std::vector<std::string> checkers{"superquadric", "superquadric_conservative"};
  if (CheckerRegistry::instance().find("fcl")) checkers.push_back("fcl");
  for (const std::string& checker : checkers) {
    CAPTURE(checker);
    once.collision = twice.collision = checker;
    const TrajectoryProblem small(once), doubled(twice);
    int certified = 0, colliding = 0;
    for (const std::vector<double>& g : points) {
      CAPTURE(g);
      const Evaluation a = small.evaluate(g), b = doubled.evaluate(g);
      CHECK(b.fitness == a.fitness);
      CHECK(b.violation == a.violation);
      CHECK(b.collision == a.collision);
      CHECK(b.min_clearance == a.min_clearance);
      CHECK(b.min_clearance_time == a.min_clearance_time);
      CHECK(b.min_clearance_link == a.min_clearance_link);
      CHECK(b.min_clearance_obstacle == a.min_clearance_obstacle);
      CHECK(b.min_distance == a.min_distance);
      CHECK(b.first_collision.has_value() == a.first_collision.has_value());
      if (a.first_collision && b.first_collision) {
        CHECK(b.first_collision->sample == a.first_collision->sample);
        CHECK(b.first_collision->obstacle == a.first_collision->obstacle);
      }
      const Certification &x = a.certification, &y = b.certification;
      CHECK(y.collision_free == x.collision_free);
      CHECK(y.steps == x.steps);
      CHECK(y.first_contact_time == x.first_contact_time);
      CHECK(y.min_clearance == x.min_clearance);
      CHECK(y.min_clearance_time == x.min_clearance_time);
      CHECK(y.note == x.note);
      certified += x.collision_free;
      colliding += a.collision;
    }
    // The points test clear motions, near misses and contacts alike.
    CHECK(certified >= 3);
    CHECK(colliding >= 3);
  }
}
