#pragma once
// The trajectory family: what a decision vector means (docs/problem.md, "Trajectory families").
// Sampling, limits, collision and the smooth forms reach the motion only through this interface, so
// a family is added without touching collision or solvers:
//   sextic      the paper's: joint j follows the quintic plus G_j t^3 (t - T)^3, one G per joint
//               (sextic/problem/sextic_joint.hpp); the fast path, unchanged;
//   polynomial  the quintic plus (v^2 - 1)^3 sum_i c_i P_i(v), v = 2t/T - 1, P_i Legendre;
//   bspline     a clamped quintic B-spline whose interior control points are free.
// Decision vector: the joints' coefficients, joint-major (joint j owns j*k .. j*k + k - 1), then T
// when the duration is free. Positions at the samples never depend on T (the samples sit at fixed
// fractions of T), only the time derivatives do.

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/problem/trajectory.hpp"
#include "sextic/problem/polynomial.hpp"
#include "sextic/problem/sextic_joint.hpp"
#include "sextic/problem/trajectory_family.hpp"

namespace sextic {

// The exact maxima of |qd|, |qdd| and |qddd| of one joint over [0, T] (jerk only when asked), and
// of |q - c| with c the centre of the joint's position limit (only for a joint with one).
struct JointMaxima {
  PolynomialExtremum velocity, acceleration, jerk;
  PolynomialExtremum position;
};

class Parameterization {
 public:
  virtual ~Parameterization() = default;

  std::size_t joints() const noexcept { return start_.size(); }
  // Free coefficients per joint, k; dimension() = joints * k (+ 1 with a free duration).
  virtual std::size_t coefficients_per_joint() const noexcept = 0;
  virtual bool free_duration() const noexcept { return false; }
  std::size_t dimension() const noexcept { return joints() * coefficients_per_joint() + (free_duration() ? 1 : 0); }
  std::size_t samples() const noexcept { return fractions_.size(); }
  // The decision vector's layout in words, for error messages ("one G per joint", ...).
  virtual std::string layout() const;
  // The duration x stands for (T is its last entry when free).
  virtual double duration(std::span<const double> x) const noexcept = 0;
  // Time of sample k for x.
  virtual double sample_time(std::size_t k, std::span<const double> x) const noexcept = 0;

  // Throws std::invalid_argument naming the variable when one is not finite, out of range (T), or
  // so large that it adds more than kMaxJointAngle to its joint angle.
  virtual void check(std::span<const double> x) const = 0;

  // Joint angles at samples [first, first + count) into q (count <= kBatchSamples); the lanes past
  // count repeat the last sample, so that every lane holds a finite pose.
  virtual void sample_block(std::span<const double> x, std::size_t first, std::size_t count, JointBatch& q) const = 0;

  // dq_j / d(coefficient i of joint j) at sample k, for i < k: the same for every joint (and 0 for T).
  virtual std::span<const double> position_derivatives(std::size_t k) const noexcept = 0;

  // Exact maxima over [0, T] of joint j's |qd|, |qdd| and |qddd|.
  virtual PolynomialExtremum max_velocity(std::span<const double> x, std::size_t j) const = 0;
  virtual PolynomialExtremum max_acceleration(std::span<const double> x, std::size_t j) const = 0;
  virtual PolynomialExtremum max_jerk(std::span<const double> x, std::size_t j) const = 0;
  // All three at once (a family may share the work); the jerk only when asked (else left 0).
  virtual JointMaxima joint_maxima(std::span<const double> x, std::size_t j, bool jerk = true) const {
    return {max_velocity(x, j), max_acceleration(x, j), jerk ? max_jerk(x, j) : PolynomialExtremum{}, {}};
  }
  // max over [0, T] of |q_j(t) - centre| and where (the ends' values are the start and goal angles).
  virtual PolynomialExtremum max_position_deviation(std::span<const double> x, std::size_t j, double centre) const = 0;
  // Its derivative by the envelope theorem, as maximum_gradient's (order 0): sign(q_j(t*) - centre)
  // dq_j(t*)/dx; 0 in T (positions at a fixed fraction of T do not depend on T).
  virtual void position_deviation_gradient(std::span<const double> x, std::size_t j, double centre,
                                           const PolynomialExtremum& m, std::span<double> d,
                                           double* d_duration) const = 0;
  // Derivative of a maximum of `order` (1 velocity, 2 acceleration, 3 jerk) attained at m by the
  // envelope theorem: d/dx of |q^(order)(t*)|. Writes k values (joint j's coefficients) into d and,
  // with a free duration, the derivative in T into *d_duration.
  virtual void maximum_gradient(std::span<const double> x, std::size_t j, int order, const PolynomialExtremum& m,
                                std::span<double> d, double* d_duration) const = 0;

  // The motion x stands for, at any time (reports, certification, replay).
  virtual Trajectory trajectory(std::span<const double> x) const = 0;

  std::span<const double> start() const noexcept { return start_; }
  std::span<const double> goal() const noexcept { return goal_; }

 protected:
  Parameterization(std::span<const double> start, std::span<const double> goal, std::size_t samples);
  std::vector<double> start_, goal_;
  std::vector<double> fractions_;  // sample k at t = fractions_[k] T, both ends included
};

class SexticParameterization final : public Parameterization {
 public:
  // `times`: the sample times on [0, duration], both ends included.
  SexticParameterization(std::span<const double> start, std::span<const double> goal, double duration,
                         std::vector<double> times);

  std::size_t coefficients_per_joint() const noexcept override { return 1; }  // one G per joint
  std::string layout() const override { return "one G per joint"; }
  double duration() const noexcept { return duration_; }
  double duration(std::span<const double>) const noexcept override { return duration_; }
  double sample_time(std::size_t k, std::span<const double>) const noexcept override { return times_[k]; }
  std::span<const double> times() const noexcept { return times_; }

  // Throws std::invalid_argument naming the joint when a G is not finite, or so large that it adds
  // more than kMaxJointAngle to its angle.
  void check(std::span<const double> g) const override;
  void sample_block(std::span<const double> g, std::size_t first, std::size_t count, JointBatch& q) const override;

  // dq_j/dG_j at sample k: the same for every joint.
  double position_derivative(std::size_t k) const noexcept { return basis_[k]; }
  std::span<const double> position_derivatives(std::size_t k) const noexcept override { return {&basis_[k], 1}; }
  // d qd_j/dG_j, d qdd_j/dG_j and d qddd_j/dG_j at time t.
  double velocity_derivative(double t) const noexcept;
  double acceleration_derivative(double t) const noexcept;
  double jerk_derivative(double t) const noexcept;

  PolynomialExtremum max_velocity(std::span<const double> g, std::size_t j) const override {
    return SexticJoint::max_abs_velocity(start_[j], goal_[j], duration_, g[j]);
  }
  PolynomialExtremum max_acceleration(std::span<const double> g, std::size_t j) const override {
    return joint(j, g).max_abs_acceleration();
  }
  PolynomialExtremum max_jerk(std::span<const double> g, std::size_t j) const override;
  // In closed form (SexticJoint::max_abs_deviation).
  PolynomialExtremum max_position_deviation(std::span<const double> g, std::size_t j, double centre) const override {
    return joint(j, g).max_abs_deviation(centre);
  }
  void position_deviation_gradient(std::span<const double> g, std::size_t j, double centre, const PolynomialExtremum& m,
                                   std::span<double> d, double* d_duration) const override;
  void maximum_gradient(std::span<const double> g, std::size_t j, int order, const PolynomialExtremum& m,
                        std::span<double> d, double* d_duration) const override;

  // Joint j's motion: exact velocity and acceleration maxima, values at any time.
  SexticJoint joint(std::size_t j, std::span<const double> g) const { return {start_[j], goal_[j], duration_, g[j]}; }
  Trajectory trajectory(std::span<const double> g) const override;

 private:
  double duration_;
  std::vector<double> times_;
  std::vector<double> basis_;    // t^3 (t - T)^3 at each sample
  std::vector<double> quintic_;  // the quintic's angle at each sample, joint-major
  double basis_peak_;            // max |t^3 (t - T)^3| = (T/2)^6
};

// The richer families, in normalized time: joint j's angle is
//   q_j(t) = q0_j + D_j s(u) + sum_i x_{j,i} b_i(u),   u = t / T in [0, 1], D_j = goal_j - start_j,
// with s and b_i piecewise polynomials fixed by the family, each piece written in its local variable
// v in [-1, 1] for conditioning. Every b_i and its first two derivatives vanish at both ends and
// s(0) = 0, s(1) = 1 with zero first and second derivatives, so the end conditions hold for all x.
class PiecewiseParameterization final : public Parameterization {
 public:
  // A fixed duration when duration_min == duration_max, else T is the last decision variable.
  PiecewiseParameterization(const TrajectoryFamily& family, std::span<const double> start, std::span<const double> goal,
                            double duration_min, double duration_max, std::size_t samples);

  std::size_t coefficients_per_joint() const noexcept override { return k_; }
  bool free_duration() const noexcept override { return duration_min_ < duration_max_; }
  double duration(std::span<const double> x) const noexcept override {
    return free_duration() ? x[x.size() - 1] : duration_min_;
  }
  double sample_time(std::size_t k, std::span<const double> x) const noexcept override {
    return k + 1 == samples() ? duration(x) : fractions_[k] * duration(x);
  }
  void check(std::span<const double> x) const override;
  void sample_block(std::span<const double> x, std::size_t first, std::size_t count, JointBatch& q) const override;
  std::span<const double> position_derivatives(std::size_t k) const noexcept override { return {&basis_[k * k_], k_}; }
  PolynomialExtremum max_velocity(std::span<const double> x, std::size_t j) const override { return maximum(x, j, 1); }
  PolynomialExtremum max_acceleration(std::span<const double> x, std::size_t j) const override {
    return maximum(x, j, 2);
  }
  PolynomialExtremum max_jerk(std::span<const double> x, std::size_t j) const override { return maximum(x, j, 3); }
  // One chain of derivative roots per piece serves all three (the fast path of limit_maxima).
  JointMaxima joint_maxima(std::span<const double> x, std::size_t j, bool jerk = true) const override;
  // The same Bernstein search on q - centre per piece (from position_tables_).
  PolynomialExtremum max_position_deviation(std::span<const double> x, std::size_t j, double centre) const override;
  void position_deviation_gradient(std::span<const double> x, std::size_t j, double centre, const PolynomialExtremum& m,
                                   std::span<double> d, double* d_duration) const override;
  void maximum_gradient(std::span<const double> x, std::size_t j, int order, const PolynomialExtremum& m,
                        std::span<double> d, double* d_duration) const override;
  Trajectory trajectory(std::span<const double> x) const override;

  // The family's pieces, for tests: piece p covers u in [breaks[p], breaks[p + 1]].
  std::span<const double> breaks() const noexcept { return breaks_; }

 private:
  // max over [0, T] of |d^order q_j / dt^order| and where.
  PolynomialExtremum maximum(std::span<const double> x, std::size_t j, int order) const;
  // Joint j's piece p in its local variable v (x's coefficients for joint j).
  WidePolynomial piece(std::span<const double> x, std::size_t j, std::size_t p) const;
  // The piece holding u and the local variable there.
  std::size_t piece_at(double u) const noexcept;

  std::size_t k_;
  double duration_min_, duration_max_;
  std::vector<double> breaks_;                             // piece boundaries in u, 0 .. 1
  std::vector<WidePolynomial> fixed_;                      // s(u) per piece, in v
  std::vector<std::vector<WidePolynomial>> basis_pieces_;  // [piece][i]: b_i per piece, in v
  std::vector<double> fixed_samples_;                      // s(u_k)
  std::vector<double> basis_;                              // b_i(u_k), sample-major: [k * k_ + i]
  double basis_peak_ = 1.0;                                // max |b_i| over i and u (for the overflow check)
  int bernstein_degree_ = 0;                               // every piece's s and b_i in one degree's Bernstein basis
  // d^o/dv^o of s and of every b_i in the Bernstein basis on each of bernstein_parts_ equal parts of
  // a piece, for o = 1, 2 (the jerk's follow by differences): table [piece * 2 + o - 1]; coefficient
  // e of row r (s, then b_0 .. b_{k-1}) on part s at (e * (k + 1) + r) * parts + s.
  int bernstein_parts_ = 1;
  std::vector<std::vector<double>> bernstein_tables_;
  // The same rows' derivatives in the power form: table [piece], coefficient e of row r at
  // r * 16 + e.
  std::vector<std::vector<double>> power_tables_;
  // The angles themselves in the Bernstein basis, per piece, rows s, b_0 .. b_{k-1}, then the
  // constant 1 (weighted by start - centre), laid out as bernstein_tables_ in degree
  // bernstein_degree_.
  std::vector<std::vector<double>> position_tables_;
};

// The parameterization a scenario asks for (sextic/problem/scenario.hpp).
struct Scenario;
std::unique_ptr<Parameterization> make_parameterization(const Scenario& scenario, std::vector<double> sextic_times);

}  // namespace sextic
