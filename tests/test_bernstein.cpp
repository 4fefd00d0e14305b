// The Bernstein branch and bound that finds the trajectory families' maxima: the conversion
// against the power form, the maximum against hand-derived values, the generic root finder
// (Polynomial::max_abs) and dense sampling, on clustered and multiple critical points too.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "problem/bernstein.hpp"

using namespace sextic;

namespace {

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// sum_k b_k C(n, k) w^k (1 - w)^(n - k), w = (v + 1) / 2: the Bernstein form's definition.
double bernstein_value(const std::vector<double>& b, double v) {
  const int n = static_cast<int>(b.size()) - 1;
  const double w = 0.5 * (v + 1.0);
  double sum = 0.0;
  for (int k = 0; k <= n; ++k)
    sum += b[static_cast<std::size_t>(k)] * binomial(n, k) * std::pow(w, k) * std::pow(1.0 - w, n - k);
  return sum;
}

WidePolynomial from_roots(const std::vector<double>& roots, double lead) {
  std::vector<double> c{lead};
  for (double r : roots) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= r * c[i];
    }
    c = next;
  }
  return WidePolynomial::from_coefficients(c.data(), static_cast<int>(c.size()));
}

std::optional<PolynomialExtremum> max_of(const WidePolynomial& f, double floor = 0.0) {
  std::vector<double> b(static_cast<std::size_t>(f.degree()) + 1);
  to_bernstein(f, f.degree(), b.data());
  return bernstein_max_abs(b.data(), f.degree(), f, f.derivative(), floor);
}

double sampled_max(const WidePolynomial& f) {
  double m = 0.0;
  for (int s = 0; s <= 200000; ++s) m = std::max(m, std::abs(f(-1.0 + 2.0 * s / 200000)));
  return m;
}

}  // namespace

TEST_CASE("to_bernstein: the Bernstein form equals the power form, at any nominal degree") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int degree = 0; degree <= 16; ++degree) {
    std::vector<double> c(static_cast<std::size_t>(degree) + 1);
    for (double& x : c) x = u(rng);
    const WidePolynomial p = WidePolynomial::from_coefficients(c.data(), degree + 1);
    for (int n = p.degree(); n <= 16; n += 3) {
      std::vector<double> b(static_cast<std::size_t>(n) + 1);
      to_bernstein(p, n, b.data());
      for (double v : {-1.0, -0.7, -0.1, 0.0, 0.35, 0.9, 1.0}) {
        INFO("degree " << degree << " as " << n << " at " << v);
        CHECK(bernstein_value(b, v) == Approx(p(v)).margin(1e-12));
      }
      CHECK(b.front() == Approx(p(-1.0)).margin(1e-12));  // the ends interpolate
      CHECK(b.back() == Approx(p(1.0)).margin(1e-12));
    }
  }
}

TEST_CASE("bernstein_max_abs: hand-derived maxima") {
  // Chebyshev T_n: |T_n| <= 1 on [-1, 1], 1 at n + 1 points.
  WidePolynomial t0{1.0}, t1{0.0, 1.0};
  for (int n = 2; n <= 16; ++n) {
    std::array<double, 17> c{};
    for (int e = 0; e <= t1.degree(); ++e) c[static_cast<std::size_t>(e + 1)] += 2.0 * t1.coefficient(e);
    for (int e = 0; e <= t0.degree(); ++e) c[static_cast<std::size_t>(e)] -= t0.coefficient(e);
    t0 = t1;
    t1 = WidePolynomial::from_coefficients(c.data(), 17);
    const auto m = max_of(t1);
    REQUIRE(m);
    // Horner's rounding on [-1, 1] is within n eps sum |a_i| (the power coefficients grow as 2^n).
    double size = 0.0;
    for (int e = 0; e <= n; ++e) size += std::abs(t1.coefficient(e));
    INFO("T_" << n);
    CHECK(std::abs(m->value - 1.0) <= n * 1.2e-16 * size);
    CHECK(std::abs(t1(m->at)) == Approx(m->value).epsilon(1e-15));
  }
  // v (1 - v^2): maximum 2 / (3 sqrt 3) at v = ±1/sqrt 3, interior critical points.
  const auto m = max_of(WidePolynomial{0.0, 1.0, 0.0, -1.0});
  REQUIRE(m);
  CHECK(m->value == Approx(2.0 / (3.0 * std::sqrt(3.0))).epsilon(1e-15));
  CHECK(std::abs(m->at) == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-12));
  // A floor above the maximum: nothing to report; below it: the same maximum.
  CHECK_FALSE(max_of(WidePolynomial{0.0, 1.0, 0.0, -1.0}, 0.4));
  CHECK(max_of(WidePolynomial{0.0, 1.0, 0.0, -1.0}, 0.38)->value == Approx(m->value).epsilon(1e-15));
  // A constant and a line: the ends.
  CHECK(max_of(WidePolynomial{-2.5})->value == 2.5);
  CHECK(max_of(WidePolynomial{0.5, -1.0})->value == 1.5);
  CHECK(max_of(WidePolynomial{0.5, -1.0})->at == -1.0);
}

TEST_CASE("bernstein_max_abs agrees with the generic root finder and a dense sampling") {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int degree = 2 + trial % 15;
    WidePolynomial f;
    if (trial % 4 == 0) {
      // random coefficients
      std::vector<double> c(static_cast<std::size_t>(degree) + 1);
      for (double& x : c) x = u(rng);
      f = WidePolynomial::from_coefficients(c.data(), degree + 1);
    } else {
      // roots in [-1.2, 1.2], some clustered (1e-9 apart) or repeated: critical points that
      // are hard to separate, and maxima between near-equal peaks
      std::vector<double> roots;
      while (static_cast<int>(roots.size()) < degree) {
        const double r = 1.2 * u(rng);
        roots.push_back(r);
        if (trial % 4 == 2 && static_cast<int>(roots.size()) < degree) roots.push_back(r + 1e-9);
        if (trial % 4 == 3 && static_cast<int>(roots.size()) < degree) roots.push_back(r);
      }
      f = from_roots(roots, 1.0 + u(rng));
    }
    const auto m = max_of(f);
    const auto reference = f.max_abs(-1.0, 1.0);
    const double sampled = sampled_max(f);
    INFO("trial " << trial << " degree " << f.degree());
    REQUIRE(m);
    CHECK(m->value == Approx(reference.value).epsilon(1e-12));
    CHECK(m->value >= sampled * (1 - 1e-14));
    CHECK(std::abs(f(m->at)) == m->value);
    ++cases;
  }
  CHECK(cases == 400);
}

namespace {

// An oracle independent of the library's root finders: max |f| over [-1, 1] from f's critical
// points, found where f' changes sign on a grid and bisected, all in long double.
struct Oracle {
  long double value = 0.0L, at = 0.0L;
};

Oracle oracle_max_abs(const std::vector<long double>& c, int grid = 4000) {
  auto eval = [](const std::vector<long double>& p, long double v) {
    long double s = 0.0L;
    for (std::size_t e = p.size(); e-- > 0;) s = s * v + p[e];
    return s;
  };
  std::vector<long double> d;
  for (std::size_t e = 1; e < c.size(); ++e) d.push_back(static_cast<long double>(e) * c[e]);
  Oracle best;
  auto consider = [&](long double v) {
    const long double value = std::fabs(eval(c, v));
    if (value > best.value) best = {value, v};
  };
  consider(-1.0L);
  consider(1.0L);
  if (d.empty()) return best;
  long double lo = -1.0L, dlo = eval(d, lo);
  for (int s = 1; s <= grid; ++s) {
    const long double hi = -1.0L + 2.0L * s / grid, dhi = eval(d, hi);
    consider(hi);
    if ((dlo < 0.0L) != (dhi < 0.0L)) {
      long double a = lo, b = hi;
      for (int i = 0; i < 80; ++i) {
        const long double m = 0.5L * (a + b);
        if ((eval(d, m) < 0.0L) == (dlo < 0.0L))
          a = m;
        else
          b = m;
      }
      consider(0.5L * (a + b));
    }
    lo = hi;
    dlo = dhi;
  }
  return best;
}

}  // namespace

TEST_CASE("bernstein_max_abs_split agrees with a long-double oracle on random polynomials up to degree 14") {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int cases = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int degree = 2 + trial % 13;  // 2 .. 14
    const int parts = std::array<int, 4>{8, 2, 4, 3}[static_cast<std::size_t>(trial / 13 % 4)];
    std::vector<double> c(static_cast<std::size_t>(degree) + 1);
    if (trial % 3 == 0) {
      for (double& x : c) x = u(rng);
    } else {
      // roots in [-1.2, 1.2], a third of them pairs 1e-6 apart: near-equal peaks next to each other
      std::vector<double> roots;
      while (static_cast<int>(roots.size()) < degree) {
        const double r = 1.2 * u(rng);
        roots.push_back(r);
        if (trial % 3 == 2 && static_cast<int>(roots.size()) < degree) roots.push_back(r + 1e-6);
      }
      const WidePolynomial p = from_roots(roots, 1.0 + u(rng));
      for (int e = 0; e <= degree; ++e) c[static_cast<std::size_t>(e)] = p.coefficient(e);
    }
    const WidePolynomial f = WidePolynomial::from_coefficients(c.data(), degree + 1);
    const WidePolynomial df = f.derivative();
    // The parts' coefficients and bounds, laid out as the families' tables give them.
    std::vector<double> b(static_cast<std::size_t>((degree + 1) * parts)), bound(static_cast<std::size_t>(parts), 0.0);
    for (int s = 0; s < parts; ++s) {
      std::vector<double> local(static_cast<std::size_t>(degree) + 1);
      to_bernstein(f, degree, -1.0 + 2.0 * s / parts, s + 1 == parts ? 1.0 : -1.0 + 2.0 * (s + 1) / parts,
                   local.data());
      for (int e = 0; e <= degree; ++e) {
        b[static_cast<std::size_t>(e * parts + s)] = local[static_cast<std::size_t>(e)];
        bound[static_cast<std::size_t>(s)] =
            std::max(bound[static_cast<std::size_t>(s)], std::abs(local[static_cast<std::size_t>(e)]));
      }
    }
    std::array<double, 17> power{}, slope{};
    for (int e = 0; e <= degree; ++e) power[static_cast<std::size_t>(e)] = c[static_cast<std::size_t>(e)];
    for (int e = 0; e <= df.degree(); ++e) slope[static_cast<std::size_t>(e)] = df.coefficient(e);
    const auto m = bernstein_max_abs_split(b.data(), bound.data(), degree, parts, power.data(), slope.data());
    std::vector<long double> exact(c.begin(), c.end());
    const Oracle reference = oracle_max_abs(exact);
    INFO("trial " << trial << " degree " << degree << " parts " << parts);
    REQUIRE(m);
    CHECK(m->value == Approx(static_cast<double>(reference.value)).epsilon(1e-12));
    CHECK(std::abs(f(m->at)) == Approx(m->value).epsilon(1e-12));  // attained where reported
    // A floor at the maximum: nothing beats it.
    CHECK_FALSE(bernstein_max_abs_split(b.data(), bound.data(), degree, parts, power.data(), slope.data(),
                                        m->value * (1 + 1e-9)));
    ++cases;
  }
  CHECK(cases == 600);
}
