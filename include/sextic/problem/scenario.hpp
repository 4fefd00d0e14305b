#pragma once
// A scenario: the robot, the motion to plan, the limits, the obstacles, the bounds of G and the
// choices of collision checker and optimizer. Read from YAML by sextic/config/scenario_reader.hpp;
// see docs/config.md.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sextic/problem/budget.hpp"
#include "sextic/problem/trajectory_family.hpp"
#include "sextic/model/link_geometry.hpp"
#include "sextic/model/obstacle.hpp"
#include "sextic/support/options.hpp"
#include "sextic/model/robot.hpp"

namespace sextic {

struct FitnessWeights {
  double n1 = 1.0;    // weight of f_theta (rad)
  double n2 = 0.005;  // weight of f_c (mm)
  double n3 = 0.0;    // weight of the duration T (s): the time-optimal trade-off
};

// What an infeasible point scores (fitness.infeasible): 0, as in the paper, or 1 + its violation
// (TrajectoryProblem::violation), so that every feasible point (fitness < 0) beats every infeasible one
// and infeasible points are ranked by how far they are from feasible (Deb's feasibility rules, in the
// one number every solver minimizes).
enum class InfeasibleScore { zero, graded };

struct OptimizerChoice {
  std::string name = "ga";
  RawOptions options;
  SourceLocation where;
};

// Where the fitness's collision flag looks: at the time samples only (the paper), or over the
// whole of [0, T] through continuous-time certification.
enum class CollisionTime { samples, continuous };

// Where the robot's joint position limits (Robot::joint_limits()) are enforced: over the whole of
// [0, T], exactly on the polynomials, or only at the start and goal (as before they were checked
// over the motion; `limits.position: ends`, for reproducing older results).
enum class PositionLimits { continuous, ends };

struct Scenario {
  bool free_duration() const noexcept { return duration_max > duration; }
  std::string name;
  std::string source;  // file it came from, for messages
  Robot robot;
  double link_radius = 0.0;  // mm, of the polyline's segments when `capsules` is empty
  // The arm's capsules over Robot::arm_points() (robot.capsules, or a URDF's collision geometry);
  // empty: the polyline's segments, each inflated by link_radius (the paper's model).
  std::vector<LinkCapsule> capsules;
  // Pairs of capsules tested for self-collision (robot.self_collision); empty: off (the paper).
  std::vector<CapsulePair> self_pairs;
  std::vector<double> start;
  std::vector<double> goal;
  SourceLocation start_where, goal_where;  // of motion.start and motion.goal, for messages
  double duration = 10.0;                  // s; with a free duration, its lower end
  double duration_max = 10.0;              // s; above `duration`: T is a decision variable in [duration, duration_max]
  std::size_t samples = 101;               // time samples on [0, T], both ends included
  std::vector<double> velocity_limit;      // rad/s per joint
  std::vector<double> acceleration_limit;  // rad/s^2 per joint
  std::vector<double> jerk_limit;          // rad/s^3 per joint; empty: none
  PositionLimits position_limits = PositionLimits::continuous;  // of the robot's joint limits
  TrajectoryFamily trajectory;
  FitnessWeights weights;
  InfeasibleScore infeasible = InfeasibleScore::zero;
  std::vector<Obstacle> obstacles;
  // Bounds of the decision vector: one per joint (G) for the sextic; else joint-major per
  // coefficient, then the duration's range when it is free.
  std::vector<double> lower;
  std::vector<double> upper;
  std::string collision = "superquadric";
  RawOptions collision_options;
  SourceLocation collision_where;
  CollisionTime collision_time = CollisionTime::samples;
  double certify_tolerance = 0.5;  // mm: no contact deeper than this is missed by certification
  OptimizerChoice optimizer;
  Budget budget;
  // The best fitness known for this scenario and how it was found (for fixed-target statistics).
  std::optional<double> best_known;
  std::string best_known_method;
};

}  // namespace sextic
