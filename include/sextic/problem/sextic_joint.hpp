#pragma once
// The paper's joint trajectory: a sixth-degree polynomial on [0, T] with zero velocity and
// acceleration at both ends, leaving one free coefficient G per joint:
//   q(t) = quintic(q0, qf, T)(t) + G t^3 (t - T)^3
// The paper's printed eq. (12) drops a factor 3 in a4 and a5; this is the corrected form.

#include <span>
#include <vector>

#include "sextic/problem/polynomial.hpp"

namespace sextic {

class SexticJoint {
 public:
  SexticJoint() = default;
  SexticJoint(double q0, double qf, double duration, double g);

  double position(double t) const noexcept { return position_(t); }
  double velocity(double t) const noexcept { return velocity_(t); }
  double acceleration(double t) const noexcept { return acceleration_(t); }
  double jerk(double t) const noexcept { return acceleration_.derivative()(t); }

  // Exact maxima over [0, T], in closed form from the factored derivatives (see trajectory.cpp);
  // the generic Polynomial::max_abs on velocity_polynomial() gives the same.
  Polynomial::Extremum max_abs_velocity() const noexcept;
  Polynomial::Extremum max_abs_acceleration() const noexcept;
  // SexticJoint(q0, qf, duration, g).max_abs_velocity(), to the bit, without building the joint's
  // three polynomials (certification asks it of every joint at every call). duration > 0, not
  // checked here (the constructor checks it).
  static Polynomial::Extremum max_abs_velocity(double q0, double qf, double duration, double g) noexcept;
  // max |q(t) - centre| over [0, T] and where: qd = t^2 (T - t)^2 (30 D / T^5 + 3 G (2t - T)) has
  // one interior zero at most, t* = T/2 - 5 D / (G T^5), so the extremes are among q(0) = q0,
  // q(T) = qf (taken exactly) and q(t*).
  Polynomial::Extremum max_abs_deviation(double centre) const noexcept;
  // The start and goal angles.
  double start() const noexcept { return position_.coefficient(0); }
  double goal() const noexcept { return goal_; }

  // a0..a6 of q(t) = sum a_k t^k.
  double coefficient(int k) const noexcept { return position_.coefficient(k); }
  double duration() const noexcept { return duration_; }
  const Polynomial& position_polynomial() const noexcept { return position_; }
  const Polynomial& velocity_polynomial() const noexcept { return velocity_; }
  const Polynomial& acceleration_polynomial() const noexcept { return acceleration_; }

  // The basis function multiplying G: t^3 (t - T)^3 (also dq/dG).
  static double g_basis(double t, double duration) noexcept;

 private:
  double duration_ = 1.0;
  double g_ = 0.0;
  double goal_ = 0.0;
  double alpha_ = 0.0;  // 30 D / T^5: the quintic's velocity is alpha s^2
  Polynomial position_;
  Polynomial velocity_;
  Polynomial acceleration_;
};

class SexticTrajectory {
 public:
  SexticTrajectory(std::span<const double> start, std::span<const double> goal, double duration,
                   std::span<const double> g);

  std::size_t dof() const noexcept { return joints_.size(); }
  double duration() const noexcept { return duration_; }
  const SexticJoint& joint(std::size_t i) const { return joints_.at(i); }

  void positions(double t, std::span<double> q) const;
  void velocities(double t, std::span<double> qd) const;
  void accelerations(double t, std::span<double> qdd) const;

 private:
  double duration_;
  std::vector<SexticJoint> joints_;
};

}  // namespace sextic
