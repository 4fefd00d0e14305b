// sextic: plan obstacle-avoiding joint trajectories and compare optimizers on them.

#include <exception>
#include <iostream>
#include <map>
#include <system_error>

#include "cli_common.hpp"
#include "commands.hpp"
#include "manifest.hpp"
#include "sextic/backends.hpp"
#include "sextic/support/instruction_set.hpp"

int main(int argc, char** argv) {
  using namespace sextic::cli;
  sextic::register_backends();
  set_command_line(argc, argv);
  CLI::App app{"Sextic: obstacle-avoiding sextic joint trajectories for robot arms, solved by any optimizer"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sextic 0.1.0");
  std::map<const CLI::App*, CommandRunner> runners;
  auto add = [&](CommandRunner runner) { runners[app.get_subcommands({}).back()] = std::move(runner); };
  add(add_evaluate_command(app));
  add(add_plan_command(app));
  add(add_bench_command(app));
  add(add_scenarios_command(app));
  add(add_view_command(app));
  add(add_robot_command(app));
  add(add_fk_command(app));
  add(add_list_command(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sextic: " << e.what() << "\n(run 'sextic --help' for usage)\n";
    return kExitInputError;
  }
  try {
    sextic::instruction_set();  // a bad SEXTIC_KINEMATICS is reported before any work
    for (const auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const sextic::InputError& e) {
    std::cerr << "sextic: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::system_error& e) {
    // The system refused a resource (a thread, memory): not a bug, and nothing was written.
    std::cerr << "sextic: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "sextic: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitFailure;
}
