#include "sextic/superquadric.hpp"

#include <algorithm>
#include <cmath>

namespace sextic {
namespace {

inline double pow8(double x) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  return x4 * x4;
}

// phi(s) = sum_k (alpha_k + s beta_k)^8 and its first two derivatives.
struct Phi {
  Vec3 alpha;
  Vec3 beta;
  double value(double s) const {
    double v = 0.0;
    for (int k = 0; k < 3; ++k) v += pow8(alpha[k] + s * beta[k]);
    return v;
  }
  void derivatives(double s, double& d1, double& d2) const {
    d1 = 0.0;
    d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double u = alpha[k] + s * beta[k];
      const double u2 = u * u;
      const double u6 = u2 * u2 * u2;
      d1 += beta[k] * u6 * u;
      d2 += beta[k] * beta[k] * u6;
    }
    d1 *= 8.0;
    d2 *= 56.0;
  }
};

// Minimum of the convex phi on [0, 1]. With `stop_below` > 0 it returns as soon as a value at or
// below it is seen (the hit test needs no more).
SuperquadricChecker::SegmentMinimum minimize(const Phi& phi, double stop_below) {
  const double f0 = phi.value(0.0);
  if (f0 <= stop_below) return {f0, 0.0};
  const double f1 = phi.value(1.0);
  if (f1 <= stop_below) return {f1, 1.0};
  double g0 = 0.0, h0 = 0.0, g1 = 0.0, h1 = 0.0;
  phi.derivatives(0.0, g0, h0);
  if (g0 >= 0.0) return {f0, 0.0};
  phi.derivatives(1.0, g1, h1);
  if (g1 <= 0.0) return {f1, 1.0};
  // phi' is increasing with phi'(0) < 0 < phi'(1): Newton on phi', kept inside the bracket.
  double lo = 0.0, hi = 1.0;
  double s = g1 - g0 > 0.0 ? -g0 / (g1 - g0) : 0.5;
  double best = std::min(f0, f1), best_s = f0 <= f1 ? 0.0 : 1.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = phi.value(s);
    if (f < best) {
      best = f;
      best_s = s;
    }
    if (f <= stop_below) break;
    double g = 0.0, h = 0.0;
    phi.derivatives(s, g, h);
    if (g < 0.0) lo = s;
    else hi = s;
    if (g == 0.0 || hi - lo < 1e-13) break;
    double next = h > 0.0 ? s - g / h : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) < 1e-14) {
      s = next;
      break;
    }
    s = next;
  }
  const double f = phi.value(s);
  if (f < best) {
    best = f;
    best_s = s;
  }
  return {best, best_s};
}

}  // namespace

SuperquadricChecker::SuperquadricChecker(const World& world, double scale, std::string name)
    : name_(std::move(name)) {
  for (const Obstacle& obstacle : world.obstacles) {
    const Box& box = std::get<Box>(obstacle);
    Shape shape;
    shape.center = box.center;
    shape.half = (box.half_extents().array() + world.link_radius).matrix() * scale;
    shape.inv_half = shape.half.cwiseInverse();
    shapes_.push_back(shape);
  }
}

SuperquadricChecker::SegmentMinimum SuperquadricChecker::segment_minimum(const Vec3& a, const Vec3& b,
                                                                         std::size_t obstacle) const {
  const Shape& shape = shapes_.at(obstacle);
  const Phi phi{(a - shape.center).cwiseProduct(shape.inv_half), (b - a).cwiseProduct(shape.inv_half)};
  return minimize(phi, -1.0);
}

bool SuperquadricChecker::segment_hits(const Vec3& a, const Vec3& b, const Shape& shape) const {
  // The surface lies inside the box, so a segment whose bounding box misses the box misses it.
  const Vec3 lo = a.cwiseMin(b) - shape.center;
  const Vec3 hi = a.cwiseMax(b) - shape.center;
  if ((lo.array() > shape.half.array()).any() || (hi.array() < -shape.half.array()).any()) return false;
  const Phi phi{(a - shape.center).cwiseProduct(shape.inv_half), (b - a).cwiseProduct(shape.inv_half)};
  return minimize(phi, 1.0).value <= 1.0;
}

double SuperquadricChecker::segment_clearance(const Vec3& a, const Vec3& b, std::size_t obstacle) const {
  const Shape& shape = shapes_.at(obstacle);
  const SegmentMinimum m = segment_minimum(a, b, obstacle);
  const Vec3 u = (a + m.s * (b - a) - shape.center).cwiseProduct(shape.inv_half);
  // F = phi^(1/8) is the gauge of the superquadric (1 on its surface, growing linearly with the
  // scale). One Newton step towards F = 1 gives the first-order distance (F - 1) / |grad F|.
  const double f = std::pow(m.value, 0.125);
  if (f <= 1e-12) return -shape.half.minCoeff();  // at the centre
  Vec3 grad;
  for (int k = 0; k < 3; ++k) {
    const double u3 = u[k] * u[k] * u[k];
    grad[k] = u3 * u3 * u[k] * shape.inv_half[k];
  }
  const double f7 = std::pow(f, 7.0);
  return (f - 1.0) * f7 / grad.norm();
}

bool SuperquadricChecker::in_collision(std::span<const Vec3> arm) const {
  for (std::size_t i = 0; i + 1 < arm.size(); ++i)
    for (const Shape& shape : shapes_)
      if (segment_hits(arm[i], arm[i + 1], shape)) return true;
  return false;
}

PoseClearance SuperquadricChecker::clearance(std::span<const Vec3> arm) const {
  PoseClearance best;
  for (std::size_t i = 0; i + 1 < arm.size(); ++i)
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      const double c = segment_clearance(arm[i], arm[i + 1], k);
      if (c < best.clearance) best = {c, static_cast<int>(i), static_cast<int>(k)};
    }
  return best;
}

}  // namespace sextic
