#pragma once
// One optimizer interface for every back end: a solver minimizes an Objective (objective.hpp) and
// says why it stopped. Solvers are created by name from the OptimizerRegistry with typed options;
// an entry declares what the solver is (OptimizerTraits) so that callers never compare names.
// Running one on a trajectory problem and evaluating its result: run.hpp.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sextic/optimizers/objective.hpp"
#include "sextic/optimizers/stop_reason.hpp"
#include "sextic/support/options.hpp"
#include "sextic/support/registry.hpp"

namespace sextic {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Minimizes the objective until its own rule or the objective's budget stops it; returns why it
  // stopped, with the detail in its own words (e.g. {iteration_limit, "generations"}). When the
  // budget stopped it, the budget's reason is reported instead. The objective keeps the best point.
  virtual StopReason minimize(Objective& objective, std::uint64_t seed) = 0;
  // Settings the solver resolved itself (a form chosen by `auto`, the stages of a chain), for the
  // result: they replace the options of the same name in result.json.
  virtual std::map<std::string, OptionValue> resolved_options() const { return {}; }
  // Files of its own for the run's output folder (name -> content), e.g. a multi-objective
  // solver's pareto.csv.
  virtual std::map<std::string, std::string> output_files() const { return {}; }
};

// What a solver is, declared by its registry entry (as pagmo's algorithms and OMPL's planners
// declare theirs), so that schedulers, checks and listings ask the entry, never compare its name.
struct OptimizerTraits {
  bool runs_others = false;      // runs other registered optimizers (a chain's stages)
  bool gradient_based = false;   // uses the problem's smooth terms and their gradients
  bool constrained = false;      // uses the problem's constraints (its constrained or per-sample form)
  bool multi_objective = false;  // optimizes the problem's objectives together (a Pareto front)
  // Not thread-safe: its runs take a process-wide lock (Ipopt 3.11's MUMPS), so schedulers should
  // not start two at once: the second would only wait.
  bool serialized = false;
};

// Every member has a default, so that an entry can be written with designated initializers,
// naming only what it sets ({.name = ..., .description = ..., .options = ..., .make = ...}).
struct OptimizerEntry {
  std::string name{};
  std::string description{};
  std::vector<OptionSpec> options{};
  std::function<std::unique_ptr<Optimizer>(const Options&)> make{};
  // Options whose names start with this prefix are passed through unchecked (e.g. "ipopt.").
  std::string passthrough_prefix{};
  OptimizerTraits traits{};
  // With traits.runs_others: the optimizers a run with these options runs (a chain's stages).
  std::function<std::vector<std::string>(const RawOptions&)> inner_optimizers{};

  // The options resolved against the entry's own (defaults filled in, every value checked, the
  // passthrough ones kept aside); InputError at `field` (e.g. "optimizer.options").
  Options resolve(const RawOptions& raw, const std::string& field) const;
  // The solver with these options, checked as a run would check them; InputError at `field`.
  std::unique_ptr<Optimizer> build(const RawOptions& raw, const std::string& field) const {
    return make(resolve(raw, field));
  }
};

class OptimizerRegistry final : public NamedRegistry<OptimizerEntry> {
 public:
  static OptimizerRegistry& instance();

 private:
  OptimizerRegistry();
};

// The registered entry of `name`; InputError at `where` and `field` naming the valid ones otherwise.
const OptimizerEntry& find_optimizer(const std::string& name, const SourceLocation& where,
                                     const std::string& field = "optimizer.name");

// Whether runs of `optimizer` with `options` take a process-wide lock: the entry's own
// traits.serialized, or that of any optimizer it runs (a chain with an Ipopt stage). False for an
// unknown name.
bool runs_serialized(const std::string& optimizer, const RawOptions& options);

// For solvers outside the library: `static const bool registered = sextic::register_optimizer({...});`
bool register_optimizer(OptimizerEntry entry);

}  // namespace sextic
