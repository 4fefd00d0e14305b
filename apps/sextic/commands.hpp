#pragma once
// Each sub-command adds itself to the CLI11 app and returns the function that runs it once the
// command line has been parsed.

#include <functional>

#include <CLI/CLI.hpp>

namespace sextic::cli {

using CommandRunner = std::function<int()>;

CommandRunner add_evaluate_command(CLI::App& app);
CommandRunner add_list_command(CLI::App& app);
CommandRunner add_plan_command(CLI::App& app);
CommandRunner add_bench_command(CLI::App& app);
CommandRunner add_scenarios_command(CLI::App& app);
CommandRunner add_view_command(CLI::App& app);
CommandRunner add_robot_command(CLI::App& app);
CommandRunner add_fk_command(CLI::App& app);

}  // namespace sextic::cli
