#pragma once
// The maximum of |f| over [-1, 1] for the trajectory families' pieces, by Bernstein branch and
// bound: f's Bernstein coefficients bound it on an interval (convex hull), and their differences
// are f's derivative's, whose sign changes bound the derivative's roots there (Descartes' rule in
// the Bernstein basis). An interval whose bound cannot beat the best value found is dropped, one
// where f is monotone needs only its ends, one holding exactly one critical point gets a bracketed
// Newton on f'; the rest is split in two by de Casteljau. Most of [-1, 1] is dropped after a few
// splits, so only the roots that matter are refined (the derivative-root chain refined them all).

#include <optional>

#include "sextic/problem/polynomial.hpp"

namespace sextic {

// The Bernstein coefficients on v in [-1, 1], degree n >= p.degree() (n <= 16), into out[0..n].
void to_bernstein(const WidePolynomial& p, int n, double* out) noexcept;
// The same on a part [a, b] of [-1, 1].
void to_bernstein(const WidePolynomial& p, int n, double a, double b, double* out) noexcept;

// max |f(v)| over [-1, 1] and where, if it exceeds `floor` (else nullopt: a caller combining
// several pieces passes the best so far). `b` holds f's Bernstein coefficients on [-1, 1] (degree
// n <= 16); f and df are its power form and derivative, for the Newton steps and the final value.
std::optional<PolynomialExtremum> bernstein_max_abs(const double* b, int n, const WidePolynomial& f,
                                                    const WidePolynomial& df, double floor = 0.0) noexcept;

// The same with [-1, 1] cut into `parts` equal parts (1 <= parts <= kMaxBernsteinParts) and f's
// coefficients given on each: c[e * parts + s] is coefficient e on part s, bound[s] the largest
// |c[e * parts + s]| over e. A family computes these straight from tables (bernstein_combine), so
// the first split levels cost no de Casteljau and every part's end values seed the search; the
// most promising part is searched first.
constexpr int kMaxBernsteinParts = 8;
// f and df are f's power form and its derivative as coefficient arrays (increasing power) of degree
// n and n - 1 (zeros at the top allowed).
std::optional<PolynomialExtremum> bernstein_max_abs_split(const double* c, const double* bound, int n, int parts,
                                                          const double* f, const double* df,
                                                          double floor = 0.0) noexcept;

// The derivative's coefficients on the same parts from f's (degree n, layout as above; out has
// degree n - 1) and their bounds. Each difference loses at most a few ulps of f's coefficients, so
// one level keeps the bounds to ~1e-14 of f's size (two or three levels would not: the factor n
// parts / 2 grows the error at each).
void bernstein_derivative_parts(const double* c, int n, int parts, double* out, double* bound);

// The coefficients from a family's table: out[e * parts + s] = sum_r weight[r] table[(e * rows + r)
// * parts + s] for e < entries, r < rows (summed in order of r, the same bits on every machine),
// and bound[s] = max over e of |out[e * parts + s]|. Vectorized for the widest instruction set the
// machine has (sextic/support/instruction_set.hpp) when parts is 2, kMaxBernsteinParts or twice
// that (the last for power forms: a polynomial's coefficients as the lanes).
void bernstein_combine(const double* table, int entries, int rows, int parts, const double* weight, double* out,
                       double* bound);

}  // namespace sextic
