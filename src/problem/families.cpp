// The richer trajectory families: polynomial (Legendre) and clamped quintic B-spline, in normalized
// time (sextic/problem/parameterization.hpp, docs/problem.md "Trajectory families").

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "problem/bernstein.hpp"
#include "sextic/support/input_limits.hpp"
#include "sextic/problem/parameterization.hpp"
#include "support/safeguarded_newton.hpp"

namespace sextic {
namespace {

constexpr int kWideTerms = WidePolynomial::kMaxDegree + 1;
constexpr int kSplineDegree = 5;  // quintic: the jerk is continuous, C^4 at simple knots

// p(u) written in v where u = center + half v.
WidePolynomial in_local(const std::array<double, kWideTerms>& a, int degree, double center, double half) {
  // Horner with polynomials: p = (...(a_d (c + h v) + a_{d-1}) (c + h v) + ...).
  std::array<double, kWideTerms> r{};
  for (int i = degree; i >= 0; --i) {
    std::array<double, kWideTerms> next{};
    for (int k = 0; k < kWideTerms; ++k) {
      if (r[static_cast<std::size_t>(k)] == 0.0) continue;
      next[static_cast<std::size_t>(k)] += center * r[static_cast<std::size_t>(k)];
      if (k + 1 < kWideTerms) next[static_cast<std::size_t>(k + 1)] += half * r[static_cast<std::size_t>(k)];
    }
    next[0] += a[static_cast<std::size_t>(i)];
    r = next;
  }
  return WidePolynomial::from_coefficients(r.data(), kWideTerms);
}

WidePolynomial times(const WidePolynomial& p, const WidePolynomial& q) {
  std::array<double, kWideTerms> r{};
  for (int i = 0; i <= p.degree(); ++i)
    for (int k = 0; k <= q.degree(); ++k)
      if (i + k < kWideTerms) r[static_cast<std::size_t>(i + k)] += p.coefficient(i) * q.coefficient(k);
  return WidePolynomial::from_coefficients(r.data(), kWideTerms);
}

// Cox-de Boor: every degree-p B-spline basis function of the knot vector at u (inside a piece).
std::vector<double> bspline_basis(const std::vector<double>& knots, int p, double u) {
  const std::size_t count = knots.size() - static_cast<std::size_t>(p) - 1;
  std::vector<double> n(knots.size() - 1, 0.0);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) n[i] = knots[i] <= u && u < knots[i + 1] ? 1.0 : 0.0;
  for (int d = 1; d <= p; ++d)
    for (std::size_t i = 0; i + static_cast<std::size_t>(d) + 1 < knots.size(); ++i) {
      const std::size_t e = i + static_cast<std::size_t>(d);
      double v = 0.0;
      if (knots[e] > knots[i]) v += (u - knots[i]) / (knots[e] - knots[i]) * n[i];
      if (knots[e + 1] > knots[i + 1]) v += (knots[e + 1] - u) / (knots[e + 1] - knots[i + 1]) * n[i + 1];
      n[i] = v;
    }
  n.resize(count);
  return n;
}

}  // namespace

JointMaxima PiecewiseParameterization::joint_maxima(std::span<const double> x, std::size_t j, bool jerk) const {
  const double T = duration(x);
  const int parts = bernstein_parts_;
  // The table rows' weights: D for s, then joint j's coefficients (the start angle drops out of
  // every derivative).
  std::array<double, kWideTerms + 1> weight{};
  weight[0] = goal_[j] - start_[j];
  for (std::size_t i = 0; i < k_; ++i) weight[i + 1] = x[j * k_ + i];
  const std::size_t rows = k_ + 1;
  JointMaxima best;
  for (std::size_t p = 0; p + 1 < breaks_.size(); ++p) {
    // The first four derivatives' power forms (for Newton and the values): the velocity's from its
    // table (the coefficients are the lanes), the others by differentiation.
    constexpr int kLanes = 2 * kMaxBernsteinParts;
    static_assert(kLanes >= kWideTerms - 1);
    std::array<double, 4 * kLanes> power;
    std::array<double, kLanes> unused;
    bernstein_combine(power_tables_[p].data(), 1, static_cast<int>(rows), kLanes, weight.data(), power.data(),
                      unused.data());
    for (int o = 1; o < 4; ++o) {
      for (int e = 1; e < kLanes; ++e)
        power[static_cast<std::size_t>(o * kLanes + e - 1)] = e * power[static_cast<std::size_t>((o - 1) * kLanes + e)];
      power[static_cast<std::size_t>(o * kLanes + kLanes - 1)] = 0.0;
    }

    const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
    const double rate = 1.0 / (half * T);  // dv/dt
    double scale = 1.0;
    std::array<std::array<double, kWideTerms * kMaxBernsteinParts>, 3> coefficients;
    for (int order = 1; order <= (jerk ? 3 : 2); ++order) {
      scale *= rate;
      // The derivative's Bernstein coefficients on every part: one multiply-add per table entry
      // and row, a loop over contiguous entries that vectorizes.
      // (the jerk's by differences from the acceleration's, one level: see bernstein.hpp)
      const int degree = bernstein_degree_ - order;
      std::array<double, kMaxBernsteinParts> bound;
      if (order < 3)
        bernstein_combine(bernstein_tables_[p * 2 + static_cast<std::size_t>(order - 1)].data(), degree + 1,
                          static_cast<int>(rows), parts, weight.data(), coefficients[order - 1].data(), bound.data());
      else
        bernstein_derivative_parts(coefficients[1].data(), degree + 1, parts, coefficients[2].data(), bound.data());
      const double* c = coefficients[static_cast<std::size_t>(order - 1)].data();
      PolynomialExtremum& out = order == 1 ? best.velocity : order == 2 ? best.acceleration : best.jerk;
      const double* f = &power[static_cast<std::size_t>(order - 1) * kLanes];
      const auto m = bernstein_max_abs_split(c, bound.data(), degree, parts, f, f + kLanes, out.value / scale);
      if (m) out = {m->value * scale, (center + half * m->at) * T};
    }
  }
  return best;
}

PiecewiseParameterization::PiecewiseParameterization(const TrajectoryFamily& family, std::span<const double> start,
                                                     std::span<const double> goal, double duration_min,
                                                     double duration_max, std::size_t samples)
    : Parameterization(start, goal, samples),
      k_(family.coefficients),
      duration_min_(duration_min),
      duration_max_(duration_max) {
  if (k_ < 1) throw std::invalid_argument("a trajectory family needs at least one free coefficient per joint");
  if (!(duration_min > 0.0) || !(duration_max >= duration_min))
    throw std::invalid_argument("the duration range must be positive and ordered");
  if (family.kind == FamilyKind::polynomial) {
    // q = q0 + D s(u) + (v^2 - 1)^3 sum_i c_i P_i(v), v = 2u - 1 in [-1, 1]. Shifted Legendre
    // polynomials: orthogonal on [0, 1], bounded by 1, with small coefficients in v, so the
    // coefficients are near-independent and none needs a scale of its own (monomials t^i would be
    // ill-conditioned: t^7 and t^8 look alike on [0, T]).
    if (k_ + 5 > static_cast<std::size_t>(WidePolynomial::kMaxDegree))
      throw std::invalid_argument("at most " + std::to_string(WidePolynomial::kMaxDegree - 5) +
                                  " free coefficients per joint for the polynomial family");
    breaks_ = {0.0, 1.0};
    std::array<double, kWideTerms> s{};
    s[3] = 10.0;
    s[4] = -15.0;
    s[5] = 6.0;
    fixed_.push_back(in_local(s, 5, 0.5, 0.5));
    const WidePolynomial bump{-1.0, 0.0, 3.0, 0.0, -3.0, 0.0, 1.0};  // (v^2 - 1)^3
    std::vector<WidePolynomial> legendre{WidePolynomial{1.0}, WidePolynomial{0.0, 1.0}};
    for (std::size_t i = 1; legendre.size() < k_; ++i) {
      // (i + 1) P_{i+1} = (2i + 1) v P_i - i P_{i-1}
      std::array<double, kWideTerms> c{};
      const WidePolynomial &p = legendre[i], &q = legendre[i - 1];
      const double di = static_cast<double>(i);
      for (int e = 0; e <= p.degree(); ++e) c[static_cast<std::size_t>(e + 1)] += (2.0 * di + 1.0) * p.coefficient(e);
      for (int e = 0; e <= q.degree(); ++e) c[static_cast<std::size_t>(e)] -= di * q.coefficient(e);
      for (double& x : c) x /= di + 1.0;
      legendre.push_back(WidePolynomial::from_coefficients(c.data(), kWideTerms));
    }
    basis_pieces_.emplace_back();
    for (std::size_t i = 0; i < k_; ++i) basis_pieces_[0].push_back(times(bump, legendre[i]));
  } else {
    // A clamped quintic B-spline with m + 6 control points and m uniform interior knots (m + 1
    // pieces): the first three control points are the start angle, the last three the goal (zero
    // velocity and acceleration at both ends); control point 3 + i is q0 + D xi_i + x_i, with xi_i
    // its Greville abscissa, so x = 0 is a smooth S-curve from start to goal and x_i is in radians.
    const std::size_t m = k_, controls = m + 6;
    std::vector<double> knots;
    for (int i = 0; i <= kSplineDegree; ++i) knots.push_back(0.0);
    for (std::size_t i = 1; i <= m; ++i) knots.push_back(static_cast<double>(i) / static_cast<double>(m + 1));
    for (int i = 0; i <= kSplineDegree; ++i) knots.push_back(1.0);
    std::vector<double> greville(controls);
    for (std::size_t i = 0; i < controls; ++i) {
      double sum = 0.0;
      for (int e = 1; e <= kSplineDegree; ++e) sum += knots[i + static_cast<std::size_t>(e)];
      greville[i] = sum / kSplineDegree;
    }
    for (std::size_t p = 0; p <= m; ++p) breaks_.push_back(static_cast<double>(p) / static_cast<double>(m + 1));
    breaks_.push_back(1.0);
    // Each piece's basis functions are quintics: interpolate them at six Chebyshev nodes in v.
    constexpr int nodes = kSplineDegree + 1;
    Eigen::Matrix<double, nodes, nodes> vandermonde;
    std::array<double, nodes> v{};
    for (int a = 0; a < nodes; ++a) {
      v[static_cast<std::size_t>(a)] = std::cos(M_PI * (2.0 * a + 1.0) / (2.0 * nodes));
      for (int e = 0; e < nodes; ++e) vandermonde(a, e) = std::pow(v[static_cast<std::size_t>(a)], e);
    }
    const auto solver = vandermonde.colPivHouseholderQr();
    for (std::size_t p = 0; p + 1 < breaks_.size(); ++p) {
      const double center = 0.5 * (breaks_[p] + breaks_[p + 1]), half = 0.5 * (breaks_[p + 1] - breaks_[p]);
      Eigen::Matrix<double, nodes, Eigen::Dynamic> values(nodes, static_cast<Eigen::Index>(controls));
      for (int a = 0; a < nodes; ++a) {
        const std::vector<double> n =
            bspline_basis(knots, kSplineDegree, center + half * v[static_cast<std::size_t>(a)]);
        for (std::size_t i = 0; i < controls; ++i) values(a, static_cast<Eigen::Index>(i)) = n[i];
      }
      const Eigen::MatrixXd coefficients = solver.solve(values);
      auto column = [&](std::size_t i) {
        std::array<double, kWideTerms> c{};
        for (int e = 0; e < nodes; ++e) c[static_cast<std::size_t>(e)] = coefficients(e, static_cast<Eigen::Index>(i));
        return c;
      };
      std::array<double, kWideTerms> fixed{};
      for (std::size_t i = 0; i < controls; ++i) {
        const double weight = i < 3 ? 0.0 : i + 3 >= controls ? 1.0 : greville[i];
        const auto c = column(i);
        for (int e = 0; e < nodes; ++e) fixed[static_cast<std::size_t>(e)] += weight * c[static_cast<std::size_t>(e)];
      }
      fixed_.push_back(WidePolynomial::from_coefficients(fixed.data(), nodes));
      basis_pieces_.emplace_back();
      for (std::size_t i = 0; i < m; ++i) {
        const auto c = column(3 + i);
        basis_pieces_.back().push_back(WidePolynomial::from_coefficients(c.data(), nodes));
      }
    }
  }
  // The tables at the samples, from the same pieces the maxima use.
  const std::size_t n = samples;
  fixed_samples_.resize(n);
  basis_.resize(n * k_);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = fractions_[k];
    const std::size_t p = piece_at(u);
    const double v =
        std::clamp((u - 0.5 * (breaks_[p] + breaks_[p + 1])) / (0.5 * (breaks_[p + 1] - breaks_[p])), -1.0, 1.0);
    fixed_samples_[k] = fixed_[p](v);
    for (std::size_t i = 0; i < k_; ++i) basis_[k * k_ + i] = basis_pieces_[p][i](v);
  }
  // Pin the ends exactly: the end conditions hold to the bit at the first and last samples.
  fixed_samples_.front() = 0.0;
  fixed_samples_.back() = 1.0;
  for (std::size_t i = 0; i < k_; ++i) basis_[i] = basis_[(n - 1) * k_ + i] = 0.0;
  // The same pieces in the Bernstein basis, for the maxima (problem/bernstein.hpp).
  for (const auto& piece : basis_pieces_)
    for (const WidePolynomial& b : piece) bernstein_degree_ = std::max(bernstein_degree_, b.degree());
  for (const WidePolynomial& f : fixed_) bernstein_degree_ = std::max(bernstein_degree_, f.degree());
  // The polynomial family (degree 6 and up) has several critical points per piece: cut it into 8
  // parts up front. A quintic B-spline piece has few: 2 parts (callgrind on BM_ExactMaxima_Family:
  // 8 would cost m = 8 a fifth more, 2 would cost k = 1 a third more).
  bernstein_parts_ = bernstein_degree_ >= 6 ? kMaxBernsteinParts : 2;
  const int parts = bernstein_parts_;
  for (std::size_t p = 0; p < fixed_.size(); ++p) {
    std::vector<WidePolynomial> rows{fixed_[p]};
    rows.insert(rows.end(), basis_pieces_[p].begin(), basis_pieces_[p].end());
    constexpr std::size_t kLanes = 2 * kMaxBernsteinParts;
    std::vector<double>& power = power_tables_.emplace_back(rows.size() * kLanes, 0.0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const WidePolynomial q = rows[r].derivative();
      for (int e = 0; e <= q.degree(); ++e) power[r * kLanes + static_cast<std::size_t>(e)] = q.coefficient(e);
    }
    for (int order = 1; order <= 2; ++order) {
      const int degree = bernstein_degree_ - order;
      const std::size_t size = static_cast<std::size_t>((degree + 1) * parts);
      std::vector<double>& table = bernstein_tables_.emplace_back(rows.size() * size, 0.0);
      for (std::size_t r = 0; r < rows.size(); ++r) {
        WidePolynomial q = rows[r];
        for (int o = 0; o < order; ++o) q = q.derivative();
        for (int s = 0; s < parts; ++s) {
          const double a = s == 0 ? -1.0 : -1.0 + 2.0 * s / parts,
                       b = s + 1 == parts ? 1.0 : -1.0 + 2.0 * (s + 1) / parts;
          std::array<double, kWideTerms> coefficients{};
          to_bernstein(q, std::max(degree, 0), a, b, coefficients.data());
          for (int e = 0; e <= degree; ++e)
            table[(static_cast<std::size_t>(e) * rows.size() + r) * static_cast<std::size_t>(parts) +
                  static_cast<std::size_t>(s)] = coefficients[static_cast<std::size_t>(e)];
        }
      }
    }
  }
  // The angles' own table (order 0), with the constant row last: start - centre is its weight.
  for (std::size_t p = 0; p < fixed_.size(); ++p) {
    std::vector<WidePolynomial> rows{fixed_[p]};
    rows.insert(rows.end(), basis_pieces_[p].begin(), basis_pieces_[p].end());
    rows.push_back(WidePolynomial{1.0});
    const int degree = bernstein_degree_;
    const std::size_t size = static_cast<std::size_t>((degree + 1) * parts);
    std::vector<double>& table = position_tables_.emplace_back(rows.size() * size, 0.0);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (int s = 0; s < parts; ++s) {
        const double a = s == 0 ? -1.0 : -1.0 + 2.0 * s / parts,
                     b = s + 1 == parts ? 1.0 : -1.0 + 2.0 * (s + 1) / parts;
        std::array<double, kWideTerms> coefficients{};
        to_bernstein(rows[r], degree, a, b, coefficients.data());
        for (int e = 0; e <= degree; ++e)
          table[(static_cast<std::size_t>(e) * rows.size() + r) * static_cast<std::size_t>(parts) +
                static_cast<std::size_t>(s)] = coefficients[static_cast<std::size_t>(e)];
      }
  }
  basis_peak_ = 0.0;
  for (const auto& piece : basis_pieces_)
    for (const WidePolynomial& b : piece) basis_peak_ = std::max(basis_peak_, b.max_abs(-1.0, 1.0).value);
}

std::size_t PiecewiseParameterization::piece_at(double u) const noexcept {
  const auto it = std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, u);
  return static_cast<std::size_t>(it - breaks_.begin()) - 1;
}

void PiecewiseParameterization::check(std::span<const double> x) const {
  if (x.size() != dimension())
    throw std::invalid_argument("expected " + std::to_string(dimension()) + " parameters, got " +
                                std::to_string(x.size()));
  for (std::size_t j = 0; j < joints(); ++j)
    for (std::size_t i = 0; i < k_; ++i) {
      const double c = x[j * k_ + i];
      const std::string name = "coefficient " + std::to_string(i + 1) + " of joint " + std::to_string(j + 1);
      if (!std::isfinite(c)) throw std::invalid_argument(name + " is not a finite number");
      // As for the sextic's G: past 1e4 rad (sextic/support/input_limits.hpp) no physical angle.
      if (!(std::abs(c) * basis_peak_ <= kMaxJointAngle))
        throw std::invalid_argument(name + " is too large: it adds more than 1e4 rad to the joint angle");
    }
  if (free_duration()) {
    const double T = x[x.size() - 1];
    if (!std::isfinite(T) || !(T > 0.0))
      throw std::invalid_argument("the duration (last parameter) must be a positive number, got " + std::to_string(T));
  }
}

void PiecewiseParameterization::sample_block(std::span<const double> x, std::size_t first, std::size_t count,
                                             JointBatch& q) const {
  q.samples = count;
  for (std::size_t j = 0; j < joints(); ++j) {
    const double q0 = start_[j], d = goal_[j] - start_[j];
    const double* c = &x[j * k_];
    double* row = q.q[j];
    for (std::size_t s = 0; s < count; ++s) {
      const std::size_t k = first + s;
      const double* b = &basis_[k * k_];
      double sum = 0.0;
      for (std::size_t i = 0; i < k_; ++i) sum += c[i] * b[i];
      row[s] = q0 + d * fixed_samples_[k] + sum;
    }
    for (std::size_t s = count; s < kBatchSamples; ++s) row[s] = row[count - 1];  // finite filler
  }
}

WidePolynomial PiecewiseParameterization::piece(std::span<const double> x, std::size_t j, std::size_t p) const {
  std::array<double, kWideTerms> c{};
  const double d = goal_[j] - start_[j];
  const WidePolynomial& f = fixed_[p];
  for (int e = 0; e <= f.degree(); ++e) c[static_cast<std::size_t>(e)] = d * f.coefficient(e);
  c[0] += start_[j];
  for (std::size_t i = 0; i < k_; ++i) {
    const double xi = x[j * k_ + i];
    if (xi == 0.0) continue;
    const WidePolynomial& b = basis_pieces_[p][i];
    for (int e = 0; e <= b.degree(); ++e) c[static_cast<std::size_t>(e)] += xi * b.coefficient(e);
  }
  return WidePolynomial::from_coefficients(c.data(), kWideTerms);
}

PolynomialExtremum PiecewiseParameterization::maximum(std::span<const double> x, std::size_t j, int order) const {
  const double T = duration(x);
  PolynomialExtremum best{0.0, 0.0};
  for (std::size_t p = 0; p + 1 < breaks_.size(); ++p) {
    WidePolynomial d = piece(x, j, p);
    for (int o = 0; o < order; ++o) d = d.derivative();
    const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
    // d^o q / dt^o = (d^o q / dv^o) / (half T)^o
    const double scale = std::pow(1.0 / (half * T), order);
    const PolynomialExtremum m = d.max_abs(-1.0, 1.0);
    const double value = m.value * scale;
    if (value > best.value) best = {value, (center + half * m.at) * T};
  }
  return best;
}

PolynomialExtremum PiecewiseParameterization::max_position_deviation(std::span<const double> x, std::size_t j,
                                                                     double centre) const {
  const double T = duration(x);
  const int parts = bernstein_parts_, n = bernstein_degree_;
  // The ends exactly as given (the earlier wins a tie): the search below skips them.
  PolynomialExtremum best{std::abs(start_[j] - centre), 0.0};
  if (const double end = std::abs(goal_[j] - centre); end > best.value) best = {end, T};
  std::array<double, kWideTerms + 2> weight{};
  weight[0] = goal_[j] - start_[j];
  for (std::size_t i = 0; i < k_; ++i) weight[i + 1] = x[j * k_ + i];
  weight[k_ + 1] = start_[j] - centre;
  const int rows = static_cast<int>(k_ + 2);
  for (std::size_t p = 0; p + 1 < breaks_.size(); ++p) {
    std::array<double, kWideTerms * kMaxBernsteinParts> c;
    std::array<double, kMaxBernsteinParts> bound;
    bernstein_combine(position_tables_[p].data(), n + 1, rows, parts, weight.data(), c.data(), bound.data());
    // The power form of q - centre and its derivative, for the Newton steps and the values.
    const WidePolynomial q = piece(x, j, p);
    std::array<double, kWideTerms> f{}, df{};
    for (int e = 0; e <= q.degree(); ++e) f[static_cast<std::size_t>(e)] = q.coefficient(e);
    f[0] -= centre;
    for (int e = 1; e <= q.degree(); ++e) df[static_cast<std::size_t>(e - 1)] = e * q.coefficient(e);
    const auto m = bernstein_max_abs_split(c.data(), bound.data(), n, parts, f.data(), df.data(), best.value);
    if (!m) continue;
    // The motion's own ends were taken exactly above.
    if ((p == 0 && m->at == -1.0) || (p + 2 == breaks_.size() && m->at == 1.0)) continue;
    const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
    best = {m->value, (center + half * m->at) * T};
  }
  return best;
}

void PiecewiseParameterization::position_deviation_gradient(std::span<const double> x, std::size_t j, double centre,
                                                            const PolynomialExtremum& m, std::span<double> d,
                                                            double* d_duration) const {
  if (d_duration) *d_duration = 0.0;
  const double T = duration(x);
  std::fill(d.begin(), d.begin() + static_cast<long>(k_), 0.0);
  if (m.at <= 0.0 || m.at >= T) return;  // the ends do not move with x
  const double u = m.at / T;
  const std::size_t p = piece_at(u);
  const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
  const double v = std::clamp((u - center) / half, -1.0, 1.0);
  const double sign = piece(x, j, p)(v) - centre < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < k_; ++i) d[i] = sign * basis_pieces_[p][i](v);
}

void PiecewiseParameterization::maximum_gradient(std::span<const double> x, std::size_t j, int order,
                                                 const PolynomialExtremum& m, std::span<double> d,
                                                 double* d_duration) const {
  const double T = duration(x);
  const double u = m.at / T;
  const std::size_t p = piece_at(u);
  const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
  const double v = std::clamp((u - center) / half, -1.0, 1.0);
  const double scale = std::pow(1.0 / (half * T), order);
  WidePolynomial q = piece(x, j, p);
  for (int o = 0; o < order; ++o) q = q.derivative();
  const double sign = q(v) < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < k_; ++i) {
    WidePolynomial b = basis_pieces_[p][i];
    for (int o = 0; o < order; ++o) b = b.derivative();
    d[i] = sign * b(v) * scale;
  }
  // |q^(o)(t*)| = |g(u*)| / T^o with u* fixed (envelope theorem): d/dT = -o value / T.
  if (d_duration) *d_duration = free_duration() ? -static_cast<double>(order) * m.value / T : 0.0;
}

Trajectory PiecewiseParameterization::trajectory(std::span<const double> x) const {
  check(x);
  const double T = duration(x);
  std::vector<std::vector<MotionPiece>> pieces(joints());
  for (std::size_t j = 0; j < joints(); ++j)
    for (std::size_t p = 0; p + 1 < breaks_.size(); ++p) {
      MotionPiece m;
      m.begin = breaks_[p] * T;
      m.end = p + 2 == breaks_.size() ? T : breaks_[p + 1] * T;
      const double half = 0.5 * (breaks_[p + 1] - breaks_[p]), center = 0.5 * (breaks_[p] + breaks_[p + 1]);
      m.offset = center * T;
      m.scale = 1.0 / (half * T);
      m.position = piece(x, j, p);
      m.velocity = m.position.derivative();
      m.acceleration = m.velocity.derivative();
      m.jerk = m.acceleration.derivative();
      pieces[j].push_back(m);
    }
  return Trajectory(T, std::move(pieces));
}

}  // namespace sextic

#include "sextic/problem/scenario.hpp"
#include "sextic/problem/trajectory_family.hpp"

namespace sextic {
namespace {

// The largest counts are those the families' exact maxima are built and tested for
// (docs/problem.md): degree 6 + k for the polynomial, 32 control points for the B-spline.
constexpr FamilyInfo kFamilies[] = {
    {FamilyKind::sextic, "sextic", "", 1, false},
    {FamilyKind::polynomial, "polynomial", "free_coefficients", 11, true},
    {FamilyKind::bspline, "bspline", "control_points", 32, true},
};

}  // namespace

std::span<const FamilyInfo> trajectory_families() { return kFamilies; }

const FamilyInfo& family_info(FamilyKind kind) {
  for (const FamilyInfo& f : kFamilies)
    if (f.kind == kind) return f;
  throw std::logic_error("a trajectory family without a row in the table");
}

const FamilyInfo* find_family(std::string_view name) {
  for (const FamilyInfo& f : kFamilies)
    if (f.name == name) return &f;
  return nullptr;
}

std::string family_names() {
  std::string out;
  for (const FamilyInfo& f : kFamilies) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

std::unique_ptr<Parameterization> make_parameterization(const Scenario& s, std::vector<double> sextic_times) {
  switch (s.trajectory.kind) {
    case FamilyKind::sextic:
      return std::make_unique<SexticParameterization>(s.start, s.goal, s.duration, std::move(sextic_times));
    case FamilyKind::polynomial:
    case FamilyKind::bspline:
      return std::make_unique<PiecewiseParameterization>(s.trajectory, s.start, s.goal, s.duration, s.duration_max,
                                                         s.samples);
  }
  throw std::logic_error("a trajectory family without a parameterization");
}

}  // namespace sextic
