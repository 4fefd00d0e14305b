#include "problem/bernstein.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "support/vector_versions.hpp"
#include "sextic/support/instruction_set.hpp"

namespace sextic {
namespace {

constexpr int kTerms = WidePolynomial::kMaxDegree + 1;
using Coefficients = std::array<double, kTerms>;

// Binomial coefficients C(n, i) for n <= 16, exact in doubles.
constexpr std::array<std::array<double, kTerms>, kTerms> binomials() {
  std::array<std::array<double, kTerms>, kTerms> c{};
  for (int n = 0; n < kTerms; ++n) {
    c[static_cast<std::size_t>(n)][0] = 1.0;
    for (int i = 1; i <= n; ++i)
      c[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] =
          c[static_cast<std::size_t>(n - 1)][static_cast<std::size_t>(i - 1)] +
          (i < n ? c[static_cast<std::size_t>(n - 1)][static_cast<std::size_t>(i)] : 0.0);
  }
  return c;
}
constexpr auto kBinomial = binomials();

// Deeper than this an interval is 2^-40 wide: its midpoint stands for it (a multiple critical
// point that never separates; |f| is flat there to far below rounding).
constexpr int kMaxDepth = 40;

struct Node {
  double a, b;  // the interval in v
  int depth;
  Coefficients c;  // f's Bernstein coefficients on [a, b]
};

}  // namespace

void to_bernstein(const WidePolynomial& p, int n, double* out) noexcept { to_bernstein(p, n, -1.0, 1.0, out); }

void to_bernstein(const WidePolynomial& p, int n, double a, double b, double* out) noexcept {
  // p(v) with v = a + (b - a) w, w in [0, 1], as a power series in w (Horner with polynomials),
  // then b_k = sum_{i <= k} C(k, i) / C(n, i) w_i.
  Coefficients w{};
  const double h = b - a;
  for (int i = p.degree(); i >= 0; --i) {
    for (int e = kTerms - 1; e >= 0; --e) {
      const double lower = e > 0 ? w[static_cast<std::size_t>(e - 1)] : 0.0;
      w[static_cast<std::size_t>(e)] = a * w[static_cast<std::size_t>(e)] + h * lower;
    }
    w[0] += p.coefficient(i);
  }
  for (int k = 0; k <= n; ++k) {
    double sum = 0.0;
    for (int i = 0; i <= k; ++i)
      sum += kBinomial[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] /
             kBinomial[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)];
    out[k] = sum;
  }
}

namespace {

// The branch and bound over one or more root intervals, sharing the best value found so far.
class Search {
 public:
  // f and df: power forms (coefficients in increasing power, any zeros at the top) of degree
  // f_degree and f_degree - 1.
  Search(int n, const double* f, const double* df, int f_degree, double floor) noexcept
      : n_(n), f_(f), df_(df), f_degree_(f_degree), best_{floor, 0.0} {
    for (int e = 0; e + 1 < kTerms; ++e)
      ddf_[static_cast<std::size_t>(e)] = e + 2 <= f_degree ? (e + 1) * df[e + 1] : 0.0;
  }

  // Candidates compare by the Bernstein value (free at every interval end) or, where the power
  // form was evaluated (`power`), by that value.
  void consider(double v, double value, bool power = false) noexcept {
    value = std::abs(value);
    if (value > best_.value) {
      best_ = {value, v};
      found_ = true;
      power_ = power;
    }
  }
  double best() const noexcept { return best_.value; }

  // The winner's value is recomputed from the power form, so that |f(at)| is what is reported:
  // by Horner as BasicPolynomial evaluates it (`exact`: the same bits), or by the shorter chains.
  std::optional<PolynomialExtremum> result(bool exact = true) const noexcept {
    if (!found_) return std::nullopt;
    if (exact) return PolynomialExtremum{std::abs(value(best_.at)), best_.at};
    return PolynomialExtremum{power_ ? best_.value : std::abs(candidate(best_.at)), best_.at};
  }

  // Everything in [a, b] (f's coefficients there in c) that can beat the best; the ends' values
  // must have been considered by the caller.
  // root_checked: the caller knows the coefficients' bound beats the best; coefficient e at
  // c[e * stride].
  void run(double a, double b, const double* c, bool root_checked = false, int stride = 1) noexcept;

 private:
  // f(v) by Horner, as BasicPolynomial evaluates it (the reported value).
  double value(double v) const noexcept {
    double sum = f_[f_degree_];
    for (int e = f_degree_ - 1; e >= 0; --e) sum = sum * v + f_[e];
    return sum;
  }
  // p(v) of degree `degree` as E(v^2) + v O(v^2): two independent Horner chains of half the
  // length, so that the multiply-add latency (no FMA) is paid half as often.
  static double split_horner(const double* p, int degree, double v) noexcept {
    const double w = v * v;
    double even = 0.0, odd = 0.0;
    for (int e = degree - degree % 2; e >= 0; e -= 2) even = even * w + p[e];
    for (int e = degree - 1 + degree % 2; e >= 1; e -= 2) odd = odd * w + p[e];
    return even + v * odd;
  }
  double candidate(double v) const noexcept { return split_horner(f_, f_degree_, v); }
  // f' and f'' at once for Newton on f' (four independent chains).
  double slope(double v, double& second) const noexcept {
    const int dd = std::max(f_degree_ - 1, 0);
    second = split_horner(ddf_.data(), std::max(dd - 1, 0), v);
    return split_horner(df_, dd, v);
  }
  double newton(double lo, double hi, double sign_lo, double v) const noexcept;

  int n_;
  const double* f_;
  const double* df_;
  int f_degree_;
  Coefficients ddf_;  // the second derivative's power form
  PolynomialExtremum best_;
  bool found_ = false;
  bool power_ = false;  // best_.value is candidate(best_.at)
};

// Newton on f' in [lo, hi] (f' of sign `sign_lo` at lo, the other at hi), kept in the bracket.
// Quadratic convergence: after a step s below 1e-5 the point is within about K s^2 of the critical
// point (K = |f3 / (2 f2)|, f2 and f3 the second and third derivatives, about the degree on
// [-1, 1]), where |f| is below its maximum by |f2| K^2 s^4 / 2: for degree 16 and |f2| = 16^2 |f|,
// 2e-16 of |f|, i.e. within rounding.
double Search::newton(double lo, double hi, double sign_lo, double v) const noexcept {
  double second = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double value = slope(v, second);
    if (value == 0.0) break;
    if ((value < 0.0) == (sign_lo < 0.0))
      lo = v;
    else
      hi = v;
    double next = second != 0.0 ? v - value / second : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - v);
    v = next;
    if (step <= 1e-5) break;
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon()) break;
  }
  return v;
}

void Search::run(double a0, double b0, const double* c0, bool root_checked, int stride) noexcept {
  const int n = n_;
  if (n <= 1) return;  // a line is monotone
  std::array<Node, kMaxDepth + 2> stack;
  stack[0].a = a0;
  stack[0].b = b0;
  stack[0].depth = 0;
  for (int e = 0; e <= n; ++e) stack[0].c[static_cast<std::size_t>(e)] = c0[e * stride];
  int top = 1;
  while (top > 0) {
    const Node& node = stack[static_cast<std::size_t>(--top)];
    const double* c = node.c.data();
    if (node.depth > 0 || !root_checked) {  // the caller may have bounded the root already
      double bound = 0.0;
      for (int i = 0; i <= n; ++i) bound = std::max(bound, std::abs(c[i]));
      if (bound <= best_.value) continue;  // nothing here can beat what we have
    }
    // The derivative's coefficients are n (c_{i+1} - c_i) / (b - a): their sign changes bound its
    // roots (Descartes). A zero counts as positive, which can only add changes: never too few.
    std::array<double, kTerms> d;  // d[0 .. n - 1] written below
    double scale = 0.0;
    for (int i = 0; i < n; ++i) {
      d[static_cast<std::size_t>(i)] = c[i + 1] - c[i];
      scale = std::max(scale, std::abs(d[static_cast<std::size_t>(i)]));
    }
    int changes = 0;
    for (int i = 0; i + 1 < n; ++i)
      changes += std::signbit(d[static_cast<std::size_t>(i)]) != std::signbit(d[static_cast<std::size_t>(i + 1)]);
    if (changes == 0) continue;  // monotone: its ends were considered
    // Ends whose derivative is at rounding level decide nothing: split instead of trusting a sign.
    const double noise = 1e-12 * scale;
    const double d0 = d[0], d1 = d[static_cast<std::size_t>(n - 1)];
    if (changes == 1 && std::abs(d0) > noise && std::abs(d1) > noise && (d0 < 0.0) != (d1 < 0.0)) {
      // Exactly one critical point inside: Newton from where the derivative's control polygon
      // crosses zero (its coefficient i sits at a + (b - a) i / (n - 1)), close to the root.
      int i = 0;
      while (std::signbit(d[static_cast<std::size_t>(i)]) == std::signbit(d[static_cast<std::size_t>(i + 1)])) ++i;
      const double di = d[static_cast<std::size_t>(i)], dj = d[static_cast<std::size_t>(i + 1)];
      const double w = (i + (di != dj ? di / (di - dj) : 0.5)) / (n - 1);
      const double v = newton(node.a, node.b, d0, node.a + (node.b - node.a) * std::clamp(w, 0.0, 1.0));
      consider(v, candidate(v), true);
      continue;
    }
    const double mid = 0.5 * (node.a + node.b);
    if (node.depth >= kMaxDepth) {
      consider(mid, candidate(mid), true);
      continue;
    }
    // de Casteljau at the midpoint, into the two children's slots: the left half's coefficients
    // are each row's first entry, the right half's each row's last (the node's slot is the left
    // child's, so work on a copy).
    const double a = node.a, bb = node.b;
    const int depth = node.depth + 1;
    Coefficients row = node.c;
    Node& left = stack[static_cast<std::size_t>(top)];
    Node& right = stack[static_cast<std::size_t>(top + 1)];
    left.c[0] = row[0];
    right.c[static_cast<std::size_t>(n)] = row[static_cast<std::size_t>(n)];
    for (int r = 1; r <= n; ++r) {
      for (int i = 0; i <= n - r; ++i)
        row[static_cast<std::size_t>(i)] =
            0.5 * (row[static_cast<std::size_t>(i)] + row[static_cast<std::size_t>(i + 1)]);
      left.c[static_cast<std::size_t>(r)] = row[0];
      right.c[static_cast<std::size_t>(n - r)] = row[static_cast<std::size_t>(n - r)];
    }
    consider(mid, row[0]);
    left.a = a;
    left.b = mid;
    right.a = mid;
    right.b = bb;
    left.depth = right.depth = depth;
    top += 2;
  }
}

}  // namespace

std::optional<PolynomialExtremum> bernstein_max_abs(const double* b, int n, const WidePolynomial& f,
                                                    const WidePolynomial& df, double floor) noexcept {
  Coefficients power{}, slope{};
  for (int e = 0; e <= f.degree(); ++e) power[static_cast<std::size_t>(e)] = f.coefficient(e);
  for (int e = 0; e <= df.degree(); ++e) slope[static_cast<std::size_t>(e)] = df.coefficient(e);
  Search search(n, power.data(), slope.data(), std::max(f.degree(), df.degree() + 1), floor);
  search.consider(-1.0, b[0]);
  search.consider(1.0, b[n]);
  if (n <= 1) return search.result();
  // A good first value makes the bound prune early: f where the control polygon peaks.
  int peak = 0;
  for (int i = 1; i <= n; ++i)
    if (std::abs(b[i]) > std::abs(b[peak])) peak = i;
  if (peak != 0 && peak != n) {
    const double v = -1.0 + 2.0 * peak / n;
    search.consider(v, f(v));
  }
  search.run(-1.0, 1.0, b);
  return search.result();
}

namespace {

template <int Parts>
void search_parts(Search& search, const double* c, const double* bounds, int n) noexcept {
  static constexpr auto kEnds = [] {
    std::array<double, Parts + 1> ends{};
    for (int s = 0; s <= Parts; ++s) ends[static_cast<std::size_t>(s)] = s == Parts ? 1.0 : -1.0 + 2.0 * s / Parts;
    return ends;
  }();
  auto left_end = [](int s) { return kEnds[static_cast<std::size_t>(s)]; };
  // Every part's ends are values of f: the first lower bound, for free (the largest, found without
  // branches, is the only one that counts).
  int at = 0;
  double top = std::abs(c[0]);
  for (int s = 1; s < Parts; ++s) {
    const double m = std::abs(c[s]);
    const bool larger = m > top;
    top = larger ? m : top;
    at = larger ? s : at;
  }
  search.consider(left_end(at), top);
  search.consider(1.0, c[n * Parts + Parts - 1]);
  if (n <= 1) return;
  double bound[Parts];
  for (int t = 0; t < Parts; ++t) bound[t] = bounds[t];
  // The most promising part first: its maximum then prunes the others.
  for (;;) {
    int s = 0;
    for (int t = 1; t < Parts; ++t)
      if (bound[t] > bound[s]) s = t;
    if (!(bound[s] > search.best())) break;
    bound[s] = 0.0;
    search.run(left_end(s), left_end(s + 1), c + s, true, Parts);
  }
}

}  // namespace

std::optional<PolynomialExtremum> bernstein_max_abs_split(const double* c, const double* bound, int n, int parts,
                                                          const double* f, const double* df, double floor) noexcept {
  Search search(n, f, df, n, floor);
  switch (parts) {
    case 1: search_parts<1>(search, c, bound, n); break;
    case 2: search_parts<2>(search, c, bound, n); break;
    case 4: search_parts<4>(search, c, bound, n); break;
    case 8: search_parts<8>(search, c, bound, n); break;
    default: {
      // Any other count: as many single-part searches, sharing the best.
      for (int s = 0; s < parts; ++s) {
        Coefficients local{};
        for (int e = 0; e <= n; ++e) local[static_cast<std::size_t>(e)] = c[e * parts + s];
        const double a = s == 0 ? -1.0 : -1.0 + 2.0 * s / parts,
                     b = s + 1 == parts ? 1.0 : -1.0 + 2.0 * (s + 1) / parts;
        search.consider(a, local[0]);
        search.consider(b, local[static_cast<std::size_t>(n)]);
      }
      for (int s = 0; s < parts; ++s) {
        Coefficients local{};
        for (int e = 0; e <= n; ++e) local[static_cast<std::size_t>(e)] = c[e * parts + s];
        const double a = s == 0 ? -1.0 : -1.0 + 2.0 * s / parts,
                     b = s + 1 == parts ? 1.0 : -1.0 + 2.0 * (s + 1) / parts;
        search.run(a, b, local.data());
      }
    }
  }
  return search.result(false);
}

// The tables' linear combination, compiled for several instruction sets like the batched
// kinematics (support/vector_versions.hpp); instruction_set() picks the version.

namespace {

// out[e][s] = sum_r weight[r] table[e][r][s], the rows summed in order. The parts are held in
// vectors of Width lanes (GCC's vector extension; Width what the target has), so each
// coefficient's sums stay in registers.
template <int Parts, int Width>
[[gnu::always_inline]] inline void combine_parts(const double* table, int entries, int rows, const double* weight,
                                                 double* out, double* bound) noexcept {
  using Lanes [[gnu::vector_size(Width * sizeof(double))]] = double;
  using Bits [[gnu::vector_size(Width * sizeof(double))]] = long long;
  constexpr int kVectors = Parts / Width;
  Lanes largest[kVectors] = {};
  for (int e = 0; e < entries; ++e) {
    const double* t = table + static_cast<std::ptrdiff_t>(e) * rows * Parts;
    Lanes sum[kVectors];
    for (int v = 0; v < kVectors; ++v) {
      Lanes row;
      __builtin_memcpy(&row, t + v * Width, sizeof row);
      sum[v] = weight[0] * row;
    }
#pragma GCC unroll 4
    for (int r = 1; r < rows; ++r) {
      const double w = weight[r];
      for (int v = 0; v < kVectors; ++v) {
        Lanes row;
        __builtin_memcpy(&row, t + r * Parts + v * Width, sizeof row);
        sum[v] += w * row;
      }
    }
    for (int v = 0; v < kVectors; ++v) {
      __builtin_memcpy(out + e * Parts + v * Width, &sum[v], sizeof sum[v]);
      // The parts' bounds on the way: |sum| (the sign bit cleared), then the lane-wise maximum.
      const Lanes magnitude = reinterpret_cast<Lanes>(reinterpret_cast<Bits>(sum[v]) & (Bits{} + 0x7fffffffffffffffLL));
      const Bits larger = magnitude > largest[v];
      largest[v] = larger ? magnitude : largest[v];
    }
  }
  for (int v = 0; v < kVectors; ++v) __builtin_memcpy(bound + v * Width, &largest[v], sizeof largest[v]);
}

// The derivative's coefficients on the parts, n (c_{e+1} - c_e) / h with h = 2 / parts, and their
// bounds, in the same vectors.
template <int Parts, int Width>
[[gnu::always_inline]] inline void derivative_parts(const double* c, int n, double* out, double* bound) noexcept {
  using Lanes [[gnu::vector_size(Width * sizeof(double))]] = double;
  using Bits [[gnu::vector_size(Width * sizeof(double))]] = long long;
  constexpr int kVectors = Parts / Width;
  const double factor = n * (0.5 * Parts);
  Lanes largest[kVectors] = {};
  for (int e = 0; e < n; ++e)
    for (int v = 0; v < kVectors; ++v) {
      Lanes lo, hi;
      __builtin_memcpy(&lo, c + e * Parts + v * Width, sizeof lo);
      __builtin_memcpy(&hi, c + (e + 1) * Parts + v * Width, sizeof hi);
      const Lanes d = factor * (hi - lo);
      __builtin_memcpy(out + e * Parts + v * Width, &d, sizeof d);
      const Lanes magnitude = reinterpret_cast<Lanes>(reinterpret_cast<Bits>(d) & (Bits{} + 0x7fffffffffffffffLL));
      const Bits larger = magnitude > largest[v];
      largest[v] = larger ? magnitude : largest[v];
    }
  for (int v = 0; v < kVectors; ++v) __builtin_memcpy(bound + v * Width, &largest[v], sizeof largest[v]);
}

template <int Width>
[[gnu::always_inline]] inline void derivative_body(const double* c, int n, int parts, double* out,
                                                   double* bound) noexcept {
  if (parts == kMaxBernsteinParts) return derivative_parts<kMaxBernsteinParts, Width>(c, n, out, bound);
  if (parts == 2) return derivative_parts<2, 2>(c, n, out, bound);
  const double factor = n * (0.5 * parts);
  for (int s = 0; s < parts; ++s) bound[s] = 0.0;
  for (int e = 0; e < n; ++e)
    for (int s = 0; s < parts; ++s) {
      out[e * parts + s] = factor * (c[(e + 1) * parts + s] - c[e * parts + s]);
      bound[s] = std::max(bound[s], std::abs(out[e * parts + s]));
    }
}

template <int Width>
[[gnu::always_inline]] inline void combine_body(const double* table, int entries, int rows, int parts,
                                                const double* weight, double* out, double* bound) noexcept {
  static_assert(kMaxBernsteinParts % Width == 0);
  if (parts == kMaxBernsteinParts)
    return combine_parts<kMaxBernsteinParts, Width>(table, entries, rows, weight, out, bound);
  if (parts == 2) return combine_parts<2, 2>(table, entries, rows, weight, out, bound);
  if (parts == 4) return combine_parts<4, (Width < 4 ? Width : 4)>(table, entries, rows, weight, out, bound);
  if (parts == 2 * kMaxBernsteinParts)
    return combine_parts<2 * kMaxBernsteinParts, Width>(table, entries, rows, weight, out, bound);
  for (int s = 0; s < parts; ++s) bound[s] = 0.0;
  for (int e = 0; e < entries; ++e)
    for (int s = 0; s < parts; ++s) {
      const double* t = table + static_cast<std::ptrdiff_t>(e) * rows * parts + s;
      double sum = weight[0] * t[0];
      for (int r = 1; r < rows; ++r) sum += weight[r] * t[r * parts];
      out[e * parts + s] = sum;
      bound[s] = std::max(bound[s], std::abs(sum));
    }
}

using Combine = void (*)(const double*, int, int, int, const double*, double*, double*) noexcept;
using Derivative = void (*)(const double*, int, int, double*, double*) noexcept;

void derivative_baseline(const double* c, int n, int parts, double* out, double* bound) noexcept {
  derivative_body<2>(c, n, parts, out, bound);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void derivative_avx2(const double* c, int n, int parts, double* out,
                                                               double* bound) noexcept {
  derivative_body<4>(c, n, parts, out, bound);
}
__attribute__((target("arch=x86-64-v4"))) void derivative_avx512(const double* c, int n, int parts, double* out,
                                                                 double* bound) noexcept {
  derivative_body<8>(c, n, parts, out, bound);
}
#endif

Derivative derivative_version() { return SEXTIC_PICK_VERSION(derivative); }

void combine_baseline(const double* table, int entries, int rows, int parts, const double* weight, double* out,
                      double* bound) noexcept {
  combine_body<2>(table, entries, rows, parts, weight, out, bound);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void combine_avx2(const double* table, int entries, int rows, int parts,
                                                            const double* weight, double* out, double* bound) noexcept {
  combine_body<4>(table, entries, rows, parts, weight, out, bound);
}
__attribute__((target("arch=x86-64-v4"))) void combine_avx512(const double* table, int entries, int rows, int parts,
                                                              const double* weight, double* out,
                                                              double* bound) noexcept {
  combine_body<8>(table, entries, rows, parts, weight, out, bound);
}
#endif

Combine combine_version() { return SEXTIC_PICK_VERSION(combine); }

}  // namespace

void bernstein_derivative_parts(const double* c, int n, int parts, double* out, double* bound) {
  static const Derivative version = derivative_version();
  version(c, n, parts, out, bound);
}

void bernstein_combine(const double* table, int entries, int rows, int parts, const double* weight, double* out,
                       double* bound) {
  static const Combine version = combine_version();
  version(table, entries, rows, parts, weight, out, bound);
}

}  // namespace sextic
