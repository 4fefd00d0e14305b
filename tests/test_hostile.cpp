// Regression tests for issue 13: hostile input must give fair budgets, exit 2 with a clear
// message, no hang, and no nonsense reported as a result.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "cli_helpers.hpp"
#include "sextic/optimizers/run.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
namespace fs = std::filesystem;
using sextic_test::run_sextic;

extern char** environ;

namespace {

using sextic_test::kPaper;

// The stop reasons a solver may give for ending before its budget: its own documented rules
// (docs/optimizers.md). NLopt's "maxeval_reached" is not one: that would be a cap of its own.
bool own_convergence_rule(const std::string& reason) {
  static const std::regex rule(
      "generations|stall_generations|xtol_reached|ftol_reached|roundoff_limited|"
      "stalled: .* \\(converged\\)|non_finite_point: .*|(feasible|infeasible) after [0-9]+ round\\(s\\): .*|"
      // OMPL's (docs/ompl.md): RRTConnect stops at its first path; the planner's own time; the attempts.
      "path found|no path within the planner's time|invalid (start|goal)|path found, but no fit of it is feasible after [0-9]+ attempt\\(s\\)");
  return std::regex_match(reason, rule);
}

struct Spawned {
  pid_t pid = -1;
};

Spawned spawn_sextic(const std::vector<std::string>& arguments, const fs::path& dir) {
  std::vector<std::string> args{sextic_test::sextic_binary()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, (dir / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (dir / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Spawned s;
  if (posix_spawn(&s.pid, sextic_test::sextic_binary().c_str(), &actions, nullptr, argv.data(), environ) != 0)
    s.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return s;
}

// Sends `signal` after `delay` and returns the seconds from the signal to the exit, and the status.
std::pair<double, int> stop_after(const Spawned& s, std::chrono::milliseconds delay, int signal) {
  std::this_thread::sleep_for(delay);
  const auto sent = std::chrono::steady_clock::now();
  kill(s.pid, signal);
  int status = 0;
  waitpid(s.pid, &status, 0);
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count(), status};
}

}  // namespace

TEST_CASE("every registered optimizer spends the budget it is given, or names its own rule that stopped it") {
  const Scenario scenario = paper_scenario();
  const TrajectoryProblem problem(scenario);
  std::vector<std::pair<std::string, RawOptions>> solvers;
  for (const auto& name : OptimizerRegistry::instance().names()) {
    if (name.rfind("test_", 0) == 0) continue;  // test_* are other tests' failing solvers
    // A chain needs its stages: two GA stages sharing the budget.
    if (name == "chain")
      solvers.push_back(
          {name, {{"stages.0.optimizer", RawOption{"ga", {}}}, {"stages.1.optimizer", RawOption{"ga", {}}}}});
    else
      solvers.push_back({name, {}});
  }
  const bool nlopt = sextic_test::has_backend("nlopt");
  if (nlopt) solvers.push_back({"nlopt", {{"algorithm", RawOption{"LN_COBYLA", {}}}}});
  std::size_t expected = 1;  // ga
  if (nlopt) expected += 4;  // nlopt, crs2, isres, and COBYLA
  if (sextic_test::has_backend("ipopt")) expected += 1;
  REQUIRE(solvers.size() >= expected);
  // Under ASan the 12,000-evaluation runs (two thirds of this test's time there) are left to the plain
  // build's run of this test.
  std::vector<std::int64_t> budgets{500, 3000, 12000};
  if (sextic_test::under_asan()) budgets.pop_back();
  for (const auto& [name, options] : solvers) {
    for (const std::int64_t budget : budgets) {
      RunSettings settings;
      settings.optimizer = name;
      settings.options = options;
      settings.threads = 2;
      settings.budget.max_evaluations = budget;
      const OptimizerResult r = run_optimizer(problem, settings);
      INFO(name << " " << (options.empty() ? "" : options.begin()->second.text) << " budget " << budget << ": "
                << r.evaluations << " evaluations, " << r.stop_reason.name());
      CHECK(r.evaluations <= budget);
      CHECK(r.clipped_evaluations == 0);  // every built-in solver keeps to the bounds (docs/outputs.md)
      if (r.evaluations == budget)
        CHECK(r.stop_reason.cause == StopCause::max_evaluations);
      else
        CHECK(own_convergence_rule(r.stop_reason.name()));
      CHECK(r.stop_reason.name() != "maxeval_reached");
    }
  }
  if (!nlopt) return;
  // NLopt used to cap every budget at its own default of 2000.
  RunSettings crs2;
  crs2.optimizer = "crs2";
  crs2.threads = 1;
  crs2.budget.max_evaluations = 5000;
  CHECK(run_optimizer(problem, crs2).evaluations == 5000);
  // Without a budget NLopt still needs its own rule; set explicitly, it caps a budget too.
  crs2.budget.max_evaluations = 0;
  const std::int64_t own = run_optimizer(problem, crs2).evaluations;
  CHECK((own >= 2000 && own <= 2001));  // CRS2 may make one call past NLopt's maxeval
  crs2.budget.max_evaluations = 5000;
  crs2.options["max_evaluations"] = RawOption{"700", {"--option", 0, 0}};
  const OptimizerResult capped = run_optimizer(problem, crs2);
  CHECK(capped.evaluations == 700);
  CHECK(capped.stop_reason.name() == "maxeval_reached");
  CHECK(capped.stop_reason.cause == StopCause::iteration_limit);
}

TEST_CASE("COBYLA proposing a non-finite point ends the run with the best so far, the reason and its files") {
  if (!sextic_test::has_backend("nlopt")) return;
  const auto dir = sextic_test::temp_dir("cobyla_nan");
  const auto r = run_sextic("plan " + kPaper +
                            " --optimizer nlopt -o algorithm=LN_COBYLA -o max_evaluations=2500 --threads 1 --out " +
                            (dir / "out").string());
  CHECK(r.err.empty());
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains(
                        "stopped by non_finite_point: the solver proposed G of joint 1 = nan after 489 evaluations"));
  const auto j = nlohmann::json::parse(sextic_test::read_file(dir / "out" / "result.json"));
  CHECK(j["evaluations"] == 489);
  CHECK(j["feasible"] == true);
  CHECK_THAT(j["stop_reason"].get<std::string>(), Catch::StartsWith("non_finite_point: "));
  for (const char* file : {"trajectory.csv", "arm.csv", "convergence.csv", "generations.csv"})
    CHECK(fs::exists(dir / "out" / file));
  // With a budget it stops when it stops moving, and says so rather than "maxeval_reached".
  const auto stalled = run_sextic(
      "plan " + kPaper + " --optimizer nlopt -o algorithm=LN_COBYLA --max-evaluations 1000 --threads 1 --json --out " +
      (dir / "out2").string());
  REQUIRE(stalled.exit_code == 0);
  CHECK(nlohmann::json::parse(stalled.out)["stop_reason"] ==
        "stalled: LN_COBYLA asked 511 times for the point it had just evaluated (converged)");
  fs::remove_all(dir);
}

TEST_CASE("plan's numeric flags are checked like the config's fields") {
  const auto dir = sextic_test::temp_dir("plan_flags");
  const std::string out = " --out " + (dir / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--max-evaluations -1", "sextic: --max-evaluations: must be in [0, 9000000000000000], got -1"},
      {"--max-evaluations 2.5", "sextic: --max-evaluations: expected a whole number, got 2.5"},
      {"--max-seconds -1", "sextic: --max-seconds: must not be negative, got -1"},
      {"--max-seconds nan",
       "sextic: --max-seconds: expected a number or expression: unknown name 'nan' (known: pi, e, deg(x)) in 'nan'"},
      {"--max-seconds inf",
       "sextic: --max-seconds: expected a number or expression: unknown name 'inf' (known: pi, e, deg(x)) in 'inf'"},
      {"--seed -1", "sextic: --seed: expected a whole number from 0 to 18446744073709551615, got '-1'"},
      {"--seed 18446744073709551616",
       "sextic: --seed: at most 18446744073709551615 (2^64-1), got 18446744073709551616"},
      {"--threads -1", "sextic: --threads: must be in [0, 256], got -1"},
      {"--threads 100000000", "sextic: --threads: must be in [0, 256], got 100000000"},
      {"-o population=20 -o population=30", "sextic: --option: option 'population' is given twice"},
  };
  for (const auto& [flags, message] : cases) {
    INFO(flags);
    const auto r = run_sextic("plan " + kPaper + " " + flags + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err == message + "\n");
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  // The largest seed is valid and kept exactly.
  const auto top =
      run_sextic("plan " + kPaper + " --seed 18446744073709551615 -o generations=1 --threads 1 --json" + out);
  REQUIRE(top.exit_code == 0);
  CHECK(nlohmann::json::parse(top.out)["seed"].get<std::uint64_t>() == 18446744073709551615ULL);
  std::ofstream(dir / "suite.yaml") << "name: threads\nscenarios: [" << kPaper << "]\nsolvers:\n  - {optimizer: ga}\n";
  const auto bench =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads -1 --out " + (dir / "bench").string());
  CHECK(bench.exit_code == 2);
  CHECK(bench.err == "sextic: --threads: must be in [0, 256], got -1\n");
  fs::remove_all(dir);
}

TEST_CASE("a thread pool refuses absurd sizes and a failed thread start unwinds without hanging") {
  CHECK_THROWS_WITH(ThreadPool(ThreadPool::kMaxThreads + 1), "at most 256 threads, got 257");
  CHECK(ThreadPool(ThreadPool::kMaxThreads).size() == 256);
  // Under a small address-space limit thread stacks cannot be mapped: the constructor must stop
  // the started workers and throw (it used to hang destroying a condition variable they waited on).
  // AddressSanitizer reserves terabytes of address space at start, so under it the limit only
  // stops the sanitizer: that part is for the plain build.
  if (sextic_test::under_asan()) return;
  const auto dir = sextic_test::temp_dir("thread_limit");
  const auto started = std::chrono::steady_clock::now();
  const int status = std::system(("ulimit -v 400000; " + sextic_test::sextic_binary() + " plan " + kPaper +
                                  " --threads 256 --out " + (dir / "out").string() + " 2>" + (dir / "err").string())
                                     .c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  CHECK(seconds < 20);
  REQUIRE(WIFEXITED(status));
  if (WEXITSTATUS(status) != 0) {  // the limit bit (it depends on the machine's stack size)
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(sextic_test::read_file(dir / "err"),
               Catch::StartsWith("sextic: cannot start thread") && Catch::Contains("use fewer threads"));
    CHECK_FALSE(fs::exists(dir / "out" / "result.json"));
  }
  fs::remove_all(dir);
}

TEST_CASE("SIGTERM and SIGINT end plan within a second at any stage") {
  const auto dir = sextic_test::temp_dir("signal_stages");
  // Long runs: a GA without end, and one where a single batch takes seconds (many samples and
  // obstacles), so the signal arrives while no stop flag is looked at.
  std::string slow = sextic_test::edited_paper("  samples: 101", "  samples: 10000");
  const std::string box = "  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}\n";
  std::string boxes;
  for (int i = 0; i < 300; ++i) boxes += box;
  slow.replace(slow.find(box), box.size(), boxes);
  std::ofstream(dir / "slow.yaml") << slow;
  int case_number = 0;
  for (const int signal : {SIGTERM, SIGINT}) {
    for (const int delay_ms : {0, 30, 300, 900}) {
      for (const std::string& config : {kPaper, (dir / "slow.yaml").string()}) {
        const fs::path out = dir / ("out" + std::to_string(case_number++));
        const Spawned s = spawn_sextic({"plan", config, "-o", "generations=10000000", "-o", "stall_generations=0",
                                        "--threads", "2", "--out", out.string()},
                                       dir);
        REQUIRE(s.pid > 0);
        const auto [seconds, status] = stop_after(s, std::chrono::milliseconds(delay_ms), signal);
        INFO("signal " << signal << " after " << delay_ms << " ms, " << config);
        CHECK(seconds < 1.0);
        // Either the default action (killed by the signal, before the handler was set up) or exit 128 + signal.
        if (WIFEXITED(status))
          CHECK(WEXITSTATUS(status) == 128 + signal);
        else
          CHECK((WIFSIGNALED(status) && WTERMSIG(status) == signal));
        // Whatever was written is whole: no temporary files left, and a result.json parses.
        if (fs::exists(out / "result.json"))
          CHECK_NOTHROW(nlohmann::json::parse(sextic_test::read_file(out / "result.json")));
      }
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("plan refuses to replace an earlier result unless --force, as bench does") {
  const auto dir = sextic_test::temp_dir("plan_force");
  const std::string args = "plan " + kPaper + " -o generations=1 --threads 1 --out " + (dir / "out").string();
  REQUIRE(run_sextic(args).exit_code == 0);
  const auto again = run_sextic(args);
  CHECK(again.exit_code == 2);
  CHECK(again.err ==
        "sextic: " + (dir / "out").string() +
            ": --out: already holds a result (result.json); pass --force to replace it, or choose another --out\n");
  CHECK(run_sextic(args + " --force").exit_code == 0);
  fs::remove_all(dir);
}

TEST_CASE("inputs that are not regular files, too large, not UTF-8 or two documents are refused before parsing") {
  const auto dir = sextic_test::temp_dir("input_files");
  const std::string out = " --out " + (dir / "out").string();
  const auto dev_zero = run_sextic("plan /dev/zero" + out);
  CHECK(dev_zero.exit_code == 2);
  CHECK(dev_zero.err == "sextic: /dev/zero: is not a regular file (a device, pipe or socket?), not a config file\n");
  {
    std::ofstream big(dir / "big.yaml");
    big << sextic_test::paper_yaml() << "# " << std::string((16u << 20), 'x') << "\n";
  }
  const auto big = run_sextic("plan " + (dir / "big.yaml").string() + out);
  CHECK(big.exit_code == 2);
  CHECK_THAT(big.err, Catch::Contains("big.yaml: is 1677") && Catch::Contains("bytes; a config file is at most 16 MB"));
  // A byte that is not UTF-8 in a comment: found when the file is read, with its place.
  std::string text = sextic_test::edited_paper("name: paper", "name: paper  # caf\xE9");
  std::ofstream(dir / "latin1.yaml") << text;
  const auto latin1 = run_sextic("plan " + (dir / "latin1.yaml").string() + out);
  CHECK(latin1.exit_code == 2);
  CHECK(latin1.err == "sextic: " + (dir / "latin1.yaml").string() + ":" +
                          std::to_string(sextic_test::line_of(text, "name: paper")) +
                          ":19: invalid UTF-8 byte 0xE9 (a config file is UTF-8 text)\n");
  CHECK_FALSE(fs::exists(dir / "out"));
  // Valid UTF-8 is fine, in a name too.
  std::ofstream(dir / "utf8.yaml") << sextic_test::edited_paper("name: paper", "name: caf\xC3\xA9");
  CHECK(run_sextic("plan " + (dir / "utf8.yaml").string() + " -o generations=1 --threads 1" + out).exit_code == 0);
  // A second document.
  text = sextic_test::paper_yaml() + "---\nname: other\n";
  std::ofstream(dir / "two.yaml") << text;
  const auto two = run_sextic("plan " + (dir / "two.yaml").string() + out);
  CHECK(two.exit_code == 2);
  CHECK_THAT(two.err, Catch::Contains("two.yaml:" + std::to_string(sextic_test::line_of(text, "---\nname: other")) +
                                      ":1: a second YAML document (after '---')"));
  // A stray ',' where a document should go: yaml-cpp's LoadAll loops forever on it (found by fuzzing);
  // here it is an error at its place, as the whole file or as a second document.
  CHECK_THROWS_WITH(parse_scenario(",\n", "comma.yaml"),
                    "comma.yaml:1:1: malformed YAML: no document, key or value can start here");
  text = sextic_test::paper_yaml() + "---\n,\n";
  CHECK_THROWS_WITH(parse_scenario(text, "comma.yaml"),
                    Catch::StartsWith("comma.yaml:" + std::to_string(std::count(text.begin(), text.end(), '\n') - 1) +
                                      ":1: a second YAML document (after '---')"));
  // samples: a documented maximum of 10,000.
  CHECK_THROWS_WITH(parse_scenario(sextic_test::edited_paper("  samples: 101", "  samples: 10001"), "s.yaml"),
                    Catch::EndsWith("motion.samples: at most 10000 samples, got 10001"));
  CHECK_NOTHROW(parse_scenario(sextic_test::edited_paper("  samples: 101", "  samples: 10000"), "s.yaml"));
  fs::remove_all(dir);
}

TEST_CASE("a bench suite named without a folder finds its scenarios in the current folder") {
  const auto dir = sextic_test::temp_dir("suite_here");
  std::ofstream(dir / "h1.yaml") << sextic_test::edited_paper("name: paper", "name: h1");
  std::ofstream(dir / "suite.yaml")
      << "name: here\nseeds: 1\nscenarios: [h*.yaml]\nsolvers:\n  - {optimizer: ga, options: {generations: 1}}\n";
  const int status = std::system(("cd " + dir.string() + " && " + sextic_test::sextic_binary() +
                                  " bench suite.yaml --quiet --threads 1 --out out >log 2>&1")
                                     .c_str());
  INFO(sextic_test::read_file(dir / "log"));
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(fs::exists(dir / "out" / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST_CASE("numbers outside the range where the arithmetic is valid are input errors, not results") {
  const auto dir = sextic_test::temp_dir("value_ranges");
  for (const char* params : {"1e250,0,0,0,0,0", "1e308,0,0,0,0,0", "0,0,0,0,0,-1"}) {
    INFO(params);
    const auto r = run_sextic("evaluate " + kPaper + " --params " + params);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("sextic: --params: G of joint ") &&
                          Catch::EndsWith(" is too large: it adds more than 1e4 rad to the joint angle\n"));
  }
  const auto message = [](const std::string& from, const std::string& to) {
    try {
      (void)parse_scenario(sextic_test::edited_paper(from, to), "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string box = "{type: box, center: [-400, -200, 0], size: [300, 200, 500]}";
  CHECK_THAT(message("  duration: 10", "  duration: 1e300"),
             Catch::EndsWith("motion.duration: must be within [1e-3, 1e6] s, got 1e300"));
  CHECK_THAT(message("  duration: 10", "  duration: 1e-300"),
             Catch::EndsWith("motion.duration: must be within [1e-3, 1e6] s, got 1e-300"));
  CHECK_THAT(message(box, "{type: box, center: [0, 0, 0], size: [1e100, 1e100, 1e100]}"),
             Catch::EndsWith("obstacles[0].size[0]: must be within the workspace, |x| <= 1e6 mm, got 1e100"));
  CHECK_THAT(message(box, "{type: sphere, center: [1e7, 0, 0], radius: 5}"),
             Catch::EndsWith("obstacles[0].center[0]: must be within the workspace, |x| <= 1e6 mm, got 1e7"));
  CHECK_THAT(message("start: [2*pi/5,", "start: [1e300,"),
             Catch::EndsWith("motion.start[0]: must be within [-1e4, 1e4] rad, got 1e300"));
  CHECK_THAT(
      message("  upper: 12e-5", "  upper: 1"),
      Catch::EndsWith(
          "bounds: the bounds of joint 1 let G add up to 15625 rad to the joint angle (|G| (T/2)^6); at most 1e4 rad"));
  // The largest box the workspace allows around the arm is contact, for both checkers: the start
  // pose is already in collision.
  std::vector<std::string> checkers{"superquadric"};
  if (sextic_test::has_backend("fcl")) checkers.push_back("fcl");
  for (const std::string& checker : checkers) {
    std::ofstream(dir / "inside.yaml") << sextic_test::edited_paper(
        box, "{type: box, center: [0, 0, 0], size: [1e6, 1e6, 1e6]}");
    const auto r = run_sextic("plan " + (dir / "inside.yaml").string() + " --collision " + checker + " --out " +
                              (dir / "out").string());
    INFO(checker << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("motion.start: the start pose is already in collision"));
  }
  fs::remove_all(dir);
}

TEST_CASE("plan's summary states the certification status and warns when the exact geometry is entered") {
  const auto dir = sextic_test::temp_dir("report_status");
  const auto paper = run_sextic("plan " + kPaper + " --threads 1 --out " + (dir / "a").string());
  REQUIRE(paper.exit_code == 0);
  // Issue 28: it said "not asked" while result.json carried certified_collision_free: true (and the
  // view "certified over [0, T]: yes" beside samples inside the true box). One sentence in every
  // output, saying what was certified against what.
  const std::string paper_statement =
      "certified free of contact over [0, T] against the superquadric checker's surfaces, which may cut into "
      "the true shapes (tolerance 0.5 mm); feasibility is judged at the 101 samples only (collision_time: "
      "samples; continuous makes this certificate part of it)";
  CHECK_THAT(paper.out, Catch::Contains("certification   " + paper_statement + "\n"));
  const auto result = nlohmann::json::parse(std::ifstream(dir / "a" / "result.json"));
  CHECK(result["evaluation"]["certification"]["statement"] == paper_statement);
  CHECK(result["evaluation"]["certification"]["checker"] == "superquadric");
  CHECK(result["certified_collision_free"] == true);
  const auto evaluated = run_sextic("evaluate " + kPaper + " --params " +
                                    result["params"].dump().substr(1, result["params"].dump().size() - 2));
  CHECK_THAT(evaluated.out, Catch::Contains("certification   " + paper_statement + "\n"));
  CHECK_THAT(paper.out,
             Catch::Contains("WARNING         the superquadric checker passed this plan, but by the exact geometry "
                             "link 3 (frame 4 -> 5) is 1.44 mm inside obstacle 0 (box) at t = 4.20 s") &&
                 Catch::Contains("(configs/paper-certified.yaml)"));
  if (sextic_test::has_backend("fcl")) {
    const auto certified = run_sextic("plan " + std::string(SEXTIC_SOURCE_DIR) +
                                      "/configs/paper-certified.yaml --threads 1 --out " + (dir / "b").string());
    REQUIRE(certified.exit_code == 0);
    CHECK_THAT(certified.out, Catch::Contains("certification   certified free of contact over [0, T] against the true "
                                              "shapes (the fcl checker's exact distance) (tolerance 0.5 mm)\n"));
    CHECK_THAT(certified.out, !Catch::Contains("WARNING"));
  }
  // A tolerance below the documented limit is an input error, not "CONTACT (0 checks)".
  CHECK_THROWS_WITH(parse_scenario(sextic_test::edited_paper("collision: superquadric",
                                                             "collision: superquadric\ncertify_tolerance: 1e-12"),
                                   "s.yaml"),
                    Catch::EndsWith("certify_tolerance: must be within [1e-3, 1e6] mm, got 1e-12"));
  // The exact-distance line names what it measures, boxes or not.
  std::ofstream(dir / "sphere.yaml") << sextic_test::edited_paper(
      "{type: box, center: [-400, -200, 0], size: [300, 200, 500]}",
      "{type: sphere, center: [-400, -200, 0], radius: 100}");
  const auto sphere = run_sextic("evaluate " + (dir / "sphere.yaml").string() + " --params 0,0,0,0,0,0");
  REQUIRE(sphere.exit_code == 0);
  CHECK_THAT(sphere.out,
             Catch::Contains("mm (links to the obstacles' true shapes, at the samples)") && !Catch::Contains("boxes"));
  fs::remove_all(dir);
}

TEST_CASE("a name used in output paths cannot leave the results folder") {
  CHECK_THROWS_WITH(parse_scenario(sextic_test::edited_paper("name: paper", "name: \"../../../x\""), "s.yaml"),
                    "s.yaml:3:7: name: names the output folder, so it cannot be empty, '.', '..' or contain '/' or "
                    "'\\', got '../../../x'");
  CHECK_NOTHROW(parse_scenario(sextic_test::edited_paper("name: paper", "name: paper-2.b"), "s.yaml"));
}

TEST_CASE("a name holding <!--<script cannot break out of the view's embedded data") {
  // "<!--" followed by "<script" switches an HTML parser into its script-data escape states, which
  // swallowed the page's app; the embedded JSON now holds no '<' at all (\u003c inside strings).
  const std::string name = "x<!--<script>y";
  const auto dir = sextic_test::temp_dir("hostile_script_name");
  {
    std::ofstream config(dir / "hostile.yaml");
    config << sextic_test::edited_paper("name: paper", "name: \"" + name + "\"");
  }
  const auto r = run_sextic("plan " + (dir / "hostile.yaml").string() + " --threads 1 --out " + (dir / "out").string());
  REQUIRE(r.exit_code == 0);
  const std::string html = sextic_test::read_file(dir / "out" / "view.html");
  const std::string open = "<script type=\"application/json\" id=\"sextic-data\">";
  const auto begin = html.find(open);
  REQUIRE(begin != std::string::npos);
  const auto end = html.find("</script>", begin);
  REQUIRE(end != std::string::npos);
  const std::string data = html.substr(begin + open.size(), end - begin - open.size());
  CHECK(data.find('<') == std::string::npos);
  CHECK(nlohmann::json::parse(data).dump().find(name) != std::string::npos);  // the same name, decoded
  std::filesystem::remove_all(dir);
}

TEST_CASE("under a budget the GA and pagmo's solvers run until the budget, not to their own default counts") {
  // Issue 28: --max-evaluations 5000 stopped the GA at 990 "by generations", and a time-only budget
  // stopped cmaes at 100 generations: an equal-budget comparison handicapped them without a word.
  const TrajectoryProblem problem(paper_scenario());
  auto run = [&](const std::string& optimizer, std::int64_t evaluations, double seconds, RawOptions options = {}) {
    RunSettings settings;
    settings.optimizer = optimizer;
    settings.options = std::move(options);
    settings.threads = 1;
    settings.budget.max_evaluations = evaluations;
    settings.budget.max_seconds = seconds;
    return run_optimizer(problem, settings);
  };
  auto generations = [](const OptimizerResult& r) { return std::get<std::int64_t>(r.options.at("generations")); };
  // Whole generations within the budget: 50 + 105 x 47 = 4985 of 5000 (20 generations of 1000 is
  // 990, as the paper's; a small budget is still spent to its last evaluation).
  const OptimizerResult large = run("ga", 5000, 0.0);
  CHECK(large.evaluations == 4985);
  CHECK(generations(large) == 105);
  CHECK(large.stop_reason.name() == "generations");
  const OptimizerResult paper = run("ga", 1000, 0.0);
  CHECK(paper.evaluations == 990);
  CHECK(generations(paper) == 20);
  const OptimizerResult small = run("ga", 300, 0.0);
  CHECK(small.evaluations == 300);
  CHECK(small.stop_reason.cause == StopCause::max_evaluations);
  CHECK(run("ga", 0, 0.0).evaluations == 990);  // no budget: the paper's 20 generations
  // As the issue ran it: the paper's config with a larger budget on the command line.
  const auto dir = sextic_test::temp_dir("budget_follows");
  const auto cli =
      run_sextic("plan " + kPaper + " --max-evaluations 5000 --threads 1 --json --out " + (dir / "out").string());
  REQUIRE(cli.exit_code == 0);
  fs::remove_all(dir);
  const auto planned = nlohmann::json::parse(cli.out);
  CHECK(planned["evaluations"] == 4985);
  CHECK(planned["options"]["generations"] == 105);
  // Set explicitly, generations caps the run.
  CHECK(run("ga", 5000, 0.0, {{"generations", RawOption{"30", {}}}}).evaluations == 50 + 30 * 47);
  // A time-only budget: past the 20 generations, until the time or the GA's own stall rule.
  const OptimizerResult timed = run("ga", 0, 1.0);
  INFO("ga, 1 s: " << timed.evaluations << " evaluations, " << timed.stop_reason.name());
  CHECK(timed.evaluations > 990);
  CHECK((timed.stop_reason.name() == "max_seconds" || timed.stop_reason.name() == "stall_generations"));
  if (sextic_test::has_backend("pagmo")) {
    const OptimizerResult cmaes = run("cmaes", 0, 1.0);
    INFO("cmaes, 1 s: " << cmaes.evaluations << " evaluations, " << cmaes.stop_reason.name());
    CHECK(cmaes.stop_reason.name() != "generations");
    CHECK(cmaes.generations.size() > 101);
    // A whole-schedule algorithm (gwo: its schedule follows the generation count) plans 100
    // generations, then runs its schedule again from where it left until the time is spent.
    const RawOptions gwo{{"algorithm", RawOption{"gwo", {}}}};
    const OptimizerResult own = run("pagmo", 0, 0.0, gwo);
    const OptimizerResult timed_gwo = run("pagmo", 0, 2.0, gwo);
    INFO("gwo: " << own.evaluations << " without a budget; " << timed_gwo.evaluations << " in 2 s, "
                 << timed_gwo.stop_reason.name());
    CHECK(timed_gwo.stop_reason.cause == StopCause::max_seconds);
    CHECK(timed_gwo.evaluations > own.evaluations);
  }
}
