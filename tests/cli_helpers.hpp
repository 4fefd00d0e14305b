#pragma once
// Runs the built `sextic` binary and captures its exit code and output, for end-to-end tests.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/wait.h>

#include "sextic/backends.hpp"

// AddressSanitizer's runtime, when the build links it (a weak reference: null without it). The test
// code is compiled without instrumentation even in the sanitizer build, so this is asked at run time.
extern "C" void __asan_init() __attribute__((weak));

namespace sextic_test {

// Whether this executable (and the tool built beside it) runs under AddressSanitizer.
inline bool under_asan() { return __asan_init != nullptr; }

// The `sextic` binary of this build: the one beside the test executable (both are in bin/). Found
// at run time, so that the test objects do not depend on the build folder and one compile serves the
// full build and the core-only check.
inline const std::string& sextic_binary() {
  static const std::string path = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "sextic").string();
  return path;
}

// Whether this build has the optional back end `name` ("nlopt", "ipopt", "pagmo", "fcl", "urdf"):
// tests that need one by name ask at run time, so that the core-only check (every back end OFF)
// runs the same test objects.
inline bool has_backend(std::string_view name) {
  for (const std::string& b : sextic::built_backends())
    if (b == name) return true;
  return false;
}

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sextic_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline RunResult run_sextic(const std::string& args) {
  static int counter = 0;
  const auto dir = temp_dir("run" + std::to_string(counter++));
  const std::string command =
      sextic_binary() + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(dir / "out");
  r.err = read_file(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

// 1-based line of the first occurrence of `needle` in `text` (0 when absent).
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

inline std::string paper_yaml() { return read_file(std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml"); }

// The paper config with the first `from` replaced by `to`; throws if `from` is not there.
inline std::string edited_paper(const std::string& from, const std::string& to) {
  std::string text = paper_yaml();
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("edited_paper: '" + from + "' is not in configs/paper.yaml");
  text.replace(at, from.size(), to);
  return text;
}

}  // namespace sextic_test
