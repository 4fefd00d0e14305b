#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <variant>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "manifest.hpp"
#include "output_files.hpp"
#include "sextic/optimizers/run.hpp"
#include "view_page.hpp"

namespace sextic::cli {
namespace {

struct PlanArgs {
  std::string config;
  std::string optimizer;
  std::vector<std::string> options;
  std::string seed;  // numbers as text: checked by the config's rules, not wrapped by the parser
  std::string threads;
  std::string out;
  std::string collision;
  std::string max_evaluations;
  std::string max_seconds;
  bool force = false;
  std::string target;
  bool json = false;
};

std::string trajectory_csv(const TrajectoryProblem& problem, std::span<const double> g) {
  const Scenario& s = problem.scenario();
  const std::size_t n = problem.joints();
  const Trajectory trajectory = problem.trajectory(g);
  std::ostringstream csv;
  csv << "t";
  for (const char* kind : {"q", "qd", "qdd"})
    for (std::size_t j = 1; j <= n; ++j) csv << "," << kind << j;
  csv << ",x,y,z\n";
  std::vector<double> q(n), qd(n), qdd(n);
  for (double t : problem.sample_times(g)) {
    trajectory.positions(t, q);
    trajectory.velocities(t, qd);
    trajectory.accelerations(t, qdd);
    const Vec3 tip = s.robot.end_effector(q);
    csv << format_number(t);
    for (const auto* v : {&q, &qd, &qdd})
      for (double x : *v) csv << "," << format_number(x);
    csv << "," << format_number(tip.x()) << "," << format_number(tip.y()) << "," << format_number(tip.z()) << "\n";
  }
  return csv.str();
}

std::string arm_csv(const TrajectoryProblem& problem, std::span<const double> g) {
  const Scenario& s = problem.scenario();
  const Trajectory trajectory = problem.trajectory(g);
  std::vector<double> q(problem.joints());
  std::vector<Vec3> points(s.robot.arm_point_count());
  std::ostringstream csv;
  csv << "t,point,x,y,z\n";
  for (double t : problem.sample_times(g)) {
    trajectory.positions(t, q);
    s.robot.arm_points(q, points);
    for (std::size_t i = 0; i < points.size(); ++i)
      csv << format_number(t) << "," << i << "," << format_number(points[i].x()) << "," << format_number(points[i].y())
          << "," << format_number(points[i].z()) << "\n";
  }
  return csv.str();
}

std::string convergence_csv(const OptimizerResult& r) {
  std::ostringstream csv;
  csv << "evaluations,seconds,best_fitness\n";
  for (const auto& h : r.history)
    csv << h.evaluations << "," << format_number(h.seconds) << "," << format_number(h.best_fitness) << "\n";
  return csv.str();
}

std::string generations_csv(const OptimizerResult& r) {
  std::ostringstream csv;
  csv << "generation,evaluations,best_fitness,mean_fitness,stage\n";
  for (const auto& g : r.generations)
    csv << g.generation << "," << g.evaluations << "," << format_number(g.best_fitness) << ","
        << format_number(g.mean_fitness) << "," << g.stage << "\n";
  return csv.str();
}

RawOptions parse_option_flags(const std::vector<std::string>& flags) {
  RawOptions options;
  for (const auto& flag : flags) {
    const auto eq = flag.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError({}, "--option", "expected NAME=VALUE, got '" + flag + "'");
    // As a duplicated key is in a config: "the last one wins" would hide a typo.
    if (options.count(flag.substr(0, eq)))
      throw InputError({}, "--option", "option '" + flag.substr(0, eq) + "' is given twice");
    options[flag.substr(0, eq)] = RawOption{flag.substr(eq + 1), SourceLocation{"--option", 0, 0}};
  }
  return options;
}

// The best point on one line when it is short (the sextic's G, one per joint); a family's dozens of
// coefficients are summarized, with where to find them.
std::string best_point_line(const std::vector<double>& params, double duration, const std::string& out) {
  constexpr std::size_t kShown = 16;
  if (params.size() <= kShown) return "best G          " + format_vector(params);
  const auto [low, high] = std::minmax_element(params.begin(), params.end());
  std::ostringstream line;
  line << std::setprecision(6) << "best x          " << params.size() << " values in [" << *low << ", " << *high
       << "], T = " << duration << " s; all in "
       << (out.empty() ? std::string("the --json output's params") : out + "/result.json (params)");
  return line.str();
}

void print_summary(const OptimizerResult& r, const TrajectoryProblem& problem, const std::string& out) {
  const Evaluation& e = r.evaluation;
  std::cout << std::fixed << "optimizer       " << r.optimizer << " (seed " << r.seed << ", " << r.threads << " thread"
            << (r.threads == 1 ? "" : "s") << ", checker " << problem.checker().name() << ")\n"
            << "evaluations     " << r.evaluations << " in " << std::setprecision(3) << r.wall_seconds
            << " s, stopped by " << r.stop_reason.name() << "\n";
  if (r.clipped_evaluations > 0)
    std::cout << "outside bounds  " << r.clipped_evaluations
              << " of them asked for a point outside the bounds; each was evaluated at its nearest point within them\n";
  std::cout << best_point_line(r.params, e.duration, out) << "\n"
            << "fitness         " << std::setprecision(5) << e.fitness
            << (e.feasible ? "  (feasible)" : "  (INFEASIBLE)") << "\n"
            << "f_theta         " << std::setprecision(4) << e.f_theta << " rad\n"
            << "f_c             " << std::setprecision(2) << e.f_c << " mm\n"
            << "max |velocity|  " << std::setprecision(5) << e.max_velocity << " rad/s\n"
            << "max |accel.|    " << e.max_acceleration << " rad/s^2\n"
            << "min clearance   " << std::setprecision(2) << e.min_clearance << " mm (checker), " << e.min_distance
            << " mm exact, at the samples\n"
            << "certification   " << certification_statement(problem.scenario(), e) << "\n"
            << "written to      " << out
            << "/{result.json,trajectory.csv,arm.csv,convergence.csv,generations.csv,manifest.json,view.html}\n";
  // The deepest point of the arm inside an obstacle's true shape over the samples, when the
  // checker passed a plan that the exact geometry does not.
  if (e.feasible && problem.scenario().collision_time != CollisionTime::continuous)
    if (const ExactApproach in = exact_closest(problem, r.params).obstacles; in.distance < 0.0) {
      const Obstacle& o = problem.scenario().obstacles[static_cast<std::size_t>(in.obstacle)];
      const char* type = shape_name(o);
      std::cout << std::setprecision(2) << "WARNING         the " << problem.checker().name()
                << " checker passed this plan, but by the exact geometry " << describe_link(problem.scenario(), in.link)
                << " is " << -in.distance << " mm inside obstacle " << in.obstacle << " (" << type
                << ") at t = " << in.time
                << " s; for a plan certified free of contact use collision: fcl with collision_time: continuous "
                   "(configs/paper-certified.yaml)\n";
    }
}

}  // namespace

CommandRunner add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "Solve a scenario with an optimizer and write the result");
  sub->add_option("config", args->config, "Scenario file (YAML)")->required();
  sub->add_option("--optimizer", args->optimizer, "Optimizer name (see 'sextic list'); overrides the config's");
  sub->add_option("--option,-o", args->options, "Optimizer option NAME=VALUE (repeatable), over the config's");
  sub->add_option("--seed", args->seed, "Random seed (default 1)");
  sub->add_option("--threads", args->threads, "Threads for evaluating populations (default: all cores)");
  sub->add_option("--out", args->out, "Output folder (default results/<scenario>/<optimizer>-seed<N>)");
  sub->add_option("--collision", args->collision, "Collision checker to use instead of the config's");
  sub->add_option("--max-evaluations", args->max_evaluations, "Evaluation budget (overrides the config's budget)");
  sub->add_option("--max-seconds", args->max_seconds, "Wall-time budget in seconds");
  sub->add_option("--target", args->target, "Stop once the fitness is at or below this value");
  sub->add_flag("--json", args->json, "Print result.json on stdout instead of the summary");
  sub->add_flag("--force", args->force, "Replace the result files of an earlier run in the output folder");
  return [args]() {
    // Every flag is checked before any work starts.
    const std::uint64_t seed = args->seed.empty() ? 1 : parse_seed(args->seed, "--seed");
    const std::size_t threads = args->threads.empty() ? 0 : parse_threads(args->threads, "--threads");
    const std::int64_t max_evaluations =
        args->max_evaluations.empty()
            ? -1
            : parse_whole(args->max_evaluations, "--max-evaluations", 0, 9'000'000'000'000'000);
    const double max_seconds =
        args->max_seconds.empty() ? -1.0 : parse_non_negative(args->max_seconds, "--max-seconds");
    const RawOptions flag_options = parse_option_flags(args->options);
    const Scenario scenario = load_with_overrides(args->config, args->collision);
    const TrajectoryProblem problem(scenario);
    RunSettings settings;
    settings.optimizer = scenario.optimizer.name;
    settings.options = scenario.optimizer.options;
    settings.where = scenario.optimizer.where;
    if (!args->optimizer.empty() && args->optimizer != scenario.optimizer.name) {
      // The config's options belong to its own optimizer.
      settings.optimizer = args->optimizer;
      settings.options.clear();
      settings.where = SourceLocation{"--optimizer", 0, 0};
    }
    for (auto& [name, raw] : flag_options) settings.options[name] = raw;
    settings.budget = scenario.budget;
    if (max_evaluations >= 0) settings.budget.max_evaluations = max_evaluations;
    if (max_seconds >= 0.0) settings.budget.max_seconds = max_seconds;
    if (!args->target.empty()) settings.budget.target_fitness = parse_vector(args->target, 1, "--target").front();
    settings.seed = seed;
    settings.threads = threads;
    // A start or goal pose in collision makes every trajectory collide: say so before searching.
    if (const auto blocked = problem.endpoint_collision())
      throw InputError(blocked->field == "motion.start" ? scenario.start_where : scenario.goal_where, blocked->field,
                       blocked->message);

    {  // The optimizer's name and options are checked before the output folder, as before any work.
      (void)find_optimizer(settings.optimizer, settings.where).build(settings.options, "optimizer.options");
    }
    // An unnamed scenario is named by its file's stem, as in bench (docs/config.md).
    const std::string scenario_name =
        !scenario.name.empty() ? scenario.name : std::filesystem::path(args->config).stem().string();
    const std::string out = !args->out.empty() ? args->out
                                               : "results/" + scenario_name + "/" + settings.optimizer + "-seed" +
                                                     std::to_string(settings.seed);
    // As bench refuses a folder with runs in it: an earlier result is replaced only when asked.
    if (!args->force && std::filesystem::exists(std::filesystem::path(out) / "result.json"))
      throw InputError({out, 0, 0}, "--out",
                       "already holds a result (result.json); pass --force to replace it, or choose another --out");

    const SignalStop signals;
    settings.stop = signals.flag();
    const OptimizerResult result = run_optimizer(problem, settings);
    const WritingFiles writing;  // a finished run is written whole, even after a stop signal
    nlohmann::json j = to_json(result, problem);
    {
      std::ifstream in(args->config);
      std::ostringstream text;
      text << in.rdbuf();
      // Absolute, so that `sextic view` finds the files the config names (its scene, its URDF) from
      // any directory, wherever the result folder is moved.
      std::error_code ec;
      const std::filesystem::path absolute = std::filesystem::absolute(args->config, ec).lexically_normal();
      j["config"] = {{"path", ec ? args->config : absolute.string()}, {"given", args->config}, {"text", text.str()}};
    }
    OutputSet files(out);
    files.add("result.json", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    files.add("trajectory.csv", trajectory_csv(problem, result.params));
    files.add("arm.csv", arm_csv(problem, result.params));
    files.add("convergence.csv", convergence_csv(result));
    files.add("generations.csv", generations_csv(result));
    files.add("manifest.json", manifest_json().dump(2) + "\n");
    files.add("view.html", view_html(view_data(problem, j)));
    for (const auto& [name, content] : result.files) files.add(name, content);
    files.commit();
    if (args->json)
      std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    else
      print_summary(result, problem, out);
    if (result.stop_reason.cause == StopCause::interrupted) {
      std::cerr << "sextic: interrupted after " << result.evaluations
                << " evaluations; the best trajectory found so far is in " << out
                << " (stop_reason \"interrupted\"); run again to search in full\n";
      return signals.exit_code();
    }
    return 0;
  };
}

}  // namespace sextic::cli
