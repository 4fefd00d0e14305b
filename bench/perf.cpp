// Microbenchmarks: build/bin/sextic-perf [--benchmark_repetitions=N ...]. See docs/performance.md.

#include <benchmark/benchmark.h>

#include <vector>

#include "sextic/ga.hpp"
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
