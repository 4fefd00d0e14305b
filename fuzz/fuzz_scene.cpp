// libFuzzer target: any bytes as a MoveIt .scene file. Bad input must end in an InputError, never a
// crash, a hang, undefined behaviour or another exception; what parses is placed in the paper
// scenario and evaluated with both checkers' code paths (the superquadric and, when built, FCL).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sextic/backends.hpp"
#include "sextic/config/moveit_scene.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "sextic/problem/trajectory_problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sextic::register_backends();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<sextic::Obstacle> obstacles = sextic::parse_moveit_scene(text, "fuzz.scene");
    if (obstacles.size() > 64) return 0;  // valid, but slow to evaluate; nothing new to find there
    sextic::Scenario scenario = sextic::paper_scenario();
    scenario.obstacles = std::move(obstacles);
    const std::vector<double> g(6, 0.0);
    for (const char* checker : {"superquadric", "fcl"}) {
      if (!sextic::CheckerRegistry::instance().find(checker)) continue;
      scenario.collision = checker;
      const sextic::TrajectoryProblem problem(scenario);
      (void)problem.fitness(g);
      (void)problem.evaluate(g);
    }
  } catch (const sextic::InputError&) {}
  return 0;
}
