#include "sextic/problem/trajectory_problem.hpp"

#include "sextic/collision/self_collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "collision/sphere_kernels.hpp"
#include "problem/certify_kernels.hpp"
#include "problem/sample_walk.hpp"
#include "support/scratch.hpp"
#include "sextic/model/segment_distance.hpp"

namespace sextic {
namespace {

// A cost of zero (no motion at all) would divide by zero; the floor keeps the fitness finite.
constexpr double kCostFloor = 1e-12;

double paper_fitness(double cost) { return -1.0 / std::max(cost, kCostFloor); }
// Relative excess weighs like penetration: 1 % over a limit counts as 1 mm inside an obstacle (the
// smoothed penalty form's 100 · relu(ratio − 1) scale).
constexpr double kLimitExcessScale = 100.0;
// A graded score that cannot be measured (not finite) is worse than any that can.
constexpr double kUnmeasuredScore = 1e30;
double graded_score(double violation) { return std::isfinite(violation) ? 1.0 + violation : kUnmeasuredScore; }

std::vector<double> time_samples(double duration, std::size_t samples) {
  std::vector<double> times(samples);
  for (std::size_t k = 0; k < samples; ++k)
    // The last sample is exactly T, not T rounded through a division.
    times[k] = k + 1 == samples ? duration : duration * static_cast<double>(k) / static_cast<double>(samples - 1);
  return times;
}

const Scenario& checked(const Scenario& s) {
  const std::size_t n = s.robot.dof();
  if (s.start.size() != n || s.goal.size() != n || s.velocity_limit.size() != n || s.acceleration_limit.size() != n ||
      (!s.jerk_limit.empty() && s.jerk_limit.size() != n))
    throw std::invalid_argument("scenario vectors must have one entry per joint");
  if (!family_info(s.trajectory.kind).free_duration && s.free_duration())
    throw std::invalid_argument("a free duration needs the polynomial or bspline trajectory");
  if (s.samples < 2) throw std::invalid_argument("at least two time samples are needed");
  return s;
}

}  // namespace

// The sphere capsules among the obstacles, for the vector loops: each sphere's least distance at a
// pose, exact_pose()'s values to the bit (signed_distance()'s expression, in its order).
struct TrajectoryProblem::SphereDistances : sphere_kernels::SphereSet {
  using SphereSet::SphereSet;
};

TrajectoryProblem::TrajectoryProblem(Scenario scenario, std::unique_ptr<CollisionChecker> checker)
    : scenario_(std::move(scenario)),
      checker_(std::move(checker)),
      times_(time_samples(checked(scenario_).duration, scenario_.samples)),
      motion_(make_parameterization(scenario_, times_)) {
  // The paper's family has a fast path; make_parameterization() makes it for FamilyKind::sextic.
  if (scenario_.trajectory.kind == FamilyKind::sextic)
    sextic_ = static_cast<const SexticParameterization*>(motion_.get());
  if (scenario_.lower.size() != dimension() || scenario_.upper.size() != dimension())
    throw std::invalid_argument("the bounds must have one entry per decision variable (" + std::to_string(dimension()) +
                                ")");
  capsules_ = scenario_.capsules.empty()
                  ? polyline_capsules(scenario_.robot.polyline_point_count(), scenario_.link_radius)
                  : scenario_.capsules;
  for (const LinkCapsule& c : capsules_) {
    if (c.a >= scenario_.robot.arm_point_count() || c.b >= scenario_.robot.arm_point_count())
      throw std::invalid_argument("a capsule names an arm point the robot does not have");
    // The batched kinematics bounds only the geometry points when there are any (ArmBatch::bounds).
    const std::size_t polyline = scenario_.robot.polyline_point_count();
    if (!scenario_.robot.geometry_points().empty() && (c.a < polyline || c.b < polyline))
      throw std::invalid_argument("a robot with geometry points takes its capsules on them, not on the polyline");
  }
  if (!checker_) {
    checker_ = make_checker(scenario_.collision,
                            World{scenario_.obstacles, scenario_.link_radius, capsules_, scenario_.self_pairs},
                            scenario_.collision_options, scenario_.collision_where);
    // Built on these capsules and pairs: its gaps are exact_pose()'s (a checker given by the caller
    // may hold other pairs).
    own_self_checker_ = dynamic_cast<const SelfCollisionChecker*>(checker_.get());
  }
  reach_ = scenario_.robot.joint_reach();
  const std::size_t n = joints();
  const std::vector<double> point_reach = scenario_.robot.point_reach();
  for (const LinkCapsule& c : capsules_)
    for (std::size_t j = 0; j < n; ++j) link_reach_.push_back(std::max(point_reach[c.a * n + j], point_reach[c.b * n + j]));
  for (const CapsulePair& p : scenario_.self_pairs) {
    const LinkCapsule &u = capsules_.at(p[0]), &v = capsules_.at(p[1]);
    const std::size_t common = std::min({scenario_.robot.moving_joints(u.a), scenario_.robot.moving_joints(u.b),
                                         scenario_.robot.moving_joints(v.a), scenario_.robot.moving_joints(v.b)});
    for (std::size_t j = 0; j < n; ++j)
      pair_reach_.push_back(j < common ? 0.0 : link_reach_[p[0] * n + j] + link_reach_[p[1] * n + j]);
  }
  const std::size_t entries = capsules_.size() + scenario_.self_pairs.size();
  const Robot& robot = scenario_.robot;
  for (const LinkCapsule& c : capsules_)
    entry_fixed_.push_back(robot.moving_joints(c.a) == 0 && robot.moving_joints(c.b) == 0);
  for (const CapsulePair& p : scenario_.self_pairs) {
    entry_fixed_.push_back(entry_fixed_[p[0]] && entry_fixed_[p[1]]);
    const LinkCapsule &u = capsules_[p[0]], &v = capsules_[p[1]];
    pair_of_spheres_.push_back(u.a == u.b && v.a == v.b);
    pair_radius_u_.push_back(u.radius);
    pair_radius_v_.push_back(v.radius);
  }
  reach_by_joint_.resize(n * entries);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t l = 0; l < capsules_.size(); ++l) reach_by_joint_[j * entries + l] = link_reach_[l * n + j];
    for (std::size_t p = 0; p < scenario_.self_pairs.size(); ++p)
      reach_by_joint_[j * entries + capsules_.size() + p] = pair_reach_[p * n + j];
  }
  const auto& limits = scenario_.robot.joint_limits();
  position_limits_.assign(joints(), std::nullopt);
  for (std::size_t j = 0; j < joints() && j < limits.size(); ++j)
    if (const auto& l = limits[j]) {
      if (!(l->lower < l->upper)) throw std::invalid_argument("a joint's lower position limit must be below its upper");
      position_limits_[j] = PositionLimit{l->lower, l->upper, 0.5 * (l->lower + l->upper), 0.5 * (l->upper - l->lower)};
    }
  // The joint space's range: each joint's limit, or a turn around its start and goal without one.
  for (std::size_t j = 0; j < joints(); ++j) {
    const std::optional<PositionLimit>& l = position_limits_[j];
    range_lower_.push_back(l ? l->lower : std::min(scenario_.start[j], scenario_.goal[j]) - std::numbers::pi);
    range_upper_.push_back(l ? l->upper : std::max(scenario_.start[j], scenario_.goal[j]) + std::numbers::pi);
  }
  if (scenario_.position_limits == PositionLimits::continuous)
    position_terms_ = static_cast<std::size_t>(
        std::count_if(position_limits_.begin(), position_limits_.end(), [](const auto& l) { return l.has_value(); }));
  for (const Obstacle& o : scenario_.obstacles) obstacle_bounds_.push_back(obstacle_bounds(o));
  obstacle_tree_ = ObstacleTree(obstacle_bounds_);
  const std::span<const Aabb> contact_bounds = checker_->contact_bounds();
  contact_tree_ = ObstacleTree(std::vector<Aabb>(contact_bounds.begin(), contact_bounds.end()));
  if (auto spheres = std::make_shared<SphereDistances>(capsules_, scenario_.obstacles); spheres->active())
    sphere_distances_ = std::move(spheres);
}

bool TrajectoryProblem::position_within(std::span<const double> x, std::size_t j, const PolynomialExtremum& m) const {
  const std::optional<PositionLimit>& l = position_limits_[j];
  if (!l) return true;
  if (m.at == 0.0) return scenario_.start[j] >= l->lower && scenario_.start[j] <= l->upper;
  if (m.at == motion_->duration(x)) return scenario_.goal[j] >= l->lower && scenario_.goal[j] <= l->upper;
  return m.value <= l->half;
}

double TrajectoryProblem::position_value(std::span<const double> x, std::size_t j, const PolynomialExtremum& m) const {
  const bool end = m.at == 0.0 || m.at == motion_->duration(x);
  return end && position_within(x, j, m) ? std::min(m.value, position_limits_[j]->half) : m.value;
}

LimitMaxima TrajectoryProblem::limit_maxima(std::span<const double> g, bool stop_at_violation) const {
  LimitMaxima m;
  const Scenario& s = scenario_;
  const bool jerk = !s.jerk_limit.empty();
  const bool positions = checks_positions();
  for (std::size_t j = 0; j < joints(); ++j) {
    JointMaxima& out = m.joint[j];
    m.joints = j + 1;
    // The position limit first: the cheapest test (the ends and one interior point for the sextic),
    // and the one a motion that swings wide breaks.
    if (positions && position_limits_[j]) {
      out.position = motion_->max_position_deviation(g, j, position_limits_[j]->centre);
      if (!position_within(g, j, out.position)) {
        m.within = false;
        if (stop_at_violation) return m;
      }
    }
    if (sextic_) {
      // The paper's fast path: one joint, closed-form maxima.
      const SexticJoint joint = sextic_->joint(j, g);
      out.velocity = joint.max_abs_velocity();
      if (out.velocity.value > s.velocity_limit[j]) {
        m.within = false;
        if (stop_at_violation) return m;  // a trajectory over a limit needs no more (the paper)
      }
      out.acceleration = joint.max_abs_acceleration();
      if (out.acceleration.value > s.acceleration_limit[j]) {
        m.within = false;
        if (stop_at_violation) return m;
      }
    } else {
      // The family's maxima per joint (the jerk only under a jerk limit, as for the sextic).
      const PolynomialExtremum position = out.position;
      out = motion_->joint_maxima(g, j, jerk);
      out.position = position;
      const bool within = out.velocity.value <= s.velocity_limit[j] &&
                          out.acceleration.value <= s.acceleration_limit[j] &&
                          (!jerk || out.jerk.value <= s.jerk_limit[j]);
      if (!within) {
        m.within = false;
        if (stop_at_violation) return m;
      }
      continue;
    }
    if (jerk) {
      out.jerk = motion_->max_jerk(g, j);
      if (out.jerk.value > s.jerk_limit[j]) {
        m.within = false;
        if (stop_at_violation) return m;
      }
    }
  }
  return m;
}

bool TrajectoryProblem::within_limits(std::span<const double> g) const {
  if (!sextic_) return limit_maxima(g, true).within;
  const Scenario& s = scenario_;
  const bool jerk = !s.jerk_limit.empty();
  const double T = sextic_->duration(), T2 = T * T;
  const bool positions = checks_positions();
  for (std::size_t j = 0; j < joints(); ++j) {
    // The position limit first, exactly as limit_maxima() (closed form: cheap).
    if (positions && position_limits_[j] &&
        !position_within(g, j, motion_->max_position_deviation(g, j, position_limits_[j]->centre)))
      return false;
    // With alpha = 30 D / T^5 and gamma = 3 G T (SexticJoint's factored form):
    //   qd  = s^2 (alpha + 3 G u),  s = t (t - T), u = 2t - T:  |qd|  <= T^4 / 16 (|alpha| + |gamma|);
    //   qdd = (T^3 / 8) (v^2 - 1) (5 gamma v^2 + 4 alpha v - gamma), |v| <= 1:  |qdd| <= T^3 / 2 (|alpha| + |gamma|).
    // A bound below the limit by far more than the maxima's rounding settles the verdict the
    // exact maximum would give; otherwise the exact maximum decides, as in limit_maxima().
    const double alpha = 30.0 * (s.goal[j] - s.start[j]) / (T2 * T2 * T), gamma = 3.0 * g[j] * T;
    const double scale = (std::abs(alpha) + std::abs(gamma)) * (1.0 + 1e-6);
    const bool velocity_clear = T2 * T2 / 16.0 * scale <= s.velocity_limit[j];
    const bool acceleration_clear = T2 * T / 2.0 * scale <= s.acceleration_limit[j];
    if (!velocity_clear || !acceleration_clear) {
      const SexticJoint joint = sextic_->joint(j, g);
      if (!velocity_clear && joint.max_abs_velocity().value > s.velocity_limit[j]) return false;
      if (!acceleration_clear && joint.max_abs_acceleration().value > s.acceleration_limit[j]) return false;
    }
    if (jerk && motion_->max_jerk(g, j).value > s.jerk_limit[j]) return false;
  }
  return true;
}

double TrajectoryProblem::total_cost(const PathMetrics& path, std::span<const double> x) const noexcept {
  const FitnessWeights& w = scenario_.weights;
  const double cost = w.n1 * path.f_theta + w.n2 * path.f_c;
  // Only when set, so that the paper's cost keeps its bits.
  return w.n3 != 0.0 ? cost + w.n3 * motion_->duration(x) : cost;
}

double TrajectoryProblem::fitness(std::span<const double> g) const {
  count();
  motion_->check(g);
  const Scenario& s = scenario_;
  // Limits first: a trajectory that breaks one scores 0 without any collision test (the paper).
  if (!within_limits(g)) return infeasible_score(g);
  PathMetrics path;
  // Certifying in continuous time, the walk keeps its blocks for the bulk pass at the same samples.
  const bool continuous = s.collision_time == CollisionTime::continuous;
  std::span<ArmBatch> keep;
  if (continuous) {
    thread_local Scratch<ArmBatch> blocks;
    keep = blocks.take(block_count(motion_->samples()));
  }
  if (!walk_blocks(g, path, [&](std::size_t, const ArmBatch& arm) { return checker_->first_collision(arm); }, keep))
    return infeasible_score(g);
  if (continuous && !certify_pass(g, false, keep).collision_free) return infeasible_score(g);
  const double cost = total_cost(path, g);
  if (!std::isfinite(cost)) return infeasible_score(g);  // cannot be judged: infeasible (evaluate() reports why)
  return paper_fitness(cost);
}

double TrajectoryProblem::infeasible_score(std::span<const double> g) const {
  return scenario_.infeasible == InfeasibleScore::zero ? 0.0 : graded_score(violation(g));
}

double TrajectoryProblem::violation(std::span<const double> g) const { return violation(g, nullptr, nullptr); }

double TrajectoryProblem::clearance_at(const Trajectory& motion, double t) const {
  const std::size_t n = joints(), points = scenario_.robot.arm_point_count();
  std::array<double, kMaxJoints> q{};
  std::array<Vec3, kMaxArmPoints> arm;
  for (std::size_t j = 0; j < n; ++j) q[j] = motion.position(j, t);
  scenario_.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
  return checker_->clearance(std::span<const Vec3>(arm.data(), points)).clearance;
}

double TrajectoryProblem::violation(std::span<const double> g, const Certification* bulk,
                                    const SampleContacts* samples) const {
  motion_->check(g);
  const Scenario& s = scenario_;
  const std::size_t n = joints();
  const LimitMaxima maxima = limit_maxima(g);
  auto excess = [](double value, double limit) { return std::max(0.0, value / limit - 1.0); };
  double over = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    over += excess(maxima.joint[j].velocity.value, s.velocity_limit[j]);
    over += excess(maxima.joint[j].acceleration.value, s.acceleration_limit[j]);
    if (!s.jerk_limit.empty()) over += excess(maxima.joint[j].jerk.value, s.jerk_limit[j]);
    if (checks_positions())
      if (const auto& l = position_limits_[j]) over += excess(position_value(g, j, maxima.joint[j].position), l->half);
  }
  SampleContacts measured;
  if (!samples) {
    PathMetrics path;
    walk_samples(g, path, [&](std::size_t, std::span<const Vec3> arm) {
      if (checker_->in_collision(arm)) {
        measured.any = true;
        measured.depth += std::max(0.0, -checker_->clearance_below(arm, 0.0).clearance);  // <= 0 here: exact
      }
      return true;
    });
    samples = &measured;
  }
  const bool contact = samples->any;
  double depth = samples->depth;
  if (!contact && s.collision_time == CollisionTime::continuous) {
    // Between the samples: the deepest point of the first contact certification finds, followed
    // through that contact with steps of a tenth of its depth (at least the tolerance), as
    // evaluate() measures it: within 10 %.
    const Certification c = bulk ? *bulk : certify(g);
    if (c.first_contact_time && c.speed_bound > 0.0) {
      const Trajectory motion = motion_->trajectory(g);
      for (double t = *c.first_contact_time; t <= motion.duration();) {
        const double clearance = clearance_at(motion, t);
        if (clearance > 0.0) break;
        depth = std::max(depth, -clearance);
        t += std::max(s.certify_tolerance, kContactDepthStep * -clearance) / c.speed_bound;
      }
    }
  }
  return kLimitExcessScale * over + depth;
}

bool TrajectoryProblem::feasible(std::span<const double> g) const {
  // The fitness is negative exactly for the feasible points (0, or at least 1 when graded, for the rest).
  return fitness(g) < 0.0;
}

double TrajectoryProblem::cost(std::span<const double> g) const {
  count();
  motion_->check(g);
  PathMetrics path;
  walk_blocks(g, path, [](std::size_t, const ArmBatch& arm) { return arm.samples; });
  return total_cost(path, g);
}

void TrajectoryProblem::objectives(std::span<const double> g, std::span<double> out) const {
  count();
  motion_->check(g);
  PathMetrics path;
  walk_blocks(g, path, [](std::size_t, const ArmBatch& arm) { return arm.samples; });
  out[0] = path.f_theta;
  out[1] = path.f_c;
}

double TrajectoryProblem::min_sample_clearance(std::span<const double> g, PathMetrics& path) const {
  // The smallest clearance over the samples, exactly, without measuring every sample: poses are
  // visited by increasing lower bound, and once the bound reaches the best clearance found no
  // later pose can be below it.
  const std::size_t points = scenario_.robot.arm_point_count();
  const std::size_t m = sample_times().size();
  std::vector<Vec3> poses(m * points);
  std::vector<std::pair<double, std::size_t>> order(m);
  walk_samples(g, path, [&](std::size_t k, std::span<const Vec3> arm) {
    std::copy(arm.begin(), arm.end(), poses.begin() + static_cast<long>(k * points));
    order[k] = {checker_->clearance_lower_bound(arm), k};
    return true;
  });
  std::sort(order.begin(), order.end());
  double min_clearance = std::numeric_limits<double>::infinity();
  for (const auto& [bound, k] : order) {
    if (bound >= min_clearance) break;
    const std::span<const Vec3> arm(poses.data() + k * points, points);
    min_clearance = std::min(min_clearance, checker_->clearance_below(arm, min_clearance).clearance);
  }
  return min_clearance;
}

double TrajectoryProblem::constraints(std::span<const double> g, std::span<double> c, std::span<double>,
                                      double* fitness) const {
  count();
  motion_->check(g);
  const std::size_t n = joints();
  const Scenario& s = scenario_;
  const LimitMaxima maxima = limit_maxima(g);
  bool within_limits = true;
  if (checks_positions())
    for (std::size_t j = 0; j < n; ++j) {
      const auto& l = position_limits_[j];
      c[1 + limit_kinds() * n + j] = l ? position_value(g, j, maxima.joint[j].position) / l->half - 1.0 : -1.0;
      within_limits = within_limits && position_within(g, j, maxima.joint[j].position);
    }
  for (std::size_t j = 0; j < n; ++j) {
    c[1 + j] = maxima.joint[j].velocity.value / s.velocity_limit[j] - 1.0;
    c[1 + n + j] = maxima.joint[j].acceleration.value / s.acceleration_limit[j] - 1.0;
    within_limits = within_limits && c[1 + j] <= 0.0 && c[1 + n + j] <= 0.0;
    if (!s.jerk_limit.empty()) {
      c[1 + 2 * n + j] = maxima.joint[j].jerk.value / s.jerk_limit[j] - 1.0;
      within_limits = within_limits && c[1 + 2 * n + j] <= 0.0;
    }
  }
  PathMetrics path;
  double min_clearance = min_sample_clearance(g, path);
  // A checker's clearance is <= 0 exactly when it reports a collision, so one query serves both.
  bool collision = min_clearance <= 0.0;
  if (s.collision_time == CollisionTime::continuous) {
    const Certification certified = certify(g, true);
    min_clearance = std::min(min_clearance, certified.min_clearance);
    collision = collision || !certified.collision_free;
  }
  // With no obstacles the clearance constraint is slack by a fixed amount.
  c[0] = std::isfinite(min_clearance) ? -min_clearance : -1.0;
  const double cost = total_cost(path, g);
  if (fitness) *fitness = within_limits && !collision && std::isfinite(cost) ? paper_fitness(cost) : infeasible_score(g);
  return cost;
}

void TrajectoryProblem::exact_pose(std::span<const Vec3> arm, std::size_t k, double t, ExactClosest& closest) const {
  const Scenario& s = scenario_;
  ExactApproach& o = closest.obstacles;
  // Each sphere's least distance (none for a centre that is not finite: then every capsule is scanned).
  alignas(64) std::array<double, kMaxArmPoints> sphere_least;
  sphere_kernels::Centres centres;
  const bool spheres = sphere_distances_ && centres.gather(arm, sphere_distances_->point);
  // (The checker's, when it measured this pose with the same spheres and obstacles: the fcl
  // checker's clearance at the sample.)
  if (spheres) sphere_distances_->least_reusing(centres, sphere_least.data(), false);
  sphere_kernels::SphereCursor sphere{spheres ? std::span<const std::size_t>(sphere_distances_->capsule)
                                               : std::span<const std::size_t>()};
  for (std::size_t i = 0; i < capsules_.size(); ++i) {
    const LinkCapsule& capsule = capsules_[i];
    // A sphere none of whose distances is below the least so far changes nothing (the scan keeps
    // only a strictly nearer one): it is passed over; the others are scanned as before.
    if (const std::size_t at = sphere.at(i); at != SIZE_MAX && !(sphere_least[at] < o.distance)) continue;
    const Vec3 &a = arm[capsule.a], &b = arm[capsule.b];
    auto measure = [&](std::size_t j) {
      const double d = segment_signed_distance(s.obstacles[j], a, b, 1e-6) - capsule.radius;
      if (d < o.distance) o = {d, t, k, static_cast<int>(i), static_cast<int>(j), -1};
    };
    // An obstacle lies in its box: its distance is at least the gap to the link's box, so the
    // boxes no nearer than the best so far are skipped (the minimum does not depend on the order).
    const Aabb box = segment_box(a, b);
    if (obstacle_tree_.active()) {
      obstacle_tree_.near(box, capsule.radius, o.distance, measure);
      continue;
    }
    for (std::size_t j = 0; j < s.obstacles.size(); ++j) {
      // The tree's skip, box by box, in index order (ties keep the lowest index, as before).
      const double gap = ObstacleTree::gap(obstacle_bounds_[j], box);
      if (!(gap > 0.0 && gap - capsule.radius - 1e-6 * (1.0 + gap) >= o.distance)) measure(j);
    }
  }
  // Self-collision: the capsules' exact gaps (the same measure for every checker), the first
  // least in pair order when it is below the least so far: the self-collision checker's, whose
  // filters skip the pairs that cannot be (the same gaps, to the bit), or pair by pair for a
  // checker the caller gave.
  if (own_self_checker_) {
    const PoseClearance least = own_self_checker_->self_clearance_below(arm, closest.self.distance);
    if (least.clearance < closest.self.distance)
      closest.self = {least.clearance, t, k, least.link, -1, least.other_link};
    return;
  }
  for (const CapsulePair& p : s.self_pairs) {
    const LinkCapsule &u = capsules_[p[0]], &v = capsules_[p[1]];
    const double d = segment_pair_distance(arm[u.a], arm[u.b], arm[v.a], arm[v.b]).distance - u.radius - v.radius;
    if (d < closest.self.distance) closest.self = {d, t, k, static_cast<int>(p[0]), -1, static_cast<int>(p[1])};
  }
}

std::string TrajectoryProblem::link_name(int capsule) const {
  if (capsule < 0 || static_cast<std::size_t>(capsule) >= capsules_.size()) return "no link";
  if (scenario_.capsules.empty()) return "arm segment " + std::to_string(capsule);
  return "capsule " + std::to_string(capsule) + " (" + capsules_[static_cast<std::size_t>(capsule)].link + ")";
}

std::optional<TrajectoryProblem::Blocked> TrajectoryProblem::endpoint_collision() const {
  const Scenario& s = scenario_;
  std::vector<Vec3> arm(s.robot.arm_point_count());
  for (const auto* pose : {&s.start, &s.goal}) {
    s.robot.arm_points(*pose, arm);
    if (!checker_->in_collision(arm)) continue;
    const PoseClearance c = checker_->clearance(arm);
    const bool start = pose == &s.start;
    const std::string what = c.obstacle >= 0
                                 ? link_name(c.link) + " with obstacle " + std::to_string(c.obstacle)
                                 : link_name(c.link) + " with " + link_name(c.other_link) + " (self-collision)";
    return Blocked{start ? "motion.start" : "motion.goal",
                   std::string("the ") + (start ? "start" : "goal") + " pose is already in collision (" + what + ", " +
                       checker_->name().data() + " checker): no trajectory can be collision-free"};
  }
  return std::nullopt;
}

Evaluation TrajectoryProblem::evaluate(std::span<const double> g) const {
  count();
  motion_->check(g);
  const std::size_t n = joints();
  const Scenario& s = scenario_;
  Evaluation e;
  e.params.assign(g.begin(), g.end());
  e.duration = motion_->duration(g);
  const LimitMaxima maxima = limit_maxima(g);
  // Positions over the motion, whether or not limits.position asks for them (reported either way).
  const Trajectory motion = motion_->trajectory(g);
  for (std::size_t j = 0; j < n; ++j) {
    const auto [low, high] = position_range(motion, j);
    e.min_position_per_joint.push_back(low);
    e.max_position_per_joint.push_back(high);
    if (const auto& l = position_limits_[j]) {
      const PolynomialExtremum deviation =
          checks_positions() ? maxima.joint[j].position : motion_->max_position_deviation(g, j, l->centre);
      if (!position_within(g, j, deviation)) {
        e.within_position_limit = false;
        e.position_limit_joints.push_back(j);
      }
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double v = maxima.joint[j].velocity.value;
    const double a = maxima.joint[j].acceleration.value;
    const double jk = s.jerk_limit.empty() ? motion_->max_jerk(g, j).value : maxima.joint[j].jerk.value;
    e.max_velocity_per_joint.push_back(v);
    e.max_acceleration_per_joint.push_back(a);
    e.max_jerk_per_joint.push_back(jk);
    e.max_velocity = std::max(e.max_velocity, v);
    e.max_acceleration = std::max(e.max_acceleration, a);
    e.max_jerk = std::max(e.max_jerk, jk);
    if (v > s.velocity_limit[j]) e.within_velocity_limit = false;
    if (a > s.acceleration_limit[j]) e.within_acceleration_limit = false;
    if (!s.jerk_limit.empty() && jk > s.jerk_limit[j]) e.within_jerk_limit = false;
  }
  e.min_clearance = std::numeric_limits<double>::infinity();
  ExactClosest exact;
  auto time_of = [&](std::size_t k) { return motion_->sample_time(k, g); };
  PathMetrics path;
  SampleContacts contacts;  // violation()'s, summed as it sums them
  const bool clearance_decides = checker_->clearance_decides_contact();
  // The walk keeps its blocks for the bulk certification below (at the same samples).
  thread_local Scratch<ArmBatch> blocks;
  const std::span<ArmBatch> keep = blocks.take(block_count(motion_->samples()));
  walk_samples(g, path, [&](std::size_t k, std::span<const Vec3> arm) {
    // Only a pose strictly below the least so far changes the least, and below its cutoff
    // clearance_below() is clearance() to the bit, its pair too: the pairs that cannot come below
    // the least so far are not measured.
    const double least = e.min_clearance;
    const PoseClearance c = checker_->clearance_below(arm, least);
    if (c.clearance < least) {
      e.min_clearance = c.clearance;
      e.min_clearance_time = time_of(k);
      e.min_clearance_link = c.link;
      e.min_clearance_obstacle = c.obstacle;
      e.min_clearance_other_link = c.other_link;
    }
    exact_pose(arm, k, time_of(k), exact);
    // Contact at the sample, and the clearance where it is at most 0 (else a value that is not:
    // >= 0 or NaN), for the first collision and violation(). Where the clearance decides contact,
    // from the clearance: the one above when it came below the least so far; no contact when the
    // least so far is positive and this pose did not come below it; else the clearance below the
    // least positive number. Elsewhere the contact test, and then the clearance below 0 as
    // violation() measures it. The contact test's verdicts and violation()'s values, to the bit.
    bool touching = false;
    double below_zero = 0.0;
    if (clearance_decides) {
      if (c.clearance < least)
        below_zero = c.clearance;
      else if (least > 0.0)
        below_zero = least;
      else
        below_zero = checker_->clearance_below(arm, std::numeric_limits<double>::denorm_min()).clearance;
      touching = below_zero <= 0.0;
    } else if (checker_->in_collision(arm)) {
      touching = true;
      below_zero = c.clearance < least ? c.clearance : checker_->clearance_below(arm, 0.0).clearance;
    }
    if (touching) {
      contacts.any = true;
      contacts.depth += std::max(0.0, -below_zero);
      if (!e.first_collision) {
        const PoseClearance hit = c.clearance < least ? c : checker_->clearance(arm);
        e.first_collision = CollisionEvent{time_of(k), k, hit.link, hit.obstacle, hit.other_link};
      }
    }
    return true;
  }, keep);
  e.min_distance = exact.distance();
  {
    std::array<double, kMaxJoints> previous{}, q{};
    for (std::size_t k = 0; k < sample_times().size(); ++k) {
      motion.positions(time_of(k), std::span<double>(q.data(), n));
      if (k > 0) {
        double step = 0.0;
        for (std::size_t j = 0; j < n; ++j) step += (q[j] - previous[j]) * (q[j] - previous[j]);
        e.joint_path_length += std::sqrt(step);
      }
      previous = q;
    }
  }
  e.f_theta = path.f_theta;
  e.f_c = path.f_c;
  e.collision = e.first_collision.has_value();
  e.feasible = !e.collision && e.within_velocity_limit && e.within_acceleration_limit && e.within_jerk_limit &&
               (e.within_position_limit || !checks_positions());
  e.cost = total_cost(path, g);
  std::optional<Certification> bulk;  // the verdict's pass, for violation() below
  e.certification = certify_measured(g, &bulk, keep);
  e.certification.checker = std::string(checker().name());
  e.certification.measure = checker().measure();
  e.certified_collision_free = e.certification.collision_free;
  if (s.collision_time == CollisionTime::continuous && !e.certified_collision_free) {
    e.collision = true;
    e.feasible = false;
  }
  // The clearance may be +inf (no obstacles); nothing else may be other than finite.
  if (!std::isfinite(e.cost) || !std::isfinite(e.max_velocity) || !std::isfinite(e.max_acceleration) ||
      std::isnan(e.min_clearance)) {
    e.error = "a metric is not finite (cost " + std::to_string(e.cost) + ", max velocity " +
              std::to_string(e.max_velocity) + "): the scenario's scale is beyond double precision";
    e.feasible = false;
  }
  if (e.feasible) {
    e.fitness = paper_fitness(e.cost);
  } else {
    e.violation = violation(g, bulk ? &*bulk : nullptr, &contacts);
    e.fitness = s.infeasible == InfeasibleScore::zero ? 0.0 : graded_score(e.violation);
  }
  return e;
}

double TrajectoryProblem::entry_speeds(std::span<const double> rate, std::span<double> speed) const {
  const std::size_t entries = capsules_.size() + scenario_.self_pairs.size();
  return certify_kernels::kernels().speeds(rate.data(), joints(), reach_by_joint_.data(), entries, speed.data());
}

}  // namespace sextic
