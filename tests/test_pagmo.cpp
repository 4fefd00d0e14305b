// pagmo2 back end: every algorithm solves problems with known minima, stops at the budget's exact
// count, and gives the same result for 1 and 2 threads.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/problems/rosenbrock.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_helpers.hpp"
#include "optimizers/pagmo_support.hpp"
#include "sextic/backends.hpp"
#include "sextic/optimizers/chain.hpp"
#include "sextic/optimizers/run.hpp"
#include "sextic/optimizers/pagmo_optimizer.hpp"
#include "sextic/optimizers/pareto_optimizer.hpp"
#include "sextic/support/random.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "shifted_sphere.hpp"

using namespace sextic;

namespace {

using Bowl = sextic_test::ShiftedSphere;

// The sphere subject to x_0 >= 2 (c = 2 - x_0 <= 0): minimum 1 at (2, -2, 0.5), by hand. The
// fitness adds a death penalty of 100 where the constraint fails, as the paper's fitness marks
// infeasible points.
class ConstrainedSphere final : public Bowl {
 public:
  double fitness(std::span<const double> x) const override { return Bowl::fitness(x) + (x[0] < 2.0 ? 100.0 : 0.0); }
  double cost(std::span<const double> x) const override { return Bowl::fitness(x); }
  std::size_t constraint_count() const noexcept override { return 1; }
  double constraints(std::span<const double> x, std::span<double> c, std::span<double>, double* f) const override {
    c[0] = 2.0 - x[0];
    if (f) *f = fitness(x);
    return cost(x);
  }
};

struct Outcome {
  double best = 0.0;
  std::vector<double> point;
  std::int64_t evaluations = 0;
  StopReason stop;
};

Outcome run(const Problem& problem, const std::string& optimizer, RawOptions options, std::int64_t budget,
            std::size_t threads, std::uint64_t seed = 7) {
  register_backends();
  const OptimizerEntry* entry = OptimizerRegistry::instance().find(optimizer);
  REQUIRE(entry != nullptr);
  const Options resolved =
      Options::resolve_with_extra(entry->options, options, "optimizer.options", entry->passthrough_prefix);
  std::unique_ptr<Optimizer> solver = entry->make(resolved);
  ThreadPool pool(threads);
  Budget b;
  b.max_evaluations = budget;
  Objective objective(problem, b, pool);
  const StopReason own = solver->minimize(objective, seed);
  return {objective.best_fitness(), objective.best_point(), objective.evaluations(),
          objective.budget_stop_reason().value_or(own)};
}

RawOptions with(std::string algorithm, RawOptions more = {}) {
  more["algorithm"] = RawOption{std::move(algorithm), {}};
  return more;
}

}  // namespace

TEST_CASE("pagmo: every algorithm finds the sphere's minimum, at the budget's count, the same on 1 and 2 threads") {
  // Tolerances: what each reaches in 3000 evaluations on this sphere (the start is ~25 away).
  const std::vector<std::pair<std::string, double>> cases{{"de", 1e-3},
                                                          {"sade", 1e-6},
                                                          {"de1220", 1e-6},
                                                          {"pso", 1e-3},
                                                          {"pso_gen", 1e-3},
                                                          {"cmaes", 1e-9},
                                                          {"xnes", 1e-6},
                                                          {"bee_colony", 1e-3},
                                                          {"sea", 1e-2},
                                                          {"sga", 0.5},
                                                          {"simulated_annealing", 0.05},
                                                          {"compass_search", 0.05},
                                                          {"gwo", 1e-4},
                                                          {"mbh", 1e-3}};
  const Bowl sphere;
  for (const auto& [name, tolerance] : cases) {
    INFO(name);
    const Outcome one = run(sphere, "pagmo", with(name), 3000, 1);
    const Outcome two = run(sphere, "pagmo", with(name), 3000, 2);
    CHECK(one.best < tolerance);
    CHECK(one.best >= 0.0);
    CHECK(two.point == one.point);
    CHECK(two.best == one.best);
    CHECK(two.evaluations == one.evaluations);
    CHECK(one.evaluations <= 3000);
    if (name != "compass_search" && name != "mbh" && name != "simulated_annealing") {
      CHECK(one.evaluations == 3000);  // stops at the budget, not before, not after
      CHECK(one.stop.name() == "max_evaluations");
    }
    const Outcome other = run(sphere, "pagmo", with(name), 3000, 1, 8);
    if (name != "compass_search") CHECK(other.point != one.point);  // compass search is deterministic
  }
}

TEST_CASE("pagmo: gaco, ihs and cstrs_self_adaptive see the constrained form and find the constrained minimum") {
  const ConstrainedSphere problem;
  // gaco and ihs: their own constraint handling; de and cmaes inside cstrs_self_adaptive.
  const std::vector<std::tuple<std::string, RawOptions, double>> cases{
      {"gaco", {{"population", RawOption{"63", {}}}}, 0.05},  // its archive (ker 63) fits the population
      {"ihs", {}, 0.2},
      {"de", {{"cstrs", RawOption{"true", {}}}}, 0.05},
      {"sade", {{"cstrs", RawOption{"true", {}}}}, 0.05},
  };
  for (const auto& [name, options, tolerance] : cases) {
    INFO(name);
    const Outcome one = run(problem, "pagmo", with(name, options), 4000, 1);
    const Outcome two = run(problem, "pagmo", with(name, options), 4000, 2);
    REQUIRE(one.point.size() == 3);
    CHECK(one.point[0] >= 2.0);  // feasible
    CHECK(one.best >= 1.0);
    CHECK(one.best < 1.0 + tolerance);
    CHECK(two.point == one.point);
    CHECK(two.evaluations == one.evaluations);
  }
  // The form must suit the algorithm.
  CHECK_THROWS_WITH(run(problem, "pagmo", with("de", {{"form", RawOption{"constrained", {}}}}), 100, 1),
                    Catch::Contains("de takes no constraints"));
  CHECK_THROWS_WITH(
      run(problem, "pagmo", with("gaco", {{"form", RawOption{"fitness", {}}}, {"population", RawOption{"63", {}}}}),
          100, 1),
      Catch::Contains("gaco needs the constrained form"));
  CHECK_THROWS_WITH(run(problem, "pagmo", with("gaco"), 100, 1),
                    Catch::Contains("gaco.ker: 63 exceeds the population (20)"));
  CHECK_THROWS_WITH(run(problem, "pagmo", with("de", {{"pso.omega", RawOption{"0.5", {"x.yaml", 3, 5}}}}), 100, 1),
                    Catch::Contains("is an option of pagmo's pso, and the algorithm is de"));
}

TEST_CASE("pagmo: form unconstrained goes through pagmo's unconstrain with each method") {
  const ConstrainedSphere problem;
  for (const std::string method : {"death", "kuri", "weighted", "ignore_o"}) {
    INFO(method);
    RawOptions o{{"form", RawOption{"unconstrained", {}}},
                 {"unconstrain", RawOption{method, {}}},
                 {"penalty_weight", RawOption{"1000", {}}}};
    const Outcome one = run(problem, "pagmo", with("sade", o), 3000, 1);
    const Outcome two = run(problem, "pagmo", with("sade", o), 3000, 2);
    CHECK(one.point == two.point);
    CHECK(one.evaluations == 3000);
    // Every method drives the point to x_0 >= 2; ignore_o minimizes the violation alone.
    CHECK(one.point[0] >= 2.0 - 1e-6);
    if (method != "ignore_o") CHECK(one.best < 1.05);
  }
  const Outcome c = run(
      problem, "pagmo",
      with("sade", {{"form", RawOption{"unconstrained", {}}}, {"unconstrain", RawOption{"ignore_c", {}}}}), 3000, 1);
  // Constraints ignored: the search heads for the bowl's own minimum at x_0 = 1, infeasible; the
  // Objective still reports the best point by the fitness (which marks infeasible points).
  CHECK(c.evaluations == 3000);
  CHECK(c.best >= 1.0);
}

TEST_CASE("pagmo: short names are the same solver as pagmo -o algorithm=NAME") {
  const Bowl sphere;
  for (const auto& [short_name, algorithm] : std::vector<std::pair<std::string, std::string>>{{"de", "de"},
                                                                                              {"sade", "sade"},
                                                                                              {"pso", "pso"},
                                                                                              {"cmaes", "cmaes"},
                                                                                              {"xnes", "xnes"},
                                                                                              {"abc", "bee_colony"}}) {
    INFO(short_name);
    const Outcome a = run(sphere, short_name, {}, 500, 1);
    const Outcome b = run(sphere, "pagmo", with(algorithm), 500, 1);
    CHECK(a.point == b.point);
  }
  // An algorithm's option, without its prefix in the short form, with it in the long one.
  const Outcome a = run(sphere, "de", {{"F", RawOption{"0.5", {}}}}, 500, 1);
  const Outcome b = run(sphere, "pagmo", with("de", {{"de.F", RawOption{"0.5", {}}}}), 500, 1);
  const Outcome c = run(sphere, "pagmo", with("de"), 500, 1);
  CHECK(a.point == b.point);
  CHECK(a.point != c.point);
}

TEST_CASE("pagmo: a tolerance stop is reported as such") {
  const Bowl sphere;
  const Outcome o = run(sphere, "pagmo", with("de", {{"ftol", RawOption{"1e-6", {}}}}), 100000, 1);
  CHECK(o.stop.cause == StopCause::converged);
  CHECK(o.stop.name() == "ftol");
  CHECK(o.evaluations < 100000);
  CHECK(o.best < 1e-5);
}

// ---------------------------------------------------------------------------------------------
// The chain optimizer (core), with a pagmo global stage and an NLopt polish.

TEST_CASE("chain: stages share the budget exactly, the second starts from the first's best point") {
  if (!sextic_test::has_backend("nlopt")) return;  // not in this build
  const Bowl bowl;
  RawOptions o{{"stages.0.optimizer", RawOption{"cmaes", {}}},
               {"stages.0.share", RawOption{"0.3", {}}},
               {"stages.0.population", RawOption{"10", {}}},
               {"stages.1.optimizer", RawOption{"nlopt", {}}},
               {"stages.1.algorithm", RawOption{"LN_BOBYQA", {}}}};
  const Outcome one = run(bowl, "chain", o, 400, 1);
  const Outcome two = run(bowl, "chain", o, 400, 2);
  CHECK(one.point == two.point);
  CHECK(one.evaluations > 120);
  CHECK(one.evaluations <= 400);  // BOBYQA may converge before the budget
  CHECK(one.best < 1e-10);        // BOBYQA polishes CMA-ES's point to the bowl's minimum
  // cmaes alone on its 120 evaluations is far from that (stage 0's seed is the run's + 0x9e37...).
  const Outcome global = run(bowl, "cmaes", {{"population", RawOption{"10", {}}}}, 120, 1, 7 + 0x9e3779b97f4a7c15ULL);
  CHECK(global.best > 1e-6);

  register_backends();
  const OptimizerEntry* entry = OptimizerRegistry::instance().find("chain");
  const Options resolved = Options::resolve_with_extra(entry->options, o, "optimizer.options", "stages.");
  ChainOptimizer chain(ChainOptimizer::parse(resolved));
  ThreadPool pool(1);
  Budget b;
  b.max_evaluations = 400;
  Objective objective(bowl, b, pool);
  chain.minimize(objective, 7);
  const auto stages = chain.resolved_options();
  CHECK(std::get<double>(stages.at("stages.0.share")) == 0.3);
  CHECK(std::get<double>(stages.at("stages.1.share")) == Approx(0.7));
  CHECK(std::get<std::string>(stages.at("stages.0.stop_reason")) == "max_evaluations");
  // The first stage ended at its share: cmaes's best after 120 evaluations is the history's then.
  const auto& history = objective.history();
  double at_120 = 0.0;
  for (const auto& h : history)
    if (h.evaluations <= 120) at_120 = h.best_fitness;
  CHECK(at_120 == global.best);

  // Bad stages are errors that say what is wrong.
  CHECK_THROWS_WITH(run(bowl, "chain", {{"stages.1.optimizer", RawOption{"cmaes", {}}}}, 100, 1),
                    Catch::Contains("stages are numbered 0, 1, 2, ... without gaps"));
  CHECK_THROWS_WITH(run(bowl, "chain", {{"stages.0.optimizer", RawOption{"cmaez", {}}}}, 100, 1),
                    Catch::Contains("unknown optimizer 'cmaez'"));
  CHECK_THROWS_WITH(run(bowl, "chain",
                        {{"stages.0.optimizer", RawOption{"cmaes", {}}},
                         {"stages.0.share", RawOption{"0.8", {}}},
                         {"stages.1.optimizer", RawOption{"cmaes", {}}},
                         {"stages.1.share", RawOption{"0.5", {}}}},
                        100, 1),
                    Catch::Contains("add up to more than 1"));
  CHECK_THROWS_WITH(
      run(bowl, "chain", {{"stages.0.optimizer", RawOption{"cmaes", {}}}, {"stages.0.omega", RawOption{"1", {}}}}, 100,
          1),
      Catch::Contains("optimizer.options.stages.0.omega: unknown option"));
}

TEST_CASE("chain: written as a list of stages in a config, recorded in result.json") {
  if (!sextic_test::has_backend("nlopt")) return;  // not in this build
  using namespace sextic_test;
  const auto dir = temp_dir("chain");
  std::string config = paper_yaml();
  config = config.substr(0, config.find("optimizer:\n  name: ga"));
  config +=
      "optimizer:\n  name: chain\n  options:\n    stages:\n"
      "      - {optimizer: cmaes, share: 0.7}\n"
      "      - {optimizer: nlopt, algorithm: LD_SLSQP}\n";
  std::ofstream(dir / "chain.yaml") << config;
  const RunResult r = run_sextic("plan " + (dir / "chain.yaml").string() +
                                 " --max-evaluations 600 --threads 1 --json --out " + (dir / "out").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["evaluations"] == 600);
  CHECK(j["options"]["stages.0.optimizer"] == "cmaes");
  CHECK(j["options"]["stages.0.share"] == 0.7);
  CHECK(j["options"]["stages.1.optimizer"] == "nlopt");
  CHECK(j["options"]["stages.1.algorithm"] == "LD_SLSQP");
  CHECK(j["feasible"] == true);
  CHECK(j["fitness"].get<double>() < -0.107);
}

// ---------------------------------------------------------------------------------------------
// Multi-objective runs: pareto.csv and the hypervolume, checked against independent computations.

TEST_CASE("pareto: non-dominated filter and hypervolume against hand values") {
  auto p = [](double t, double c) {
    ParetoPoint x;
    x.f_theta = t;
    x.f_c = c;
    return x;
  };
  // (3, 1) and (1, 3) and (2, 2) are the front; (2.5, 2.5) and (3, 3) are dominated.
  const auto front = non_dominated({p(3, 3), p(1, 3), p(2.5, 2.5), p(3, 1), p(2, 2)});
  REQUIRE(front.size() == 3);
  CHECK(front[0].f_theta == 1);
  CHECK(front[1].f_theta == 2);
  CHECK(front[2].f_theta == 3);
  // Against (4, 4): staircase areas 3*1 + 2*1 + 1*1 = 6, by hand.
  CHECK(front_hypervolume(front, 4, 4) == Approx(6.0));
  // Points outside the reference box add nothing: against (2.5, 4) only (1,3) and (2,2) count:
  // 1.5*1 + 0.5*1 = 2.
  CHECK(front_hypervolume(front, 2.5, 4) == Approx(2.0));
}

TEST_CASE("pareto: nsga2, moead, nspso and maco write a consistent front of the paper scenario") {
  register_backends();
  const TrajectoryProblem problem(paper_scenario());
  const double n1 = problem.scenario().weights.n1, n2 = problem.scenario().weights.n2;
  for (const std::string name : {"nsga2", "moead", "nspso", "maco"}) {
    INFO(name);
    RunSettings s;
    s.optimizer = name;
    s.budget.max_evaluations = 480;
    s.seed = 3;
    s.threads = 1;
    const OptimizerResult one = run_optimizer(problem, s);
    s.threads = 2;
    const OptimizerResult two = run_optimizer(problem, s);
    CHECK(one.params == two.params);
    CHECK(one.files.at("pareto.csv") == two.files.at("pareto.csv"));
    CHECK(one.evaluations == 480);
    std::istringstream csv(one.files.at("pareto.csv"));
    std::string line;
    std::getline(csv, line);
    CHECK(line == "G1,G2,G3,G4,G5,G6,f_theta,f_c,F,certification");
    std::vector<std::pair<double, double>> front;
    double best_f = 0.0;
    while (std::getline(csv, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      REQUIRE(cells.size() == 10);
      std::vector<double> g;
      for (int j = 0; j < 6; ++j) g.push_back(std::stod(cells[static_cast<std::size_t>(j)]));
      const double theta = std::stod(cells[6]), c = std::stod(cells[7]), f = std::stod(cells[8]);
      // Each row is the exact evaluation of its G, and F is the paper's weighted sum of the two.
      const Evaluation e = problem.evaluate(g);
      CHECK(e.feasible);
      CHECK(e.f_theta == Approx(theta).epsilon(1e-12));
      CHECK(e.f_c == Approx(c).epsilon(1e-12));
      CHECK(f == Approx(-1.0 / (n1 * theta + n2 * c)).epsilon(1e-12));
      CHECK(cells[9] == (e.certified_collision_free ? "certified" : "not_certified"));
      front.emplace_back(theta, c);
      best_f = std::min(best_f, f);
    }
    REQUIRE(front.size() >= 2);
    // Sorted by f_theta with f_c falling: no row dominates another.
    for (std::size_t i = 1; i < front.size(); ++i) {
      CHECK(front[i].first > front[i - 1].first);
      CHECK(front[i].second < front[i - 1].second);
    }
    // The run's best point is the front's best F (the weighted-sum optimum lies on the front).
    CHECK(one.evaluation.fitness == Approx(best_f).epsilon(1e-12));
    // The hypervolume by a staircase sweep against the recorded reference.
    const std::string ref = std::get<std::string>(one.options.at("reference"));
    const double rt = std::stod(ref.substr(0, ref.find(','))), rc = std::stod(ref.substr(ref.find(',') + 1));
    double area = 0.0;
    for (std::size_t i = 0; i < front.size(); ++i) {
      if (front[i].first >= rt || front[i].second >= rc) continue;
      const double next = i + 1 < front.size() ? std::min(front[i + 1].first, rt) : rt;
      area += (next - front[i].first) * (rc - front[i].second);
    }
    CHECK(std::get<double>(one.options.at("hypervolume")) == Approx(area).epsilon(1e-9));
  }
}

TEST_CASE("bench: a suite holds a chain (stages as a list) and a multi-objective run with its hypervolume") {
  if (!sextic_test::has_backend("nlopt")) return;  // not in this build
  using namespace sextic_test;
  const auto dir = temp_dir("pagmo_suite");
  std::ofstream(dir / "suite.yaml")
      << "name: tiny\nseed: 1\nseeds: 1\nscenarios:\n  - " << SEXTIC_SOURCE_DIR
      << "/configs/paper.yaml\nsolvers:\n"
         "  - {label: chain, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.7},"
         " {optimizer: nlopt, algorithm: LD_SLSQP}]}}\n"
         "  - {label: nsga2, optimizer: nsga2}\n"
         "budgets:\n  - {max_evaluations: 200}\n";
  const RunResult r =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads 1 --out " + (dir / "out").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream log(dir / "out" / "runs.jsonl");
  std::map<std::string, nlohmann::json> runs;
  for (std::string line; std::getline(log, line);) {
    const auto j = nlohmann::json::parse(line);
    runs[j["solver"].get<std::string>()] = j;
  }
  REQUIRE(runs.size() == 2);
  CHECK(runs["chain"]["evaluations"].get<std::int64_t>() <= 200);
  CHECK(!runs["chain"].contains("hypervolume"));
  CHECK(runs["nsga2"]["evaluations"] == 200);
  CHECK(runs["nsga2"]["hypervolume"].get<double>() > 0.0);
}

// Bench summaries of multi-objective runs: the hypervolume of each written front, recomputed with
// pagmo's hypervolume utility, and the aggregates of summary.csv from those by hand.

TEST_CASE("bench: multi-objective runs are summarized by the front's hypervolume and its best F") {
  using namespace sextic_test;
  const auto dir = temp_dir("pareto_suite");
  std::ofstream(dir / "suite.yaml") << "name: fronts\nseed: 5\nseeds: 3\nscenarios:\n  - " << SEXTIC_SOURCE_DIR
                                    << "/configs/paper.yaml\nsolvers:\n"
                                       "  - {label: ga, optimizer: ga, options: {generations: 2}}\n"
                                       "  - {label: nsga2, optimizer: nsga2}\n"
                                       "  - {label: nspso, optimizer: nspso}\n"
                                       "budgets:\n  - {max_evaluations: 240}\n";
  const RunResult r =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads 2 --out " + (dir / "out").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  // Per solver: each run's hypervolume recomputed from its written front, and its best F.
  std::map<std::string, std::vector<double>> volumes, best_f, best_certified, sizes;
  std::ifstream log(dir / "out" / "runs.jsonl");
  for (std::string line; std::getline(log, line);) {
    const auto j = nlohmann::json::parse(line);
    const std::string solver = j["solver"];
    INFO(j["run_id"].get<std::string>());
    if (solver == "ga") {
      CHECK(!j.contains("hypervolume"));
      CHECK(!j.contains("front"));
      continue;
    }
    const std::string ref = j["hypervolume_reference"];
    const double rt = std::stod(ref.substr(0, ref.find(','))), rc = std::stod(ref.substr(ref.find(',') + 1));
    std::vector<pagmo::vector_double> points;
    double b = 0.0, c = 0.0;
    REQUIRE(j["front"].size() >= 2);
    for (const auto& p : j["front"]) {
      if (p[0].get<double>() < rt && p[1].get<double>() < rc)
        points.push_back({p[0].get<double>(), p[1].get<double>()});
      b = std::min(b, p[2].get<double>());
      if (p[3].get<bool>()) c = std::min(c, p[2].get<double>());
    }
    REQUIRE(!points.empty());
    const double hv = pagmo::hypervolume(points, true).compute({rt, rc});
    CHECK(j["hypervolume"].get<double>() == Approx(hv).epsilon(1e-12));
    CHECK(hv > 0.0);
    CHECK(j["fitness"].get<double>() == Approx(b).epsilon(1e-12));  // the run's F is the best on its front
    volumes[solver].push_back(hv);
    best_f[solver].push_back(b);
    best_certified[solver].push_back(c);
    sizes[solver].push_back(static_cast<double>(j["front"].size()));
  }
  REQUIRE(volumes["nsga2"].size() == 3);
  REQUIRE(volumes["nspso"].size() == 3);

  // summary.csv: of three runs, the median is the middle value, best the largest, worst the smallest.
  std::ifstream summary(dir / "out" / "summary.csv");
  std::string header;
  std::getline(summary, header);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    for (char ch : line) {
      if (ch == ',')
        cells.push_back(std::exchange(cell, {}));
      else
        cell += ch;
    }
    cells.push_back(cell);
    return cells;
  };
  const auto names = split(header);
  auto column = [&](const std::vector<std::string>& row, const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return row.at(static_cast<std::size_t>(it - names.begin()));
  };
  auto middle = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[1];
  };
  std::size_t rows = 0;
  for (std::string line; std::getline(summary, line);) {
    const auto row = split(line);
    const std::string solver = column(row, "solver");
    INFO(solver);
    ++rows;
    if (solver == "ga") {
      CHECK(column(row, "fronts") == "0");
      CHECK(column(row, "hypervolume_median").empty());
      continue;
    }
    auto& v = volumes[solver];
    CHECK(column(row, "fronts") == "3");
    CHECK(std::stod(column(row, "hypervolume_median")) == Approx(middle(v)).epsilon(1e-9));
    CHECK(std::stod(column(row, "hypervolume_best")) == Approx(*std::max_element(v.begin(), v.end())).epsilon(1e-9));
    CHECK(std::stod(column(row, "hypervolume_worst")) == Approx(*std::min_element(v.begin(), v.end())).epsilon(1e-9));
    CHECK(std::stod(column(row, "median_front_best")) == Approx(middle(best_f[solver])).epsilon(1e-9));
    CHECK(std::stod(column(row, "median_front_best_certified")) ==
          Approx(middle(best_certified[solver])).epsilon(1e-9));
    CHECK(std::stod(column(row, "median_front_size")) == middle(sizes[solver]));
    CHECK(std::stod(column(row, "median")) == Approx(middle(best_f[solver])).epsilon(1e-9));
    CHECK(std::stod(column(row, "hypervolume_reference_f_theta")) > 0.0);
    CHECK(std::stod(column(row, "hypervolume_reference_f_c")) > 0.0);
  }
  CHECK(rows == 3);
  // summary.md and report.html carry the same table.
  const std::string md = read_file(dir / "out" / "summary.md");
  CHECK(md.find("| solver | budget | fronts | hypervolume: best |") != std::string::npos);
  CHECK(md.find("| nsga2 | 240 evals | 3/3 |") != std::string::npos);
  const std::string html = read_file(dir / "out" / "report.html");
  CHECK(html.find("\"median_front_best_certified\"") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("bench: a front whose points were not checked reports no certified F (not 0)") {
  using namespace sextic_test;
  const auto dir = temp_dir("pareto_unchecked");
  std::ofstream(dir / "suite.yaml") << "name: unchecked\nseed: 5\nseeds: 1\nscenarios:\n  - " << SEXTIC_SOURCE_DIR
                                    << "/configs/paper.yaml\nsolvers:\n"
                                       "  - {label: nsga2, optimizer: nsga2, options: {certify: false}}\n"
                                       "budgets:\n  - {max_evaluations: 160}\n";
  const RunResult r =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads 1 --out " + (dir / "out").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream log(dir / "out" / "runs.jsonl");
  std::string line;
  REQUIRE(std::getline(log, line));
  const auto run = nlohmann::json::parse(line);
  REQUIRE(!run["front"].empty());
  for (const auto& p : run["front"]) CHECK(p.at(3).is_null());  // not_checked, neither true nor false
  std::ifstream summary(dir / "out" / "summary.csv");
  std::string header, row;
  REQUIRE(std::getline(summary, header));
  REQUIRE(std::getline(summary, row));
  auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
    if (!text.empty() && text.back() == ',') out.emplace_back();
    return out;
  };
  const auto names = cells(header), values = cells(row);
  const auto at = std::find(names.begin(), names.end(), "median_front_best_certified");
  REQUIRE(at != names.end());
  CHECK(values.at(static_cast<std::size_t>(at - names.begin())).empty());
  std::ifstream md(dir / "out" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  CHECK(text.find("| not checked |") != std::string::npos);
}

TEST_CASE("pagmo: an evolve with the population moved in is pagmo's own evolve, generation after generation") {
  // The wrapper hands the population to the algorithm itself (no copy per generation); pagmo's
  // algorithm::evolve copies it. Two identical algorithms, one driven each way, must keep identical
  // populations, including those whose state carries over between calls (sade, cmaes, pso).
  const pagmo::problem problem{pagmo::rosenbrock(4u)};
  const auto both = [&](pagmo::algorithm copying, pagmo::algorithm moving) {
    pagmo::population a(problem, 20u, 3u), b = a;
    for (int generation = 1; generation <= 6; ++generation) {
      INFO(copying.get_name() << ", generation " << generation);
      a = copying.evolve(a);
      b = detail::evolve_moving<pagmo::de, pagmo::sade, pagmo::pso, pagmo::cmaes>(moving, b);
      CHECK(b.get_x() == a.get_x());
      CHECK(b.get_f() == a.get_f());
      CHECK(b.get_problem().get_fevals() == a.get_problem().get_fevals());
    }
    CHECK(a.get_problem().get_fevals() > 20u);  // they did evolve
  };
  both(pagmo::algorithm(pagmo::de(1u, 0.8, 0.9, 2u, 0, 0, 5u)),
       pagmo::algorithm(pagmo::de(1u, 0.8, 0.9, 2u, 0, 0, 5u)));
  both(pagmo::algorithm(pagmo::sade(1u, 2u, 1u, 0, 0, true, 5u)),
       pagmo::algorithm(pagmo::sade(1u, 2u, 1u, 0, 0, true, 5u)));
  both(pagmo::algorithm(pagmo::pso(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, 5u)),
       pagmo::algorithm(pagmo::pso(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, 5u)));
  both(pagmo::algorithm(pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 0, 0, true, true, 5u)),
       pagmo::algorithm(pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 0, 0, true, true, 5u)));
  // Not in the list: pagmo's own evolve, the same again.
  both(pagmo::algorithm(pagmo::xnes(1u, -1, -1, -1, -1, 0, 0, true, true, 5u)),
       pagmo::algorithm(pagmo::xnes(1u, -1, -1, -1, -1, 0, 0, true, true, 5u)));
}

TEST_CASE("pagmo: de's generation records are those of pagmo's own population, generation by generation") {
  // DE with random donors runs as one evolve of many generations and records its generations from
  // the evaluations; the reference drives pagmo's de one generation per evolve on the same problem
  // (G scaled from the unit box as the wrapper does), from the wrapper's initial population and
  // seed, and reads the population. A plateau (f = 1 within distance 1 of the minimum) makes
  // equal fitnesses, where a trial replaces its target.
  class Plateau final : public Bowl {
   public:
    double fitness(std::span<const double> x) const override { return std::max(1.0, Bowl::fitness(x)); }
  };
  const Plateau problem;
  struct Udp {
    const Problem* problem = nullptr;
    pagmo::vector_double fitness(const pagmo::vector_double& u) const {
      std::vector<double> g(u.size());
      for (std::size_t j = 0; j < u.size(); ++j) {
        const double lo = problem->lower()[j], hi = problem->upper()[j];
        g[j] = lo + std::clamp(u[j], 0.0, 1.0) * (hi - lo);
      }
      return {problem->fitness(g)};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {{0, 0, 0}, {1, 1, 1}}; }
  };
  const std::uint64_t seed = 11;
  for (const unsigned variant : {2u, 7u, 1u}) {
    INFO("variant " << variant);
    register_backends();
    const OptimizerEntry* entry = OptimizerRegistry::instance().find("de");
    const auto solver = entry->make(Options::resolve(
        entry->options, {{"variant", RawOption{std::to_string(variant), {}}}, {"population", RawOption{"8", {}}}},
        "optimizer.options"));
    ThreadPool pool(1);
    Budget budget;
    budget.max_evaluations = 8 + 8 * 30 + 5;  // 30 generations and part of one more
    Objective objective(problem, budget, pool);
    solver->minimize(objective, seed);
    CHECK(objective.evaluations() == budget.max_evaluations);

    Random rng(seed);
    std::uint64_t state = rng.next();
    const unsigned algorithm_seed = detail::derive_seed(state);
    const pagmo::problem reference_problem{Udp{&problem}};
    pagmo::population pop(reference_problem, 0u, 1u);
    for (int i = 0; i < 8; ++i) pop.push_back(pagmo::vector_double{rng.uniform(), rng.uniform(), rng.uniform()});
    const pagmo::algorithm de(pagmo::de(1u, 0.8, 0.9, variant, 0, 0, algorithm_seed));
    const auto& records = objective.generations();
    REQUIRE(records.size() == 31);
    std::size_t ties = 0;
    for (std::size_t generation = 0; generation <= 30; ++generation) {
      if (generation > 0) pop = de.evolve(pop);
      double best = std::numeric_limits<double>::infinity(), sum = 0.0;
      for (const auto& f : pop.get_f()) {
        best = std::min(best, f[0]);
        sum += f[0];
        ties += f[0] == 1.0;
      }
      INFO("generation " << generation);
      CHECK(records[generation].generation == static_cast<std::int64_t>(generation));
      CHECK(records[generation].evaluations == static_cast<std::int64_t>(8 + 8 * generation));
      CHECK(records[generation].best_fitness == best);
      CHECK(records[generation].mean_fitness == sum / 8.0);
    }
    CHECK(ties > 8);  // the plateau was reached, so equal fitnesses were judged
  }
}

TEST_CASE("pagmo: start quintic puts x = 0 first in the initial population") {
  // One thread: the initial population is evaluated in order. The sphere at 0: 5.25 by hand.
  for (const char* name : {"sade", "cmaes"}) {
    INFO(name);
    sextic_test::LoggedSphere random_start, quintic_start;
    run(random_start, "pagmo", with(name), 200, 1);
    const Outcome b = run(quintic_start, "pagmo", with(name, {{"start", RawOption{"quintic", {}}}}), 200, 1);
    REQUIRE(quintic_start.seen.size() >= 20);
    CHECK(quintic_start.seen[0] == std::vector<double>{0.0, 0.0, 0.0});
    CHECK(random_start.seen[0] != quintic_start.seen[0]);
    for (std::size_t i = 1; i < 20; ++i) CHECK(quintic_start.seen[i] == random_start.seen[i]);
    CHECK(b.best <= 5.25);
  }
}
