#include "sextic/problem/parameterization.hpp"

#include <algorithm>
#include "sextic/support/input_limits.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sextic {

std::string Parameterization::layout() const {
  const std::size_t k = coefficients_per_joint();
  std::string text = std::to_string(k) + (k == 1 ? " coefficient" : " coefficients") + " per joint for " +
                     std::to_string(joints()) + " joints, joint by joint";
  if (k > 1)
    text += ": values 1-" + std::to_string(k) + " are joint 1's, " + std::to_string(k + 1) + "-" +
            std::to_string(2 * k) + " joint 2's, ...";
  if (free_duration()) text += "; then the duration T in s";
  return text;
}

Parameterization::Parameterization(std::span<const double> start, std::span<const double> goal, std::size_t samples)
    : start_(start.begin(), start.end()), goal_(goal.begin(), goal.end()), fractions_(samples) {
  for (std::size_t k = 0; k < samples; ++k)
    fractions_[k] = k + 1 == samples ? 1.0 : static_cast<double>(k) / static_cast<double>(samples - 1);
}

// ---- sextic: the paper's family ----

SexticParameterization::SexticParameterization(std::span<const double> start, std::span<const double> goal,
                                               double duration, std::vector<double> times)
    : Parameterization(start, goal, times.size()),
      duration_(duration),
      times_(std::move(times)),
      basis_peak_(std::pow(duration / 2.0, 6)) {
  const std::size_t n = start_.size(), m = times_.size();
  std::vector<SexticJoint> quintic;
  for (std::size_t j = 0; j < n; ++j) quintic.emplace_back(start_[j], goal_[j], duration_, 0.0);
  basis_.resize(m);
  quintic_.resize(m * n);
  for (std::size_t k = 0; k < m; ++k) {
    basis_[k] = SexticJoint::g_basis(times_[k], duration_);
    for (std::size_t j = 0; j < n; ++j) quintic_[j * m + k] = quintic[j].position(times_[k]);
  }
}

void SexticParameterization::check(std::span<const double> g) const {
  if (g.size() != dimension())
    throw std::invalid_argument("expected " + std::to_string(dimension()) + " parameters, got " +
                                std::to_string(g.size()));
  for (std::size_t j = 0; j < g.size(); ++j) {
    if (!std::isfinite(g[j]))
      throw std::invalid_argument("G of joint " + std::to_string(j + 1) + " is not a finite number");
    // |G t^3 (t - T)^3| peaks at G (T/2)^6: past 1e4 rad (sextic/support/input_limits.hpp) the angle is no
    // physical angle, and far past it no number at all.
    if (!(std::abs(g[j] * basis_peak_) <= kMaxJointAngle))
      throw std::invalid_argument("G of joint " + std::to_string(j + 1) +
                                  " is too large: it adds more than 1e4 rad to the joint angle");
  }
}

void SexticParameterization::sample_block(std::span<const double> g, std::size_t first, std::size_t count,
                                          JointBatch& q) const {
  const std::size_t m = times_.size();
  q.samples = count;
  for (std::size_t j = 0; j < joints(); ++j) {
    const double* quintic = &quintic_[j * m + first];
    const double* basis = &basis_[first];
    double* row = q.q[j];
    for (std::size_t k = 0; k < count; ++k) row[k] = quintic[k] + g[j] * basis[k];
    for (std::size_t k = count; k < kBatchSamples; ++k) row[k] = row[count - 1];  // finite filler
  }
}

// Derivatives in t of the G basis b(t) = (t (t - T))^3: with s = t (t - T), s' = 2t - T, s'' = 2,
// b' = 3 s^2 s', b'' = 6 s s'^2 + 6 s^2 and b''' = 6 s'^3 + 36 s s'.
double SexticParameterization::velocity_derivative(double t) const noexcept {
  const double s = t * (t - duration_), ds = 2.0 * t - duration_;
  return 3.0 * s * s * ds;
}

double SexticParameterization::acceleration_derivative(double t) const noexcept {
  const double s = t * (t - duration_), ds = 2.0 * t - duration_;
  return 6.0 * s * ds * ds + 6.0 * s * s;
}

double SexticParameterization::jerk_derivative(double t) const noexcept {
  const double s = t * (t - duration_), ds = 2.0 * t - duration_;
  return 6.0 * ds * ds * ds + 36.0 * s * ds;
}

PolynomialExtremum SexticParameterization::max_jerk(std::span<const double> g, std::size_t j) const {
  // The jerk is a cubic: its extrema over [0, T] are at the ends or at the roots of a quadratic.
  return joint(j, g).acceleration_polynomial().derivative().max_abs(0.0, duration_);
}

void SexticParameterization::maximum_gradient(std::span<const double> g, std::size_t j, int order,
                                              const PolynomialExtremum& m, std::span<double> d,
                                              double* d_duration) const {
  const SexticJoint q = joint(j, g);
  const double value = order == 1 ? q.velocity(m.at) : order == 2 ? q.acceleration(m.at) : q.jerk(m.at);
  const double basis = order == 1   ? velocity_derivative(m.at)
                       : order == 2 ? acceleration_derivative(m.at)
                                    : jerk_derivative(m.at);
  d[0] = (value < 0.0 ? -1.0 : 1.0) * basis;
  if (d_duration) *d_duration = 0.0;
}

void SexticParameterization::position_deviation_gradient(std::span<const double> g, std::size_t j, double centre,
                                                         const PolynomialExtremum& m, std::span<double> d,
                                                         double* d_duration) const {
  // dq/dG = t^3 (t - T)^3, 0 at the ends (where the start and goal do not move with G).
  const double q = joint(j, g).position(m.at);
  d[0] = (q - centre < 0.0 ? -1.0 : 1.0) * SexticJoint::g_basis(m.at, duration_);
  if (d_duration) *d_duration = 0.0;
}

Trajectory SexticParameterization::trajectory(std::span<const double> g) const {
  check(g);
  std::vector<std::vector<MotionPiece>> pieces(joints());
  for (std::size_t j = 0; j < joints(); ++j) {
    const SexticJoint q = joint(j, g);
    MotionPiece p;
    p.begin = 0.0;
    p.end = duration_;
    // v = t: the polynomials are in t, as in SexticJoint (the same numbers to the bit).
    const Polynomial& position = q.position_polynomial();
    double c[Polynomial::kMaxDegree + 1] = {};
    for (int i = 0; i <= position.degree(); ++i) c[i] = position.coefficient(i);
    p.position = WidePolynomial::from_coefficients(c, position.degree() + 1);
    p.velocity = p.position.derivative();
    p.acceleration = p.velocity.derivative();
    p.jerk = p.acceleration.derivative();
    pieces[j].push_back(p);
  }
  return Trajectory(duration_, std::move(pieces));
}

}  // namespace sextic
