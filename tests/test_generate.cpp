// `sextic scenarios generate`: arguments checked before the search (it takes minutes), and the
// generated files the same whatever the thread count (issue 13).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "cli_helpers.hpp"
#include "sextic/bench/bench.hpp"

namespace fs = std::filesystem;
using sextic_test::run_sextic;

TEST_CASE("scenarios generate refuses bad arguments before it searches") {
  const fs::path dir = sextic_test::temp_dir("generate_args");
  std::ofstream(dir / "file") << "x\n";
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {"--out " + (dir / "file").string(), "is a file, not a folder"},
      {"--out " + (dir / "file" / "sub").string(), "is a file, so the folder"},
      {"--search-evaluations 0", "--search-evaluations: must be in [100, "},
      {"--search-evaluations -5", "--search-evaluations: must be in [100, "},
      {"--search-evaluations 1.5", "--search-evaluations: expected a whole number"},
      {"--count 0", "--count: must be in [1, 999]"},
      {"--count -2", "--count: must be in [1, 999]"},
      {"--seed -1", "--seed: expected a whole number"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    // One scenario with a small search, unless the case sets them: on a failure to check, the
    // search would run and log "gen01".
    std::string args = c.args;
    for (const std::string& flag :
         std::vector<std::string>{"--count 1", "--search-evaluations 200", "--out " + (dir / "out").string()})
      if (c.args.find(flag.substr(0, flag.find(' ') + 1)) == std::string::npos) args += " " + flag;
    const auto r = run_sextic("scenarios generate " + args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.says));
    CHECK_THAT(r.err, !Catch::Contains("gen01"));
    CHECK(!fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST_CASE("the scenario generator gives the same files with 1 and 2 threads, and when run again") {
  if (!sextic_test::has_backend("nlopt") || !sextic_test::has_backend("ipopt")) return;  // its searches use both
  sextic::bench::GeneratorSettings settings;
  settings.count = 2;
  settings.search_evaluations = 300;
  settings.ipopt_starts = 1;
  settings.threads = 1;
  const auto one = sextic::bench::generate_scenarios(settings);
  const auto again = sextic::bench::generate_scenarios(settings);
  settings.threads = 2;
  const auto two = sextic::bench::generate_scenarios(settings);
  REQUIRE(one.size() == 2);
  REQUIRE(two.size() == 2);
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].yaml == again[i].yaml);
    CHECK(one[i].yaml == two[i].yaml);
  }
  // The geometry of the committed suite: the first scenario's obstacle line as committed.
  const std::string committed =
      sextic_test::read_file(fs::path(SEXTIC_SOURCE_DIR) / "configs" / "generated" / "gen01.yaml");
  const auto obstacles =
      one[0].yaml.substr(one[0].yaml.find("obstacles:"), one[0].yaml.find("bounds:") - one[0].yaml.find("obstacles:"));
  CHECK_THAT(committed, Catch::Contains(obstacles));
}
