// Solves a scenario with the out-of-tree random_search solver, optionally with the out-of-tree
// bounding_spheres checker:
//   random_search_example CONFIG [SEED] [MAX_EVALUATIONS] [CHECKER]

#include <cstdlib>
#include <iostream>
#include <string>

#include <sextic/optimizers/optimizer.hpp>
#include <sextic/problem/trajectory_problem.hpp>
#include "sextic/config/scenario_reader.hpp"
#include "sextic/optimizers/run.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: random_search_example CONFIG [SEED] [MAX_EVALUATIONS] [CHECKER]\n";
    return 2;
  }
  try {
    sextic::Scenario scenario = sextic::load_scenario(argv[1]);
    if (argc > 4) scenario.collision = argv[4];
    const sextic::TrajectoryProblem problem(scenario);
    sextic::RunSettings settings;
    settings.optimizer = "random_search";
    settings.seed = argc > 2 ? std::stoull(argv[2]) : 1;
    settings.budget.max_evaluations = argc > 3 ? std::stoll(argv[3]) : 2000;
    const sextic::OptimizerResult result = sextic::run_optimizer(problem, settings);
    std::cout << "optimizer: " << result.optimizer << "\n"
              << "checker: " << problem.checker().name() << "\n"
              << "evaluations: " << result.evaluations << "\n"
              << "stop_reason: " << result.stop_reason.name() << "\n"
              << "feasible: " << (result.evaluation.feasible ? "true" : "false") << "\n"
              << "fitness: " << result.evaluation.fitness << "\n";
    return 0;
  } catch (const sextic::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
