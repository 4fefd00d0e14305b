#include <filesystem>
#include <iostream>
#include <memory>
#include <algorithm>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "output_files.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/bench/robot_scene_generator.hpp"
#include "sextic/config/motionbenchmaker.hpp"
#include "sextic/support/error.hpp"

namespace sextic::cli {
namespace {

struct GenerateArgs {
  std::string count, seed, search_evaluations, threads;
  std::string out;  // default configs/generated, or configs/robot-scenes with --robot and --scene
  std::string robot, scene, library = "configs";
  std::string geometry;  // polyline (default) or capsules, with --robot
};

// The search takes minutes; an output folder that cannot be made is found out before it starts.
void check_output_folder(const std::filesystem::path& out) {
  std::error_code ec;
  std::filesystem::path existing = out;
  while (!existing.empty() && !std::filesystem::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!std::filesystem::is_directory(existing, ec))
    throw InputError(
        {existing.string(), 0, 0}, "--out",
        existing == out ? "is a file, not a folder" : "is a file, so the folder " + out.string() + " cannot be made");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError({existing.string(), 0, 0}, "--out", "the folder is not writable");
}

// --robot R --scene S: problems for a shipped robot in a shipped scene (docs/robots.md).
int run_robot_scene(const GenerateArgs& args) {
  bench::RobotSceneSettings settings;
  if (args.robot.empty()) throw InputError({}, "--robot", "--scene needs --robot (one of: ur5e, panda, iiwa7)");
  if (args.scene.empty())
    throw InputError({}, "--scene", "--robot needs --scene (one of: table, shelf, bookshelf, bin, cage)");
  settings.robot = args.robot;
  settings.scene = args.scene;
  if (!args.count.empty()) settings.count = static_cast<std::size_t>(parse_whole(args.count, "--count", 1, 99));
  if (!args.seed.empty()) settings.seed = parse_seed(args.seed, "--seed");
  if (!args.search_evaluations.empty())
    settings.search_evaluations = parse_whole(args.search_evaluations, "--search-evaluations", 100, 100'000'000);
  if (!args.threads.empty()) settings.threads = parse_threads(args.threads, "--threads");
  settings.library = args.library;
  if (!args.geometry.empty()) {
    if (args.geometry != "polyline" && args.geometry != "capsules")
      throw InputError({}, "--geometry", "'" + args.geometry + "' is not one of: polyline, capsules");
    settings.capsules = args.geometry == "capsules";
  }
  settings.out = args.out.empty() ? "configs/robot-scenes" : args.out;
  // The names and the shipped files are checked (by a run of zero problems) before the output
  // folder and the search.
  {
    bench::RobotSceneSettings check = settings;
    check.count = 0;
    (void)bench::generate_robot_scene_scenarios(check);
  }
  check_output_folder(settings.out);
  const auto scenarios =
      bench::generate_robot_scene_scenarios(settings, [](const std::string& line) { std::cerr << line << "\n"; });
  OutputSet files(settings.out);
  for (const auto& s : scenarios) files.add(s.name + ".yaml", s.yaml);
  files.commit();
  std::cout << "wrote " << scenarios.size() << " scenarios to " << settings.out.string() << "\n";
  return 0;
}

struct ImportArgs {
  std::string set_dir, urdf, srdf, base, tip, out, acceleration, control_points;
};

// `sextic scenarios import motionbenchmaker SET_DIR ...` (docs/motionbenchmaker.md).
int run_import(const ImportArgs& args) {
  MbmImportSettings settings;
  settings.set_dir = args.set_dir;
  settings.urdf = args.urdf;
  settings.srdf = args.srdf;
  settings.base_link = args.base;
  settings.tip_link = args.tip;
  settings.out = args.out;
  if (!args.control_points.empty())
    settings.control_points = static_cast<std::size_t>(parse_whole(args.control_points, "--control-points", 1, 32));
  if (!args.acceleration.empty()) {
    // As many values as given: the importer checks the count against the robot's moving joints.
    const auto count = static_cast<std::size_t>(std::count(args.acceleration.begin(), args.acceleration.end(), ',')) + 1;
    settings.acceleration = parse_vector(args.acceleration, count, "--acceleration", "rad/s^2");
    for (const double v : settings.acceleration)
      if (!(v > 0.0 && v < 1e6)) throw InputError({}, "--acceleration", "each value must be in (0, 1e6) rad/s^2");
  }
  check_output_folder(settings.out);
  MbmImport imported;
  try {
    imported = import_motionbenchmaker(settings);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "scenarios import", e.what());
  }
  OutputSet files(settings.out);
  for (const auto& s : imported.valid) {
    files.add(s.name + ".yaml", s.yaml);
    files.add(s.name + ".scene", s.scene);
  }
  std::string invalid;
  for (const auto& i : imported.invalid)
    invalid += nlohmann::json{{"problem", i.problem}, {"reason", i.reason}}.dump() + "\n";
  files.add("invalid.jsonl", invalid);
  files.commit();
  const std::size_t total = imported.valid.size() + imported.invalid.size();
  std::cout << "imported " << total << " problems of " << settings.set_dir.filename().string() << " for "
            << imported.robot << " (" << imported.base_link << " to " << imported.tip_link
            << "): " << imported.valid.size() << " valid, " << imported.invalid.size()
            << " invalid (invalid.jsonl says why), in " << settings.out.string() << "\n";
  return 0;
}

}  // namespace

CommandRunner add_scenarios_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* sub = app.add_subcommand("scenarios", "Scenario tools");
  CLI::App* generate =
      sub->add_subcommand("generate", "Generate a reproducible set of harder scenarios with best-known values");
  generate->add_option("--count", args->count, "How many, 1 to 999 (default 24)");
  generate->add_option("--seed", args->seed, "Seed (default 7)");
  generate->add_option("--search-evaluations", args->search_evaluations,
                       "Evaluations per best-known search, at least 100 (default 4000)");
  generate->add_option("--threads", args->threads,
                       "Threads for the searches (default 1; the files are the same for any count)");
  generate->add_option("--out", args->out,
                       "Folder for the YAML files (default configs/generated; configs/robot-scenes with --robot)");
  generate->add_option("--robot", args->robot, "A shipped robot (ur5e, panda, iiwa7): problems for it in --scene");
  generate->add_option("--scene", args->scene, "A shipped scene (table, shelf, bookshelf, bin, cage), with --robot");
  generate->add_option(
      "--geometry", args->geometry,
      "With --robot: the arm as the polyline with a link radius (polyline, the default) or as the URDF's "
      "collision capsules with self-collision (capsules)");
  generate->add_option("--library", args->library,
                       "The folder with robots/<robot>.urdf and scenes/<scene>.scene (default configs)");
  auto import_args = std::make_shared<ImportArgs>();
  CLI::App* import = sub->add_subcommand("import", "Import problems of a benchmark as scenarios");
  CLI::App* mbm =
      import->add_subcommand("motionbenchmaker", "MotionBenchMaker problems (sceneNNNN.yaml, requestNNNN.yaml)");
  mbm->add_option("set_dir", import_args->set_dir, "One problem set's folder (e.g. box_panda)")->required();
  mbm->add_option("--urdf", import_args->urdf, "The robot the problems were made with")->required();
  mbm->add_option("--srdf", import_args->srdf, "Its SRDF: the group's chain and the disabled self-collision pairs");
  mbm->add_option("--base", import_args->base,
                  "The chain's base link (default: the SRDF's chain of the request's group)");
  mbm->add_option("--tip", import_args->tip, "The chain's tip link (default: the SRDF's chain of the request's group)");
  mbm->add_option(
      "--acceleration", import_args->acceleration,
      "Acceleration limits a,b,... in rad/s^2, one per moving joint (default: the robot's published values, "
      "for robots the importer knows)");
  mbm->add_option("--control-points", import_args->control_points,
                  "B-spline control points per joint, 1 to 32 (default 8)");
  mbm->add_option("--out", import_args->out, "Folder for the scenarios, their scenes and invalid.jsonl")->required();
  import->require_subcommand(1);
  sub->require_subcommand(1);
  return [args, import_args, import]() {
    if (import->parsed()) return run_import(*import_args);
    if (!args->robot.empty() || !args->scene.empty()) return run_robot_scene(*args);
    if (!args->geometry.empty()) throw InputError({}, "--geometry", "--geometry needs --robot and --scene");
    // Every argument is checked before the search starts (it takes minutes).
    bench::GeneratorSettings settings;
    if (!args->count.empty()) settings.count = static_cast<std::size_t>(parse_whole(args->count, "--count", 1, 999));
    if (!args->seed.empty()) settings.seed = parse_seed(args->seed, "--seed");
    // The GA's generations are search_evaluations / 97 with a population of 100: below 100 it would
    // have none.
    if (!args->search_evaluations.empty())
      settings.search_evaluations = parse_whole(args->search_evaluations, "--search-evaluations", 100, 100'000'000);
    if (!args->threads.empty()) settings.threads = parse_threads(args->threads, "--threads");
    const std::string out = args->out.empty() ? "configs/generated" : args->out;
    check_output_folder(out);
    const auto scenarios =
        bench::generate_scenarios(settings, [](const std::string& line) { std::cerr << line << "\n"; });
    OutputSet files(out);
    for (const auto& s : scenarios) files.add(s.name + ".yaml", s.yaml);
    files.commit();
    std::cout << "wrote " << scenarios.size() << " scenarios to " << out << "\n";
    return 0;
  };
}

}  // namespace sextic::cli
