// Bench runs of serialized back ends (Ipopt) in child worker processes: the same records as in the
// bench's own process, and a child that crashes or talks nonsense is a failed run, not a dead bench.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "cli_helpers.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/bench/worker.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
using namespace sextic::bench;
namespace fs = std::filesystem;

namespace {

using sextic_test::kPaper;
const std::string kGenerated = std::string(SEXTIC_SOURCE_DIR) + "/configs/generated/gen05.yaml";

fs::path write_suite(const fs::path& dir, const std::string& solvers) {
  const fs::path path = dir / "workers.yaml";
  std::ofstream(path) << "name: workers\nseed: 3\nseeds: 3\nscenarios: [" << kPaper << ", " << kGenerated << "]\n"
                      << "solvers:\n"
                      << solvers << "budgets:\n  - {max_evaluations: 300}\n";
  return path;
}

[[maybe_unused]] std::map<std::string, RunRecord> by_id(const fs::path& log) {
  std::map<std::string, RunRecord> out;
  for (auto& r : read_log(log)) out[r.run_id] = r;
  return out;
}

}  // namespace

TEST_CASE("a worker that crashes, answers nonsense or cannot start gives a failed run with the reason") {
  const auto dir = sextic_test::temp_dir("bench_worker_faults");
  const Suite suite = load_suite(write_suite(dir, "  - {label: ga, optimizer: ga, options: {generations: 5}}\n"));
  const std::vector<RunSpec> runs = enumerate_runs(suite);
  REQUIRE(runs.size() == 6);

  WorkerProcess crashing({"/bin/sh", "-c", "read line; kill -SEGV $$"});
  for (int twice = 0; twice < 2; ++twice) {  // started again after each death
    const RunRecord r = crashing.run(suite, runs[2]);
    CHECK(r.run_id == runs[2].id);
    CHECK(r.seed == runs[2].seed);
    CHECK(r.stop_reason == "error");
    CHECK_FALSE(r.feasible);
    CHECK_THAT(r.error, Catch::Contains("killed by signal 11") && Catch::Contains("during this run"));
  }
  WorkerProcess quitting({"/bin/sh", "-c", "exit 4"});
  CHECK_THAT(quitting.run(suite, runs[0]).error, Catch::Contains("exited with status 4"));
  WorkerProcess nonsense({"/bin/sh", "-c", "read line; echo '{\"not\": 1}' >&3; exec sleep 30"});
  CHECK_THAT(nonsense.run(suite, runs[1]).error, Catch::Contains("gave no record for this run"));
  WorkerProcess missing({(dir / "no-such-program").string()});
  CHECK_THAT(missing.run(suite, runs[1]).error, Catch::Contains("cannot start the bench worker"));

  // The real worker answers with exactly the record the bench's own process computes.
  WorkerProcess real({sextic_test::sextic_binary(), "bench", "worker", (dir / "workers.yaml").string()});
  for (const std::size_t i : {std::size_t{4}, std::size_t{1}}) {
    const RunRecord child = real.run(suite, runs[i]);
    const RunRecord here = run_one(suite, runs[i], TrajectoryProblem(suite.scenarios[runs[i].scenario]));
    CHECK(child.error.empty());
    CHECK(child.params == here.params);
    CHECK(child.fitness == here.fitness);
    CHECK(child.evaluations == here.evaluations);
    CHECK(child.stop_reason == here.stop_reason);
  }
  fs::remove_all(dir);
}

TEST_CASE("Ipopt's bench runs in worker processes equal those in the bench's process, and a crash fails only its run") {
  if (!sextic_test::has_backend("ipopt")) return;  // not in this build
  const auto dir = sextic_test::temp_dir("bench_workers_ipopt");
  const fs::path path = write_suite(dir,
                                    "  - {label: ga, optimizer: ga, options: {generations: 5}}\n"
                                    "  - {label: ipopt, optimizer: ipopt, options: {start: random}}\n");
  const Suite suite = load_suite(path);
  RunOptions here;
  here.threads = 2;
  run_suite(suite, dir / "here", here);
  RunOptions children = here;
  children.worker_command = {sextic_test::sextic_binary(), "bench", "worker", path.string()};
  const RunSummary summary = run_suite(suite, dir / "children", children);
  CHECK(summary.failed == 0);
  const auto a = by_id(dir / "here" / "runs.jsonl"), b = by_id(dir / "children" / "runs.jsonl");
  REQUIRE(a.size() == 12);
  REQUIRE(b.size() == 12);
  for (const auto& [id, r] : a) {
    REQUIRE(b.count(id) == 1);
    CHECK(b.at(id).params == r.params);
    CHECK(b.at(id).fitness == r.fitness);
    CHECK(b.at(id).evaluations == r.evaluations);
    CHECK(b.at(id).stop_reason == r.stop_reason);
    CHECK(b.at(id).error.empty());
  }

  // Workers that die: every Ipopt run fails with the reason, every other run is unaffected.
  RunOptions crashing = here;
  crashing.worker_command = {"/bin/sh", "-c", "read line; kill -ABRT $$"};
  const RunSummary crashed = run_suite(suite, dir / "crashing", crashing);
  CHECK(crashed.ran == 12);
  CHECK(crashed.failed == 6);
  for (const auto& [id, r] : by_id(dir / "crashing" / "runs.jsonl")) {
    if (r.optimizer == "ipopt") {
      CHECK_THAT(r.error, Catch::Contains("killed by signal 6"));
    } else {
      CHECK(r.error.empty());
      CHECK(r.params == a.at(id).params);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("a chain with an Ipopt stage is scheduled like Ipopt: its runs go to the worker processes") {
  if (!sextic_test::has_backend("ipopt")) return;  // not in this build
  CHECK(runs_serialized("ipopt", {}));
  CHECK_FALSE(runs_serialized("ga", {}));
  CHECK_FALSE(runs_serialized("no-such-optimizer", {}));
  const RawOptions ga_then_ipopt{{"stages.0.optimizer", RawOption{"ga", {}}},
                                 {"stages.1.optimizer", RawOption{"ipopt", {}}}};
  const RawOptions ga_then_ga{{"stages.0.optimizer", RawOption{"ga", {}}}, {"stages.1.optimizer", RawOption{"ga", {}}}};
  CHECK(runs_serialized("chain", ga_then_ipopt));
  CHECK_FALSE(runs_serialized("chain", ga_then_ga));

  // Workers that die at once: each run of the chain with an Ipopt stage was sent to one (and fails
  // with the reason), the chain of two GAs and the GA ran in the bench's own process.
  const auto dir = sextic_test::temp_dir("bench_workers_chain");
  const fs::path path = write_suite(
      dir,
      "  - {label: ga, optimizer: ga, options: {generations: 5}}\n"
      "  - {label: ga-ga, optimizer: chain, options: {stages: [{optimizer: ga, generations: 2}, {optimizer: ga}]}}\n"
      "  - {label: ga-ipopt, optimizer: chain, options: {stages: [{optimizer: ga, share: 0.5}, {optimizer: "
      "ipopt}]}}\n");
  const Suite suite = load_suite(path);
  RunOptions crashing;
  crashing.threads = 2;
  crashing.worker_command = {"/bin/sh", "-c", "read line; kill -ABRT $$"};
  const RunSummary crashed = run_suite(suite, dir / "crashing", crashing);
  CHECK(crashed.ran == 18);
  CHECK(crashed.failed == 6);
  for (const auto& [id, r] : by_id(dir / "crashing" / "runs.jsonl")) {
    INFO(id);
    if (r.solver == "ga-ipopt")
      CHECK_THAT(r.error, Catch::Contains("killed by signal 6"));
    else
      CHECK(r.error.empty());
  }
  fs::remove_all(dir);
}
