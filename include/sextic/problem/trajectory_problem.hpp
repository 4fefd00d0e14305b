#pragma once
// The trajectory problem: the decision vector G (one per joint), its bounds, and its evaluation
// (docs/problem.md). Its primitives (fitness, cost, constraints, feasibility, smooth terms) are what
// every solver and form adapter sees; evaluate() and certify() report every metric.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sextic/collision/checker.hpp"
#include "sextic/problem/geometry_report.hpp"
#include "sextic/problem/joint_space.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/problem/parameterization.hpp"
#include "sextic/problem/problem.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/problem/smooth_terms.hpp"
#include "sextic/problem/sextic_joint.hpp"

namespace sextic {

class SelfCollisionChecker;

struct CollisionEvent {
  double time = 0.0;  // s, the first sample at which the arm is in collision
  std::size_t sample = 0;
  int link = -1;        // the capsule (0-based; the polyline's segment by default)
  int obstacle = -1;    // -1 for self-collision
  int other_link = -1;  // the second capsule of a self-collision, else -1
};

// Continuous-time certification over [0, T]: from each checked time the arm advances by
// max(lower bound on its distance, tolerance) / (bound on the speed of any arm point), so no contact
// deeper than `tolerance` mm can fall between two checked times.
struct Certification {
  bool collision_free = true;
  std::optional<double> first_contact_time;  // s, the first checked time in contact
  double min_clearance = 0.0;                // the checker's clearance, smallest over the checked times (if measured)
  double min_clearance_time = 0.0;
  std::size_t steps = 0;     // checked times
  double speed_bound = 0.0;  // mm/s
  double tolerance = 0.0;    // mm
  std::string note;          // why a motion was not certified without a contact being found
  // Against what: the checker that certified, and what its surfaces are to the true shapes.
  std::string checker;
  ClearanceMeasure measure = ClearanceMeasure::approximate;
};

// Every metric of one G vector. Limits are checked on the continuous polynomials; collision and
// the path metrics at the scenario's time samples.
struct Evaluation {
  std::vector<double> params;
  double fitness = 0.0;  // the paper's eq. (13): -fp fj fs / (n1 f_theta + n2 f_c + n3 T); minimized
  double cost = 0.0;     // n1 f_theta + n2 f_c + n3 T
  double f_theta = 0.0;  // rad, summed |joint increments| over the samples
  double f_c = 0.0;      // mm, end-effector path length over the samples
  // rad, the joint-space path's length over the samples, sum_k |q(t_k) - q(t_(k-1))| (Euclidean;
  // MotionBenchMaker's and VAMP's path cost; a report, in no fitness).
  double joint_path_length = 0.0;
  bool collision = false;
  bool within_velocity_limit = true;
  bool within_acceleration_limit = true;
  bool within_jerk_limit = true;  // true without jerk limits
  // Every joint within its position limit over [0, T] (true for joints without one). Reported
  // whatever limits.position says; part of `feasible` only when it is `continuous` (the default).
  bool within_position_limit = true;
  bool feasible = false;          // no collision and every limit respected
  double max_velocity = 0.0;      // rad/s, largest |qd| over joints and [0, T]
  double max_acceleration = 0.0;  // rad/s^2
  std::vector<double> max_velocity_per_joint;
  std::vector<double> max_acceleration_per_joint;
  double max_jerk = 0.0;  // rad/s^3 (computed with or without jerk limits)
  std::vector<double> max_jerk_per_joint;
  // rad: each joint's smallest and largest angle over [0, T], exact on the polynomials.
  std::vector<double> min_position_per_joint;
  std::vector<double> max_position_per_joint;
  // 0-based joints whose angle leaves their position limit somewhere in [0, T], in joint order.
  std::vector<std::size_t> position_limit_joints;
  double duration = 0.0;       // s, T of this motion (a decision variable with a free duration)
  double min_clearance = 0.0;  // mm, in the checker's measure, over the samples
  double min_clearance_time = 0.0;
  int min_clearance_link = -1;
  int min_clearance_obstacle = -1;    // -1 when the closest pair is two links (self-collision)
  int min_clearance_other_link = -1;  // that second link, else -1
  // mm: exact signed distance between the links (capsules: segments inflated by their radius) and
  // the obstacles' true shapes, and between the self-collision pairs, over the samples, whatever the
  // checker; +inf without obstacles or pairs.
  double min_distance = 0.0;
  // TrajectoryProblem::violation(): 0 when feasible.
  double violation = 0.0;
  std::optional<CollisionEvent> first_collision;
  // Over continuous time (see Certification): free of contact deeper than the tolerance?
  bool certified_collision_free = false;
  Certification certification;
  // Set when a metric could not be computed (not finite: e.g. an absurd duration); such a point is
  // infeasible with fitness 0, and the reason is reported rather than a NaN.
  std::string error;
};

// The exact maxima of |qd|, |qdd| (and |qddd| with jerk limits) over [0, T], per joint, and of
// |q - centre| for the joints whose position limit is checked over the motion.
struct LimitMaxima {
  std::array<JointMaxima, kMaxJoints> joint{};
  std::size_t joints = 0;  // joints computed (fewer when stopped at a violation)
  bool within = true;      // every computed joint within its velocity, acceleration (jerk, position) limit
};

// A joint's position limit as the problem checks it: |q - centre| <= half over [0, T].
struct PositionLimit {
  double lower = 0.0, upper = 0.0;  // rad
  double centre = 0.0, half = 0.0;  // (lower + upper) / 2, (upper - lower) / 2
};

class TrajectoryProblem final : public Problem, public SmoothTerms, public JointSpace {
 public:
  // The deepest point of a contact is found within this fraction of its depth (at least the
  // tolerance): violation() steps through the first contact by it; certify() with clearances
  // steps through contacts by kContactCoarseStep and then refines where the deepest may lie.
  static constexpr double kContactDepthStep = 0.1;
  static constexpr double kContactCoarseStep = 1.0;
  // Uses the checker named in the scenario unless one is given.
  explicit TrajectoryProblem(Scenario scenario, std::unique_ptr<CollisionChecker> checker = nullptr);

  const Scenario& scenario() const noexcept { return scenario_; }
  const CollisionChecker& checker() const noexcept { return *checker_; }
  const Parameterization& parameterization() const noexcept { return *motion_; }
  std::size_t dimension() const noexcept override { return motion_->dimension(); }
  std::size_t joints() const noexcept { return motion_->joints(); }
  std::span<const double> lower() const noexcept override { return scenario_.lower; }
  std::span<const double> upper() const noexcept override { return scenario_.upper; }
  // The sample times for the scenario's duration (for a free duration: its lower end).
  std::span<const double> sample_times() const noexcept { return times_; }
  // The sample times of x's motion (they follow T with a free duration; else sample_times()).
  std::vector<double> sample_times(std::span<const double> x) const {
    std::vector<double> t(times_.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = motion_->sample_time(k, x);
    return t;
  }

  // ---- Problem primitives ----

  // The paper's fitness, eq. (13): -fp fj fs / (n1 f_theta + n2 f_c), with its early exits: limits
  // first, then collision sample by sample, stopping at the first hit. Thread-safe, allocation-free.
  double fitness(std::span<const double> g) const override;
  // n1 f_theta + n2 f_c over the samples, exactly.
  double cost(std::span<const double> g) const override;
  // c[0]:          -(smallest checker clearance over the samples, mm), or over continuous time with
  //                collision_time: continuous (no obstacles: -1);
  // c[1 .. n]:     max |qd_j| / limit_j - 1;   c[n+1 .. 2n]:  max |qdd_j| / limit_j - 1;
  // c[2n+1 .. 3n]: max |qddd_j| / limit_j - 1 with jerk limits (n joints);
  // then, only when the robot's position limits are checked over the motion, n more:
  //                max |q_j - centre_j| / half_j - 1 (centre and half-range of joint j's limit; a
  //                constant -1 for a joint without a limit).
  // No Jacobian (the smallest clearance is not smooth: the smooth terms are).
  std::size_t constraint_count() const noexcept override {
    return 1 + limit_kinds() * joints() + (checks_positions() ? joints() : 0);
  }
  double constraints(std::span<const double> g, std::span<double> c, std::span<double> jacobian,
                     double* fitness) const override;
  // Within the limits and collision-free (over continuous time with collision_time: continuous).
  bool feasible(std::span<const double> g) const override;
  // How far g is from feasible (docs/problem.md, "Graded infeasibility"): 100 times the summed
  // relative excess over every velocity, acceleration, jerk and checked position limit, plus the
  // penetration (mm, in the checker's measure) summed over the samples in collision; when no sample
  // is, but the motion is not certified, the deepest penetration (within 10 %) of the first contact
  // certification finds. 0 for a feasible point, >= 0 for any. With fitness.infeasible: graded, an
  // infeasible point's fitness is 1 + violation(g).
  double violation(std::span<const double> g) const;

  // Its two objectives, f_theta (rad) and f_c (mm), over the samples: cost = n1 f_theta + n2 f_c (+ n3 T).
  std::size_t objective_count() const noexcept override { return 2; }
  std::vector<std::string> objective_names() const override { return {"f_theta (rad)", "f_c (mm)"}; }
  void objectives(std::span<const double> g, std::span<double> out) const override;
  const SmoothTerms* smooth_side() const noexcept override { return this; }
  const JointSpace* joint_space() const noexcept override { return this; }

  // Its joint space (sextic/problem/joint_space.hpp; src/problem/joint_space.cpp), for planners.
  std::size_t joint_count() const noexcept override { return joints(); }
  std::span<const double> position_lower() const noexcept override { return range_lower_; }
  std::span<const double> position_upper() const noexcept override { return range_upper_; }
  std::span<const double> start_pose() const noexcept override { return scenario_.start; }
  std::span<const double> goal_pose() const noexcept override { return scenario_.goal; }
  std::size_t poses_per_evaluation() const noexcept override { return scenario_.samples; }
  bool pose_free(std::span<const double> q) const override;
  EdgeCheck edge_free(std::span<const double> a, std::span<const double> b) const override;
  PathFit fit_path(const JointPath& path, std::span<const std::pair<double, double>> emphasis = {}) const override;
  double first_contact(std::span<const double> x) const override;
  // certify(g).collision_free.
  std::optional<bool> certified(std::span<const double> g) const override { return certify(g).collision_free; }

  // The exact maxima per joint, stopping at the first joint over a limit when asked to.
  LimitMaxima limit_maxima(std::span<const double> g, bool stop_at_violation = false) const;

  // ---- Smooth terms ----
  //   cost:        n1 sum sqrt(dq^2 + e_angle^2) - e_angle  +  n2 sum sqrt(|dp|^2 + e_length^2) - e_length
  //   separations: per (sample, link, obstacle), the exact signed distance (mm) from the link
  //                segment, less its radius, to the true obstacle shape; then per (sample,
  //                self-collision pair), the distance between the two segments less both radii;
  //   limits:      per joint, a block {max |qd_j| <= limit, max |qdd_j| <= limit (, max |qddd_j| <= limit)
  //                (, max |q_j - centre_j| <= half_j: only for a joint whose position limit is checked,
  //                its index after all the derivative limits', in joint order)}.
  // Gradients: dq_j/dx from the parameterization (t^3 (t - T)^3 for the sextic), the arm's
  // Jacobians, and the envelope theorem for the maxima and the closest points; in T (free duration)
  // only the cost's n3 and the maxima depend on it.
  std::size_t separation_count() const noexcept override;
  std::size_t limit_count() const noexcept override { return limit_kinds() * joints() + position_terms_; }
  std::vector<std::string> smoothing_names() const override { return {"joint increments (rad)", "tip steps (mm)"}; }
  std::vector<double> default_smoothing() const override { return {1e-4, 1e-2}; }
  double smooth_terms(std::span<const double> g, const SmoothTermsRequest& request,
                      SmoothTermsSink& sink) const override;

  // ---- Reports ----

  // All metrics, no early exit. Thread-safe.
  Evaluation evaluate(std::span<const double> g) const;

  Trajectory trajectory(std::span<const double> g) const { return motion_->trajectory(g); }

  // Every G starts at the start pose and ends at the goal pose: if either is in collision no
  // trajectory can be free. Returns which, with a message, or nothing.
  struct Blocked {
    std::string field;  // "motion.start" or "motion.goal"
    std::string message;
  };
  std::optional<Blocked> endpoint_collision() const;

  // Certifies the motion over [0, T]; with measure_clearance it also tracks the smallest clearance
  // at the checked times (and does not stop at the first contact). The verdict (collision_free) is
  // the same either way: the one fitness() uses. Thread-safe.
  Certification certify(std::span<const double> g, bool measure_clearance = false) const;

  // The exact distances of one pose (Robot::arm_points()) at sample k, time t, folded into
  // `closest`: every capsule against every obstacle's true shape (those whose box is no nearer
  // than the best so far are skipped) and every self-collision pair (sextic/problem/geometry_report.hpp).
  void exact_pose(std::span<const Vec3> arm, std::size_t k, double t, ExactClosest& closest) const;

  // The arm's capsules (the polyline's segments with link_radius unless the scenario gives
  // capsules), over the points of Robot::arm_points(), and how reports name one.
  const std::vector<LinkCapsule>& capsules() const noexcept { return capsules_; }
  std::string link_name(int capsule) const;

  // Joint j's position limit, when the robot has one (whether or not it is checked over the motion).
  const std::optional<PositionLimit>& position_limit(std::size_t j) const { return position_limits_[j]; }
  // The robot has position limits and limits.position is `continuous`: the fitness, constraints,
  // smooth terms and feasibility enforce them over [0, T].
  bool checks_positions() const noexcept { return position_terms_ > 0; }
  // Is a maximum |q_j - centre| within joint j's limit? At the motion's ends (m.at 0 or T) the
  // start or goal angle is compared with the limit itself, so that an end exactly at its limit is
  // within whatever the rounding of centre and half.
  bool position_within(std::span<const double> x, std::size_t j, const PolynomialExtremum& m) const;
  // The deviation the constraint and the smooth term report for m: at an end (the start or goal,
  // which no decision variable moves) within the limit it is kept at most the half-range, so that
  // rounding in the centre and half-range cannot make the constraint positive where
  // position_within() finds the end within.
  double position_value(std::span<const double> x, std::size_t j, const PolynomialExtremum& m) const;

  // Number of evaluations of any kind so far.
  std::int64_t evaluation_count() const noexcept { return count_.load(std::memory_order_relaxed); }

 private:
  // One pass of certification: the bulk one (intervals cleared in blocks, stops at the first
  // contact) or, measuring, the step-by-step one that follows every contact to its deepest point.
  // `blocks`, when given, are the samples' kinematics walk_blocks() kept (the bulk pass computes them
  // otherwise: the same bits).
  Certification certify_pass(std::span<const double> g, bool measure_clearance,
                             std::span<const ArmBatch> blocks = {}) const;
  // certify(g, true), and in `bulk` the bulk pass its verdict came from, when it ran (evaluate()
  // hands it to violation(), which would run it again); `blocks` as certify_pass() takes them.
  Certification certify_measured(std::span<const double> g, std::optional<Certification>* bulk,
                                 std::span<const ArmBatch> blocks) const;
  // Whether any time sample is in contact, and the sum over the samples of their depths (the
  // clearance below 0): violation()'s first term.
  struct SampleContacts {
    bool any = false;
    double depth = 0.0;
  };
  // violation(g), with the bulk certification of g and the samples' contacts when the caller has
  // them (evaluate() measures both).
  double violation(std::span<const double> g, const Certification* bulk, const SampleContacts* samples) const;
  // The checker's clearance of the arm at time t of the motion.
  double clearance_at(const Trajectory& motion, double t) const;
  // limit_maxima(g, true).within, for the fitness, which needs only the verdict: for the sextic a
  // joint's maxima are computed only where a closed-form bound cannot show them within the limits.
  bool within_limits(std::span<const double> g) const;
  // Walks the time samples of g in blocks of kBatchSamples: visit(first sample, block) returns how
  // many of the block's samples to accept; the walk stops (returning false) when that is fewer than
  // all. f_theta and f_c are summed over the accepted samples. Every evaluation path walks this
  // way, so they agree to the last bit (src/problem/sample_walk.hpp).
  struct PathMetrics {
    double f_theta = 0.0;
    double f_c = 0.0;
  };
  // With `keep`, block b's kinematics is computed into keep[b] (which must hold every block) and left
  // there, for the bulk certification at the same samples (whole only when the walk went through:
  // past a stop the blocks are another call's).
  template <class Visit>
  bool walk_blocks(std::span<const double> g, PathMetrics& path, Visit&& visit, std::span<ArmBatch> keep = {}) const;
  // The same sample by sample: visit(sample, arm polyline) returns false to stop.
  template <class Visit>
  bool walk_samples(std::span<const double> g, PathMetrics& path, Visit&& visit, std::span<ArmBatch> keep = {}) const;
  // The smallest checker clearance over the samples, exactly; fills the path metrics.
  double min_sample_clearance(std::span<const double> g, PathMetrics& path) const;
  void count() const noexcept { count_.fetch_add(1, std::memory_order_relaxed); }
  // The fitness of a point found infeasible: 0, or 1 + violation(g) with fitness.infeasible: graded.
  double infeasible_score(std::span<const double> g) const;
  // Velocity and acceleration, plus jerk when limited.
  std::size_t limit_kinds() const noexcept { return scenario_.jerk_limit.empty() ? 2 : 3; }
  // n1 f_theta + n2 f_c (+ n3 T when n3 is set).
  double total_cost(const PathMetrics& path, std::span<const double> x) const noexcept;
  void sample_block(std::span<const double> x, std::size_t first, std::size_t count, JointBatch& q) const {
    if (sextic_)
      sextic_->sample_block(x, first, count, q);  // the fast path, not virtual
    else
      motion_->sample_block(x, first, count, q);
  }

  Scenario scenario_;
  std::unique_ptr<CollisionChecker> checker_;
  const SelfCollisionChecker* own_self_checker_ = nullptr;  // checker_, when made here with self-collision
  std::vector<double> times_;
  std::unique_ptr<Parameterization> motion_;
  const SexticParameterization* sextic_ = nullptr;             // motion_ when it is the paper's family
  std::vector<double> reach_;                                  // Robot::joint_reach()
  // [c * joints() + j]: the largest Robot::point_reach() of capsule c's two ends for joint j.
  std::vector<double> link_reach_;
  // [p * joints() + j]: for self-collision pair p, both capsules' link_reach_ for the joints that do
  // not move all four ends, 0 for those that do (they turn both links as one body).
  std::vector<double> pair_reach_;
  // [j * (links + pairs) + e]: link_reach_ then pair_reach_, joint by joint, for entry_speeds().
  std::vector<double> reach_by_joint_;
  // Per capsule, then per self-collision pair: whether no joint moves it (both ends, or both
  // capsules, before every joint), so that its pose is the same to the bit at every time.
  std::vector<char> entry_fixed_;
  // Per self-collision pair: both capsules are spheres; the first's and the second's radius.
  std::vector<char> pair_of_spheres_;
  std::vector<double> pair_radius_u_, pair_radius_v_;
  // speed[e] = sum_j rate[j] (link_reach_, then pair_reach_)[e][j], summed in joint order, for every
  // capsule then every self-collision pair (speed has room for all); returns the largest. In vector
  // loops across the entries, with the bits of the sums entry by entry.
  double entry_speeds(std::span<const double> rate, std::span<double> speed) const;
  std::vector<LinkCapsule> capsules_;                          // capsules()
  std::vector<std::optional<PositionLimit>> position_limits_;  // per joint, from the robot
  std::vector<double> range_lower_, range_upper_;             // position_lower(), position_upper()
  std::size_t position_terms_ = 0;                             // joints whose position limit is checked over the motion
  std::vector<Aabb> obstacle_bounds_;                          // per obstacle
  ObstacleTree obstacle_tree_;                                 // over obstacle_bounds_
  ObstacleTree contact_tree_;  // over checker_->contact_bounds(), for the bulk certification's box gaps
  // The sphere capsules (both ends one arm point) among the obstacles, for exact_pose()'s vector
  // loops (trajectory_problem.cpp); null where the loops take none (no sphere, no obstacle, or more
  // than they take: sphere_kernels::SphereSet).
  struct SphereDistances;
  std::shared_ptr<const SphereDistances> sphere_distances_;
  mutable std::atomic<std::int64_t> count_{0};
};

}  // namespace sextic
