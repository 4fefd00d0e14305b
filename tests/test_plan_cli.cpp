#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "paper_fixtures.hpp"

using sextic_test::run_sextic;
namespace fs = std::filesystem;

namespace {
using sextic_test::kPaper;
}

TEST_CASE("plan solves the paper scenario and writes every result file") {
  const auto dir = sextic_test::temp_dir("plan");
  const auto r = run_sextic("plan " + kPaper + " --seed 5 --threads 2 --out " + dir.string() + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"optimizer", "seed", "params", "evaluations", "wall_seconds", "feasible", "fitness",
                          "f_theta", "f_c", "stop_reason", "history", "generations", "scenario", "config"})
    CHECK(j.contains(key));
  CHECK(j["optimizer"] == "ga");
  CHECK(j["seed"] == 5);
  CHECK(j["evaluations"] == 990);
  CHECK(j["stop_reason"] == "generations");
  CHECK(j["feasible"] == true);
  CHECK(j["fitness"].get<double>() < -0.07);
  CHECK(j["params"].size() == 6);
  // The printed JSON is result.json.
  CHECK(nlohmann::json::parse(sextic_test::read_file(dir / "result.json")) == j);
  const std::string trajectory = sextic_test::read_file(dir / "trajectory.csv");
  CHECK_THAT(trajectory, Catch::StartsWith("t,q1,q2,q3,q4,q5,q6,qd1,"));
  CHECK(std::count(trajectory.begin(), trajectory.end(), '\n') == 102);  // header + 101 samples
  CHECK_THAT(sextic_test::read_file(dir / "convergence.csv"), Catch::StartsWith("evaluations,seconds,best_fitness\n"));
  const std::string generations = sextic_test::read_file(dir / "generations.csv");
  CHECK(std::count(generations.begin(), generations.end(), '\n') == 22);
  CHECK(fs::exists(dir / "arm.csv"));
  for (const auto& entry : fs::directory_iterator(dir))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("plan is reproducible from its seed whatever the thread count") {
  const auto a =
      run_sextic("plan " + kPaper + " --seed 9 --threads 1 --json --out " + sextic_test::temp_dir("p1").string());
  const auto b =
      run_sextic("plan " + kPaper + " --seed 9 --threads 2 --json --out " + sextic_test::temp_dir("p2").string());
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  CHECK(ja["params"] == jb["params"]);
  CHECK(ja["fitness"] == jb["fitness"]);
  CHECK(ja["history"].size() == jb["history"].size());
}

TEST_CASE("plan: options, overrides and bad input") {
  const auto dir = sextic_test::temp_dir("plan_opts");
  const auto r = run_sextic("plan " + kPaper + " -o population=20 -o generations=5 --max-evaluations 70 --json --out " +
                            dir.string());
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["options"]["population"] == 20);
  CHECK(j["evaluations"] == 70);
  CHECK(j["stop_reason"] == "max_evaluations");

  const auto unknown = run_sextic("plan " + kPaper + " --optimizer nope --out " + dir.string());
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown optimizer 'nope'") && Catch::Contains("available: ga"));
  const auto bad_option = run_sextic("plan " + kPaper + " -o population=many --out " + dir.string());
  CHECK(bad_option.exit_code == 2);
  CHECK_THAT(bad_option.err, Catch::Contains("optimizer.options.population: expected an integer"));
  const auto malformed = run_sextic("plan " + kPaper + " -o population --out " + dir.string());
  CHECK(malformed.exit_code == 2);
  CHECK_THAT(malformed.err, Catch::Contains("--option: expected NAME=VALUE"));
  fs::remove_all(dir);
}

TEST_CASE("a bad option in the config names its line") {
  std::string text = sextic_test::paper_yaml();
  text.replace(text.find("population: 50"), 14, "population: 1");
  const auto dir = sextic_test::temp_dir("plan_cfg");
  const auto path = dir / "bad.yaml";
  std::ofstream(path) << text;
  const auto r = run_sextic("plan " + path.string() + " --out " + (dir / "out").string());
  CHECK(r.exit_code == 2);
  const std::string line = std::to_string(sextic_test::line_of(text, "population: 1"));
  CHECK_THAT(r.err, Catch::Contains(path.string() + ":" + line + ":17: optimizer.options.population: must be in [2"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("list names every optimizer and checker with options") {
  const auto r = run_sextic("list");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("optimizers:") && Catch::Contains("  ga") &&
                        Catch::Contains("population (int, default 50)") && Catch::Contains("collision checkers:") &&
                        Catch::Contains("  superquadric"));
}

TEST_CASE("plan prints a family's many coefficients as a summary that points to result.json") {
  // 8 control points x 7 joints + T: 57 values, which the summary does not print one by one.
  for (const char* backend : {"urdf", "fcl", "pagmo"})
    if (!sextic_test::has_backend(backend)) return;  // the MotionBenchMaker problem and CMA-ES need them
  const std::string config =
      std::string(SEXTIC_SOURCE_DIR) + "/configs/motionbenchmaker/panda/table_pick_panda/table_pick_panda-0001.yaml";
  const auto dir = sextic_test::temp_dir("plan_family_summary");
  const auto r = sextic_test::run_sextic("plan " + config + " --optimizer cmaes --max-evaluations 20 --threads 1 --out " +
                                         (dir / "out").string());
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("best x          57 values in [") && Catch::Contains("/result.json (params)"));
  CHECK_THAT(r.out, !Catch::Contains("best G"));
  // The paper's six G stay on their line.
  const auto paper = sextic_test::run_sextic("plan " + sextic_test::kPaper + " --max-evaluations 100 --threads 1 --out " +
                                             (dir / "paper").string());
  CHECK_THAT(paper.out, Catch::Contains("best G          ["));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a result folder can be viewed from any directory: config.path is absolute") {
  // A config naming a scene file beside it, planned by a relative path from its own folder, then
  // viewed from another folder (it failed: 'cannot read' the scene, relative to where plan ran).
  const auto dir = sextic_test::temp_dir("relocatable_result");
  std::filesystem::create_directories(dir / "configs");
  std::filesystem::create_directories(dir / "elsewhere");
  std::filesystem::copy_file(std::string(SEXTIC_SOURCE_DIR) + "/configs/scenes/table.scene",
                             dir / "configs" / "many.scene");
  std::string config = sextic_test::paper_yaml();
  const auto at = config.find("obstacles:");
  REQUIRE(at != std::string::npos);
  const auto end = config.find("\n\n", at);
  config.replace(at, end == std::string::npos ? std::string::npos : end - at, "scene: many.scene");
  std::ofstream(dir / "configs" / "many.yaml") << config;
  const std::string binary = sextic_test::sextic_binary();
  const std::string plan = "cd " + (dir / "configs").string() + " && " + binary +
                           " plan many.yaml --max-evaluations 100 --threads 1 --out ../result > /dev/null 2>&1";
  REQUIRE(std::system(plan.c_str()) == 0);
  const auto result = nlohmann::json::parse(sextic_test::read_file(dir / "result" / "result.json"));
  CHECK(result["config"]["given"] == "many.yaml");
  CHECK(std::filesystem::path(result["config"]["path"].get<std::string>()).is_absolute());
  std::filesystem::remove(dir / "result" / "view.html");
  const std::string view = "cd " + (dir / "elsewhere").string() + " && " + binary + " view ../result > /dev/null 2>" +
                           (dir / "view.err").string();
  CHECK(std::system(view.c_str()) == 0);
  CHECK(sextic_test::read_file(dir / "view.err").empty());
  CHECK(std::filesystem::exists(dir / "result" / "view.html"));
  std::filesystem::remove_all(dir);
}
