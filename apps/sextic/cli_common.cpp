#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sys/time.h>
#include <unistd.h>
#include <iomanip>
#include <sstream>

#include "sextic/support/expression.hpp"
#include "sextic/support/thread_pool.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace sextic::cli {

Scenario load_with_overrides(const std::string& config_path, const std::string& collision) {
  Scenario scenario = load_scenario(config_path);
  // An unnamed scenario is named by its file's stem, as bench names it (docs/config.md): in the
  // default output folder, the summary and result.json alike.
  if (scenario.name.empty()) scenario.name = std::filesystem::path(config_path).stem().string();
  if (!collision.empty()) {
    scenario.collision = collision;
    scenario.collision_options.clear();
    scenario.collision_where = SourceLocation{};
  }
  return scenario;
}

std::vector<double> parse_vector(const std::string& text, std::size_t expected, const std::string& flag,
                                 const std::string& layout) {
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      values.push_back(evaluate_expression(item));
    } catch (const std::invalid_argument& e) {
      throw InputError({}, flag, "value " + std::to_string(values.size() + 1) + ": " + e.what());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != expected)
    throw InputError({}, flag,
                     "expected " + std::to_string(expected) + " comma-separated values" +
                         (layout.empty() ? "" : " (" + layout + ")") + ", got " + std::to_string(values.size()));
  return values;
}

std::string describe_link(const Scenario& s, int link) {
  if (link < 0) return "none";
  if (!s.capsules.empty()) {
    const std::size_t i = static_cast<std::size_t>(link);
    return "capsule " + std::to_string(link) + (i < s.capsules.size() ? " (" + s.capsules[i].link + ")" : "");
  }
  const auto& frames = s.robot.arm_frames();
  const std::size_t i = static_cast<std::size_t>(link);
  const std::size_t from = i == 0 ? 0 : frames.at(i - 1);
  const std::size_t to = frames.at(i);
  return "link " + std::to_string(link) + " (frame " + std::to_string(from) + " -> " + std::to_string(to) + ")";
}

namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_writing{0};

void arm_watchdog(long microseconds) {
  itimerval timer{};
  timer.it_value.tv_sec = microseconds / 1'000'000;
  timer.it_value.tv_usec = microseconds % 1'000'000;
  setitimer(ITIMER_REAL, &timer, nullptr);
}

// The stage that got the signal did not stop in time (setting up threads, one long evaluation):
// end the process now, unless result files are being put in place, which takes moments.
extern "C" void on_watchdog(int) {
  if (g_writing.load() > 0) {
    arm_watchdog(50'000);
    return;
  }
  static const char message[] =
      "sextic: stopped by a signal before the current stage finished; nothing more was written\n";
  (void)!::write(STDERR_FILENO, message, sizeof message - 1);
  ::_exit(128 + g_signal.load());
}

extern "C" void on_stop_signal(int signal) {
  g_signal = signal;
  g_stop = true;
  std::signal(signal, SIG_DFL);  // a second one ends the process at once
  arm_watchdog(800'000);         // every command ends within a second of the signal
}
}  // namespace

SignalStop::SignalStop() {
  g_stop = false;
  g_signal = 0;
  std::signal(SIGALRM, on_watchdog);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}
SignalStop::~SignalStop() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  // A signal during the run: the watchdog stays armed, so writing what was finished and exiting
  // must happen within its second too.
}

WritingFiles::WritingFiles() noexcept { g_writing.fetch_add(1); }
WritingFiles::~WritingFiles() { g_writing.fetch_sub(1); }
const std::atomic<bool>* SignalStop::flag() const noexcept { return &g_stop; }
bool SignalStop::stopped() const noexcept { return g_stop.load(); }
int SignalStop::exit_code() const noexcept { return 128 + (g_signal.load() ? g_signal.load() : SIGINT); }

std::int64_t parse_whole(const std::string& text, const std::string& flag, std::int64_t minimum, std::int64_t maximum) {
  double value = 0.0;
  try {
    value = evaluate_expression(text);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, flag, std::string("expected a whole number: ") + e.what());
  }
  if (value != std::floor(value) || std::abs(value) > 9.0e15)
    throw InputError({}, flag, "expected a whole number, got " + text);
  if (value < static_cast<double>(minimum) || value > static_cast<double>(maximum))
    throw InputError({}, flag,
                     "must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " + text);
  return static_cast<std::int64_t>(value);
}

double parse_non_negative(const std::string& text, const std::string& flag) {
  double value = 0.0;
  try {
    value = evaluate_expression(text);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, flag, std::string("expected a number or expression: ") + e.what());
  }
  if (value < 0.0) throw InputError({}, flag, "must not be negative, got " + text);
  return value;
}

std::uint64_t parse_seed(const std::string& text, const std::string& flag) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ptr != end)
    throw InputError({}, flag, "expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  if (ec == std::errc::result_out_of_range)
    throw InputError({}, flag, "at most 18446744073709551615 (2^64-1), got " + text);
  return value;
}

std::size_t parse_threads(const std::string& text, const std::string& flag) {
  return static_cast<std::size_t>(parse_whole(text, flag, 0, static_cast<std::int64_t>(ThreadPool::kMaxThreads)));
}

std::string format_vector(const std::vector<double>& values) {
  std::ostringstream out;
  out << "[";
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << std::setprecision(6) << values[i];
  out << "]";
  return out.str();
}

}  // namespace sextic::cli
