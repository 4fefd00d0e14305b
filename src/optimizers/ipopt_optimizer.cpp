#include "sextic/optimizers/ipopt_optimizer.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "local_search.hpp"
#include "sextic/forms/penalty_form.hpp"
#include "sextic/forms/sample_constraints_form.hpp"
#include "sextic/support/expression.hpp"

namespace sextic {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// MUMPS in Ipopt 3.11 keeps global state: one solve at a time in this process.
std::mutex& ipopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "solve_succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "solved_to_acceptable_level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible_problem_detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search_direction_becomes_too_small";
    case Ipopt::Diverging_Iterates: return "diverging_iterates";
    case Ipopt::User_Requested_Stop: return "user_requested_stop";
    case Ipopt::Feasible_Point_Found: return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum_iterations_exceeded";
    case Ipopt::Restoration_Failed: return "restoration_failed";
    case Ipopt::Error_In_Step_Computation: return "error_in_step_computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "maximum_cputime_exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "not_enough_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition: return "invalid_problem_definition";
    case Ipopt::Invalid_Option: return "invalid_option";
    case Ipopt::Invalid_Number_Detected: return "invalid_number_detected";
    case Ipopt::Unrecoverable_Exception: return "unrecoverable_exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "nonipopt_exception_thrown";
    case Ipopt::Insufficient_Memory: return "insufficient_memory";
    case Ipopt::Internal_Error: return "internal_error";
  }
  return "unknown_status";
}

StopCause stop_cause(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found: return StopCause::converged;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return StopCause::iteration_limit;
    case Ipopt::User_Requested_Stop: return StopCause::other;  // asked by the objective: its budget says why
    default: return StopCause::failed;
  }
}

// The problem for Ipopt in unit-box variables. Ipopt asks for f, its gradient, g and the Jacobian
// in separate calls at the same point; one evaluation computes them all and is kept.
class SexticNlp final : public Ipopt::TNLP {
 public:
  SexticNlp(Objective& objective, const detail::UnitBox& box, bool constraints, const PenaltySettings& penalty,
            std::vector<double> start)
      : objective_(objective), box_(box), start_(std::move(start)) {
    if (constraints)
      sampled_.emplace(objective, SampleConstraintSettings{penalty.margin, penalty.smoothing});
    else
      penalty_.emplace(objective, penalty);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(box_.size());
    m = sampled_ ? static_cast<Index>(sampled_->constraint_count()) : 0;
    nnz_jac_g = n * m;  // dense: every constraint depends on every joint's G
    nnz_h_lag = 0;      // limited-memory Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, 0.0);
    std::fill(x_u, x_u + n, 1.0);
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 2e19);  // Ipopt's +infinity
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    const std::vector<double> u = box_.to_unit(start_);
    std::copy(u.begin(), u.begin() + n, x);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    if (!compute(n, x)) return false;
    value = value_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!compute(n, x)) return false;
    for (Index j = 0; j < n; ++j)
      grad[j] = gradient_[static_cast<std::size_t>(j)] * box_.range(static_cast<std::size_t>(j));
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (!compute(n, x)) return false;
    std::copy(values_.begin(), values_.begin() + m, g);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (Index i = 0, k = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j, ++k) {
          rows[k] = i;
          cols[k] = j;
        }
      return true;
    }
    if (!compute(n, x)) return false;
    for (Index i = 0, k = 0; i < m; ++i)
      for (Index j = 0; j < n; ++j, ++k)
        values[k] = jacobian_[static_cast<std::size_t>(k)] * box_.range(static_cast<std::size_t>(j));
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return !objective_.done();  // false: Ipopt stops with User_Requested_Stop
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    box_.to_problem(x, solution_);
    solution_.resize(static_cast<std::size_t>(n));
  }

  const std::vector<double>& solution() const noexcept { return solution_; }
  std::exception_ptr error() const noexcept { return error_; }

 private:
  bool compute(Index n, const Number* x) {
    const std::size_t size = static_cast<std::size_t>(n);
    if (cached_.size() == size && std::equal(cached_.begin(), cached_.end(), x)) return true;
    if (objective_.done()) return false;
    try {
      box_.to_problem(x, g_);
      gradient_.assign(size, 0.0);
      if (sampled_) {
        const std::size_t m = sampled_->constraint_count();
        values_.resize(m);
        jacobian_.resize(m * size);
        value_ = sampled_->evaluate(g_, values_, jacobian_, gradient_);
      } else {
        value_ = penalty_->value(g_, gradient_);
      }
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
    cached_.assign(x, x + n);
    return true;
  }

  Objective& objective_;
  const detail::UnitBox& box_;
  std::optional<SampleConstraintsForm> sampled_;  // formulation: constraints
  std::optional<PenaltyForm> penalty_;            // formulation: penalty
  std::vector<double> start_;
  std::vector<double> cached_, g_, gradient_, values_, jacobian_, solution_;
  double value_ = 0.0;
  std::exception_ptr error_;
};

// Applies a pass-through option (ipopt.NAME = VALUE) with the type Ipopt expects.
void apply_ipopt_option(Ipopt::IpoptApplication& app, const std::string& name, const RawOption& raw) {
  auto& options = *app.Options();
  bool ok = false;
  double number = 0.0;
  bool is_number = true;
  try {
    number = evaluate_expression(raw.text);
  } catch (const std::invalid_argument&) {
    is_number = false;
  }
  if (is_number && number == std::floor(number) && std::abs(number) < 2e9)
    ok = options.SetIntegerValue(name, static_cast<Index>(number)) || options.SetNumericValue(name, number);
  else if (is_number)
    ok = options.SetNumericValue(name, number);
  else
    ok = options.SetStringValue(name, raw.text);
  if (!ok)
    throw InputError(raw.where, "optimizer.options.ipopt." + name,
                     "Ipopt does not accept this option or value '" + raw.text + "' (see Ipopt's option list)");
}

}  // namespace

const SettingsTable<IpoptSettings>& IpoptOptimizer::settings_table() {
  static const SettingsTable<IpoptSettings> table = [] {
    using S = IpoptSettings;
    SettingsTable<S> t;
    t.choice("formulation", &S::formulation,
             Choices<IpoptFormulation>{{"penalty", IpoptFormulation::penalty},
                                       {"constraints", IpoptFormulation::constraints}},
             "penalty: smoothed penalty with continuation; constraints: every sample's clearance and the limits as "
             "constraints")
        .integer("starts", &S::starts, "solves from different starts (the first from `start`, then random)", 1, 100000)
        .integer("max_iterations", &S::max_iterations, "Ipopt max_iter per solve", 0, 1e9)
        .real("tolerance", &S::tolerance, "Ipopt tol", 1e-14, 1)
        .integer("print_level", &S::print_level, "Ipopt print_level (0: quiet)", 0, 12)
        .extra(detail::start_options())
        .extra(penalty_options());
    return t;
  }();
  return table;
}

IpoptOptimizer::IpoptOptimizer(Options options)
    : options_(std::move(options)), settings_(settings_table().read(options_)) {}

StopReason IpoptOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  Random random(seed);
  const detail::UnitBox box(objective);
  const IpoptSettings& s = settings_;
  const bool constraints = s.formulation == IpoptFormulation::constraints;
  if (!PenaltyForm::available(objective.problem()))
    throw InputError({}, "optimizer", "Ipopt needs a problem with smooth terms (gradients); this one has none");

  auto solve = [&](const PenaltySettings& penalty, std::vector<double>& x) -> StopReason {
    const auto waiting_since = std::chrono::steady_clock::now();
    std::lock_guard lock(ipopt_mutex());
    objective.exclude_waiting(std::chrono::duration<double>(std::chrono::steady_clock::now() - waiting_since).count());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetIntegerValue("print_level", static_cast<Index>(s.print_level));
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("max_iter", static_cast<Index>(s.max_iterations));
    app->Options()->SetNumericValue("tol", s.tolerance);
    // A rejected pass-through option is reported as an InputError; keep Ipopt's own complaint off
    // the console (Initialize sets the console's level from print_level again).
    if (Ipopt::SmartPtr<Ipopt::Journal> console = app->Jnlst()->GetJournal("console"); Ipopt::IsValid(console))
      console->SetAllPrintLevels(Ipopt::J_NONE);
    for (const auto& [name, raw] : options_.extra()) apply_ipopt_option(*app, name, raw);
    if (app->Initialize() != Ipopt::Solve_Succeeded)
      throw InputError({}, "optimizer.options", "Ipopt could not be initialized with these options");
    Ipopt::SmartPtr<SexticNlp> nlp = new SexticNlp(objective, box, constraints, penalty, x);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    if (nlp->error()) std::rethrow_exception(nlp->error());
    if (status == Ipopt::Invalid_Option)
      throw InputError({}, "optimizer.options", "Ipopt rejected an option (ipopt.*)");
    if (!nlp->solution().empty()) x = nlp->solution();
    return {stop_cause(status), status_name(status)};
  };

  const std::int64_t starts = s.starts;
  StopReason reason;
  for (std::int64_t start = 0; start < starts && !objective.done(); ++start) {
    std::vector<double> x = start == 0 ? detail::start_point(objective, options_, random) : [&] {
      std::vector<double> g(objective.dimension());
      for (std::size_t j = 0; j < g.size(); ++j) g[j] = random.uniform(objective.lower()[j], objective.upper()[j]);
      return g;
    }();
    if (constraints) {
      reason = solve(penalty_settings(options_), x);
      (void)objective(x);  // judged by the exact evaluation
    } else {
      reason = penalty_continuation(objective, continuation_settings(options_), penalty_settings(options_), x, solve);
    }
  }
  if (starts > 1) return {reason.cause, "best of " + std::to_string(starts) + " starts, last: " + reason.name()};
  return reason;
}

OptimizerEntry IpoptOptimizer::registry_entry() {
  OptimizerEntry entry;
  entry.name = "ipopt";
  entry.traits.serialized = true;
  entry.traits.gradient_based = true;
  entry.description =
      "Ipopt on the smoothed penalty form with exact gradients (penalty continuation), "
      "or on per-sample constraints; any Ipopt option as ipopt.NAME";
  entry.options = settings_table().specs();
  entry.passthrough_prefix = "ipopt.";
  entry.make = [](const Options& o) { return std::make_unique<IpoptOptimizer>(o); };
  return entry;
}

}  // namespace sextic
