#include "sextic/trajectory.hpp"

#include <stdexcept>

namespace sextic {

SexticJoint::SexticJoint(double q0, double qf, double duration, double g) : duration_(duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("trajectory duration must be positive");
  const double T = duration;
  const double D = qf - q0;
  const double T2 = T * T;
  const double T3 = T2 * T;
  // quintic(q0, qf, T) + g t^3 (t - T)^3, expanded: g (t^6 - 3T t^5 + 3T^2 t^4 - T^3 t^3).
  const double a3 = 10.0 * D / T3 - g * T3;
  const double a4 = -15.0 * D / (T3 * T) + 3.0 * g * T2;
  const double a5 = 6.0 * D / (T3 * T2) - 3.0 * g * T;
  position_ = Polynomial{q0, 0.0, 0.0, a3, a4, a5, g};
  velocity_ = position_.derivative();
  acceleration_ = velocity_.derivative();
}

Polynomial::Extremum SexticJoint::max_abs_velocity() const noexcept {
  return velocity_.max_abs(0.0, duration_);
}

Polynomial::Extremum SexticJoint::max_abs_acceleration() const noexcept {
  return acceleration_.max_abs(0.0, duration_);
}

double SexticJoint::g_basis(double t, double duration) noexcept {
  const double s = t * (t - duration);
  return s * s * s;
}

SexticTrajectory::SexticTrajectory(std::span<const double> start, std::span<const double> goal,
                                   double duration, std::span<const double> g)
    : duration_(duration) {
  if (start.size() != goal.size() || start.size() != g.size())
    throw std::invalid_argument("start, goal and G must have one value per joint");
  joints_.reserve(start.size());
  for (std::size_t i = 0; i < start.size(); ++i) joints_.emplace_back(start[i], goal[i], duration, g[i]);
}

void SexticTrajectory::positions(double t, std::span<double> q) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) q[i] = joints_[i].position(t);
}
void SexticTrajectory::velocities(double t, std::span<double> qd) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) qd[i] = joints_[i].velocity(t);
}
void SexticTrajectory::accelerations(double t, std::span<double> qdd) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) qdd[i] = joints_[i].acceleration(t);
}

}  // namespace sextic
