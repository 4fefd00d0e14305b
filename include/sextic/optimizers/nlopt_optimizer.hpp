#pragma once
// Every NLopt algorithm by its NLopt name (GN_CRS2_LM, GN_ISRES, LN_COBYLA, LD_SLSQP, ...). The
// problem form follows from the algorithm (form: auto): gradient-based algorithms (or MLSL/AUGLAG
// with a gradient-based local algorithm) minimize the smoothed penalty form with exact gradients,
// under penalty continuation; algorithms that take inequality constraints get the constrained
// form; the rest get the paper's fitness. Variables are scaled to the unit box.

#include <string>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/support/settings.hpp"

namespace sextic {

enum class ProblemForm { fitness, constrained, penalty };

struct NloptAlgorithmTraits {
  bool uses_gradient = false;      // the algorithm itself (or, for MLSL/AUGLAG, its local) needs gradients
  bool takes_constraints = false;  // nonlinear inequality constraints
  bool needs_local = false;        // must be given local_algorithm
  bool accepts_local = false;      // may be given local_algorithm
  bool takes_bounds = true;
};

// The algorithm's traits; throws InputError naming every algorithm when `name` is unknown.
NloptAlgorithmTraits nlopt_traits(const std::string& name);
std::vector<std::string> nlopt_algorithm_names();

// The form `requested` ("auto", "fitness", "constrained", "penalty") for the algorithm, or an
// InputError naming the algorithms that can take it.
ProblemForm nlopt_form(const std::string& algorithm, const std::string& local_algorithm, const std::string& requested);

// Every option of `nlopt` (the start point and penalty options are shared groups, declared with the
// local solvers' helpers); settings_table() declares them once.
struct NloptSettings {
  std::string algorithm = "GN_CRS2_LM";
  std::string form = "auto";  // resolved to a ProblemForm (with its checks) when the solver is built
  std::string local_algorithm;
  std::int64_t population = 0;
  std::int64_t max_evaluations = 2000;
  double xtol_rel = 0.0;
  double ftol_rel = 0.0;
  double initial_step = 0.0;
  double constraint_tolerance = 1e-6;
};

class NloptOptimizer final : public Optimizer {
 public:
  explicit NloptOptimizer(Options options);
  StopReason minimize(Objective& objective, std::uint64_t seed) override;
  ProblemForm form() const noexcept { return form_; }

  // Registry entries: `nlopt` (any algorithm), and `crs2`, `isres` with their algorithm fixed.
  static OptimizerEntry registry_entry();
  // `options`: the names of the options that apply to this algorithm (the others are not listed).
  static OptimizerEntry short_entry(const std::string& name, const std::string& algorithm,
                                    const std::string& description, const std::vector<std::string>& options);
  static const SettingsTable<NloptSettings>& settings_table();
  // `crs2` and `isres`.
  static std::vector<OptimizerEntry> short_entries();

 private:
  Options options_;  // for the shared start and penalty groups, and where the user set each option
  NloptSettings settings_;
  ProblemForm form_;
  bool explicit_cap_;  // max_evaluations set by the user: it caps a budget too
};

}  // namespace sextic
