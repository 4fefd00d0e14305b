#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace sextic::cli {
namespace {

struct EvaluateArgs {
  std::string config;
  std::string params;
  std::string collision;
  bool json = false;
  int repeat = 0;
};

// The median wall time of one fitness() call (the optimizers' hot path, with its early exits)
// over `repeat` calls, each timed alone.
double seconds_per_evaluation(const TrajectoryProblem& problem, std::span<const double> g, int repeat) {
  std::vector<double> seconds(static_cast<std::size_t>(repeat));
  double sink = 0.0;
  for (double& s : seconds) {
    const auto start = std::chrono::steady_clock::now();
    sink += problem.fitness(g);
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (!std::isfinite(sink)) std::cerr << "";  // keeps the calls from being optimized away
  const auto middle = seconds.begin() + static_cast<long>(seconds.size() / 2);
  std::nth_element(seconds.begin(), middle, seconds.end());
  return *middle;
}

void print_report(const TrajectoryProblem& problem, const Evaluation& e) {
  const Scenario& s = problem.scenario();
  auto limit_text = [](bool ok) { return ok ? "within limit" : "LIMIT EXCEEDED"; };
  std::cout << std::fixed;
  std::cout << "scenario        " << (s.name.empty() ? "(unnamed)" : s.name) << " (" << s.source << ")\n"
            << "checker         " << problem.checker().name() << ", " << s.samples << " samples on [0, " << e.duration
            << "] s\n"
            << "G               " << format_vector(e.params) << "\n"
            << std::setprecision(5) << "fitness         " << e.fitness
            << (e.feasible ? "  (feasible)" : "  (infeasible)") << "\n"
            << "f_theta         " << std::setprecision(4) << e.f_theta << " rad\n"
            << "f_c             " << std::setprecision(2) << e.f_c << " mm\n"
            << "max |velocity|  " << std::setprecision(5) << e.max_velocity << " rad/s, "
            << limit_text(e.within_velocity_limit) << "\n"
            << "max |accel.|    " << e.max_acceleration << " rad/s^2, " << limit_text(e.within_acceleration_limit)
            << "\n";
  if (!s.jerk_limit.empty())
    std::cout << "max |jerk|      " << e.max_jerk << " rad/s^3, " << limit_text(e.within_jerk_limit) << "\n";
  if (std::any_of(s.robot.joint_limits().begin(), s.robot.joint_limits().end(),
                  [](const auto& l) { return l.has_value(); })) {
    // Which joints leave their limit, and by how much (over [0, T], exact on the polynomials).
    std::cout << "position        " << limit_text(e.within_position_limit);
    if (s.position_limits == PositionLimits::ends) std::cout << " (not required: limits.position is ends)";
    for (const std::size_t j : e.position_limit_joints) {
      const JointLimit& l = *s.robot.joint_limits()[j];
      std::cout << "; joint " << j + 1 << " spans [" << std::setprecision(4) << e.min_position_per_joint[j] << ", "
                << e.max_position_per_joint[j] << "] rad, limit [" << l.lower << ", " << l.upper << "]";
    }
    std::cout << "\n";
  }
  if (e.first_collision) {
    std::cout << "collision       yes, first at t = " << std::setprecision(2) << e.first_collision->time << " s, "
              << describe_link(s, e.first_collision->link)
              << (e.first_collision->obstacle >= 0
                      ? ", obstacle " + std::to_string(e.first_collision->obstacle)
                      : " with " + describe_link(s, e.first_collision->other_link) + " (self-collision)")
              << "\n";
  } else {
    std::cout << "collision       none at the samples\n";
  }
  if (std::isfinite(e.min_clearance))
    std::cout << "min clearance   " << std::setprecision(2) << e.min_clearance << " mm at t = " << e.min_clearance_time
              << " s, " << describe_link(s, e.min_clearance_link)
              << (e.min_clearance_other_link >= 0
                      ? " with " + describe_link(s, e.min_clearance_other_link) + " (self-collision)"
                      : std::string())
              << "\n";
  else
    std::cout << "min clearance   no obstacles\n";
  const Certification& c = e.certification;
  // The same sentence as plan's summary and result.json's certification.statement.
  std::cout << "certification   " << certification_statement(s, e) << "\n";
  if (c.note.empty()) {  // it did not give up: how it checked
    std::cout << "continuous      " << c.steps << " checks";
    if (std::isfinite(c.min_clearance))
      std::cout << "; min clearance " << std::setprecision(2) << c.min_clearance
                << " mm at t = " << std::setprecision(3) << c.min_clearance_time << " s";
    std::cout << "\n";
  }
  if (std::isfinite(e.min_distance))
    std::cout << "exact distance  " << std::setprecision(2) << e.min_distance
              << (s.self_pairs.empty()
                      ? " mm (links to the obstacles' true shapes, at the samples)\n"
                      : " mm (links to the obstacles' true shapes and to each other, at the samples)\n");
}

}  // namespace

CommandRunner add_evaluate_command(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* sub = app.add_subcommand("evaluate", "Evaluate one G vector on a scenario: every metric and the fitness");
  sub->add_option("config", args->config, "Scenario file (YAML)")->required();
  sub->add_option("--params,-p", args->params,
                  "The decision vector, comma-separated (expressions allowed): G, one per joint, for the sextic; k "
                  "coefficients per joint, joint by joint, then T with a free duration, for the families")
      ->required();
  sub->add_option("--collision", args->collision, "Collision checker to use instead of the config's");
  sub->add_flag("--json", args->json, "Print one JSON object instead of the report");
  sub->add_option("--repeat", args->repeat,
                  "Also time the fitness N times and report the median as seconds_per_evaluation")
      ->check(CLI::Range(1, 100000000));
  return [args]() {
    const TrajectoryProblem problem(load_with_overrides(args->config, args->collision));
    const std::vector<double> g =
        parse_vector(args->params, problem.dimension(), "--params", problem.parameterization().layout());
    Evaluation e;
    try {
      e = problem.evaluate(g);
    } catch (const std::invalid_argument& error) {  // G outside the range where the arithmetic is valid
      throw InputError({}, "--params", error.what());
    }
    const double seconds = args->repeat > 0 ? seconds_per_evaluation(problem, g, args->repeat) : 0.0;
    if (args->json) {
      nlohmann::json j = to_json(e, problem.scenario());
      j["scenario"] = problem.scenario().name;
      j["config"] = args->config;
      j["checker"] = std::string(problem.checker().name());
      if (args->repeat > 0) {
        j["seconds_per_evaluation"] = seconds;
        j["repeat"] = args->repeat;
      }
      std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
      print_report(problem, e);
      if (args->repeat > 0)
        std::cout << "time            " << std::setprecision(3) << seconds * 1e6
                  << " us per fitness evaluation (median of " << args->repeat << ")\n";
    }
    return 0;
  };
}

}  // namespace sextic::cli
