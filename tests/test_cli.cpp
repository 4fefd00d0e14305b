#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "paper_fixtures.hpp"

using sextic_test::run_sextic;

namespace {

using sextic_test::kPaper;
using sextic_test::kPaperGText;

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = sextic_test::temp_dir("cli");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

using sextic_test::edited_paper;

}  // namespace

TEST_CASE("evaluate --json prints the contract fields") {
  const auto r = run_sextic("evaluate " + kPaper + " --params " + kPaperGText + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"feasible", "collision", "fitness", "f_theta", "f_c", "max_velocity", "max_acceleration", "min_clearance"})
    CHECK(j.contains(key));
  CHECK(j["feasible"] == true);
  CHECK(j["collision"] == false);
  CHECK(j["fitness"].get<double>() == Approx(-0.07778).margin(1e-4));
  CHECK(j["f_theta"].get<double>() == Approx(7.1007).margin(1e-3));
  CHECK(j["f_c"].get<double>() == Approx(1151.16).margin(0.5));
}

TEST_CASE("evaluate --repeat N --json adds the median seconds per evaluation") {
  const auto r = run_sextic("evaluate " + kPaper + " --params " + kPaperGText + " --repeat 200 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["repeat"] == 200);
  // Microseconds on any machine this runs on; the bounds only catch a wrong unit or no timing.
  CHECK(j["seconds_per_evaluation"].get<double>() > 1e-8);
  CHECK(j["seconds_per_evaluation"].get<double>() < 1e-2);
  CHECK_FALSE(nlohmann::json::parse(run_sextic("evaluate " + kPaper + " --params " + kPaperGText + " --json").out)
                  .contains("seconds_per_evaluation"));
  const auto bad = run_sextic("evaluate " + kPaper + " --params " + kPaperGText + " --repeat 0");
  CHECK(bad.exit_code != 0);
  CHECK(bad.err.find("--repeat") != std::string::npos);
}

TEST_CASE("evaluate prints a readable report") {
  const auto r = run_sextic("evaluate " + kPaper + " --params 0,0,0,0,0,0");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("collision       yes"));
  CHECK_THAT(r.out, Catch::Contains("f_theta         3.4558 rad"));
}

TEST_CASE("bad input exits with code 2 and one clear line") {
  SECTION("wrong --params count") {
    const auto r = run_sextic("evaluate " + kPaper + " --params 1,2,3");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "sextic: --params: expected 6 comma-separated values (one G per joint), got 3\n");
  }
  // The scaling configs use the fcl checker.
  if (sextic_test::has_backend("fcl"))
    SECTION("wrong --params count for a family with a free duration: the real count and layout") {
      const auto r = run_sextic("evaluate " + std::string(SEXTIC_SOURCE_DIR) +
                                "/configs/scaling/gen04-k4-freeT.yaml --params 1,2,3");
      CHECK(r.exit_code == 2);
      CHECK(r.err ==
            "sextic: --params: expected 25 comma-separated values (4 coefficients per joint for 6 joints, joint by "
            "joint: values 1-4 are joint 1's, 5-8 joint 2's, ...; then the duration T in s), got 3\n");
    }
  SECTION("a non-number in --params") {
    const auto r = run_sextic("evaluate " + kPaper + " --params 0,0,x,0,0,0");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("sextic: --params: value 3: unknown name 'x'"));
  }
  SECTION("an unknown checker") {
    const std::string text = edited_paper("collision: superquadric", "collision: superquadrik");
    const std::string path = write_config("c.yaml", text);
    const auto r = run_sextic("evaluate " + path + " --params " + kPaperGText);
    CHECK(r.exit_code == 2);
    const std::string line = std::to_string(sextic_test::line_of(text, "superquadrik"));
    CHECK_THAT(r.err, Catch::Contains(path + ":" + line +
                                      ":12: collision: unknown collision checker 'superquadrik' "
                                      "(did you mean 'superquadric'?); available: superquadric"));
  }
  SECTION("an unknown checker on the command line") {
    const auto r = run_sextic("evaluate " + kPaper + " --params " + kPaperGText + " --collision nope");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("unknown collision checker 'nope'"));
  }
  SECTION("malformed YAML") {
    const std::string path = write_config("m.yaml", "robot: [unclosed\n");
    const auto r = run_sextic("evaluate " + path + " --params " + kPaperGText);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("sextic: " + path + ":") && Catch::Contains("malformed YAML"));
  }
  SECTION("a negative duration") {
    const std::string text = edited_paper("  duration: 10", "  duration: -10");
    const std::string path = write_config("d.yaml", text);
    const auto r = run_sextic("evaluate " + path + " --params " + kPaperGText);
    CHECK(r.exit_code == 2);
    const std::string line = std::to_string(sextic_test::line_of(text, "duration: -10"));
    CHECK(r.err == "sextic: " + path + ":" + line + ":13: motion.duration: must be positive, got -10\n");
  }
  SECTION("a missing file") {
    const auto r = run_sextic("evaluate /no/such.yaml --params " + kPaperGText);
    CHECK(r.exit_code == 2);
    CHECK(r.err == "sextic: /no/such.yaml: cannot open the file\n");
  }
  SECTION("an unknown command or flag") {
    CHECK(run_sextic("frobnicate").exit_code == 2);
    CHECK(run_sextic("evaluate " + kPaper + " --params 0 --bogus").exit_code == 2);
  }
  SECTION("help is not an error") {
    const auto r = run_sextic("evaluate --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("--params"));
  }
}

TEST_CASE("sextic fk prints the tool point, the frames and the links at a pose") {
  // The Panda at q = 0 by Franka's published kinematics: the flange (panda_link8) at (88, 0, 926) mm
  // (333 + 316 + 384 - 107 up, 82.5 - 82.5 + 88 forward), panda_link4 at (82.5, 0, 649), panda_link5
  // at (0, 0, 1033).
  if (!sextic_test::has_backend("urdf")) return;  // the Panda is a URDF robot
  const std::string config = std::string(SEXTIC_SOURCE_DIR) + "/configs/panda_shelf.yaml";
  const auto r = sextic_test::run_sextic("fk " + config + " --q 0,0,0,0,0,0,0 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto near = [](const nlohmann::json& v, double x, double y, double z) {
    return std::abs(v[0].get<double>() - x) < 1e-9 && std::abs(v[1].get<double>() - y) < 1e-9 &&
           std::abs(v[2].get<double>() - z) < 1e-9;
  };
  CHECK(near(j["tool"], 88.0, 0.0, 926.0));
  REQUIRE(j["frames"].size() == 7);
  std::map<std::string, nlohmann::json> links;
  for (const auto& link : j["links"]) links[link["name"].get<std::string>()] = link;
  CHECK(near(links.at("panda_link4")["origin"], 82.5, 0.0, 649.0));
  CHECK(near(links.at("panda_link5")["origin"], 0.0, 0.0, 1033.0));
  CHECK(near(links.at("panda_link8")["origin"], 88.0, 0.0, 926.0));
  // Without --q: the scenario's start; a wrong count is an input error naming the flag.
  const auto start = sextic_test::run_sextic("fk " + config);
  CHECK(start.exit_code == 0);
  CHECK_THAT(start.out, Catch::Contains("(motion.start)"));
  const auto bad = sextic_test::run_sextic("fk " + config + " --q 0,0");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--q"));
}
