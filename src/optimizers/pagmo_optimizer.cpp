#include "pagmo_catalogue.hpp"
#include "pagmo_support.hpp"
#include "sextic/optimizers/pagmo_optimizer.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cstrs_self_adaptive.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/unconstrain.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include "local_search.hpp"
#include "sextic/support/settings.hpp"

namespace sextic {
namespace {

using pagmo_catalogue::Algorithm;
using pagmo_catalogue::algorithms;
using pagmo_catalogue::Build;
using pagmo_catalogue::evolve;
using pagmo_catalogue::find_algorithm;
using pagmo_catalogue::Run;

// ---------------------------------------------------------------------------------------------
// The problem pagmo sees: G scaled to the unit box (pagmo's step sizes, bandwidths and ranges are
// then relative to the bounds whatever the scale of G, which is of order 1e-4).

struct Evaluator {
  Objective* objective = nullptr;
  const detail::UnitBox* box = nullptr;
  bool constrained = false;
  mutable std::vector<double> scratch;  // G of the one point pagmo evaluates at a time (one thread)

  // A run of many DE generations in one evolve (PagmoOptimizer::minimize) records its generations
  // here as they end: DE judges its population's members in index order, one trial each per
  // generation, and a trial replaces its target when its fitness is no worse, so the population's
  // fitness follows from the evaluations alone.
  struct Generations {
    std::vector<double> fitness;  // of the population, member by member
    std::size_t next = 0;         // the member the next trial is judged against
    std::int64_t generation = 0;  // the last one recorded
  };
  mutable Generations* generations = nullptr;

  std::size_t constraint_count() const { return constrained ? objective->problem().constraint_count() : 0; }
  std::size_t width() const { return 1 + constraint_count(); }

  // Evaluates `count` points stored one after the other in `u` (unit box) into `out` (width()
  // values each), in parallel, recorded in index order. Throws BudgetSpent, after recording what it
  // evaluated, when the budget cannot take them all.
  void evaluate(const double* u, std::size_t count, double* out) const {
    Objective& o = *objective;
    if (o.done()) throw detail::BudgetSpent{};
    const std::size_t n = box->size();
    if (count == 1 && !constrained) {
      // pagmo's per-individual path (de, sade, pso, ...): no allocation, no pool round trip.
      box->to_problem(u, scratch);
      out[0] = o(scratch);
      if (generations) {
        Generations& g = *generations;
        if (out[0] <= g.fitness[g.next]) g.fitness[g.next] = out[0];
        if (++g.next == g.fitness.size()) {
          g.next = 0;
          o.record_generation(++g.generation, g.fitness);
        }
      }
      return;
    }
    std::vector<std::vector<double>> points(count);
    for (std::size_t i = 0; i < count; ++i) box->to_problem(u + i * n, points[i]);
    const std::size_t allowed =
        static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(count), o.remaining()));
    if (!constrained) {
      std::vector<double> f(count);
      points.resize(allowed);
      o.evaluate_batch(points, std::span<double>(f.data(), allowed));
      for (std::size_t i = 0; i < allowed; ++i) out[i] = f[i];
    } else {
      const std::size_t m = constraint_count(), w = width();
      std::vector<double> fitness(allowed);
      const Problem& problem = o.problem();
      auto one = [&](std::size_t i) {
        out[i * w] = problem.constraints(points[i], std::span<double>(out + i * w + 1, m), {}, &fitness[i]);
      };
      if (allowed == 1)
        one(0);
      else
        o.pool().parallel_for(allowed, one);
      for (std::size_t i = 0; i < allowed; ++i) o.record_evaluation(points[i], fitness[i]);
    }
    if (allowed < count) throw detail::BudgetSpent{};
  }
};

struct TrajectoryUdp {
  const Evaluator* evaluator = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    pagmo::vector_double f(evaluator->width());
    evaluator->evaluate(u.data(), 1, f.data());
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const std::size_t n = evaluator ? evaluator->box->size() : 1;
    return {pagmo::vector_double(n, 0.0), pagmo::vector_double(n, 1.0)};
  }
  pagmo::vector_double::size_type get_nic() const { return evaluator ? evaluator->constraint_count() : 0; }
  bool has_batch_fitness() const { return true; }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = evaluator->box->size(), count = dvs.size() / n;
    pagmo::vector_double f(count * evaluator->width());
    evaluator->evaluate(dvs.data(), count, f.data());
    return f;
  }
  // Sextic evaluates in parallel itself (in index order); pagmo must not add threads of its own.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "sextic trajectory problem"; }
};

// ---------------------------------------------------------------------------------------------
// Options common to every algorithm.

struct CommonSettings {
  std::int64_t population = 20;
  std::int64_t generations = 0;
  PagmoForm form = PagmoForm::fitness;
  bool form_auto = true;
  std::string unconstrain = "death";
  double penalty_weight = 1.0;
  bool cstrs = false;
  double ftol = 0.0, xtol = 0.0;
  double constraint_tolerance = 0.0;
};

const Choices<std::string>& unconstrain_methods() {
  static const Choices<std::string> methods{{"death", "death penalty"},
                                            {"kuri", "kuri"},
                                            {"weighted", "weighted"},
                                            {"ignore_c", "ignore_c"},
                                            {"ignore_o", "ignore_o"}};
  return methods;
}

std::vector<OptionSpec> common_specs() {
  std::vector<OptionSpec> specs{
      {"population",
       OptionType::integer,
       std::int64_t{20},
       "individuals (pagmo has no default; single-point algorithms start from the best of them)",
       {},
       1,
       1e6},
      {"start",
       OptionType::text,
       std::string("random"),
       "random: the initial population uniform in the box; best: the best point so far (a chain's previous stage) "
       "replaces its first member; quintic: x = 0 (G = 0; a B-spline's S-curve on the straight joint-space line), "
       "clamped to the box, does",
       {"random", "best", "quintic"}},
      {"generations",
       OptionType::integer,
       std::int64_t{0},
       "generations at most (0: until the budget; 100 without any budget)",
       {},
       0,
       1e9},
      {"form",
       OptionType::text,
       std::string("auto"),
       "problem form: auto (constrained for gaco, ihs and cstrs, else fitness), fitness, constrained, unconstrained",
       {"auto", "fitness", "constrained", "unconstrained"}},
      {"unconstrain",
       OptionType::text,
       std::string("death"),
       "form unconstrained: pagmo's unconstrain method",
       {"death", "kuri", "weighted", "ignore_c", "ignore_o"}},
      {"penalty_weight", OptionType::real, 1.0, "unconstrain weighted: the weight of every constraint", {}, 0, 1e300},
      {"cstrs",
       OptionType::boolean,
       false,
       "run the algorithm inside pagmo's cstrs_self_adaptive (self-adaptive constraint handling; constrained form)",
       {}},
      {"ftol",
       OptionType::real,
       0.0,
       "de, sade, de1220, cmaes, xnes: stop when the population's fitness spread is below this (0: off; pagmo's 1e-6 "
       "stops runs on the infeasible plateau, where every point scores 0)",
       {},
       0,
       1e300},
      {"xtol",
       OptionType::real,
       0.0,
       "de, sade, de1220, cmaes, xnes: stop when best and worst differ by less than this in the unit box (0: off)",
       {},
       0,
       1e300},
      {"constraint_tolerance",
       OptionType::real,
       0.0,
       "constrained form: tolerance of c_i <= 0 as pagmo ranks points",
       {},
       0,
       1},
  };
  return specs;
}

std::string exact_text(const OptionValue& value) {
  if (const double* d = std::get_if<double>(&value)) {
    std::ostringstream out;
    out << std::setprecision(17) << *d;
    return out.str();
  }
  return to_string(value);
}

// The options of `a` taken from `all` (given as PREFIX.NAME, or NAME when prefix is empty).
Options own_options(const Algorithm& a, const Options& all, const std::string& prefix) {
  RawOptions raw;
  for (const OptionSpec& spec : a.specs) {
    const std::string key = prefix + spec.name;
    raw[spec.name] = RawOption{exact_text(all.values().at(key)), all.where(key)};
  }
  return Options::resolve(a.specs, raw, "optimizer.options." + prefix);
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<std::string> pagmo_algorithm_names() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.push_back(a.name);
  return names;
}

PagmoOptimizer::PagmoOptimizer(Options options) : options_(std::move(options)), algorithm_(options_.text("algorithm")) {
  const Algorithm& a = find_algorithm(algorithm_, options_.where("algorithm"));
  // An option of another algorithm is a mistake (it would be silently ignored).
  for (const Algorithm& other : algorithms()) {
    if (other.name == a.name) continue;
    for (const OptionSpec& spec : other.specs) {
      const std::string key = other.name + "." + spec.name;
      if (options_.values().count(key) && !options_.where(key).file.empty())
        throw InputError(options_.where(key), "optimizer.options." + key,
                         "is an option of pagmo's " + other.name + ", and the algorithm is " + a.name);
    }
  }
  own_ = own_options(a, options_, a.name + ".");
  const bool cstrs = options_.boolean("cstrs");
  const std::string& requested = options_.text("form");
  const bool constrained_capable = a.takes_constraints || cstrs;
  std::vector<std::string> capable;
  for (const Algorithm& c : algorithms())
    if (c.takes_constraints) capable.push_back(c.name);
  if (cstrs && a.run != Run::by_generation)
    throw InputError(options_.where("cstrs"), "optimizer.options.cstrs",
                     "cstrs_self_adaptive needs an algorithm run generation by generation; " + a.name + " is not");
  if (cstrs && a.takes_constraints)
    throw InputError(options_.where("cstrs"), "optimizer.options.cstrs", a.name + " handles constraints itself");
  a.check(own_, options_);
  if (requested == "auto")
    form_ = constrained_capable ? PagmoForm::constrained : PagmoForm::fitness;
  else if (requested == "fitness")
    form_ = PagmoForm::fitness;
  else if (requested == "unconstrained")
    form_ = PagmoForm::unconstrained;
  else
    form_ = PagmoForm::constrained;
  if (form_ == PagmoForm::constrained && !constrained_capable)
    throw InputError(options_.where("form"), "optimizer.options.form",
                     a.name + " takes no constraints; algorithms that do: " + join(capable) +
                         ", or any with cstrs: true (or use form: unconstrained)");
  if (form_ != PagmoForm::constrained && constrained_capable)
    throw InputError(options_.where("form"), "optimizer.options.form",
                     (cstrs ? std::string("cstrs_self_adaptive") : a.name) + " needs the constrained form");
}

std::map<std::string, OptionValue> PagmoOptimizer::resolved_options() const {
  static const char* names[] = {"fitness", "constrained", "unconstrained"};
  return {{"form", std::string(names[static_cast<int>(form_)])}};
}

StopReason PagmoOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  const Algorithm& a = find_algorithm(algorithm_, {});
  detail::UnitBox box(objective);
  const std::size_t n = box.size();
  const std::size_t np = static_cast<std::size_t>(options_.integer("population"));
  Evaluator evaluator{&objective, &box, form_ != PagmoForm::fitness, {}, nullptr};
  TrajectoryUdp udp{&evaluator};
  pagmo::problem inner(udp);
  if (evaluator.constrained) inner.set_c_tol(options_.real("constraint_tolerance"));
  pagmo::problem problem = inner;
  if (form_ == PagmoForm::unconstrained) {
    std::string method;
    for (const auto& [name, m] : unconstrain_methods())
      if (name == options_.text("unconstrain")) method = m;
    pagmo::vector_double weights;
    if (method == "weighted") weights.assign(evaluator.constraint_count(), options_.real("penalty_weight"));
    problem = pagmo::problem(pagmo::unconstrain(inner, method, weights));
  }

  Random random(seed);
  std::uint64_t state = random.next();
  const unsigned algorithm_seed = detail::derive_seed(state), population_seed = detail::derive_seed(state),
                 wrapper_seed = detail::derive_seed(state);

  // The initial population: uniform in the box from the run's seed, evaluated as one batch.
  std::vector<double> flat(np * n);
  for (double& u : flat) u = random.uniform();
  if (options_.text("start") == "best" && !objective.best_point().empty()) {
    const std::vector<double> best = box.to_unit(objective.best_point());
    std::copy(best.begin(), best.end(), flat.begin());
  } else if (options_.text("start") == "quintic") {
    std::vector<double> zero(n);
    for (std::size_t j = 0; j < n; ++j) zero[j] = std::clamp(0.0, objective.lower()[j], objective.upper()[j]);
    const std::vector<double> unit = box.to_unit(zero);
    std::copy(unit.begin(), unit.end(), flat.begin());
  }
  pagmo::population pop(problem, 0u, population_seed);
  const bool batch = form_ != PagmoForm::unconstrained;
  // Generation records hold the paper's fitness: only that form's population has it.
  const bool record = form_ == PagmoForm::fitness;
  try {
    const std::size_t w = evaluator.width();
    std::vector<double> f(np * w);
    if (batch) evaluator.evaluate(flat.data(), np, f.data());
    for (std::size_t i = 0; i < np; ++i) {
      const auto at = [](const std::vector<double>& v, std::size_t k) {
        return v.begin() + static_cast<std::ptrdiff_t>(k);
      };
      pagmo::vector_double x(at(flat, i * n), at(flat, (i + 1) * n));
      if (batch)
        pop.push_back(x, pagmo::vector_double(at(f, i * w), at(f, (i + 1) * w)));
      else
        pop.push_back(x);  // evaluated through unconstrain, one by one
    }
  } catch (const detail::BudgetSpent&) {
    return {};
  }
  std::vector<double> f(np);
  auto record_generation = [&](std::int64_t generation) {
    if (!record) return;
    f.resize(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i) f[i] = pop.get_f()[i][0];
    objective.record_generation(generation, f);
  };
  record_generation(0);

  const std::int64_t own_limit = options_.integer("generations");
  const std::int64_t remaining = objective.remaining();
  const bool unlimited = remaining == std::numeric_limits<std::int64_t>::max();
  // With no budget at all a run needs a rule of its own (100 generations); under a time-only budget
  // it runs until the time is spent, as under an evaluation budget until the evaluations are.
  const bool no_budget = unlimited && !objective.has_budget();
  try {
    if (a.run == Run::whole) {
      // Enough generations to spend the budget (the budget ends the run at its exact count).
      std::int64_t gen = own_limit;
      // These run as one evolve because their schedule follows the generation count (gwo's a,
      // ihs's bandwidth): with no evaluation limit to plan from they plan 100 generations, whose
      // schedule then runs in full, and under a time-only budget again from the population it left
      // until the time is spent (or a schedule evaluates nothing more: its own rule has stopped it).
      if (gen == 0)
        gen = unlimited ? 100
                        : static_cast<std::int64_t>(std::ceil(static_cast<double>(remaining) / a.per_generation(np))) + 1;
      pagmo::algorithm algo = a.make(own_, Build{detail::u32(std::min<std::int64_t>(gen, 4'000'000'000)),
                                                 unlimited ? 100'000 : remaining, algorithm_seed, batch});
      pop = evolve(algo, pop);
      const bool until_time = unlimited && !no_budget && own_limit == 0;
      for (std::int64_t before = -1; until_time && !objective.done() && objective.evaluations() != before;) {
        before = objective.evaluations();
        pop = evolve(algo, pop);
      }
      return a.own_stop;
    }
    const std::int64_t limit =
        own_limit > 0 ? own_limit : (no_budget ? 100 : std::numeric_limits<std::int64_t>::max());
    const double ftol = options_.real("ftol"), xtol = options_.real("xtol");
    // An algorithm that carries nothing from one generation to the next but its population and its
    // random engine (Algorithm::memoryless: DE with donors all drawn at random): one evolve of many
    // generations is the same run as an evolve per generation, without pagmo's preamble to each
    // call (it copies the population's vectors three times over). The evaluator records the
    // generations; the budget still ends the run at its exact count.
    if (record && ftol == 0.0 && xtol == 0.0 && a.memoryless(own_)) {
      if (objective.done()) return {};
      const std::int64_t gen =
          unlimited
              ? limit
              : std::min(limit, (remaining + static_cast<std::int64_t>(np) - 1) / static_cast<std::int64_t>(np) + 1);
      pagmo::algorithm algo = a.make(
          own_, Build{detail::u32(std::min<std::int64_t>(gen, 4'000'000'000)), remaining, algorithm_seed, batch});
      Evaluator::Generations generations{f, 0, 0};
      evaluator.generations = &generations;
      pop = evolve(algo, pop);
      return {StopCause::iteration_limit, "generations"};
    }
    pagmo::algorithm algo = a.make(own_, Build{1u, remaining, algorithm_seed, batch});
    if (options_.boolean("cstrs")) algo = pagmo::algorithm(pagmo::cstrs_self_adaptive(1u, algo, wrapper_seed));
    for (std::int64_t generation = 1; generation <= limit; ++generation) {
      if (objective.done()) return {};
      pop = evolve(algo, pop);
      record_generation(generation);
      if (a.has_tolerances && (ftol > 0 || xtol > 0)) {
        // pagmo's own test for DE, between generations (pagmo's is inside a run of many).
        const std::size_t best = pop.best_idx(), worst = pop.worst_idx();
        double dx = 0.0;
        for (std::size_t j = 0; j < n; ++j) dx += std::abs(pop.get_x()[best][j] - pop.get_x()[worst][j]);
        if (dx < xtol) return {StopCause::converged, "xtol"};
        if (std::abs(pop.get_f()[worst][0] - pop.get_f()[best][0]) < ftol) return {StopCause::converged, "ftol"};
      }
    }
    return {StopCause::iteration_limit, "generations"};
  } catch (const detail::BudgetSpent&) {
    return {};  // the budget says why
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "optimizer.options",
                     "pagmo's " + algorithm_ + " rejected its settings: " + detail::pagmo_message(e));
  }
}

OptimizerEntry PagmoOptimizer::registry_entry() {
  OptimizerEntry entry;
  entry.name = "pagmo";
  entry.description = "any pagmo2 algorithm by name (option algorithm: " + join(pagmo_algorithm_names()) +
                      "); an algorithm's own options are NAME.OPTION";
  entry.options.push_back(
      OptionSpec{"algorithm", OptionType::text, std::string("de"), "pagmo algorithm", pagmo_algorithm_names()});
  for (OptionSpec& spec : common_specs()) entry.options.push_back(std::move(spec));
  for (const Algorithm& a : algorithms())
    for (OptionSpec spec : a.specs) {
      spec.name = a.name + "." + spec.name;
      entry.options.push_back(std::move(spec));
    }
  entry.make = [](const Options& o) { return std::make_unique<PagmoOptimizer>(o); };
  return entry;
}

std::vector<OptimizerEntry> PagmoOptimizer::short_entries() {
  const std::vector<std::pair<std::string, std::string>> names{
      {"de", "de"}, {"sade", "sade"}, {"pso", "pso"}, {"cmaes", "cmaes"}, {"xnes", "xnes"}, {"abc", "bee_colony"}};
  std::vector<OptimizerEntry> entries;
  for (const auto& [short_name, algorithm_name] : names) {
    const Algorithm& a = find_algorithm(algorithm_name, {});
    OptimizerEntry entry;
    entry.name = short_name;
    entry.description = "pagmo's " + a.description + " (pagmo -o algorithm=" + a.name + ")";
    entry.options = common_specs();
    for (const OptionSpec& spec : a.specs) entry.options.push_back(spec);
    entry.make = [algorithm = a.name](const Options& o) {
      // The same solver as `pagmo`, with the algorithm fixed and its options under their prefix.
      RawOptions raw{{"algorithm", RawOption{algorithm, {}}}};
      const std::vector<OptionSpec> common = common_specs();
      for (const auto& [key, value] : o.values()) {
        const bool own = std::none_of(common.begin(), common.end(), [&](const OptionSpec& s) { return s.name == key; });
        raw[own ? algorithm + "." + key : key] = RawOption{exact_text(value), o.where(key)};
      }
      return std::make_unique<PagmoOptimizer>(
          Options::resolve(PagmoOptimizer::registry_entry().options, raw, "optimizer.options"));
    };
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace sextic
