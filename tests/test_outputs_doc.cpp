// docs/outputs.md must list exactly the fields and columns the program writes (issue 13): its
// tables are parsed and compared with the files of a real plan and a real bench run.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "cli_helpers.hpp"

namespace fs = std::filesystem;
using sextic_test::read_file;
using sextic_test::run_sextic;

namespace {

struct Documented {
  std::set<std::string> all;
  std::set<std::string> optional;  // rows saying "only when": they may be absent from one run
};

// Section "## NAME" -> the backticked first cells of its table's rows.
std::map<std::string, Documented> documented_fields() {
  std::istringstream in(read_file(fs::path(SEXTIC_SOURCE_DIR) / "docs" / "outputs.md"));
  std::map<std::string, Documented> out;
  std::string line, section;
  static const std::regex row("^\\| `([^`]+)` \\|.*");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    std::smatch m;
    if (!section.empty() && std::regex_match(line, m, row)) {
      out[section].all.insert(m[1]);
      if (line.find("only when") != std::string::npos) out[section].optional.insert(m[1]);
    }
  }
  return out;
}

// Every key path of a JSON value: objects by `.key`, arrays by `[]` (their objects' keys below it).
// Below `options` any key is one of the optimizer's: `options.<name>`.
void key_paths(const nlohmann::json& j, const std::string& path, std::set<std::string>& out) {
  if (j.is_object()) {
    if (path == "options") {
      out.insert("options.<name>");
      return;
    }
    for (const auto& [key, value] : j.items()) {
      const std::string p = path.empty() ? key : path + "." + key;
      if ((!value.is_object() && !value.is_array()) || (value.is_object() && value.empty())) out.insert(p);
      key_paths(value, p, out);
    }
  } else if (j.is_array()) {
    out.insert(path + "[]");
    for (const auto& element : j)
      if (element.is_object()) key_paths(element, path + "[]", out);
  }
}

// A CSV header's columns, with numbered ones (q1, best_at_100, ert_evals_0.1) as the doc names them.
std::set<std::string> csv_columns(const fs::path& file,
                                  const std::vector<std::pair<std::regex, std::string>>& patterns) {
  std::istringstream in(read_file(file));
  std::string header, cell;
  std::getline(in, header);
  std::set<std::string> out;
  std::istringstream cells(header);
  while (std::getline(cells, cell, ',')) {
    for (const auto& [pattern, name] : patterns) cell = std::regex_replace(cell, pattern, name);
    out.insert(cell);
  }
  return out;
}

// Everything written is documented, and everything documented is written (rows marked "only
// when" may be absent).
void check_same(const std::string& what, const std::set<std::string>& written, const Documented& doc) {
  CAPTURE(what);
  for (const auto& field : written) {
    CAPTURE(field);
    CHECK(doc.all.count(field) == 1);
  }
  for (const auto& field : doc.all) {
    CAPTURE(field);
    CHECK((written.count(field) == 1 || doc.optional.count(field) == 1));
  }
}

}  // namespace

TEST_CASE("docs/outputs.md lists exactly the fields of result.json and the columns of every CSV") {
  const auto doc = documented_fields();
  REQUIRE(doc.count("result.json"));
  const fs::path dir = sextic_test::temp_dir("outputs_doc");
  // Every shape, so that every obstacle field is written.
  std::string config = read_file(fs::path(SEXTIC_SOURCE_DIR) / "configs" / "paper.yaml");
  config =
      std::regex_replace(config, std::regex("obstacles:\\n"),
                         "obstacles:\n  - {type: sphere, center: [2000, 0, 0], radius: 50}\n"
                         "  - {type: cylinder, center: [0, 2000, 0], radius: 50, length: 100, rpy: [0.1, 0, 0]}\n");
  std::ofstream(dir / "shapes.yaml") << config;
  const auto plan = run_sextic("plan " + (dir / "shapes.yaml").string() + " -o generations=2 --threads 1 --out " +
                               (dir / "plan").string());
  REQUIRE(plan.exit_code == 0);
  std::set<std::string> written;
  key_paths(nlohmann::json::parse(read_file(dir / "plan" / "result.json")), "", written);
  // The paper's quintic (G = 0) runs into the box: evaluate --json writes the fields of a contact,
  // as result.json's `evaluation` does.
  const auto evaluate =
      run_sextic("evaluate " + std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml --params 0,0,0,0,0,0 --json");
  REQUIRE(evaluate.exit_code == 0);
  const auto contact = nlohmann::json::parse(evaluate.out);
  REQUIRE(contact.contains("first_collision"));
  REQUIRE(contact["first_collision"].is_object());
  for (const auto& [key, value] : contact["first_collision"].items())
    written.insert("evaluation.first_collision." + key);
  check_same("result.json", written, doc.at("result.json"));

  const std::regex joint("^(q|qd|qdd)[0-9]+$");
  check_same("trajectory.csv", csv_columns(dir / "plan" / "trajectory.csv", {{joint, "$1N"}}),
             doc.at("trajectory.csv"));
  for (const char* file : {"arm.csv", "convergence.csv", "generations.csv"})
    check_same(file, csv_columns(dir / "plan" / file, {}), doc.at(file));

  std::ofstream(dir / "suite.yaml")
      << "name: docs\nseeds: 1\nscenarios: [" << SEXTIC_SOURCE_DIR
      << "/configs/paper.yaml]\nsolvers:\n  - {optimizer: ga, options: {generations: 1}}\n"
         "budgets:\n  - {max_evaluations: 100}\ncheckpoints: [50]\ntargets: [0.1]\n";
  const auto bench =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads 1 --out " + (dir / "bench").string());
  REQUIRE(bench.exit_code == 0);
  std::istringstream runs(read_file(dir / "bench" / "runs.jsonl"));
  std::string line;
  std::set<std::string> run_fields;
  while (std::getline(runs, line)) key_paths(nlohmann::json::parse(line), "", run_fields);
  check_same("runs.jsonl", run_fields, doc.at("runs.jsonl"));
  check_same("summary.csv",
             csv_columns(dir / "bench" / "summary.csv",
                         {{std::regex("^best_at_[0-9]+$"), "best_at_<checkpoint>"},
                          {std::regex("^(ert_evals|ert_seconds|successes)_[0-9.e-]+$"), "$1_<target>"}}),
             doc.at("summary.csv"));
  fs::remove_all(dir);
}

TEST_CASE("an unnamed scenario is named by its file's stem in plan's folder and result.json, as in bench") {
  const fs::path dir = sextic_test::temp_dir("unnamed");
  std::string config = read_file(fs::path(SEXTIC_SOURCE_DIR) / "configs" / "paper.yaml");
  config = std::regex_replace(config, std::regex("\\nname: paper\\n"), "\n");
  REQUIRE(config.find("name: paper") == std::string::npos);
  std::ofstream(dir / "myscene.yaml") << config;
  const int status = std::system(("cd " + dir.string() + " && " + sextic_test::sextic_binary() +
                                  " plan myscene.yaml -o generations=1 --threads 1 >log 2>&1")
                                     .c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const fs::path result = dir / "results" / "myscene" / "ga-seed1" / "result.json";
  REQUIRE(fs::exists(result));
  CHECK(nlohmann::json::parse(read_file(result))["scenario"]["name"] == "myscene");
  std::ofstream(dir / "suite.yaml") << "name: unnamed\nseeds: 1\nscenarios: [myscene.yaml]\n"
                                       "solvers:\n  - {optimizer: ga, options: {generations: 1}}\n";
  const auto bench =
      run_sextic("bench " + (dir / "suite.yaml").string() + " --threads 1 --out " + (dir / "bench").string());
  REQUIRE(bench.exit_code == 0);
  std::istringstream runs(read_file(dir / "bench" / "runs.jsonl"));
  std::string line;
  REQUIRE(std::getline(runs, line));
  CHECK(nlohmann::json::parse(line)["scenario"] == "myscene");
  fs::remove_all(dir);
}
