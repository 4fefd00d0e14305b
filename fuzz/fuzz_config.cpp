// libFuzzer target: any bytes as a scenario file. Bad input must end in an InputError, never a
// crash, a hang, undefined behaviour or another exception.

#include <cstdint>
#include <string>
#include <vector>

#include "sextic/backends.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sextic::register_backends();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sextic::Scenario scenario = sextic::parse_scenario(text, "fuzz.yaml");
    if (scenario.samples > 2000) return 0;  // valid, but slow to evaluate; nothing new to find there
    const sextic::TrajectoryProblem problem(std::move(scenario));
    const std::vector<double> g(problem.dimension(), 0.0);
    (void)problem.fitness(g);
    (void)problem.evaluate(g);
  } catch (const sextic::InputError&) {}
  return 0;
}
