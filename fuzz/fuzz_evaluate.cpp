// libFuzzer target: arbitrary G (any bit pattern, so NaN, infinities, huge and tiny values) on the
// paper scenario with each checker, through every form of the problem. Non-finite G must be
// rejected with std::invalid_argument; anything else must evaluate without crashing.

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sextic/backends.hpp"
#include "sextic/forms/penalty_form.hpp"
#include "sextic/forms/sample_constraints_form.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace {
const sextic::TrajectoryProblem& problem(int which) {
  static const auto make = [](const char* checker, bool crowded) {
    sextic::Scenario s = sextic::paper_scenario();
    s.collision = checker;
    // Enough obstacles for the broadphase tree: spheres near the arm's path and far from it.
    if (crowded)
      for (int i = 0; i < 40; ++i)
        s.obstacles.push_back(
            sextic::Sphere{sextic::Vec3(-600.0 + 60.0 * i, 300.0 * (i % 3) - 300.0, 100.0 * (i % 5)), 30.0});
    return std::make_unique<sextic::TrajectoryProblem>(s);
  };
  static const auto superquadric = make("superquadric", false);
  static const auto fcl = make("fcl", false);
  static const auto crowded_superquadric = make("superquadric", true);
  static const auto crowded_fcl = make("fcl", true);
  switch (which & 3) {
    case 0: return *superquadric;
    case 1: return *fcl;
    case 2: return *crowded_superquadric;
    default: return *crowded_fcl;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sextic::register_backends();
  if (size < 1 + 6 * sizeof(double)) return 0;
  std::vector<double> g(6);
  std::memcpy(g.data(), data + 1, 6 * sizeof(double));
  const sextic::TrajectoryProblem& p = problem(data[0] & 3);
  try {
    (void)p.fitness(g);
    const sextic::Evaluation e = p.evaluate(g);
    if (e.fitness != e.fitness) __builtin_trap();  // a NaN fitness must never come out
    std::vector<double> c(p.constraint_count()), grad(6);
    double fitness = 0.0;
    (void)p.constraints(g, c, {}, &fitness);
    // The smooth forms, as the gradient solvers see them (a fresh objective: no best point yet, so
    // a bad G reaches the problem's own check).
    sextic::ThreadPool pool(1);
    sextic::Objective objective(p, sextic::Budget{}, pool);
    (void)sextic::PenaltyForm(objective, sextic::PenaltySettings{}).value(g, grad);
    sextic::SampleConstraintsForm sampled(objective, sextic::SampleConstraintSettings{});
    std::vector<double> values(sampled.constraint_count()), jacobian(values.size() * 6);
    (void)sampled.evaluate(g, values, jacobian, grad);
  } catch (const std::invalid_argument&) {}
  return 0;
}
