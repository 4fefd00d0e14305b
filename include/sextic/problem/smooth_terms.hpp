#pragma once
// The smooth side of a problem, for gradient-based forms (sextic/forms/penalty_form.hpp,
// sample_constraints_form.hpp): a smoothed cost with its gradient, and the problem's constraints at
// their finest grain, as two kinds of smooth terms:
//   separations  d_i(x) >= 0  (a signed distance, say)             with a dense gradient,
//   limits       q_i(x) <= L_i (a quantity and its limit, L_i > 0)  with a sparse gradient.
// One pass computes them all and hands each to a sink as it goes, so a form keeps only what it
// needs. Limits come in blocks (the limits that depend on the same variables), in the order the
// problem computes them; indices say where each term sits in the full list (separations first).

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace sextic {

struct LimitTerm {
  std::size_t index = 0;                   // separation_count() + position among the limits
  double value = 0.0;                      // q_i(x)
  double limit = 1.0;                      // L_i
  std::span<const std::size_t> variables;  // the variables q_i depends on ...
  std::span<const double> derivatives;     // ... and dq_i/dx there
};

class SmoothTermsSink {
 public:
  virtual ~SmoothTermsSink() = default;
  // gradient: dimension() values of dd/dx, or null when term gradients were not asked for.
  virtual void separation(std::size_t index, double distance, const double* gradient) = 0;
  virtual void limits(std::span<const LimitTerm> block) = 0;
};

struct SmoothTermsRequest {
  // One smoothing width per smoothed part of the cost, in the problem's units (smoothing_names()).
  std::span<const double> smoothing;
  // The cost's gradient is added here as the pass goes (so a form may share the array with its own
  // terms); empty: not wanted.
  std::span<double> cost_gradient;
  bool term_gradients = false;
  // Separations that provably exceed this may be left out (the sink is not called for them).
  double skip_separations_above = std::numeric_limits<double>::infinity();
};

class SmoothTerms {
 public:
  virtual ~SmoothTerms() = default;
  virtual std::size_t separation_count() const noexcept = 0;
  virtual std::size_t limit_count() const noexcept = 0;
  // What each smoothing width applies to, with its unit, and the widths a form uses unless told.
  virtual std::vector<std::string> smoothing_names() const = 0;
  virtual std::vector<double> default_smoothing() const = 0;
  // Returns the smoothed cost. Thread-safe.
  virtual double smooth_terms(std::span<const double> x, const SmoothTermsRequest& request,
                              SmoothTermsSink& sink) const = 0;
};

}  // namespace sextic
