// Microbenchmarks: build/bin/sextic-perf [--benchmark_filter=... --benchmark_repetitions=N].
// The fast path and the straightforward reference (sextic/reference.hpp) run side by side, so
// every speed-up is a ratio from one run. docs/performance.md has the numbers and the commands;
// scripts/plot_perf.py draws the scaling charts from --benchmark_out JSON.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sextic/backends.hpp"
#if SEXTIC_WITH_PAGMO
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "../src/optimizers/pagmo_support.hpp"
#include "sextic/support/random.hpp"
#endif
#include "sextic/forms/penalty_form.hpp"
#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/collision/fcl_checker.hpp"
#include "sextic/optimizers/ga.hpp"
#include "sextic/optimizers/run.hpp"
#include "oracles/reference.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace {

using sextic::Scenario;
using sextic::TrajectoryProblem;
using sextic::Vec3;

const std::vector<double> kPaperG{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
// Breaks the acceleration limit on joint 2, so the fitness returns before any collision test.
const std::vector<double> kOverLimit{0.0, 12e-5, 0.0, 0.0, 0.0, 0.0};
// The 7-DOF scenario's planned G (sextic plan configs/iiwa7.yaml --seed 1): feasible.
const std::vector<double> kIiwaG{-9.469e-07, 1.0792e-05, -1.0084e-05, -1.1906e-06, 1.2909e-05, 5.2838e-06, -1.5023e-05};

const char* kCheckers[] = {"superquadric", "superquadric_conservative", "fcl"};

const TrajectoryProblem& problem_for(const std::string& key, const std::function<Scenario()>& make) {
  static std::map<std::string, std::unique_ptr<TrajectoryProblem>> problems;
  auto& p = problems[key];
  if (!p) p = std::make_unique<TrajectoryProblem>(make());
  return *p;
}

Scenario paper_with(const char* checker) {
  Scenario s = sextic::paper_scenario();
  s.collision = checker;
  return s;
}

const TrajectoryProblem& paper(const char* checker = "superquadric") {
  return problem_for(std::string("paper/") + checker, [&] { return paper_with(checker); });
}

// The Franka Panda from its URDF in the 10-box shelf (configs/panda_shelf.yaml).
const TrajectoryProblem& panda_shelf(const char* checker, const char* config = "panda_shelf") {
  return problem_for(std::string(config) + "/" + checker, [&] {
    Scenario s = sextic::load_scenario(std::string(SEXTIC_SOURCE_DIR) + "/configs/" + config + ".yaml");
    s.collision = checker;
    return s;
  });
}

// ---------------------------------------------------------------- kinematics

void BM_ForwardKinematics(benchmark::State& state) {
  const sextic::Robot& robot = paper().scenario().robot;
  std::vector<Vec3> points(robot.arm_point_count());
  const std::vector<double> q{1.2, 0.7, 1.5, 0.1, 0.3, 0.0};
  for (auto _ : state) {
    robot.arm_points(q, points);
    benchmark::DoNotOptimize(points.data());
  }
  state.SetLabel("one pose");
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematics_Batched(benchmark::State& state) {
  const sextic::Robot& robot = paper().scenario().robot;
  sextic::JointBatch q;
  q.samples = sextic::kBatchSamples;
  std::mt19937_64 rng(1);
  for (std::size_t j = 0; j < robot.dof(); ++j)
    for (std::size_t k = 0; k < sextic::kBatchSamples; ++k)
      q.q[j][k] = std::uniform_real_distribution<double>(-3, 3)(rng);
  sextic::ArmBatch arm;
  for (auto _ : state) {
    robot.arm_points(q, arm);
    benchmark::DoNotOptimize(arm.x[1]);
  }
  // Poses per second, comparable with the row above.
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sextic::kBatchSamples));
  state.SetLabel("32 poses");
}
BENCHMARK(BM_ForwardKinematics_Batched);

void BM_ForwardKinematics_Reference(benchmark::State& state) {
  const sextic::Robot& robot = paper().scenario().robot;
  const std::vector<double> q{1.2, 0.7, 1.5, 0.1, 0.3, 0.0};
  for (auto _ : state) benchmark::DoNotOptimize(sextic::reference_arm_points(robot, q));
  state.SetLabel("one pose, 4x4");
}
BENCHMARK(BM_ForwardKinematics_Reference);

// ---------------------------------------------------------------- one evaluation, fast and reference

void BM_Fitness(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const auto& problem = paper(checker);
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(kPaperG));
  state.SetLabel(checker);
}
BENCHMARK(BM_Fitness)->DenseRange(0, 2);

#if SEXTIC_WITH_URDF
// The Panda (7 joints, URDF) against the 10-box shelf, 101 samples, at a feasible G (sextic plan
// configs/panda_shelf.yaml --seed 1): every sample is checked. (G = 0, the quintic, collides.)
const std::vector<double> kPandaG{-1.52903e-05, 1.12572e-05,  9.31547e-06, 4.52022e-05,
                                  7.63515e-06,  -3.84502e-06, -9.52886e-07};
void BM_Fitness_PandaShelf(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const auto& problem = panda_shelf(checker);
  const std::vector<double>& g = kPandaG;
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(g));
  state.SetLabel(std::string(checker) + (problem.evaluate(g).collision ? ", colliding" : ", free"));
}
BENCHMARK(BM_Fitness_PandaShelf)->DenseRange(0, 2);

// The same with the Panda's 14 collision capsules (the hand's and fingers' included) and
// self-collision (configs/panda_shelf_capsules.yaml),
// at a feasible G of that scenario (sextic plan configs/panda_shelf_capsules.yaml --seed 1).
const std::vector<double> kPandaCapsulesG{-6.452307567314232e-05, 1.4987921782602055e-05, 5.558152582071418e-05,
                                          7.376290908713202e-05,  -5.836573354619888e-06, -1.0385878843857161e-08,
                                          -9.528860512722704e-07};
void BM_Fitness_PandaShelfCapsules(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const auto& problem = panda_shelf(checker, "panda_shelf_capsules");
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(kPandaCapsulesG));
  state.SetLabel(std::string(checker) + (problem.evaluate(kPandaCapsulesG).collision ? ", colliding" : ", free") +
                 ", " + std::to_string(problem.capsules().size()) + " capsules, " +
                 std::to_string(problem.scenario().self_pairs.size()) + " self pairs");
}
BENCHMARK(BM_Fitness_PandaShelfCapsules)->DenseRange(0, 2);
#endif

#if SEXTIC_WITH_URDF
// A sampling planner's checks (JointSpace, docs/ompl.md) on a MotionBenchMaker problem: the
// 59-sphere Panda with self-collision against box_panda-0001's 7 objects (fcl). 256 poses drawn
// uniformly in the joint range, some free and some not (the label says how many are free).
const sextic::TrajectoryProblem& mbm_box() {
  static const sextic::TrajectoryProblem problem(
      sextic::load_scenario(SEXTIC_SOURCE_DIR "/configs/motionbenchmaker/panda/box_panda/box_panda-0001.yaml"));
  return problem;
}
std::vector<std::vector<double>> random_poses(const sextic::JointSpace& js, std::size_t count) {
  sextic::Random random(1);
  std::vector<std::vector<double>> poses(count, std::vector<double>(js.joint_count()));
  for (auto& q : poses)
    for (std::size_t j = 0; j < q.size(); ++j) q[j] = random.uniform(js.position_lower()[j], js.position_upper()[j]);
  return poses;
}

void BM_PoseFree_MotionBenchMaker(benchmark::State& state) {
  const sextic::JointSpace& js = *mbm_box().joint_space();
  const auto poses = random_poses(js, 256);
  std::size_t i = 0, free = 0;
  for (const auto& q : poses) free += js.pose_free(q) ? 1 : 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(js.pose_free(poses[i]));
    i = (i + 1) % poses.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("59 spheres, fcl, " + std::to_string(free) + " of 256 poses free");
}
BENCHMARK(BM_PoseFree_MotionBenchMaker);

// Edges of 0.3 rad (L2, about RRTConnect's default range here) from the start pose toward each
// random pose, certified in continuous time at 0.5 mm; the label gives the poses checked per edge.
void BM_EdgeFree_MotionBenchMaker(benchmark::State& state) {
  const sextic::JointSpace& js = *mbm_box().joint_space();
  const auto targets = random_poses(js, 64);
  std::vector<std::vector<double>> ends;
  const std::span<const double> a = js.start_pose();
  for (const auto& t : targets) {
    double length = 0.0;
    for (std::size_t j = 0; j < t.size(); ++j) length += (t[j] - a[j]) * (t[j] - a[j]);
    length = std::sqrt(length);
    std::vector<double> b(t.size());
    for (std::size_t j = 0; j < t.size(); ++j) b[j] = a[j] + 0.3 / length * (t[j] - a[j]);
    ends.push_back(b);
  }
  std::uint64_t poses = 0, edges = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const sextic::EdgeCheck e = js.edge_free(a, ends[i]);
    poses += e.poses;
    ++edges;
    i = (i + 1) % ends.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(poses));
  state.SetLabel("0.3 rad edges from the start, " +
                 std::to_string(static_cast<double>(poses) / static_cast<double>(std::max<std::uint64_t>(1, edges))) +
                 " poses per edge (items: poses)");
}
BENCHMARK(BM_EdgeFree_MotionBenchMaker);

// Every metric (TrajectoryProblem::evaluate(), `sextic evaluate`, the bench's final judgement) of
// MotionBenchMaker straight lines at their shortest duration (x = 0): table_pick-0001 clear (too
// fast for the acceleration limits), box-0002, cage-0001 and bookshelf_thin-0001 deep in an object
// (72, 73 and 48 mm).
void BM_FullEvaluation_MotionBenchMaker(benchmark::State& state) {
  static const char* const kNames[] = {"table_pick_panda/table_pick_panda-0001", "box_panda/box_panda-0002",
                                       "cage_panda/cage_panda-0001", "bookshelf_thin_panda/bookshelf_thin_panda-0001"};
  const char* name = kNames[state.range(0)];
  const sextic::TrajectoryProblem problem(sextic::load_scenario(std::string(SEXTIC_SOURCE_DIR) +
                                                                "/configs/motionbenchmaker/panda/" + name + ".yaml"));
  std::vector<double> x(problem.dimension(), 0.0);
  x.back() = problem.scenario().duration;
  for (auto _ : state) benchmark::DoNotOptimize(problem.evaluate(x));
  const sextic::Evaluation e = problem.evaluate(x);
  state.SetLabel(std::string(name).substr(std::string(name).find('/') + 1) + ", " +
                 std::to_string(e.certification.steps) + " checks, deepest " +
                 std::to_string(std::min(0.0, e.certification.min_clearance)) + " mm");
}
BENCHMARK(BM_FullEvaluation_MotionBenchMaker)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
#endif

void BM_Fitness_Reference(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const auto& problem = paper(checker);
  for (auto _ : state)
    benchmark::DoNotOptimize(sextic::reference_evaluate(problem.scenario(), problem.checker(), kPaperG).fitness);
  state.SetLabel(checker);
}
BENCHMARK(BM_Fitness_Reference)->DenseRange(0, 2);

void BM_EarlyExit(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper().fitness(kOverLimit));
  state.SetLabel("acceleration limit broken");
}
BENCHMARK(BM_EarlyExit);

void BM_EarlyExit_Reference(benchmark::State& state) {
  const auto& problem = paper();
  for (auto _ : state)
    benchmark::DoNotOptimize(sextic::reference_evaluate(problem.scenario(), problem.checker(), kOverLimit).fitness);
  state.SetLabel("no early exit");
}
BENCHMARK(BM_EarlyExit_Reference);

// The richer trajectory families on the paper scenario at the same 101 samples and obstacle, at
// the motion of the paper's G (coefficient 1 of each joint = G T^6 / 64, the rest 0), so every
// family evaluates the same feasible motion: the cost of the family alone. Arg: k; bspline: -m.
Scenario paper_family(long k) {
  Scenario s = sextic::paper_scenario();
  s.trajectory.kind = k > 0 ? sextic::FamilyKind::polynomial : sextic::FamilyKind::bspline;
  s.trajectory.coefficients = static_cast<std::size_t>(k > 0 ? k : -k);
  s.lower.assign(6 * s.trajectory.coefficients, -10.0);
  s.upper.assign(6 * s.trajectory.coefficients, 10.0);
  return s;
}
std::vector<double> family_point(long k) {
  const std::size_t kk = static_cast<std::size_t>(k > 0 ? k : -k);
  std::vector<double> x(6 * kk, 0.0);
  if (k > 0)
    for (std::size_t j = 0; j < 6; ++j) x[j * kk] = kPaperG[j] * 1e6 / 64.0;
  return x;
}

void BM_Fitness_Family(benchmark::State& state) {
  const long k = state.range(0);
  const auto& problem = problem_for("family/" + std::to_string(k), [&] { return paper_family(k); });
  const auto x = family_point(k);
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(x));
  state.SetLabel(k > 0 ? "polynomial k=" + std::to_string(k) : "bspline m=" + std::to_string(-k));
}
BENCHMARK(BM_Fitness_Family)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(-4);

// The exact maxima of |qd|, |qdd| and |qddd| of all six joints (one trajectory).
void BM_ExactMaxima_Family(benchmark::State& state) {
  const long k = state.range(0);
  const auto& problem = problem_for("family/" + std::to_string(k), [&] { return paper_family(k); });
  const auto& p = problem.parameterization();
  std::vector<double> x = family_point(k);
  // A non-trivial motion: every coefficient set (the maxima's cost grows with the real roots).
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.05 * std::sin(static_cast<double>(i) + 1.0);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t j = 0; j < 6; ++j) {
      const sextic::JointMaxima m = p.joint_maxima(x, j);  // what limit_maxima uses
      sum += m.velocity.value + m.acceleration.value + m.jerk.value;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(k > 0 ? "polynomial k=" + std::to_string(k) : "bspline m=" + std::to_string(-k));
}
BENCHMARK(BM_ExactMaxima_Family)->Arg(1)->Arg(4)->Arg(8)->Arg(-4)->Arg(-8)->Unit(benchmark::kMicrosecond);

// Every metric, exact distances and certification included (sextic evaluate, result.json).
void BM_FullEvaluation(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper().evaluate(kPaperG));
}
BENCHMARK(BM_FullEvaluation)->Unit(benchmark::kMicrosecond);

// The smoothed penalty form (gradient solvers) as a solver sees it: value alone and value with
// gradient, each with the exact fitness the form records for the Objective.
void BM_Penalty(benchmark::State& state) {
  const bool gradient = state.range(0) == 1;
  std::vector<double> grad(gradient ? 6 : 0);
  sextic::ThreadPool pool(1);
  sextic::Objective objective(paper(), sextic::Budget{}, pool);
  sextic::PenaltyForm form(objective, sextic::PenaltySettings{});
  for (auto _ : state) {
    benchmark::DoNotOptimize(form.value(kPaperG, grad));
    benchmark::DoNotOptimize(grad.data());
  }
  state.SetLabel(gradient ? "with gradient" : "value");
}
BENCHMARK(BM_Penalty)->Arg(0)->Arg(1);

// ---------------------------------------------------------------- whole runs and populations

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

// A population near the paper's G (feasible points: every sample is checked), evaluated through
// the thread pool as the GA does. Wall time: compare threads:1 with threads:2.
void BM_Population(benchmark::State& state) {
  const std::size_t threads = static_cast<std::size_t>(state.range(0));
  const std::size_t size = static_cast<std::size_t>(state.range(1));
  sextic::ThreadPool pool(threads);
  std::mt19937_64 rng(3);
  std::vector<std::vector<double>> points(size, kPaperG);
  for (auto& g : points)
    for (double& x : g) x *= std::uniform_real_distribution<double>(0.9, 1.1)(rng);
  std::vector<double> fitness(size);
  const auto& problem = paper();
  for (auto _ : state) {
    pool.parallel_for(size, [&](std::size_t i) { fitness[i] = problem.fitness(points[i]); });
    benchmark::DoNotOptimize(fitness.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * size));
}
BENCHMARK(BM_Population)->ArgNames({"threads", "size"})->ArgsProduct({{1, 2}, {50, 1000}})->UseRealTime();

#if SEXTIC_WITH_PAGMO
// The pagmo wrapper's cost per evaluation, three ways over the same 1000 points of the paper
// scenario (population 20, one thread): a whole pagmo `de` run through Sextic's wrapper; the same
// `de` on a bare pagmo problem that scales u to G and calls the fitness directly (no Objective, no
// budget, one evolve of 49 generations), from the wrapper's initial population and seed, so that
// it evaluates the wrapper's very points; and a plain loop over those points, in their order. The
// bodies are functions of their own so that scripts/pagmo_overhead.sh can count their instructions
// under callgrind.
namespace {

class RecordingProblem final : public sextic::Problem {
 public:
  explicit RecordingProblem(const sextic::Problem& inner) : inner_(inner) {}
  std::size_t dimension() const noexcept override { return inner_.dimension(); }
  std::span<const double> lower() const noexcept override { return inner_.lower(); }
  std::span<const double> upper() const noexcept override { return inner_.upper(); }
  double fitness(std::span<const double> x) const override {
    points.emplace_back(x.begin(), x.end());  // one thread only
    return inner_.fitness(x);
  }
  mutable std::vector<std::vector<double>> points;

 private:
  const sextic::Problem& inner_;
};

constexpr std::uint64_t kDeSeed = 1;

std::unique_ptr<sextic::Optimizer> pagmo_de() {
  sextic::register_backends();
  const sextic::OptimizerEntry* entry = sextic::OptimizerRegistry::instance().find("de");
  return entry->make(sextic::Options::resolve(entry->options, {}, "optimizer.options"));
}

const std::vector<std::vector<double>>& de_points() {
  static const std::vector<std::vector<double>> points = [] {
    RecordingProblem recording(paper());
    sextic::ThreadPool pool(1);
    sextic::Budget budget;
    budget.max_evaluations = 1000;
    sextic::Objective objective(recording, budget, pool);
    pagmo_de()->minimize(objective, kDeSeed);
    return recording.points;
  }();
  return points;
}

// In the unit box, scaled to G as the wrapper scales it (G = lower + u (upper - lower)), so that it
// evaluates the wrapper's very points.
struct BareUdp {
  const sextic::Problem* problem = nullptr;
  std::vector<std::vector<double>>* points = nullptr;  // when set, records what it evaluates
  mutable std::vector<double> g;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    const auto lo = problem->lower(), hi = problem->upper();
    g.resize(u.size());
    for (std::size_t j = 0; j < u.size(); ++j) g[j] = lo[j] + std::clamp(u[j], 0.0, 1.0) * (hi[j] - lo[j]);
    if (points) points->push_back(g);
    return {problem->fitness(g)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const std::size_t n = problem ? problem->dimension() : 1;
    return {pagmo::vector_double(n, 0.0), pagmo::vector_double(n, 1.0)};
  }
};

}  // namespace

[[gnu::noinline]] double pagmo_wrapper_run(sextic::Optimizer& solver, sextic::ThreadPool& pool) {
  sextic::Budget budget;
  budget.max_evaluations = 1000;
  sextic::Objective objective(paper(), budget, pool);
  solver.minimize(objective, kDeSeed);
  return objective.best_fitness();
}

[[gnu::noinline]] double bare_de(std::vector<std::vector<double>>* record) {
  const pagmo::problem problem{BareUdp{&paper(), record, {}}};
  // The wrapper's initial population and algorithm seed for run seed kDeSeed (PagmoOptimizer::minimize).
  sextic::Random random(kDeSeed);
  std::uint64_t state = random.next();
  const unsigned seed = sextic::detail::derive_seed(state);
  pagmo::population pop(problem, 0u, 1u);
  for (std::size_t i = 0; i < 20; ++i) {
    pagmo::vector_double u(problem.get_nx());
    for (double& v : u) v = random.uniform();
    pop.push_back(u);
  }
  pagmo::algorithm algo(pagmo::de(49u, 0.8, 0.9, 2u, 0.0, 0.0, seed));
  pop = algo.evolve(pop);
  return pop.champion_f()[0];
}

[[gnu::noinline]] double pagmo_bare_run() { return bare_de(nullptr); }

[[gnu::noinline]] double pagmo_plain_loop(const std::vector<std::vector<double>>& points) {
  const auto& problem = paper();
  double best = 0.0;
  for (const auto& x : points) best = std::min(best, problem.fitness(x));
  return best;
}

void BM_PagmoDeRun(benchmark::State& state) {
  sextic::ThreadPool pool(1);
  const auto solver = pagmo_de();
  for (auto _ : state) benchmark::DoNotOptimize(pagmo_wrapper_run(*solver, pool));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1000);
}
BENCHMARK(BM_PagmoDeRun)->Unit(benchmark::kMillisecond);

void BM_PagmoDePlainLoop(benchmark::State& state) {
  const auto& points = de_points();
  for (auto _ : state) benchmark::DoNotOptimize(pagmo_plain_loop(points));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points.size()));
}
BENCHMARK(BM_PagmoDePlainLoop)->Unit(benchmark::kMillisecond);

void BM_PagmoDeBare(benchmark::State& state) {
  // The bare run evaluates the wrapper's very points, in its order: the comparison is of the same work.
  const auto& points = de_points();
  std::vector<std::vector<double>> seen;
  bare_de(&seen);
  if (seen != points) {
    state.SkipWithError("the bare run does not evaluate the wrapper's points");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(pagmo_bare_run());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1000);
}
BENCHMARK(BM_PagmoDeBare)->Unit(benchmark::kMillisecond);
#endif

// ---------------------------------------------------------------- how cost grows

// Time samples: the paper scenario with 50 ... 2000 samples.
void BM_Scaling_Samples(benchmark::State& state) {
  const std::size_t samples = static_cast<std::size_t>(state.range(0));
  const auto& problem = problem_for("samples/" + std::to_string(samples), [&] {
    Scenario s = sextic::paper_scenario();
    s.samples = samples;
    return s;
  });
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(kPaperG));
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_Scaling_Samples)->Arg(50)->Arg(101)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000);

// Obstacles: the paper's box and up to 199 more, 40-120 mm boxes scattered over the workspace
// where they leave the paper's G collision-free (so every evaluation checks every sample).
std::vector<sextic::Obstacle> scattered_boxes(std::size_t count) {
  static std::vector<sextic::Obstacle> boxes = [] {
    std::vector<sextic::Obstacle> out{sextic::paper_scenario().obstacles[0]};
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> xy(-1000, 1000), z(-200, 1000), size(40, 120);
    while (out.size() < 200) {
      const sextic::Box box{Vec3(xy(rng), xy(rng), z(rng)), Vec3(size(rng), size(rng), size(rng)),
                            sextic::Mat3::Identity()};
      Scenario s = paper_with("fcl");
      s.obstacles = {box};
      s.link_radius = 10.0;  // keep a margin, so the box stays clear for every checker
      if (TrajectoryProblem(s).fitness(kPaperG) < 0.0) out.push_back(box);
    }
    return out;
  }();
  return {boxes.begin(), boxes.begin() + static_cast<long>(count)};
}

void BM_Scaling_Obstacles(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const std::size_t count = static_cast<std::size_t>(state.range(1));
  const auto& problem = problem_for(std::string("obstacles/") + checker + "/" + std::to_string(count), [&] {
    Scenario s = paper_with(checker);
    s.obstacles = scattered_boxes(count);
    return s;
  });
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(kPaperG));
  state.counters["obstacles"] = static_cast<double>(count);
  state.SetLabel(checker);
}
BENCHMARK(BM_Scaling_Obstacles)
    ->ArgNames({"checker", "obstacles"})
    ->ArgsProduct({{0, 2}, {1, 2, 5, 10, 20, 50, 100, 200}});

// Far obstacles (issue 13): the paper scenario plus N spheres 3-6 m from the arm, every metric
// (sextic evaluate: clearance, exact distances, certification). The broadphase keeps the cost of a
// far sphere near zero; scripts/far_obstacles.sh times the whole command, file loading included.
void BM_FarSpheres(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const std::size_t count = static_cast<std::size_t>(state.range(1));
  const auto& problem = problem_for(std::string("far/") + checker + "/" + std::to_string(count), [&] {
    Scenario s = paper_with(checker);
    for (std::size_t i = 0; i < count; ++i)
      s.obstacles.push_back(sextic::Sphere{
          Vec3(3000.0 + 100.0 * static_cast<double>(i % 30), -1500.0 + 100.0 * static_cast<double>((i / 30) % 30),
               100.0 * static_cast<double>(i / 900)),
          50.0});
    return s;
  });
  for (auto _ : state) benchmark::DoNotOptimize(problem.evaluate(kPaperG));
  state.counters["spheres"] = static_cast<double>(count);
  state.SetLabel(checker);
}
BENCHMARK(BM_FarSpheres)
    ->ArgNames({"checker", "spheres"})
    ->ArgsProduct({{0, 2}, {0, 1000, 10000, 50000}})
    ->Unit(benchmark::kMicrosecond);

// Joints: the 6-DOF paper arm against the 7-DOF configs/iiwa7.yaml, both feasible G.
void BM_Scaling_Joints(benchmark::State& state) {
  const bool seven = state.range(0) == 7;
  const auto& problem =
      seven ? problem_for("iiwa7", [] { return sextic::load_scenario(SEXTIC_SOURCE_DIR "/configs/iiwa7.yaml"); })
            : paper();
  const std::vector<double>& g = seven ? kIiwaG : kPaperG;
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(g));
  state.counters["joints"] = static_cast<double>(problem.dimension());
}
BENCHMARK(BM_Scaling_Joints)->Arg(6)->Arg(7);

// Continuous-time certification of the paper's G, against the 101-sample fitness, by tolerance.
void BM_Certify(benchmark::State& state) {
  const char* checker = kCheckers[state.range(0)];
  const double tolerance = static_cast<double>(state.range(1)) / 10.0;
  const auto& problem = problem_for("certify/" + std::string(checker) + "/" + std::to_string(state.range(1)), [&] {
    Scenario s = paper_with(checker);
    s.certify_tolerance = tolerance;
    return s;
  });
  std::size_t steps = 0;
  for (auto _ : state) {
    const sextic::Certification c = problem.certify(kPaperG);
    steps = c.steps;
    benchmark::DoNotOptimize(c.collision_free);
  }
  state.counters["checks"] = static_cast<double>(steps);
  state.counters["tolerance_mm"] = tolerance;
  state.SetLabel(checker);
}
BENCHMARK(BM_Certify)
    ->ArgNames({"checker", "tol_x10"})
    ->ArgsProduct({{0, 2}, {1, 5, 20, 100}})
    ->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------- single link tests

// One link against the paper's box: a link near the box (one end inside it: in contact), one that
// passes 2.8 mm outside one of its edges (their bounding boxes overlap: the narrow phase decides)
// and one far away.
const std::array<Vec3, 2> kNearLink{Vec3(-260, -150, 100), Vec3(-100, -150, 300)};
const std::array<Vec3, 2> kApartLink{Vec3(-238, -108, 100), Vec3(-258, -88, 100)};
const std::array<Vec3, 2> kFarLink{Vec3(200, 300, 100), Vec3(300, 300, 300)};
template <class Checker>
void link_test(benchmark::State& state, const std::array<Vec3, 2>& link, bool distance) {
  const sextic::World world{{sextic::Box{Vec3(-400, -200, 0), Vec3(300, 200, 500)}}, 0.0};
  const Checker checker(world);
  for (auto _ : state) {
    if (distance)
      benchmark::DoNotOptimize(checker.clearance(link).clearance);
    else
      benchmark::DoNotOptimize(checker.in_collision(link));
  }
}
void BM_Link_Superquadric_HitTest_Near(benchmark::State& s) {
  link_test<sextic::SuperquadricChecker>(s, kNearLink, false);
}
void BM_Link_Superquadric_HitTest_Far(benchmark::State& s) {
  link_test<sextic::SuperquadricChecker>(s, kFarLink, false);
}
void BM_Link_Superquadric_Clearance(benchmark::State& s) { link_test<sextic::SuperquadricChecker>(s, kNearLink, true); }
void BM_Link_Fcl_HitTest_Near(benchmark::State& s) { link_test<sextic::FclChecker>(s, kNearLink, false); }
void BM_Link_Fcl_HitTest_Apart(benchmark::State& s) { link_test<sextic::FclChecker>(s, kApartLink, false); }
void BM_Link_Fcl_HitTest_Far(benchmark::State& s) { link_test<sextic::FclChecker>(s, kFarLink, false); }
void BM_Link_Fcl_Distance(benchmark::State& s) { link_test<sextic::FclChecker>(s, kNearLink, true); }
BENCHMARK(BM_Link_Superquadric_HitTest_Near);
BENCHMARK(BM_Link_Superquadric_HitTest_Far);
BENCHMARK(BM_Link_Superquadric_Clearance);
BENCHMARK(BM_Link_Fcl_HitTest_Near);
BENCHMARK(BM_Link_Fcl_HitTest_Apart);
BENCHMARK(BM_Link_Fcl_HitTest_Far);
BENCHMARK(BM_Link_Fcl_Distance);

}  // namespace

int main(int argc, char** argv) {
  sextic::register_backends();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
