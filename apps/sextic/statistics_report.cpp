#include "statistics_report.hpp"

#include <cstdlib>
#include <fcntl.h>
#include <iostream>
#include <optional>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace sextic::cli {
namespace {

// Runs argv[0] (looked up on PATH) and returns its exit status, or nullopt when it could not run.
// Its output goes to ours; with `quiet`, both streams go to /dev/null.
std::optional<int> run(const std::vector<std::string>& words, bool quiet) {
  std::vector<char*> argv;
  for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  std::cout.flush();
  pid_t pid = 0;
  const int error = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return std::nullopt;
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return std::nullopt;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::optional<std::string> find_python() {
  std::vector<std::string> candidates;
  if (const char* forced = std::getenv("SEXTIC_PYTHON"); forced && *forced)
    candidates = {forced};
  else
    candidates = {"python3", "/usr/bin/python3"};
  for (const auto& python : candidates)
    if (run({python, "-c", "import scipy.stats, matplotlib"}, true) == 0) return python;
  return std::nullopt;
}

std::optional<std::filesystem::path> find_script() {
  if (const char* forced = std::getenv("SEXTIC_BENCH_STATS"); forced && *forced) return std::filesystem::path(forced);
  for (const std::filesystem::path& p : {std::filesystem::path(SEXTIC_SOURCE_SCRIPTS) / "bench_stats.py",
                                         std::filesystem::path(SEXTIC_INSTALLED_SCRIPTS) / "bench_stats.py"})
    if (std::filesystem::exists(p)) return p;
  return std::nullopt;
}

}  // namespace

ReportOutcome run_statistics_report(const std::filesystem::path& dir) {
  const auto script = find_script();
  const auto python = find_python();
  if (!script || !python) {
    std::cerr << "sextic: statistics not computed: "
              << (!python ? "no python3 with SciPy and matplotlib found (Debian: apt-get install python3-scipy "
                            "python3-matplotlib; or set SEXTIC_PYTHON)"
                          : "scripts/bench_stats.py not found (set SEXTIC_BENCH_STATS)")
              << ". The runs, summary.csv, summary.md and ompl/ are written; add the tests later with: sextic bench "
                 "summarize "
              << dir.string() << "\n";
    return ReportOutcome::python_missing;
  }
  const auto status = run({*python, script->string(), dir.string()}, false);
  if (status == 0) return ReportOutcome::written;
  std::cerr << "sextic: the statistics report (" << script->string() << ") failed"
            << (status ? " with exit code " + std::to_string(*status) : std::string(" to start"))
            << "; the runs, summary.csv, summary.md and ompl/ are written\n";
  return ReportOutcome::failed;
}

}  // namespace sextic::cli
