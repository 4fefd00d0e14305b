#pragma once
// Method comparisons: a suite names scenarios, solver configurations, seeds and budgets; every
// (scenario, solver, budget, seed index) is one run with its own seed derived from the suite seed
// and the run's identity, so any run can be repeated alone. Runs are appended to a JSON-lines log as
// they finish; statistics follow COCO's fixed-budget and fixed-target views. See docs/bench.md.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sextic/optimizers/run.hpp"
#include "sextic/problem/scenario.hpp"

namespace sextic::bench {

struct SolverConfig {
  std::string label;      // unique within the suite; names the configuration in every table
  std::string optimizer;  // registry name
  RawOptions options;
};

struct Suite {
  std::string name;
  std::string source;
  std::uint64_t seed = 1;
  std::int64_t seeds = 30;  // runs per (scenario, solver, budget)
  std::vector<std::filesystem::path> scenario_files;
  std::vector<Scenario> scenarios;  // loaded; names are unique
  std::vector<SolverConfig> solvers;
  std::vector<Budget> budgets;
  std::vector<std::int64_t> checkpoints{100, 1000, 10000};  // fixed-budget views (evaluations)
  std::vector<double> targets{0.1, 0.01, 0.001};            // fixed-target: relative gaps to the best known
  std::string hash;                                         // identifies the suite's content; every log line carries it
};

// Throws InputError (file, line, field) on any problem, including in the scenarios it names.
// Which solvers a suite may name: `registered` ones, with their options checked (to run it), or
// any name (`recorded`: to summarize or merge a folder's runs, which runs nothing; its solvers may
// have been registered from Python by the process that ran them).
enum class SolverNames { registered, recorded };
Suite load_suite(const std::filesystem::path& path, SolverNames names = SolverNames::registered);

struct RunSpec {
  std::size_t index = 0;  // position in the suite's enumeration
  std::size_t scenario = 0, solver = 0, budget = 0;
  std::int64_t seed_index = 0;
  std::string id;          // "<scenario>/<solver label>/b<budget>/s<seed index>"
  std::uint64_t seed = 0;  // derived from the suite seed and the id
};

std::uint64_t derive_run_seed(std::uint64_t suite_seed, const std::string& run_id);
std::vector<RunSpec> enumerate_runs(const Suite& suite);

// A point of a multi-objective run's front, as its pareto.csv row has it.
struct FrontPoint {
  double f_theta = 0.0, f_c = 0.0, fitness = 0.0;
  bool certified = false;
  bool checked = true;  // false: pareto.csv says not_checked (certify off), so `certified` means nothing
};

// One finished run, as stored in runs.jsonl.
struct RunRecord {
  std::string run_id, suite_hash, scenario, solver, optimizer;
  std::int64_t budget = 0, seed_index = 0;
  std::uint64_t seed = 0;
  bool feasible = false, certified = false;
  double fitness = 0.0, f_theta = 0.0, f_c = 0.0, min_distance = 0.0;
  double joint_path_length = 0.0;  // rad (Evaluation::joint_path_length); NaN in logs written before it
  std::int64_t evaluations = 0;
  std::int64_t clipped_evaluations = 0;  // written to runs.jsonl only when not 0
  double wall_seconds = 0.0;
  std::string stop_reason, error;  // error: the run failed (a solver threw); it counts as infeasible
  std::vector<double> params;
  std::vector<HistoryPoint> history;
  // Multi-objective runs: the front's hypervolume, its reference point ("f_theta,f_c") and the
  // front itself (runs.jsonl "hypervolume", "hypervolume_reference", "front").
  std::optional<double> hypervolume;
  std::string hypervolume_reference;
  std::vector<FrontPoint> front;
};

nlohmann::json to_json(const RunRecord& record);
RunRecord record_from_json(const nlohmann::json& j);  // throws std::runtime_error on a bad record

// Reads a log; a last line cut short by a kill is dropped (and the file truncated to the last full
// line when `repair`). Throws InputError naming the file and line of any other bad line.
std::vector<RunRecord> read_log(const std::filesystem::path& path, bool repair = false);

struct RunOptions {
  std::size_t threads = 0;  // 0: all cores
  bool resume = false;
  std::size_t shard = 1, shards = 1;  // run the runs with index % shards == shard - 1
  std::function<void(std::size_t done, std::size_t total, double elapsed)> progress;
  const std::atomic<bool>* stop = nullptr;  // set by a signal: finish running runs, start no more
  // When set (argv of `sextic bench worker SUITE`), runs of serialized back ends (Ipopt) go to child
  // processes, one per thread, and run in parallel; when empty they run here, one at a time.
  std::vector<std::string> worker_command;
};

struct RunSummary {
  std::size_t planned = 0, skipped = 0, ran = 0, failed = 0;
  bool interrupted = false;
};

// Runs the suite (or its shard) into out_dir: suite.json and runs.jsonl, appended as runs finish.
RunSummary run_suite(const Suite& suite, const std::filesystem::path& out_dir, const RunOptions& options);
RunRecord run_one(const Suite& suite, const RunSpec& spec, const TrajectoryProblem& problem,
                  const std::atomic<bool>* stop = nullptr);

// Merges shard folders into out_dir; rejects logs of different suites and duplicated runs.
std::size_t merge_logs(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out_dir);

// ---- statistics ----

// Linear-interpolation quantile (numpy's default) of unsorted values.
double quantile(std::vector<double> values, double q);

// Expected running time to a target: the evaluations (or seconds) of all runs until they reached it,
// or their whole budget when they did not, divided by the number that reached it (inf if none).
struct TargetResult {
  double target = 0.0;  // the fitness to reach
  std::size_t successes = 0;
  double ert_evaluations = 0.0;
  double ert_seconds = 0.0;
};
TargetResult expected_running_time(const std::vector<RunRecord>& runs, double target);

// Best fitness so far after `evaluations` (the run's final value if it used fewer).
double best_at(const RunRecord& run, std::int64_t evaluations);

struct GroupStats {
  std::string scenario, solver;
  std::size_t budget = 0;
  std::size_t runs = 0, feasible = 0, certified = 0, errors = 0;
  double best = 0, q1 = 0, median = 0, q3 = 0, worst = 0;
  double median_evaluations = 0, median_seconds = 0;
  std::vector<std::pair<std::int64_t, double>> fixed_budget;  // checkpoint -> median best-so-far
  std::vector<TargetResult> fixed_target;                     // one per suite target
  // Multi-objective groups (runs with a front; `fronts` of them): the hypervolume's quantiles
  // (higher is better; a failed run counts as 0), its reference when every run has the same one
  // ("mixed" otherwise), the median front size, and per run the best F on the front and the best F
  // among the front's certified points (0 when none is), as medians.
  std::size_t fronts = 0;
  double hv_best = 0, hv_q1 = 0, hv_median = 0, hv_q3 = 0, hv_worst = 0;
  std::string hv_reference;
  // median_front_best_certified: NaN when no front's points were checked (certify off).
  double median_front_size = 0, median_front_best = 0, median_front_best_certified = 0;
};

struct Report {
  std::vector<GroupStats> groups;
  std::vector<std::pair<std::string, double>> best_known;  // per scenario: value used for targets
  std::vector<std::pair<std::string, double>> mean_rank;   // per solver label, over scenarios and budgets
  std::vector<std::pair<std::string, double>> mean_ert_rank;
};

Report summarize(const Suite& suite, const std::vector<RunRecord>& runs);
// summary.csv, summary.md and ompl/<scenario>.log (OMPL's benchmark log format) in out_dir.
void write_report(const Suite& suite, const std::vector<RunRecord>& runs, const Report& report,
                  const std::filesystem::path& out_dir);

}  // namespace sextic::bench

namespace sextic::bench {

// ---- generated scenarios ----

struct GeneratorSettings {
  std::size_t count = 24;
  std::uint64_t seed = 7;
  // Evaluations for each of the best-known searches (GA, CRS2) and Ipopt starts.
  std::int64_t search_evaluations = 4000;
  std::int64_t ipopt_starts = 4;
  // Threads for the searches' populations; the files are the same for any count.
  std::size_t threads = 1;
};

struct GeneratedScenario {
  std::string name;
  std::string yaml;  // the whole config file, best_known included
  Scenario scenario;
};

// Scenarios for the paper robot with random start and goal poses within its joint limits, one to
// five obstacles (boxes in any orientation, spheres, cylinders) placed on the arm's quintic path,
// link radii 0, 10 and 20 mm, and both the superquadric and the fcl checker. Each is kept only if
// the quintic collides, the start and goal poses are clear, and a search finds a feasible G; the
// best fitness found is recorded with how. Reproducible from the seed.
// A generated problem's best-known value: the best feasible result of a GA (population 100), CRS2
// and multi-start Ipopt, each given `evaluations` evaluations and the same seed; `method` says
// which, with its budget and seed. No params when none was feasible.
struct BestKnownSearch {
  double fitness = 0.0;
  std::vector<double> params;
  std::string method;
};
BestKnownSearch search_best_known(const TrajectoryProblem& problem, std::int64_t evaluations, std::int64_t ipopt_starts,
                                  std::uint64_t seed, std::size_t threads);
// Its record, as the generated files end: the best_known section.
std::string best_known_yaml(const BestKnownSearch& best);

std::vector<GeneratedScenario> generate_scenarios(const GeneratorSettings& settings,
                                                  const std::function<void(const std::string&)>& log = {});

}  // namespace sextic::bench
