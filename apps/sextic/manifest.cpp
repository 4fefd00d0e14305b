#include "manifest.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <string>
#include <sys/utsname.h>
#include <thread>

#include "build_info.hpp"
#include "output_files.hpp"
#include "sextic/backends.hpp"
#include "sextic/support/instruction_set.hpp"

namespace sextic::cli {
namespace {

// An optional back end's version, or "not built" when this build of Sextic left it out.
std::string backend_version(const std::string& name, const char* version) {
  const auto built = built_backends();
  if (std::find(built.begin(), built.end(), name) == built.end()) return "not built";
  return *version ? version : "unknown";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

std::string os_release() {
  std::ifstream in("/etc/os-release");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      std::string value = line.substr(12);
      if (value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
      return value;
    }
  return "unknown";
}

std::string known_or(const char* text, const char* fallback) { return *text ? text : fallback; }

std::vector<std::string>& command_line() {
  static std::vector<std::string> words;
  return words;
}

}  // namespace

void set_command_line(int argc, char** argv) { command_line().assign(argv, argv + argc); }

nlohmann::json manifest_json() {
  utsname uts{};
  ::uname(&uts);
  nlohmann::json sets = nlohmann::json::array();
  for (const auto set : supported_instruction_sets()) sets.push_back(instruction_set_name(set));
  const std::string_view forced = instruction_set_variable();
  return {
      {"sextic",
       {{"version", build_info::version},
        {"git_commit", known_or(build_info::git_commit, "unknown")},
        {"git_dirty", std::string(build_info::git_dirty) == "1"},
        {"commit_recorded", "when the build was configured"}}},
      {"command", command_line()},
      {"build",
       {{"type", build_info::build_type},
        {"compiler", build_info::compiler},
        {"compiler_path", build_info::compiler_path},
        {"flags", build_info::cxx_flags}}},
      {"instruction_set",
       {{"name", instruction_set_name(instruction_set())},
        {"forced_by", forced.empty() ? nlohmann::json(nullptr) : nlohmann::json(std::string(forced))},
        {"supported", sets}}},
      {"libraries",
       {{"nlopt", backend_version("nlopt", build_info::nlopt)},
        {"ipopt", backend_version("ipopt", build_info::ipopt)},
        {"fcl", backend_version("fcl", build_info::fcl)},
        {"yaml-cpp", known_or(build_info::yaml_cpp, "unknown")},
        {"eigen", known_or(build_info::eigen, "unknown")},
        {"nlohmann_json", known_or(build_info::nlohmann_json, "unknown")},
        {"pagmo", backend_version("pagmo", build_info::pagmo)}}},
      {"machine",
       {{"cpu", cpu_model()},
        {"hardware_threads", std::thread::hardware_concurrency()},
        {"os", os_release()},
        {"kernel", std::string(uts.sysname) + " " + uts.release},
        {"architecture", uts.machine}}},
  };
}

}  // namespace sextic::cli

namespace sextic::cli {

void write_manifest(const std::filesystem::path& dir, nlohmann::json manifest) {
  const auto path = dir / "manifest.json";
  if (std::ifstream in{path}) {
    auto old = nlohmann::json::parse(in, nullptr, false);
    if (old.is_object()) {
      nlohmann::json previous = old.contains("previous") ? old["previous"] : nlohmann::json::array();
      old.erase("previous");
      // Only a different build, machine or kinematics version is worth keeping.
      nlohmann::json a = old, b = manifest;
      a.erase("command");
      b.erase("command");
      if (a != b) previous.push_back(old);
      if (!previous.empty()) manifest["previous"] = previous;
    }
  }
  OutputSet files(dir);
  files.add("manifest.json", manifest.dump(2) + "\n");
  files.commit();
}

}  // namespace sextic::cli
