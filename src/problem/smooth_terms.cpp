// The trajectory problem's smooth terms: the smoothed cost with its gradient, every (sample, link,
// obstacle) separation and the joints' limits, in one pass (sextic/problem/smooth_terms.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sextic/model/segment_distance.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/support/overloaded.hpp"

namespace sextic {
namespace {

// The signed distance is 1-Lipschitz, so from a link's midpoint no point of the link is nearer than
// this: far links are skipped where only near ones matter. The box of a rotated cylinder is loose;
// its exact distance from the midpoint is a tighter bound.
bool far_beyond(const Obstacle& obstacle, const Aabb& box, const Vec3& a, const Vec3& c, double radius, double beyond) {
  const double half = 0.5 * (c - a).norm();
  const Vec3 mid = 0.5 * (a + c);
  const double outside = (mid.cwiseMax(box.lo) - mid).cwiseMax(mid - mid.cwiseMin(box.hi)).norm();
  if (outside - half - radius > beyond) return true;
  return std::visit(Overloaded{
                        [](const Box&) { return false; },
                        [](const Sphere&) { return false; },
                        [&](const Cylinder&) { return signed_distance(obstacle, mid) - half - radius > beyond; },
                    },
                    obstacle);
}

}  // namespace

std::size_t TrajectoryProblem::separation_count() const noexcept {
  return sample_times().size() * (capsules_.size() * scenario_.obstacles.size() + scenario_.self_pairs.size());
}

double TrajectoryProblem::smooth_terms(std::span<const double> g, const SmoothTermsRequest& request,
                                       SmoothTermsSink& sink) const {
  count();
  motion_->check(g);
  if (request.smoothing.size() != 2)
    throw std::invalid_argument("the trajectory problem's smooth terms take two smoothing widths (rad, mm)");
  const Scenario& s = scenario_;
  const std::size_t n = joints();
  // Joint j's position depends on its k coefficients j*k .. j*k + k - 1 (the sextic: k = 1, its G);
  // with a free duration the last variable, T, moves no sample.
  const std::size_t kc = motion_->coefficients_per_joint();
  const std::size_t dim = dimension();
  const Robot& robot = s.robot;
  const std::size_t points = robot.arm_point_count();
  const std::span<double> cost_gradient = request.cost_gradient;
  const bool want_cost_gradient = !cost_gradient.empty();
  const bool want_term_gradient = request.term_gradients;
  std::array<Vec3, kMaxJoints> axis_points, axis_dirs;
  std::array<double, kMaxJoints> q{}, previous{};
  std::vector<double> dclear(dim, 0.0);
  std::array<Vec3, kMaxArmPoints> arm;
  Vec3 previous_tip = Vec3::Zero();
  std::array<Vec3, kMaxJoints> tip_jacobian, previous_tip_jacobian;
  double cost = 0.0;
  const double ea = request.smoothing[0], el = request.smoothing[1];
  std::size_t index = 0;
  std::vector<std::size_t> near;  // the obstacles the tree finds near a link
  // Joint j moves arm point i when j < moving[i].
  std::array<std::size_t, kMaxArmPoints> moving{};
  for (std::size_t i = 0; i < points; ++i) moving[i] = robot.moving_joints(i);
  auto moves = [&](std::size_t j, std::size_t i) { return j < moving[i]; };
  const std::size_t tip_point = robot.polyline_point_count() - 1;
  // The kinematics in blocks (vectorized), the rest sample by sample.
  const std::size_t m = sample_times().size();
  JointBatch joint_block;
  ArmBatch arm_block;
  AxisBatch axis_block;
  const bool need_axes = want_cost_gradient || want_term_gradient;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t lane = k % kBatchSamples;
    if (lane == 0) {
      sample_block(g, k, std::min(kBatchSamples, m - k), joint_block);
      if (need_axes)
        robot.arm_points(joint_block, arm_block, axis_block);
      else
        robot.arm_points(joint_block, arm_block);
    }
    const std::span<const double> b = motion_->position_derivatives(k);
    for (std::size_t j = 0; j < n; ++j) q[j] = joint_block.q[j][lane];
    arm_block.gather(lane, std::span<Vec3>(arm.data(), points));
    if (need_axes)
      for (std::size_t j = 0; j < n; ++j) {
        axis_points[j] = axis_block.axis_point(j, lane);
        axis_dirs[j] = axis_block.axis_direction(j, lane);
      }
    const Vec3& tip = arm[tip_point];
    if (want_cost_gradient)
      for (std::size_t j = 0; j < n; ++j)
        tip_jacobian[j] = moves(j, tip_point) ? Vec3(axis_dirs[j].cross(tip - axis_points[j])) : Vec3(Vec3::Zero());
    if (k > 0) {
      const std::span<const double> b_prev = motion_->position_derivatives(k - 1);
      for (std::size_t j = 0; j < n; ++j) {
        const double dq = q[j] - previous[j];
        const double r = std::sqrt(dq * dq + ea * ea);
        cost += s.weights.n1 * (r - ea);
        if (want_cost_gradient)
          for (std::size_t i = 0; i < kc; ++i) cost_gradient[j * kc + i] += s.weights.n1 * dq / r * (b[i] - b_prev[i]);
      }
      const Vec3 dp = tip - previous_tip;
      const double r = std::sqrt(dp.squaredNorm() + el * el);
      cost += s.weights.n2 * (r - el);
      if (want_cost_gradient)
        for (std::size_t j = 0; j < n; ++j)
          for (std::size_t i = 0; i < kc; ++i)
            cost_gradient[j * kc + i] +=
                s.weights.n2 * dp.dot(tip_jacobian[j] * b[i] - previous_tip_jacobian[j] * b_prev[i]) / r;
    }
    previous = q;
    previous_tip = tip;
    previous_tip_jacobian = tip_jacobian;

    for (const LinkCapsule& capsule : capsules_) {
      const std::size_t ia = capsule.a, ic = capsule.b;
      const Vec3& a = arm[ia];
      const Vec3& c = arm[ic];
      const double radius = capsule.radius;
      const std::size_t row = index;  // the separation of obstacle o is row + o
      index += s.obstacles.size();
      auto separation = [&](std::size_t o) {
        const Obstacle& obstacle = s.obstacles[o];
        const std::size_t at = row + o;
        if (far_beyond(obstacle, obstacle_bounds_[o], a, c, radius, request.skip_separations_above)) return;
        if (!want_term_gradient) {
          sink.separation(at, closest_on_segment(obstacle, a, c, 1e-10).distance - radius, nullptr);
          return;
        }
        const SegmentDistanceGradient closest = segment_distance_gradient(obstacle, a, c);
        const double d = closest.distance - radius;
        for (std::size_t j = 0; j < n; ++j) {
          double v = 0.0;
          if (moves(j, ia)) v += closest.d_a.dot(axis_dirs[j].cross(a - axis_points[j]));
          if (moves(j, ic)) v += closest.d_b.dot(axis_dirs[j].cross(c - axis_points[j]));
          for (std::size_t c_i = 0; c_i < kc; ++c_i) dclear[j * kc + c_i] = v * b[c_i];
        }
        sink.separation(at, d, dclear.data());
      };
      if (obstacle_tree_.active()) {
        // The tree skips only obstacles far_beyond() would skip (the gap from the cube around the
        // link's midpoint is at most the distance far_beyond() measures, less half the link); the
        // rest go to the sink in index order, as the plain loop sends them.
        near.clear();
        obstacle_tree_.near(midpoint_cube(a, c), radius, request.skip_separations_above,
                            [&](std::size_t o) { near.push_back(o); });
        std::sort(near.begin(), near.end());
        for (const std::size_t o : near) separation(o);
      } else {
        for (std::size_t o = 0; o < s.obstacles.size(); ++o) separation(o);
      }
    }
    // Self-collision: the gap between two capsules, |p - q| - r_u - r_v at their closest points
    // p = a_u + s (b_u - a_u), q = a_v + t (b_v - a_v); by the envelope theorem its gradient in the
    // four ends is (1 - s) n, s n, -(1 - t) n, -t n with n = (p - q) / |p - q|.
    for (const CapsulePair& pair : s.self_pairs) {
      const std::size_t at = index++;
      const LinkCapsule &u = capsules_[pair[0]], &v = capsules_[pair[1]];
      const SegmentPairDistance closest = segment_pair_distance(arm[u.a], arm[u.b], arm[v.a], arm[v.b]);
      const double d = closest.distance - u.radius - v.radius;
      if (d > request.skip_separations_above) continue;
      if (!want_term_gradient) {
        sink.separation(at, d, nullptr);
        continue;
      }
      const Vec3 p = arm[u.a] + closest.s * (arm[u.b] - arm[u.a]);
      const Vec3 q_point = arm[v.a] + closest.t * (arm[v.b] - arm[v.a]);
      const Vec3 normal = closest.distance > 0.0 ? Vec3((p - q_point) / closest.distance) : Vec3(Vec3::Zero());
      const std::array<std::pair<std::size_t, Vec3>, 4> ends{{{u.a, (1.0 - closest.s) * normal},
                                                              {u.b, closest.s * normal},
                                                              {v.a, -(1.0 - closest.t) * normal},
                                                              {v.b, -closest.t * normal}}};
      for (std::size_t j = 0; j < n; ++j) {
        double w = 0.0;
        for (const auto& [point, weight] : ends)
          if (moves(j, point)) w += weight.dot(axis_dirs[j].cross(arm[point] - axis_points[j]));
        for (std::size_t c_i = 0; c_i < kc; ++c_i) dclear[j * kc + c_i] = w * b[c_i];
      }
      sink.separation(at, d, dclear.data());
    }
  }

  // The duration's part of the cost (free duration: d/dT = n3).
  if (s.weights.n3 != 0.0) {
    cost += s.weights.n3 * motion_->duration(g);
    if (want_cost_gradient && motion_->free_duration()) cost_gradient[dim - 1] += s.weights.n3;
  }

  // The limits: the exact maxima, differentiated by the envelope theorem at the maximizing time
  // (the sign of the extremal value times the basis's derivative there; in T, -order max / T).
  const LimitMaxima maxima = limit_maxima(g);
  const std::size_t base = separation_count();
  const std::size_t kinds = limit_kinds();
  const bool with_t = motion_->free_duration();
  const std::size_t per_term = kc + (with_t ? 1 : 0);
  std::vector<std::size_t> variable(per_term);
  std::vector<double> derivative(4 * per_term, 0.0);
  std::size_t position_index = base + kinds * n;  // the position terms follow every derivative limit
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < kc; ++i) variable[i] = j * kc + i;
    if (with_t) variable[kc] = dim - 1;
    const std::array<const PolynomialExtremum*, 3> extrema{&maxima.joint[j].velocity, &maxima.joint[j].acceleration,
                                                           &maxima.joint[j].jerk};
    const std::array<double, 3> limit{s.velocity_limit[j], s.acceleration_limit[j], kinds == 3 ? s.jerk_limit[j] : 1.0};
    std::array<LimitTerm, 4> block;
    for (std::size_t order = 0; order < kinds; ++order) {
      const std::span<double> d(derivative.data() + order * per_term, per_term);
      if (want_term_gradient)
        motion_->maximum_gradient(g, j, static_cast<int>(order + 1), *extrema[order], d.first(kc),
                                  with_t ? &d[kc] : nullptr);
      const std::span<const std::size_t> variables =
          want_term_gradient ? std::span<const std::size_t>(variable) : std::span<const std::size_t>();
      block[order] = LimitTerm{base + order * n + j, extrema[order]->value, limit[order], variables,
                               std::span<const double>(d.data(), variables.size())};
    }
    std::size_t terms = kinds;
    if (const auto& l = position_limits_[j]; l && checks_positions()) {
      // max |q_j - centre_j| <= half_j; its gradient by the envelope theorem (0 in T).
      const std::span<double> d(derivative.data() + 3 * per_term, per_term);
      const PolynomialExtremum& deviation = maxima.joint[j].position;
      if (want_term_gradient)
        motion_->position_deviation_gradient(g, j, l->centre, deviation, d.first(kc), with_t ? &d[kc] : nullptr);
      const std::span<const std::size_t> variables =
          want_term_gradient ? std::span<const std::size_t>(variable) : std::span<const std::size_t>();
      block[terms++] = LimitTerm{position_index++, position_value(g, j, deviation), l->half, variables,
                                 std::span<const double>(d.data(), variables.size())};
    }
    sink.limits(std::span<const LimitTerm>(block.data(), terms));
  }
  return cost;
}

}  // namespace sextic
