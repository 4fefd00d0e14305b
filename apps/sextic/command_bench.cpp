#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "bench_report.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "manifest.hpp"
#include "sextic/bench/bench.hpp"
#include "statistics_report.hpp"
#include "sextic/bench/worker.hpp"

namespace sextic::cli {
namespace {

struct BenchArgs {
  std::string suite;
  std::string out;
  std::string threads;  // checked by parse_threads
  bool resume = false;
  std::string shard;
  bool quiet = false;
  bool in_process = false;
  std::string worker_suite;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string summarize_dir;
};

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

nlohmann::json shard_manifests(const std::vector<std::string>& dirs) {
  nlohmann::json shards = nlohmann::json::array();
  for (const auto& dir : dirs) {
    std::ifstream in(std::filesystem::path(dir) / "manifest.json");
    const auto j = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    shards.push_back({{"folder", dir}, {"manifest", j.is_discarded() ? nlohmann::json() : j}});
  }
  return shards;
}

// This executable's path, for starting bench workers (empty if /proc cannot say).
std::string own_executable() {
  std::vector<char> path(4096);
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  return n > 0 ? std::string(path.data(), static_cast<std::size_t>(n)) : std::string();
}

}  // namespace

CommandRunner add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "Run a comparison suite: scenarios x solvers x seeds, with statistics");
  sub->add_option("suite", args->suite, "Suite file (YAML); see docs/bench.md");
  sub->add_option("--out", args->out, "Output folder (default results/bench/<suite name>)");
  sub->add_option("--threads", args->threads, "Runs in parallel (default: all cores)");
  sub->add_flag("--resume", args->resume, "Continue a stopped bench in --out without repeating runs");
  sub->add_option("--shard", args->shard, "Run slice K of N (K/N, 1-based) for a cluster; merge with 'bench merge'");
  sub->add_flag("--quiet", args->quiet, "No progress output");
  sub->add_flag("--in-process", args->in_process,
                "Run Ipopt's runs in this process, one at a time, instead of in child processes in parallel");
  CLI::App* merge = sub->add_subcommand("merge", "Merge shard folders into one (rejects duplicated or foreign runs)");
  merge->add_option("dirs", args->merge_dirs, "Shard output folders")->required();
  merge->add_option("--out", args->merge_out, "Merged folder")->required();
  CLI::App* summarize =
      sub->add_subcommand("summarize", "Rewrite summary.csv, summary.md and ompl/*.log from a folder's runs");
  summarize->add_option("dir", args->summarize_dir, "Bench output folder")->required();

  // Not for users: a child of the bench that runs Ipopt's runs (see sextic/bench/worker.hpp).
  CLI::App* worker = sub->add_subcommand("worker", "Run the runs a bench sends on standard input (internal)");
  worker->add_option("suite", args->worker_suite, "Suite file")->required();
  worker->group("");

  return [args, merge, summarize, worker]() -> int {
    if (worker->parsed()) {
      const bench::Suite suite = bench::load_suite(args->worker_suite);
      const SignalStop signals;  // a Ctrl-C reaches the whole process group: end the run as interrupted
      bench::serve_worker(suite, STDIN_FILENO, 3, signals.flag());
      return 0;
    }
    if (merge->parsed()) {
      const std::size_t n = bench::merge_logs({args->merge_dirs.begin(), args->merge_dirs.end()}, args->merge_out);
      const bench::Suite suite = suite_of_folder(args->merge_out);
      nlohmann::json manifest = manifest_json();
      manifest["shards"] = shard_manifests(args->merge_dirs);
      write_manifest(args->merge_out, manifest);
      write_bench_summary(suite, args->merge_out);
      const std::size_t planned = bench::enumerate_runs(suite).size();
      std::cout << "merged " << n << " runs of " << planned << " into " << args->merge_out << "\n";
      if (n < planned) std::cout << (planned - n) << " runs are missing: run the missing shards, or --resume\n";
      return 0;
    }
    if (summarize->parsed()) {
      const auto outcome = write_bench_summary(suite_of_folder(args->summarize_dir), args->summarize_dir);
      std::cout << "wrote " << args->summarize_dir << "/{summary.csv,summary.md,ompl/,report.html,replays/"
                << (outcome == ReportOutcome::written ? ",statistics.md,statistics.json,ioh/" : "") << "}\n";
      return outcome == ReportOutcome::written ? 0 : kExitFailure;
    }
    if (args->suite.empty())
      throw InputError({}, "suite", "name a suite file (or use 'bench merge' / 'bench summarize')");
    const bench::Suite suite = bench::load_suite(args->suite);
    bench::RunOptions options;
    options.threads = args->threads.empty() ? 0 : parse_threads(args->threads, "--threads");
    options.resume = args->resume;
    if (const std::string self = own_executable(); !args->in_process && !self.empty())
      options.worker_command = {self, "bench", "worker", args->suite};
    if (!args->shard.empty()) {
      unsigned k = 0, n = 0;
      char extra = 0;
      if (std::sscanf(args->shard.c_str(), "%u/%u%c", &k, &n, &extra) != 2 || n == 0 || k == 0 || k > n)
        throw InputError({}, "--shard", "expected K/N with 1 <= K <= N, got '" + args->shard + "'");
      options.shard = k;
      options.shards = n;
    }
    const std::string out = !args->out.empty() ? args->out : "results/bench/" + suite.name;
    const bool tty = ::isatty(STDERR_FILENO);
    if (!args->quiet)
      options.progress = [&](std::size_t done, std::size_t total, double elapsed) {
        const double eta = done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : -1;
        if (tty) {
          const int width = 30;
          const int filled = static_cast<int>(width * static_cast<double>(done) /
                                              static_cast<double>(std::max<std::size_t>(1, total)));
          std::fprintf(stderr, "\r[%s%s] %zu/%zu runs  ETA %s   ",
                       std::string(static_cast<std::size_t>(filled), '#').c_str(),
                       std::string(static_cast<std::size_t>(width - filled), '-').c_str(), done, total,
                       duration_text(eta).c_str());
          if (done == total) std::fprintf(stderr, "\n");
        } else if (done == total ||
                   done * 20 / std::max<std::size_t>(1, total) != (done - 1) * 20 / std::max<std::size_t>(1, total)) {
          std::fprintf(stderr, "bench: %zu/%zu runs done, ETA %s\n", done, total, duration_text(eta).c_str());
        }
      };
    bench::RunSummary summary;
    int interrupted_code = 0;
    {
      const SignalStop signals;
      options.stop = signals.flag();
      summary = bench::run_suite(suite, out, options);
      interrupted_code = signals.exit_code();
    }
    const WritingFiles writing;  // the finished runs' summary is written whole, even after a stop signal
    if (tty && !args->quiet && summary.interrupted) std::fprintf(stderr, "\n");
    write_manifest(out, manifest_json());
    const auto outcome = write_bench_summary(suite, out);
    std::cout << "bench " << suite.name << ": " << summary.ran << " runs done now, " << summary.skipped
              << " already done, of " << summary.planned << (options.shards > 1 ? " in this shard" : "")
              << (summary.failed ? ", " + std::to_string(summary.failed) + " failed (see their error in runs.jsonl)"
                                 : "")
              << "\n"
              << "wrote " << out << "/{runs.jsonl,manifest.json,summary.csv,summary.md,ompl/,report.html,replays/"
              << (outcome == ReportOutcome::written ? ",statistics.md,statistics.json,ioh/" : "")
              << "}; more plots: scripts/plot_bench.py " << out << "\n";
    if (summary.interrupted) {
      std::cout << "interrupted: the finished runs are saved; continue with\n  sextic bench " << args->suite
                << " --out " << out << " --resume" << (args->shard.empty() ? "" : " --shard " + args->shard) << "\n";
      // Flushed while `writing` holds the stop signal's watchdog off: after it, the watchdog may
      // end the process before exit flushes std::cout (seen under ASan, whose exit is slow).
      std::cout.flush();
      return interrupted_code;
    }
    return 0;
  };
}

}  // namespace sextic::cli
