#pragma once
// Pieces shared by the sub-commands of the `sextic` tool.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sextic/problem/trajectory_problem.hpp"

namespace sextic::cli {

// Exit codes: 0 success, 2 bad input (with one clear message), 1 anything unexpected.
inline constexpr int kExitInputError = 2;
inline constexpr int kExitFailure = 1;

// Loads CONFIG and applies a `--collision` override (empty = keep the config's).
Scenario load_with_overrides(const std::string& config_path, const std::string& collision);

// Parses "g1,g2,..." (numbers or expressions) into exactly `expected` values; errors name `flag`.
// `layout` says what the values are, for the error message.
std::vector<double> parse_vector(const std::string& text, std::size_t expected, const std::string& flag,
                                 const std::string& layout = {});

// A short human name for segment `link` of the robot's arm polyline, e.g. "link 3 (frame 3 -> 4)".
std::string describe_link(const Scenario& scenario, int link);

std::string format_vector(const std::vector<double>& values);

// Command-line numbers, checked by the same rules as the config's fields (exit 2 otherwise).
// A whole number in [minimum, maximum] (expressions allowed, as in a config).
std::int64_t parse_whole(const std::string& text, const std::string& flag, std::int64_t minimum, std::int64_t maximum);
// A finite number >= 0.
double parse_non_negative(const std::string& text, const std::string& flag);
// A seed: decimal digits only, 0 to 2^64-1.
std::uint64_t parse_seed(const std::string& text, const std::string& flag);
// A thread count: 0 (all cores) to ThreadPool::kMaxThreads.
std::size_t parse_threads(const std::string& text, const std::string& flag);

// While alive, SIGINT and SIGTERM set a flag instead of ending the process (a second signal ends it
// at once), so a long command can stop cleanly and save what it finished.
class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  const std::atomic<bool>* flag() const noexcept;
  bool stopped() const noexcept;
  int exit_code() const noexcept;  // 128 + the signal
};
// After a stop signal, a stage that does not stop within 0.8 s ends the process (exit 128 +
// signal), except while a WritingFiles is alive: result files being renamed into place are
// finished first.
class WritingFiles {
 public:
  WritingFiles() noexcept;
  ~WritingFiles();
  WritingFiles(const WritingFiles&) = delete;
  WritingFiles& operator=(const WritingFiles&) = delete;
};

}  // namespace sextic::cli
