#include "sextic/obstacle.hpp"

#include <algorithm>
#include <cmath>

namespace sextic {

double signed_distance(const Box& box, const Vec3& p) {
  const Vec3 q = (p - box.center).cwiseAbs() - box.half_extents();
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

double segment_signed_distance(const Box& box, const Vec3& a, const Vec3& b, double tolerance) {
  const double length = (b - a).norm();
  auto f = [&](double s) { return signed_distance(box, a + s * (b - a)); };
  if (length == 0.0) return f(0.0);
  // Golden-section search on [0, 1] for the convex function f; stop when the bracket is shorter
  // than tolerance/length in s (so the point is within `tolerance` mm of the minimizer; f is
  // 1-Lipschitz in space, so the value is within `tolerance` too).
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  const double stop = std::max(tolerance / length, 1e-16);
  while (hi - lo > stop) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

}  // namespace sextic
