// Microbenchmarks: build/bin/sextic-perf [--benchmark_repetitions=N ...]. See docs/performance.md.

#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sextic/fcl_checker.hpp"
#include "sextic/ga.hpp"
#include "sextic/superquadric.hpp"
#include "sextic/optimizer.hpp"

namespace {

const std::vector<double> kPaperG{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
// Breaks the acceleration limit on joint 2, so the fitness returns before any collision test.
const std::vector<double> kOverLimit{0.0, 12e-5, 0.0, 0.0, 0.0, 0.0};

const sextic::TrajectoryProblem& paper() {
  static const sextic::TrajectoryProblem problem(sextic::paper_scenario());
  return problem;
}

void BM_Fitness_PaperG(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper().fitness(kPaperG));
}
BENCHMARK(BM_Fitness_PaperG);

void BM_Fitness_EarlyExit(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper().fitness(kOverLimit));
}
BENCHMARK(BM_Fitness_EarlyExit);

void BM_FullEvaluation_PaperG(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper().evaluate(kPaperG));
}
BENCHMARK(BM_FullEvaluation_PaperG);

void BM_ForwardKinematics(benchmark::State& state) {
  const sextic::Robot& robot = paper().scenario().robot;
  std::vector<sextic::Vec3> points(robot.arm_point_count());
  const std::vector<double> q{1.2, 0.7, 1.5, 0.1, 0.3, 0.0};
  for (auto _ : state) {
    robot.arm_points(q, points);
    benchmark::DoNotOptimize(points.data());
  }
}
BENCHMARK(BM_ForwardKinematics);

const sextic::TrajectoryProblem& paper_with(const char* checker) {
  static std::map<std::string, std::unique_ptr<sextic::TrajectoryProblem>> problems;
  auto& p = problems[checker];
  if (!p) {
    sextic::Scenario s = sextic::paper_scenario();
    s.collision = checker;
    p = std::make_unique<sextic::TrajectoryProblem>(s);
  }
  return *p;
}

void BM_Fitness_PaperG_Fcl(benchmark::State& state) {
  const auto& problem = paper_with("fcl");
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(kPaperG));
}
BENCHMARK(BM_Fitness_PaperG_Fcl);

// Continuous-time certification of the paper's G, against the 101-sample fitness above.
void BM_Certify_PaperG(benchmark::State& state) {
  const auto& problem = paper_with(state.range(0) == 0 ? "superquadric" : "fcl");
  for (auto _ : state) benchmark::DoNotOptimize(problem.certify(kPaperG).collision_free);
  state.SetLabel(state.range(0) == 0 ? "superquadric" : "fcl");
}
BENCHMARK(BM_Certify_PaperG)->Arg(0)->Arg(1);

// One link against the paper's box: a link near the box (not rejected by bounding boxes) and one
// far away.
template <class Checker>
void link_test(benchmark::State& state, bool near, bool distance) {
  const sextic::World world{{sextic::Box{sextic::Vec3(-400, -200, 0), sextic::Vec3(300, 200, 500)}}, 0.0};
  const Checker checker(world);
  const std::array<sextic::Vec3, 2> link =
      near ? std::array<sextic::Vec3, 2>{sextic::Vec3(-260, -150, 100), sextic::Vec3(-100, -150, 300)}
           : std::array<sextic::Vec3, 2>{sextic::Vec3(200, 300, 100), sextic::Vec3(300, 300, 300)};
  for (auto _ : state) {
    if (distance) benchmark::DoNotOptimize(checker.clearance(link).clearance);
    else benchmark::DoNotOptimize(checker.in_collision(link));
  }
}
void BM_Link_Superquadric_HitTest_Near(benchmark::State& s) { link_test<sextic::SuperquadricChecker>(s, true, false); }
void BM_Link_Superquadric_HitTest_Far(benchmark::State& s) { link_test<sextic::SuperquadricChecker>(s, false, false); }
void BM_Link_Superquadric_Clearance(benchmark::State& s) { link_test<sextic::SuperquadricChecker>(s, true, true); }
void BM_Link_Fcl_HitTest_Near(benchmark::State& s) { link_test<sextic::FclChecker>(s, true, false); }
void BM_Link_Fcl_HitTest_Far(benchmark::State& s) { link_test<sextic::FclChecker>(s, false, false); }
void BM_Link_Fcl_Distance(benchmark::State& s) { link_test<sextic::FclChecker>(s, true, true); }
BENCHMARK(BM_Link_Superquadric_HitTest_Near);
BENCHMARK(BM_Link_Superquadric_HitTest_Far);
BENCHMARK(BM_Link_Superquadric_Clearance);
BENCHMARK(BM_Link_Fcl_HitTest_Near);
BENCHMARK(BM_Link_Fcl_HitTest_Far);
BENCHMARK(BM_Link_Fcl_Distance);

// One whole paper GA run (population 50, 20 generations: 990 evaluations) on one thread.
void BM_PaperGaRun(benchmark::State& state) {
  sextic::ThreadPool pool(1);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    sextic::Objective objective(paper(), sextic::Budget{}, pool);
    sextic::GeneticAlgorithm ga{sextic::GaSettings{}};
    ga.minimize(objective, seed++);
    benchmark::DoNotOptimize(objective.best_fitness());
  }
}
BENCHMARK(BM_PaperGaRun)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
