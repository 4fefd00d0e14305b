#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "cli_helpers.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;
using std::numbers::pi;

namespace {

using sextic_test::edited_paper;

using sextic_test::line_of;

struct Failure {
  std::string message;
  int line;
  std::string field;
};

Failure parse_failure(const std::string& text) {
  try {
    (void)parse_scenario(text, "bad.yaml");
  } catch (const InputError& e) {
    CHECK(e.where().file == "bad.yaml");
    return {e.what(), e.where().line, e.field()};
  }
  FAIL("expected an InputError");
  return {};
}

}  // namespace

TEST_CASE("configs/paper.yaml holds the paper's experiment") {
  const Scenario s = load_scenario(std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml");
  CHECK(s.name == "paper");
  CHECK(s.robot.dof() == 6);
  CHECK(s.robot.convention() == DhConvention::modified);
  CHECK(s.robot.rows()[1].alpha == Approx(pi / 2));
  CHECK(s.robot.rows()[3].offset == Approx(-pi / 2));
  CHECK(s.robot.rows()[2].a == -264.0);
  CHECK(s.start[0] == Approx(2 * pi / 5));
  CHECK(s.goal[0] == Approx(-pi / 5));
  CHECK(s.goal[4] == Approx(pi / 4));
  CHECK(s.duration == 10.0);
  CHECK(s.samples == 101);
  CHECK(s.velocity_limit == std::vector<double>(6, 0.5));
  CHECK(s.acceleration_limit == std::vector<double>(6, 0.4));
  CHECK(s.weights.n1 == 1.0);
  CHECK(s.weights.n2 == 0.005);
  REQUIRE(s.obstacles.size() == 1);
  CHECK(std::get<Box>(s.obstacles[0]).center == Vec3(-400, -200, 0));
  CHECK(std::get<Box>(s.obstacles[0]).size == Vec3(300, 200, 500));
  CHECK(s.lower == std::vector<double>(6, -12e-5));
  CHECK(s.upper == std::vector<double>(6, 12e-5));
  CHECK(s.collision == "superquadric");
  CHECK(s.optimizer.name == "ga");
  CHECK(s.link_radius == 0.0);
  // The built-in copy is the same file.
  const Scenario builtin = paper_scenario();
  CHECK(builtin.start == s.start);
  CHECK(builtin.robot.rows().size() == s.robot.rows().size());
}

TEST_CASE("per-joint lists, joint limits and the standard convention parse") {
  std::string text =
      edited_paper("  velocity: 0.5               # rad/s, every joint", "  velocity: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]");
  text = edited_paper("convention: modified", "convention: standard");
  const Scenario s = parse_scenario(
      edited_paper("  link_radius: 0              # the paper's straight arm, no safety margin",
             "  link_radius: 25\n  joint_limits: [[-pi, pi], [-pi, pi], ~, [-pi, pi], [-pi, pi], [-pi, pi]]"),
      "ok.yaml");
  CHECK(s.link_radius == 25.0);
  CHECK(s.robot.joint_limits()[0]->upper == Approx(pi));
  CHECK_FALSE(s.robot.joint_limits()[2].has_value());
  const Scenario v = parse_scenario(
      edited_paper("  velocity: 0.5               # rad/s, every joint", "  velocity: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]"),
      "ok.yaml");
  CHECK(v.velocity_limit[5] == 1.0);
  CHECK(parse_scenario(text, "ok.yaml").robot.convention() == DhConvention::standard);
}

TEST_CASE("bad configs name the file, line and field") {
  SECTION("malformed YAML") {
    const auto f = parse_failure(edited_paper("  duration: 10", "  duration: [10"));
    CHECK_THAT(f.message, Catch::StartsWith("bad.yaml:") && Catch::Contains("malformed YAML"));
  }
  SECTION("a missing field") {
    const std::string text = edited_paper("  duration: 10\n", "");
    const auto f = parse_failure(text);
    CHECK(f.message ==
          "bad.yaml:" + std::to_string(line_of(text, "  start:")) + ":3: motion.duration: missing required field");
  }
  SECTION("an unknown field, with a suggestion") {
    const std::string text = edited_paper("  duration: 10", "  durration: 10");
    const auto f = parse_failure(text);
    CHECK(f.line == line_of(text, "durration"));
    CHECK(f.field == "motion.durration");
    CHECK_THAT(f.message, Catch::Contains("unknown field (did you mean 'duration'?)"));
  }
  SECTION("the wrong number of angles for the robot") {
    const std::string text = edited_paper("start: [2*pi/5, pi/4, pi/2, 0, 0, 0]", "start: [2*pi/5, pi/4, pi/2, 0, 0]");
    const auto f = parse_failure(text);
    CHECK(f.message == "bad.yaml:" + std::to_string(line_of(text, "start:")) +
                           ":10: motion.start: expected 6 joint angles (one per joint of the robot), got 5");
  }
  SECTION("a non-number") {
    const std::string text = edited_paper("  duration: 10", "  duration: ten");
    const auto f = parse_failure(text);
    CHECK(f.line == line_of(text, "duration: ten"));
    CHECK(f.field == "motion.duration");
    CHECK_THAT(f.message, Catch::Contains("expected a number or expression: unknown name 'ten'"));
  }
  SECTION("a non-number inside a list") {
    const std::string text = edited_paper("center: [-400, -200, 0]", "center: [-400, oops, 0]");
    const auto f = parse_failure(text);
    CHECK(f.field == "obstacles[0].center[1]");
    CHECK(f.line == line_of(text, "oops"));
  }
  SECTION("a negative duration") {
    const auto f = parse_failure(edited_paper("  duration: 10", "  duration: -1"));
    CHECK(f.field == "motion.duration");
    CHECK_THAT(f.message, Catch::EndsWith("must be positive, got -1"));
  }
  SECTION("fewer than 2 samples") {
    const auto f = parse_failure(edited_paper("  samples: 101", "  samples: 1"));
    CHECK_THAT(f.message, Catch::EndsWith("motion.samples: at least 2 samples are needed, got 1"));
  }
  SECTION("a fractional sample count") {
    const auto f = parse_failure(edited_paper("  samples: 101", "  samples: 10.5"));
    CHECK_THAT(f.message, Catch::EndsWith("motion.samples: expected a whole number, got 10.5"));
  }
  SECTION("a zero side length") {
    const auto f = parse_failure(edited_paper("size: [300, 200, 500]", "size: [300, 0, 500]"));
    CHECK(f.field == "obstacles[0].size[1]");
  }
  SECTION("bounds with lower above upper") {
    const auto f = parse_failure(edited_paper("  lower: -12e-5", "  lower: 13e-5"));
    CHECK_THAT(f.message, Catch::Contains("lower bound of joint 1 must be below its upper bound"));
  }
  SECTION("an unknown convention") {
    const auto f = parse_failure(edited_paper("convention: modified", "convention: craig"));
    CHECK_THAT(f.message, Catch::EndsWith("robot.convention: 'craig' is not one of: modified, standard"));
  }
  SECTION("a start outside the joint limits") {
    const auto f = parse_failure(edited_paper("  link_radius: 0              # the paper's straight arm, no safety margin",
                                        "  joint_limits: [[-1, 1], [-1, 1], [-1, 1], [-1, 1], [-1, 1], [-1, 1]]"));
    CHECK(f.field == "motion.start[0]");
    CHECK_THAT(f.message, Catch::Contains("outside its limits"));
  }
  SECTION("a duplicated key") {
    const auto f = parse_failure(edited_paper("  samples: 101", "  samples: 101\n  samples: 50"));
    CHECK_THAT(f.message, Catch::EndsWith("motion.samples: duplicated key"));
  }
  SECTION("an empty file") {
    const auto f = parse_failure("");
    CHECK_THAT(f.message, Catch::Contains("the file is empty"));
  }
}

TEST_CASE("a missing file is an InputError naming it") {
  CHECK_THROWS_WITH(load_scenario("/nonexistent/x.yaml"), "/nonexistent/x.yaml: cannot open the file");
}

TEST_CASE("obstacles of every shape, rotations and collision_time parse") {
  const std::string text =
      edited_paper("  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}",
             "  - {type: box, center: [-400, -200, 0], size: [300, 200, 500], rpy: [0, 0, pi/2]}\n"
             "  - {type: sphere, center: [0, 300, 200], radius: 50}\n"
             "  - {type: cylinder, center: [300, 0, 0], radius: 40, length: 600, rpy: [pi/2, 0, 0]}\n"
             "collision_time: continuous\ncertify_tolerance: 0.25");
  const Scenario s = parse_scenario(text, "ok.yaml");
  REQUIRE(s.obstacles.size() == 3);
  const Box& box = std::get<Box>(s.obstacles[0]);
  CHECK((box.rotation * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-12);
  CHECK(std::get<Sphere>(s.obstacles[1]).radius == 50.0);
  const Cylinder& c = std::get<Cylinder>(s.obstacles[2]);
  CHECK(c.length == 600.0);
  CHECK((c.rotation * Vec3::UnitZ() - Vec3(0, -1, 0)).norm() < 1e-12);  // roll 90 deg: z -> -y
  CHECK(s.collision_time == CollisionTime::continuous);
  CHECK(s.certify_tolerance == 0.25);

  SECTION("bad shapes") {
    auto fail = [&](const std::string& from, const std::string& to) {
      return parse_failure(
          edited_paper("  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}", "  - " + from + to));
    };
    CHECK_THAT(
        fail("{type: cone, center: [0, 0, 0]}", "").message,
        Catch::Contains("obstacles[0].type: 'cone' is not a known obstacle type (known: box, sphere, cylinder)"));
    CHECK_THAT(fail("{type: sphere, center: [0, 0, 0], radius: -1}", "").message,
               Catch::Contains("obstacles[0].radius: must be positive"));
    CHECK_THAT(fail("{type: cylinder, center: [0, 0, 0], radius: 1}", "").message,
               Catch::Contains("obstacles[0].length: missing required field"));
    CHECK_THAT(fail("{type: box, center: [0, 0, 0], size: [1, 1, 1], rpy: [0, 0]}", "").message,
               Catch::Contains("obstacles[0].rpy: expected 3 angles [roll, pitch, yaw], got 2"));
    CHECK_THAT(fail("{type: sphere, center: [0, 0, 0], radius: 1, size: 3}", "").message,
               Catch::Contains("obstacles[0].size: unknown field"));
  }
  SECTION("bad collision_time") {
    const auto f = parse_failure(edited_paper("collision: superquadric", "collision: superquadric\ncollision_time: always"));
    CHECK_THAT(f.message, Catch::EndsWith("collision_time: 'always' is not one of: samples, continuous"));
  }
}

TEST_CASE("a suite where a scenario is expected says so, not 'unknown field'") {
  const std::string suite = "name: s\nseeds: 2\nscenarios:\n  - s.yaml\nsolvers:\n  - {label: ga, optimizer: ga}\n";
  CHECK_THROWS_WITH(parse_scenario(suite, "s.yaml"),
                    Catch::Contains("s.yaml:1:1") && Catch::Contains("this is a bench suite") &&
                        !Catch::Contains("unknown field"));
}
