#include "sextic/problem/polynomial.hpp"

#include "support/safeguarded_newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sextic {
namespace {

// Root of p in (a, b) given a sign change, to a few ulp of the larger end.
template <class P>
double bracketed_root(const P& p, const P& dp, double a, double b) {
  const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(a), std::abs(b)});
  return detail::safeguarded_newton([&](double x) { return p(x); }, [&](double x) { return dp(x); }, a, b, tolerance);
}

}  // namespace

template <int D>
BasicPolynomial<D>::BasicPolynomial(std::initializer_list<double> coefficients) {
  int i = 0;
  for (double value : coefficients) {
    if (i > kMaxDegree) break;
    c_[static_cast<std::size_t>(i++)] = value;
  }
  degree_ = std::max(0, i - 1);
  trim();
}

template <int D>
BasicPolynomial<D> BasicPolynomial<D>::from_coefficients(const double* c, int count) {
  BasicPolynomial p;
  const int n = std::min(count, kMaxDegree + 1);
  for (int i = 0; i < n; ++i) p.c_[static_cast<std::size_t>(i)] = c[i];
  p.degree_ = std::max(0, n - 1);
  p.trim();
  return p;
}

template <int D>
void BasicPolynomial<D>::trim() noexcept {
  while (degree_ > 0 && c_[static_cast<std::size_t>(degree_)] == 0.0) --degree_;
}

template <int D>
double BasicPolynomial<D>::operator()(double x) const noexcept {
  double value = c_[static_cast<std::size_t>(degree_)];
  for (int k = degree_ - 1; k >= 0; --k) value = value * x + c_[static_cast<std::size_t>(k)];
  return value;
}

template <int D>
BasicPolynomial<D> BasicPolynomial<D>::derivative() const noexcept {
  BasicPolynomial d;
  if (degree_ == 0) return d;
  for (int k = 1; k <= degree_; ++k)
    d.c_[static_cast<std::size_t>(k - 1)] = static_cast<double>(k) * c_[static_cast<std::size_t>(k)];
  d.degree_ = degree_ - 1;
  d.trim();
  return d;
}

template <int D>
typename BasicPolynomial<D>::Roots BasicPolynomial<D>::real_roots(double lo, double hi) const noexcept {
  Roots roots;
  if (!(lo <= hi)) return roots;
  auto add = [&roots](double x) {
    if (roots.count > 0 &&
        std::abs(x - roots.value[static_cast<std::size_t>(roots.count - 1)]) <= 1e-14 * std::max(1.0, std::abs(x)))
      return;
    if (roots.count < kMaxDegree) roots.value[static_cast<std::size_t>(roots.count++)] = x;
  };
  if (degree_ == 0) return roots;  // constant: no isolated roots
  if (degree_ == 1) {
    const double x = -c_[0] / c_[1];
    if (x >= lo && x <= hi) add(x);
    return roots;
  }
  // Between consecutive critical points p is monotone, so each piece holds at most one root.
  const BasicPolynomial dp = derivative();
  const Roots critical = dp.real_roots(lo, hi);
  std::array<double, kMaxDegree + 2> knots{};
  int n = 0;
  knots[static_cast<std::size_t>(n++)] = lo;
  for (double x : critical)
    if (x > lo && x < hi) knots[static_cast<std::size_t>(n++)] = x;
  knots[static_cast<std::size_t>(n++)] = hi;
  double fa = (*this)(knots[0]);
  for (int i = 0; i + 1 < n; ++i) {
    const double a = knots[static_cast<std::size_t>(i)];
    const double b = knots[static_cast<std::size_t>(i + 1)];
    const double fb = (*this)(b);
    if (fa == 0.0)
      add(a);
    else if ((fa < 0.0) != (fb < 0.0) && fb != 0.0)
      add(bracketed_root(*this, dp, a, b));
    fa = fb;
  }
  if (fa == 0.0) add(knots[static_cast<std::size_t>(n - 1)]);
  return roots;
}

template <int D>
PolynomialExtremum BasicPolynomial<D>::max_abs(double lo, double hi) const noexcept {
  Extremum best{std::abs((*this)(lo)), lo};
  auto consider = [&](double x) {
    const double v = std::abs((*this)(x));
    if (v > best.value) best = {v, x};
  };
  consider(hi);
  for (double x : derivative().real_roots(lo, hi)) consider(x);
  return best;
}

template class BasicPolynomial<8>;
template class BasicPolynomial<16>;

}  // namespace sextic
