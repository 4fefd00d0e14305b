#include "pagmo_support.hpp"
#include "sextic/optimizers/pareto_optimizer.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "local_search.hpp"
#include "sextic/support/settings.hpp"

namespace sextic {
namespace {

// Infeasible points score behind every feasible one (whose f_theta is a few rad and f_c a few
// metres), yet keep their order, so the search still moves.
constexpr double kInfeasibleTheta = 1e4, kInfeasibleC = 1e7;

struct MoEvaluator {
  Objective* objective = nullptr;
  const Problem* problem = nullptr;  // with two objectives (f_theta, f_c)
  const detail::UnitBox* box = nullptr;
  std::vector<ParetoPoint>* archive = nullptr;  // every feasible point evaluated, in order

  void evaluate(const double* u, std::size_t count, double* out) const {
    Objective& o = *objective;
    if (o.done()) throw detail::BudgetSpent{};
    const std::size_t n = box->size();
    const std::size_t allowed =
        static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(count), o.remaining()));
    std::vector<ParetoPoint> points(allowed);
    auto one = [&](std::size_t i) {
      ParetoPoint& p = points[i];
      box->to_problem(u + i * n, p.g);
      p.fitness = problem->fitness(p.g);
      std::array<double, 2> f{};
      problem->objectives(p.g, f);
      if (p.fitness < 0.0) {
        p.f_theta = f[0];
        p.f_c = f[1];
      } else {
        // Ordered by the objectives, behind every feasible point.
        p.f_theta = kInfeasibleTheta + f[0];
        p.f_c = kInfeasibleC + f[1];
      }
    };
    if (allowed == 1)
      one(0);
    else
      o.pool().parallel_for(allowed, one);
    for (std::size_t i = 0; i < allowed; ++i) {
      o.record_evaluation(points[i].g, points[i].fitness);
      out[2 * i] = points[i].f_theta;
      out[2 * i + 1] = points[i].f_c;
      if (points[i].fitness < 0.0) archive->push_back(points[i]);
    }
    if (allowed < count) throw detail::BudgetSpent{};
  }
};

struct MoUdp {
  const MoEvaluator* evaluator = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    pagmo::vector_double f(2);
    evaluator->evaluate(u.data(), 1, f.data());
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const std::size_t n = evaluator ? evaluator->box->size() : 1;
    return {pagmo::vector_double(n, 0.0), pagmo::vector_double(n, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  bool has_batch_fitness() const { return true; }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = evaluator->box->size(), count = dvs.size() / n;
    pagmo::vector_double f(2 * count);
    evaluator->evaluate(dvs.data(), count, f.data());
    return f;
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "sextic (f_theta, f_c)"; }
};

struct Nsga2Settings {
  double cr = 0.95, eta_c = 10.0, m = 0.01, eta_m = 50.0;
};
struct MoeadSettings {
  std::string weight_generation = "grid", decomposition = "tchebycheff";
  std::int64_t neighbours = 20;
  double CR = 1.0, F = 0.5, eta_m = 20.0, realb = 0.9;
  std::int64_t limit = 2;
  bool preserve_diversity = true;
};
struct NspsoSettings {
  double omega = 0.6, c1 = 2.0, c2 = 2.0, chi = 1.0, v_coeff = 0.5;
  std::int64_t leader_selection_range = 60;
  std::string diversity_mechanism = "crowding distance";
};
struct MacoSettings {
  std::int64_t ker = 20;  // pagmo's 63 exceeds the default population of 20
  double q = 1.0;
  std::int64_t threshold = 1, n_gen_mark = 7, evalstop = 100000;
  double focus = 0.0;
};

struct MoAlgorithm {
  std::string name, description;
  std::vector<OptionSpec> specs;
  bool by_generation = true;  // gen = 1 repeated (memory where it has it)
  std::function<pagmo::algorithm(const Options&, unsigned gen, unsigned seed)> make;
  // Checks of its options against the population, beyond their ranges.
  std::function<void(const Options&)> check = [](const Options&) {};
};

const std::vector<MoAlgorithm>& mo_algorithms() {
  static const std::vector<MoAlgorithm> all = [] {
    std::vector<MoAlgorithm> list;
    static const SettingsTable<Nsga2Settings> nsga2 = [] {
      SettingsTable<Nsga2Settings> t;
      t.real("cr", &Nsga2Settings::cr, "crossover probability", 0, 0.999999)
          .real("eta_c", &Nsga2Settings::eta_c, "distribution index of the crossover", 1, 100)
          .real("m", &Nsga2Settings::m, "mutation probability", 0, 1)
          .real("eta_m", &Nsga2Settings::eta_m, "distribution index of the mutation", 1, 100);
      return t;
    }();
    list.push_back({"nsga2", "pagmo's NSGA-II (the population must be a multiple of 4)", nsga2.specs(), true,
                    [](const Options& o, unsigned gen, unsigned seed) {
                      const Nsga2Settings s = nsga2.read(o);
                      pagmo::nsga2 a(gen, s.cr, s.eta_c, s.m, s.eta_m, seed);
                      a.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
                      return pagmo::algorithm(std::move(a));
                    }});
    list.back().check = [](const Options& o) {
      const std::int64_t np = o.integer("population");
      if (np % 4 != 0)
        throw InputError(o.where("population"), "optimizer.options.population",
                         "nsga2 needs a multiple of 4, got " + std::to_string(np));
    };
    static const SettingsTable<MoeadSettings> moead = [] {
      SettingsTable<MoeadSettings> t;
      t.choice("weight_generation", &MoeadSettings::weight_generation,
               Choices<std::string>{{"grid", "grid"}, {"low_discrepancy", "low discrepancy"}, {"random", "random"}},
               "how the decomposition's weights are made")
          .choice("decomposition", &MoeadSettings::decomposition,
                  Choices<std::string>{{"tchebycheff", "tchebycheff"}, {"weighted", "weighted"}, {"bi", "bi"}},
                  "decomposition method")
          .integer("neighbours", &MoeadSettings::neighbours, "size of the weight's neighbourhood", 2, 1e6)
          .real("CR", &MoeadSettings::CR, "DE crossover parameter", 0, 1)
          .real("F", &MoeadSettings::F, "DE weight", 0, 2)
          .real("eta_m", &MoeadSettings::eta_m, "distribution index of the mutation", 1, 100)
          .real("realb", &MoeadSettings::realb, "chance of mating within the neighbourhood", 0, 1)
          .integer("limit", &MoeadSettings::limit, "most individuals one child replaces", 1, 1e6)
          .boolean("preserve_diversity", &MoeadSettings::preserve_diversity, "diversity preservation");
      return t;
    }();
    // MOEA/D keeps no memory across calls (its ideal point restarts): one evolve for the budget.
    list.push_back({"moead", "pagmo's MOEA/D-DE (one run sized to the budget)", moead.specs(), false,
                    [](const Options& o, unsigned gen, unsigned seed) {
                      const MoeadSettings s = moead.read(o);
                      return pagmo::algorithm(pagmo::moead(gen, s.weight_generation, s.decomposition,
                                                           static_cast<pagmo::population::size_type>(s.neighbours),
                                                           s.CR, s.F, s.eta_m, s.realb, detail::u32(s.limit),
                                                           s.preserve_diversity, seed));
                    }});
    list.back().check = [](const Options& o) {
      const std::int64_t np = o.integer("population");
      if (o.integer("neighbours") >= np)
        throw InputError(o.where("neighbours"), "optimizer.options.neighbours",
                         "must be below the population (" + std::to_string(np) + ")");
    };
    static const SettingsTable<NspsoSettings> nspso = [] {
      SettingsTable<NspsoSettings> t;
      t.real("omega", &NspsoSettings::omega, "particles' inertia", 0, 1)
          .real("c1", &NspsoSettings::c1, "magnitude of the force towards the particle's best", 0, 10)
          .real("c2", &NspsoSettings::c2, "magnitude of the force towards the leader", 0, 10)
          .real("chi", &NspsoSettings::chi, "velocity scaling", 0, 10)
          .real("v_coeff", &NspsoSettings::v_coeff, "velocity coefficient (fraction of the box)", 0, 1)
          .integer("leader_selection_range", &NspsoSettings::leader_selection_range,
                   "percentage of the front leaders are picked from", 1, 100)
          .choice(
              "diversity_mechanism", &NspsoSettings::diversity_mechanism,
              Choices<std::string>{
                  {"crowding_distance", "crowding distance"}, {"niche_count", "niche count"}, {"max_min", "max min"}},
              "how leaders are kept diverse");
      return t;
    }();
    list.push_back({"nspso", "pagmo's non-dominated sorting PSO", nspso.specs(), true,
                    [](const Options& o, unsigned gen, unsigned seed) {
                      const NspsoSettings s = nspso.read(o);
                      pagmo::nspso a(gen, s.omega, s.c1, s.c2, s.chi, s.v_coeff, detail::u32(s.leader_selection_range),
                                     s.diversity_mechanism, true, seed);
                      a.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
                      return pagmo::algorithm(std::move(a));
                    }});
    static const SettingsTable<MacoSettings> maco = [] {
      SettingsTable<MacoSettings> t;
      t.integer("ker", &MacoSettings::ker, "solutions kept in the archive, at most the population (pagmo: 63)", 1, 1e6)
          .real("q", &MacoSettings::q, "convergence speed parameter", 0, 1e6)
          .integer("threshold", &MacoSettings::threshold, "generation from which the focus starts", 1, 1e9)
          .integer("n_gen_mark", &MacoSettings::n_gen_mark, "standard deviation convergence speed", 1, 1e9)
          .integer("evalstop", &MacoSettings::evalstop, "evaluations without improvement before it stops", 1, 4e9)
          .real("focus", &MacoSettings::focus, "focus parameter (0: none)", 0, 1e6);
      return t;
    }();
    list.push_back({"maco", "pagmo's multi-objective hypervolume-based ant colony optimization", maco.specs(), true,
                    [](const Options& o, unsigned gen, unsigned seed) {
                      const MacoSettings s = maco.read(o);
                      pagmo::maco a(gen, detail::u32(s.ker), s.q, detail::u32(s.threshold), detail::u32(s.n_gen_mark),
                                    detail::u32(s.evalstop), s.focus, true, seed);
                      a.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
                      return pagmo::algorithm(std::move(a));
                    }});
    list.back().check = [](const Options& o) {
      const std::int64_t np = o.integer("population");
      if (o.integer("ker") > np)
        throw InputError(o.where("ker"), "optimizer.options.ker",
                         std::to_string(o.integer("ker")) + " exceeds the population (" + std::to_string(np) + ")");
    };
    return list;
  }();
  return all;
}

const MoAlgorithm& find_mo(const std::string& name) {
  for (const MoAlgorithm& a : mo_algorithms())
    if (a.name == name) return a;
  throw std::logic_error("unknown multi-objective algorithm " + name);
}

std::vector<OptionSpec> mo_common_specs() {
  return {
      {"population", OptionType::integer, std::int64_t{24}, "individuals (nsga2: a multiple of 4)", {}, 5, 1e6},
      {"generations",
       OptionType::integer,
       std::int64_t{0},
       "generations at most (0: until the budget; 100 without any budget)",
       {},
       0,
       1e9},
      {"reference",
       OptionType::text,
       std::string(""),
       "hypervolume reference point 'f_theta,f_c' (rad, mm); empty: twice the quintic's (G = 0) values",
       {}},
      {"certify",
       OptionType::boolean,
       true,
       "certify every point of the front over continuous time for pareto.csv",
       {}},
  };
}

std::string number(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

}  // namespace

std::vector<ParetoPoint> non_dominated(std::vector<ParetoPoint> points) {
  std::stable_sort(points.begin(), points.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
    return a.f_theta < b.f_theta || (a.f_theta == b.f_theta && a.f_c < b.f_c);
  });
  // Sweep by f_theta: a point is on the front when its f_c is below every f_c before it.
  std::vector<ParetoPoint> front;
  double best_c = std::numeric_limits<double>::infinity();
  for (ParetoPoint& p : points)
    if (p.f_c < best_c) {
      best_c = p.f_c;
      front.push_back(std::move(p));
    }
  return front;
}

double front_hypervolume(const std::vector<ParetoPoint>& front, double ref_theta, double ref_c) {
  std::vector<pagmo::vector_double> inside;
  for (const ParetoPoint& p : front)
    if (p.f_theta < ref_theta && p.f_c < ref_c) inside.push_back({p.f_theta, p.f_c});
  if (inside.empty()) return 0.0;
  return pagmo::hypervolume(inside, false).compute({ref_theta, ref_c});
}

ParetoOptimizer::ParetoOptimizer(std::string algorithm, Options options)
    : algorithm_(std::move(algorithm)), options_(std::move(options)) {
  find_mo(algorithm_).check(options_);
  if (const std::string& r = options_.text("reference"); !r.empty()) {
    std::istringstream in(r);
    char comma = 0;
    if (!(in >> ref_theta_ >> comma >> ref_c_) || comma != ',' || !(ref_theta_ > 0) || !(ref_c_ > 0))
      throw InputError(options_.where("reference"), "optimizer.options.reference",
                       "expected two positive numbers 'f_theta,f_c' (rad, mm), got '" + r + "'");
  }
}

StopReason ParetoOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  const Problem* problem = &objective.problem();
  if (problem->objective_count() != 2)
    throw std::invalid_argument("the multi-objective optimizers need a problem with two objectives (f_theta, f_c)");
  const MoAlgorithm& a = find_mo(algorithm_);
  if (options_.text("reference").empty()) {
    const std::vector<double> quintic(problem->dimension(), 0.0);
    std::array<double, 2> f{};
    problem->objectives(quintic, f);
    ref_theta_ = 2.0 * f[0];
    ref_c_ = 2.0 * f[1];
  }
  names_.clear();
  for (std::size_t j = 0; j < problem->dimension(); ++j) {
    std::ostringstream name;  // (not "G" + to_string: GCC 12 warns falsely on that under -O2)
    name << 'G' << j + 1;
    names_.push_back(name.str());
  }

  detail::UnitBox box(objective);
  const std::size_t n = box.size(), np = static_cast<std::size_t>(options_.integer("population"));
  std::vector<ParetoPoint> archive;
  MoEvaluator evaluator{&objective, problem, &box, &archive};
  pagmo::problem prob{MoUdp{&evaluator}};

  Random random(seed);
  std::uint64_t state = random.next();
  const unsigned algorithm_seed = detail::derive_seed(state), population_seed = detail::derive_seed(state);
  std::vector<double> flat(np * n);
  for (double& u : flat) u = random.uniform();
  pagmo::population pop(prob, 0u, population_seed);
  StopReason reason{StopCause::iteration_limit, "generations"};
  try {
    std::vector<double> f(2 * np);
    evaluator.evaluate(flat.data(), np, f.data());
    for (std::size_t i = 0; i < np; ++i)
      pop.push_back(pagmo::vector_double(flat.begin() + static_cast<std::ptrdiff_t>(i * n),
                                         flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * n)),
                    {f[2 * i], f[2 * i + 1]});
    const std::int64_t remaining = objective.remaining();
    const bool unlimited = remaining == std::numeric_limits<std::int64_t>::max();
    // 100 generations only without any budget; under a time-only budget, until the time is spent.
    const bool no_budget = unlimited && !objective.has_budget();
    const std::int64_t own = options_.integer("generations");
    if (!a.by_generation) {
      const std::int64_t gen = own > 0       ? own
                               : no_budget   ? 100
                               : unlimited   ? 4'000'000'000
                                             : remaining / static_cast<std::int64_t>(np) + 2;
      pagmo::algorithm algo = a.make(options_, detail::u32(std::min<std::int64_t>(gen, 4'000'000'000)), algorithm_seed);
      pop = detail::evolve_moving<pagmo::nsga2, pagmo::moead, pagmo::nspso, pagmo::maco>(algo, pop);
    } else {
      pagmo::algorithm algo = a.make(options_, 1u, algorithm_seed);
      const std::int64_t limit = own > 0 ? own : (no_budget ? 100 : std::numeric_limits<std::int64_t>::max());
      for (std::int64_t generation = 1; generation <= limit && !objective.done(); ++generation)
        pop = detail::evolve_moving<pagmo::nsga2, pagmo::moead, pagmo::nspso, pagmo::maco>(algo, pop);
    }
  } catch (const detail::BudgetSpent&) {
    reason = {};
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "optimizer.options",
                     "pagmo's " + algorithm_ + " rejected its settings: " + detail::pagmo_message(e));
  }
  if (objective.done()) reason = {};

  front_ = non_dominated(std::move(archive));
  if (options_.boolean("certify")) {
    // 0: not certified, 1: certified, 2: the problem cannot certify.
    std::vector<char> certified(front_.size(), 0);
    objective.pool().parallel_for(front_.size(), [&](std::size_t i) {
      const std::optional<bool> c = problem->certified(front_[i].g);
      certified[i] = c ? (*c ? 1 : 0) : 2;
    });
    for (std::size_t i = 0; i < front_.size(); ++i) {
      if (certified[i] == 2) throw std::invalid_argument("certify: this problem cannot certify its motions");
      front_[i].certified = certified[i] != 0;
    }
  }
  hypervolume_ = front_hypervolume(front_, ref_theta_, ref_c_);
  return reason;
}

std::map<std::string, OptionValue> ParetoOptimizer::resolved_options() const {
  return {{"front_size", static_cast<std::int64_t>(front_.size())},
          {"hypervolume", hypervolume_},
          {"reference", number(ref_theta_) + "," + number(ref_c_)}};
}

std::map<std::string, std::string> ParetoOptimizer::output_files() const {
  std::ostringstream csv;
  for (const std::string& name : names_) csv << name << ",";
  csv << "f_theta,f_c,F,certification\n";
  for (const ParetoPoint& p : front_) {
    for (double g : p.g) csv << number(g) << ",";
    csv << number(p.f_theta) << "," << number(p.f_c) << "," << number(p.fitness) << ","
        << (options_.boolean("certify") ? (p.certified ? "certified" : "not_certified") : "not_checked") << "\n";
  }
  return {{"pareto.csv", csv.str()}};
}

std::vector<OptimizerEntry> ParetoOptimizer::registry_entries() {
  std::vector<OptimizerEntry> entries;
  for (const MoAlgorithm& a : mo_algorithms()) {
    OptimizerEntry entry;
    entry.name = a.name;
    entry.description = a.description + ": the front of feasible trajectories over (f_theta, f_c), in pareto.csv";
    entry.options = mo_common_specs();
    for (const OptionSpec& s : a.specs) entry.options.push_back(s);
    entry.make = [name = a.name](const Options& o) { return std::make_unique<ParetoOptimizer>(name, o); };
    entry.traits.multi_objective = true;
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace sextic
