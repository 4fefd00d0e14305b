#include "sextic/optimizers/nlopt_optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <optional>
#include <set>

#include "local_search.hpp"
#include "sextic/forms/constrained_form.hpp"
#include "sextic/forms/penalty_form.hpp"

namespace sextic {
namespace {

const std::set<std::string> kConstrained{"GN_ORIG_DIRECT", "GN_ORIG_DIRECT_L", "GN_ISRES", "GN_AGS",    "LN_COBYLA",
                                         "LD_MMA",         "LD_CCSAQ",         "LD_SLSQP", "LN_AUGLAG", "LD_AUGLAG",
                                         "LN_AUGLAG_EQ",   "LD_AUGLAG_EQ",     "AUGLAG",   "AUGLAG_EQ"};
const std::set<std::string> kNeedsLocal{"G_MLSL", "G_MLSL_LDS", "AUGLAG", "AUGLAG_EQ"};
const std::set<std::string> kAcceptsLocal{"G_MLSL",    "G_MLSL_LDS", "AUGLAG",       "AUGLAG_EQ",
                                          "GN_MLSL",   "GD_MLSL",    "GN_MLSL_LDS",  "GD_MLSL_LDS",
                                          "LN_AUGLAG", "LD_AUGLAG",  "LN_AUGLAG_EQ", "LD_AUGLAG_EQ"};

bool derivative_prefix(const std::string& name) { return name.size() > 2 && name[1] == 'D' && name[2] == '_'; }

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

StopCause stop_cause(nlopt_result result) {
  switch (result) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return StopCause::converged;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED: return StopCause::iteration_limit;
    case NLOPT_FORCED_STOP: return StopCause::other;  // asked by the objective: its budget says why
    default: return StopCause::failed;
  }
}

nlopt_algorithm algorithm_id(const std::string& name) {
  (void)nlopt_traits(name);  // throws on an unknown name
  return nlopt_algorithm_from_string(name.c_str());
}

// Everything the C callbacks need; exceptions are caught here and rethrown after nlopt_optimize.
struct Context {
  Objective* objective = nullptr;
  nlopt_opt opt = nullptr;
  detail::UnitBox* box = nullptr;
  ProblemForm form = ProblemForm::fitness;
  ConstrainedForm* constrained = nullptr;
  PenaltyForm* penalty = nullptr;
  std::vector<double> g, gradient;
  // The constrained form computes objective and constraints together; NLopt asks for them in
  // separate calls at the same point, so the last point's values are kept.
  std::vector<double> cached_u, cached_constraints;
  double cached_value = 0.0;
  // NLopt counts every call against maxeval; a call at the point just evaluated is not a new
  // evaluation. Counted to tell "budget spent" from "the solver keeps asking for the same point".
  std::int64_t repeated_calls = 0;
  std::exception_ptr error;

  bool stop_now() {
    if (!objective->done()) return false;
    nlopt_force_stop(opt);
    return true;
  }
  void compute_constrained(const double* u) {
    const std::size_t n = box->size();
    if (cached_u.size() == n && std::equal(cached_u.begin(), cached_u.end(), u)) return;
    if (objective->remaining() <= 0) {  // past the budget: NLopt is stopped at the next call
      cached_constraints.assign(objective->problem().constraint_count(), 0.0);
      cached_value = HUGE_VAL;
      return;
    }
    box->to_problem(u, g);
    cached_constraints.resize(constrained->constraint_count());
    cached_value = constrained->evaluate(g, cached_constraints);
    cached_u.assign(u, u + n);
  }
};

double objective_callback(unsigned n, const double* u, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  try {
    if (c.stop_now()) return HUGE_VAL;
    switch (c.form) {
      case ProblemForm::fitness: c.box->to_problem(u, c.g); return (*c.objective)(c.g);
      case ProblemForm::constrained:
        if (c.cached_u.size() == n && std::equal(c.cached_u.begin(), c.cached_u.end(), u)) ++c.repeated_calls;
        c.compute_constrained(u);
        return c.cached_value;
      case ProblemForm::penalty: {
        c.box->to_problem(u, c.g);
        c.gradient.assign(n, 0.0);
        const double value = c.penalty->value(c.g, grad ? std::span<double>(c.gradient) : std::span<double>());
        if (grad)
          for (unsigned j = 0; j < n; ++j) grad[j] = c.gradient[j] * c.box->range(j);  // dG/du = range
        return value;
      }
    }
  } catch (...) {
    c.error = std::current_exception();
    nlopt_force_stop(c.opt);
  }
  return HUGE_VAL;
}

void constraint_callback(unsigned m, double* result, unsigned, const double* u, double*, void* data) {
  auto& c = *static_cast<Context*>(data);
  try {
    if (c.stop_now()) {
      std::fill(result, result + m, 0.0);
      return;
    }
    c.compute_constrained(u);
    std::copy(c.cached_constraints.begin(), c.cached_constraints.end(), result);
  } catch (...) {
    c.error = std::current_exception();
    nlopt_force_stop(c.opt);
  }
}

struct OptHandle {
  nlopt_opt opt;
  explicit OptHandle(nlopt_opt o) : opt(o) {}
  ~OptHandle() { nlopt_destroy(opt); }
  OptHandle(const OptHandle&) = delete;
  OptHandle& operator=(const OptHandle&) = delete;
};

}  // namespace

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> names;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a)
    names.emplace_back(nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a)));
  return names;
}

NloptAlgorithmTraits nlopt_traits(const std::string& name) {
  const auto names = nlopt_algorithm_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError(
        {}, "optimizer.options.algorithm",
        "unknown NLopt algorithm '" + name + "'" + did_you_mean(name, names) + "; NLopt's are: " + join(names));
  NloptAlgorithmTraits t;
  t.uses_gradient = derivative_prefix(name);
  t.takes_constraints = kConstrained.count(name) > 0;
  t.needs_local = kNeedsLocal.count(name) > 0;
  t.accepts_local = kAcceptsLocal.count(name) > 0;
  t.takes_bounds = name != "LN_NEWUOA";  // NEWUOA is unconstrained; LN_NEWUOA_BOUND takes bounds
  return t;
}

ProblemForm nlopt_form(const std::string& algorithm, const std::string& local, const std::string& requested) {
  const NloptAlgorithmTraits t = nlopt_traits(algorithm);
  if (!t.takes_bounds)
    throw InputError({}, "optimizer.options.algorithm",
                     algorithm + " ignores bounds, and G must stay within them; use LN_NEWUOA_BOUND or LN_BOBYQA");
  if (t.needs_local && local.empty())
    throw InputError({}, "optimizer.options.local_algorithm",
                     algorithm + " needs a local algorithm, e.g. LN_COBYLA or LD_LBFGS");
  if (!local.empty() && !t.accepts_local)
    throw InputError({}, "optimizer.options.local_algorithm",
                     algorithm + " takes no local algorithm (MLSL and AUGLAG variants do)");
  const bool gradient = t.uses_gradient || (!local.empty() && nlopt_traits(local).uses_gradient);
  std::vector<std::string> constraint_capable;
  for (const auto& n : nlopt_algorithm_names())
    if (kConstrained.count(n) && !derivative_prefix(n)) constraint_capable.push_back(n);
  if (requested == "auto") {
    if (gradient) return ProblemForm::penalty;
    return t.takes_constraints ? ProblemForm::constrained : ProblemForm::fitness;
  }
  if (requested == "penalty") return ProblemForm::penalty;
  if (requested == "fitness") {
    if (gradient)
      throw InputError({}, "optimizer.options.form",
                       algorithm + " needs gradients and the paper's fitness has none; use form: penalty (or auto)");
    return ProblemForm::fitness;
  }
  if (!t.takes_constraints || gradient)
    throw InputError({}, "optimizer.options.form",
                     algorithm +
                         " cannot take the constrained form (inequality constraints without gradients); "
                         "algorithms that can: " +
                         join(constraint_capable));
  return ProblemForm::constrained;
}

namespace {
// nlopt_form with the error moved to where the user wrote the option it names.
ProblemForm located_form(const Options& o) {
  try {
    return nlopt_form(o.text("algorithm"), o.text("local_algorithm"), o.text("form"));
  } catch (const InputError& e) {
    const std::string option = e.field().substr(e.field().rfind('.') + 1);
    SourceLocation where = o.where(option);
    if (where.file.empty()) where = o.where("algorithm");
    throw InputError(where, e.field(), e.message());
  }
}
}  // namespace

const SettingsTable<NloptSettings>& NloptOptimizer::settings_table() {
  static const SettingsTable<NloptSettings> table = [] {
    using S = NloptSettings;
    SettingsTable<S> t;
    t.text("algorithm", &S::algorithm,
           "NLopt algorithm name, e.g. GN_CRS2_LM, GN_ISRES, LN_COBYLA, LD_SLSQP, G_MLSL_LDS")
        .text("form", &S::form, "problem form: auto (from the algorithm), fitness, constrained, penalty",
              {"auto", "fitness", "constrained", "penalty"})
        .text("local_algorithm", &S::local_algorithm, "for MLSL and AUGLAG: the local algorithm's NLopt name")
        .integer("population", &S::population, "population for CRS2, ISRES, ESCH, MLSL (0: NLopt's default)", 0, 1e7)
        .integer("max_evaluations", &S::max_evaluations,
                 "evaluations at most when no budget is set (NLopt needs a stopping rule); set explicitly, it caps a "
                 "budget too",
                 1, 1e12)
        .real("xtol_rel", &S::xtol_rel, "relative tolerance on the (unit-box) variables; 0: off", 0, 1)
        .real("ftol_rel", &S::ftol_rel, "relative tolerance on the objective; 0: off", 0, 1)
        .real("initial_step", &S::initial_step,
              "initial step in the unit box for derivative-free algorithms; 0: NLopt's", 0, 1)
        .real("constraint_tolerance", &S::constraint_tolerance, "tolerance of the inequality constraints", 0, 1)
        .extra(detail::start_options())
        .extra(penalty_options());
    return t;
  }();
  return table;
}

NloptOptimizer::NloptOptimizer(Options options)
    : options_(std::move(options)),
      settings_(settings_table().read(options_)),
      form_(located_form(options_)),
      explicit_cap_(!options_.where("max_evaluations").file.empty()) {}

StopReason NloptOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  // NLopt's generator is per thread: seed it in the thread that optimizes.
  nlopt_srand(static_cast<unsigned long>(seed));
  Random random(seed);
  detail::UnitBox box(objective);
  const unsigned n = static_cast<unsigned>(objective.dimension());
  std::vector<double> g = detail::start_point(objective, options_, random);

  auto run_once = [&](const PenaltySettings& penalty, std::vector<double>& x) -> StopReason {
    const NloptSettings& s = settings_;
    OptHandle handle(nlopt_create(algorithm_id(s.algorithm), n));
    nlopt_opt opt = handle.opt;
    Context context;
    context.objective = &objective;
    context.opt = opt;
    context.box = &box;
    context.form = form_;
    ConstrainedForm constrained(objective);
    context.constrained = &constrained;
    std::optional<PenaltyForm> penalty_form;
    if (form_ == ProblemForm::penalty) penalty_form.emplace(objective, penalty);
    context.penalty = penalty_form ? &*penalty_form : nullptr;
    const std::vector<double> zeros(n, 0.0), ones(n, 1.0);
    nlopt_set_lower_bounds(opt, zeros.data());
    nlopt_set_upper_bounds(opt, ones.data());
    nlopt_set_min_objective(opt, objective_callback, &context);
    const std::size_t m = objective.problem().constraint_count();
    std::vector<double> tolerances(m, s.constraint_tolerance);
    if (form_ == ProblemForm::constrained)
      nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(m), constraint_callback, &context, tolerances.data());
    // NLopt's own cap is a stopping rule for runs without a budget; it may not shorten a budget the
    // user or the suite set, unless the user set the cap too.
    std::int64_t cap = objective.remaining();
    if (!objective.has_budget() || explicit_cap_) cap = std::min<std::int64_t>(cap, s.max_evaluations);
    // Objective stops the run at its budget; NLopt's maxeval only needs to fit in an int.
    nlopt_set_maxeval(opt, static_cast<int>(std::min<std::int64_t>(cap, 2'000'000'000)));
    if (s.xtol_rel > 0) nlopt_set_xtol_rel(opt, s.xtol_rel);
    if (s.ftol_rel > 0) nlopt_set_ftol_rel(opt, s.ftol_rel);
    if (s.population > 0) nlopt_set_population(opt, static_cast<unsigned>(s.population));
    if (s.initial_step > 0) nlopt_set_initial_step1(opt, s.initial_step);
    OptHandle local_handle(nullptr);
    if (!s.local_algorithm.empty()) {
      local_handle.opt = nlopt_create(algorithm_id(s.local_algorithm), n);
      if (s.xtol_rel > 0)
        nlopt_set_xtol_rel(local_handle.opt, s.xtol_rel);
      else
        nlopt_set_xtol_rel(local_handle.opt, 1e-6);
      nlopt_set_local_optimizer(opt, local_handle.opt);
    }
    std::vector<double> u = box.to_unit(x);
    double value = 0.0;
    const nlopt_result result = nlopt_optimize(opt, u.data(), &value);
    if (context.error) std::rethrow_exception(context.error);
    if (result == NLOPT_INVALID_ARGS)
      throw InputError({}, "optimizer.options.algorithm",
                       "NLopt rejected " + s.algorithm + " for this problem (not built into this NLopt, or unsuited)");
    box.to_problem(u.data(), x);
    if (result == NLOPT_MAXEVAL_REACHED && context.repeated_calls > 0 && !objective.done()) {
      // NLopt's count ran out on calls at points already evaluated (COBYLA does this once its trust
      // region has shrunk to nothing): converged, not out of budget.
      return {StopCause::converged, "stalled: " + s.algorithm + " asked " + std::to_string(context.repeated_calls) +
                                        " times for the point it had just evaluated (converged)"};
    }
    return {stop_cause(result), lower(nlopt_result_to_string(result))};
  };

  if (form_ != ProblemForm::penalty) return run_once(PenaltySettings{}, g);
  return penalty_continuation(objective, continuation_settings(options_), penalty_settings(options_), g, run_once);
}

OptimizerEntry NloptOptimizer::registry_entry() {
  OptimizerEntry entry;
  entry.name = "nlopt";
  entry.description = "any NLopt algorithm by its NLopt name (option algorithm); the problem form follows from it";
  entry.options = settings_table().specs();
  entry.make = [](const Options& o) { return std::make_unique<NloptOptimizer>(o); };
  return entry;
}

OptimizerEntry NloptOptimizer::short_entry(const std::string& name, const std::string& algorithm,
                                           const std::string& description, const std::vector<std::string>& options) {
  OptimizerEntry entry;
  entry.name = name;
  entry.description = description;
  // Only the options this algorithm uses, as `nlopt` declares them.
  for (const OptionSpec& spec : settings_table().specs())
    if (std::find(options.begin(), options.end(), spec.name) != options.end()) entry.options.push_back(spec);
  entry.make = [algorithm](const Options& o) {
    // The same solver as `nlopt`, with its algorithm fixed; the options set are passed on with
    // where the user set them.
    RawOptions raw{{"algorithm", RawOption{algorithm, {}}}};
    for (const auto& [key, value] : o.values()) raw[key] = RawOption{to_string(value), o.where(key)};
    return std::make_unique<NloptOptimizer>(Options::resolve(settings_table().specs(), raw, "optimizer.options"));
  };
  return entry;
}

std::vector<OptimizerEntry> NloptOptimizer::short_entries() {
  std::vector<OptimizerEntry> entries;
  // Population methods on the fitness (crs2) and on the constrained form (isres): no start point, no
  // local algorithm, no penalty form.
  const std::vector<std::string> global{"population", "max_evaluations", "xtol_rel", "ftol_rel"};
  std::vector<std::string> constrained = global;
  constrained.push_back("constraint_tolerance");
  entries.push_back(
      short_entry("crs2", "GN_CRS2_LM",
                  "NLopt's controlled random search with local mutation (GN_CRS2_LM) on the paper's fitness", global));
  entries.push_back(short_entry(
      "isres", "GN_ISRES", "NLopt's improved stochastic ranking evolution strategy (GN_ISRES) on the constrained form",
      constrained));
  entries.back().traits.constrained = true;
  return entries;
}

}  // namespace sextic
