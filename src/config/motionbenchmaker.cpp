// MotionBenchMaker problems as scenarios (sextic/config/motionbenchmaker.hpp, docs/motionbenchmaker.md).

#include "sextic/config/motionbenchmaker.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <map>
#include <numbers>
#include <optional>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config/input_file.hpp"
#include "config/yaml_reader.hpp"
#include "sextic/config/moveit_scene.hpp"
#include "sextic/config/scenario_reader.hpp"
#include "sextic/config/urdf.hpp"
#include "sextic/problem/geometry_report.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {
// The importer's helpers in a namespace of their own: the library is a unity build, and these
// short names (Pose, list, exact) would meet other files' helpers.
namespace mbm_import {
namespace {

using detail::indexed;
using detail::Reader;

SrdfReader& installed_srdf_reader() {
  static SrdfReader reader = nullptr;
  return reader;
}

// Round-trip exact: the scenario and scene files give back the very doubles read.
std::string exact(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;  // the shortest text that reads back as v
  return std::string(buffer, end);
}

std::string list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + exact(values[i]);
  return out + "]";
}

// Published acceleration limits (rad/s^2) of robots whose URDF carries none, by the URDF's robot
// name: the importer's default when --acceleration is not given.
struct PublishedAccelerations {
  const char* robot;
  std::vector<double> values;
  const char* source;
};
const std::vector<PublishedAccelerations>& published_accelerations() {
  static const std::vector<PublishedAccelerations> table{
      {"panda", {15, 7.5, 10, 12.5, 15, 20, 20}, "Franka's published values (\"Limits for Panda\")"},
  };
  return table;
}

// A position [x, y, z] or {x, y, z}; an orientation [x, y, z, w] or {x, y, z, w} (the message's order).
std::vector<double> read_tuple(const Reader& r, const YAML::Node& node, const std::string& field,
                               const std::vector<const char*>& keys) {
  if (node.IsMap()) {
    std::vector<double> v;
    for (const char* k : keys) v.push_back(r.number(r.require(node, k, field), field + "." + k));
    return v;
  }
  return r.numbers(node, field, keys.size(), keys.size() == 3 ? "coordinates [x, y, z]" : "quaternion [x, y, z, w]");
}

struct Pose {
  std::vector<double> position, orientation;  // m; x, y, z, w
};

Pose read_message_pose(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.expect_map(node, field);
  Pose p{read_tuple(r, r.require(node, "position", field), field + ".position", {"x", "y", "z"}),
         read_tuple(r, r.require(node, "orientation", field), field + ".orientation", {"x", "y", "z", "w"})};
  const double norm = std::sqrt(p.orientation[0] * p.orientation[0] + p.orientation[1] * p.orientation[1] +
                                p.orientation[2] * p.orientation[2] + p.orientation[3] * p.orientation[3]);
  if (!(std::abs(norm - 1.0) < 1e-3))
    r.fail(node, field + ".orientation", "is not a unit quaternion (norm " + exact(norm) + ")");
  return p;
}

// shape_msgs/SolidPrimitive's type: its name or its number.
std::string primitive_type(const Reader& r, const YAML::Node& node, const std::string& field) {
  const std::string t = r.text(node, field);
  static const std::map<std::string, std::string> numbered{
      {"1", "box"}, {"2", "sphere"}, {"3", "cylinder"}, {"4", "cone"}};
  if (const auto it = numbered.find(t); it != numbered.end()) return it->second;
  std::string lower = t;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

struct Scene {
  std::string text;  // MoveIt .scene
  std::vector<std::string> objects;
  std::vector<std::pair<std::string, std::string>> allowed;  // the ACM's allowed robot link pairs
};

Scene read_scene(const std::filesystem::path& path, const std::string& name) {
  const std::string text = detail::read_input_file(path, "MotionBenchMaker scene");
  const YAML::Node root = detail::load_single_document(text, path.string());
  const Reader r(path.string());
  r.expect_map(root, "");
  Scene scene;
  std::ostringstream out;
  out << name << "\n";
  const YAML::Node world = root["world"];
  const YAML::Node objects = world.IsMap() ? world["collision_objects"] : YAML::Node();
  if (objects.IsDefined() && !objects.IsNull()) {
    if (!objects.IsSequence()) r.fail(objects, "world.collision_objects", "expected a list");
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const YAML::Node o = objects[i];
      const std::string field = indexed("world.collision_objects", i);
      r.expect_map(o, field);
      const std::string id = o["id"].IsDefined() ? r.text(o["id"], field + ".id") : "object" + std::to_string(i);
      for (const char* unsupported : {"meshes", "planes"})
        if (const YAML::Node n = o[unsupported]; n.IsDefined() && n.IsSequence() && n.size() > 0)
          r.fail(n, field + "." + unsupported,
                 std::string("object '") + id + "' has " + unsupported +
                     ": only box, sphere and cylinder primitives are supported");
      const YAML::Node primitives = o["primitives"], poses = o["primitive_poses"];
      const std::size_t count = primitives.IsSequence() ? primitives.size() : 0;
      if (!poses.IsSequence() || poses.size() != count)
        r.fail(poses.IsDefined() ? poses : o, field + ".primitive_poses",
               "expected one pose per primitive (" + std::to_string(count) + ")");
      scene.objects.push_back(id);
      out << "* " << id << "\n";
      if (const YAML::Node pose = o["pose"]; pose.IsDefined()) {
        const Pose p = read_message_pose(r, pose, field + ".pose");
        out << exact(p.position[0]) << " " << exact(p.position[1]) << " " << exact(p.position[2]) << "\n"
            << exact(p.orientation[0]) << " " << exact(p.orientation[1]) << " " << exact(p.orientation[2]) << " "
            << exact(p.orientation[3]) << "\n";
      }
      out << count << "\n";
      for (std::size_t k = 0; k < count; ++k) {
        const std::string pf = indexed(field + ".primitives", k);
        r.expect_map(primitives[k], pf);
        const std::string type = primitive_type(r, r.require(primitives[k], "type", pf), pf + ".type");
        const YAML::Node dims = r.require(primitives[k], "dimensions", pf);
        std::vector<double> d;
        if (type == "box") {
          d = r.numbers(dims, pf + ".dimensions", 3, "sizes [x, y, z]");
          out << "box\n" << exact(d[0]) << " " << exact(d[1]) << " " << exact(d[2]) << "\n";
        } else if (type == "sphere") {
          d = r.numbers(dims, pf + ".dimensions", 1, "[radius]");
          out << "sphere\n" << exact(d[0]) << "\n";
        } else if (type == "cylinder") {
          // shape_msgs: [height, radius]; the .scene format: radius, then length.
          d = r.numbers(dims, pf + ".dimensions", 2, "[height, radius]");
          out << "cylinder\n" << exact(d[1]) << " " << exact(d[0]) << "\n";
        } else {
          r.fail(primitives[k]["type"], pf + ".type", "'" + type + "' is not supported (box, sphere and cylinder are)");
        }
        for (std::size_t j = 0; j < d.size(); ++j)
          if (!(d[j] > 0.0)) r.fail(dims[j], indexed(pf + ".dimensions", j), "must be positive");
        const Pose p = read_message_pose(r, poses[k], indexed(field + ".primitive_poses", k));
        out << exact(p.position[0]) << " " << exact(p.position[1]) << " " << exact(p.position[2]) << "\n"
            << exact(p.orientation[0]) << " " << exact(p.orientation[1]) << " " << exact(p.orientation[2]) << " "
            << exact(p.orientation[3]) << "\n";
      }
    }
  }
  out << ".\n";
  scene.text = out.str();
  // The allowed-collision matrix: entry_names and a square table of booleans (true: allowed).
  if (const YAML::Node acm = root["allowed_collision_matrix"]; acm.IsDefined() && !acm.IsNull()) {
    const std::string field = "allowed_collision_matrix";
    const YAML::Node names = r.require(acm, "entry_names", field), values = r.require(acm, "entry_values", field);
    if (!names.IsSequence()) r.fail(names, field + ".entry_names", "expected a list");
    if (!values.IsSequence() || values.size() != names.size())
      r.fail(values, field + ".entry_values",
             "expected " + std::to_string(names.size()) + " rows (one per entry name)");
    for (std::size_t i = 0; i < values.size(); ++i) {
      const YAML::Node row = values[i];
      if (!row.IsSequence() || row.size() != names.size())
        r.fail(row, indexed(field + ".entry_values", i), "expected " + std::to_string(names.size()) + " values");
      for (std::size_t j = i + 1; j < row.size(); ++j) {
        bool allowed = false;
        try {
          allowed = row[j].as<bool>();
        } catch (const YAML::Exception&) {
          r.fail(row[j], indexed(indexed(field + ".entry_values", i), j), "expected true or false");
        }
        if (allowed) scene.allowed.emplace_back(names[i].as<std::string>(), names[j].as<std::string>());
      }
    }
  }
  return scene;
}

struct Request {
  std::map<std::string, double> start, goal;
  std::string group;
};

Request read_request(const std::filesystem::path& path) {
  const std::string text = detail::read_input_file(path, "MotionBenchMaker request");
  const YAML::Node root = detail::load_single_document(text, path.string());
  const Reader r(path.string());
  r.expect_map(root, "");
  Request q;
  if (root["group_name"].IsDefined() && !root["group_name"].IsNull())
    q.group = r.text(root["group_name"], "group_name");
  const YAML::Node state = r.require(r.require(root, "start_state", ""), "joint_state", "start_state");
  const YAML::Node names = r.require(state, "name", "start_state.joint_state");
  const YAML::Node positions = r.require(state, "position", "start_state.joint_state");
  if (!names.IsSequence()) r.fail(names, "start_state.joint_state.name", "expected a list of joint names");
  const std::vector<double> values =
      r.numbers(positions, "start_state.joint_state.position", names.size(), "positions (one per name)");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!q.start.emplace(r.text(names[i], indexed("start_state.joint_state.name", i)), values[i]).second)
      r.fail(names[i], indexed("start_state.joint_state.name", i), "duplicated joint");
  const YAML::Node goals = r.require(root, "goal_constraints", "");
  if (!goals.IsSequence() || goals.size() == 0) r.fail(goals, "goal_constraints", "expected a list with one goal");
  if (goals.size() > 1) r.fail(goals[1], "goal_constraints[1]", "only one goal per problem is supported");
  const YAML::Node goal = goals[0];
  for (const char* other : {"position_constraints", "orientation_constraints", "visibility_constraints"})
    if (const YAML::Node n = goal[other]; n.IsDefined() && n.IsSequence() && n.size() > 0)
      r.fail(n, std::string("goal_constraints[0].") + other,
             "only joint-space goals (joint_constraints) are supported");
  const YAML::Node joints = r.require(goal, "joint_constraints", "goal_constraints[0]");
  if (!joints.IsSequence()) r.fail(joints, "goal_constraints[0].joint_constraints", "expected a list");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string field = indexed("goal_constraints[0].joint_constraints", i);
    r.expect_map(joints[i], field);
    const std::string name = r.text(r.require(joints[i], "joint_name", field), field + ".joint_name");
    if (!q.goal.emplace(name, r.number(r.require(joints[i], "position", field), field + ".position")).second)
      r.fail(joints[i], field + ".joint_name", "duplicated joint '" + name + "'");
  }
  return q;
}

std::string relative_path(const std::filesystem::path& target, const std::filesystem::path& folder) {
  const auto from = std::filesystem::absolute(folder).lexically_normal();
  return std::filesystem::absolute(target).lexically_normal().lexically_relative(from).generic_string();
}

// The shortest duration in which a rest-to-rest quintic along the straight joint-space line keeps
// every joint within its velocity and acceleration limits: peak velocity 15 D / (8 T), peak
// acceleration 10 D / (sqrt(3) T^2) for a displacement D.
double straight_line_time(const std::vector<double>& start, const std::vector<double>& goal,
                          const std::vector<double>& velocity, const std::vector<double>& acceleration) {
  double t = 0.0;
  for (std::size_t j = 0; j < start.size(); ++j) {
    const double d = std::abs(goal[j] - start[j]);
    t = std::max({t, 15.0 * d / (8.0 * velocity[j]), std::sqrt(10.0 * d / (std::sqrt(3.0) * acceleration[j]))});
  }
  return t;
}

double round_up(double t, double step) { return std::ceil(t / step - 1e-9) * step; }

std::string describe_pair(const TrajectoryProblem& p, const ExactApproach& a, const std::vector<std::string>& objects) {
  if (a.obstacle >= 0) {
    const std::string object = static_cast<std::size_t>(a.obstacle) < objects.size()
                                   ? objects[static_cast<std::size_t>(a.obstacle)]
                                   : "obstacle " + std::to_string(a.obstacle);
    return p.link_name(a.link) + " against " + object;
  }
  return p.link_name(a.link) + " against " + p.link_name(a.other_link) + " (self-collision)";
}

}  // namespace
}  // namespace mbm_import

using namespace mbm_import;

SrdfReader srdf_reader() { return installed_srdf_reader(); }
void set_srdf_reader(SrdfReader reader) { installed_srdf_reader() = reader; }

MbmImport import_motionbenchmaker(const MbmImportSettings& settings) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(settings.set_dir))
    throw std::invalid_argument("'" + settings.set_dir.string() + "' is not a folder of MotionBenchMaker problems");
  const std::string set = settings.set_dir.filename().empty() ? settings.set_dir.parent_path().filename().string()
                                                              : settings.set_dir.filename().string();
  // The problems, in number order.
  std::vector<std::pair<std::string, fs::path>> problems;
  for (const auto& entry : fs::directory_iterator(settings.set_dir)) {
    // sceneNNNN.yaml: "scene", digits, ".yaml".
    const std::string file = entry.path().filename().string();
    const std::string number = file.size() > 10 ? file.substr(5, file.size() - 10) : "";
    if (file.starts_with("scene") && file.ends_with(".yaml") && !number.empty() &&
        std::all_of(number.begin(), number.end(), [](unsigned char c) { return std::isdigit(c); }))
      problems.emplace_back(number, entry.path());
  }
  std::sort(problems.begin(), problems.end());
  if (problems.empty())
    throw std::invalid_argument("'" + settings.set_dir.string() + "' holds no sceneNNNN.yaml files");
  if (settings.control_points < 1 || settings.control_points > 32)
    throw std::invalid_argument("--control-points must be 1 to 32 (the B-spline's range)");

  const UrdfLoader& load = urdf_loader();
  if (!load) throw std::invalid_argument("this build reads no URDF (built with SEXTIC_WITH_URDF=OFF)");
  std::optional<Srdf> srdf;
  if (!settings.srdf.empty()) {
    if (!srdf_reader()) throw std::invalid_argument("this build reads no SRDF (built with SEXTIC_WITH_URDF=OFF)");
    srdf = srdf_reader()(settings.srdf);
  }

  MbmImport result;
  std::optional<UrdfRobot> urdf;
  std::vector<std::string> moving;  // the chain's moving joints
  std::vector<double> acceleration;
  std::string acceleration_note;
  for (const auto& listed : problems) {
    // Named references, not structured bindings: clang 14 cannot capture a binding in the lambdas below.
    const std::string& number = listed.first;
    const fs::path& scene_path = listed.second;
    const std::string name = set + "-" + number;
    const fs::path request_path = settings.set_dir / ("request" + number + ".yaml");
    if (!fs::exists(request_path))
      throw std::invalid_argument("'" + scene_path.string() + "' has no request file beside it ('" +
                                  request_path.string() + "')");
    const Request request = read_request(request_path);
    Scene scene = read_scene(scene_path, name);

    if (!urdf) {  // the robot, once: base and tip from the settings or the SRDF's chain of the request's group
      result.base_link = settings.base_link;
      result.tip_link = settings.tip_link;
      if (result.base_link.empty() || result.tip_link.empty()) {
        if (!srdf)
          throw std::invalid_argument("give --base and --tip, or --srdf with a chain for the group '" + request.group +
                                      "'");
        const auto chain = std::find_if(srdf->chains.begin(), srdf->chains.end(),
                                        [&](const Srdf::Chain& c) { return c.group == request.group; });
        if (chain == srdf->chains.end())
          throw std::invalid_argument("SRDF '" + settings.srdf.string() + "' has no chain for the group '" +
                                      request.group + "' of '" + request_path.string() + "'");
        if (result.base_link.empty()) result.base_link = chain->base_link;
        if (result.tip_link.empty()) result.tip_link = chain->tip_link;
      }
      urdf = load(settings.urdf, result.base_link, result.tip_link);
      result.robot = urdf->name;
      if (!urdf->mesh_links.empty())
        throw std::invalid_argument("URDF '" + settings.urdf.string() + "': link '" + urdf->mesh_links.front() +
                                    "' has mesh collision geometry; use a model with primitive shapes (spheres, "
                                    "cylinders, boxes), such as the problems' panda_spherized.urdf");
      for (const ChainJoint& j : urdf->robot.joints())
        if (j.type != JointType::fixed) moving.push_back(j.name);
      if (!settings.acceleration.empty()) {
        if (settings.acceleration.size() != moving.size())
          throw std::invalid_argument("--acceleration needs " + std::to_string(moving.size()) +
                                      " values (one per moving joint), got " +
                                      std::to_string(settings.acceleration.size()));
        acceleration = settings.acceleration;
        acceleration_note = "as given to the importer";
      } else {
        const auto known = std::find_if(published_accelerations().begin(), published_accelerations().end(),
                                        [&](const PublishedAccelerations& p) { return p.robot == urdf->name; });
        if (known == published_accelerations().end() || known->values.size() != moving.size())
          throw std::invalid_argument("the URDF's robot '" + urdf->name +
                                      "' has no published acceleration limits the importer knows: give --acceleration");
        acceleration = known->values;
        acceleration_note = known->source;
      }
      for (const ChainJoint& j : urdf->robot.joints())
        if (j.type != JointType::fixed && !j.velocity_limit)
          throw std::invalid_argument("URDF '" + settings.urdf.string() + "': joint '" + j.name +
                                      "' has no velocity limit");
    }

    // Start and goal by joint name.
    std::vector<double> start, goal;
    for (const std::string& joint : moving) {
      const auto s = request.start.find(joint);
      if (s == request.start.end())
        throw InputError({request_path.string(), 0, 0}, "start_state.joint_state.name",
                         "has no joint '" + joint + "' (a joint of the chain)");
      const auto g = request.goal.find(joint);
      if (g == request.goal.end())
        throw InputError({request_path.string(), 0, 0}, "goal_constraints[0].joint_constraints",
                         "has no joint '" + joint + "'");
      start.push_back(s->second);
      goal.push_back(g->second);
    }

    // Within the URDF's joint limits?
    std::string invalid;
    const auto& limits = urdf->robot.joint_limits();
    for (std::size_t j = 0; j < moving.size() && invalid.empty(); ++j) {
      if (!limits[j]) continue;
      for (const auto& [which, q] : {std::pair{"start", start[j]}, std::pair{"goal", goal[j]}})
        if (invalid.empty() && (q < limits[j]->lower || q > limits[j]->upper))
          invalid = std::string(which) + ": " + moving[j] + " = " + exact(q) + " is outside the URDF's limits [" +
                    exact(limits[j]->lower) + ", " + exact(limits[j]->upper) + "]";
    }

    // The allowed self-collision pairs: the SRDF's disabled pairs and the scene's allowed ones,
    // between the chain links the named links move with (a finger moves with the hand's link).
    std::map<std::string, std::string> chain_link(urdf->rigid_links.begin(), urdf->rigid_links.end());
    std::set<std::pair<std::string, std::string>> allowed;
    auto allow = [&](const std::string& a, const std::string& b) {
      const auto ia = chain_link.find(a), ib = chain_link.find(b);
      if (ia == chain_link.end() || ib == chain_link.end() || ia->second == ib->second) return;
      allowed.insert(std::minmax(ia->second, ib->second));
    };
    if (srdf)
      for (const auto& [a, b] : srdf->disabled) allow(a, b);
    for (const auto& [a, b] : scene.allowed) allow(a, b);

    const std::vector<double> velocity = [&] {
      std::vector<double> v;
      for (const ChainJoint& j : urdf->robot.joints())
        if (j.type != JointType::fixed) v.push_back(*j.velocity_limit);
      return v;
    }();
    // The longest duration allowed is 4 times the line's, and at least the time of the robot's
    // longest straight move (every joint across its whole range, a full turn without a limit): a way
    // around an obstacle can be much longer than the line from a nearby start, and a cap from the
    // line alone made such problems unsolvable within the limits for every solver.
    std::vector<double> range_low, range_high;
    for (std::size_t j = 0; j < moving.size(); ++j) {
      range_low.push_back(limits[j] ? limits[j]->lower : 0.0);
      range_high.push_back(limits[j] ? limits[j]->upper : 2.0 * std::numbers::pi);
    }
    const double t_line = std::max(0.1, straight_line_time(start, goal, velocity, acceleration));
    const double t_range = straight_line_time(range_low, range_high, velocity, acceleration);
    const double t_min = round_up(t_line, 0.1), t_max = round_up(std::max(4.0 * t_line, t_range), 0.1);

    // The scenario as written (its URDF relative to the output folder, its scene beside it), and as
    // the validity check reads it before that folder exists (the URDF by its absolute path, the
    // objects added from the scene text, any checker: the exact distances do not depend on it).
    const auto scenario_yaml = [&](const std::string& urdf_path, bool with_scene, const char* checker) {
      std::ostringstream y;
      y << "# Imported by `sextic scenarios import motionbenchmaker` from " << set << "/scene" << number << ".yaml and "
        << set << "/request" << number << ".yaml\n"
        << "# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;\n"
        << "# the duration and the limits follow docs/motionbenchmaker.md, \"Import\".\n"
        << "name: " << name << "\n\n"
        << "robot:\n  urdf: " << urdf_path << "\n  base_link: " << result.base_link
        << "\n  tip_link: " << result.tip_link << "\n";
      if (allowed.empty()) {
        y << "  self_collision: true\n";
      } else {
        y << "  self_collision:\n"
          << "    # Allowed: the SRDF's disabled pairs and the scene's allowed-collision matrix.\n"
          << "    allowed:\n";
        for (const auto& [a, b] : allowed) y << "      - [" << a << ", " << b << "]\n";
      }
      y << "\nmotion:\n  start: " << list(start) << "\n  goal: " << list(goal) << "\n  duration: {min: " << exact(t_min)
        << ", max: " << exact(t_max) << "}\n  samples: 101\n\n"
        << "limits:\n  # Velocities from the URDF; accelerations " << acceleration_note
        << ".\n  acceleration: " << list(acceleration) << "\n\n"
        << "trajectory:\n  type: bspline\n  control_points: " << settings.control_points << "\n\n"
        << "fitness:\n  n1: 1\n  n2: 0.005\n  # Infeasible points ranked by how far they are from feasible (docs/problem.md).\n"
        << "  infeasible: graded\n\n";
      if (with_scene) y << "scene: " << name << ".scene\n\n";
      y << "collision: " << checker << "\ncollision_time: continuous\n";
      return y.str();
    };
    MbmScenario imported{name, scenario_yaml(relative_path(settings.urdf, settings.out), true, "fcl"), scene.text};

    if (invalid.empty()) {
      // In collision at the start or the goal? The exact distances of the URDF's shapes to the
      // objects' true shapes, and between the self-collision pairs, at both poses.
      const std::string text =
          scenario_yaml(fs::absolute(settings.urdf).lexically_normal().generic_string(), false, "superquadric");
      Scenario s = parse_scenario(text, (settings.out / (name + ".yaml")).string());
      s.obstacles = parse_moveit_scene(scene.text, (settings.out / (name + ".scene")).string());
      const TrajectoryProblem problem(s);
      std::vector<Vec3> arm(problem.scenario().robot.arm_point_count());
      for (const auto& [which, q] : {std::pair{"start", &start}, std::pair{"goal", &goal}}) {
        problem.scenario().robot.arm_points(*q, arm);
        ExactClosest closest;
        problem.exact_pose(arm, 0, 0.0, closest);
        const ExactApproach& a = closest.obstacles.distance <= closest.self.distance ? closest.obstacles : closest.self;
        if (a.distance <= 0.0) {
          invalid = std::string(which) + " in collision: " + describe_pair(problem, a, scene.objects) + ", " +
                    exact(-a.distance) + " mm deep";
          break;
        }
      }
    }
    if (invalid.empty())
      result.valid.push_back(std::move(imported));
    else
      result.invalid.push_back({name, invalid});
  }
  return result;
}

}  // namespace sextic
