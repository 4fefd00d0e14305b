// Solvers from Python: sextic.plan over every registered optimizer, the Objective as a Python
// solver sees it, and register_optimizer for solvers written in Python.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <optional>

#include "common.hpp"
#include "json_output.hpp"
#include "sextic/forms/constrained_form.hpp"
#include "sextic/forms/penalty_form.hpp"

namespace sextic::python {
namespace {

// The run's Objective, lent to a Python solver for the length of its minimize() call; using it
// afterwards (kept in a closure, say) raises instead of touching a finished run.
class ObjectiveHandle {
 public:
  explicit ObjectiveHandle(Objective& objective) : objective_(&objective) {}
  void release() noexcept { objective_ = nullptr; }
  Objective& get() const {
    if (!objective_)
      throw std::runtime_error("this objective belongs to a finished run (used after minimize() returned)");
    return *objective_;
  }

 private:
  Objective* objective_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// What a Python solver's minimize() returned, as a stop reason: None, a detail string (a cause's
// own name, e.g. "converged", is that cause), or a (cause, detail) pair.
StopReason stop_reason_from(const py::object& value) {
  static const std::map<std::string, StopCause> causes{{"iteration_limit", StopCause::iteration_limit},
                                                       {"converged", StopCause::converged},
                                                       {"failed", StopCause::failed},
                                                       {"other", StopCause::other}};
  if (value.is_none()) return {StopCause::other, "finished"};
  if (py::isinstance<py::str>(value)) {
    const std::string detail = value.cast<std::string>();
    const auto it = causes.find(detail);
    return {it == causes.end() ? StopCause::other : it->second, detail};
  }
  if (py::isinstance<py::tuple>(value) && py::len(value) == 2) {
    const std::string cause = py::str(value.cast<py::tuple>()[0]).cast<std::string>();
    const auto it = causes.find(cause);
    if (it == causes.end())
      throw py::value_error("minimize() returned the stop cause '" + cause +
                            "'; expected one of iteration_limit, converged, failed, other");
    return {it->second, py::str(value.cast<py::tuple>()[1]).cast<std::string>()};
  }
  throw py::type_error("minimize() must return None, a str or a (cause, detail) tuple");
}

// A solver written in Python: an instance of the registered class, made with the run's options.
class PythonOptimizer final : public Optimizer {
 public:
  explicit PythonOptimizer(py::object solver) : solver_(std::move(solver)) {}
  ~PythonOptimizer() override {
    py::gil_scoped_acquire gil;
    solver_ = py::object();
  }
  StopReason minimize(Objective& objective, std::uint64_t seed) override {
    py::gil_scoped_acquire gil;
    auto handle = std::make_shared<ObjectiveHandle>(objective);
    struct Release {
      ObjectiveHandle& h;
      ~Release() { h.release(); }
    } release{*handle};
    try {
      return stop_reason_from(solver_.attr("minimize")(handle, seed));
    } catch (py::error_already_set& e) {
      // Ctrl-C in the solver's own code is an interruption, as it is for a C++ solver: not a
      // failed run with "KeyboardInterrupt" as its error.
      if (!e.matches(PyExc_KeyboardInterrupt)) throw;
      set_pending_interrupt(std::move(e));
      throw RunInterrupted("interrupted (KeyboardInterrupt in a Python solver)");
    }
  }

 private:
  py::object solver_;
};

std::optional<py::error_already_set>& pending_interrupt_slot() {
  static auto* slot = new std::optional<py::error_already_set>;  // leaked: it may hold a Python object at exit
  return *slot;
}

}  // namespace

std::atomic<bool>* g_interrupt_stop = nullptr;  // read and written under the GIL

void set_interrupt_stop(std::atomic<bool>* stop) { g_interrupt_stop = stop; }

void set_pending_interrupt(py::error_already_set&& error) {
  pending_interrupt_slot().emplace(std::move(error));
  if (g_interrupt_stop) g_interrupt_stop->store(true);
}

std::optional<py::error_already_set> take_pending_interrupt() {
  std::optional<py::error_already_set> out;
  out.swap(pending_interrupt_slot());
  return out;
}

namespace {

// The classes registered from Python, by name. Leaked on purpose: the registry outlives the
// interpreter, and its entries must not release Python objects after it is gone.
struct PythonSolver {
  py::object* factory;
  std::vector<OptionSpec> options;
};
std::map<std::string, PythonSolver>& python_solvers() {
  static auto* map = new std::map<std::string, PythonSolver>;
  return *map;
}

OptionSpec option_spec(const std::string& name, const py::handle& declared) {
  OptionSpec spec;
  spec.name = name;
  py::object value = py::reinterpret_borrow<py::object>(declared);
  if (py::isinstance<py::tuple>(declared)) {
    const auto t = declared.cast<py::tuple>();
    if (t.size() != 2) throw py::value_error("option '" + name + "': expected a default or (default, description)");
    value = t[0];
    spec.description = py::str(t[1]).cast<std::string>();
  }
  if (py::isinstance<py::bool_>(value))
    spec.type = OptionType::boolean, spec.default_value = value.cast<bool>();
  else if (py::isinstance<py::int_>(value))
    spec.type = OptionType::integer, spec.default_value = value.cast<std::int64_t>();
  else if (py::isinstance<py::float_>(value))
    spec.type = OptionType::real, spec.default_value = value.cast<double>();
  else if (py::isinstance<py::str>(value))
    spec.type = OptionType::text, spec.default_value = value.cast<std::string>();
  else
    throw py::type_error("option '" + name + "': the default must be a bool, an int, a float or a str");
  return spec;
}

bool same_options(const std::vector<OptionSpec>& a, const std::vector<OptionSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].default_value != b[i].default_value ||
        a[i].description != b[i].description)
      return false;
  return true;
}

// A solver's name goes into suite files, -o options, labels and result folders: a letter, then
// letters, digits, '_' or '-', as the built-in names are.
void check_optimizer_name(const std::string& name) {
  // ASCII by code, not std::isalpha: Python sets the C library's locale, where 'é' may be a letter.
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  const auto word = [&](char c) { return letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-'; };
  const bool ok = !name.empty() && name.size() <= 64 && letter(name[0]) && std::all_of(name.begin(), name.end(), word);
  if (!ok)
    throw py::value_error("register_optimizer: name " + py::repr(py::str(name)).cast<std::string>() +
                          ": a solver's name is a letter followed by letters, digits, '_' or '-' (at most 64 "
                          "characters), as it goes into suite files, options and result folders");
}

void register_python_optimizer(const std::string& name, const py::object& factory, const py::object& options,
                               const std::string& description) {
  if (!py::hasattr(factory, "__call__")) throw py::type_error("solver must be a class (or a callable making a solver)");
  check_optimizer_name(name);
  std::vector<OptionSpec> specs;
  if (!options.is_none())
    for (const auto& [key, declared] : options.cast<py::dict>())
      specs.push_back(option_spec(py::str(key).cast<std::string>(), declared));
  auto& solvers = python_solvers();
  if (const auto it = solvers.find(name); it != solvers.end()) {
    // Registering again (a re-run notebook cell) replaces the class; the options are in the
    // registry already and must not change.
    if (!same_options(it->second.options, specs))
      throw py::value_error("optimizer '" + name + "' is registered with other options; use another name");
    *it->second.factory = factory;
    return;
  }
  if (OptimizerRegistry::instance().find(name)) throw py::value_error("optimizer '" + name + "' is registered already");
  OptimizerEntry entry;
  entry.name = name;
  entry.description = description;
  entry.options = specs;
  // Python code runs under the GIL: two such runs at once would take turns, and their wall times
  // would count the waiting. The bench starts one at a time (and other runs beside it).
  entry.traits.serialized = true;
  entry.make = [name](const Options& resolved) -> std::unique_ptr<Optimizer> {
    py::gil_scoped_acquire gil;
    py::dict kwargs;
    for (const auto& [key, value] : resolved.values()) kwargs[py::str(key)] = to_python(value);
    return std::make_unique<PythonOptimizer>((*python_solvers().at(name).factory)(**kwargs));
  };
  OptimizerRegistry::instance().add(std::move(entry));
  solvers.emplace(name, PythonSolver{new py::object(factory), specs});
}

// Between two Python checks of Ctrl-C, at most this long (the checks ride on the run's progress).
constexpr auto kSignalCheck = std::chrono::milliseconds(100);

// Lets Ctrl-C stop a run of a C++ solver that holds no GIL: at its progress reports, it takes the
// GIL now and then to let Python see pending signals, and stops the run when one raised.
class SignalObserver final : public Observer {
 public:
  void on_improvement(const HistoryPoint&) override { check(); }
  void on_generation(const GenerationRecord&) override { check(); }
  const std::atomic<bool>* flag() const noexcept { return &stop_; }
  std::optional<py::error_already_set>& error() noexcept { return error_; }

 private:
  void check() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < kSignalCheck || stop_) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_.emplace();
      stop_ = true;
    }
  }
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::atomic<bool> stop_{false};
  std::optional<py::error_already_set> error_;
};

py::dict plan(const ProblemHandle& handle, const std::optional<std::string>& optimizer, const py::object& options,
              std::uint64_t seed, std::optional<std::int64_t> max_evaluations, std::optional<double> max_seconds,
              std::optional<double> target, std::int64_t threads) {
  const TrajectoryProblem& problem = *handle.problem;
  const Scenario& scenario = problem.scenario();
  // The settings `sextic plan` makes of the same config and flags.
  RunSettings settings;
  settings.optimizer = scenario.optimizer.name;
  settings.options = scenario.optimizer.options;
  settings.where = scenario.optimizer.where;
  if (optimizer && *optimizer != scenario.optimizer.name) {
    settings.optimizer = *optimizer;  // the config's options belong to its own optimizer
    settings.options.clear();
    settings.where = SourceLocation{};
  }
  for (auto& [name, raw] : raw_options(options)) settings.options[name] = raw;
  settings.budget = scenario.budget;
  if (max_evaluations) settings.budget.max_evaluations = *max_evaluations;
  if (max_seconds) settings.budget.max_seconds = *max_seconds;
  if (target) settings.budget.target_fitness = *target;
  settings.seed = seed;
  settings.threads = thread_count(threads);
  if (const auto blocked = problem.endpoint_collision())
    throw InputError(blocked->field == "motion.start" ? scenario.start_where : scenario.goal_where, blocked->field,
                     blocked->message);
  SignalObserver signals;
  settings.observer = &signals;
  settings.stop = signals.flag();
  std::optional<OptimizerResult> result;
  take_pending_interrupt();  // none is left from an earlier call, which raised it
  try {
    py::gil_scoped_release release;
    result = run_optimizer(problem, settings);
  } catch (const RunInterrupted&) {
    if (auto interrupt = take_pending_interrupt()) throw *interrupt;
    throw;
  }
  if (signals.error()) throw *signals.error();  // KeyboardInterrupt, as Python code would raise
  nlohmann::json j = cli::to_json(*result, problem);
  if (!handle.config_path.empty()) j["config"] = {{"path", handle.config_path}};
  return to_python(j).cast<py::dict>();
}

py::array_t<double> evaluate_batch(ObjectiveHandle& handle, const DoubleArray& points) {
  Objective& objective = handle.get();
  const std::size_t n = objective.dimension();
  if (points.ndim() != 2 || static_cast<std::size_t>(points.shape(1)) != n)
    throw py::value_error("points: expected an (N, " + std::to_string(n) + ") array, one point per row");
  const std::size_t count = static_cast<std::size_t>(points.shape(0));
  std::vector<std::vector<double>> rows(count);
  for (std::size_t i = 0; i < count; ++i) rows[i].assign(points.data() + i * n, points.data() + (i + 1) * n);
  py::array_t<double> out(static_cast<py::ssize_t>(count));
  {
    py::gil_scoped_release release;
    objective.evaluate_batch(rows, {out.mutable_data(), count});
  }
  return out;
}

}  // namespace

void bind_solvers(py::module_& m) {
  py::class_<ObjectiveHandle, std::shared_ptr<ObjectiveHandle>>(m, "Objective", R"(What a solver sees of a run.

The Objective counts every evaluation, keeps the best point, records the best-so-far history and
enforces the budget, for built-in and Python solvers alike. Past the budget, evaluations return
+inf without evaluating; a solver should stop once done() is true.)")
      .def_property_readonly("dimension", [](const ObjectiveHandle& h) { return h.get().dimension(); })
      .def_property_readonly("lower", [](const ObjectiveHandle& h) { return to_array(h.get().lower()); })
      .def_property_readonly("upper", [](const ObjectiveHandle& h) { return to_array(h.get().upper()); })
      .def_property_readonly("bounds",
                             [](const ObjectiveHandle& h) {
                               py::list out;
                               for (std::size_t j = 0; j < h.get().dimension(); ++j)
                                 out.append(py::make_tuple(h.get().lower()[j], h.get().upper()[j]));
                               return out;
                             })
      .def_property_readonly(
          "threads", [](const ObjectiveHandle& h) { return h.get().pool().size(); },
          "Threads evaluate_batch spreads a batch over.")
      .def(
          "__call__",
          [](ObjectiveHandle& h, const DoubleArray& x) {
            Objective& objective = h.get();
            return objective(as_vector(x, objective.dimension(), "x"));
          },
          py::arg("x"), "The fitness of x, counted (+inf past the budget).")
      .def("evaluate_batch", &evaluate_batch, py::arg("points"),
           "The fitness of every row of an (N, n) array, in parallel without the GIL, recorded in row order; rows "
           "past the budget get +inf and are not evaluated.")
      .def(
          "feasible",
          [](ObjectiveHandle& h, const DoubleArray& x) {
            Objective& objective = h.get();
            return objective.feasible(as_vector(x, objective.dimension(), "x"));
          },
          py::arg("x"), "Whether x is feasible, counted as one evaluation (False past the budget).")
      .def(
          "constrained",
          [](ObjectiveHandle& h, const DoubleArray& x) {
            Objective& objective = h.get();
            const auto point = as_vector(x, objective.dimension(), "x");
            ConstrainedForm form(objective);
            py::array_t<double> c(static_cast<py::ssize_t>(form.constraint_count()));
            std::span<double> cs(c.mutable_data(), form.constraint_count());
            if (objective.remaining() <= 0) {
              std::fill(cs.begin(), cs.end(), kInf);
              return py::make_tuple(kInf, c);
            }
            const double cost = form.evaluate(point, cs);
            return py::make_tuple(cost, c);
          },
          py::arg("x"), "The constrained form (cost, c), c <= 0 feasible; counted (+inf everywhere past the budget).")
      .def(
          "penalty",
          [](ObjectiveHandle& h, const DoubleArray& x, double weight, double margin, double limit_scale,
             const std::optional<std::vector<double>>& smoothing, bool gradient) -> py::object {
            Objective& objective = h.get();
            const std::size_t n = objective.dimension();
            const auto point = as_vector(x, n, "x");
            PenaltySettings s;
            s.weight = weight;
            s.margin = margin;
            s.limit_scale = limit_scale;
            if (smoothing) s.smoothing = *smoothing;
            PenaltyForm form(objective, s);
            py::array_t<double> grad(static_cast<py::ssize_t>(gradient ? n : 0));
            double value = kInf;
            if (objective.remaining() > 0)
              value = form.value(point, {grad.mutable_data(), gradient ? n : 0});
            else
              std::fill(grad.mutable_data(), grad.mutable_data() + (gradient ? n : 0), 0.0);
            if (!gradient) return py::float_(value);
            return py::make_tuple(value, grad);
          },
          py::arg("x"), py::arg("weight") = 1.0, py::arg("margin") = 1.0, py::arg("limit_scale") = 100.0,
          py::arg("smoothing") = py::none(), py::arg("gradient") = true,
          "The smoothed penalty form and its gradient, counted, recorded by the exact fitness (+inf past the budget).")
      .def(
          "record_generation",
          [](ObjectiveHandle& h, std::int64_t generation, const DoubleArray& fitness) {
            if (fitness.ndim() != 1) throw py::value_error("fitness: expected a 1-D array");
            h.get().record_generation(generation, {fitness.data(), static_cast<std::size_t>(fitness.shape(0))});
          },
          py::arg("generation"), py::arg("fitness"),
          "For population solvers: records one generation's fitness values (result's `generations`).")
      .def(
          "done", [](const ObjectiveHandle& h) { return h.get().done(); },
          "True once the budget is spent, the target reached or the run interrupted.")
      .def_property_readonly("evaluations", [](const ObjectiveHandle& h) { return h.get().evaluations(); })
      .def_property_readonly(
          "remaining",
          [](const ObjectiveHandle& h) -> py::object {
            const std::int64_t r = h.get().remaining();
            if (r == std::numeric_limits<std::int64_t>::max()) return py::none();
            return py::int_(r);
          },
          "Evaluations left, or None without an evaluation budget.")
      .def_property_readonly("elapsed_seconds", [](const ObjectiveHandle& h) { return h.get().elapsed_seconds(); })
      .def_property_readonly("best_fitness", [](const ObjectiveHandle& h) { return h.get().best_fitness(); })
      .def_property_readonly("best_point", [](const ObjectiveHandle& h) -> py::object {
        const auto& best = h.get().best_point();
        return best.empty() ? py::none() : py::object(to_array(best));
      });

  m.def("_plan", &plan, py::arg("problem"), py::arg("optimizer") = py::none(), py::arg("options") = py::none(),
        py::arg("seed") = 1, py::arg("max_evaluations") = py::none(), py::arg("max_seconds") = py::none(),
        py::arg("target") = py::none(), py::arg("threads") = 0);
  m.def("_register_optimizer", &register_python_optimizer, py::arg("name"), py::arg("solver"),
        py::arg("options") = py::none(), py::arg("description") = "");
  m.def("_python_optimizers", [] {
    py::list out;
    for (const auto& [name, solver] : python_solvers()) out.append(name);
    return out;
  });
}

}  // namespace sextic::python
