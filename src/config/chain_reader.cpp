#include "config/chain_reader.hpp"

#include <cmath>
#include <set>

#include "sextic/support/input_limits.hpp"
#include "sextic/model/obstacle.hpp"
#include <stdexcept>

namespace sextic::detail {

Rigid read_pose(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.check_keys(node, field, {"xyz", "rpy"});
  Rigid pose;
  if (const YAML::Node xyz = node["xyz"]; xyz.IsDefined()) {
    const auto v = r.numbers(xyz, field + ".xyz", 3, "coordinates (mm)");
    for (std::size_t k = 0; k < 3; ++k)
      if (std::abs(v[k]) > kWorkspaceMm)
        r.fail(xyz[k], indexed(field + ".xyz", k),
               "must be within the workspace, |x| <= 1e6 mm, got " + xyz[k].Scalar());
    pose.translation = Vec3(v[0], v[1], v[2]);
  }
  if (const YAML::Node rpy = node["rpy"]; rpy.IsDefined()) {
    const auto v = r.numbers(rpy, field + ".rpy", 3, "angles (roll, pitch, yaw in rad)");
    pose.rotation = rotation_from_rpy(v[0], v[1], v[2]);
  }
  return pose;
}

Robot read_chain_robot(const Reader& r, const YAML::Node& node) {
  const YAML::Node list = r.require(node, "joints", "robot");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "robot.joints", "expected a non-empty list of joints, got " + describe(list));
  std::vector<ChainJoint> joints;
  std::set<std::string> names;
  std::size_t moving = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = indexed("robot.joints", i);
    const YAML::Node j = list[i];
    r.check_keys(j, field, {"name", "type", "xyz", "rpy", "axis", "limit", "velocity", "acceleration", "child"});
    ChainJoint joint;
    joint.name = j["name"].IsDefined() ? r.text(j["name"], field + ".name") : "joint" + std::to_string(i + 1);
    if (!names.insert(joint.name).second) r.fail(j, field + ".name", "duplicated joint name '" + joint.name + "'");
    joint.child = j["child"].IsDefined() ? r.text(j["child"], field + ".child") : "link" + std::to_string(i + 1);
    if (const YAML::Node t = j["type"]; t.IsDefined()) {
      const std::string type = r.text(t, field + ".type");
      if (type == "revolute")
        joint.type = JointType::revolute;
      else if (type == "continuous")
        joint.type = JointType::continuous;
      else if (type == "fixed")
        joint.type = JointType::fixed;
      else
        r.fail(t, field + ".type", "'" + type + "' is not one of: revolute, continuous, fixed");
    }
    YAML::Node pose;
    if (j["xyz"].IsDefined()) pose["xyz"] = j["xyz"];
    if (j["rpy"].IsDefined()) pose["rpy"] = j["rpy"];
    if (pose.IsMap()) joint.origin = read_pose(r, pose, field);  // else at its parent's frame
    if (const YAML::Node a = j["axis"]; a.IsDefined()) {
      const auto v = r.numbers(a, field + ".axis", 3, "components");
      joint.axis = Vec3(v[0], v[1], v[2]);
      const double norm = joint.axis.norm();
      if (!(norm > 0.0) || !std::isfinite(norm))
        r.fail(a, field + ".axis", "the axis must be a finite direction, not zero");
    }
    if (const YAML::Node l = j["limit"]; l.IsDefined() && !l.IsNull()) {
      if (joint.type != JointType::revolute) r.fail(l, field + ".limit", "only a revolute joint has position limits");
      const auto v = r.numbers(l, field + ".limit", 2, "angles (lower, upper in rad)");
      if (!(v[0] < v[1])) r.fail(l, field + ".limit", "lower limit must be below the upper limit");
      joint.limit = JointLimit{v[0], v[1]};
    }
    if (const YAML::Node v = j["velocity"]; v.IsDefined()) joint.velocity_limit = r.positive(v, field + ".velocity");
    if (const YAML::Node a = j["acceleration"]; a.IsDefined())
      joint.acceleration_limit = r.positive(a, field + ".acceleration");
    if (joint.type != JointType::fixed) ++moving;
    if (moving > kMaxJoints) r.fail(j, field, "at most " + std::to_string(kMaxJoints) + " moving joints are supported");
    joints.push_back(std::move(joint));
  }
  if (moving == 0) r.fail(list, "robot.joints", "the chain needs at least one revolute or continuous joint");
  Rigid tool;
  if (const YAML::Node t = node["tool"]; t.IsDefined()) tool = read_pose(r, t, "robot.tool");
  const std::string base = node["base"].IsDefined() ? r.text(node["base"], "robot.base") : "base";
  try {
    return Robot(std::move(joints), tool, base);
  } catch (const std::invalid_argument& e) {
    r.fail(list, "robot.joints", e.what());
  }
}

}  // namespace sextic::detail
