#pragma once
// A root of f in (a, b), given that f changes sign there: Newton steps kept inside the shrinking
// bracket, bisecting whenever a step would leave it. Stops when a step or the bracket is shorter
// than `tolerance` (or after 200 steps). Used by the polynomial root finder and the closed-form
// acceleration peak.

#include <cmath>

namespace sextic::detail {

template <class F, class Slope>
double safeguarded_newton(F&& f, Slope&& slope, double a, double b, double tolerance) {
  double fa = f(a);
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (fa < 0.0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
    }
    if (b - a <= tolerance) return x;
    const double d = slope(x);
    double next = d != 0.0 ? x - fx / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= tolerance) return next;
    x = next;
  }
  return x;
}

}  // namespace sextic::detail
