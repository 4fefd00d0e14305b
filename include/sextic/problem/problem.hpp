#pragma once
// What every solver sees of a problem: its primitives. A back end that needs another shape of the
// problem (one constraint vector per point, a smoothed penalty, many smooth constraints) asks a
// form adapter for it (sextic/forms/), and the adapter builds it from these primitives; adding a
// form changes no problem and no solver. The trajectory problem (trajectory_problem.hpp) is one
// Problem; tests use simple functions with known minima.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sextic {

class SmoothTerms;
class JointSpace;

// Capabilities are declared, as pagmo's problems declare get_nobj() and has_gradient(): a solver
// or form asks the problem what it offers (objective_count(), constraint_count() and
// has_constraint_jacobian(), smooth_side(), joint_space(), certified()) and never inspects its type.
class Problem {
 public:
  virtual ~Problem() = default;

  virtual std::size_t dimension() const noexcept = 0;
  virtual std::span<const double> lower() const noexcept = 0;
  virtual std::span<const double> upper() const noexcept = 0;

  // The black-box target, minimized: what population and derivative-free solvers optimize. May
  // exit early once the point is known to be infeasible. Thread-safe: populations are evaluated in
  // parallel.
  virtual double fitness(std::span<const double> x) const = 0;

  // The objective without its constraints, exactly (lower is better). Default: the fitness.
  virtual double cost(std::span<const double> x) const { return fitness(x); }

  // Constraints in one convention: c_i(x) <= 0 for every i is feasible. `constraints` fills c
  // (constraint_count() values) and, where has_constraint_jacobian() and `jacobian` is not empty,
  // the dense Jacobian dc_i/dx_j (row-major, count x dimension). It returns the cost at x and, when
  // `fitness` is given, the fitness of x: one pass for solvers that want all three.
  virtual std::size_t constraint_count() const noexcept { return 0; }
  virtual bool has_constraint_jacobian() const noexcept { return false; }
  virtual double constraints(std::span<const double> x, std::span<double> c, std::span<double> jacobian,
                             double* fitness) const;

  // Whether x satisfies every constraint of the problem. Default: every c_i(x) <= 0.
  virtual bool feasible(std::span<const double> x) const;

  // The objectives whose weighted sum is the cost, for multi-objective solvers (lower is better):
  // objective_count() values with their names (and units). Default: one, the cost.
  virtual std::size_t objective_count() const noexcept { return 1; }
  virtual std::vector<std::string> objective_names() const { return {"cost"}; }
  virtual void objectives(std::span<const double> x, std::span<double> out) const { out[0] = cost(x); }

  // The smooth side of the problem (its smoothed cost and smooth constraint terms with gradients),
  // for gradient-based forms; nullptr when it has none.
  virtual const SmoothTerms* smooth_side() const noexcept { return nullptr; }

  // Its joint space (poses, edges and the fit of a path back to a decision vector), for
  // sampling-based planners; nullptr when it has none (sextic/problem/joint_space.hpp).
  virtual const JointSpace* joint_space() const noexcept { return nullptr; }

  // Whether x is certified free of collision over the whole motion (continuous time), when the
  // problem can certify; nothing otherwise.
  virtual std::optional<bool> certified(std::span<const double> x) const {
    (void)x;
    return std::nullopt;
  }
};

// problem.smooth_side(), or std::logic_error: for the forms that cannot work without them.
const SmoothTerms& required_smooth_terms(const Problem& problem);

}  // namespace sextic
