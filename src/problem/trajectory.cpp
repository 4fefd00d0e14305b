#include "sextic/problem/trajectory.hpp"

#include <algorithm>
#include <stdexcept>

namespace sextic {

Trajectory::Trajectory(double duration, std::vector<std::vector<MotionPiece>> pieces)
    : duration_(duration), joints_(std::move(pieces)) {
  for (const auto& joint : joints_)
    if (joint.empty()) throw std::invalid_argument("every joint of a trajectory needs at least one piece");
}

const MotionPiece& Trajectory::piece(std::size_t joint, double t) const noexcept {
  const std::vector<MotionPiece>& p = joints_[joint];
  // The first piece whose end is at or after t (times outside [0, T] extend the end pieces).
  const auto it = std::lower_bound(p.begin(), p.end(), t, [](const MotionPiece& m, double x) { return m.end < x; });
  return it == p.end() ? p.back() : *it;
}

double Trajectory::position(std::size_t joint, double t) const noexcept {
  const MotionPiece& p = piece(joint, t);
  return p.position((t - p.offset) * p.scale);
}
double Trajectory::velocity(std::size_t joint, double t) const noexcept {
  const MotionPiece& p = piece(joint, t);
  return p.velocity((t - p.offset) * p.scale) * p.scale;
}
double Trajectory::acceleration(std::size_t joint, double t) const noexcept {
  const MotionPiece& p = piece(joint, t);
  return p.acceleration((t - p.offset) * p.scale) * (p.scale * p.scale);
}
double Trajectory::jerk(std::size_t joint, double t) const noexcept {
  const MotionPiece& p = piece(joint, t);
  return p.jerk((t - p.offset) * p.scale) * (p.scale * p.scale * p.scale);
}

void Trajectory::positions(double t, std::span<double> q) const {
  for (std::size_t j = 0; j < dof(); ++j) q[j] = position(j, t);
}
void Trajectory::velocities(double t, std::span<double> qd) const {
  for (std::size_t j = 0; j < dof(); ++j) qd[j] = velocity(j, t);
}
void Trajectory::accelerations(double t, std::span<double> qdd) const {
  for (std::size_t j = 0; j < dof(); ++j) qdd[j] = acceleration(j, t);
}
void Trajectory::jerks(double t, std::span<double> qddd) const {
  for (std::size_t j = 0; j < dof(); ++j) qddd[j] = jerk(j, t);
}

std::pair<double, double> position_range(const Trajectory& motion, std::size_t joint) {
  double low = motion.position(joint, 0.0), high = low;
  auto consider = [&](double q) {
    low = std::min(low, q);
    high = std::max(high, q);
  };
  for (const MotionPiece& p : motion.pieces(joint)) {
    const double a = (p.begin - p.offset) * p.scale, b = (p.end - p.offset) * p.scale;
    consider(p.position(a));
    consider(p.position(b));
    for (const double v : p.velocity.real_roots(std::min(a, b), std::max(a, b))) consider(p.position(v));
  }
  return {low, high};
}

}  // namespace sextic
