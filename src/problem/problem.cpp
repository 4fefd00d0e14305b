#include "sextic/problem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sextic {
namespace {

using ArmBuffer = std::array<Vec3, kMaxJoints + 1>;
using JointBuffer = std::array<double, kMaxJoints>;

// A cost of zero (no motion at all) would divide by zero; the floor keeps the fitness finite.
constexpr double kCostFloor = 1e-12;

double paper_fitness(double cost) { return -1.0 / std::max(cost, kCostFloor); }

}  // namespace

TrajectoryProblem::TrajectoryProblem(Scenario scenario, std::unique_ptr<CollisionChecker> checker)
    : scenario_(std::move(scenario)), checker_(std::move(checker)) {
  const std::size_t n = scenario_.robot.dof();
  if (scenario_.start.size() != n || scenario_.goal.size() != n || scenario_.lower.size() != n ||
      scenario_.upper.size() != n || scenario_.velocity_limit.size() != n ||
      scenario_.acceleration_limit.size() != n)
    throw std::invalid_argument("scenario vectors must have one entry per joint");
  if (scenario_.samples < 2) throw std::invalid_argument("at least two time samples are needed");
  if (!checker_)
    checker_ = make_checker(scenario_.collision, World{scenario_.obstacles, scenario_.link_radius},
                            scenario_.collision_options, scenario_.collision_where);
  reach_ = scenario_.robot.joint_reach();
  const std::size_t m = scenario_.samples;
  const double T = scenario_.duration;
  times_.resize(m);
  basis_.resize(m);
  quintic_samples_.resize(m * n);
  std::vector<SexticJoint> quintic;
  for (std::size_t j = 0; j < n; ++j) quintic.emplace_back(scenario_.start[j], scenario_.goal[j], T, 0.0);
  for (std::size_t k = 0; k < m; ++k) {
    // The last sample is exactly T, not T rounded through a division.
    const double t = k + 1 == m ? T : T * static_cast<double>(k) / static_cast<double>(m - 1);
    times_[k] = t;
    basis_[k] = SexticJoint::g_basis(t, T);
    for (std::size_t j = 0; j < n; ++j) quintic_samples_[k * n + j] = quintic[j].position(t);
  }
}

void TrajectoryProblem::check_dimension(std::span<const double> g) const {
  if (g.size() != dimension())
    throw std::invalid_argument("expected " + std::to_string(dimension()) + " parameters, got " +
                                std::to_string(g.size()));
}

void TrajectoryProblem::joint_positions(std::size_t sample, std::span<const double> g,
                                        std::span<double> q) const {
  const std::size_t n = dimension();
  const double b = basis_[sample];
  const double* base = &quintic_samples_[sample * n];
  for (std::size_t j = 0; j < n; ++j) q[j] = base[j] + g[j] * b;
}

SexticTrajectory TrajectoryProblem::trajectory(std::span<const double> g) const {
  check_dimension(g);
  return SexticTrajectory(scenario_.start, scenario_.goal, scenario_.duration, g);
}

double TrajectoryProblem::fitness(std::span<const double> g) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  check_dimension(g);
  const std::size_t n = dimension();
  const Scenario& s = scenario_;
  // Limits first: a trajectory that breaks one scores 0 without any collision test (the paper).
  for (std::size_t j = 0; j < n; ++j) {
    const SexticJoint joint(s.start[j], s.goal[j], s.duration, g[j]);
    if (joint.max_abs_velocity().value > s.velocity_limit[j]) return 0.0;
    if (joint.max_abs_acceleration().value > s.acceleration_limit[j]) return 0.0;
  }
  JointBuffer q{}, previous{};
  ArmBuffer arm;
  const std::size_t points = s.robot.arm_point_count();
  const std::span<const Vec3> arm_view(arm.data(), points);
  double f_theta = 0.0, f_c = 0.0;
  Vec3 previous_tip = Vec3::Zero();
  for (std::size_t k = 0; k < times_.size(); ++k) {
    joint_positions(k, g, q);
    s.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
    if (checker_->in_collision(arm_view)) return 0.0;
    const Vec3& tip = arm[points - 1];
    if (k > 0) {
      for (std::size_t j = 0; j < n; ++j) f_theta += std::abs(q[j] - previous[j]);
      f_c += (tip - previous_tip).norm();
    }
    previous = q;
    previous_tip = tip;
  }
  if (s.collision_time == CollisionTime::continuous && !certify(g).collision_free) return 0.0;
  return paper_fitness(s.weights.n1 * f_theta + s.weights.n2 * f_c);
}

Certification TrajectoryProblem::certify(std::span<const double> g, bool measure_clearance) const {
  check_dimension(g);
  const std::size_t n = dimension();
  const Scenario& s = scenario_;
  std::array<SexticJoint, kMaxJoints> joints;
  Certification c;
  c.tolerance = s.certify_tolerance;
  for (std::size_t j = 0; j < n; ++j) {
    joints[j] = SexticJoint(s.start[j], s.goal[j], s.duration, g[j]);
    c.speed_bound += joints[j].max_abs_velocity().value * reach_[j];
  }
  c.min_clearance = std::numeric_limits<double>::infinity();
  JointBuffer q{};
  ArmBuffer arm;
  const std::size_t points = s.robot.arm_point_count();
  const std::span<const Vec3> arm_view(arm.data(), points);
  // Steps are at least tolerance / speed, so their number is bounded by the arm's travel over the
  // tolerance; the cap only guards against absurd inputs and then reports "not certified".
  constexpr std::size_t kMaxSteps = 50'000'000;
  double t = 0.0;
  for (;;) {
    for (std::size_t j = 0; j < n; ++j) q[j] = joints[j].position(t);
    s.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
    ++c.steps;
    if (measure_clearance) {
      const PoseClearance pc = checker_->clearance(arm_view);
      if (pc.clearance < c.min_clearance) {
        c.min_clearance = pc.clearance;
        c.min_clearance_time = t;
      }
    }
    if (checker_->in_collision(arm_view)) {
      if (!c.first_contact_time) c.first_contact_time = t;
      c.collision_free = false;
      if (!measure_clearance) return c;
    }
    if (t >= s.duration) return c;
    if (c.steps >= kMaxSteps) {
      c.collision_free = false;
      return c;
    }
    if (c.speed_bound <= 0.0) {  // the arm does not move: the first pose is every pose
      t = s.duration;
      continue;
    }
    const double clearance = checker_->distance_lower_bound(arm_view);
    t = std::min(s.duration, t + std::max(clearance, c.tolerance) / c.speed_bound);
  }
}

Evaluation TrajectoryProblem::evaluate(std::span<const double> g) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  check_dimension(g);
  const std::size_t n = dimension();
  const Scenario& s = scenario_;
  Evaluation e;
  e.params.assign(g.begin(), g.end());
  for (std::size_t j = 0; j < n; ++j) {
    const SexticJoint joint(s.start[j], s.goal[j], s.duration, g[j]);
    const double v = joint.max_abs_velocity().value;
    const double a = joint.max_abs_acceleration().value;
    e.max_velocity_per_joint.push_back(v);
    e.max_acceleration_per_joint.push_back(a);
    e.max_velocity = std::max(e.max_velocity, v);
    e.max_acceleration = std::max(e.max_acceleration, a);
    if (v > s.velocity_limit[j]) e.within_velocity_limit = false;
    if (a > s.acceleration_limit[j]) e.within_acceleration_limit = false;
  }
  JointBuffer q{}, previous{};
  ArmBuffer arm;
  const std::size_t points = s.robot.arm_point_count();
  const std::span<const Vec3> arm_view(arm.data(), points);
  Vec3 previous_tip = Vec3::Zero();
  e.min_clearance = std::numeric_limits<double>::infinity();
  e.min_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < times_.size(); ++k) {
    joint_positions(k, g, q);
    s.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
    const PoseClearance c = checker_->clearance(arm_view);
    if (c.clearance < e.min_clearance) {
      e.min_clearance = c.clearance;
      e.min_clearance_time = times_[k];
      e.min_clearance_link = c.link;
      e.min_clearance_obstacle = c.obstacle;
    }
    for (std::size_t i = 0; i + 1 < points; ++i)
      for (const Obstacle& obstacle : s.obstacles)
        e.min_distance = std::min(
            e.min_distance, segment_signed_distance(obstacle, arm[i], arm[i + 1], 1e-6) - s.link_radius);
    if (!e.first_collision && checker_->in_collision(arm_view))
      e.first_collision = CollisionEvent{times_[k], k, c.link, c.obstacle};
    const Vec3& tip = arm[points - 1];
    if (k > 0) {
      for (std::size_t j = 0; j < n; ++j) e.f_theta += std::abs(q[j] - previous[j]);
      e.f_c += (tip - previous_tip).norm();
    }
    previous = q;
    previous_tip = tip;
  }
  e.collision = e.first_collision.has_value();
  e.feasible = !e.collision && e.within_velocity_limit && e.within_acceleration_limit;
  e.cost = s.weights.n1 * e.f_theta + s.weights.n2 * e.f_c;
  e.certification = certify(g, true);
  e.certified_collision_free = e.certification.collision_free;
  if (s.collision_time == CollisionTime::continuous && !e.certified_collision_free) {
    e.collision = true;
    e.feasible = false;
  }
  e.fitness = e.feasible ? paper_fitness(e.cost) : 0.0;
  return e;
}

}  // namespace sextic
