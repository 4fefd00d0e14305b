#include <fnmatch.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "config/input_file.hpp"
#include "config/yaml_reader.hpp"
#include "bench/file_text.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/support/random.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace sextic::bench {
namespace {

using sextic::detail::indexed;
using sextic::detail::Reader;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  std::ostringstream out;
  out << std::hex << v;
  return out.str();
}

// A scenario entry is a path relative to the suite file, or a pattern with * and ? in its last part.
std::vector<std::filesystem::path> expand(const Reader& r, const YAML::Node& node, const std::string& field,
                                          const std::filesystem::path& base) {
  const std::string text = r.text(node, field);
  const std::filesystem::path pattern = base / text;
  if (text.find_first_of("*?[") == std::string::npos) {
    if (!std::filesystem::exists(pattern)) r.fail(node, field, "no such scenario file: " + pattern.string());
    return {pattern};
  }
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  // A suite named without a folder ("suite.yaml") has its scenarios in the current one.
  const std::filesystem::path folder =
      pattern.parent_path().empty() ? std::filesystem::path(".") : pattern.parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (fnmatch(pattern.filename().c_str(), entry.path().filename().c_str(), 0) == 0) found.push_back(entry.path());
  if (found.empty()) r.fail(node, field, "no scenario file matches " + pattern.string());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::uint64_t derive_run_seed(std::uint64_t suite_seed, const std::string& run_id) {
  return Random::derive(suite_seed, fnv1a(run_id));
}

Suite load_suite(const std::filesystem::path& path, SolverNames solver_names) {
  const std::string text = sextic::detail::read_input_file(path, "suite file");
  const YAML::Node root = sextic::detail::load_single_document(text, path.string());
  const Reader r(path.string());
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "", "the file is empty");
  r.check_keys(root, "", {"name", "seed", "seeds", "scenarios", "solvers", "budgets", "checkpoints", "targets"});
  Suite suite;
  suite.source = path.string();
  suite.name = root["name"].IsDefined() ? r.text(root["name"], "name") : path.stem().string();
  if (suite.name.empty() || suite.name == "." || suite.name == ".." ||
      suite.name.find_first_of("/\\") != std::string::npos)
    r.fail(
        root["name"], "name",
        "names the output folder, so it cannot be empty, '.', '..' or contain '/' or '\\', got '" + suite.name + "'");
  if (root["seed"].IsDefined()) {
    const std::int64_t seed = r.integer(root["seed"], "seed");
    if (seed < 0) r.fail(root["seed"], "seed", "must not be negative");
    suite.seed = static_cast<std::uint64_t>(seed);
  }
  if (root["seeds"].IsDefined()) {
    suite.seeds = r.integer(root["seeds"], "seeds");
    if (suite.seeds < 1) r.fail(root["seeds"], "seeds", "at least 1 run per configuration");
  }
  const std::filesystem::path base = path.parent_path();
  const YAML::Node scenarios = r.require(root, "scenarios", "");
  if (!scenarios.IsSequence() || scenarios.size() == 0)
    r.fail(scenarios, "scenarios", "expected a non-empty list of scenario files");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    for (const auto& file : expand(r, scenarios[i], indexed("scenarios", i), base)) {
      Scenario scenario = load_scenario(file);
      if (scenario.name.empty()) scenario.name = file.stem().string();
      if (!names.insert(scenario.name).second)
        r.fail(scenarios[i], indexed("scenarios", i),
               "two scenarios are named '" + scenario.name + "' (" + file.string() + ")");
      suite.scenario_files.push_back(file);
      suite.scenarios.push_back(std::move(scenario));
    }
  const YAML::Node solvers = r.require(root, "solvers", "");
  if (!solvers.IsSequence() || solvers.size() == 0) r.fail(solvers, "solvers", "expected a non-empty list of solvers");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < solvers.size(); ++i) {
    const std::string field = indexed("solvers", i);
    r.check_keys(solvers[i], field, {"label", "optimizer", "options"});
    SolverConfig solver;
    solver.optimizer = r.text(r.require(solvers[i], "optimizer", field), field + ".optimizer");
    solver.label = solvers[i]["label"].IsDefined() ? r.text(solvers[i]["label"], field + ".label") : solver.optimizer;
    if (solver.label.find_first_of("/ \t") != std::string::npos)
      r.fail(solvers[i], field + ".label", "a label has no spaces or '/': it names files and runs");
    if (!labels.insert(solver.label).second)
      r.fail(solvers[i], field + ".label",
             "label '" + solver.label + "' is used twice; give each configuration its own");
    solver.options = sextic::detail::read_options(r, solvers[i]["options"], field + ".options");
    // Check the name and options now, not an hour into the bench.
    const OptimizerEntry* entry = OptimizerRegistry::instance().find(solver.optimizer);
    if (entry)
      (void)entry->build(solver.options, field + ".options");
    else if (solver_names == SolverNames::registered)
      r.fail(solvers[i]["optimizer"], field + ".optimizer", OptimizerRegistry::instance().unknown(solver.optimizer));
    suite.solvers.push_back(std::move(solver));
  }
  if (const YAML::Node budgets = root["budgets"]; budgets.IsDefined()) {
    if (!budgets.IsSequence() || budgets.size() == 0)
      r.fail(budgets, "budgets", "expected a non-empty list of budgets");
    for (std::size_t i = 0; i < budgets.size(); ++i) {
      const std::string field = indexed("budgets", i);
      r.check_keys(budgets[i], field, {"max_evaluations", "max_seconds"});
      Budget b;
      if (budgets[i]["max_evaluations"].IsDefined()) {
        b.max_evaluations = r.integer(budgets[i]["max_evaluations"], field + ".max_evaluations");
        if (b.max_evaluations < 1)
          r.fail(budgets[i]["max_evaluations"], field + ".max_evaluations", "must be at least 1");
      }
      if (budgets[i]["max_seconds"].IsDefined())
        b.max_seconds = r.positive(budgets[i]["max_seconds"], field + ".max_seconds");
      suite.budgets.push_back(b);
    }
  } else {
    suite.budgets.push_back(Budget{1000, 0.0, {}});
  }
  if (const YAML::Node c = root["checkpoints"]; c.IsDefined()) {
    suite.checkpoints.clear();
    for (double v : r.numbers(c, "checkpoints", 0, "evaluation counts")) {
      if (!(v >= 1) || v != std::floor(v))
        r.fail(c, "checkpoints", "each checkpoint is a whole number of evaluations >= 1");
      suite.checkpoints.push_back(static_cast<std::int64_t>(v));
    }
  }
  if (const YAML::Node t = root["targets"]; t.IsDefined()) {
    suite.targets = r.numbers(t, "targets", 0, "relative gaps");
    for (double v : suite.targets)
      if (!(v >= 0 && v < 1)) r.fail(t, "targets", "each target is a relative gap in [0, 1)");
  }
  // The hash covers everything that decides a run's result.
  nlohmann::json identity{{"name", suite.name}, {"seed", suite.seed}, {"seeds", suite.seeds}};
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i)
    identity["scenarios"].push_back({suite.scenarios[i].name, hex(fnv1a(detail::file_text(suite.scenario_files[i])))});
  for (const auto& s : suite.solvers) {
    nlohmann::json options = nlohmann::json::object();
    for (const auto& [k, v] : s.options) options[k] = v.text;
    identity["solvers"].push_back({s.label, s.optimizer, options});
  }
  for (const auto& b : suite.budgets) identity["budgets"].push_back({b.max_evaluations, b.max_seconds});
  suite.hash = hex(fnv1a(identity.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return suite;
}

std::vector<RunSpec> enumerate_runs(const Suite& suite) {
  std::vector<RunSpec> runs;
  for (std::size_t sc = 0; sc < suite.scenarios.size(); ++sc)
    for (std::size_t so = 0; so < suite.solvers.size(); ++so)
      for (std::size_t b = 0; b < suite.budgets.size(); ++b)
        for (std::int64_t k = 0; k < suite.seeds; ++k) {
          RunSpec spec;
          spec.index = runs.size();
          spec.scenario = sc;
          spec.solver = so;
          spec.budget = b;
          spec.seed_index = k;
          spec.id = suite.scenarios[sc].name + "/" + suite.solvers[so].label + "/b" + std::to_string(b) + "/s" +
                    std::to_string(k);
          spec.seed = derive_run_seed(suite.seed, spec.id);
          runs.push_back(spec);
        }
  return runs;
}

}  // namespace sextic::bench
