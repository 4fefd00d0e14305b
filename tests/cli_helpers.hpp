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
#include <sys/wait.h>

namespace sextic_test {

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
      std::string(SEXTIC_BINARY) + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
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
