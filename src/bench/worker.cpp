#include "sextic/bench/worker.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sextic::bench {
namespace {

// The file descriptor on which a worker answers (its standard output stays free for stray prints).
constexpr int kAnswerFd = 3;

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads up to the next newline; false at the end of the input (or an error) before one.
bool read_line(int fd, std::string& buffer, std::string& line) {
  for (;;) {
    if (const auto at = buffer.find('\n'); at != std::string::npos) {
      line = buffer.substr(0, at);
      buffer.erase(0, at + 1);
      return true;
    }
    char chunk[65536];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

// Writing to a child that has died raises SIGPIPE, which would end the bench. Block it in this
// thread for the write (a SIGPIPE from write() goes to the writing thread), then discard it.
bool write_without_sigpipe(int fd, const std::string& text) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const bool ok = write_all(fd, text);
  if (!ok) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {}
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

RunRecord failed_record(const Suite& suite, const RunSpec& spec, const std::string& error) {
  RunRecord r;
  r.run_id = spec.id;
  r.suite_hash = suite.hash;
  r.scenario = suite.scenarios[spec.scenario].name;
  r.solver = suite.solvers[spec.solver].label;
  r.optimizer = suite.solvers[spec.solver].optimizer;
  r.budget = static_cast<std::int64_t>(spec.budget);
  r.seed_index = spec.seed_index;
  r.seed = spec.seed;
  r.error = error;
  r.stop_reason = "error";
  return r;
}

}  // namespace

void serve_worker(const Suite& suite, int in_fd, int out_fd, const std::atomic<bool>* stop) {
  const std::vector<RunSpec> runs = enumerate_runs(suite);
  std::vector<std::unique_ptr<TrajectoryProblem>> problems(suite.scenarios.size());
  std::string buffer, line;
  while (read_line(in_fd, buffer, line)) {
    std::size_t index = 0;
    try {
      std::size_t used = 0;
      index = std::stoul(line, &used);
      if (used != line.size() || index >= runs.size()) throw std::out_of_range("");
    } catch (const std::exception&) {
      throw std::runtime_error("bench worker: not a run index of this suite: '" + line + "'");
    }
    const RunSpec& spec = runs[index];
    auto& problem = problems[spec.scenario];
    if (!problem) problem = std::make_unique<TrajectoryProblem>(suite.scenarios[spec.scenario]);
    if (!write_all(out_fd, to_json(run_one(suite, spec, *problem, stop)).dump() + "\n"))
      throw std::runtime_error("bench worker: cannot answer the bench (it has gone)");
  }
}

WorkerProcess::WorkerProcess(std::vector<std::string> command) : command_(std::move(command)) {}

WorkerProcess::~WorkerProcess() { stop_child(); }

void WorkerProcess::start() {
  int in[2], out[2];  // the child's standard input, and its answers
  if (::pipe2(in, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  // dup2 clears close-on-exec on the copies, so the child keeps exactly these two ends; the
  // parent's ends are close-on-exec and do not leak into this or any other child.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], kAnswerFd);
  std::vector<char*> argv;
  for (auto& a : command_) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  if (error != 0) {
    ::close(in[1]);
    ::close(out[0]);
    throw std::runtime_error("cannot start the bench worker " + command_[0] + ": " + std::strerror(error));
  }
  pid_ = pid;
  to_child_ = in[1];
  from_child_ = out[0];
  buffer_.clear();
}

std::string WorkerProcess::stop_child(bool kill) {
  if (pid_ < 0) return {};
  if (kill) ::kill(pid_, SIGKILL);
  ::close(to_child_);
  ::close(from_child_);
  to_child_ = from_child_ = -1;
  int status = 0;
  pid_t got;
  do got = ::waitpid(pid_, &status, 0);
  while (got < 0 && errno == EINTR);
  pid_ = -1;
  if (got < 0) return "the worker process could not be waited for";
  if (WIFSIGNALED(status))
    return "the worker process was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "the worker process exited with status " + std::to_string(WEXITSTATUS(status));
  return "the worker process ended";
}

RunRecord WorkerProcess::run(const Suite& suite, const RunSpec& spec) {
  try {
    if (pid_ < 0) start();
  } catch (const std::exception& e) {
    return failed_record(suite, spec, e.what());
  }
  std::string line;
  if (!write_without_sigpipe(to_child_, std::to_string(spec.index) + "\n") || !read_line(from_child_, buffer_, line)) {
    // Closing our ends first: a child still alive sees the end of its input and exits.
    return failed_record(suite, spec, stop_child() + " during this run");
  }
  try {
    RunRecord record = record_from_json(nlohmann::json::parse(line));
    if (record.run_id != spec.id || record.suite_hash != suite.hash)
      throw std::runtime_error("it answered for run " + record.run_id + " of suite " + record.suite_hash);
    return record;
  } catch (const std::exception& e) {
    stop_child(true);  // it does not follow the protocol: do not wait for it to end by itself
    return failed_record(suite, spec, std::string("the worker process gave no record for this run: ") + e.what());
  }
}

}  // namespace sextic::bench
