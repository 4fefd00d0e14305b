#include "sextic/problem/sextic_joint.hpp"

#include "support/safeguarded_newton.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace sextic {

namespace {

// q(t) = q0 + a3 t^3 + a4 t^4 + a5 t^5 + g t^6 and alpha = 30 D / T^5, one computation for the
// joint and for the static max_abs_velocity() (so the same bits).
struct Expanded {
  double a3, a4, a5, alpha;
};
Expanded expand(double q0, double qf, double T, double g) noexcept {
  const double D = qf - q0;
  const double T2 = T * T;
  const double T3 = T2 * T;
  // quintic(q0, qf, T) + g t^3 (t - T)^3, expanded: g (t^6 - 3T t^5 + 3T^2 t^4 - T^3 t^3).
  return {10.0 * D / T3 - g * T3, -15.0 * D / (T3 * T) + 3.0 * g * T2, 6.0 * D / (T3 * T2) - 3.0 * g * T,
          30.0 * D / (T3 * T2)};
}

}  // namespace

SexticJoint::SexticJoint(double q0, double qf, double duration, double g) : duration_(duration), g_(g), goal_(qf) {
  if (!(duration > 0.0)) throw std::invalid_argument("trajectory duration must be positive");
  const Expanded e = expand(q0, qf, duration, g);
  alpha_ = e.alpha;
  position_ = Polynomial{q0, 0.0, 0.0, e.a3, e.a4, e.a5, g};
  velocity_ = position_.derivative();
  acceleration_ = velocity_.derivative();
}

namespace {

// With u = 2t - T and v = u / T in [-1, 1], the motion's derivatives factor:
//   qd(t)  = s^2 (alpha + beta u),                 s = t (t - T) = T^2 (v^2 - 1) / 4
//   qdd(t) = (T^3 / 8) (v^2 - 1) (5 gamma v^2 + 4 alpha v - gamma)
// with alpha = 30 D / T^5, beta = 3 G, gamma = beta T. So qd peaks where the quadratic
// 5 gamma v^2 + 4 alpha v - gamma vanishes, and qdd where the cubic
// 5 gamma v^3 + 3 alpha v^2 - 3 gamma v - alpha (its derivative / 4) does: no general root finding.
struct Factored {
  double alpha, gamma;
  // Roots of 5 gamma v^2 + 4 alpha v - gamma, ascending; count 0 only when alpha = gamma = 0.
  int quadratic_roots(std::array<double, 2>& v) const noexcept {
    if (gamma == 0.0) {
      if (alpha == 0.0) return 0;
      v[0] = 0.0;
      return 1;
    }
    // The discriminant 16 alpha^2 + 20 gamma^2 is positive: two real roots, product -1/5. The
    // stable form avoids cancellation between -4 alpha and the square root.
    const double root = std::sqrt(16.0 * alpha * alpha + 20.0 * gamma * gamma);
    const double q = -0.5 * (4.0 * alpha + (alpha < 0.0 ? -root : root));
    const double r1 = q / (5.0 * gamma), r2 = -gamma / q;
    v[0] = std::min(r1, r2);
    v[1] = std::max(r1, r2);
    return 2;
  }
  double cubic(double v) const noexcept { return ((5.0 * gamma * v + 3.0 * alpha) * v - 3.0 * gamma) * v - alpha; }
  double cubic_slope(double v) const noexcept { return (15.0 * gamma * v + 6.0 * alpha) * v - 3.0 * gamma; }
  // The root of the cubic in (a, b), where it changes sign (Rolle: one between consecutive
  // zeros of qdd), by Newton steps kept inside the shrinking bracket. qdd is flat at the root, so
  // an error e in v changes the peak by O(e^2): 1e-10 in v is below rounding in the value.
  double cubic_root(double a, double b) const noexcept {
    return detail::safeguarded_newton([this](double v) { return cubic(v); },
                                      [this](double v) { return cubic_slope(v); }, a, b, 1e-10);
  }
};

// max |qd| over [0, T] from alpha and gamma = 3 G T, with qd the velocity polynomial.
Polynomial::Extremum velocity_peak(double alpha, double gamma, double duration, const Polynomial& velocity) noexcept {
  // qd = 0 at both ends, so the maximum is at an interior root of the quadratic.
  const Factored f{alpha, gamma};
  std::array<double, 2> v{};
  const int count = f.quadratic_roots(v);
  Polynomial::Extremum best{0.0, 0.0};
  for (int i = 0; i < count; ++i) {
    const double vi = v[static_cast<std::size_t>(i)];
    if (!(vi > -1.0 && vi < 1.0)) continue;
    const double t = 0.5 * duration * (vi + 1.0);
    const double value = std::abs(velocity(t));
    if (value > best.value) best = {value, t};
  }
  return best;
}

}  // namespace

Polynomial::Extremum SexticJoint::max_abs_velocity() const noexcept {
  return velocity_peak(alpha_, 3.0 * g_ * duration_, duration_, velocity_);
}

Polynomial::Extremum SexticJoint::max_abs_velocity(double q0, double qf, double duration, double g) noexcept {
  const Expanded e = expand(q0, qf, duration, g);
  // position_.derivative()'s coefficients (k c_k, from {q0, 0, 0, a3, a4, a5, g}) and its degree:
  // a coefficient of the position is 0 exactly when k times it is.
  const double c[] = {1.0 * 0.0, 2.0 * 0.0, 3.0 * e.a3, 4.0 * e.a4, 5.0 * e.a5, 6.0 * g};
  return velocity_peak(e.alpha, 3.0 * g * duration, duration, Polynomial::from_coefficients(c, 6));
}

Polynomial::Extremum SexticJoint::max_abs_acceleration() const noexcept {
  // qdd = 0 at v = -1, 1 and at the quadratic's roots; between consecutive zeros |qdd| has one
  // peak, at the cubic's root there.
  const Factored f{alpha_, 3.0 * g_ * duration_};
  std::array<double, 2> v{};
  const int count = f.quadratic_roots(v);
  std::array<double, 4> zeros{};
  int n = 0;
  zeros[static_cast<std::size_t>(n++)] = -1.0;
  for (int i = 0; i < count; ++i)
    if (v[static_cast<std::size_t>(i)] > -1.0 && v[static_cast<std::size_t>(i)] < 1.0)
      zeros[static_cast<std::size_t>(n++)] = v[static_cast<std::size_t>(i)];
  zeros[static_cast<std::size_t>(n++)] = 1.0;
  Polynomial::Extremum best{0.0, 0.0};
  for (int i = 0; i + 1 < n; ++i) {
    const double a = zeros[static_cast<std::size_t>(i)], b = zeros[static_cast<std::size_t>(i + 1)];
    if (!(b > a)) continue;
    const double t = 0.5 * duration_ * (f.cubic_root(a, b) + 1.0);
    const double value = std::abs(acceleration(t));
    if (value > best.value) best = {value, t};
  }
  return best;
}

Polynomial::Extremum SexticJoint::max_abs_deviation(double centre) const noexcept {
  // The ends first (the earlier wins a tie), exactly as given: a motion without an interior
  // extreme is within a limit exactly when its ends are.
  Polynomial::Extremum best{std::abs(start() - centre), 0.0};
  if (const double end = std::abs(goal_ - centre); end > best.value) best = {end, duration_};
  if (g_ != 0.0) {
    // alpha + 3 G (2t - T) = 0 with alpha = 30 D / T^5.
    const double t = 0.5 * duration_ - alpha_ / (6.0 * g_);
    if (t > 0.0 && t < duration_) {
      const double value = std::abs(position(t) - centre);
      if (value > best.value) best = {value, t};
    }
  }
  return best;
}

double SexticJoint::g_basis(double t, double duration) noexcept {
  const double s = t * (t - duration);
  return s * s * s;
}

SexticTrajectory::SexticTrajectory(std::span<const double> start, std::span<const double> goal, double duration,
                                   std::span<const double> g)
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
