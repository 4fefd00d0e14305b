#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "sextic/collision/checker.hpp"
#include "sextic/optimizers/optimizer.hpp"

namespace sextic::cli {
namespace {

void print_options(const std::vector<OptionSpec>& options) {
  for (const auto& o : options) {
    std::cout << "      " << o.name << " (" << to_string(o.type) << ", default " << to_string(o.default_value) << ")";
    if (!o.choices.empty()) {
      std::cout << " one of:";
      for (const auto& c : o.choices) std::cout << " " << c;
    }
    std::cout << "\n        " << o.description << "\n";
  }
}

}  // namespace

CommandRunner add_list_command(CLI::App& app) {
  app.add_subcommand("list", "List every registered optimizer and collision checker with its options");
  return []() {
    std::cout << "optimizers:\n";
    for (const auto& entry : OptimizerRegistry::instance().entries()) {
      std::cout << "  " << entry.name << "\n      " << entry.description << "\n";
      print_options(entry.options);
    }
    std::cout << "\ncollision checkers:\n";
    for (const auto& entry : CheckerRegistry::instance().entries()) {
      std::cout << "  " << entry.name << "\n      " << entry.description << "\n";
      print_options(entry.options);
    }
    return 0;
  };
}

}  // namespace sextic::cli
