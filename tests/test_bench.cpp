#include <catch2/catch.hpp>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "cli_helpers.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
using namespace sextic::bench;
namespace fs = std::filesystem;
using sextic_test::run_sextic;

extern char** environ;

namespace {

using sextic_test::kPaper;

// A small suite: the paper scenario, two GA settings, `seeds` seeds; each run takes ~0.1 s.
fs::path write_suite(const fs::path& dir, int seeds, const std::string& name = "small", int generations = 100) {
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nseed: 99\nseeds: " << seeds << "\nscenarios: [" << kPaper << "]\n"
                      << "solvers:\n"
                      << "  - {label: ga, optimizer: ga, options: {generations: " << generations
                      << ", stall_generations: 0}}\n"
                      << "  - {label: ga-rank, optimizer: ga, options: {generations: " << generations
                      << ", stall_generations: 0, selection: stochastic_uniform}}\n"
                      << "budgets:\n  - {max_evaluations: 5000}\ncheckpoints: [100, 1000]\n";
  return path;
}

std::map<std::string, RunRecord> by_id(const std::vector<RunRecord>& runs) {
  std::map<std::string, RunRecord> out;
  for (const auto& r : runs) {
    REQUIRE(out.count(r.run_id) == 0);  // no duplicates
    out[r.run_id] = r;
  }
  return out;
}

void check_same_results(const std::map<std::string, RunRecord>& a, const std::map<std::string, RunRecord>& b) {
  REQUIRE(a.size() == b.size());
  for (const auto& [id, r] : a) {
    REQUIRE(b.count(id) == 1);
    CHECK(b.at(id).params == r.params);
    CHECK(b.at(id).fitness == r.fitness);
    CHECK(b.at(id).evaluations == r.evaluations);
    CHECK(b.at(id).seed == r.seed);
  }
}

pid_t spawn_sextic(const std::vector<std::string>& args, const fs::path& output) {
  std::vector<std::string> all{sextic_test::sextic_binary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (output.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, sextic_test::sextic_binary().c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

std::size_t count_lines(const fs::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) ++n;
  return n;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("run seeds are derived from the suite seed and the run's identity, and are stable") {
  // Fixed values: a change here changes every published bench result.
  CHECK(derive_run_seed(2024, "paper/ga/b0/s0") == derive_run_seed(2024, "paper/ga/b0/s0"));
  CHECK(derive_run_seed(2024, "paper/ga/b0/s0") == 10600998050555157616ULL);
  CHECK(derive_run_seed(2024, "paper/ga/b0/s1") != derive_run_seed(2024, "paper/ga/b0/s0"));
  CHECK(derive_run_seed(2025, "paper/ga/b0/s0") != derive_run_seed(2024, "paper/ga/b0/s0"));
  const auto dir = sextic_test::temp_dir("bench_seeds");
  const Suite suite = load_suite(write_suite(dir, 5));
  const auto runs = enumerate_runs(suite);
  REQUIRE(runs.size() == 10);
  std::set<std::string> ids;
  std::set<std::uint64_t> seeds;
  for (const auto& r : runs) {
    ids.insert(r.id);
    seeds.insert(r.seed);
    CHECK(r.seed == derive_run_seed(99, r.id));  // the seed depends on nothing but the suite seed and the id
  }
  CHECK(ids.size() == 10);
  CHECK(seeds.size() == 10);
  CHECK(runs[3].id == "paper/ga/b0/s3");
  // A run repeated alone gives the same record as inside the bench.
  const TrajectoryProblem problem(suite.scenarios[0]);
  const RunRecord alone = run_one(suite, runs[3], problem);
  const RunRecord again = run_one(suite, runs[3], problem);
  CHECK(alone.params == again.params);
  fs::remove_all(dir);
}

TEST_CASE("a bench killed mid-run resumes to exactly the full set of runs, once each") {
  const auto dir = sextic_test::temp_dir("bench_resume");
  const fs::path suite = write_suite(dir, 6);
  // The reference: the same suite without interruption.
  REQUIRE(run_sextic("bench " + suite.string() + " --threads 2 --quiet --out " + (dir / "full").string()).exit_code ==
          0);
  const auto full = by_id(read_log(dir / "full" / "runs.jsonl"));
  REQUIRE(full.size() == 12);

  const fs::path out = dir / "killed";
  const pid_t pid = spawn_sextic({"bench", suite.string(), "--threads", "1", "--out", out.string()}, dir / "first.txt");
  for (int i = 0; i < 3000 && count_lines(out / "runs.jsonl") < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  wait_for(pid);
  const std::size_t before = count_lines(out / "runs.jsonl");
  CHECK(before >= 3);
  CHECK(before < 12);
  // Without --resume the folder is protected.
  const auto refused = run_sextic("bench " + suite.string() + " --out " + out.string());
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Contains("already holds runs; pass --resume"));
  const auto resumed = run_sextic("bench " + suite.string() + " --threads 2 --resume --out " + out.string());
  REQUIRE(resumed.exit_code == 0);
  CHECK_THAT(resumed.out, Catch::Contains(std::to_string(12 - before) + " runs done now, " + std::to_string(before) +
                                          " already done, of 12"));
  CHECK_THAT(resumed.err, Catch::Contains("bench: 12/12 runs done"));  // plain progress lines off a terminal
  check_same_results(full, by_id(read_log(out / "runs.jsonl")));
  // A second resume has nothing to do.
  CHECK_THAT(run_sextic("bench " + suite.string() + " --resume --out " + out.string()).out,
             Catch::Contains("0 runs done now, 12 already done"));
  fs::remove_all(dir);
}

TEST_CASE("SIGINT stops a bench cleanly and says how to resume") {
  const auto dir = sextic_test::temp_dir("bench_sigint");
  const fs::path suite = write_suite(dir, 6);
  const fs::path out = dir / "out";
  const pid_t pid = spawn_sextic({"bench", suite.string(), "--threads", "1", "--out", out.string()}, dir / "out.txt");
  for (int i = 0; i < 3000 && count_lines(out / "runs.jsonl") < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGINT);
  CHECK(wait_for(pid) == 130);
  const std::string text = sextic_test::read_file(dir / "out.txt");
  CHECK_THAT(text,
             Catch::Contains("interrupted: the finished runs are saved; continue with") && Catch::Contains("--resume"));
  const auto runs = read_log(out / "runs.jsonl");  // whole lines only
  CHECK(runs.size() >= 2);
  CHECK(runs.size() < 12);
  CHECK(fs::exists(out / "summary.md"));
  for (const auto& entry : fs::directory_iterator(out)) CHECK(entry.path().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("shards merged equal the unsharded bench, and merge rejects duplicates and other suites") {
  const auto dir = sextic_test::temp_dir("bench_shards");
  const fs::path suite = write_suite(dir, 4, "small", 20);
  REQUIRE(run_sextic("bench " + suite.string() + " --quiet --out " + (dir / "full").string()).exit_code == 0);
  REQUIRE(run_sextic("bench " + suite.string() + " --quiet --shard 1/3 --out " + (dir / "s1").string()).exit_code == 0);
  REQUIRE(run_sextic("bench " + suite.string() + " --quiet --shard 2/3 --out " + (dir / "s2").string()).exit_code == 0);
  REQUIRE(run_sextic("bench " + suite.string() + " --quiet --shard 3/3 --out " + (dir / "s3").string()).exit_code == 0);
  CHECK(count_lines(dir / "s1" / "runs.jsonl") + count_lines(dir / "s2" / "runs.jsonl") +
            count_lines(dir / "s3" / "runs.jsonl") ==
        8);
  const auto merged = run_sextic("bench merge " + (dir / "s1").string() + " " + (dir / "s2").string() + " " +
                                 (dir / "s3").string() + " --out " + (dir / "merged").string());
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.out, Catch::Contains("merged 8 runs of 8"));
  check_same_results(by_id(read_log(dir / "full" / "runs.jsonl")), by_id(read_log(dir / "merged" / "runs.jsonl")));
  // The statistics agree too (all but wall time, which no two runs share).
  const Suite loaded = load_suite(suite);
  const Report a = summarize(loaded, read_log(dir / "full" / "runs.jsonl"));
  const Report b = summarize(loaded, read_log(dir / "merged" / "runs.jsonl"));
  REQUIRE(a.groups.size() == b.groups.size());
  for (std::size_t i = 0; i < a.groups.size(); ++i) {
    CHECK(a.groups[i].median == b.groups[i].median);
    CHECK(a.groups[i].q1 == b.groups[i].q1);
    CHECK(a.groups[i].feasible == b.groups[i].feasible);
    CHECK(a.groups[i].fixed_target[1].ert_evaluations == b.groups[i].fixed_target[1].ert_evaluations);
  }

  const auto duplicated = run_sextic("bench merge " + (dir / "s1").string() + " " + (dir / "s1").string() + " --out " +
                                     (dir / "dup").string());
  CHECK(duplicated.exit_code == 2);
  CHECK_THAT(duplicated.err, Catch::Contains("duplicated"));
  const fs::path other = write_suite(dir, 4, "other", 20);
  REQUIRE(run_sextic("bench " + other.string() + " --quiet --shard 1/3 --out " + (dir / "o1").string()).exit_code == 0);
  const auto foreign = run_sextic("bench merge " + (dir / "s1").string() + " " + (dir / "o1").string() + " --out " +
                                  (dir / "bad").string());
  CHECK(foreign.exit_code == 2);
  CHECK_THAT(foreign.err, Catch::Contains("is a different suite"));
  const auto bad_shard = run_sextic("bench " + suite.string() + " --shard 4/3 --out " + (dir / "x").string());
  CHECK(bad_shard.exit_code == 2);
  CHECK_THAT(bad_shard.err, Catch::Contains("--shard: expected K/N with 1 <= K <= N"));
  fs::remove_all(dir);
}

TEST_CASE("statistics on a hand-made log match hand-computed values") {
  auto run = [](std::string solver, double fitness, std::int64_t evaluations, std::vector<HistoryPoint> history) {
    RunRecord r;
    r.scenario = "s";
    r.solver = std::move(solver);
    r.feasible = fitness < 0;
    r.fitness = fitness;
    r.evaluations = evaluations;
    r.wall_seconds = static_cast<double>(evaluations) / 1000.0;
    r.history = std::move(history);
    return r;
  };
  // Histories: (evaluations, seconds, best so far).
  const std::vector<RunRecord> runs{
      run("a", -0.10, 100, {{1, 0.001, 0.0}, {20, 0.020, -0.09}, {50, 0.050, -0.10}}),
      run("a", -0.08, 100, {{1, 0.001, 0.0}, {80, 0.080, -0.08}}),
      run("a", 0.0, 100, {{1, 0.001, 0.0}}),  // never feasible
      run("a", -0.09, 100, {{1, 0.001, 0.0}, {30, 0.030, -0.09}}),
  };
  // Final F sorted: -0.10, -0.09, -0.08, 0. Median (-0.09 - 0.08) / 2; quartiles by linear
  // interpolation at positions 0.75 and 2.25.
  CHECK(quantile({-0.10, -0.08, 0.0, -0.09}, 0.5) == Approx(-0.085));
  CHECK(quantile({-0.10, -0.08, 0.0, -0.09}, 0.25) == Approx(-0.0925));
  CHECK(quantile({-0.10, -0.08, 0.0, -0.09}, 0.75) == Approx(-0.06));
  CHECK(best_at(runs[0], 30) == -0.09);
  CHECK(best_at(runs[1], 30) == 0.0);
  CHECK(best_at(runs[0], 1000) == -0.10);
  // Target -0.085: reached at 20 and 30 evaluations; the two failures cost their 100 each:
  // ERT = (20 + 100 + 100 + 30) / 2 = 125. Target -0.095: (50 + 100 + 100 + 100) / 1 = 350.
  const TargetResult t1 = expected_running_time(runs, -0.085);
  CHECK(t1.successes == 2);
  CHECK(t1.ert_evaluations == Approx(125.0));
  CHECK(t1.ert_seconds == Approx((0.020 + 0.1 + 0.1 + 0.030) / 2));
  const TargetResult t2 = expected_running_time(runs, -0.095);
  CHECK(t2.successes == 1);
  CHECK(t2.ert_evaluations == Approx(350.0));
  CHECK(std::isinf(expected_running_time(runs, -0.2).ert_evaluations));

  // Through summarize(): best known -0.1 and a gap of 5 % give the target -0.095.
  Suite suite;
  suite.name = "hand";
  Scenario s = paper_scenario();
  s.name = "s";
  s.best_known = -0.1;
  suite.scenarios.push_back(s);
  suite.solvers = {{"a", "ga", {}}, {"b", "ga", {}}};
  suite.budgets = {Budget{100, 0.0, {}}};
  suite.checkpoints = {30};
  suite.targets = {0.05};
  std::vector<RunRecord> all = runs;
  all.push_back(run("b", -0.1, 100, {{1, 0.001, -0.1}}));
  const Report report = summarize(suite, all);
  REQUIRE(report.groups.size() == 2);
  const GroupStats& a = report.groups[0];
  CHECK(a.runs == 4);
  CHECK(a.feasible == 3);
  CHECK(a.median == Approx(-0.085));
  CHECK(a.q1 == Approx(-0.0925));
  CHECK(a.q3 == Approx(-0.06));
  CHECK(a.best == -0.10);
  CHECK(a.worst == 0.0);
  REQUIRE(a.fixed_budget.size() == 1);
  CHECK(a.fixed_budget[0].second == Approx(-0.045));  // median of -0.09, 0, 0, -0.09
  REQUIRE(a.fixed_target.size() == 1);
  CHECK(a.fixed_target[0].target == Approx(-0.095));
  CHECK(a.fixed_target[0].ert_evaluations == Approx(350.0));
  CHECK(report.groups[1].fixed_target[0].ert_evaluations == Approx(1.0));
  REQUIRE(report.mean_rank.size() == 2);
  CHECK(report.mean_rank[0].second == 2.0);  // b's median -0.1 beats a's -0.085
  CHECK(report.mean_rank[1].second == 1.0);

  // The reports: CSV, Markdown and OMPL's log format.
  const auto dir = sextic_test::temp_dir("bench_report");
  write_report(suite, all, report, dir);
  const std::string csv = sextic_test::read_file(dir / "summary.csv");
  CHECK_THAT(csv, Catch::StartsWith("scenario,solver,budget,runs,feasible,certified,errors,success_rate"));
  CHECK_THAT(csv, Catch::Contains("\ns,a,100 evals,4,3,0,0,0.75,0,-0.1,-0.0925,-0.085,-0.06,0,100,0.1,-0.045,350,"));
  const std::string log = sextic_test::read_file(dir / "ompl" / "s.log");
  CHECK_THAT(log, Catch::StartsWith("Sextic version 0.1.0\nExperiment s\nRunning on "));
  CHECK_THAT(log, Catch::Contains("\n2 planners\na\n2 common properties\n") && Catch::Contains("\n4 runs\n") &&
                      Catch::Contains("3 progress properties for each run\ntime REAL\n"));
  CHECK_THAT(sextic_test::read_file(dir / "summary.md"), Catch::Contains("| a | 100 evals | 3/4 |"));
  fs::remove_all(dir);
}

TEST_CASE("suite errors name the file, line and field") {
  const auto dir = sextic_test::temp_dir("bench_errors");
  auto failure = [&](const std::string& text) {
    std::ofstream(dir / "s.yaml") << text;
    try {
      (void)load_suite(dir / "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "name: x\nscenarios: [" + kPaper + "]\n";
  CHECK_THAT(failure(head + "solvers:\n  - {optimizer: gaa}\n"),
             Catch::Contains("s.yaml:4:17: solvers[0].optimizer: unknown optimizer 'gaa' (did you mean 'ga'?)"));
  CHECK_THAT(failure(head + "solvers:\n  - {optimizer: ga, options: {populaton: 3}}\n"),
             Catch::Contains("solvers[0].options.populaton: unknown option (did you mean 'population'?)"));
  CHECK_THAT(failure(head + "solvers:\n  - {optimizer: ga}\n  - {optimizer: ga}\n"),
             Catch::Contains("label 'ga' is used twice"));
  CHECK_THAT(failure("scenarios: [nope.yaml]\nsolvers: [{optimizer: ga}]\n"),
             Catch::Contains("scenarios[0]: no such scenario file"));
  CHECK_THAT(failure(head + "solvers: [{optimizer: ga}]\nseeds: 0\n"), Catch::Contains("seeds: at least 1 run"));
  CHECK_THAT(failure(head + "solvers: [{optimizer: ga}]\nbudgets: [{max_evaluations: 0}]\n"),
             Catch::Contains("budgets[0].max_evaluations: must be at least 1"));
  fs::remove_all(dir);
}

TEST_CASE("a suite that lists itself as a scenario is an error that says it is a suite") {
  const auto dir = sextic_test::temp_dir("suite_self");
  const auto suite = dir / "self.yaml";
  std::ofstream(suite) << "name: self\nseeds: 1\nscenarios:\n  - self.yaml\nsolvers:\n  - {label: ga, optimizer: ga}\n";
  const auto r = run_sextic("bench " + suite.string() + " --quiet --out " + (dir / "out").string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("self.yaml:1:1") && Catch::Contains("this is a bench suite"));
  CHECK_FALSE(std::filesystem::exists(dir / "out" / "runs.jsonl"));
}

TEST_CASE("a results folder is written by one bench at a time, and no reader counts a run twice") {
  const auto dir = sextic_test::temp_dir("bench_lock");
  const fs::path suite = write_suite(dir, 2, "small", 5);
  const fs::path out = dir / "out";
  // A lock held by a live process (this test's) on this host: the second bench is refused.
  fs::create_directories(out);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::ofstream(out / "bench.lock") << host << " " << getpid() << "\n";
  const auto refused = run_sextic("bench " + suite.string() + " --quiet --out " + out.string());
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Contains("bench.lock") && Catch::Contains("being written by another bench") &&
                              Catch::Contains("pid " + std::to_string(getpid())));
  CHECK_FALSE(fs::exists(out / "runs.jsonl"));
  // Its holder gone (a pid no process has), the lock is stale: taken over, and removed at the end.
  std::ofstream(out / "bench.lock") << host << " " << 0x3fffffff << "\n";
  REQUIRE(run_sextic("bench " + suite.string() + " --quiet --out " + out.string()).exit_code == 0);
  CHECK_FALSE(fs::exists(out / "bench.lock"));
  REQUIRE(read_log(out / "runs.jsonl").size() == 4);
  // A line copied (as two benches on one folder wrote them): summarize and resume refuse, naming both lines.
  {
    std::ifstream in(out / "runs.jsonl");
    std::string first;
    std::getline(in, first);
    std::ofstream(out / "runs.jsonl", std::ios::app) << first << "\n";
  }
  const std::vector<std::string> readers{"bench summarize " + out.string(),
                                         "bench " + suite.string() + " --resume --quiet --out " + out.string()};
  for (const std::string& command : readers) {
    const auto r = run_sextic(command);
    INFO(command);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("runs.jsonl:5") && Catch::Contains("is already on line 1"));
  }
  CHECK_THROWS_WITH(read_log(out / "runs.jsonl"), Catch::Contains("is already on line 1"));
  fs::remove_all(dir);
}
