#include <algorithm>
#include <cstdio>
#include <optional>
#include <condition_variable>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <unistd.h>

#include "bench/file_text.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/bench/worker.hpp"
#include "sextic/support/thread_pool.hpp"
#include "sextic/optimizers/run.hpp"

namespace sextic::bench {
namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number_from(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

nlohmann::json suite_json(const Suite& suite) {
  nlohmann::json j{{"name", suite.name},      {"source", suite.source}, {"hash", suite.hash},
                   {"seed", suite.seed},      {"seeds", suite.seeds},   {"checkpoints", suite.checkpoints},
                   {"targets", suite.targets}};
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i)
    j["scenarios"].push_back(
        {{"name", suite.scenarios[i].name},
         {"file", suite.scenario_files[i].string()},
         // The scenario's recorded best fitness (best_known.fitness), for the statistics.
         {"best_known",
          suite.scenarios[i].best_known ? nlohmann::json(*suite.scenarios[i].best_known) : nlohmann::json(nullptr)}});
  for (const auto& s : suite.solvers) {
    nlohmann::json options = nlohmann::json::object();
    for (const auto& [k, v] : s.options) options[k] = v.text;
    j["solvers"].push_back({{"label", s.label}, {"optimizer", s.optimizer}, {"options", options}});
  }
  for (const auto& b : suite.budgets)
    j["budgets"].push_back({{"max_evaluations", b.max_evaluations}, {"max_seconds", b.max_seconds}});
  return j;
}

// Writes a whole file under a temporary name, then renames it into place.
void write_atomically(const std::filesystem::path& path, const std::string& content) {
  const auto temp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::filesystem::remove(temp);
      throw InputError({path.string(), 0, 0}, "", "cannot write the file");
    }
  }
  std::filesystem::rename(temp, path);
}

// The front of a multi-objective run from its pareto.csv (G..., f_theta, f_c, F, certification):
// the bench keeps the objectives, F and the certification of each point, not G.
std::vector<FrontPoint> front_of(const std::string& csv) {
  std::vector<FrontPoint> front;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 4) throw std::runtime_error("pareto.csv: a row with fewer than 4 columns: " + line);
    const std::size_t n = cells.size();
    front.push_back({std::stod(cells[n - 4]), std::stod(cells[n - 3]), std::stod(cells[n - 2]),
                     cells[n - 1] == "certified", cells[n - 1] != "not_checked"});
  }
  return front;
}

// A results folder is written by one bench at a time: `bench.lock` holds the writer's host and pid
// from start to end. A second bench on the same folder (started, or --resume'd, while the first
// runs) would append the same runs again. A lock left by a bench that died (its pid gone from this
// host) is taken over.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir) : path_(dir / "bench.lock") {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    const std::string mine = std::string(host) + " " + std::to_string(::getpid()) + "\n";
    for (int attempt = 0; attempt < 2; ++attempt) {
      const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
      if (fd >= 0) {
        const bool written = ::write(fd, mine.data(), mine.size()) == static_cast<ssize_t>(mine.size());
        ::close(fd);
        if (!written) break;
        held_ = true;
        return;
      }
      if (errno != EEXIST) break;
      std::istringstream holder(detail::file_text(path_));
      std::string their_host;
      long pid = 0;
      holder >> their_host >> pid;
      const bool alive = their_host != host || pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
      if (alive)
        throw InputError({path_.string(), 0, 0}, "--out",
                         "this folder is being written by another bench (" + their_host + ", pid " +
                             std::to_string(pid) + "): wait for it to end or use another --out (if no bench is " +
                             "running, remove the lock file)");
      std::filesystem::remove(path_);  // its bench is gone: a stale lock
    }
    throw InputError({path_.string(), 0, 0}, "--out", "cannot create the folder's lock file");
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() {
    std::error_code ec;
    if (held_) std::filesystem::remove(path_, ec);
  }

 private:
  std::filesystem::path path_;
  bool held_ = false;
};

}  // namespace

nlohmann::json to_json(const RunRecord& r) {
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : r.history) history.push_back({h.evaluations, h.seconds, number_or_null(h.best_fitness)});
  nlohmann::json j{{"run_id", r.run_id},
                   {"suite_hash", r.suite_hash},
                   {"scenario", r.scenario},
                   {"solver", r.solver},
                   {"optimizer", r.optimizer},
                   {"budget", r.budget},
                   {"seed_index", r.seed_index},
                   {"seed", r.seed},
                   {"feasible", r.feasible},
                   {"certified_collision_free", r.certified},
                   {"fitness", number_or_null(r.fitness)},
                   {"f_theta", number_or_null(r.f_theta)},
                   {"f_c", number_or_null(r.f_c)},
                   {"joint_path_length", number_or_null(r.joint_path_length)},
                   {"min_distance", number_or_null(r.min_distance)},
                   {"evaluations", r.evaluations},
                   {"wall_seconds", r.wall_seconds},
                   {"stop_reason", r.stop_reason},
                   {"params", r.params},
                   {"history", history}};
  if (!r.error.empty()) j["error"] = r.error;
  if (r.clipped_evaluations != 0) j["clipped_evaluations"] = r.clipped_evaluations;
  if (r.hypervolume) {
    j["hypervolume"] = number_or_null(*r.hypervolume);
    j["hypervolume_reference"] = r.hypervolume_reference;
    nlohmann::json front = nlohmann::json::array();
    for (const FrontPoint& p : r.front)
      front.push_back({number_or_null(p.f_theta), number_or_null(p.f_c), number_or_null(p.fitness),
                       p.checked ? nlohmann::json(p.certified) : nlohmann::json(nullptr)});
    j["front"] = front;
  }
  return j;
}

RunRecord record_from_json(const nlohmann::json& j) {
  try {
    RunRecord r;
    r.run_id = j.at("run_id").get<std::string>();
    r.suite_hash = j.at("suite_hash").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.solver = j.at("solver").get<std::string>();
    r.optimizer = j.at("optimizer").get<std::string>();
    r.budget = j.at("budget").get<std::int64_t>();
    r.seed_index = j.at("seed_index").get<std::int64_t>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.feasible = j.at("feasible").get<bool>();
    r.certified = j.at("certified_collision_free").get<bool>();
    r.fitness = number_from(j.at("fitness"));
    r.f_theta = number_from(j.at("f_theta"));
    r.f_c = number_from(j.at("f_c"));
    r.joint_path_length = j.contains("joint_path_length") ? number_from(j.at("joint_path_length"))
                                                          : std::numeric_limits<double>::quiet_NaN();
    r.min_distance = number_from(j.at("min_distance"));
    r.evaluations = j.at("evaluations").get<std::int64_t>();
    r.wall_seconds = j.at("wall_seconds").get<double>();
    r.stop_reason = j.at("stop_reason").get<std::string>();
    r.params = j.at("params").get<std::vector<double>>();
    for (const auto& h : j.at("history"))
      r.history.push_back({h.at(0).get<std::int64_t>(), h.at(1).get<double>(), number_from(h.at(2))});
    if (j.contains("error")) r.error = j["error"].get<std::string>();
    if (j.contains("clipped_evaluations")) r.clipped_evaluations = j["clipped_evaluations"].get<std::int64_t>();
    if (j.contains("hypervolume")) r.hypervolume = number_from(j["hypervolume"]);
    if (j.contains("hypervolume_reference")) r.hypervolume_reference = j["hypervolume_reference"].get<std::string>();
    if (j.contains("front"))
      for (const auto& p : j["front"])
        r.front.push_back({number_from(p.at(0)), number_from(p.at(1)), number_from(p.at(2)),
                           !p.at(3).is_null() && p.at(3).get<bool>(), !p.at(3).is_null()});
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a run record: ") + e.what());
  }
}

std::vector<RunRecord> read_log(const std::filesystem::path& path, bool repair) {
  std::vector<RunRecord> records;
  std::map<std::string, std::size_t> first_line;  // run id -> its line
  if (!std::filesystem::exists(path)) return records;
  const std::string text = detail::file_text(path);
  std::size_t start = 0, line = 0, good_end = 0;
  while (start < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      // A line without its newline was being written when the bench was killed: drop it.
      if (repair) std::filesystem::resize_file(path, good_end);
      break;
    }
    const std::string content = text.substr(start, end - start);
    if (!content.empty()) {
      try {
        records.push_back(record_from_json(nlohmann::json::parse(content)));
      } catch (const std::exception& e) {
        throw InputError({path.string(), static_cast<int>(line), 0}, "", std::string("bad run record: ") + e.what());
      }
      // A run counted twice would inflate every count and rate: refused, with both lines.
      const auto [it, inserted] = first_line.emplace(records.back().run_id, line);
      if (!inserted)
        throw InputError({path.string(), static_cast<int>(line), 0}, "run_id",
                         "run " + records.back().run_id + " is already on line " + std::to_string(it->second) +
                             ": a run may appear once (two benches wrote this folder at once, or a line was "
                             "copied); remove the extra line");
    }
    start = end + 1;
    good_end = start;
  }
  return records;
}

RunRecord run_one(const Suite& suite, const RunSpec& spec, const TrajectoryProblem& problem,
                  const std::atomic<bool>* stop) {
  const SolverConfig& solver = suite.solvers[spec.solver];
  const Budget& budget = suite.budgets[spec.budget];
  RunRecord r;
  r.run_id = spec.id;
  r.suite_hash = suite.hash;
  r.scenario = suite.scenarios[spec.scenario].name;
  r.solver = solver.label;
  r.optimizer = solver.optimizer;
  r.budget = static_cast<std::int64_t>(spec.budget);
  r.seed_index = spec.seed_index;
  r.seed = spec.seed;
  RunSettings settings;
  settings.optimizer = solver.optimizer;
  settings.options = solver.options;
  settings.budget = budget;
  settings.seed = spec.seed;
  settings.threads = 1;  // runs are spread over the threads; each run is one thread
  settings.stop = stop;
  try {
    const OptimizerResult result = run_optimizer(problem, settings);
    const Evaluation& e = result.evaluation;
    r.feasible = e.feasible;
    r.certified = e.feasible && e.certified_collision_free;
    r.fitness = e.fitness;
    r.f_theta = e.f_theta;
    r.f_c = e.f_c;
    r.joint_path_length = e.joint_path_length;
    r.min_distance = e.min_distance;
    r.evaluations = result.evaluations;
    r.clipped_evaluations = result.clipped_evaluations;
    r.wall_seconds = result.wall_seconds;
    r.stop_reason = result.stop_reason.name();
    r.params = result.params;
    r.history = result.history;
    if (const auto hv = result.options.find("hypervolume"); hv != result.options.end())
      if (const double* v = std::get_if<double>(&hv->second)) {
        r.hypervolume = *v;
        if (const auto ref = result.options.find("reference"); ref != result.options.end())
          if (const auto* text = std::get_if<std::string>(&ref->second)) r.hypervolume_reference = *text;
        if (const auto csv = result.files.find("pareto.csv"); csv != result.files.end())
          r.front = front_of(csv->second);
      }
  } catch (const RunInterrupted&) {
    r.stop_reason = StopReason{StopCause::interrupted}.name();  // not a result: run_suite leaves it to --resume
  } catch (const std::exception& e) {
    // A failing solver is a failed run with its reason; the bench goes on.
    r.error = e.what();
    r.stop_reason = "error";
  }
  return r;
}

RunSummary run_suite(const Suite& suite, const std::filesystem::path& out_dir, const RunOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError({out_dir.string(), 0, 0}, "--out", "cannot create the folder: " + ec.message());
  const FolderLock folder_lock(out_dir);
  const auto log_path = out_dir / "runs.jsonl";
  const auto suite_path = out_dir / "suite.json";
  if (std::filesystem::exists(suite_path)) {
    const auto existing = nlohmann::json::parse(detail::file_text(suite_path), nullptr, false);
    if (!existing.is_object() || existing.value("hash", "") != suite.hash)
      throw InputError({suite_path.string(), 0, 0}, "--out",
                       "this folder holds a different suite's runs; use another --out");
  }
  std::set<std::string> done;
  if (std::filesystem::exists(log_path) && std::filesystem::file_size(log_path) > 0) {
    if (!options.resume)
      throw InputError({log_path.string(), 0, 0}, "--out",
                       "already holds runs; pass --resume to continue them, or use another --out");
    for (const auto& r : read_log(log_path, true)) {
      if (r.suite_hash != suite.hash)
        throw InputError({log_path.string(), 0, 0}, "", "holds run " + r.run_id + " of a different suite");
      done.insert(r.run_id);
    }
  }
  write_atomically(suite_path, suite_json(suite).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");

  std::vector<RunSpec> pending;
  RunSummary summary;
  for (const RunSpec& spec : enumerate_runs(suite)) {
    if (spec.index % options.shards != options.shard - 1) continue;
    ++summary.planned;
    if (done.count(spec.id))
      ++summary.skipped;
    else
      pending.push_back(spec);
  }
  // Seed by seed rather than solver by solver, so that the solvers' runs are spread out.
  std::stable_sort(pending.begin(), pending.end(),
                   [](const RunSpec& a, const RunSpec& b) { return a.seed_index < b.seed_index; });
  std::vector<std::unique_ptr<TrajectoryProblem>> problems;
  for (const auto& scenario : suite.scenarios) problems.push_back(std::make_unique<TrajectoryProblem>(scenario));
  // A serialized back end's runs either go to child processes (in parallel) or take turns here.
  const bool children = !options.worker_command.empty();
  std::vector<bool> serialized(suite.solvers.size(), false), in_child(suite.solvers.size(), false);
  for (std::size_t i = 0; i < suite.solvers.size(); ++i) {
    const bool serial = runs_serialized(suite.solvers[i].optimizer, suite.solvers[i].options);  // a chain's stages too
    serialized[i] = serial && !children;
    in_child[i] = serial && children;
  }

  std::FILE* log = std::fopen(log_path.c_str(), "ab");
  if (!log) throw InputError({log_path.string(), 0, 0}, "--out", "cannot open the run log for appending");
  std::mutex mutex;  // guards the log, the counters and the schedule below
  std::condition_variable freed;
  std::vector<bool> taken(pending.size(), false);
  std::size_t next_free = 0;  // every run before it is taken
  bool serialized_running = false;
  bool halted = false;  // a run was interrupted: start no more (a solver's own code saw the interruption)
  std::size_t finished = 0;
  const auto start = std::chrono::steady_clock::now();
  // Each thread takes the first run not yet taken, except that a run of a serialized solver
  // (Ipopt) is passed over while another one runs: the thread does other runs meanwhile rather
  // than wait for the lock. Where and when a run executes does not change its result.
  auto take = [&](std::unique_lock<std::mutex>& lock) -> std::optional<std::size_t> {
    for (;;) {
      while (next_free < pending.size() && taken[next_free]) ++next_free;
      if (next_free == pending.size() || halted || (options.stop && options.stop->load())) return std::nullopt;
      for (std::size_t i = next_free; i < pending.size(); ++i) {
        if (taken[i]) continue;
        const bool serial = serialized[pending[i].solver];
        if (serial && serialized_running) continue;
        taken[i] = true;
        if (serial) serialized_running = true;
        return i;
      }
      freed.wait(lock);  // only serialized runs are left, and one is running
    }
  };
  ThreadPool pool(options.threads);
  std::vector<std::unique_ptr<WorkerProcess>> workers(pool.size());  // one child per thread, on first use
  pool.parallel_for(
      pool.size(),
      [&](std::size_t thread) {
        std::unique_lock lock(mutex);
        while (const auto next = take(lock)) {
          const RunSpec& spec = pending[*next];
          lock.unlock();
          RunRecord record;
          if (in_child[spec.solver]) {
            if (!workers[thread]) workers[thread] = std::make_unique<WorkerProcess>(options.worker_command);
            record = workers[thread]->run(suite, spec);
          } else {
            record = run_one(suite, spec, *problems[spec.scenario], options.stop);
          }
          const std::string line =
              to_json(record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
          lock.lock();
          if (serialized[spec.solver]) {
            serialized_running = false;
            freed.notify_all();
          }
          // A run cut short by a signal is not a result: leave it to --resume.
          if (budget_cause(record.stop_reason) == StopCause::interrupted) {
            halted = true;
            continue;
          }
          // One whole line per run, flushed at once: a kill loses at most the runs in progress.
          std::fwrite(line.data(), 1, line.size(), log);
          std::fflush(log);
          ++finished;
          if (!record.error.empty()) ++summary.failed;
          if (options.progress)
            options.progress(summary.skipped + finished, summary.planned,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
      },
      1);
  workers.clear();
  std::fclose(log);
  summary.ran = finished;
  summary.interrupted = finished < pending.size();
  return summary;
}

std::size_t merge_logs(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out_dir) {
  if (shard_dirs.empty()) throw InputError({}, "merge", "name at least one bench folder");
  std::string hash, suite_text;
  std::map<std::string, std::string> seen;  // run id -> folder
  std::vector<RunRecord> all;
  for (const auto& dir : shard_dirs) {
    const auto suite_path = dir / "suite.json";
    if (!std::filesystem::exists(suite_path))
      throw InputError({suite_path.string(), 0, 0}, "", "not a bench folder (no suite.json)");
    const std::string text = detail::file_text(suite_path);
    const auto j = nlohmann::json::parse(text, nullptr, false);
    const std::string h = j.is_object() ? j.value("hash", "") : "";
    if (hash.empty()) {
      hash = h;
      suite_text = text;
    } else if (h != hash) {
      throw InputError({suite_path.string(), 0, 0}, "", "is a different suite (hash " + h + ", expected " + hash + ")");
    }
    const auto log_path = dir / "runs.jsonl";
    for (auto& r : read_log(log_path)) {
      if (r.suite_hash != hash)
        throw InputError({log_path.string(), 0, 0}, "", "run " + r.run_id + " belongs to a different suite");
      const auto [it, inserted] = seen.emplace(r.run_id, dir.string());
      if (!inserted)
        throw InputError({log_path.string(), 0, 0}, "",
                         "run " + r.run_id + " is also in " + it->second + ": duplicated");
      all.push_back(std::move(r));
    }
  }
  std::filesystem::create_directories(out_dir);
  std::string lines;
  for (const auto& r : all) lines += to_json(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  write_atomically(out_dir / "suite.json", suite_text);
  write_atomically(out_dir / "runs.jsonl", lines);
  return all.size();
}

}  // namespace sextic::bench
