// The joint space planners see (sextic/problem/joint_space.hpp) and the OMPL back end
// (sextic/optimizers/ompl_optimizer.hpp): pose checks counted as evaluations, straight edges
// against dense sampling, the straight line's fit, and OMPL's plans on MotionBenchMaker problems,
// judged by the exact evaluation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "paper_fixtures.hpp"
#include "shifted_sphere.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "sextic/optimizers/objective.hpp"
#include "sextic/optimizers/run.hpp"
#include "sextic/problem/joint_space.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/error.hpp"
#include "sextic/support/random.hpp"
#include "sextic/support/thread_pool.hpp"

using namespace sextic;
namespace fs = std::filesystem;

namespace {

const fs::path kMbm = fs::path(SEXTIC_SOURCE_DIR) / "configs/motionbenchmaker/panda";

bool has_mbm_backends() { return sextic_test::has_backend("urdf") && sextic_test::has_backend("fcl"); }

OptimizerResult plan(const TrajectoryProblem& problem, const std::string& optimizer, RawOptions options,
                     std::int64_t max_evaluations, std::uint64_t seed = 1, std::size_t threads = 1) {
  RunSettings settings;
  settings.optimizer = optimizer;
  settings.options = std::move(options);
  settings.budget.max_evaluations = max_evaluations;
  settings.seed = seed;
  settings.threads = threads;
  return run_optimizer(problem, settings);
}

RawOptions raw(std::initializer_list<std::pair<const char*, const char*>> values) {
  RawOptions out;
  for (const auto& [k, v] : values) out[k] = RawOption{v, {}};
  return out;
}

}  // namespace

TEST_CASE("Objective: pose checks count as whole evaluations at the problem's rate") {
  const TrajectoryProblem problem(load_scenario(sextic_test::kPaper));
  ThreadPool pool(1);
  Budget budget;
  budget.max_evaluations = 5;
  Objective objective(problem, budget, pool);
  // 101 poses make one evaluation of the paper's fitness (its 101 samples): 250 poses are 2
  // evaluations with 48 left over, and 60 more make 310 = 3 * 101 + 7.
  objective.record_pose_checks(250, 101);
  CHECK(objective.evaluations() == 2);
  objective.record_pose_checks(60, 101);
  CHECK(objective.evaluations() == 3);
  CHECK(objective.pose_checks() == 310);
  CHECK(objective.remaining() == 2);
  objective.record_pose_checks(2 * 101, 101);
  CHECK(objective.done());
  CHECK(objective.budget_stop_reason()->cause == StopCause::max_evaluations);
}

TEST_CASE("JointSpace: the paper problem's range, poses and the straight line's fit") {
  const TrajectoryProblem problem(load_scenario(sextic_test::kPaper));
  const JointSpace* js = problem.joint_space();
  REQUIRE(js);
  CHECK(js->joint_count() == 6);
  CHECK(js->poses_per_evaluation() == 101);
  const Scenario& s = problem.scenario();
  for (std::size_t j = 0; j < 6; ++j) {
    CHECK(js->start_pose()[j] == s.start[j]);
    CHECK(js->position_lower()[j] <= std::min(s.start[j], s.goal[j]));
    CHECK(js->position_upper()[j] >= std::max(s.start[j], s.goal[j]));
  }
  CHECK(js->pose_free(js->start_pose()));
  CHECK(js->pose_free(js->goal_pose()));
  // Outside the range is not free, whatever the obstacles.
  std::vector<double> outside(js->start_pose().begin(), js->start_pose().end());
  outside[0] = js->position_upper()[0] + 0.1;
  CHECK_FALSE(js->pose_free(outside));

  // The straight line, fitted, is the family's own straight-line point: G = 0 (the quintic).
  const PathFit line = js->fit_path({s.start, s.goal});
  REQUIRE(line.x.size() == 6);
  for (double g : line.x) CHECK(std::abs(g) < 1e-15);
  CHECK(line.max_deviation < 1e-12);
  CHECK(line.duration == s.duration);
  // The paper's G = 0 motion passes through the box (docs/problem.md): its first contact is inside (0, 1).
  const double contact = js->first_contact(line.x);
  CHECK(contact > 0.0);
  CHECK(contact < 1.0);
  // The paper's optimum is certified free.
  CHECK(js->first_contact(sextic_test::kPaperG) < 0.0);
  CHECK_THROWS_AS(js->fit_path({s.goal, s.start}), std::invalid_argument);
  CHECK_THROWS_AS(js->fit_path({s.start}), std::invalid_argument);
}

TEST_CASE("JointSpace: a straight edge is free exactly when dense sampling finds no contact deeper than the tolerance") {
  const TrajectoryProblem problem(load_scenario(sextic_test::kPaper));
  const JointSpace& js = *problem.joint_space();
  const Scenario& s = problem.scenario();
  const std::size_t n = 6, points = s.robot.arm_point_count();
  Random random(7);
  int free_edges = 0, blocked_edges = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<double> a(n), b(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double lo = std::min(s.start[j], s.goal[j]) - 0.3, hi = std::max(s.start[j], s.goal[j]) + 0.3;
      a[j] = random.uniform(lo, hi);
      b[j] = random.uniform(lo, hi);
    }
    if (!js.pose_free(a)) continue;
    const EdgeCheck e = js.edge_free(a, b);
    // The independent reference: 20,000 poses along the edge, each with the checker's clearance.
    double lowest = std::numeric_limits<double>::infinity();
    std::vector<Vec3> arm(points);
    std::vector<double> q(n);
    for (int k = 0; k <= 20000; ++k) {
      const double t = k / 20000.0;
      for (std::size_t j = 0; j < n; ++j) q[j] = a[j] + t * (b[j] - a[j]);
      s.robot.arm_points(q, arm);
      lowest = std::min(lowest, problem.checker().clearance(arm).clearance);
    }
    if (lowest > 0.0) CHECK(e.free);                           // never a contact where there is none
    if (lowest < -s.certify_tolerance) CHECK_FALSE(e.free);    // never a miss deeper than the tolerance
    CHECK(e.poses >= 1);
    CHECK(e.poses < 20000);
    (e.free ? free_edges : blocked_edges)++;
  }
  // Both kinds were drawn, so both directions were tested.
  CHECK(free_edges >= 5);
  CHECK(blocked_edges >= 5);
}

TEST_CASE("JointSpace: a free-duration B-spline's straight line fits to x = 0, timed at its tightest limit") {
  if (!has_mbm_backends()) return;
  const TrajectoryProblem problem(load_scenario(kMbm / "box_panda/box_panda-0001.yaml"));
  const JointSpace& js = *problem.joint_space();
  const Scenario& s = problem.scenario();
  const PathFit line = js.fit_path({s.start, s.goal});
  REQUIRE(line.x.size() == problem.dimension());
  for (std::size_t i = 0; i + 1 < line.x.size(); ++i) CHECK(std::abs(line.x[i]) < 1e-12);
  CHECK(line.x.back() == line.duration);
  // At the duration chosen, some joint is at one of its limits (to 1e-6), and none is over.
  const Evaluation e = problem.evaluate(line.x);
  double tightest = 0.0;
  for (std::size_t j = 0; j < js.joint_count(); ++j) {
    const JointMaxima m = problem.parameterization().joint_maxima(line.x, j, false);
    CHECK(m.velocity.value <= s.velocity_limit[j] * (1 + 1e-12));
    CHECK(m.acceleration.value <= s.acceleration_limit[j] * (1 + 1e-12));
    tightest = std::max({tightest, m.velocity.value / s.velocity_limit[j], m.acceleration.value / s.acceleration_limit[j]});
  }
  if (line.duration > s.duration) CHECK(tightest == Approx(1.0).epsilon(1e-6));
  (void)e;
}

TEST_CASE("ompl: RRTConnect plans through a thin bookshelf; its fit is feasible and certified, the line is not") {
  if (!has_mbm_backends() || !sextic_test::has_backend("ompl")) return;
  const TrajectoryProblem problem(load_scenario(kMbm / "bookshelf_thin_panda/bookshelf_thin_panda-0002.yaml"));
  const Scenario& s = problem.scenario();
  const PathFit line = problem.fit_path({s.start, s.goal});
  CHECK_FALSE(problem.feasible(line.x));
  const OptimizerResult r = plan(problem, "ompl", raw({{"planner", "RRTConnect"}}), 3000);
  CHECK(r.evaluation.feasible);
  CHECK(r.evaluation.certification.collision_free);
  CHECK(r.stop_reason.name() == "path found");
  CHECK(r.evaluations <= 3000);
  const nlohmann::json report = nlohmann::json::parse(r.files.at("ompl.json"));
  // The evaluations are the pose checks at 101 to one evaluation, plus one per fit judged.
  std::int64_t fits = 0;
  for (const auto& a : report["attempts"]) fits += 1 + a["fit"]["refits"].get<std::int64_t>();
  CHECK(r.evaluations == static_cast<std::int64_t>(report["pose_checks"].get<std::uint64_t>() / 101) + fits);
  CHECK(report["attempts"][0]["length"].get<double>() <= report["attempts"][0]["raw_length"].get<double>());

  // The same seed gives the same point, with one thread or two.
  const OptimizerResult again = plan(problem, "ompl", raw({{"planner", "RRTConnect"}}), 3000, 1, 2);
  CHECK(again.params == r.params);
  CHECK(again.evaluations == r.evaluations);
}

TEST_CASE("ompl: budgets are honoured, and a plan that finds nothing is an infeasible run that says why") {
  if (!has_mbm_backends() || !sextic_test::has_backend("ompl")) return;
  const TrajectoryProblem problem(load_scenario(kMbm / "cage_panda/cage_panda-0001.yaml"));
  // 40 evaluations are 4,040 pose checks: too few for the cage (RRTConnect needs over 100,000).
  const OptimizerResult small = plan(problem, "ompl", {}, 40);
  CHECK(small.evaluations <= 40);
  CHECK(small.stop_reason.name() == "max_evaluations");
  CHECK_FALSE(small.evaluation.feasible);
  // The planner's own time limit, with no budget: no path in a microsecond.
  const OptimizerResult quick = plan(problem, "ompl", raw({{"time", "1e-6"}}), 0);
  CHECK(quick.stop_reason.name() == "no path within the planner's time");
  CHECK(quick.stop_reason.cause == StopCause::iteration_limit);
  CHECK_FALSE(quick.evaluation.feasible);
  CHECK(quick.evaluations >= 1);  // the straight line's point, judged
}

TEST_CASE("ompl: planners by name, their parameters checked before anything runs") {
  if (!sextic_test::has_backend("ompl")) return;
  const OptimizerEntry& entry = find_optimizer("ompl", {});
  for (const char* planner : {"RRTConnect", "RRTstar", "BITstar", "PRM", "KPIECE1", "LazyPRM"})
    CHECK_NOTHROW(entry.build(raw({{"planner", planner}}), "optimizer.options"));
  CHECK_THROWS_AS(entry.build(raw({{"planner", "RRTConect"}}), "optimizer.options"), InputError);
  CHECK_NOTHROW(entry.build(raw({{"planner", "RRTConnect"}, {"planner.range", "0.5"}}), "optimizer.options"));
  try {
    (void)entry.build(raw({{"planner", "RRTConnect"}, {"planner.bogus", "1"}}), "optimizer.options");
    FAIL("an unknown planner parameter was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "optimizer.options.planner.bogus");
    CHECK(e.message().find("range") != std::string::npos);  // the parameters it does take
  }
  // A problem without a joint space (a test function) is refused with a clear error.
  const sextic_test::ShiftedSphere bowl;
  ThreadPool pool(1);
  Objective objective(bowl, Budget{}, pool);
  CHECK_THROWS_AS(entry.build({}, "optimizer.options")->minimize(objective, 1), InputError);
}

TEST_CASE("ompl: other planners solve an open table problem, reproducibly where the table says so") {
  if (!has_mbm_backends() || !sextic_test::has_backend("ompl")) return;
  const TrajectoryProblem problem(load_scenario(kMbm / "table_pick_panda/table_pick_panda-0003.yaml"));
  for (const std::string planner : {"RRTConnect", "RRT", "RRTstar"}) {
    INFO(planner);
    // RRTstar improves its path until the budget ends it: 300 evaluations' worth of pose checks;
    // it and RRT may not have reached the goal by then, and say so.
    const OptimizerResult a = plan(problem, "ompl", raw({{"planner", planner.c_str()}}), 300, 5);
    const OptimizerResult b = plan(problem, "ompl", raw({{"planner", planner.c_str()}}), 300, 5);
    CHECK(a.evaluations <= 300);
    CHECK(a.params == b.params);
    if (planner != "RRTConnect")
      CHECK((a.evaluation.feasible || a.stop_reason.name() == "max_evaluations"));
    else
      CHECK(a.evaluation.feasible);
  }
}

TEST_CASE("ompl as a chain's first stage: the next stage (the GA, SADE) starts from its fitted point") {
  if (!has_mbm_backends() || !sextic_test::has_backend("ompl")) return;
  const TrajectoryProblem problem(load_scenario(kMbm / "bookshelf_thin_panda/bookshelf_thin_panda-0002.yaml"));
  // The chain's first stage runs with the seed the chain derives for it (chain.cpp) and 80 % of the
  // budget: the same run as this one.
  const OptimizerResult alone = plan(problem, "ompl", {}, 320, 1 + 0x9e3779b97f4a7c15ULL);
  REQUIRE(alone.evaluation.feasible);
  std::vector<std::string> next_stages{"ga"};
  if (sextic_test::has_backend("pagmo")) next_stages.emplace_back("sade");
  for (const std::string& next : next_stages) {
    INFO(next);
    RawOptions stages =
        raw({{"stages.0.optimizer", "ompl"}, {"stages.0.share", "0.8"}, {"stages.1.optimizer", next.c_str()}});
    stages["stages.1.generations"] = RawOption{"1", {}};
    const OptimizerResult chained = plan(problem, "chain", stages, 400);
    // The next stage starts at the OMPL stage's point: the chain can only be as good or better, and
    // stays feasible.
    CHECK(chained.evaluation.feasible);
    CHECK(chained.evaluation.fitness <= alone.evaluation.fitness);
    CHECK(chained.evaluations > alone.evaluations);
    // The next stage's initial population holds the fitted point: its generation 0 (the first
    // generation recorded; OMPL records none) is already as good (random members are infeasible here).
    REQUIRE_FALSE(chained.generations.empty());
    // (SADE evaluates it again through its unit box, which may move its last bits.)
    CHECK(chained.generations.front().best_fitness <= alone.evaluation.fitness + 1e-9 * std::abs(alone.evaluation.fitness));
    CHECK(alone.evaluation.fitness < 0.0);
  }
}
