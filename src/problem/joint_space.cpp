// The trajectory problem's joint space (sextic/problem/joint_space.hpp): poses and straight edges
// for planners, and the fit of their paths back to the trajectory family (docs/ompl.md).

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {

std::vector<double> cumulative_lengths(const JointPath& path) {
  std::vector<double> cumulative(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d2 = 0.0;
    for (std::size_t j = 0; j < path[i].size(); ++j) d2 += (path[i][j] - path[i - 1][j]) * (path[i][j] - path[i - 1][j]);
    cumulative[i] = cumulative[i - 1] + std::sqrt(d2);
  }
  return cumulative;
}

bool TrajectoryProblem::pose_free(std::span<const double> q) const {
  const std::size_t n = joints();
  if (q.size() != n) throw std::invalid_argument("a pose needs one angle per joint");
  for (std::size_t j = 0; j < n; ++j)
    if (!(q[j] >= range_lower_[j] && q[j] <= range_upper_[j])) return false;
  std::array<Vec3, kMaxArmPoints> arm;
  const std::span<Vec3> points(arm.data(), scenario_.robot.arm_point_count());
  scenario_.robot.arm_points(q, points);
  return !checker_->in_collision(points);
}

EdgeCheck TrajectoryProblem::edge_free(std::span<const double> a, std::span<const double> b) const {
  const std::size_t n = joints();
  if (a.size() != n || b.size() != n) throw std::invalid_argument("an edge needs one angle per joint at each end");
  EdgeCheck result;
  // The range is a box: an edge between two poses inside it stays inside.
  for (std::size_t j = 0; j < n; ++j)
    if (!(b[j] >= range_lower_[j] && b[j] <= range_upper_[j])) {
      result.free = false;
      result.last_free = 0.0;
      return result;
    }
  // Along the edge joint j moves |b_j - a_j| per unit of s, so each link's points move at most
  // sum_j |b_j - a_j| link_reach_ per unit (and each self-collision pair's gap shrinks at most
  // sum_j |b_j - a_j| pair_reach_): the speeds of certification (certification.cpp), in s.
  std::array<double, kMaxJoints> rate{};
  for (std::size_t j = 0; j < n; ++j) rate[j] = std::abs(b[j] - a[j]);
  const std::size_t links = capsules_.size(), pairs = scenario_.self_pairs.size();
  std::vector<double> entry_speed(links + pairs);
  const double fastest = entry_speeds(std::span<const double>(rate.data(), n), entry_speed);
  double any_point = 0.0;
  for (std::size_t j = 0; j < n; ++j) any_point += rate[j] * reach_[j];
  const std::span<const double> all(entry_speed);
  const LinkSpeeds speeds{all.first(links), all.subspan(links), std::max(any_point, fastest)};

  std::array<double, kMaxJoints> q{};
  std::array<Vec3, kMaxArmPoints> arm;
  const std::span<Vec3> points(arm.data(), scenario_.robot.arm_point_count());
  auto pose_at = [&](double s) {
    for (std::size_t j = 0; j < n; ++j) q[j] = s == 1.0 ? b[j] : a[j] + s * (b[j] - a[j]);
    scenario_.robot.arm_points(std::span<const double>(q.data(), n), points);
    ++result.poses;
  };
  // Conservative advancement from s = 0 (a is checked by the caller): from each checked pose no
  // link reaches contact within the checker's time bound at these speeds, and the step is never
  // below tolerance / the fastest, so no contact deeper than the tolerance falls between two
  // checks. A step that reaches s = 1 checks b itself.
  if (!(fastest > 0.0)) {  // nothing that could touch moves: b is every pose of the edge
    pose_at(1.0);
    result.free = !checker_->in_collision(points);
    result.last_free = result.free ? 1.0 : 0.0;
    return result;
  }
  const double floor = scenario_.certify_tolerance / fastest;
  double s = 0.0;
  pose_at(0.0);
  --result.poses;  // a's pose gives the first step; it is not checked again
  while (true) {
    const double step = std::max(checker_->time_lower_bound(points, speeds), floor);
    const double next = s + step >= 1.0 ? 1.0 : s + step;
    pose_at(next);
    if (checker_->in_collision(points)) {
      result.free = false;
      result.last_free = s;
      return result;
    }
    s = next;
    if (s >= 1.0) return result;
  }
}

namespace {

// Where along `path` (by L2 length in joint space) a fraction f of its length lies.
void point_along(const JointPath& path, std::span<const double> cumulative, double f, std::span<double> out) {
  const double target = f * cumulative.back();
  std::size_t i = 1;
  while (i + 1 < path.size() && cumulative[i] < target) ++i;
  const double span = cumulative[i] - cumulative[i - 1];
  const double w = span > 0.0 ? std::clamp((target - cumulative[i - 1]) / span, 0.0, 1.0) : 1.0;
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = path[i - 1][j] + w * (path[i][j] - path[i - 1][j]);
}

}  // namespace

PathFit TrajectoryProblem::fit_path(const JointPath& path, std::span<const std::pair<double, double>> emphasis) const {
  const std::size_t n = joints(), k = motion_->coefficients_per_joint(), dim = dimension();
  const Scenario& s = scenario_;
  constexpr double kEndTolerance = 1e-9;  // rad: a planner's start and goal states are copies
  if (path.size() < 2) throw std::invalid_argument("a path needs at least its start and its goal");
  for (const std::vector<double>& v : path)
    if (v.size() != n) throw std::invalid_argument("a path's poses need one angle per joint");
  for (std::size_t j = 0; j < n; ++j)
    if (!(std::abs(path.front()[j] - s.start[j]) <= kEndTolerance && std::abs(path.back()[j] - s.goal[j]) <= kEndTolerance))
      throw std::invalid_argument("the path does not join the problem's start to its goal");

  // The family's straight-line point: every coefficient 0, the duration at its shortest.
  PathFit fit;
  fit.x.assign(dim, 0.0);
  if (motion_->free_duration()) fit.x[dim - 1] = s.duration;
  const double reference_duration = motion_->duration(fit.x);
  const Trajectory line = motion_->trajectory(fit.x);

  // The line's timing s(u) from the joint that moves most (q_j = start_j + D_j s(u) at x = 0).
  std::size_t lead = 0;
  for (std::size_t j = 1; j < n; ++j)
    if (std::abs(s.goal[j] - s.start[j]) > std::abs(s.goal[lead] - s.start[lead])) lead = j;
  const double lead_span = s.goal[lead] - s.start[lead];

  const std::vector<double> cumulative = cumulative_lengths(path);

  // Fit points inside (0, 1): the coefficients' basis functions vanish at both ends, which the
  // family pins to the start and the goal.
  const std::size_t m = std::max<std::size_t>(200, 20 * k);
  std::vector<double> u(m);
  for (std::size_t i = 0; i < m; ++i) u[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(m);

  // Each coefficient's basis function at the fit points, the same for every joint: joint 0's
  // response to it (positions are affine in the coefficients and do not depend on T).
  Eigen::MatrixXd basis(m, k);
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<double> x = fit.x;
    const double bound = std::max(std::abs(s.lower[i]), std::abs(s.upper[i]));
    const double delta = std::isfinite(bound) && bound > 0.0 ? bound : 1.0;
    x[i] = delta;
    const Trajectory probe = motion_->trajectory(x);
    for (std::size_t r = 0; r < m; ++r) {
      const double t = u[r] * reference_duration;
      basis(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = (probe.position(0, t) - line.position(0, t)) / delta;
    }
  }
  // The targets: the path in the line's own timing (a fraction s(u) of its length at u), less
  // the line's motion; so the straight line itself fits with every coefficient 0.
  Eigen::MatrixXd residual(m, n);
  std::vector<double> on_path(n);
  for (std::size_t r = 0; r < m; ++r) {
    const double t = u[r] * reference_duration;
    const double progress = lead_span != 0.0 ? (line.position(lead, t) - s.start[lead]) / lead_span : u[r];
    point_along(path, cumulative, std::clamp(progress, 0.0, 1.0), on_path);
    for (std::size_t j = 0; j < n; ++j)
      residual(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = on_path[j] - line.position(j, t);
  }
  // Weighted least squares: row r counts w_r times (its square root scales the row).
  constexpr double kEmphasisWidth = 0.03;  // in u: a contact's neighbourhood
  Eigen::VectorXd w = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(m));
  for (const auto& [at, weight] : emphasis)
    for (std::size_t r = 0; r < m; ++r) {
      const double d = (u[r] - at) / kEmphasisWidth;
      w(static_cast<Eigen::Index>(r)) += (weight - 1.0) * std::exp(-d * d);
    }
  const Eigen::VectorXd root = w.cwiseSqrt();
  const Eigen::MatrixXd coefficients =
      (root.asDiagonal() * basis).colPivHouseholderQr().solve(root.asDiagonal() * residual);  // k x n
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < k; ++i) {
      double& c = fit.x[j * k + i];
      c = coefficients(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      const double clamped = std::clamp(c, s.lower[j * k + i], s.upper[j * k + i]);
      if (clamped != c) fit.clamped = true;
      c = clamped;
    }
  if (fit.clamped) fit.note = "a coefficient was clamped into its bounds";
  {
    const Trajectory fitted = motion_->trajectory(fit.x);
    for (std::size_t r = 0; r < m; ++r) {
      const double t = u[r] * reference_duration;
      for (std::size_t j = 0; j < n; ++j)
        fit.max_deviation =
            std::max(fit.max_deviation, std::abs(fitted.position(j, t) - line.position(j, t) -
                                                 residual(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j))));
    }
  }

  // The duration: velocities scale as 1/T, accelerations as 1/T^2 and jerks as 1/T^3 at fixed
  // positions, so the shortest T within every limit follows from the maxima at one T.
  if (motion_->free_duration()) {
    const bool jerk = !s.jerk_limit.empty();
    double shortest = s.duration;
    for (std::size_t j = 0; j < n; ++j) {
      const JointMaxima mx = motion_->joint_maxima(fit.x, j, jerk);
      shortest = std::max(shortest, reference_duration * mx.velocity.value / s.velocity_limit[j]);
      shortest = std::max(shortest, reference_duration * std::sqrt(mx.acceleration.value / s.acceleration_limit[j]));
      if (jerk) shortest = std::max(shortest, reference_duration * std::cbrt(mx.jerk.value / s.jerk_limit[j]));
    }
    // A hair above, so that rounding does not put a maximum on the wrong side of its limit.
    shortest *= 1.0 + 1e-9;
    if (shortest > s.duration_max) {
      fit.clamped = true;
      fit.note = (fit.note.empty() ? "" : fit.note + "; ") +
                 "the limits need a longer duration than the scenario's maximum";
    }
    fit.x[dim - 1] = std::clamp(shortest, s.duration, s.duration_max);
  }
  fit.duration = motion_->duration(fit.x);
  return fit;
}

double TrajectoryProblem::first_contact(std::span<const double> x) const {
  const Certification c = certify(x);
  if (c.collision_free) return -1.0;
  const double duration = motion_->duration(x);
  return c.first_contact_time && duration > 0.0 ? std::clamp(*c.first_contact_time / duration, 0.0, 1.0) : 0.0;
}

}  // namespace sextic
