#include "json_output.hpp"

#include "sextic/support/overloaded.hpp"

#include <algorithm>
#include <cmath>

#include "cli_common.hpp"
#include "output_files.hpp"

namespace sextic::cli {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json json_of(const Vec3& v) { return nlohmann::json{v.x(), v.y(), v.z()}; }

nlohmann::json json_of(const Mat3& m) {
  return nlohmann::json{json_of(Vec3(m.row(0))), json_of(Vec3(m.row(1))), json_of(Vec3(m.row(2)))};
}

nlohmann::json to_json(const Evaluation& e, const Scenario& scenario) {
  nlohmann::json j;
  j["params"] = e.params;
  if (!e.error.empty()) j["error"] = e.error;
  j["feasible"] = e.feasible;
  j["collision"] = e.collision;
  j["within_velocity_limit"] = e.within_velocity_limit;
  j["within_acceleration_limit"] = e.within_acceleration_limit;
  j["fitness"] = number_or_null(e.fitness);
  j["cost"] = number_or_null(e.cost);
  j["f_theta"] = number_or_null(e.f_theta);
  j["f_c"] = number_or_null(e.f_c);
  j["joint_path_length"] = number_or_null(e.joint_path_length);
  j["max_velocity"] = number_or_null(e.max_velocity);
  j["max_acceleration"] = number_or_null(e.max_acceleration);
  j["max_velocity_per_joint"] = e.max_velocity_per_joint;
  j["max_acceleration_per_joint"] = e.max_acceleration_per_joint;
  j["max_jerk"] = number_or_null(e.max_jerk);
  j["max_jerk_per_joint"] = e.max_jerk_per_joint;
  j["within_jerk_limit"] = e.within_jerk_limit;
  j["within_position_limit"] = e.within_position_limit;
  j["min_position_per_joint"] = e.min_position_per_joint;
  j["max_position_per_joint"] = e.max_position_per_joint;
  j["position_limit_joints"] = e.position_limit_joints;
  j["duration"] = number_or_null(e.duration);
  j["min_clearance"] = number_or_null(e.min_clearance);
  j["min_clearance_time"] = number_or_null(e.min_clearance_time);
  j["min_clearance_link"] = e.min_clearance_link;
  j["min_clearance_obstacle"] = e.min_clearance_obstacle;
  if (e.min_clearance_other_link >= 0) j["min_clearance_other_link"] = e.min_clearance_other_link;
  j["min_distance"] = number_or_null(e.min_distance);
  j["violation"] = number_or_null(e.violation);
  j["certified_collision_free"] = e.certified_collision_free;
  j["continuous_min_clearance"] = number_or_null(e.certification.min_clearance);
  j["continuous_min_clearance_time"] = number_or_null(e.certification.min_clearance_time);
  j["continuous_first_contact_time"] = e.certification.first_contact_time
                                           ? nlohmann::json(*e.certification.first_contact_time)
                                           : nlohmann::json(nullptr);
  j["certification"] = {{"steps", e.certification.steps},
                        {"speed_bound", number_or_null(e.certification.speed_bound)},
                        {"tolerance", e.certification.tolerance}};
  if (!e.certification.note.empty()) j["certification"]["note"] = e.certification.note;
  j["certification"]["checker"] = e.certification.checker;
  j["certification"]["against"] = certified_against(e.certification.checker, e.certification.measure);
  j["certification"]["statement"] = certification_statement(scenario, e);
  if (e.first_collision) {
    j["first_collision"] = {{"time", e.first_collision->time},
                            {"sample", e.first_collision->sample},
                            {"link", e.first_collision->link},
                            {"link_name", describe_link(scenario, e.first_collision->link)},
                            {"obstacle", e.first_collision->obstacle}};
    if (e.first_collision->other_link >= 0) {
      j["first_collision"]["other_link"] = e.first_collision->other_link;
      j["first_collision"]["other_link_name"] = describe_link(scenario, e.first_collision->other_link);
    }
  } else {
    j["first_collision"] = nullptr;
  }
  return j;
}

nlohmann::json to_json(const Scenario& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["source"] = s.source;
  nlohmann::json dh = nlohmann::json::array();
  for (const auto& row : s.robot.rows())
    dh.push_back({{"a", row.a}, {"alpha", row.alpha}, {"d", row.d}, {"offset", row.offset}});
  nlohmann::json limits = nlohmann::json::array();
  for (const auto& l : s.robot.joint_limits())
    limits.push_back(l ? nlohmann::json{l->lower, l->upper} : nlohmann::json(nullptr));
  if (s.robot.is_dh()) {
    j["robot"] = {{"convention", s.robot.convention() == DhConvention::modified ? "modified" : "standard"},
                  {"dh", dh},
                  {"joint_limits", limits},
                  {"link_radius", s.link_radius}};
  } else {  // a general chain (robot.joints or URDF): each joint's origin, axis and type
    nlohmann::json joints = nlohmann::json::array();
    for (const ChainJoint& joint : s.robot.joints())
      joints.push_back({{"name", joint.name},
                        {"type", joint.type == JointType::fixed        ? "fixed"
                                 : joint.type == JointType::continuous ? "continuous"
                                                                       : "revolute"},
                        {"child", joint.child},
                        {"xyz", json_of(joint.origin.translation)},
                        {"rotation", json_of(joint.origin.rotation)},
                        {"axis", json_of(joint.axis)}});
    j["robot"] = {{"base", s.robot.links().front().name},
                  {"joints", joints},
                  {"tool", {{"xyz", json_of(s.robot.tool().translation)}, {"rotation", json_of(s.robot.tool().rotation)}}},
                  {"joint_limits", limits},
                  {"link_radius", s.link_radius}};
  }
  if (!s.capsules.empty()) {
    // The capsules over the arm's points (the view draws them; "a" == "b" is a sphere).
    nlohmann::json capsules = nlohmann::json::array();
    for (const LinkCapsule& c : s.capsules)
      capsules.push_back({{"link", c.link}, {"a", c.a}, {"b", c.b}, {"radius", c.radius}});
    j["robot"]["capsules"] = capsules;
    j["robot"].erase("link_radius");
    nlohmann::json pairs = nlohmann::json::array();
    for (const CapsulePair& p : s.self_pairs) pairs.push_back({p[0], p[1]});
    j["robot"]["self_collision_pairs"] = pairs;
  }
  j["motion"] = {{"start", s.start}, {"goal", s.goal}, {"duration", s.duration}, {"samples", s.samples}};
  if (s.free_duration()) j["motion"]["duration"] = {{"min", s.duration}, {"max", s.duration_max}};
  j["limits"] = {{"velocity", s.velocity_limit}, {"acceleration", s.acceleration_limit}};
  if (!s.jerk_limit.empty()) j["limits"]["jerk"] = s.jerk_limit;
  const auto& position = s.robot.joint_limits();
  if (std::any_of(position.begin(), position.end(), [](const auto& l) { return l.has_value(); }))
    j["limits"]["position"] = s.position_limits == PositionLimits::continuous ? "continuous" : "ends";
  j["fitness"] = {{"n1", s.weights.n1}, {"n2", s.weights.n2}};
  if (s.weights.n3 != 0.0) j["fitness"]["n3"] = s.weights.n3;
  if (s.infeasible == InfeasibleScore::graded) j["fitness"]["infeasible"] = "graded";
  if (const FamilyInfo& family = family_info(s.trajectory.kind); !family.count_key.empty())
    j["trajectory"] = {{"type", family.name}, {family.count_key, s.trajectory.coefficients}};
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : s.obstacles) {
    nlohmann::json item{{"type", shape_name(o)}, {"center", json_of(obstacle_center(o))}};
    std::visit(Overloaded{
                   [&](const Box& box) {
                     item["size"] = json_of(box.size);
                     item["rotation"] = json_of(box.rotation);
                   },
                   [&](const Sphere& sphere) { item["radius"] = sphere.radius; },
                   [&](const Cylinder& c) {
                     item["radius"] = c.radius;
                     item["length"] = c.length;
                     item["rotation"] = json_of(c.rotation);
                   },
               },
               o);
    obstacles.push_back(item);
  }
  j["obstacles"] = obstacles;
  j["bounds"] = {{"lower", s.lower}, {"upper", s.upper}};
  j["collision"] = s.collision;
  j["collision_time"] = s.collision_time == CollisionTime::samples ? "samples" : "continuous";
  j["certify_tolerance"] = s.certify_tolerance;
  return j;
}

nlohmann::json to_json(const OptionValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

void add_evaluation_summary(nlohmann::json& j, const Evaluation& e) {
  j["collision"] = e.collision;
  j["max_velocity"] = number_or_null(e.max_velocity);
  j["max_acceleration"] = number_or_null(e.max_acceleration);
  j["min_clearance"] = number_or_null(e.min_clearance);
  j["certified_collision_free"] = e.certified_collision_free;
  j["continuous_min_clearance"] = number_or_null(e.certification.min_clearance);
}

nlohmann::json to_json(const OptimizerResult& r, const TrajectoryProblem& problem) {
  nlohmann::json j;
  j["optimizer"] = r.optimizer;
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [name, value] : r.options) options[name] = to_json(value);
  j["options"] = options;
  j["seed"] = r.seed;
  j["threads"] = r.threads;
  j["checker"] = std::string(problem.checker().name());
  j["params"] = r.params;
  j["evaluations"] = r.evaluations;
  j["clipped_evaluations"] = r.clipped_evaluations;
  j["wall_seconds"] = r.wall_seconds;
  j["stop_reason"] = r.stop_reason.name();
  const Evaluation& e = r.evaluation;
  j["feasible"] = e.feasible;
  j["fitness"] = number_or_null(e.fitness);
  j["f_theta"] = number_or_null(e.f_theta);
  j["f_c"] = number_or_null(e.f_c);
  add_evaluation_summary(j, e);
  j["evaluation"] = to_json(e, problem.scenario());
  j["scenario"] = to_json(problem.scenario());
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : r.history)
    history.push_back(
        {{"evaluations", h.evaluations}, {"seconds", h.seconds}, {"best_fitness", number_or_null(h.best_fitness)}});
  j["history"] = history;
  nlohmann::json generations = nlohmann::json::array();
  for (const auto& g : r.generations)
    generations.push_back({{"generation", g.generation},
                           {"evaluations", g.evaluations},
                           {"best_fitness", number_or_null(g.best_fitness)},
                           {"mean_fitness", number_or_null(g.mean_fitness)},
                           {"stage", g.stage}});
  j["generations"] = generations;
  return j;
}

std::string certification_statement(const Scenario& s, const Evaluation& e) {
  const Certification& c = e.certification;
  const std::string against = certified_against(c.checker, c.measure);
  std::string out;
  if (e.certified_collision_free)
    out = "certified free of contact over [0, T] against " + against + " (tolerance " + format_number(c.tolerance) +
          " mm" + (c.note.empty() ? "" : "; " + c.note) + ")";
  else if (c.first_contact_time)
    out = "not certified against " + against + ": contact at t = " + format_number(*c.first_contact_time) + " s";
  else
    out = "not certified against " + against + (c.note.empty() ? "" : " (" + c.note + ")");
  // The certificate is computed either way; only collision_time: continuous makes it part of feasibility.
  if (s.collision_time != CollisionTime::continuous)
    out += "; feasibility is judged at the " + std::to_string(s.samples) +
           " samples only (collision_time: samples; continuous makes this certificate part of it)";
  return out;
}

}  // namespace sextic::cli
