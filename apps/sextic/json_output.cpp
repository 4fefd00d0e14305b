#include "json_output.hpp"

#include <cmath>

#include "cli_common.hpp"

namespace sextic::cli {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const Evaluation& e, const Robot& robot) {
  nlohmann::json j;
  j["params"] = e.params;
  j["feasible"] = e.feasible;
  j["collision"] = e.collision;
  j["within_velocity_limit"] = e.within_velocity_limit;
  j["within_acceleration_limit"] = e.within_acceleration_limit;
  j["fitness"] = number_or_null(e.fitness);
  j["cost"] = number_or_null(e.cost);
  j["f_theta"] = number_or_null(e.f_theta);
  j["f_c"] = number_or_null(e.f_c);
  j["max_velocity"] = number_or_null(e.max_velocity);
  j["max_acceleration"] = number_or_null(e.max_acceleration);
  j["max_velocity_per_joint"] = e.max_velocity_per_joint;
  j["max_acceleration_per_joint"] = e.max_acceleration_per_joint;
  j["min_clearance"] = number_or_null(e.min_clearance);
  j["min_clearance_time"] = number_or_null(e.min_clearance_time);
  j["min_clearance_link"] = e.min_clearance_link;
  j["min_clearance_obstacle"] = e.min_clearance_obstacle;
  j["min_distance"] = number_or_null(e.min_distance);
  if (e.first_collision) {
    j["first_collision"] = {{"time", e.first_collision->time},
                            {"sample", e.first_collision->sample},
                            {"link", e.first_collision->link},
                            {"link_name", describe_link(robot, e.first_collision->link)},
                            {"obstacle", e.first_collision->obstacle}};
  } else {
    j["first_collision"] = nullptr;
  }
  return j;
}

}  // namespace sextic::cli
