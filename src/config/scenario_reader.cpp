#include "sextic/config/scenario_reader.hpp"

#include <sstream>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "paper_config.hpp"  // generated from configs/paper.yaml
#include "config/chain_reader.hpp"
#include "config/input_file.hpp"
#include "sextic/config/moveit_scene.hpp"
#include "sextic/config/urdf.hpp"
#include "config/yaml_reader.hpp"
#include "sextic/support/input_limits.hpp"
#include "sextic/support/expression.hpp"

namespace sextic {
namespace {

using detail::describe;
using detail::indexed;
using detail::read_options;
using detail::Reader;

// A length or coordinate in mm, within the documented workspace (sextic/limits.hpp).
void check_workspace(const Reader& r, const YAML::Node& node, const std::string& field, double value) {
  if (std::abs(value) > kWorkspaceMm)
    r.fail(node, field, "must be within the workspace, |x| <= 1e6 mm, got " + node.Scalar());
}

// An angle in rad, within the documented range (sextic/limits.hpp).
void check_angle(const Reader& r, const YAML::Node& node, const std::string& field, double value) {
  if (std::abs(value) > kMaxJointAngle) r.fail(node, field, "must be within [-1e4, 1e4] rad, got " + node.Scalar());
}

// robot.link_radius (mm, 0 when absent), the same for DH rows, chains and URDF.
double read_link_radius(const Reader& r, const YAML::Node& node) {
  const YAML::Node lr = node["link_radius"];
  if (!lr.IsDefined()) return 0.0;
  const double radius = r.non_negative(lr, "robot.link_radius");
  check_workspace(r, lr, "robot.link_radius", radius);
  return radius;
}

// The arm's collision geometry (docs/robots.md): the polyline with link_radius, or capsules from
// the URDF's collision elements and robot.capsules; then robot.self_collision's pairs.
void read_link_geometry(const Reader& r, const YAML::Node& node, const UrdfRobot& urdf, Scenario& s) {
  // link_radius asks for the polyline (a URDF's collision geometry is then not used); robot.geometry
  // says so explicitly.
  const YAML::Node lr = node["link_radius"];
  bool polyline = lr.IsDefined() && !node["capsules"].IsDefined();
  bool capsules_asked = false;
  const YAML::Node g = node["geometry"];
  if (g.IsDefined()) {
    const std::string kind = r.text(g, "robot.geometry");
    if (kind == "polyline")
      polyline = true;
    else if (kind == "capsules") {
      polyline = false;
      capsules_asked = true;
    } else
      r.fail(g, "robot.geometry", "'" + kind + "' is not one of: capsules, polyline");
  }
  std::vector<LinkShape> given;
  const YAML::Node list = node["capsules"];
  if (list.IsDefined()) {
    if (polyline)
      r.fail(list, "robot.capsules", "the geometry is the polyline (robot.geometry: polyline); capsules do not apply");
    if (!list.IsSequence() || list.size() == 0)
      r.fail(list, "robot.capsules",
             "expected a non-empty list of {link, from, to, radius} or {link, center, radius}, got " + describe(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = indexed("robot.capsules", i);
      const YAML::Node c = list[i];
      r.check_keys(c, field, {"link", "from", "to", "center", "radius"});
      LinkShape shape;
      shape.link = r.text(r.require(c, "link", field), field + ".link");
      auto point = [&](const char* key) {
        const YAML::Node p = r.require(c, key, field);
        const auto v = r.numbers(p, field + "." + key, 3, "coordinates (mm, in the link's frame)");
        for (std::size_t k = 0; k < 3; ++k) check_workspace(r, p[k], indexed(field + "." + key, k), v[k]);
        return Vec3(v[0], v[1], v[2]);
      };
      if (c["center"].IsDefined()) {
        if (c["from"].IsDefined() || c["to"].IsDefined())
          r.fail(c, field, "a sphere gives `center`, a capsule `from` and `to`: not both");
        shape.from = shape.to = point("center");
      } else {
        shape.from = point("from");
        shape.to = point("to");
      }
      const YAML::Node radius = r.require(c, "radius", field);
      shape.radius = r.non_negative(radius, field + ".radius");
      check_workspace(r, radius, field + ".radius", shape.radius);
      given.push_back(shape);
    }
  }
  std::vector<LinkShape> shapes;
  if (!polyline) {
    // robot.capsules replace the URDF's geometry of the links they name; a mesh needs them.
    auto named = [&](const std::string& link) {
      return std::any_of(given.begin(), given.end(), [&](const LinkShape& shape) { return shape.link == link; });
    };
    for (const std::string& link : urdf.mesh_links)
      if (!named(link))
        r.fail(
            node["urdf"], "robot.urdf",
            "link '" + link +
                "' has mesh collision geometry: give its capsules in robot.capsules (or use robot.geometry: polyline)");
    for (const LinkShape& shape : urdf.shapes)
      if (!named(shape.link)) shapes.push_back(shape);
    shapes.insert(shapes.end(), given.begin(), given.end());
  }
  const YAML::Node padding = node["padding"];
  if (!shapes.empty()) {
    if (lr.IsDefined())
      r.fail(
          lr, "robot.link_radius",
          "is the polyline's radius, and the geometry here is capsules (robot.capsules, or robot.geometry: capsules); "
          "use robot.padding to grow every capsule");
    const double pad = padding.IsDefined() ? r.non_negative(padding, "robot.padding") : 0.0;
    if (padding.IsDefined()) check_workspace(r, padding, "robot.padding", pad);
    for (LinkShape& shape : shapes) shape.radius += pad;
    try {
      s.capsules = attach_shapes(s.robot, shapes);
    } catch (const std::invalid_argument& e) {
      r.fail(list.IsDefined() ? list : node, list.IsDefined() ? "robot.capsules" : "robot.urdf", e.what());
    }
  } else if (capsules_asked) {
    r.fail(g, "robot.geometry", "the robot has no capsules: give robot.capsules, or a URDF with collision geometry");
  } else if (padding.IsDefined()) {
    r.fail(padding, "robot.padding",
           "grows capsules, and this robot has none (its geometry is the polyline with link_radius)");
  }
  const YAML::Node self = node["self_collision"];
  if (!self.IsDefined()) return;
  std::vector<std::pair<std::string, std::string>> allowed;
  bool on = true;
  if (self.IsMap()) {
    r.check_keys(self, "robot.self_collision", {"allowed"});
    if (const YAML::Node a = self["allowed"]; a.IsDefined()) {
      if (!a.IsSequence())
        r.fail(a, "robot.self_collision.allowed", "expected a list of [link, link] pairs, got " + describe(a));
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string field = indexed("robot.self_collision.allowed", i);
        if (!a[i].IsSequence() || a[i].size() != 2)
          r.fail(a[i], field, "expected a pair [link, link], got " + describe(a[i]));
        allowed.emplace_back(r.text(a[i][0], indexed(field, 0)), r.text(a[i][1], indexed(field, 1)));
      }
    }
  } else {
    const std::string flag = r.text(self, "robot.self_collision");
    if (flag == "false")
      on = false;
    else if (flag != "true")
      r.fail(self, "robot.self_collision",
             "expected true, false or {allowed: [[link, link], ...]}, got '" + flag + "'");
  }
  if (!on) return;
  if (s.capsules.empty())
    r.fail(
        self, "robot.self_collision",
        "needs capsules (robot.capsules or a URDF with collision geometry): the polyline's segments belong to no link");
  try {
    s.self_pairs = self_collision_pairs(s.robot, s.capsules, allowed);
  } catch (const std::invalid_argument& e) {
    r.fail(self, "robot.self_collision", e.what());
  }
}

// The keys every way of writing a robot accepts: its collision geometry (read_link_geometry()).
const std::vector<std::string> kGeometryKeys{"link_radius", "geometry", "capsules", "padding", "self_collision"};

std::vector<std::string> robot_keys(std::vector<std::string> keys) {
  keys.insert(keys.end(), kGeometryKeys.begin(), kGeometryKeys.end());
  return keys;
}

Robot read_robot(const Reader& r, const YAML::Node& node, double& link_radius, UrdfRobot* urdf) {
  if (node.IsMap() && node["urdf"].IsDefined()) {  // a chain from a URDF file
    r.check_keys(node, "robot", robot_keys({"name", "urdf", "base_link", "tip_link"}));
    link_radius = read_link_radius(r, node);
    const YAML::Node file = node["urdf"];
    const std::string base = r.text(r.require(node, "base_link", "robot"), "robot.base_link");
    const std::string tip = r.text(r.require(node, "tip_link", "robot"), "robot.tip_link");
    const UrdfLoader& load = urdf_loader();
    if (!load) r.fail(file, "robot.urdf", "this build reads no URDF (built with SEXTIC_WITH_URDF=OFF)");
    // Relative to the scenario file.
    std::filesystem::path path = r.text(file, "robot.urdf");
    if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
    try {
      *urdf = load(path, base, tip);
      return urdf->robot;
    } catch (const std::invalid_argument& e) {
      r.fail(file, "robot.urdf", e.what());
    }
  }
  if (node.IsMap() && node["joints"].IsDefined()) {  // a general chain
    r.check_keys(node, "robot", robot_keys({"name", "joints", "tool", "base"}));
    link_radius = read_link_radius(r, node);
    return detail::read_chain_robot(r, node);
  }
  r.check_keys(node, "robot", robot_keys({"name", "convention", "dh", "joint_limits", "joints"}));
  DhConvention convention = DhConvention::modified;
  if (const YAML::Node c = node["convention"]; c.IsDefined()) {
    convention = r.choice<DhConvention>(c, "robot.convention",
                                        {{"modified", DhConvention::modified}, {"standard", DhConvention::standard}});
  }
  const YAML::Node dh = r.require(node, "dh", "robot");
  if (!dh.IsSequence() || dh.size() == 0)
    r.fail(dh, "robot.dh", "expected a non-empty list of DH rows, got " + describe(dh));
  if (dh.size() > kMaxJoints)
    r.fail(dh, "robot.dh",
           "at most " + std::to_string(kMaxJoints) + " joints are supported, got " + std::to_string(dh.size()));
  std::vector<DhRow> rows;
  for (std::size_t i = 0; i < dh.size(); ++i) {
    const std::string field = indexed("robot.dh", i);
    const YAML::Node row = dh[i];
    r.check_keys(row, field, {"a", "alpha", "d", "offset"});
    DhRow out;
    out.a = r.number(r.require(row, "a", field), field + ".a");
    check_workspace(r, row["a"], field + ".a", out.a);
    out.alpha = r.number(r.require(row, "alpha", field), field + ".alpha");
    check_angle(r, row["alpha"], field + ".alpha", out.alpha);
    out.d = r.number(r.require(row, "d", field), field + ".d");
    check_workspace(r, row["d"], field + ".d", out.d);
    if (const YAML::Node o = row["offset"]; o.IsDefined()) {
      out.offset = r.number(o, field + ".offset");
      check_angle(r, o, field + ".offset", out.offset);
    }
    rows.push_back(out);
  }
  std::vector<std::optional<JointLimit>> limits(rows.size());
  if (const YAML::Node jl = node["joint_limits"]; jl.IsDefined() && !jl.IsNull()) {
    if (!jl.IsSequence() || jl.size() != rows.size())
      r.fail(jl, "robot.joint_limits",
             "expected " + std::to_string(rows.size()) + " [lower, upper] pairs (one per joint), got " +
                 (jl.IsSequence() ? std::to_string(jl.size()) : describe(jl)));
    for (std::size_t i = 0; i < jl.size(); ++i) {
      const std::string field = indexed("robot.joint_limits", i);
      if (jl[i].IsNull()) continue;  // this joint is unlimited
      const std::vector<double> pair = r.numbers(jl[i], field, 2, "values [lower, upper]");
      if (!(pair[0] < pair[1])) r.fail(jl[i], field, "lower limit must be below the upper limit");
      limits[i] = JointLimit{pair[0], pair[1]};
    }
  }
  link_radius = read_link_radius(r, node);
  return Robot(std::move(rows), convention, std::move(limits));
}

Mat3 read_rotation(const Reader& r, const YAML::Node& node, const std::string& field) {
  const YAML::Node rpy = node["rpy"];
  if (!rpy.IsDefined()) return Mat3::Identity();
  const auto angles = r.numbers(rpy, field + ".rpy", 3, "angles [roll, pitch, yaw]");
  return rotation_from_rpy(angles[0], angles[1], angles[2]);
}

Vec3 read_point(const Reader& r, const YAML::Node& node, const std::string& key, const std::string& field) {
  const YAML::Node list = r.require(node, key, field);
  const auto v = r.numbers(list, field + "." + key, 3, "coordinates");
  for (std::size_t k = 0; k < 3; ++k) check_workspace(r, list[k], indexed(field + "." + key, k), v[k]);
  return Vec3(v[0], v[1], v[2]);
}

double read_length(const Reader& r, const YAML::Node& node, const std::string& field) {
  const double value = r.positive(node, field);
  check_workspace(r, node, field, value);
  return value;
}

Obstacle read_obstacle(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.expect_map(node, field);
  const std::string type = r.text(r.require(node, "type", field), field + ".type");
  if (type == "box") {
    r.check_keys(node, field, {"type", "center", "size", "rpy"});
    Box box;
    box.center = read_point(r, node, "center", field);
    const YAML::Node size_node = r.require(node, "size", field);
    const auto size = r.numbers(size_node, field + ".size", 3, "side lengths");
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(size[k] > 0.0)) r.fail(size_node[k], indexed(field + ".size", k), "side length must be positive");
      check_workspace(r, size_node[k], indexed(field + ".size", k), size[k]);
    }
    box.size = Vec3(size[0], size[1], size[2]);
    box.rotation = read_rotation(r, node, field);
    return box;
  }
  if (type == "sphere") {
    r.check_keys(node, field, {"type", "center", "radius"});
    Sphere sphere;
    sphere.center = read_point(r, node, "center", field);
    sphere.radius = read_length(r, r.require(node, "radius", field), field + ".radius");
    return sphere;
  }
  if (type == "cylinder") {
    r.check_keys(node, field, {"type", "center", "radius", "length", "rpy"});
    Cylinder cylinder;
    cylinder.center = read_point(r, node, "center", field);
    cylinder.radius = read_length(r, r.require(node, "radius", field), field + ".radius");
    cylinder.length = read_length(r, r.require(node, "length", field), field + ".length");
    cylinder.rotation = read_rotation(r, node, field);
    return cylinder;
  }
  r.fail(node["type"], field + ".type", "'" + type + "' is not a known obstacle type (known: box, sphere, cylinder)");
}

void check_within_limits(const Reader& r, const YAML::Node& node, const std::string& field,
                         const std::vector<double>& q, const Robot& robot) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& limit = robot.joint_limits()[i];
    if (limit && (q[i] < limit->lower || q[i] > limit->upper)) {
      std::ostringstream msg;
      msg << "joint " << i + 1 << " angle " << q[i] << " is outside its limits [" << limit->lower << ", "
          << limit->upper << "]";
      r.fail(node[i], indexed(field, i), msg.str());
    }
  }
}

// The `trajectory:` section and the bounds of its coefficients (docs/config.md). Default bound of
// every coefficient, in rad: +-v_lim T_max / 3.434, where 3.434 = max |d/du (64 u^3 (u - 1)^3)|, so
// that the first basis function alone at the bound just reaches the velocity limit.
void read_trajectory(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node t = root["trajectory"];
  if (!t.IsDefined() || t.IsNull()) return;
  // Every family's count key, then the bounds: the fields that apply to some family.
  std::vector<std::string> keys;
  for (const FamilyInfo& f : trajectory_families())
    if (!f.count_key.empty()) keys.emplace_back(f.count_key);
  keys.emplace_back("bounds");
  std::vector<std::string> allowed{"type"};
  allowed.insert(allowed.end(), keys.begin(), keys.end());
  r.check_keys(t, "trajectory", allowed);
  const std::string type = r.text(r.require(t, "type", "trajectory"), "trajectory.type");
  const FamilyInfo* family = find_family(type);
  if (!family) r.fail(t["type"], "trajectory.type", "'" + type + "' is not one of: " + family_names());
  s.trajectory.kind = family->kind;
  const std::string count_key(family->count_key);
  for (const std::string& key : keys)
    if (t[key].IsDefined() && (count_key.empty() || (key != count_key && key != "bounds")))
      r.fail(t[key], "trajectory." + key, "does not apply to trajectory type " + type);
  if (count_key.empty()) return;
  const std::string count_field = "trajectory." + count_key;
  const YAML::Node count = r.require(t, count_key.c_str(), "trajectory");
  const std::int64_t k = r.integer(count, count_field);
  const auto most = static_cast<std::int64_t>(family->max_count);
  if (k < 1 || k > most)
    r.fail(count, count_field, "expected 1 to " + std::to_string(most) + ", got " + count.Scalar());
  s.trajectory.coefficients = static_cast<std::size_t>(k);
  const std::size_t n = s.robot.dof(), kk = s.trajectory.coefficients;
  std::vector<double> lower(kk), upper(kk);
  if (const YAML::Node b = t["bounds"]; b.IsDefined()) {
    r.check_keys(b, "trajectory.bounds", {"lower", "upper"});
    auto per_coefficient = [&](const char* key) {
      const YAML::Node node = r.require(b, key, "trajectory.bounds");
      const std::string field = std::string("trajectory.bounds.") + key;
      if (node.IsScalar()) return std::vector<double>(kk, r.number(node, field));
      return r.numbers(node, field, kk, "values (one per coefficient)");
    };
    lower = per_coefficient("lower");
    upper = per_coefficient("upper");
    for (std::size_t i = 0; i < kk; ++i)
      if (!(lower[i] < upper[i]))
        r.fail(b, "trajectory.bounds",
               "lower bound of coefficient " + std::to_string(i + 1) + " must be below its upper bound");
    // Every basis function is at most 1 in size, so a coefficient adds at most its own size in rad.
    for (std::size_t i = 0; i < kk; ++i)
      if (std::max(std::abs(lower[i]), std::abs(upper[i])) > kMaxJointAngle)
        r.fail(
            b, "trajectory.bounds",
            "the bounds of coefficient " + std::to_string(i + 1) + " let it add more than 1e4 rad to the joint angle");
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < kk; ++i) {
      // Kept within what check() accepts (a coefficient adds at most 1e4 rad), so that a solver
      // sampling the default box never meets an input error mid-run.
      const double derived = std::min(s.velocity_limit[j] * s.duration_max / 3.434, kMaxJointAngle);
      s.lower.push_back(t["bounds"].IsDefined() ? lower[i] : -derived);
      s.upper.push_back(t["bounds"].IsDefined() ? upper[i] : derived);
    }
  if (s.free_duration()) {
    s.lower.push_back(s.duration);
    s.upper.push_back(s.duration_max);
  }
}

// name: the scenario's, and a folder of the default output path.
void read_name(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node n = root["name"]; n.IsDefined()) {
    s.name = r.text(n, "name");
    // The name is a folder of the default output path: it may not leave results/.
    if (s.name.empty() || s.name == "." || s.name == ".." || s.name.find_first_of("/\\") != std::string::npos)
      r.fail(n, "name",
             "names the output folder, so it cannot be empty, '.', '..' or contain '/' or '\\', got '" + s.name + "'");
  }
}

// motion: start, goal, the duration (fixed or free) and the samples.
void read_motion(const Reader& r, const YAML::Node& motion, Scenario& s) {
  const std::size_t n = s.robot.dof();
  r.check_keys(motion, "motion", {"start", "goal", "duration", "samples"});
  const YAML::Node start = r.require(motion, "start", "motion");
  const YAML::Node goal = r.require(motion, "goal", "motion");
  s.start = r.numbers(start, "motion.start", n, "joint angles (one per joint of the robot)");
  s.start_where = r.where(start);
  s.goal = r.numbers(goal, "motion.goal", n, "joint angles (one per joint of the robot)");
  s.goal_where = r.where(goal);
  for (std::size_t i = 0; i < n; ++i) {
    check_angle(r, start[i], indexed("motion.start", i), s.start[i]);
    check_angle(r, goal[i], indexed("motion.goal", i), s.goal[i]);
  }
  check_within_limits(r, start, "motion.start", s.start, s.robot);
  check_within_limits(r, goal, "motion.goal", s.goal, s.robot);
  // Below a millisecond the velocities and accelerations of any motion overflow the limits' scale;
  // above 1e6 s (11 days) no arm moves.
  auto check_duration = [&](const YAML::Node& node, const char* field, double value) {
    if (value < 1e-3 || value > 1e6) r.fail(node, field, "must be within [1e-3, 1e6] s, got " + node.Scalar());
  };
  if (const YAML::Node d = r.require(motion, "duration", "motion"); d.IsMap()) {
    // A free duration: T becomes the last decision variable.
    r.check_keys(d, "motion.duration", {"min", "max"});
    s.duration = r.positive(r.require(d, "min", "motion.duration"), "motion.duration.min");
    s.duration_max = r.positive(r.require(d, "max", "motion.duration"), "motion.duration.max");
    check_duration(d["min"], "motion.duration.min", s.duration);
    check_duration(d["max"], "motion.duration.max", s.duration_max);
    if (!(s.duration_max > s.duration)) r.fail(d, "motion.duration", "max must be above min");
  } else {
    s.duration = s.duration_max = r.positive(d, "motion.duration");
    check_duration(d, "motion.duration", s.duration);
  }
  if (const YAML::Node m = motion["samples"]; m.IsDefined()) {
    const std::int64_t samples = r.integer(m, "motion.samples");
    if (samples < 2) r.fail(m, "motion.samples", "at least 2 samples are needed, got " + m.Scalar());
    if (samples > static_cast<std::int64_t>(kMaxSamples))
      r.fail(m, "motion.samples", "at most " + std::to_string(kMaxSamples) + " samples, got " + m.Scalar());
    s.samples = static_cast<std::size_t>(samples);
  }
}

// limits: velocity, acceleration (from the robot where it has them), jerk, and how positions are checked.
void read_limits(const Reader& r, const YAML::Node& root, Scenario& s) {
  const std::size_t n = s.robot.dof();
  // The limits section may leave out what the robot gives for every joint.
  auto robot_limits = [&](const std::vector<std::optional<double>>& given) {
    std::vector<double> out;
    for (const auto& v : given) out.push_back(v.value_or(0.0));
    return given.size() == n && std::all_of(given.begin(), given.end(), [](const auto& v) { return v.has_value(); })
               ? std::optional<std::vector<double>>(out)
               : std::nullopt;
  };
  const auto robot_velocity = robot_limits(s.robot.velocity_limits());
  const auto robot_acceleration = robot_limits(s.robot.acceleration_limits());
  const bool from_robot = !root["limits"].IsDefined() && robot_velocity && robot_acceleration;
  const YAML::Node limits = from_robot ? YAML::Node(YAML::NodeType::Map) : r.require(root, "limits", "");
  r.check_keys(limits, "limits", {"velocity", "acceleration", "jerk", "position"});
  s.velocity_limit = robot_velocity && !limits["velocity"].IsDefined()
                         ? *robot_velocity
                         : r.per_joint(r.require(limits, "velocity", "limits"), "limits.velocity", n);
  s.acceleration_limit = robot_acceleration && !limits["acceleration"].IsDefined()
                             ? *robot_acceleration
                             : r.per_joint(r.require(limits, "acceleration", "limits"), "limits.acceleration", n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.velocity_limit[i] > 0.0)) r.fail(limits["velocity"], "limits.velocity", "must be positive");
    if (!(s.acceleration_limit[i] > 0.0)) r.fail(limits["acceleration"], "limits.acceleration", "must be positive");
  }
  // The robot's position limits hold over the whole motion unless the file asks for the old check
  // at the start and goal only.
  if (const YAML::Node position = limits["position"]; position.IsDefined()) {
    s.position_limits = r.choice<PositionLimits>(
        position, "limits.position", {{"continuous", PositionLimits::continuous}, {"ends", PositionLimits::ends}});
  }
  if (const YAML::Node jerk = limits["jerk"]; jerk.IsDefined() && !jerk.IsNull()) {
    s.jerk_limit = r.per_joint(jerk, "limits.jerk", n);
    for (double v : s.jerk_limit)
      if (!(v > 0.0)) r.fail(jerk, "limits.jerk", "must be positive");
  }
}

// fitness: the cost's weights.
void read_fitness(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node f = root["fitness"]; f.IsDefined()) {
    r.check_keys(f, "fitness", {"n1", "n2", "n3", "infeasible"});
    if (f["n1"].IsDefined()) s.weights.n1 = r.non_negative(f["n1"], "fitness.n1");
    if (f["n2"].IsDefined()) s.weights.n2 = r.non_negative(f["n2"], "fitness.n2");
    if (f["n3"].IsDefined()) s.weights.n3 = r.non_negative(f["n3"], "fitness.n3");
    if (s.weights.n1 == 0.0 && s.weights.n2 == 0.0 && s.weights.n3 == 0.0)
      r.fail(f, "fitness", "n1, n2 and n3 cannot all be 0");
    if (const YAML::Node mode = f["infeasible"]; mode.IsDefined())
      s.infeasible = r.choice<InfeasibleScore>(mode, "fitness.infeasible",
                                               {{"zero", InfeasibleScore::zero}, {"graded", InfeasibleScore::graded}});
  }
}

// obstacles, then the objects of a MoveIt .scene file.
void read_obstacles(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node obstacles = root["obstacles"]; obstacles.IsDefined() && !obstacles.IsNull()) {
    if (!obstacles.IsSequence())
      r.fail(obstacles, "obstacles", "expected a list of obstacles, got " + describe(obstacles));
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      s.obstacles.push_back(read_obstacle(r, obstacles[i], indexed("obstacles", i)));
  }
  // A MoveIt .scene file (relative to the scenario): its objects follow the listed obstacles.
  // Either the file's name, or {file, offset}: the offset (mm) moves every object of the scene, to
  // place one scene for robots of different sizes.
  if (const YAML::Node scene = root["scene"]; scene.IsDefined()) {
    const bool placed = scene.IsMap();
    if (placed) r.check_keys(scene, "scene", {"file", "offset"});
    const YAML::Node file = placed ? r.require(scene, "file", "scene") : scene;
    const char* field = placed ? "scene.file" : "scene";
    std::filesystem::path path = r.text(file, field);
    if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
    std::error_code ec;  // a symlink loop, a permission: said with the field, not thrown unlabelled
    const bool regular = std::filesystem::is_regular_file(path, ec);
    if (ec) r.fail(file, field, "cannot read '" + path.string() + "': " + ec.message());
    if (!regular) r.fail(file, field, "cannot read '" + path.string() + "'");
    const Vec3 offset = placed && scene["offset"].IsDefined() ? read_point(r, scene, "offset", "scene") : Vec3::Zero();
    for (Obstacle& o : load_moveit_scene(path)) {
      std::visit([&](auto& shape) { shape.center += offset; }, o);
      if (obstacle_center(o).cwiseAbs().maxCoeff() > kWorkspaceMm)
        r.fail(scene["offset"], "scene.offset", "moves an object of the scene out of the workspace, |x| <= 1e6 mm");
      s.obstacles.push_back(std::move(o));
    }
  }
}

// bounds: G's, for the sextic family only.
void read_sextic_bounds(const Reader& r, const YAML::Node& root, const YAML::Node& motion, Scenario& s) {
  const std::size_t n = s.robot.dof();
  if (s.trajectory.kind == FamilyKind::sextic) {
    if (s.free_duration())
      r.fail(motion["duration"], "motion.duration",
             "a free duration needs trajectory type polynomial or bspline (the sextic's G depends on T; "
             "polynomial with free_coefficients: 1 spans the same motions)");
    const YAML::Node bounds = r.require(root, "bounds", "");
    r.check_keys(bounds, "bounds", {"lower", "upper"});
    s.lower = r.per_joint(r.require(bounds, "lower", "bounds"), "bounds.lower", n);
    s.upper = r.per_joint(r.require(bounds, "upper", "bounds"), "bounds.upper", n);
    for (std::size_t i = 0; i < n; ++i)
      if (!(s.lower[i] < s.upper[i]))
        r.fail(bounds, "bounds", "lower bound of joint " + std::to_string(i + 1) + " must be below its upper bound");
    // G's term in the joint angle peaks at |G| (T/2)^6: the bounds must keep it a real angle.
    const double peak = std::pow(s.duration / 2.0, 6);
    for (std::size_t i = 0; i < n; ++i)
      if (std::max(std::abs(s.lower[i]), std::abs(s.upper[i])) * peak > kMaxJointAngle) {
        std::ostringstream msg;
        msg << "the bounds of joint " << i + 1 << " let G add up to "
            << std::max(std::abs(s.lower[i]), std::abs(s.upper[i])) * peak
            << " rad to the joint angle (|G| (T/2)^6); at most 1e4 rad";
        r.fail(bounds, "bounds", msg.str());
      }
  } else if (const YAML::Node bounds = root["bounds"]; bounds.IsDefined()) {
    r.fail(bounds, "bounds", "bounds of G apply to the sextic trajectory only; give trajectory.bounds instead");
  }
}

// collision, collision_time and certify_tolerance.
void read_collision(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node c = root["collision"]; c.IsDefined()) {
    s.collision_where = r.where(c);
    if (c.IsMap()) {
      r.check_keys(c, "collision", {"name", "options"});
      s.collision = r.text(r.require(c, "name", "collision"), "collision.name");
      s.collision_options = read_options(r, c["options"], "collision.options");
    } else {
      s.collision = r.text(c, "collision");
    }
  }

  if (const YAML::Node ct = root["collision_time"]; ct.IsDefined()) {
    s.collision_time = r.choice<CollisionTime>(
        ct, "collision_time", {{"samples", CollisionTime::samples}, {"continuous", CollisionTime::continuous}});
  }
  if (const YAML::Node tol = root["certify_tolerance"]; tol.IsDefined()) {
    s.certify_tolerance = r.positive(tol, "certify_tolerance");
    // Checks per motion grow as 1/tolerance: below a micrometre a paper-sized motion needs more
    // than the 2e6 checks certification allows, so it could never certify anything.
    if (s.certify_tolerance < 1e-3 || s.certify_tolerance > kWorkspaceMm)
      r.fail(tol, "certify_tolerance", "must be within [1e-3, 1e6] mm, got " + tol.Scalar());
  }
}

// optimizer: a name and its options.
void read_optimizer(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node o = root["optimizer"]; o.IsDefined()) {
    r.check_keys(o, "optimizer", {"name", "options"});
    s.optimizer.where = r.where(o);
    s.optimizer.name = r.text(r.require(o, "name", "optimizer"), "optimizer.name");
    s.optimizer.where = r.where(o["name"]);
    s.optimizer.options = read_options(r, o["options"], "optimizer.options");
  }
}

// best_known: the fitness, how it was found, and its decision vector.
void read_best_known(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node bk = root["best_known"]; bk.IsDefined()) {
    r.check_keys(bk, "best_known", {"fitness", "method", "params"});
    s.best_known = r.number(r.require(bk, "fitness", "best_known"), "best_known.fitness");
    if (bk["method"].IsDefined()) s.best_known_method = r.text(bk["method"], "best_known.method");
    if (bk["params"].IsDefined())
      (void)r.numbers(
          bk["params"], "best_known.params", s.lower.size(),
          s.trajectory.kind == FamilyKind::sextic ? "values (one per joint)" : "values (one per decision variable)");
  }
}

// budget: evaluations, seconds, a target.
void read_budget(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node b = root["budget"]; b.IsDefined()) {
    r.check_keys(b, "budget", {"max_evaluations", "max_seconds", "target_fitness"});
    if (b["max_evaluations"].IsDefined()) {
      s.budget.max_evaluations = r.integer(b["max_evaluations"], "budget.max_evaluations");
      if (s.budget.max_evaluations < 0) r.fail(b["max_evaluations"], "budget.max_evaluations", "must not be negative");
    }
    if (b["max_seconds"].IsDefined()) s.budget.max_seconds = r.non_negative(b["max_seconds"], "budget.max_seconds");
    if (b["target_fitness"].IsDefined()) {
      s.budget.target_fitness = r.number(b["target_fitness"], "budget.target_fitness");
    }
  }
}

Scenario read_scenario(const Reader& r, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "", "the file is empty");
  // A suite where a scenario is expected (a suite listing itself, `plan SUITE`): say so, rather
  // than report its first key as an unknown field.
  if (root.IsMap() && root["solvers"].IsDefined() && root["scenarios"].IsDefined())
    r.fail(root, "",
           "this is a bench suite (it has `scenarios` and `solvers`), not a scenario: give a scenario "
           "file here, and run a suite with `sextic bench`");
  r.check_keys(root, "",
               {"name", "robot", "motion", "limits", "fitness", "obstacles", "bounds", "trajectory", "collision",
                "collision_time", "certify_tolerance", "optimizer", "budget", "best_known", "scene"});
  Scenario s;
  s.source = r.file();
  read_name(r, root, s);
  const YAML::Node robot_node = r.require(root, "robot", "");
  UrdfRobot urdf;
  s.robot = read_robot(r, robot_node, s.link_radius, &urdf);
  read_link_geometry(r, robot_node, urdf, s);
  const YAML::Node motion = r.require(root, "motion", "");
  read_motion(r, motion, s);
  read_limits(r, root, s);
  read_fitness(r, root, s);
  read_obstacles(r, root, s);
  read_trajectory(r, root, s);
  read_sextic_bounds(r, root, motion, s);
  read_collision(r, root, s);
  read_optimizer(r, root, s);
  read_best_known(r, root, s);
  read_budget(r, root, s);
  return s;
}

}  // namespace

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name) {
  const Reader reader(source_name);
  const YAML::Node root = detail::load_single_document(std::string(yaml_text), source_name);
  try {
    return read_scenario(reader, root);
  } catch (const YAML::Exception& e) {
    // e.g. a key that is itself a list; yaml-cpp reports where.
    SourceLocation where{source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                         e.mark.column >= 0 ? e.mark.column + 1 : 0};
    throw InputError(where, "", "unexpected YAML structure: " + e.msg);
  }
}

Scenario load_scenario(const std::filesystem::path& path) {
  return parse_scenario(detail::read_input_file(path, "config file"), path.string());
}

Scenario paper_scenario() { return parse_scenario(kPaperConfig, "configs/paper.yaml"); }

std::string Budget::label() const {
  std::ostringstream out;
  if (max_evaluations > 0) out << max_evaluations << " evals";
  if (max_seconds > 0) out << (max_evaluations > 0 ? " / " : "") << max_seconds << " s";
  if (max_evaluations <= 0 && max_seconds <= 0) out << "solver's own";
  return out.str();
}

}  // namespace sextic
