#pragma once
// A planned motion at any time: per joint, pieces of polynomial, each written in a local variable
// v = (t - offset) * scale (the identity for the paper's sextic, whose polynomials are in t). What
// every parameterization returns for reports, certification and replay.

#include <span>
#include <utility>
#include <vector>

#include "sextic/problem/polynomial.hpp"

namespace sextic {

struct MotionPiece {
  double begin = 0.0, end = 0.0;  // s: the piece covers [begin, end]
  double offset = 0.0, scale = 1.0;
  WidePolynomial position, velocity, acceleration, jerk;  // derivatives in v
};

class Trajectory {
 public:
  Trajectory() = default;
  // pieces[j]: joint j's pieces in time order, covering [0, duration].
  Trajectory(double duration, std::vector<std::vector<MotionPiece>> pieces);

  std::size_t dof() const noexcept { return joints_.size(); }
  double duration() const noexcept { return duration_; }
  const std::vector<MotionPiece>& pieces(std::size_t joint) const { return joints_.at(joint); }

  double position(std::size_t joint, double t) const noexcept;
  double velocity(std::size_t joint, double t) const noexcept;
  double acceleration(std::size_t joint, double t) const noexcept;
  double jerk(std::size_t joint, double t) const noexcept;

  void positions(double t, std::span<double> q) const;
  void velocities(double t, std::span<double> qd) const;
  void accelerations(double t, std::span<double> qdd) const;
  void jerks(double t, std::span<double> qddd) const;

 private:
  const MotionPiece& piece(std::size_t joint, double t) const noexcept;
  double duration_ = 0.0;
  std::vector<std::vector<MotionPiece>> joints_;
};

// Joint j's smallest and largest angle over [0, T]: at the pieces' ends or where the velocity
// vanishes inside one (its real roots), for reports (the limits' check uses
// Parameterization::max_position_deviation).
std::pair<double, double> position_range(const Trajectory& motion, std::size_t joint);

}  // namespace sextic
