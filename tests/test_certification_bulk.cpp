// Continuous-time certification clears whole intervals between samples in bulk and steps through
// the rest. Adversarial grazing cases: a sphere placed where a link passes between two samples,
// so that the samples are clear, either touching the arm more deeply than the tolerance (must not
// be certified) or missing it by a hair (must be certified: nothing comes within reach).

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "paper_fixtures.hpp"
#include "sextic/collision/checker.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/problem/geometry_report.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;

namespace {

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * d)).norm();
}

struct Arm {
  const Scenario& scenario;
  Trajectory trajectory;
  std::array<Vec3, kMaxJoints + 1> at(double t) const {
    std::array<double, kMaxJoints> q{};
    trajectory.positions(t, std::span<double>(q.data(), scenario.robot.dof()));
    std::array<Vec3, kMaxJoints + 1> points;
    scenario.robot.arm_points(std::span<const double>(q.data(), scenario.robot.dof()),
                              std::span<Vec3>(points.data(), scenario.robot.arm_point_count()));
    return points;
  }
  // Distance from c to the arm's polyline at time t.
  double distance(const Vec3& c, double t) const {
    const auto p = at(t);
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < scenario.robot.arm_point_count(); ++i)
      d = std::min(d, point_segment_distance(c, p[i], p[i + 1]));
    return d;
  }
};

}  // namespace

TEST_CASE("certification in bulk: grazing contacts between samples are caught, hair's-breadth misses are certified") {
  std::vector<std::string> checkers{"superquadric"};
  if (sextic_test::has_backend("fcl")) checkers.push_back("fcl");
  for (const std::string& checker : checkers) {
    Scenario base = paper_scenario();
    base.collision = checker;
    base.link_radius = 0.0;
    const double tol = base.certify_tolerance;
    const TrajectoryProblem reference(base);
    const std::span<const double> times = reference.sample_times();
    const std::size_t points = base.robot.arm_point_count();
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> gd(-3e-5, 3e-5), unit(0.0, 1.0);
    int caught = 0, certified = 0, missed_by_samples = 0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> g(6);
      for (double& v : g) v = gd(rng);
      const Arm arm{base, reference.trajectory(g)};
      // A point in the middle of a link of some length, halfway between two samples.
      const std::size_t k = 10 + static_cast<std::size_t>(unit(rng) * 80);
      const double t = 0.5 * (times[k] + times[k + 1]);
      const auto p = arm.at(t);
      std::size_t link = 1 + static_cast<std::size_t>(unit(rng) * static_cast<double>(points - 2));
      while ((p[link + 1] - p[link]).norm() < 50.0) link = (link + 1) % (points - 1);
      const Vec3 a = p[link], b = p[link + 1];
      const Vec3 point = 0.5 * (a + b);
      const Vec3 velocity = (0.5 * (arm.at(t + 1e-6)[link] + arm.at(t + 1e-6)[link + 1]) - point) / 1e-6;
      // Off the link, across its motion: the link sweeps past the centre around time t.
      Vec3 across = (b - a).cross(velocity);
      if (across.norm() < 1e-9) continue;
      const Vec3 centre = point + 8.0 * across.normalized();
      // The arm's closest approach to the centre over [0, T], densely, refined around its minimum.
      double closest = std::numeric_limits<double>::infinity(), when = 0.0;
      for (int i = 0; i <= 20000; ++i) {
        const double ti = base.duration * i / 20000.0;
        if (const double d = arm.distance(centre, ti); d < closest) closest = d, when = ti;
      }
      const double step = base.duration / 20000.0;
      for (int i = -2000; i <= 2000; ++i) {
        const double ti = std::clamp(when + step * i / 1000.0, 0.0, base.duration);
        closest = std::min(closest, arm.distance(centre, ti));
      }
      for (const double depth : {1.5 * tol, 3.0 * tol, -0.05, -0.5}) {
        Scenario s = base;
        s.obstacles = {Sphere{centre, closest + depth}};
        const TrajectoryProblem problem(s);
        bool samples_clear = true;
        for (std::size_t i = 0; i < times.size(); ++i)
          samples_clear = samples_clear && arm.distance(centre, times[i]) > closest + depth;
        if (depth > 0 && samples_clear) ++missed_by_samples;
        const Certification bulk = problem.certify(g);
        const Certification stepwise = problem.certify(g, true);
        INFO(checker << " trial " << trial << " depth " << depth << " closest " << closest << " at " << when);
        if (depth > 0) {
          // A contact deeper than the tolerance: neither may call it free, and the measurement
          // (whose verdict is the bulk pass's) must have seen it at one of its own checks.
          CHECK_FALSE(bulk.collision_free);
          CHECK_FALSE(stepwise.collision_free);
          CHECK(stepwise.min_clearance < 0.0);
          caught += !bulk.collision_free;
        } else {
          // Nothing comes within the sphere (the dense minimum is above the true one by far less
          // than these margins): both must certify it.
          CHECK(bulk.collision_free);
          CHECK(stepwise.collision_free);
          CHECK(stepwise.min_clearance > 0.0);
          CHECK(stepwise.note.empty());
          certified += bulk.collision_free;
        }
      }
    }
    INFO(checker);
    CHECK(caught >= 30);
    CHECK(certified >= 30);
    CHECK(missed_by_samples >= 15);  // most contacts fall between samples: the cases are adversarial
  }
}

TEST_CASE("certification in bulk agrees with the step-by-step check on the paper scenario's motions") {
  Scenario s = paper_scenario();
  const TrajectoryProblem problem(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> gd(-3e-5, 3e-5);
  int free = 0, contact = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::vector<double> g(6);
    for (double& v : g) v = gd(rng);
    const Certification bulk = problem.certify(g), stepwise = problem.certify(g, true);
    // The verdict is the bulk pass's either way; the measurement checks other times, so it may see a
    // contact the verdict does not only where the deepest is within the tolerance: check that it
    // never happens on these motions (the measured clearance is below 0 exactly where bulk says contact).
    CHECK((stepwise.min_clearance < 0.0) == !bulk.collision_free);
    CHECK(stepwise.note.empty());
    (bulk.collision_free ? free : contact)++;
    // Bulk checks far fewer times, and only where a link comes near the box.
    if (bulk.collision_free) CHECK(bulk.steps <= stepwise.steps);
  }
  CHECK(free > 10);
  CHECK(contact > 10);
}

namespace {

// MotionBenchMaker problems shipped in the repository: the spherized Panda (59 spheres on 9 links,
// self-collision pairs) and the scene's boxes, a B-spline with 8 control points and free T.
Scenario panda_problem(const std::string& name) {
  const std::string set = name.substr(0, name.rfind('-'));
  return load_scenario(std::filesystem::path(SEXTIC_SOURCE_DIR) / "configs/motionbenchmaker/panda" / set /
                       (name + ".yaml"));
}

}  // namespace

TEST_CASE("exact reports on spheres: the spheres' vector loops pass over only what the scan would not keep") {
  // exact_pose() takes each sphere's least distance from the vector loops and scans only the
  // spheres below the least so far. The reference is distance_profile()'s plain scan of every
  // capsule and obstacle (the least over samples, then capsules, in order, and its obstacle), and
  // the same problem with 70 far boxes after its objects, more than the loops take, so that every
  // capsule is scanned (through the obstacle tree): the same report to the bit, with many more
  // distances computed. The spherized Panda among 7 objects (a plain loop) and 21 (the tree), alone
  // and with capsules between some of its spheres (either kind the nearest).
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  int compared = 0, capsules_nearest = 0;
  std::uint64_t with_loops = 0, without = 0;
  for (const char* name : {"box_panda-0001", "bookshelf_thin_panda-0001"})
    for (const bool mixed : {false, true}) {
      Scenario s = panda_problem(name);
      const std::size_t spheres = s.capsules.size();
      if (mixed)
        for (std::size_t i = 0; i + 3 < spheres; i += 5)
          s.capsules.push_back({s.capsules[i].a, s.capsules[i + 3].a, 90.0, s.capsules[i].link});
      const TrajectoryProblem problem(s);
      Scenario far = s;
      for (int i = 0; i < 70; ++i) far.obstacles.push_back(Box{Vec3(1e5 + 300.0 * i, 1e5, 1e5), Vec3(50, 50, 50)});
      const TrajectoryProblem scanned_only(far);
      std::mt19937_64 rng(9);
      for (int trial = 0; trial < 5; ++trial) {
        std::vector<double> x(problem.dimension());
        for (std::size_t d = 0; d < x.size(); ++d)
          x[d] = trial == 0 && d + 1 < x.size()
                     ? 0.0  // the straight line
                     : std::uniform_real_distribution<double>(problem.lower()[d], problem.upper()[d])(rng);
        const std::uint64_t before = obstacle_tests();
        const ExactApproach got = exact_closest(problem, x).obstacles;
        const std::uint64_t between = obstacle_tests();
        const ExactApproach scan = exact_closest(scanned_only, x).obstacles;
        with_loops += between - before;
        without += obstacle_tests() - between;
        const DistanceProfile profile = distance_profile(problem, x);
        ExactApproach want;
        for (std::size_t k = 0; k < profile.distance.front().size(); ++k)
          for (std::size_t i = 0; i < profile.distance.size(); ++i)
            if (profile.distance[i][k] < want.distance)
              want = {profile.distance[i][k], 0.0, k, static_cast<int>(i), profile.obstacle[i][k], -1};
        INFO(name << (mixed ? " with capsules" : "") << ", trial " << trial);
        for (const ExactApproach& e : {got, scan}) {
          CHECK(std::bit_cast<std::uint64_t>(e.distance) == std::bit_cast<std::uint64_t>(want.distance));
          CHECK(e.sample == want.sample);
          CHECK(e.link == want.link);
          CHECK(e.obstacle == want.obstacle);
        }
        CHECK(std::bit_cast<std::uint64_t>(got.time) == std::bit_cast<std::uint64_t>(scan.time));
        ++compared;
        capsules_nearest += got.link >= static_cast<int>(spheres) ? 1 : 0;
      }
    }
  CHECK(compared == 20);
  CHECK(capsules_nearest > 0);
  CHECK(with_loops * 4 < without);  // the spheres passed over are most of the scan's work
}

TEST_CASE("point reach bounds how fast each joint moves each arm point") {
  // |d p_i / d q_j| = |axis_j x (p_i - o_j)| <= |p_i - o_j|: the bound must hold at every pose,
  // be 0 for the joints that do not move the point, and never exceed the whole arm's reach.
  // The MotionBenchMaker problem is a URDF robot checked with fcl.
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  for (const Scenario& s : {paper_scenario(), panda_problem("box_panda-0002")}) {
    const Robot& robot = s.robot;
    const std::size_t n = robot.dof(), points = robot.arm_point_count();
    const std::vector<double> reach = robot.point_reach(), whole = robot.joint_reach();
    REQUIRE(reach.size() == points * n);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    double tightest = 0.0;  // the largest speed / bound seen: the bound is not vacuous
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<double> q(n);
      for (double& v : q) v = angle(rng);
      std::vector<Vec3> p0(points), p1(points);
      robot.arm_points(q, p0);
      for (std::size_t j = 0; j < n; ++j) {
        std::vector<double> dq = q;
        const double h = 1e-7;
        dq[j] += h;
        robot.arm_points(dq, p1);
        for (std::size_t i = 0; i < points; ++i) {
          const double speed = (p1[i] - p0[i]).norm() / h, bound = reach[i * n + j];
          INFO("robot with " << n << " joints, point " << i << " joint " << j);
          CHECK(speed <= bound * (1.0 + 1e-5) + 1e-4);
          CHECK(bound <= whole[j] + 1e-9);
          if (j >= robot.moving_joints(i)) CHECK(bound == 0.0);
          if (bound > 1.0) tightest = std::max(tightest, speed / bound);
        }
      }
    }
    CHECK(tightest > 0.9);
  }
}

TEST_CASE("certification with self-collision pairs agrees with a dense sampling of the motion") {
  // Random motions of the spherized Panda around a table problem's S-curve (free by 12 mm), near it
  // and far from it, with the scene's obstacles and without them (the links against each other
  // only), with 101 samples (the bulk test clears most intervals) and with 11 (nearly every
  // interval is stepped through). A contact deeper than the tolerance anywhere in the dense
  // sampling must not be certified; a motion that clears everything by more than the dense
  // sampling's resolution must be.
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  const Scenario base = panda_problem("table_pick_panda-0001");
  std::mt19937_64 rng(17);
  int contacts = 0, self_contacts = 0, free = 0;
  for (const auto& [samples, obstacles] :
       std::vector<std::pair<std::size_t, bool>>{{101, true}, {11, true}, {101, false}, {11, false}}) {
    Scenario s = base;
    s.samples = samples;
    if (!obstacles) s.obstacles.clear();  // the links against each other only
    const TrajectoryProblem problem(s);
    const std::size_t dense = 2500, points = s.robot.arm_point_count(), n = s.robot.dof();
    for (int trial = 0; trial < 6; ++trial) {
      std::normal_distribution<double> offset(0.0, trial % 2 ? (obstacles ? 0.8 : 2.0) : 0.02);
      std::vector<double> x(problem.dimension());
      for (std::size_t i = 0; i + 1 < x.size(); ++i) x[i] = offset(rng);
      x.back() = 4.0;
      const Trajectory motion = problem.trajectory(x);
      const Certification c = problem.certify(x);
      double closest = std::numeric_limits<double>::infinity();
      bool self = false;
      std::vector<double> q(n);
      std::vector<Vec3> arm(points);
      for (std::size_t i = 0; i <= dense; ++i) {
        motion.positions(motion.duration() * static_cast<double>(i) / dense, q);
        s.robot.arm_points(q, arm);
        const PoseClearance pc = problem.checker().clearance(arm);
        if (pc.clearance < closest) closest = pc.clearance, self = pc.other_link >= 0;
      }
      // Between two dense samples no point moves more than speed_bound * T / dense.
      const double resolution = c.speed_bound * motion.duration() / dense;
      INFO("samples " << samples << " trial " << trial << " dense minimum " << closest << " resolution "
                      << resolution << " certified " << c.collision_free << " checks " << c.steps);
      if (closest < -s.certify_tolerance) {
        CHECK_FALSE(c.collision_free);
        ++contacts;
        self_contacts += self;
      } else if (closest > resolution) {
        CHECK(c.collision_free);
        ++free;
      }
    }
  }
  CHECK(contacts >= 3);
  CHECK(self_contacts >= 1);
  CHECK(free >= 3);
}

TEST_CASE("a report finds the deepest contact within a tenth of its depth, as a dense sampling does") {
  // The straight joint-space lines of MotionBenchMaker problems that go deep into an object (box,
  // cage, a bookshelf: 48 to 73 mm) and of one that stays clear: certify(x, true) steps through
  // a contact coarsely and refines where the deepest point may lie. Its deepest must agree with
  // 20,000 dense checks within the promised margin (a tenth of the depth, at least the
  // tolerance) plus what the dense sampling itself may miss (half a dense step's travel at the
  // speed a pair's gap may close, twice any point's).
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  int deep = 0;
  for (const char* name : {"box_panda-0002", "cage_panda-0001", "bookshelf_thin_panda-0001", "table_pick_panda-0001"}) {
    const Scenario s = panda_problem(name);
    const TrajectoryProblem problem(s);
    std::vector<double> x(problem.dimension(), 0.0);
    x.back() = s.duration;  // the shortest
    const Certification c = problem.certify(x, true);
    const Trajectory motion = problem.trajectory(x);
    const std::size_t dense = 20000, points = s.robot.arm_point_count(), n = s.robot.dof();
    double closest = std::numeric_limits<double>::infinity();
    std::vector<double> q(n);
    std::vector<Vec3> arm(points);
    for (std::size_t i = 0; i <= dense; ++i) {
      motion.positions(motion.duration() * static_cast<double>(i) / dense, q);
      s.robot.arm_points(q, arm);
      closest = std::min(closest, problem.checker().clearance(arm).clearance);
    }
    INFO(name << ": reported " << c.min_clearance << " mm in " << c.steps << " checks, dense " << closest << " mm");
    const double missed = c.speed_bound * motion.duration() / dense;
    if (std::string(name) == "box_panda-0002") CHECK(c.steps < 500);  // steps of a tenth of the depth: 1,119
    if (closest > missed) {
      CHECK(c.collision_free);
      CHECK(c.min_clearance >= closest - missed);
    }
    if (closest < 0.0) {
      ++deep;
      const double margin = std::max(c.tolerance, TrajectoryProblem::kContactDepthStep * -c.min_clearance);
      CHECK(c.min_clearance - margin <= closest);   // nothing deeper than the margin was missed
      CHECK(closest - missed <= c.min_clearance);   // and the reported depth is one the motion has
      CHECK_FALSE(c.collision_free);
      // The premise of skipping the bulk pass below twice the tolerance: it cannot call such a motion free.
      CHECK_FALSE(problem.certify(x).collision_free);
    }
  }
  CHECK(deep == 3);
}

TEST_CASE("a report refines where the deepest contact may lie: a sphere through a thin plate at full speed") {
  // One joint turns a 10 mm sphere 1 m from its axis through a plate across its path, at
  // mid-motion, where the quintic is fastest: the depth rises and falls at the sphere's speed (the
  // bound the report steps with), a tent as high as half the plate plus the radius. Steps of a
  // contact's depth's travel alone can land either side of its peak and miss up to a third of it
  // (28 % on these plates); with the refinement, every plate's deepest is found within a tenth.
  if (!sextic_test::has_backend("fcl")) return;
  const double angle = 0.5;
  for (const double plate : {16.0, 20.0, 24.0, 28.0, 32.0, 36.0, 40.0, 48.0, 56.0, 64.0}) {
    const std::string yaml =
        "name: plate\n"
        "robot:\n"
        "  joints:\n"
        "    - {xyz: [0, 0, 0], axis: [0, 0, 1], velocity: 10, acceleration: 10}\n"
        "  tool: {xyz: [1000, 0, 0]}\n"
        "  capsules:\n"
        "    - {link: link1, center: [1000, 0, 0], radius: 10}\n"
        "motion: {start: [0], goal: [1], duration: 2, samples: 11}\n"
        "obstacles:\n"
        "  - {type: box, center: [" +
        std::to_string(1000 * std::cos(angle)) + ", " + std::to_string(1000 * std::sin(angle)) + ", 0], size: [400, " +
        std::to_string(plate) + ", 400], rpy: [0, 0, " + std::to_string(angle) +
        "]}\n"
        "bounds: {lower: -1e-3, upper: 1e-3}\n"
        "collision: fcl\n";
    const TrajectoryProblem problem(parse_scenario(yaml, "plate.yaml"));
    const std::vector<double> g{0.0};
    const Certification c = problem.certify(g, true);
    // By hand: the sphere's centre crosses the plate's mid-plane, so the deepest is half the plate
    // plus the radius (the exact distance of a point inside a box is to its nearest face).
    const double deepest = -(0.5 * plate + 10.0);
    INFO("plate " << plate << " mm: reported " << c.min_clearance << " mm in " << c.steps << " checks");
    CHECK_FALSE(c.collision_free);
    CHECK(c.min_clearance >= deepest - 1e-9);
    // The promise: the true deepest is at most a tenth deeper than the reported one.
    CHECK(c.min_clearance <= deepest / (1.0 + TrajectoryProblem::kContactDepthStep));
  }
}

TEST_CASE("the exact closest pair at the samples is the same through the self-collision checker as pair by pair") {
  // A problem that makes its own checker measures the self-collision pairs' exact gaps through it
  // (self_clearance_below, its filters); one given a checker by the caller measures pair by pair.
  // Both must name the same pair, sample and gap, to the bit, on straight lines and on random
  // motions around them (the spherized Panda: sphere rows; the capsule Panda: capsule pairs).
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  std::vector<Scenario> scenarios{panda_problem("box_panda-0002"), panda_problem("table_pick_panda-0001"),
                                  load_scenario(std::filesystem::path(SEXTIC_SOURCE_DIR) /
                                                "configs/panda_shelf_capsules.yaml")};
  std::mt19937_64 rng(29);
  for (const Scenario& s : scenarios) {
    const TrajectoryProblem own(s);
    const TrajectoryProblem given(
        s, make_checker(s.collision, World{s.obstacles, s.link_radius, s.capsules, s.self_pairs}, s.collision_options,
                        s.collision_where));
    for (int trial = 0; trial < 8; ++trial) {
      std::vector<double> x(own.dimension(), 0.0);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = s.lower[i] + (s.upper[i] - s.lower[i]) * (trial == 0 ? 0.5 : unit(rng));
      if (s.free_duration() && trial == 0) x.back() = s.duration;
      const ExactClosest a = exact_closest(own, x), b = exact_closest(given, x);
      INFO(s.name << ", trial " << trial);
      CHECK(a.self.distance == b.self.distance);
      CHECK(a.self.sample == b.self.sample);
      CHECK(a.self.link == b.self.link);
      CHECK(a.self.other_link == b.self.other_link);
      CHECK(a.obstacles.distance == b.obstacles.distance);
    }
  }
}

TEST_CASE("a report's verdict is the fitness's, where the measurement sees a contact shallower than the tolerance") {
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  // The best point of an OMPL -> BOBYQA chain on box_panda-0002 (seed 2024): the local search pressed
  // the hand against the box until the measurement's steps found a contact 0.16 micrometres deep,
  // where the bulk pass, the fitness's, certifies the motion (both promise only that no contact
  // deeper than the 0.5 mm tolerance is missed). Before one verdict, the run's best point was
  // reported infeasible with fitness 1 (1 + a violation of 0).
  const TrajectoryProblem problem(panda_problem("box_panda-0002"));
  const std::vector<double> x{
      0.4289586544170625, 0.6252450782603374, 0.8312975422530524, 0.8052185714898341,
      0.44867675009407293, 0.39802068651855826, 0.2569251204521308, 0.15561419525923093,
      -0.26861513249579705, -0.4419410853564587, -0.5537338837318897, -0.6323558750649729,
      -0.32246146667510533, -0.31525750577854605, -0.15587777796446556, -0.0941601222514361,
      -0.030648279130176093, -0.021176640522178047, 0.10865645673747171, 0.5303041624679832,
      0.09172056993441391, 0.1565836249311232, 0.04908712796649084, 0.06535285954910108,
      0.04980122174380064, 0.11774367428233301, 0.02630379307476538, -0.084765540102965,
      -0.2581770744794589, -0.2334729173025476, -0.10964081391040548, -0.0973107829214035,
      -0.033010378600755175, -0.08318978326682736, -0.18118581147881763, -0.3848155783568519,
      0.3821727651927844, 0.2125041492960662, 0.13061142214440213, 0.10008667923624248,
      -0.1412657954099794, -0.14734921222379782, -0.27166969270076, -0.018949583937739156,
      -0.3517673716060967, -0.2104530760995207, -0.14665901200957077, -0.10925736745279035,
      -0.2656745174577839, -0.38604155533210793, -0.6712789357148896, -0.6935967159506475,
      -0.3918778463190735, -0.5373735509116253, -0.313822941981309, -0.21706075957020587,
      2.953725422992409};
  const Certification measured = problem.certify(x, true);
  CHECK(measured.min_clearance < 0.0);
  CHECK(measured.min_clearance > -problem.scenario().certify_tolerance);
  CHECK(problem.certify(x).collision_free);
  CHECK(measured.collision_free);
  CHECK_THAT(measured.note, Catch::Contains("within the tolerance"));
  const double f = problem.fitness(x);
  CHECK(f < 0.0);
  const Evaluation e = problem.evaluate(x);
  CHECK(e.feasible);
  CHECK(e.certified_collision_free);
  CHECK(e.fitness == f);
  // The constrained form records the same fitness, and its clearance constraint the measured depth:
  // slightly violated (0.16 um) at a point recorded feasible, as intended (the best point is judged
  // by the recorded fitness; a gradient solver's own stop message may still call it infeasible).
  std::vector<double> c(problem.constraint_count());
  double recorded = 0.0;
  problem.constraints(x, c, {}, &recorded);
  CHECK(recorded == f);
  CHECK(c[0] == Approx(-measured.min_clearance));
}

TEST_CASE("a positive time bound rules out contact, for the checkers that say so") {
  // Certification skips the contact test where the time bound, which it computes anyway for the
  // next step, is positive (CollisionChecker::time_bound_clears_contact): at poses near the shelf's
  // boards and a MotionBenchMaker scene's boxes, every link and pair moving, a positive bound must
  // never come with a contact, and poses in contact must be met too.
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  const Scenario capsules =
      load_scenario(std::filesystem::path(SEXTIC_SOURCE_DIR) / "configs/panda_shelf_capsules.yaml");
  struct Case {
    Scenario scenario;
    std::string checker;
    bool claims;  // whether the checker says a positive bound rules out contact
  };
  // FCL decides a capsule's contact by GJK, which agrees with the exact distance only to its
  // tolerance: it claims the rule only when every link is a sphere.
  std::vector<Case> cases{{capsules, "superquadric", true},
                          {capsules, "superquadric_conservative", true},
                          {capsules, "fcl", false},
                          {panda_problem("table_pick_panda-0001"), "fcl", true},
                          {panda_problem("box_panda-0002"), "fcl", true},
                          {panda_problem("box_panda-0002"), "superquadric", true}};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0), noise(-0.4, 0.4), speed(50.0, 2000.0);
  for (Case& test : cases) {
    Scenario& s = test.scenario;
    s.collision = test.checker;
    const TrajectoryProblem problem(s);
    const CollisionChecker& checker = problem.checker();
    INFO(s.name << ", " << test.checker);
    CHECK(checker.time_bound_clears_contact() == test.claims);
    if (!test.claims) continue;
    std::vector<double> link_speed(problem.capsules().size()), pair_speed(s.self_pairs.size());
    std::vector<Vec3> arm(s.robot.arm_point_count());
    int contacts = 0, cleared = 0;
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<double> q(s.start.size());
      const double along = unit(rng);
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = s.start[j] + along * (s.goal[j] - s.start[j]) + noise(rng);
      s.robot.arm_points(q, arm);
      for (double& v : link_speed) v = speed(rng);
      for (double& v : pair_speed) v = speed(rng);
      const double bound = checker.time_lower_bound(arm, LinkSpeeds{link_speed, pair_speed, 2000.0});
      const bool contact = checker.in_collision(arm);
      if (bound > 0.0) CHECK_FALSE(contact);
      contacts += contact ? 1 : 0;
      cleared += bound > 0.0 ? 1 : 0;
    }
    CHECK(contacts > 20);
    CHECK(cleared > 20);
  }
}

namespace {

// A checker that forwards every call to another, for the wrappers below to change a few.
class Forwarding : public CollisionChecker {
 public:
  explicit Forwarding(std::unique_ptr<CollisionChecker> inner) : inner_(std::move(inner)) {}
  std::string_view name() const noexcept override { return inner_->name(); }
  ClearanceMeasure measure() const noexcept override { return inner_->measure(); }
  bool in_collision(std::span<const Vec3> arm) const override { return inner_->in_collision(arm); }
  PoseClearance clearance(std::span<const Vec3> arm) const override { return inner_->clearance(arm); }
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override {
    return inner_->clearance_below(arm, cutoff);
  }
  double clearance_lower_bound(std::span<const Vec3> arm) const override { return inner_->clearance_lower_bound(arm); }
  double distance_lower_bound(std::span<const Vec3> arm) const override { return inner_->distance_lower_bound(arm); }
  double time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const override {
    return inner_->time_lower_bound(arm, speeds);
  }
  bool time_bound_clears_contact() const override { return inner_->time_bound_clears_contact(); }
  bool clearance_decides_contact() const override { return inner_->clearance_decides_contact(); }
  double link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const override {
    return inner_->link_distance_lower_bound(link, a, b);
  }
  std::span<const Aabb> contact_bounds() const override { return inner_->contact_bounds(); }
  std::size_t first_collision(const ArmBatch& batch) const override { return inner_->first_collision(batch); }

 protected:
  std::unique_ptr<CollisionChecker> inner_;
};

// Counts its contact tests, and may decline the rule that a positive time bound rules out contact,
// and a report's taking of the clearance's verdict for the contact test: certification with and
// without the rules, side by side.
class ContactTestCounter final : public Forwarding {
 public:
  // `rule`: the positive-bound rule; `clearance_rule`: the clearance's verdict when measuring.
  ContactTestCounter(std::unique_ptr<CollisionChecker> inner, bool rule, bool clearance_rule)
      : Forwarding(std::move(inner)), rule_(rule), clearance_rule_(clearance_rule) {}
  bool in_collision(std::span<const Vec3> arm) const override {
    ++tests;
    return inner_->in_collision(arm);
  }
  bool time_bound_clears_contact() const override { return rule_ && inner_->time_bound_clears_contact(); }
  bool clearance_decides_contact() const override {
    return clearance_rule_ && inner_->clearance_decides_contact();
  }
  mutable std::size_t tests = 0;

 private:
  bool rule_, clearance_rule_;
};

}  // namespace

TEST_CASE("certification with the positive-bound rule gives what it gives without it, joints at rest included") {
  // The verdict, the first contact's time and the number of checked times, to the bit, with and
  // without skipping the contact test where the time bound is positive, and a report's (which
  // measures) with and without taking the clearance's verdict for the contact test's, where the
  // checker says the two agree to the bit (the spherized Panda's), on motions of the capsule
  // Panda in the shelf and of the spherized Panda on table_pick_panda-0001 (near a certified motion
  // of each, and at random), and on the same with joint 1 at rest (start and goal equal, no free
  // coefficient): its link's speed is then 0, but a joint moves it, and its angle may change in the
  // last bit, so the rule stays off there. The rule must have spared tests elsewhere, and contacts
  // and certified motions must both be met.
  if (!sextic_test::has_backend("fcl") || !sextic_test::has_backend("urdf")) return;
  struct Case {
    Scenario scenario;
    std::vector<double> free;  // a certified motion
    bool resting = false;
  };
  std::vector<Case> cases{
      {load_scenario(std::filesystem::path(SEXTIC_SOURCE_DIR) / "configs/panda_shelf_capsules.yaml"),
       // the fitness benchmarks' G (perf/perf.cpp), certified free by 8.9 mm
       {-6.452307567314232e-05, 1.4987921782602055e-05, 5.558152582071418e-05, 7.376290908713202e-05,
        -5.836573354619888e-06, -1.0385878843857161e-08, -9.528860512722704e-07}},
      // the S-curve x = 0, T = 4 s, certified free by 12 mm (docs/collision.md)
      {panda_problem("table_pick_panda-0001"), {}}};
  cases[1].free.assign(cases[1].scenario.lower.size(), 0.0);
  cases[1].free.back() = 4.0;
  for (std::size_t i = 0, count = cases.size(); i < count; ++i) {
    Case still = cases[i];
    still.scenario.goal[0] = still.scenario.start[0];
    still.scenario.name += " with joint 1 at rest";
    still.resting = true;
    cases.push_back(still);
  }
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long long spared = 0;
  // The verdict, its first contact's time (to the bit), the checked times and the note.
  auto same_verdict = [](const Certification& x, const Certification& y) {
    CHECK(x.collision_free == y.collision_free);
    REQUIRE(x.first_contact_time.has_value() == y.first_contact_time.has_value());
    if (x.first_contact_time)
      CHECK(std::bit_cast<std::uint64_t>(*x.first_contact_time) == std::bit_cast<std::uint64_t>(*y.first_contact_time));
    CHECK(x.steps == y.steps);
    CHECK(x.note == y.note);
  };
  for (const Case& test : cases) {
    const Scenario& s = test.scenario;
    const World world{s.obstacles, s.link_radius, s.capsules, s.self_pairs};
    auto counter = [&](bool rule, bool clearance_rule) {
      return std::make_unique<ContactTestCounter>(
          make_checker(s.collision, world, s.collision_options, s.collision_where), rule, clearance_rule);
    };
    auto with_rule = counter(true, true), without_rule = counter(false, false), bound_rule_only = counter(true, false);
    const ContactTestCounter &counted_with = *with_rule, &counted_without = *without_rule,
                             &counted_bound_only = *bound_rule_only;
    const TrajectoryProblem a(s, std::move(with_rule)), b(s, std::move(without_rule)),
        a_bound_only(s, std::move(bound_rule_only));
    const std::size_t per_joint = (a.dimension() - (s.free_duration() ? 1 : 0)) / s.start.size();
    int free = 0, contact = 0;
    long long spared_bulk = 0, spared_measuring = 0;  // contact tests spared by the rules
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<double> x = test.free;
      for (std::size_t k = 0; k < x.size(); ++k) {
        const double range = s.upper[k] - s.lower[k];
        // Half the trials a hair from the certified motion, half anywhere in the bounds.
        x[k] = trial < 6 ? std::clamp(x[k] + 0.002 * range * (unit(rng) - 0.5), s.lower[k], s.upper[k])
                         : s.lower[k] + range * unit(rng);
      }
      if (test.resting) std::fill(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(per_joint), 0.0);
      const std::size_t tests_with = counted_with.tests, tests_without = counted_without.tests;
      const Certification ca = a.certify(x, false), cb = b.certify(x, false);
      spared_bulk += static_cast<long long>(counted_without.tests - tests_without) -
                     static_cast<long long>(counted_with.tests - tests_with);
      INFO(s.name << ", trial " << trial);
      same_verdict(ca, cb);
      (ca.collision_free ? free : contact) += 1;
      // The report's pass: the same verdict, first contact, checked times and deepest point.
      const std::size_t measured_with = counted_with.tests, measured_bound_only = counted_bound_only.tests;
      const Certification ma = a.certify(x, true), mb = b.certify(x, true), mc = a_bound_only.certify(x, true);
      spared_measuring += static_cast<long long>(counted_bound_only.tests - measured_bound_only) -
                          static_cast<long long>(counted_with.tests - measured_with);
      same_verdict(ma, mb);
      CHECK(ma.collision_free == ca.collision_free);
      CHECK(std::bit_cast<std::uint64_t>(ma.min_clearance) == std::bit_cast<std::uint64_t>(mb.min_clearance));
      CHECK(std::bit_cast<std::uint64_t>(ma.min_clearance_time) ==
            std::bit_cast<std::uint64_t>(mb.min_clearance_time));
      CHECK(mc.steps == ma.steps);
      CHECK(std::bit_cast<std::uint64_t>(mc.min_clearance) == std::bit_cast<std::uint64_t>(ma.min_clearance));
    }
    INFO(s.name << ": " << free << " free, " << contact << " in contact");
    if (test.resting) {
      CHECK(spared_bulk == 0);
    } else {
      CHECK(free > 0);
      CHECK(contact > 0);
      CHECK(spared_bulk > 0);
    }
    // Only the spherized Panda's checker decides contact by its clearance (the capsules' by GJK).
    CHECK(counted_with.clearance_decides_contact() == (s.capsules.front().a == s.capsules.front().b));
    CHECK((spared_measuring > 0) == counted_with.clearance_decides_contact());
    CHECK(spared_measuring >= 0);
    spared += spared_bulk;
  }
  CHECK(spared > 100);
}

namespace {

// Counts the poses whose clearance it is asked for; `full`: measures every one in full
// (clearance_below() is clearance()), as reports did before they skipped what cannot come below
// the least so far; else clearance_below() says no more than its contract: a clearance not below
// the cutoff comes back as +inf, with no pair.
class PoseCounter final : public Forwarding {
 public:
  PoseCounter(std::unique_ptr<CollisionChecker> inner, bool full) : Forwarding(std::move(inner)), full_(full) {}
  PoseClearance clearance(std::span<const Vec3> arm) const override {
    ++poses;
    return inner_->clearance(arm);
  }
  PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const override {
    ++poses;
    ++below_calls;
    if (full_) return inner_->clearance(arm);
    const PoseClearance below = inner_->clearance_below(arm, cutoff);
    if (below.clearance < cutoff) return below;
    ++above;
    return {};
  }
  // Poses asked for, of them found not below the cutoff, and the calls of clearance_below().
  mutable std::size_t poses = 0, above = 0, below_calls = 0;

 private:
  bool full_;
};

bool same_bits(double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); }

}  // namespace

TEST_CASE("a report that skips what cannot come below the least so far reports what measuring every pose does") {
  // evaluate() measures at each sample only the pairs that could come below the least so far, and
  // its certification's measuring pass the same out of contact (refine() measuring in full the
  // values it uses beside a contact). The checker here says no more than clearance_below()'s
  // contract (a value not below the cutoff comes back as +inf, with no pair). Against the same problem
  // measuring every pair of every pose: the whole report to the bit, the least clearance's time and
  // pair, the first collision's, the certification's deepest point, checked times (one clearance
  // asked for at each: values measured again in full are not checked times) and note, on the
  // paper scenario, 3 and 24 random boxes, spheres and cylinders (with a 0.5 and a 20 mm
  // tolerance), the capsule Panda in its shelf and the spherized Panda on table_pick_panda-0001 and
  // bookshelf_thin_panda-0001, at random G (free and in contact), with every checker.
  struct Case {
    Scenario scenario;
    double spread;  // of x around 0, as a share of each bound's range
    int trials = 10;
    std::vector<double> fixed;  // a first x, when given
  };
  std::vector<Case> cases{{paper_scenario(), 0.25, 10, {}}};
  for (const int count : {3, 24}) {
    Scenario s = paper_scenario();
    s.name = std::to_string(count) + " random obstacles";
    std::mt19937_64 rng(static_cast<std::uint64_t>(count));
    s.obstacles = sextic_test::random_obstacles(count, rng);
    cases.push_back({s, 1.0, 10, {}});
    // Coarse steps (a 20 mm tolerance): a check just before a contact may then lie above the least
    // so far, a value refine() must measure in full.
    s.name += ", 20 mm tolerance";
    s.certify_tolerance = 20.0;
    cases.push_back({s, 1.0, 40, {}});
  }
  if (sextic_test::has_backend("fcl") && sextic_test::has_backend("urdf")) {
    cases.push_back(
        {load_scenario(std::filesystem::path(SEXTIC_SOURCE_DIR) / "configs/panda_shelf_capsules.yaml"), 0.3, 10, {}});
    cases.push_back({panda_problem("table_pick_panda-0001"), 0.05, 10, {}});
    // The final point of an OMPL RRTConnect + BOBYQA chain on bookshelf_thin_panda-0001, in contact,
    // where checked times beside its contacts are found not below the least so far and are measured
    // in full again (their poses are not checked times: the number of steps does not change).
    cases.push_back({panda_problem("bookshelf_thin_panda-0001"), 0.05, 2,
                     {-0.16986581750875995,  -0.08793427366612327,  -0.37010744161368336, 0.1686854296418545,
                      -0.06746130164488129,  0.10045516503099972,   -0.0008204741349207012, 0.11963303496151223,
                      0.15158380531410298,   0.30435204229774904,   0.437036520379122,     0.6037416150596062,
                      0.4576980039058931,    0.3514791921833833,    0.26257787170038416,   0.19664543876709217,
                      -0.10217276316096768,  -0.1510657705477101,   -0.2528665563786534,   -0.26152655501494504,
                      -0.13159565909862803,  -0.08046881584070675,  0.006944953623048811,  0.0887117575853793,
                      0.02606390935901537,   -0.026024255913350558, 0.10695161810876552,   -0.07974980473403903,
                      0.05741509386976329,   -0.030081955740742572, -8.533372643082515e-05, -0.03253833375874038,
                      0.16362838015282133,   0.2880677776184415,    0.45825459503681554,   0.49597356775782764,
                      0.4278566483772863,    0.3369105166917672,    0.25887273416825085,   0.21908188748716562,
                      0.19161384555557248,   0.27113707198686576,   0.5109646335551439,    0.39609778179937916,
                      0.43469272229538447,   0.252275725585025,     0.1939099056431859,    0.09441603377651564,
                      -0.33757531435264543,  -0.45386210436953167,  -0.3470863538181055,   -0.6141300977769175,
                      -0.5654757028843749,   -0.26020317399419035,  -0.18433061179545795,  0.12307320141765299,
                      2.869370468030402}});
  }
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int contact = 0, refined = 0;
  std::size_t above = 0, poses = 0;
  for (Case& test : cases) {
    Scenario& s = test.scenario;
    std::vector<std::string> checkers{s.collision};
    if (s.capsules.empty()) {
      checkers = {"superquadric", "superquadric_conservative"};
      if (sextic_test::has_backend("fcl")) checkers.push_back("fcl");
    }
    for (const std::string& name : checkers) {
      s.collision = name;
      const World world{s.obstacles, s.link_radius, s.capsules, s.self_pairs};
      auto checker = [&](bool in_full) {
        return std::make_unique<PoseCounter>(make_checker(name, world, s.collision_options, s.collision_where),
                                             in_full);
      };
      auto full_checker = checker(true), pruned_checker = checker(false);
      const PoseCounter& full_count = *full_checker;
      const PoseCounter& pruned_count = *pruned_checker;
      const TrajectoryProblem full(s, std::move(full_checker)), pruned(s, std::move(pruned_checker));
      // A quarter under AddressSanitizer (about 15 times slower).
      const int trials = sextic_test::under_asan() ? std::max(1, test.trials / 4) : test.trials;
      for (int trial = 0; trial < trials; ++trial) {
        std::vector<double> x(full.dimension());
        for (std::size_t k = 0; k < x.size(); ++k) {
          const double middle = 0.5 * (full.lower()[k] + full.upper()[k]);
          x[k] = std::clamp(middle + 0.5 * test.spread * (full.upper()[k] - full.lower()[k]) * unit(rng),
                            full.lower()[k], full.upper()[k]);
        }
        if (trial == 0 && !test.fixed.empty()) x = test.fixed;
        const Evaluation a = full.evaluate(x), b = pruned.evaluate(x);
        INFO(s.name << ", " << name << ", trial " << trial);
        CHECK(same_bits(a.min_clearance, b.min_clearance));
        CHECK(same_bits(a.min_clearance_time, b.min_clearance_time));
        CHECK(a.min_clearance_link == b.min_clearance_link);
        CHECK(a.min_clearance_obstacle == b.min_clearance_obstacle);
        CHECK(a.min_clearance_other_link == b.min_clearance_other_link);
        CHECK(same_bits(a.min_distance, b.min_distance));
        REQUIRE(a.first_collision.has_value() == b.first_collision.has_value());
        if (a.first_collision) {
          CHECK(a.first_collision->sample == b.first_collision->sample);
          CHECK(a.first_collision->link == b.first_collision->link);
          CHECK(a.first_collision->obstacle == b.first_collision->obstacle);
          CHECK(a.first_collision->other_link == b.first_collision->other_link);
        }
        const Certification &ca = a.certification, &cb = b.certification;
        CHECK(ca.collision_free == cb.collision_free);
        CHECK(same_bits(ca.min_clearance, cb.min_clearance));
        CHECK(same_bits(ca.min_clearance_time, cb.min_clearance_time));
        REQUIRE(ca.first_contact_time.has_value() == cb.first_contact_time.has_value());
        if (ca.first_contact_time) CHECK(same_bits(*ca.first_contact_time, *cb.first_contact_time));
        CHECK(ca.steps == cb.steps);
        CHECK(ca.note == cb.note);
        CHECK(a.feasible == b.feasible);
        CHECK(same_bits(a.fitness, b.fitness));
        CHECK(same_bits(a.violation, b.violation));
        // The measuring pass asks once per checked time; the values it measures again in full are
        // not checked times.
        const std::size_t calls = pruned_count.below_calls;
        const Certification measured = pruned.certify(x, true);
        CHECK(pruned_count.below_calls - calls == measured.steps);
        CHECK(measured.steps == cb.steps);
        CHECK(full.certify(x, true).steps == ca.steps);  // (and the poses asked for stay the same)
        contact += a.first_collision.has_value() || !ca.collision_free;
        refined += ca.min_clearance < 0.0;
      }
      // The same poses asked for, and some found not below the least so far (the contract's path).
      INFO(s.name << ", " << name << ": " << pruned_count.above << " of " << pruned_count.poses
                  << " poses not below the cutoff");
      CHECK(pruned_count.poses == full_count.poses);
      CHECK(pruned_count.above > 0);
      above += pruned_count.above;
      poses += pruned_count.poses;
    }
  }
  CHECK(contact > 20);
  CHECK(refined > 10);
  CHECK(above > poses / 5);
}

TEST_CASE("a report's contacts at the samples are violation()'s and the contact test's, to the bit") {
  // evaluate() sums the samples' depths in its own walk and hands them to violation(), and where
  // the checker's clearance decides contact (the spherized Panda's) it takes contact from the
  // clearance it measured, measuring below 0 only where that was not below the least so far.
  // Against violation() walking the samples itself (the fitness's), and against the same report
  // with the contact test at every sample (the clearance's verdict declined): the violation, the
  // fitness and the first collision to the bit, with every checker, at random G, free and in
  // contact, checked at the samples and in continuous time.
  std::vector<Scenario> cases;
  for (const int count : {3, 24}) {
    Scenario s = paper_scenario();
    s.name = std::to_string(count) + " random obstacles";
    std::mt19937_64 rng(static_cast<std::uint64_t>(100 + count));
    s.obstacles = sextic_test::random_obstacles(count, rng);
    cases.push_back(s);
  }
  if (sextic_test::has_backend("fcl") && sextic_test::has_backend("urdf"))
    for (const char* name : {"table_pick_panda-0001", "box_panda-0002", "bookshelf_thin_panda-0001"})
      cases.push_back(panda_problem(name));
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int in_contact = 0, deciding = 0;
  for (Scenario& s : cases) {
    s.infeasible = InfeasibleScore::graded;
    std::vector<std::string> checkers{s.collision};
    if (s.capsules.empty()) {
      checkers = {"superquadric", "superquadric_conservative"};
      if (sextic_test::has_backend("fcl")) checkers.push_back("fcl");
    }
    for (const CollisionTime time : {CollisionTime::samples, CollisionTime::continuous}) {
      s.collision_time = time;
      for (const std::string& name : checkers) {
        s.collision = name;
        const World world{s.obstacles, s.link_radius, s.capsules, s.self_pairs};
        const TrajectoryProblem problem(s);
        const TrajectoryProblem tested(
            s, std::make_unique<ContactTestCounter>(make_checker(name, world, s.collision_options, s.collision_where),
                                                    true, false));
        const int trials = sextic_test::under_asan() ? 2 : 8;
        for (int trial = 0; trial < trials; ++trial) {
          std::vector<double> x(problem.dimension());
          for (std::size_t k = 0; k < x.size(); ++k) {
            const double middle = 0.5 * (problem.lower()[k] + problem.upper()[k]);
            const double spread = s.capsules.empty() ? 0.5 : 0.05;
            x[k] = std::clamp(middle + spread * (problem.upper()[k] - problem.lower()[k]) * unit(rng),
                              problem.lower()[k], problem.upper()[k]);
          }
          INFO(s.name << ", " << name << ", " << (time == CollisionTime::samples ? "samples" : "continuous")
                      << ", trial " << trial);
          const Evaluation e = problem.evaluate(x), t = tested.evaluate(x);
          CHECK(same_bits(e.violation, problem.violation(x)));
          CHECK(same_bits(e.fitness, problem.fitness(x)));
          CHECK(same_bits(e.violation, t.violation));
          CHECK(same_bits(e.fitness, t.fitness));
          REQUIRE(e.first_collision.has_value() == t.first_collision.has_value());
          if (e.first_collision) {
            CHECK(e.first_collision->sample == t.first_collision->sample);
            CHECK(same_bits(e.first_collision->time, t.first_collision->time));
            CHECK(e.first_collision->link == t.first_collision->link);
            CHECK(e.first_collision->obstacle == t.first_collision->obstacle);
            CHECK(e.first_collision->other_link == t.first_collision->other_link);
          }
          const bool contact = e.first_collision.has_value();
          in_contact += contact;
          deciding += contact && problem.checker().clearance_decides_contact();
        }
      }
    }
  }
  INFO(in_contact << " reports in contact at a sample, " << deciding << " by the clearance's verdict");
  CHECK(in_contact > 20);
  if (sextic_test::has_backend("fcl") && sextic_test::has_backend("urdf")) CHECK(deciding > 5);
}

TEST_CASE("the certified fitness certifies the kinematics its own walk computed, whatever came before") {
  // The fitness hands certification the blocks its sample walk computed (kept per thread from call
  // to call); a block left from another point would change verdicts. Forward and backward through
  // the same points, each fitness against the report's (whose certification computes its own
  // verdict) and against certify(), which computes its blocks.
  std::mt19937_64 rng(41);
  Scenario s = paper_scenario();
  s.collision_time = CollisionTime::continuous;
  std::vector<Obstacle> extra = sextic_test::random_obstacles(6, rng);
  s.obstacles.insert(s.obstacles.end(), extra.begin(), extra.end());
  // Around the paper's G and around a motion that passes through the paper's box between samples.
  std::uniform_real_distribution<double> scale(-1.2, 1.2), near(0.97, 1.03);
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 40; ++i) {
    std::vector<double> g = i % 2 ? sextic_test::kPaperG : sextic_test::kBetweenSamples;
    for (double& x : g) x *= i % 2 ? scale(rng) : near(rng);
    points.push_back(g);
  }
  int certified = 0, refused = 0;  // over the checkers
  for (const std::string checker : {"superquadric", "fcl"}) {
    if (!CheckerRegistry::instance().find(checker)) continue;
    CAPTURE(checker);
    s.collision = checker;
    const TrajectoryProblem forward(s), backward(s);
    std::vector<double> ahead(points.size()), behind(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) ahead[i] = forward.fitness(points[i]);
    for (std::size_t i = points.size(); i-- > 0;) behind[i] = backward.fitness(points[i]);
    for (std::size_t i = 0; i < points.size(); ++i) {
      CAPTURE(i);
      CHECK(std::bit_cast<std::uint64_t>(ahead[i]) == std::bit_cast<std::uint64_t>(behind[i]));
      const Evaluation e = forward.evaluate(points[i]);
      CHECK(std::bit_cast<std::uint64_t>(ahead[i]) == std::bit_cast<std::uint64_t>(e.fitness));
      if (e.within_velocity_limit && e.within_acceleration_limit && !e.first_collision) {
        const bool clear = forward.certify(points[i]).collision_free;
        CHECK(e.feasible == clear);
        (clear ? certified : refused) += 1;
      }
    }
  }
  CHECK(certified >= 10);  // both verdicts are tested (the superquadric's surface around the box
  CHECK(refused >= 3);     // is met between samples)
}
