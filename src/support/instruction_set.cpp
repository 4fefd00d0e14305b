#include "sextic/support/instruction_set.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <string>

#include "sextic/support/error.hpp"
#include "support/vector_versions.hpp"

namespace sextic {

std::string_view instruction_set_variable() {
  for (const char* name : {"SEXTIC_INSTRUCTION_SET", "SEXTIC_KINEMATICS"})
    if (const char* value = std::getenv(name); value && *value) return name;
  return {};
}

std::string_view instruction_set_name(InstructionSet path) {
  switch (path) {
    case InstructionSet::avx512: return "avx512";
    case InstructionSet::avx2: return "avx2";
    case InstructionSet::baseline: break;
  }
  return "baseline";
}

std::vector<InstructionSet> supported_instruction_sets() {
  std::vector<InstructionSet> paths{InstructionSet::baseline};
#if SEXTIC_VECTOR_VERSIONS
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v3")) paths.push_back(InstructionSet::avx2);
  if (__builtin_cpu_supports("x86-64-v4")) paths.push_back(InstructionSet::avx512);
#endif
  return paths;
}

namespace {
InstructionSet choose_instruction_set() {
  const auto supported = supported_instruction_sets();
  const std::string_view variable = instruction_set_variable();
  if (variable.empty()) return supported.back();
  const char* forced = std::getenv(std::string(variable).c_str());
  std::string names;
  for (const auto path : supported) {
    if (instruction_set_name(path) == forced) return path;
    names += (names.empty() ? "" : ", ") + std::string(instruction_set_name(path));
  }
  const std::string_view all[] = {"baseline", "avx2", "avx512"};
  const bool known = std::find(std::begin(all), std::end(all), std::string_view(forced)) != std::end(all);
  throw InputError({}, std::string(variable),
                   "'" + std::string(forced) +
                       (known ? "' is not supported by this CPU or build" : "' is not an instruction set") +
                       "; choose one of " + names);
}
}  // namespace

InstructionSet instruction_set() {
  static const InstructionSet path = choose_instruction_set();
  return path;
}

}  // namespace sextic
