#include <catch2/catch.hpp>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "cli_helpers.hpp"
#include "sextic/bench/bench.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/config/scenario_reader.hpp"

using namespace sextic;
namespace fs = std::filesystem;
using sextic_test::run_sextic;

extern char** environ;

namespace {

using sextic_test::edited_paper;

std::string message_for(const std::string& text) {
  try {
    (void)parse_scenario(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("hostile config values get exact messages") {
  const std::string duration = "  duration: 10";
  const int line = sextic_test::line_of(sextic_test::paper_yaml(), duration);
  const std::string at = "bad.yaml:" + std::to_string(line) + ":13: motion.duration: ";
  CHECK(message_for(edited_paper(duration, "  duration: nan")) ==
        at + "expected a number or expression: unknown name 'nan' (known: pi, e, deg(x)) in 'nan'");
  CHECK(message_for(edited_paper(duration, "  duration: .inf")) ==
        at + "expected a number or expression: malformed number '.' in '.inf'");
  CHECK(message_for(edited_paper(duration, "  duration: 1e999")) ==
        at + "expected a number or expression: value is not finite");
  CHECK(message_for(edited_paper(duration, "  duration: 0")) == at + "must be positive, got 0");
  CHECK(message_for(edited_paper(duration, "  duration: [1, 2]")) == at + "expected a number, got a list");
  CHECK_THAT(message_for(edited_paper("start: [2*pi/5, pi/4, pi/2, 0, 0, 0]", "start: []")),
             Catch::EndsWith("motion.start: expected 6 joint angles (one per joint of the robot), got 0"));
  CHECK_THAT(message_for(edited_paper("  velocity: 0.5               # rad/s, every joint", "  velocity: 0")),
             Catch::EndsWith("limits.velocity: must be positive"));
  std::string many_rows = "  dh:\n";
  for (int i = 0; i < 40; ++i) many_rows += "    - {a: 1, alpha: 0, d: 0}\n";
  std::string text = sextic_test::paper_yaml();
  const auto begin = text.find("  dh:\n"), end = text.find("  link_radius");
  text.replace(begin, end - begin, many_rows);
  CHECK_THAT(message_for(text), Catch::EndsWith("robot.dh: at most 16 joints are supported, got 40"));
  CHECK_THAT(message_for(edited_paper("  samples: 101", "  samples: 1e12")),
             Catch::EndsWith("motion.samples: at most 10000 samples, got 1e12"));
  CHECK_THAT(message_for(edited_paper("  n1: 1 ", "  n1: -1 ")), Catch::EndsWith("fitness.n1: must not be negative, got -1"));
  CHECK_THAT(message_for(edited_paper("collision: superquadric", "collison: superquadric")),
             Catch::Contains("collison: unknown field (did you mean 'collision'?)"));
  const auto dir = sextic_test::temp_dir("reliability_dir");
  CHECK_THROWS_WITH(load_scenario(dir), dir.string() + ": is a directory, not a config file");
  fs::remove_all(dir);
}

TEST_CASE("degenerate geometry: zero-length links, segments on faces and edges") {
  if (!sextic_test::has_backend("fcl")) return;
  // A zero-length row in the middle adds no segment and changes nothing else.
  const Robot a({{0, 0, 100, 0}, {0, 0, 0, 0}, {50, 0, 0, 0}}, DhConvention::modified);
  CHECK(a.arm_point_count() == 3);
  std::array<Vec3, 3> points;
  a.arm_points(std::array<double, 3>{0.3, 0.2, 0.1}, points);
  CHECK(points[2].allFinite());

  const Box box{Vec3::Zero(), Vec3(200, 100, 50), Mat3::Identity()};
  const World world{{box}, 0.0};
  const SuperquadricChecker sq(world), conservative(world, true);
  const auto fcl_checker = make_checker("fcl", world);
  const CollisionChecker& fcl = *fcl_checker;
  const std::vector<std::array<Vec3, 2>> segments{
      {Vec3(100, -20, -10), Vec3(100, 20, 10)},   // lying on the face x = 100
      {Vec3(100, 50, -100), Vec3(100, 50, 100)},  // along the edge x = 100, y = 50
      {Vec3(100, 50, 25), Vec3(300, 200, 100)},   // touching only the corner
      {Vec3(0, 0, 0), Vec3(0, 0, 0)},             // a point inside
  };
  for (const auto& s : segments) {
    const double exact = segment_signed_distance(box, s[0], s[1]);
    CHECK((std::abs(exact) < 1e-6 || exact < 0));
    CHECK(std::isfinite(sq.clearance(s).clearance));
    CHECK(std::isfinite(fcl.clearance(s).clearance));
    if (sq.in_collision(s)) CHECK(conservative.in_collision(s));
  }
  CHECK(sq.in_collision(segments[3]));
  CHECK(fcl.in_collision(segments[3]));
}

TEST_CASE("G on the bounds and a very long duration evaluate to finite numbers") {
  Scenario s = paper_scenario();
  const TrajectoryProblem problem(s);
  for (const auto& g : {std::vector<double>(6, 12e-5), std::vector<double>(6, -12e-5)}) {
    const Evaluation e = problem.evaluate(g);
    CHECK(e.error.empty());
    CHECK(std::isfinite(e.cost));
    CHECK(std::isfinite(e.max_velocity));
    CHECK_FALSE(e.within_acceleration_limit);  // far beyond the limits, but computed
  }
  s.duration = 1e6;
  const TrajectoryProblem slow(s);
  const Evaluation e = slow.evaluate(std::vector<double>(6, 0.0));
  CHECK(e.error.empty());
  CHECK(std::isfinite(e.fitness));
  CHECK(e.max_velocity < 1e-5);
  CHECK_THROWS_WITH(problem.fitness(std::vector<double>{std::nan(""), 0, 0, 0, 0, 0}),
                    "G of joint 1 is not a finite number");
  // Finite, but the angle G (T/2)^6 overflows (found by fuzz_evaluate: NaN poses made FCL abort).
  CHECK_THROWS_WITH(problem.evaluate(std::vector<double>{9.2e305, 0, 0, 0, 0, 0}),
                    "G of joint 1 is too large: it adds more than 1e4 rad to the joint angle");
  if (sextic_test::has_backend("fcl")) {
    const auto fcl = make_checker("fcl", World{s.obstacles, 0.0});
    CHECK_THROWS_AS(fcl->in_collision(std::array<Vec3, 2>{Vec3(std::nan(""), 0, 0), Vec3::Zero()}),
                    std::invalid_argument);
  }
}

TEST_CASE("a start pose in collision is reported before any optimization") {
  const std::string text = edited_paper("  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}",
                                  "  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}\n"
                                  "  - {type: sphere, center: [0, 0, 100], radius: 30}");
  const auto dir = sextic_test::temp_dir("start_collision");
  std::ofstream(dir / "s.yaml") << text;
  const auto r = run_sextic("plan " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  CHECK(r.exit_code == 2);
  const std::string line = std::to_string(sextic_test::line_of(text, "  start:"));
  CHECK_THAT(r.err, Catch::Contains((dir / "s.yaml").string() + ":" + line +
                                    ":10: motion.start: the start pose is already in "
                                    "collision (arm segment 0 with obstacle 1, superquadric checker)"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("SIGINT during plan writes the best so far, whole, and says so") {
  const auto dir = sextic_test::temp_dir("plan_sigint");
  std::vector<std::string> args{sextic_test::sextic_binary(),
                                "plan",
                                std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml",
                                "-o",
                                "generations=10000000",
                                "-o",
                                "stall_generations=0",
                                "--threads",
                                "1",
                                "--out",
                                (dir / "out").string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, (dir / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (dir / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, sextic_test::sextic_binary().c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_THAT(sextic_test::read_file(dir / "stderr"),
             Catch::Contains("interrupted after") && Catch::Contains("best trajectory found so far"));
  const auto result = nlohmann::json::parse(sextic_test::read_file(dir / "out" / "result.json"));
  CHECK(result["stop_reason"] == "interrupted");
  CHECK(result["feasible"] == true);
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}

namespace {
class Throwing final : public Optimizer {
 public:
  StopReason minimize(Objective&, std::uint64_t) override { throw std::runtime_error("solver blew up"); }
};
class NanPoints final : public Optimizer {
 public:
  StopReason minimize(Objective& objective, std::uint64_t) override {
    (void)objective(std::vector<double>(objective.dimension(), std::nan("")));
    return {StopCause::other, "done"};
  }
};
const bool registered =
    register_optimizer({.name = "test_throws",
                        .description = "throws (tests only)",
                        .make = [](const Options&) { return std::make_unique<Throwing>(); }}) &&
    register_optimizer({.name = "test_nan", .description = "evaluates NaN (tests only)", .make = [](const Options&) {
                          return std::make_unique<NanPoints>();
                        }});
}  // namespace

TEST_CASE("a solver that throws or feeds NaN is a failed run with its reason, and the bench goes on") {
  REQUIRE(registered);
  const auto dir = sextic_test::temp_dir("bench_failures");
  std::ofstream(dir / "s.yaml") << "name: failing\nseeds: 2\nscenarios: [" << SEXTIC_SOURCE_DIR
                                << "/configs/paper.yaml]\n"
                                << "solvers:\n  - {optimizer: test_throws}\n  - {optimizer: test_nan}\n"
                                << "  - {optimizer: ga, options: {generations: 2}}\n";
  const bench::Suite suite = bench::load_suite(dir / "s.yaml");
  const auto summary = bench::run_suite(suite, dir / "out", bench::RunOptions{});
  CHECK(summary.ran == 6);
  CHECK(summary.failed == 4);
  const auto runs = bench::read_log(dir / "out" / "runs.jsonl");
  REQUIRE(runs.size() == 6);
  for (const auto& r : runs) {
    if (r.optimizer == "test_throws") CHECK(r.error == "solver blew up");
    if (r.optimizer == "test_nan") CHECK(r.error == "G of joint 1 is not a finite number");
    if (r.optimizer == "ga") CHECK(r.error.empty());
    if (!r.error.empty()) CHECK_FALSE(r.feasible);
  }
  const std::string log = sextic_test::read_file(dir / "out" / "runs.jsonl");
  CHECK(log.find(":nan") == std::string::npos);  // JSON has no NaN: a value that is not finite is null
  CHECK(log.find("NaN") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a symlink loop as a scenario or a scene is an input error naming the file and the field") {
  const fs::path dir = sextic_test::temp_dir("symlink_loop");
  fs::create_symlink("b.yaml", dir / "a.yaml");
  fs::create_symlink("a.yaml", dir / "b.yaml");
  fs::create_symlink("y.scene", dir / "x.scene");
  fs::create_symlink("x.scene", dir / "y.scene");
  const auto scenario = run_sextic("evaluate " + (dir / "a.yaml").string() + " --params 0,0,0,0,0,0");
  CHECK(scenario.exit_code == 2);
  CHECK_THAT(scenario.err, Catch::Contains("a.yaml: cannot open the file: Too many levels of symbolic links"));
  std::ofstream(dir / "p.yaml") << edited_paper("collision: superquadric", "scene: x.scene\ncollision: superquadric");
  const auto scene = run_sextic("evaluate " + (dir / "p.yaml").string() + " --params 0,0,0,0,0,0");
  CHECK(scene.exit_code == 2);
  CHECK_THAT(scene.err, Catch::Contains("p.yaml:37:8: scene: cannot read") &&
                            Catch::Contains("x.scene': Too many levels of symbolic links"));
  CHECK_THAT(scene.err, !Catch::Contains("filesystem error"));
}
