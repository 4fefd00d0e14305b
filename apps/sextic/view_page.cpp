#include "view_page.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <fstream>
#include <sstream>

#include "cli_common.hpp"
#include "json_output.hpp"
#include "sextic/support/error.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "web_assets.hpp"

namespace sextic::cli {
namespace {

// Positions are rounded to 0.1 um: far below anything visible, and it halves the page's size.
double round_mm(double x) { return std::round(x * 1e4) / 1e4; }

// The checker's superquadric of each obstacle, for drawing (SuperquadricChecker::surface): the
// conservative variant's scaled one when the checker is conservative. For a robot with capsules the
// checker keeps one copy per capsule radius: the one drawn is not inflated (link_radius is 0
// there), as docs/view.md says.
nlohmann::json superquadrics(const Scenario& s, const CollisionChecker& checker) {
  nlohmann::json out = nlohmann::json::array();
  const bool conservative = checker.measure() == ClearanceMeasure::conservative;
  for (const Obstacle& o : s.obstacles) {
    const SuperquadricChecker::Surface surface = SuperquadricChecker::surface(o, s.link_radius, conservative);
    out.push_back({{"half", json_of(surface.half)}, {"exponent", surface.exponent}});
  }
  return out;
}

std::string escape_for_script(std::string text) {
  // Inside <script>, "</" could end the element and "<!--" (with "<script") switch the parser into
  // its script-data escape states, which swallow the rest of the page. JSON has '<' only inside
  // strings, where "\u003c" is the same character: none is left.
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string escape_html(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string page(std::string_view title, const nlohmann::json& data, std::string_view script,
                 std::string_view script_src) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>" << escape_html(title) << "</title>\n</head>\n<body>\n"
       << "<noscript>This page needs JavaScript.</noscript>\n"
       << "<script type=\"application/json\" id=\"sextic-data\">" << escape_for_script(data.dump()) << "</script>\n";
  if (script_src.empty())
    html << "<script>" << script << "</script>\n";
  else
    html << "<script src=\"" << escape_html(script_src) << "\"></script>\n";
  html << "</body>\n</html>\n";
  return html.str();
}

const nlohmann::json& field(const nlohmann::json& j, const char* name, const std::filesystem::path& path) {
  if (!j.is_object() || !j.contains(name))
    throw InputError({path.string(), 0, 0}, name, "missing: not a plan's result.json");
  return j[name];
}

}  // namespace

nlohmann::json view_data(const TrajectoryProblem& problem, const nlohmann::json& result) {
  const Scenario& s = problem.scenario();
  const Robot& robot = s.robot;
  const std::size_t n = problem.joints();
  const auto g = result.at("params").get<std::vector<double>>();
  if (g.size() != problem.dimension())
    throw InputError({}, "params",
                     "has " + std::to_string(g.size()) + " values, expected " + std::to_string(problem.dimension()) +
                         " (" + problem.parameterization().layout() + ")");
  // The page's closest approach and collisions come from this evaluation, so it must be the run's.
  const Evaluation e = problem.evaluate(g);
  const nlohmann::json& recorded = result.at("fitness");
  if (recorded.is_number() && std::isfinite(e.fitness) &&
      std::abs(recorded.get<double>() - e.fitness) > 1e-12 * (1.0 + std::abs(e.fitness)))
    throw InputError({}, "fitness",
                     "result.json says " + recorded.dump() + " but its parameters give " +
                         nlohmann::json(e.fitness).dump() + " with its config: the result or the config was changed");

  const Trajectory trajectory = problem.trajectory(g);
  const std::vector<double> times = problem.sample_times(g);
  const std::size_t points = robot.arm_point_count();
  const std::vector<LinkCapsule>& capsules = problem.capsules();
  const std::size_t links = capsules.size();
  const CollisionChecker& checker = problem.checker();
  // The checker's clearance of one link alone: the same checker over a two-point arm of that
  // link's radius (for the polyline: the problem's own checker on the segment).
  std::vector<std::unique_ptr<CollisionChecker>> single;
  std::vector<double> single_radius;
  std::vector<std::size_t> single_of(links);
  for (std::size_t i = 0; i < links; ++i) {
    const auto it = std::find(single_radius.begin(), single_radius.end(), capsules[i].radius);
    single_of[i] = static_cast<std::size_t>(it - single_radius.begin());
    if (it != single_radius.end()) continue;
    single_radius.push_back(capsules[i].radius);
    single.push_back(
        make_checker(s.collision, World{s.obstacles, capsules[i].radius}, s.collision_options, s.collision_where));
  }

  nlohmann::json q = nlohmann::json::array(), qd = nlohmann::json::array(), qdd = nlohmann::json::array();
  std::vector<std::vector<double>> qs(n), qds(n), qdds(n);
  nlohmann::json poses = nlohmann::json::array(), tip = nlohmann::json::array();
  std::vector<std::vector<double>> clearance(links);
  std::vector<std::vector<int>> clearance_obstacle(links);
  // The exact distances to the true shapes, per link and sample (the library's geometry report).
  const DistanceProfile exact = distance_profile(problem, g);
  nlohmann::json collision = nlohmann::json::array();
  std::vector<double> qv(n), qdv(n), qddv(n);
  std::vector<Vec3> arm(points);
  // The sample and link of the smallest exact distance, for marking it.
  double best_distance = std::numeric_limits<double>::infinity();
  std::size_t best_distance_sample = 0;
  int best_distance_link = -1, best_distance_obstacle = -1;
  for (std::size_t k = 0; k < times.size(); ++k) {
    trajectory.positions(times[k], qv);
    trajectory.velocities(times[k], qdv);
    trajectory.accelerations(times[k], qddv);
    for (std::size_t j = 0; j < n; ++j) {
      qs[j].push_back(qv[j]);
      qds[j].push_back(qdv[j]);
      qdds[j].push_back(qddv[j]);
    }
    robot.arm_points(qv, arm);
    nlohmann::json flat = nlohmann::json::array();
    for (const Vec3& p : arm)
      for (int c = 0; c < 3; ++c) flat.push_back(round_mm(p[c]));
    poses.push_back(std::move(flat));
    const Vec3 t = robot.end_effector(qv);
    for (int c = 0; c < 3; ++c) tip.push_back(round_mm(t[c]));
    for (std::size_t i = 0; i < links; ++i) {
      const Vec3 link[2] = {arm[capsules[i].a], arm[capsules[i].b]};
      const PoseClearance c = single[single_of[i]]->clearance(std::span<const Vec3>(link, 2));
      clearance[i].push_back(c.clearance);
      clearance_obstacle[i].push_back(c.obstacle);
      if (const double d = exact.distance[i][k]; d < best_distance) {
        best_distance = d;
        best_distance_sample = k;
        best_distance_link = static_cast<int>(i);
        best_distance_obstacle = exact.obstacle[i][k];
      }
    }
    collision.push_back(checker.in_collision(arm));
  }
  auto numbers = [](const std::vector<std::vector<double>>& rows) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& row : rows) {
      nlohmann::json r = nlohmann::json::array();
      for (double x : row) r.push_back(number_or_null(x));
      out.push_back(std::move(r));
    }
    return out;
  };

  // The closest pair of points between a link and an obstacle's true shape at sample k.
  auto closest_pair = [&](std::size_t k, int link, int obstacle) -> nlohmann::json {
    if (link < 0 || obstacle < 0) return nullptr;
    const ClosestPoints pair = closest_points(problem, g, times[k], link, obstacle);
    return {{"link_point", json_of(pair.link_point)}, {"obstacle_point", json_of(pair.obstacle_point)}};
  };
  auto sample_of = [&](double time) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < times.size(); ++k)
      if (std::abs(times[k] - time) < std::abs(times[best] - time)) best = k;
    return best;
  };

  nlohmann::json j;
  j["format"] = "sextic-view 1";
  nlohmann::json summary;
  for (const char* key : {"optimizer", "options", "seed", "threads", "checker", "params", "evaluations", "wall_seconds",
                          "stop_reason", "feasible", "fitness", "f_theta", "f_c", "collision", "max_velocity",
                          "max_acceleration", "min_clearance", "certified_collision_free", "continuous_min_clearance"})
    if (result.contains(key)) summary[key] = result[key];
  summary["min_distance"] = number_or_null(e.min_distance);
  if (result.contains("config")) summary["config_path"] = result["config"].value("path", "");
  if (result.contains("run_id")) summary["run_id"] = result["run_id"];
  j["summary"] = summary;
  j["history"] = result.value("history", nlohmann::json::array());
  j["scenario"] = to_json(s);
  j["superquadrics"] = superquadrics(s, checker);
  nlohmann::json link_names = nlohmann::json::array();
  for (std::size_t i = 0; i < links; ++i) link_names.push_back(describe_link(s, static_cast<int>(i)));
  j["links"] = link_names;
  nlohmann::json joint_limits = nlohmann::json::array();
  for (const auto& l : robot.joint_limits())
    joint_limits.push_back(l ? nlohmann::json{l->lower, l->upper} : nlohmann::json(nullptr));
  j["limits"] = {{"velocity", s.velocity_limit}, {"acceleration", s.acceleration_limit}, {"position", joint_limits}};
  j["times"] = std::vector<double>(times.begin(), times.end());
  j["q"] = numbers(qs);
  j["qd"] = numbers(qds);
  j["qdd"] = numbers(qdds);
  j["poses"] = std::move(poses);
  j["tip"] = std::move(tip);
  j["clearance"] = numbers(clearance);
  j["clearance_obstacle"] = clearance_obstacle;
  j["distance"] = numbers(exact.distance);
  j["distance_obstacle"] = exact.obstacle;
  j["collision"] = std::move(collision);
  // The closest approach in the checker's measure (what the planner saw, as in result.json) and in
  // exact distance to the true shapes (which can differ: the superquadric cuts a box's edges).
  if (e.min_clearance_link >= 0) {
    const std::size_t k = sample_of(e.min_clearance_time);
    j["closest"] = {{"sample", k},
                    {"time", e.min_clearance_time},
                    {"link", e.min_clearance_link},
                    {"link_name", describe_link(s, e.min_clearance_link)},
                    {"obstacle", e.min_clearance_obstacle},
                    {"other_link", e.min_clearance_other_link},
                    {"other_link_name", describe_link(s, e.min_clearance_other_link)},
                    {"clearance", number_or_null(e.min_clearance)},
                    {"points", closest_pair(k, e.min_clearance_link, e.min_clearance_obstacle)}};
  } else {
    j["closest"] = nullptr;
  }
  if (best_distance_link >= 0) {
    j["closest_exact"] = {{"sample", best_distance_sample},
                          {"time", times[best_distance_sample]},
                          {"link", best_distance_link},
                          {"link_name", describe_link(s, best_distance_link)},
                          {"obstacle", best_distance_obstacle},
                          {"distance", number_or_null(best_distance)},
                          {"points", closest_pair(best_distance_sample, best_distance_link, best_distance_obstacle)}};
  } else {
    j["closest_exact"] = nullptr;
  }
  j["first_collision"] = to_json(e, s).at("first_collision");
  j["certification"] = to_json(e, s).at("certification");
  j["continuous_first_contact_time"] = e.certification.first_contact_time
                                           ? nlohmann::json(*e.certification.first_contact_time)
                                           : nlohmann::json(nullptr);
  return j;
}

std::string view_html(const nlohmann::json& data, std::string_view script_src) {
  const std::string name = data.contains("scenario") ? data["scenario"].value("name", "") : "";
  const std::string optimizer = data.contains("summary") ? data["summary"].value("optimizer", "") : "";
  return page("sextic view: " + name + " (" + optimizer + ")", data, script_src.empty() ? web_view_script() : "",
              script_src);
}

std::string report_html(const nlohmann::json& data) {
  return page("sextic bench: " + data.value("suite", std::string()), data, web_report_script(), {});
}

nlohmann::json read_result(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string(), 0, 0}, "", "cannot read the file (is this a 'sextic plan --out' folder?)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError({path.string(), 0, 0}, "", "not valid JSON");
  for (const char* key : {"params", "fitness", "optimizer", "config", "scenario"}) field(j, key, path);
  return j;
}

Scenario scenario_of_result(const nlohmann::json& result, const std::filesystem::path& path) {
  const nlohmann::json& config = field(result, "config", path);
  if (!config.is_object() || !config.contains("text") || !config["text"].is_string())
    throw InputError({path.string(), 0, 0}, "config.text", "missing: the result does not record its config");
  const std::string source = config.value("path", path.string());
  Scenario scenario = parse_scenario(config["text"].get<std::string>(), source);
  // The files it names are found from the absolute path; it is named as plan was given it.
  if (config.contains("given") && config["given"].is_string()) scenario.source = config["given"].get<std::string>();
  // A --collision override at plan time is recorded in the scenario echo.
  const std::string checker = result["scenario"].value("collision", scenario.collision);
  if (checker != scenario.collision) {
    scenario.collision = checker;
    scenario.collision_options.clear();
    scenario.collision_where = SourceLocation{};
  }
  return scenario;
}

}  // namespace sextic::cli
