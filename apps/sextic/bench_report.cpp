#include "bench_report.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "json_output.hpp"
#include "output_files.hpp"
#include "sextic/support/error.hpp"
#include "view_page.hpp"
#include "web_assets.hpp"

namespace sextic::cli {
namespace {

// A run id ("scenario/solver/b0/s3") as one file name.
std::string replay_name(const std::string& run_id) {
  std::string name;
  for (char c : run_id) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  return name + ".html";
}

// A result.json-like record of a bench run, for view_data().
nlohmann::json result_of_run(const bench::RunRecord& r, const TrajectoryProblem& problem) {
  nlohmann::json j;
  j["optimizer"] = r.solver == r.optimizer ? r.optimizer : r.solver + " (" + r.optimizer + ")";
  j["seed"] = r.seed;
  j["threads"] = 1;
  j["checker"] = std::string(problem.checker().name());
  j["params"] = r.params;
  j["evaluations"] = r.evaluations;
  j["wall_seconds"] = r.wall_seconds;
  j["stop_reason"] = r.stop_reason;
  j["feasible"] = r.feasible;
  j["fitness"] = number_or_null(r.fitness);
  j["f_theta"] = number_or_null(r.f_theta);
  j["f_c"] = number_or_null(r.f_c);
  j["run_id"] = r.run_id;
  add_evaluation_summary(j, problem.evaluate(r.params));
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : r.history)
    history.push_back(
        {{"evaluations", h.evaluations}, {"seconds", h.seconds}, {"best_fitness", number_or_null(h.best_fitness)}});
  j["history"] = history;
  return j;
}

nlohmann::json group_json(const bench::GroupStats& g) {
  nlohmann::json fixed_budget = nlohmann::json::array();
  for (const auto& [evaluations, median] : g.fixed_budget)
    fixed_budget.push_back({evaluations, number_or_null(median)});
  nlohmann::json fixed_target = nlohmann::json::array();
  for (const auto& t : g.fixed_target)
    fixed_target.push_back({{"target", number_or_null(t.target)},
                            {"successes", t.successes},
                            {"ert_evaluations", number_or_null(t.ert_evaluations)},
                            {"ert_seconds", number_or_null(t.ert_seconds)}});
  nlohmann::json j = {{"scenario", g.scenario},
                      {"solver", g.solver},
                      {"budget", g.budget},
                      {"runs", g.runs},
                      {"feasible", g.feasible},
                      {"certified", g.certified},
                      {"errors", g.errors},
                      {"best", number_or_null(g.best)},
                      {"q1", number_or_null(g.q1)},
                      {"median", number_or_null(g.median)},
                      {"q3", number_or_null(g.q3)},
                      {"worst", number_or_null(g.worst)},
                      {"median_evaluations", number_or_null(g.median_evaluations)},
                      {"median_seconds", number_or_null(g.median_seconds)},
                      {"fixed_budget", fixed_budget},
                      {"fixed_target", fixed_target}};
  if (g.fronts > 0)  // multi-objective groups only
    j["pareto"] = {{"fronts", g.fronts},
                   {"hypervolume",
                    {number_or_null(g.hv_best), number_or_null(g.hv_q1), number_or_null(g.hv_median),
                     number_or_null(g.hv_q3), number_or_null(g.hv_worst)}},
                   {"reference", g.hv_reference},
                   {"median_front_size", number_or_null(g.median_front_size)},
                   {"median_front_best", number_or_null(g.median_front_best)},
                   {"median_front_best_certified", number_or_null(g.median_front_best_certified)}};
  return j;
}

}  // namespace

std::size_t write_bench_html(const bench::Suite& suite, const std::vector<bench::RunRecord>& runs,
                             const bench::Report& report, const std::filesystem::path& dir) {
  std::map<std::string, std::size_t> scenario_index;
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i) scenario_index[suite.scenarios[i].name] = i;

  // Each (scenario, solver, budget) group's best run (feasible first) and median run get a replay.
  std::map<std::tuple<std::string, std::string, std::int64_t>, std::vector<const bench::RunRecord*>> groups;
  for (const auto& r : runs)
    if (r.error.empty() && !r.params.empty()) groups[{r.scenario, r.solver, r.budget}].push_back(&r);
  std::map<std::string, std::string> replay_of;  // run id -> file, relative to dir
  OutputSet replays(dir / "replays");
  std::vector<std::unique_ptr<TrajectoryProblem>> problems(suite.scenarios.size());
  for (auto& [key, members] : groups) {
    std::sort(members.begin(), members.end(), [](const bench::RunRecord* a, const bench::RunRecord* b) {
      if (a->feasible != b->feasible) return a->feasible;
      if (a->fitness != b->fitness) return a->fitness < b->fitness;
      return a->seed_index < b->seed_index;
    });
    for (const bench::RunRecord* r : {members.front(), members[(members.size() - 1) / 2]}) {
      if (replay_of.count(r->run_id)) continue;
      const auto it = scenario_index.find(r->scenario);
      if (it == scenario_index.end()) continue;
      auto& problem = problems[it->second];
      if (!problem) problem = std::make_unique<TrajectoryProblem>(suite.scenarios[it->second]);
      try {
        const nlohmann::json data = view_data(*problem, result_of_run(*r, *problem));
        const std::string name = replay_name(r->run_id);
        replays.add(name, view_html(data, "view.js"));
        replay_of[r->run_id] = "replays/" + name;
      } catch (const std::exception&) {
        // A run whose parameters no longer reproduce its fitness gets no replay rather than a wrong one.
      }
    }
  }
  if (!replay_of.empty()) {
    replays.add("view.js", std::string(web_view_script()));
    replays.commit();
  }

  nlohmann::json data;
  data["format"] = "sextic-report 1";
  data["suite"] = suite.name;
  data["source"] = suite.source;
  data["seeds"] = suite.seeds;
  data["checkpoints"] = suite.checkpoints;
  data["targets"] = suite.targets;
  nlohmann::json budgets = nlohmann::json::array();
  for (const auto& b : suite.budgets) budgets.push_back(b.label());
  data["budgets"] = budgets;
  nlohmann::json best_known = nlohmann::json::object();
  for (const auto& [name, value] : report.best_known) best_known[name] = number_or_null(value);
  data["best_known"] = best_known;
  nlohmann::json ranks = nlohmann::json::array();
  for (const auto& [solver, rank] : report.mean_rank) ranks.push_back({solver, number_or_null(rank)});
  data["mean_rank"] = ranks;
  nlohmann::json ert_ranks = nlohmann::json::array();
  for (const auto& [solver, rank] : report.mean_ert_rank) ert_ranks.push_back({solver, number_or_null(rank)});
  data["mean_ert_rank"] = ert_ranks;
  nlohmann::json group_list = nlohmann::json::array();
  for (const auto& g : report.groups) group_list.push_back(group_json(g));
  data["groups"] = group_list;
  nlohmann::json run_list = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json history = nlohmann::json::array();
    for (const auto& h : r.history) history.push_back({h.evaluations, number_or_null(h.best_fitness)});
    const auto replay = replay_of.find(r.run_id);
    run_list.push_back(
        {{"id", r.run_id},
         {"scenario", r.scenario},
         {"solver", r.solver},
         {"budget", r.budget},
         {"seed_index", r.seed_index},
         {"seed", r.seed},
         {"feasible", r.feasible},
         {"certified", r.certified},
         {"fitness", r.error.empty() ? number_or_null(r.fitness) : nlohmann::json(nullptr)},
         {"evaluations", r.evaluations},
         {"wall_seconds", r.wall_seconds},
         {"error", r.error},
         {"history", history},
         {"replay", replay == replay_of.end() ? nlohmann::json(nullptr) : nlohmann::json(replay->second)}});
  }
  data["runs"] = run_list;
  OutputSet files(dir);
  files.add("report.html", report_html(data));
  files.commit();
  return replay_of.size();
}

ReportOutcome write_bench_summary(const bench::Suite& suite, const std::filesystem::path& dir) {
  const auto runs = bench::read_log(dir / "runs.jsonl");
  const auto report = bench::summarize(suite, runs);
  bench::write_report(suite, runs, report, dir);
  write_bench_html(suite, runs, report, dir);
  return run_statistics_report(dir);
}

bench::Suite suite_of_folder(const std::filesystem::path& dir) {
  std::ifstream in(dir / "suite.json");
  if (!in) throw InputError({(dir / "suite.json").string(), 0, 0}, "", "not a bench folder (no suite.json)");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("source"))
    throw InputError({(dir / "suite.json").string(), 0, 0}, "", "not a suite record");
  // Its solvers need not be registered here: nothing runs (a Python solver's folder summarizes too).
  bench::Suite suite = bench::load_suite(j["source"].get<std::string>(), bench::SolverNames::recorded);
  if (suite.hash != j.value("hash", ""))
    throw InputError({j["source"].get<std::string>(), 0, 0}, "",
                     "the suite or its scenarios changed since these runs were made (hash " + suite.hash +
                         ", runs have " + j.value("hash", "") + ")");
  return suite;
}

}  // namespace sextic::cli
