#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <vector>

#include "cli_helpers.hpp"
#include "shifted_sphere.hpp"
#include "sextic/optimizers/ga.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "sextic/optimizers/run.hpp"

using namespace sextic;

namespace {

using ShiftedSphere = sextic_test::ShiftedSphere;

RunSettings ga_settings(std::uint64_t seed, std::size_t threads) {
  RunSettings s;
  s.optimizer = "ga";
  s.seed = seed;
  s.threads = threads;
  return s;
}

}  // namespace

TEST_CASE("registry: unknown names and bad options are errors that list what is valid") {
  const TrajectoryProblem problem(paper_scenario());
  RunSettings s = ga_settings(1, 1);
  s.optimizer = "gaa";
  CHECK_THROWS_WITH(run_optimizer(problem, s),
                    Catch::Contains("unknown optimizer 'gaa' (did you mean 'ga'?); available: ga"));
  s = ga_settings(1, 1);
  s.options["populaton"] = {"10", {}};
  CHECK_THROWS_WITH(run_optimizer(problem, s),
                    Catch::Contains("optimizer.options.populaton: unknown option (did you mean 'population'?)") &&
                        Catch::Contains("valid options: population, generations"));
  s = ga_settings(1, 1);
  s.options["population"] = {"ten", {}};
  CHECK_THROWS_WITH(run_optimizer(problem, s), Catch::Contains("optimizer.options.population: expected an integer"));
  s.options["population"] = {"10.5", {}};
  CHECK_THROWS_WITH(run_optimizer(problem, s), Catch::Contains("expected an integer, got '10.5'"));
  s.options["population"] = {"1", {}};
  CHECK_THROWS_WITH(run_optimizer(problem, s), Catch::Contains("must be in [2, 1e+06], got 1"));
  s = ga_settings(1, 1);
  s.options["selection"] = {"rulette", {}};
  CHECK_THROWS_WITH(
      run_optimizer(problem, s),
      Catch::Contains("'rulette' is not one of: roulette, stochastic_uniform, tournament (did you mean 'roulette'?)"));
  s = ga_settings(1, 1);
  s.options["elite_count"] = {"50", {}};
  CHECK_THROWS_WITH(run_optimizer(problem, s), Catch::Contains("elite_count: must be below the population (50)"));
  CHECK_THROWS_AS(register_optimizer(GeneticAlgorithm::registry_entry()), std::invalid_argument);
}

TEST_CASE("the same seed gives a bit-identical result whatever the thread count") {
  const TrajectoryProblem problem(paper_scenario());
  const OptimizerResult one = run_optimizer(problem, ga_settings(42, 1));
  for (std::size_t threads : {2, 3, 8}) {
    const OptimizerResult many = run_optimizer(problem, ga_settings(42, threads));
    CHECK(many.params == one.params);
    CHECK(many.evaluation.fitness == one.evaluation.fitness);
    REQUIRE(many.history.size() == one.history.size());
    for (std::size_t i = 0; i < one.history.size(); ++i) {
      CHECK(many.history[i].evaluations == one.history[i].evaluations);
      CHECK(many.history[i].best_fitness == one.history[i].best_fitness);
    }
  }
  const OptimizerResult other = run_optimizer(problem, ga_settings(43, 1));
  CHECK(other.params != one.params);
}

TEST_CASE("GA generation composition: 3 elites, 38 crossover and 9 mutation children") {
  const auto c = GeneticAlgorithm::composition(GaSettings{});
  CHECK(c.elites == 3);
  CHECK(c.crossover == 38);  // round(0.8 * 47) = round(37.6)
  CHECK(c.mutation == 9);
  CHECK(c.parents() == 85);
  // A run evaluates 50, then 47 new children per generation (elites keep their scores), and the
  // copied elites make the best of each generation never worse than the one before.
  const TrajectoryProblem problem(paper_scenario());
  const OptimizerResult r = run_optimizer(problem, ga_settings(3, 1));
  REQUIRE(r.generations.size() == 21);
  CHECK(r.evaluations == 50 + 20 * 47);
  CHECK(r.stop_reason.name() == "generations");
  CHECK(r.stop_reason.cause == StopCause::iteration_limit);
  for (std::size_t g = 0; g < r.generations.size(); ++g) {
    CHECK(r.generations[g].evaluations == static_cast<std::int64_t>(50 + 47 * g));
    if (g > 0) CHECK(r.generations[g].best_fitness <= r.generations[g - 1].best_fitness);
    CHECK(r.generations[g].mean_fitness >= r.generations[g].best_fitness);
  }
  CHECK(r.evaluation.fitness == Approx(r.generations.back().best_fitness));
}

TEST_CASE("rank scaling gives the i-th best 1/sqrt(i), summing to the parent count") {
  const std::vector<double> scores{-3.0, -1.0, 0.0, -2.0};  // ranks: 1, 3, 4, 2
  const auto e = GeneticAlgorithm::rank_scaling(scores, 10);
  const double total = 1.0 + 1.0 / std::sqrt(2.0) + 1.0 / std::sqrt(3.0) + 0.5;
  CHECK(e[0] == Approx(10.0 / total));
  CHECK(e[3] == Approx(10.0 / std::sqrt(2.0) / total));
  CHECK(e[1] == Approx(10.0 / std::sqrt(3.0) / total));
  CHECK(e[2] == Approx(10.0 * 0.5 / total));
  CHECK(std::accumulate(e.begin(), e.end(), 0.0) == Approx(10.0));
}

TEST_CASE("roulette selection frequencies match the rank expectations") {
  // 50 distinct scores, 85 parents per spin, 4000 spins (seed 2024). Each individual's count is
  // binomial with p = expectation / 85; every count must lie within 5 standard deviations and the
  // chi-square statistic (49 degrees of freedom) below 90, its 0.9997 quantile.
  std::vector<double> scores(50);
  for (std::size_t i = 0; i < scores.size(); ++i) scores[i] = -static_cast<double>((i * 37) % 50);
  const auto expectation = GeneticAlgorithm::rank_scaling(scores, 85);
  Random random(2024);
  std::vector<double> counts(50, 0.0);
  const int spins = 4000;
  for (int s = 0; s < spins; ++s)
    for (std::size_t i : GeneticAlgorithm::select_roulette(expectation, 85, random)) counts[i] += 1.0;
  const double draws = 85.0 * spins;
  double chi_square = 0.0;
  for (std::size_t i = 0; i < 50; ++i) {
    const double p = expectation[i] / 85.0;
    const double mean = draws * p;
    const double sd = std::sqrt(draws * p * (1 - p));
    CHECK(std::abs(counts[i] - mean) < 5 * sd);
    chi_square += (counts[i] - mean) * (counts[i] - mean) / mean;
  }
  CHECK(chi_square < 90.0);
}

TEST_CASE("stochastic uniform and tournament selection follow the expectations") {
  const std::vector<double> expectation{4.0, 3.0, 2.0, 1.0};
  Random random(5);
  // Stochastic uniform: each individual gets floor or ceil of its expectation, every spin.
  for (int spin = 0; spin < 100; ++spin) {
    std::vector<int> counts(4, 0);
    for (std::size_t i : GeneticAlgorithm::select_stochastic_uniform(expectation, 10, random)) ++counts[i];
    for (std::size_t i = 0; i < 4; ++i) CHECK(std::abs(counts[i] - expectation[i]) < 1.0 + 1e-12);
  }
  // Tournament of 2: P(best wins) = 1 - (3/4)^2 = 7/16.
  int best = 0;
  const int draws = 40000;
  for (std::size_t i : GeneticAlgorithm::select_tournament(expectation, draws, 2, random)) best += i == 0;
  CHECK(best / static_cast<double>(draws) == Approx(7.0 / 16.0).margin(0.01));
}

TEST_CASE("GA finds the minimum of a shifted sphere, with every operator") {
  const ShiftedSphere sphere;
  for (const char* variant : {"default", "gaussian", "intermediate", "arithmetic", "stochastic", "tournament"}) {
    GaSettings s;
    s.generations = 150;
    s.stall_generations = 0;
    const std::string v = variant;
    if (v == "gaussian") s.mutation = GaMutation::gaussian, s.mutation_scale = 0.1;
    if (v == "intermediate") s.crossover = GaCrossover::intermediate;
    if (v == "arithmetic") s.crossover = GaCrossover::arithmetic;
    if (v == "stochastic") s.selection = GaSelection::stochastic_uniform, s.scaling = GaScaling::proportional;
    if (v == "tournament") s.selection = GaSelection::tournament;
    GeneticAlgorithm ga(s);
    ThreadPool pool(1);
    Objective objective(sphere, Budget{}, pool);
    const StopReason reason = ga.minimize(objective, 11);
    INFO(variant);
    CHECK(reason.name() == "generations");
    CHECK(objective.best_fitness() < 1e-3);
    CHECK(objective.best_point()[0] == Approx(1.0).margin(0.05));
    CHECK(objective.best_point()[1] == Approx(-2.0).margin(0.05));
    for (std::size_t j = 0; j < 3; ++j) {
      CHECK(objective.best_point()[j] >= -5.0);
      CHECK(objective.best_point()[j] <= 5.0);
    }
  }
}

TEST_CASE("budgets stop a run: evaluations, target, and stall") {
  const ShiftedSphere sphere;
  ThreadPool pool(2);
  {
    Objective objective(sphere, Budget{120, 0.0, {}}, pool);
    GeneticAlgorithm(GaSettings{}).minimize(objective, 1);
    CHECK(objective.evaluations() == 120);
    CHECK(objective.budget_stop_reason()->name() == "max_evaluations");
  }
  {
    Objective objective(sphere, Budget{0, 0.0, 0.5}, pool);
    GaSettings s;
    s.generations = 1000;
    GeneticAlgorithm(s).minimize(objective, 1);
    CHECK(objective.best_fitness() <= 0.5);
    CHECK(objective.budget_stop_reason()->cause == StopCause::target_reached);
    CHECK(objective.evaluations() < 50 + 1000 * 47);
  }
  {
    Objective objective(sphere, Budget{}, pool);
    GaSettings s;
    s.generations = 100000;
    s.stall_generations = 10;
    const StopReason stall = GeneticAlgorithm(s).minimize(objective, 1);
    CHECK(stall.name() == "stall_generations");
    CHECK(stall.cause == StopCause::converged);
  }
}

#include "sextic/optimizers/chain.hpp"

TEST_CASE("chain: generations count on across the stages, each row with its stage") {
  const ShiftedSphere sphere;
  const RawOptions raw{{"stages.0.optimizer", RawOption{"ga", {}}},
                       {"stages.0.share", RawOption{"0.5", {}}},
                       {"stages.0.population", RawOption{"20", {}}},
                       {"stages.1.optimizer", RawOption{"ga", {}}},
                       {"stages.1.population", RawOption{"20", {}}}};
  const OptimizerEntry* entry = OptimizerRegistry::instance().find("chain");
  REQUIRE(entry != nullptr);
  ChainOptimizer chain(
      ChainOptimizer::parse(Options::resolve_with_extra(entry->options, raw, "optimizer.options", "stages.")));
  ThreadPool pool(1);
  Budget budget;
  budget.max_evaluations = 400;
  Objective objective(sphere, budget, pool);
  chain.minimize(objective, 5);
  const auto& g = objective.generations();
  REQUIRE(g.size() >= 6);
  std::size_t first_of_stage1 = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    INFO(i);
    CHECK(g[i].generation == static_cast<std::int64_t>(i));  // one increasing count, no restart at stage 1
    if (i > 0) {
      CHECK(g[i].evaluations > g[i - 1].evaluations);
      CHECK(g[i].stage >= g[i - 1].stage);
    }
    if (g[i].stage == 1 && first_of_stage1 == 0) first_of_stage1 = i;
  }
  REQUIRE(first_of_stage1 > 0);
  CHECK(g.front().stage == 0);
  CHECK(g.back().stage == 1);
  // Stage 0 ends at its share (200 evaluations); stage 1's first row is its own initial
  // population, a whole new one of 20 evaluated after that.
  CHECK(g[first_of_stage1 - 1].evaluations <= 200);
  CHECK(g[first_of_stage1].evaluations > 200);
  CHECK(g[first_of_stage1].evaluations - g[first_of_stage1 - 1].evaluations >= 20);

  // A solver outside a chain numbers its generations from 0, all in stage 0.
  RunSettings s = ga_settings(5, 1);
  s.options = {{"generations", RawOption{"3", {}}}};
  const OptimizerResult alone = run_optimizer(TrajectoryProblem(paper_scenario()), s);
  REQUIRE(alone.generations.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(alone.generations[i].generation == static_cast<std::int64_t>(i));
    CHECK(alone.generations[i].stage == 0);
  }
}

TEST_CASE("chain: a share of 0 is an error, not an equal part of the rest") {
  const OptimizerEntry* entry = OptimizerRegistry::instance().find("chain");
  REQUIRE(entry != nullptr);
  const RawOptions raw{{"stages.0.optimizer", RawOption{"ga", {}}},
                       {"stages.0.share", RawOption{"0", {"chain.yaml", 7, 12}}},
                       {"stages.1.optimizer", RawOption{"ga", {}}}};
  CHECK_THROWS_WITH(
      ChainOptimizer::parse(Options::resolve_with_extra(entry->options, raw, "optimizer.options", "stages.")),
      Catch::Contains("chain.yaml:7:12") && Catch::Contains("stages.0.share: a share must be above 0"));
  const RawOptions half{{"stages.0.optimizer", RawOption{"ga", {}}},
                        {"stages.0.share", RawOption{"0.25", {}}},
                        {"stages.1.optimizer", RawOption{"ga", {}}}};
  const auto stages =
      ChainOptimizer::parse(Options::resolve_with_extra(entry->options, half, "optimizer.options", "stages."));
  REQUIRE(stages.size() == 2);
  CHECK(stages[0].share == 0.25);
  CHECK(stages[1].share == 0.0);  // unset: the rest
}

TEST_CASE("GA start: quintic puts x = 0 first in the initial population and leaves the rest as drawn") {
  // ShiftedSphere at 0: 1 + 4 + 0.25 = 5.25 by hand. The initial population is evaluated in order
  // on one thread, so member i is the i-th point asked for.
  auto initial = [](GaStart start) {
    sextic_test::LoggedSphere sphere;
    GaSettings s;
    s.start = start;
    GeneticAlgorithm ga(s);
    ThreadPool pool(1);
    Objective objective(sphere, Budget{50, 0.0, {}}, pool);  // the initial population only
    ga.minimize(objective, 5);
    return std::make_pair(sphere.seen, objective.best_fitness());
  };
  const auto [random, random_best] = initial(GaStart::random);
  const auto [quintic, quintic_best] = initial(GaStart::quintic);
  REQUIRE(random.size() == 50);
  REQUIRE(quintic.size() == 50);
  CHECK(quintic[0] == std::vector<double>{0.0, 0.0, 0.0});
  CHECK(random[0] != quintic[0]);
  for (std::size_t i = 1; i < 50; ++i) CHECK(quintic[i] == random[i]);
  CHECK(quintic_best <= 5.25);
  // The option by name.
  CHECK(GeneticAlgorithm::settings_table().read(
                                             Options::resolve(GeneticAlgorithm::settings_table().specs(),
                                                              RawOptions{{"start", RawOption{"quintic", {}}}}, "o"))
            .start == GaStart::quintic);
}

TEST_CASE("chain in YAML: an empty stage list, a stage without optimizer and a chain in a chain say where") {
  // Each error names its line and column in the config (they had none, or the wrong words).
  const std::string base = sextic_test::paper_yaml();
  const auto at = base.find("optimizer:\n");
  REQUIRE(at != std::string::npos);
  const auto end = base.find("\n\n", at);
  const std::string rest = end == std::string::npos ? std::string() : base.substr(end);
  const auto dir = sextic_test::temp_dir("chain_yaml_errors");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"stages: []", ":42:13: optimizer.options.stages: is an empty list"},
      {"stages: [{share: 0.5}]", ":42:22: optimizer.options.stages.0.optimizer: every stage needs an optimizer"},
      {"stages: [{optimizer: ga}, {optimizer: chain, stages: [{optimizer: ga}]}]",
       ":42:58: optimizer.options.stages.1.stages: a chain cannot hold a chain"}};
  for (const auto& [stages, message] : cases) {
    INFO(stages);
    const auto path = dir / "chain.yaml";
    std::ofstream(path) << base.substr(0, at) << "optimizer:\n  name: chain\n  options:\n    " << stages << "\n" << rest;
    const auto r = sextic_test::run_sextic("plan " + path.string() + " --max-evaluations 10 --out " + (dir / "out").string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("chain.yaml" + message));
  }
  std::filesystem::remove_all(dir);
}
