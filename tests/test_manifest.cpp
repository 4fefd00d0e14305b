// manifest.json in plan and bench folders, the forced kinematics versions (same bits from each),
// and the bench's statistics report with and without Python.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "sextic/support/instruction_set.hpp"
#include "paper_fixtures.hpp"

using namespace sextic_test;
namespace fs = std::filesystem;

namespace {

using sextic_test::kPaper;

// Sets an environment variable for the child processes started while it lives.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

nlohmann::json json_file(const fs::path& path) { return nlohmann::json::parse(read_file(path)); }

// A plan's result without what depends on the clock.
nlohmann::json timeless(nlohmann::json j) {
  j.erase("wall_seconds");
  for (auto& h : j["history"]) h.erase("seconds");
  if (j.contains("generations"))
    for (auto& g : j["generations"]) g.erase("seconds");
  return j;
}

}  // namespace

TEST_CASE("every instruction-set version this machine runs gives bit-identical evaluations and plans") {
  const auto paths = sextic::supported_instruction_sets();
  REQUIRE(paths.front() == sextic::InstructionSet::baseline);
  INFO("versions this machine supports: " << paths.size());
  const std::string gen = std::string(SEXTIC_SOURCE_DIR) + "/configs/generated/gen02.yaml";  // the fcl checker
  std::vector<std::string> evaluations = {
      "evaluate " + kPaper + " --json --params=-2e-5,1.6e-5,-3.3e-5,-4.7e-6,-1.5e-5,2.6e-6",  // collides
      "evaluate " + kPaper + " --json --params=0,0,0,0,0,0",
  };
  if (sextic_test::has_backend("fcl"))
    evaluations.push_back("evaluate " + gen + " --json --params=1e-5,-2e-5,3e-5,0,1e-5,-1e-5");
  const fs::path dir = temp_dir("kinematics");
  std::vector<std::string> reference;
  nlohmann::json reference_plan;
  for (const auto path : paths) {
    const std::string name(sextic::instruction_set_name(path));
    const ScopedEnv env("SEXTIC_INSTRUCTION_SET", name);
    std::vector<std::string> outputs;
    for (const auto& args : evaluations) {
      const auto r = run_sextic(args);
      REQUIRE(r.exit_code == 0);
      outputs.push_back(r.out);
    }
    const fs::path out = dir / name;
    REQUIRE(
        run_sextic("plan " + kPaper + " --seed 5 --threads 1 --max-evaluations 400 --out " + out.string()).exit_code ==
        0);
    const auto manifest = json_file(out / "manifest.json");
    CHECK(manifest["instruction_set"]["name"] == name);
    CHECK(manifest["instruction_set"]["forced_by"] == "SEXTIC_INSTRUCTION_SET");
    const auto plan = timeless(json_file(out / "result.json"));
    if (reference.empty()) {
      reference = outputs;
      reference_plan = plan;
      CHECK(plan["evaluations"].get<int>() > 300);
      continue;
    }
    INFO("version " << name << " against baseline");
    for (std::size_t i = 0; i < outputs.size(); ++i) CHECK(outputs[i] == reference[i]);  // the same text: the same bits
    CHECK(plan == reference_plan);
  }
  fs::remove_all(dir);
}

TEST_CASE("a bad SEXTIC_INSTRUCTION_SET (or SEXTIC_KINEMATICS, its older name) is one clear error, exit 2") {
  for (const char* variable : {"SEXTIC_INSTRUCTION_SET", "SEXTIC_KINEMATICS"}) {
    const ScopedEnv env(variable, "sse9");
    const auto r = run_sextic("evaluate " + kPaper + " --params=0,0,0,0,0,0");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "sextic: " + std::string(variable) + ": 'sse9' is not an instruction set; choose one of baseline" +
                       std::string(sextic::supported_instruction_sets().size() > 1 ? ", avx2" : "") +
                       (sextic::supported_instruction_sets().size() > 2 ? ", avx512" : "") + "\n");
  }
  if (sextic::supported_instruction_sets().size() < 3) {
    const ScopedEnv env("SEXTIC_INSTRUCTION_SET", "avx512");
    const auto r = run_sextic("evaluate " + kPaper + " --params=0,0,0,0,0,0");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("'avx512' is not supported by this CPU or build"));
  }
}

TEST_CASE("plan and bench folders hold a manifest of the build, libraries, instruction set and machine") {
  const fs::path dir = temp_dir("manifest");
  REQUIRE(run_sextic("plan " + kPaper + " --seed 1 --max-evaluations 50 --out " + (dir / "plan").string()).exit_code ==
          0);
  const auto m = json_file(dir / "plan" / "manifest.json");
  CHECK(m["sextic"]["version"] == "0.1.0");
  CHECK(m["sextic"]["git_commit"].get<std::string>().size() == 40);
  CHECK(m["build"]["compiler"].get<std::string>().find("GNU") != std::string::npos);
  CHECK_THAT(m["build"]["flags"].get<std::string>(), Catch::Contains("-ffp-contract=off"));
  // Debian 12's versions, or "not built" for a back end this build leaves out.
  CHECK(m["libraries"]["nlopt"] == (sextic_test::has_backend("nlopt") ? "2.7.1" : "not built"));
  CHECK(m["libraries"]["ipopt"] == (sextic_test::has_backend("ipopt") ? "3.11.9" : "not built"));
  CHECK(m["libraries"]["fcl"] == (sextic_test::has_backend("fcl") ? "0.7.0" : "not built"));
  CHECK(m["libraries"]["yaml-cpp"] == "0.7.0");
  CHECK(m["libraries"]["pagmo"] == (sextic_test::has_backend("pagmo") ? "2.18.0" : "not built"));
  CHECK(m["instruction_set"]["name"] ==
        std::string(sextic::instruction_set_name(sextic::supported_instruction_sets().back())));
  CHECK(m["instruction_set"]["forced_by"].is_null());
  CHECK(!m["machine"]["cpu"].get<std::string>().empty());
  CHECK_THAT(m["machine"]["os"].get<std::string>(), Catch::Contains("Linux"));
  CHECK(m["command"][1] == "plan");

  // A bench: the manifest, and the statistics report (or, without Python, a clear message and
  // every other result kept).
  const fs::path suite = dir / "tiny.yaml";
  std::ofstream(suite) << "name: tiny\nseed: 3\nseeds: 4\nscenarios: [" << kPaper << "]\n"
                       << "solvers:\n  - {label: ga, optimizer: ga, options: {generations: 5}}\n"
                       << "  - {label: ga2, optimizer: ga, options: {population: 20, generations: 5}}\n"
                       << "budgets:\n  - {max_evaluations: 200}\ncheckpoints: [100]\n";
  {
    const ScopedEnv env("SEXTIC_PYTHON", "/nonexistent/python3");
    const auto r = run_sextic("bench " + suite.string() + " --quiet --out " + (dir / "nopy").string());
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("statistics not computed: no python3 with SciPy and matplotlib found"));
    CHECK(json_file(dir / "nopy" / "manifest.json")["command"][1] == "bench");
    CHECK(fs::exists(dir / "nopy" / "summary.csv"));
    CHECK_THAT(read_file(dir / "nopy" / "summary.md"), Catch::Contains("are not computed for this folder yet"));
    CHECK(!fs::exists(dir / "nopy" / "statistics.md"));
    const auto s = run_sextic("bench summarize " + (dir / "nopy").string());
    CHECK(s.exit_code == 1);
  }
  // With Python and SciPy (install-deps.sh installs them), summarize adds the statistics.
  const auto s = run_sextic("bench summarize " + (dir / "nopy").string());
  REQUIRE(s.exit_code == 0);
  CHECK_THAT(s.out, Catch::Contains("ga2") && Catch::Contains("ga"));
  const std::string md = read_file(dir / "nopy" / "summary.md");
  CHECK_THAT(md, Catch::Contains("## Findings"));
  CHECK_THAT(md, !Catch::Contains("are not computed for this folder yet"));
  CHECK(fs::exists(dir / "nopy" / "statistics.json"));
  CHECK(fs::exists(dir / "nopy" / "ioh" / "ga" / "IOHprofiler_f1_paper.info"));
  fs::remove_all(dir);
}
