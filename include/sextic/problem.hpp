#pragma once
// The trajectory problem: the decision vector G (one per joint), its bounds, and its evaluation.
// Every back end sees this one problem; see docs/problem.md for the model.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "sextic/collision.hpp"
#include "sextic/scenario.hpp"
#include "sextic/trajectory.hpp"

namespace sextic {

struct CollisionEvent {
  double time = 0.0;  // s, the first sample at which the arm is in collision
  std::size_t sample = 0;
  int link = -1;      // 0-based segment of the arm polyline
  int obstacle = -1;
};

// Continuous-time certification over [0, T]: from each checked time the arm advances by
// max(lower bound on its distance, tolerance) / (bound on the speed of any arm point), so no contact
// deeper than `tolerance` mm can fall between two checked times.
struct Certification {
  bool collision_free = true;
  std::optional<double> first_contact_time;  // s, the first checked time in contact
  double min_clearance = 0.0;  // the checker's clearance, smallest over the checked times (if measured)
  double min_clearance_time = 0.0;
  std::size_t steps = 0;       // checked times
  double speed_bound = 0.0;    // mm/s
  double tolerance = 0.0;      // mm
  std::string note;            // why a motion was not certified without a contact being found
};

// Every metric of one G vector. Limits are checked on the continuous polynomials; collision and
// the path metrics at the scenario's time samples.
struct Evaluation {
  std::vector<double> params;
  double fitness = 0.0;  // the paper's eq. (13): -fp fj fs / (n1 f_theta + n2 f_c); minimized
  double cost = 0.0;     // n1 f_theta + n2 f_c
  double f_theta = 0.0;  // rad, summed |joint increments| over the samples
  double f_c = 0.0;      // mm, end-effector path length over the samples
  bool collision = false;
  bool within_velocity_limit = true;
  bool within_acceleration_limit = true;
  bool feasible = false;  // no collision and both limits respected
  double max_velocity = 0.0;      // rad/s, largest |qd| over joints and [0, T]
  double max_acceleration = 0.0;  // rad/s^2
  std::vector<double> max_velocity_per_joint;
  std::vector<double> max_acceleration_per_joint;
  double min_clearance = 0.0;  // mm, in the checker's measure, over the samples
  double min_clearance_time = 0.0;
  int min_clearance_link = -1;
  int min_clearance_obstacle = -1;
  // mm: exact signed distance between the links (segments inflated by the link radius) and the
  // obstacles' true shapes over the samples, whatever the checker; +inf without obstacles.
  double min_distance = 0.0;
  std::optional<CollisionEvent> first_collision;
  // Over continuous time (see Certification): free of contact deeper than the tolerance?
  bool certified_collision_free = false;
  Certification certification;
  // Set when a metric could not be computed (not finite: e.g. an absurd duration); such a point is
  // infeasible with fitness 0, and the reason is reported rather than a NaN.
  std::string error;
};

// The smoothed penalty form's settings; see docs/problem.md.
struct PenaltySettings {
  double weight = 1.0;           // multiplies every penalty term
  double smooth_angle = 1e-4;    // rad: |x| -> sqrt(x^2 + e^2) - e in f_theta
  double smooth_length = 1e-2;   // mm: the same for the end-effector steps in f_c
  double margin = 1.0;           // mm: clearance below this is penalized
};

// What a solver needs of a problem: a box of bounds and a fitness to minimize, and, where the
// problem has them, a constrained form and a smoothed penalty form with gradient. TrajectoryProblem
// has all three; tests use simple functions with known minima.
class BoundedProblem {
 public:
  virtual ~BoundedProblem() = default;
  virtual std::size_t dimension() const noexcept = 0;
  virtual std::span<const double> lower() const noexcept = 0;
  virtual std::span<const double> upper() const noexcept = 0;
  // Thread-safe: called concurrently when a population is evaluated in parallel.
  virtual double fitness(std::span<const double> x) const = 0;

  // Constrained form: returns the objective and fills `constraints` (feasible when all <= 0);
  // `fitness` receives the fitness of the same point. Problems without it have 0 constraints and
  // throw std::logic_error.
  virtual std::size_t constraint_count() const noexcept { return 0; }
  virtual double constrained(std::span<const double> x, std::span<double> constraints, double& fitness) const;

  // Smoothed penalty form; fills `gradient` (d/dx) unless it is empty.
  virtual bool has_penalty_form() const noexcept { return false; }
  virtual double penalty(std::span<const double> x, const PenaltySettings& settings, std::span<double> gradient) const;

  // Many smooth constraints (values >= 0 feasible) with a dense Jacobian, and a smooth cost with
  // its gradient; see TrajectoryProblem. 0 constraints: not available.
  virtual std::size_t sample_constraint_count() const noexcept { return 0; }
  virtual double sample_constraints(std::span<const double> x, const PenaltySettings& settings, std::span<double> values,
                                    std::span<double> jacobian, std::span<double> cost_gradient) const;
};

class TrajectoryProblem final : public BoundedProblem {
 public:
  // Uses the checker named in the scenario unless one is given.
  explicit TrajectoryProblem(Scenario scenario, std::unique_ptr<CollisionChecker> checker = nullptr);

  const Scenario& scenario() const noexcept { return scenario_; }
  const CollisionChecker& checker() const noexcept { return *checker_; }
  std::size_t dimension() const noexcept override { return scenario_.robot.dof(); }
  std::span<const double> lower() const noexcept override { return scenario_.lower; }
  std::span<const double> upper() const noexcept override { return scenario_.upper; }
  std::span<const double> sample_times() const noexcept { return times_; }

  // The paper's fitness, with its early exits: limits first, then collision sample by sample,
  // stopping at the first hit. Thread-safe and allocation-free.
  double fitness(std::span<const double> g) const override;

  // All metrics, no early exit. Thread-safe.
  Evaluation evaluate(std::span<const double> g) const;

  // Constrained form: objective n1 f_theta + n2 f_c (exact), constraints
  //   [0]            margin-free clearance: -(smallest checker clearance over the samples, mm), or
  //                  over continuous time with collision_time: continuous;
  //   [1 .. n]       max |qd_j| / limit_j - 1;   [n+1 .. 2n]  max |qdd_j| / limit_j - 1.
  std::size_t constraint_count() const noexcept override { return 1 + 2 * dimension(); }
  double constrained(std::span<const double> g, std::span<double> constraints, double& fitness) const override;

  // Smoothed penalty form with exact gradient:
  //   n1 sum sqrt(dq^2 + ea^2) - ea  +  n2 sum sqrt(|dp|^2 + el^2) - el
  //   + weight * [ sum_j (100 relu(max|qd_j|/lim - 1))^2 + the same for qdd
  //                + sum_{samples, links, obstacles} relu(margin - d)^2 ]
  // with d the exact signed distance (mm) from the link segment, less the link radius, to the true
  // obstacle shape. Gradients: dq_j/dG_j = t^3 (t - T)^3, the arm's Jacobians, and the envelope
  // theorem for the maxima and the closest points.
  bool has_penalty_form() const noexcept override { return true; }
  double penalty(std::span<const double> g, const PenaltySettings& settings, std::span<double> gradient) const override;

  // Per-sample constraints for solvers that take many (Ipopt's `formulation: constraints`):
  // values[c] >= 0 is feasible, the first samples x links x obstacles are d - margin (mm), then
  // 1 - max|qd_j|/lim and 1 - max|qdd_j|/lim. jacobian is row-major (count x n), optional. Returns
  // the smoothed cost n1 f_theta + n2 f_c, with its gradient in cost_gradient (optional).
  std::size_t sample_constraint_count() const noexcept override;
  double sample_constraints(std::span<const double> g, const PenaltySettings& settings, std::span<double> values,
                            std::span<double> jacobian, std::span<double> cost_gradient) const override;

  SexticTrajectory trajectory(std::span<const double> g) const;

  // Every G starts at the start pose and ends at the goal pose: if either is in collision no
  // trajectory can be free. Returns which, with a message, or nothing.
  struct Blocked {
    std::string field;  // "motion.start" or "motion.goal"
    std::string message;
  };
  std::optional<Blocked> endpoint_collision() const;

  // Certifies the motion over [0, T]; with measure_clearance it also tracks the smallest clearance
  // at the checked times (and does not stop at the first contact). Thread-safe.
  Certification certify(std::span<const double> g, bool measure_clearance = false) const;

  // Number of fitness() and evaluate() calls so far.
  std::int64_t evaluation_count() const noexcept { return count_.load(std::memory_order_relaxed); }

 private:
  void check_dimension(std::span<const double> g) const;
  struct Limits {
    bool velocity_ok = true;
    bool acceleration_ok = true;
  };
  // Walks the time samples of g in blocks of kBatchSamples: visit(first sample, block) returns how
  // many of the block's samples to accept; the walk stops (returning false) when that is fewer than
  // all. f_theta and f_c are summed over the accepted samples. Every evaluation path walks this
  // way, so they agree to the last bit.
  struct PathMetrics {
    double f_theta = 0.0;
    double f_c = 0.0;
  };
  template <class Visit>
  bool walk_blocks(std::span<const double> g, PathMetrics& path, Visit&& visit) const;
  // The same sample by sample: visit(sample, arm polyline) returns false to stop.
  template <class Visit>
  bool walk_samples(std::span<const double> g, PathMetrics& path, Visit&& visit) const;

  Scenario scenario_;
  std::unique_ptr<CollisionChecker> checker_;
  std::vector<double> times_;
  std::vector<double> basis_;           // t^3 (t - T)^3 at each sample
  std::vector<double> quintic_samples_; // q of the quintic at each sample, joint-major
  std::vector<double> reach_;           // Robot::joint_reach()
  std::vector<Aabb> obstacle_bounds_;   // per obstacle
  double basis_peak_ = 0.0;             // max |t^3 (t - T)^3| = (T/2)^6
  mutable std::atomic<std::int64_t> count_{0};
};

}  // namespace sextic
