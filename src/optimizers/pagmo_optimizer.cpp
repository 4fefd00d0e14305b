#include "pagmo_support.hpp"
#include "sextic/optimizers/pagmo_optimizer.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/cstrs_self_adaptive.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/mbh.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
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
    const std::size_t allowed = static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(count), o.remaining()));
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
      if (allowed == 1) one(0);
      else o.pool().parallel_for(allowed, one);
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
// Algorithms. Each declares its own options once (a settings struct with pagmo's defaults and a
// SettingsTable); `make` builds it for `gen` generations (0 where it has no generations).

enum class Run {
  by_generation,  // gen = 1 repeated, with memory where it has it: splitting changes nothing
  whole,          // its schedule depends on the number of generations (or it keeps no memory of
                  // counters across calls): one evolve, sized to the budget
};

// What an algorithm is built for: its generations, the evaluations left, its seed, and whether
// the problem evaluates batches (pagmo's unconstrain adapter does not).
struct Build {
  unsigned gen = 1;
  std::int64_t budget = 0;
  unsigned seed = 0;
  bool batch = true;
};

struct Algorithm {
  std::string name;
  std::string description;
  std::vector<OptionSpec> specs;
  Run run = Run::by_generation;
  bool takes_constraints = false;
  bool has_tolerances = false;  // ftol / xtol apply
  bool wraps_another = false;   // runs another algorithm of this list (mbh)
  // Why a whole run ends when it ends on its own (Run::whole): its schedule, or its own test.
  StopReason own_stop{StopCause::iteration_limit, "generations"};
  // Whether, with these options, it carries nothing from one generation to the next but its
  // population and its random engine, so that one evolve of many generations is the same run as an
  // evolve per generation (and the evaluator can record the generations).
  std::function<bool(const Options& own)> memoryless = [](const Options&) { return false; };
  // Checks of its options against the common ones (the population), beyond their ranges.
  std::function<void(const Options& own, const Options& common)> check = [](const Options&, const Options&) {};
  // Evaluations per generation for a population of `np` (to size a whole run to the budget).
  std::function<double(std::size_t np)> per_generation = [](std::size_t np) { return static_cast<double>(np); };
  std::function<pagmo::algorithm(const Options& own, const Build& build)> make;
};

// One evolve of any algorithm above, the population moved in and out (pagmo_support.hpp).
pagmo::population evolve(const pagmo::algorithm& algo, pagmo::population& pop) {
  return detail::evolve_moving<pagmo::de, pagmo::sade, pagmo::de1220, pagmo::pso, pagmo::pso_gen, pagmo::cmaes,
                               pagmo::xnes, pagmo::sea, pagmo::sga, pagmo::gaco, pagmo::cstrs_self_adaptive,
                               pagmo::bee_colony, pagmo::simulated_annealing, pagmo::compass_search, pagmo::ihs,
                               pagmo::gwo, pagmo::mbh>(algo, pop);
}


template <class S>
Algorithm algorithm(std::string name, std::string description, const SettingsTable<S>& table, Run run,
                    std::function<pagmo::algorithm(const S&, const Build&)> build) {
  Algorithm a;
  a.name = std::move(name);
  a.description = std::move(description);
  a.specs = table.specs();
  a.run = run;
  a.make = [&table, build](const Options& o, const Build& b) { return build(table.read(o), b); };
  return a;
}

struct DeSettings {
  double F = 0.8, CR = 0.9;
  std::int64_t variant = 2;
};
struct SadeSettings {
  std::int64_t variant = 2, variant_adptv = 1;
};
struct De1220Settings {
  std::int64_t variant_adptv = 1;
};
struct PsoSettings {
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
  std::int64_t variant = 5, neighb_type = 2, neighb_param = 4;
};
struct CmaesSettings {
  double cc = -1, cs = -1, c1 = -1, cmu = -1, sigma0 = 0.5;
  bool force_bounds = true;
};
struct XnesSettings {
  double eta_mu = -1, eta_sigma = -1, eta_b = -1, sigma0 = -1;
  bool force_bounds = true;
};
struct BeeSettings {
  std::int64_t limit = 20;
};
struct NoSettings {};
struct SgaSettings {
  double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
  std::int64_t param_s = 2;
  std::string crossover = "exponential", mutation = "polynomial", selection = "tournament";
};
struct SaSettings {
  double Ts = 10.0, Tf = 0.1;
  std::int64_t n_T_adj = 10, n_range_adj = 1, bin_size = 20;
  double start_range = 1.0;
};
struct CompassSettings {
  double start_range = 0.1, stop_range = 0.01, reduction_coeff = 0.5;
};
struct IhsSettings {
  double phmcr = 0.85, ppar_min = 0.35, ppar_max = 0.99, bw_min = 1e-5, bw_max = 1.0;
};
struct GacoSettings {
  std::int64_t ker = 63;
  double q = 1.0, oracle = 0.0, acc = 0.01;
  std::int64_t threshold = 1, n_gen_mark = 7, impstop = 100000, evalstop = 100000;
  double focus = 0.0;
};
struct MbhSettings {
  std::string inner = "compass_search";
  std::int64_t inner_generations = 50, stop = 5;
  double perturb = 0.01;
};

std::vector<Algorithm> make_algorithms();

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> all = make_algorithms();
  return all;
}

const Algorithm& find_algorithm(const std::string& name, const SourceLocation& where) {
  for (const Algorithm& a : algorithms())
    if (a.name == name) return a;
  throw InputError(where, "optimizer.options.algorithm",
                   "unknown pagmo algorithm '" + name + "'" + did_you_mean(name, pagmo_algorithm_names()));
}

std::vector<Algorithm> make_algorithms() {
  std::vector<Algorithm> list;
  {
    static const SettingsTable<DeSettings> t = [] {
      SettingsTable<DeSettings> s;
      s.real("F", &DeSettings::F, "weight coefficient", 0, 2)
          .real("CR", &DeSettings::CR, "crossover probability", 0, 1)
          .integer("variant", &DeSettings::variant, "mutation variant, 1..10 (pagmo's numbering; 2: rand/1/exp)", 1, 10);
      return s;
    }();
    Algorithm a = algorithm<DeSettings>("de", "differential evolution (Storn and Price)", t, Run::by_generation,
                                        [](const DeSettings& s, const Build& b) {
                                          return pagmo::algorithm(pagmo::de(b.gen, s.F, s.CR, detail::u32(s.variant), 0, 0, b.seed));
                                        });
    a.has_tolerances = true;
    // Variants 2, 5, 7 and 10 draw all their donors at random; the others mutate around the best
    // point, whose ties a restart breaks differently.
    a.memoryless = [](const Options& own) {
      const std::int64_t v = own.integer("variant");
      return v == 2 || v == 5 || v == 7 || v == 10;
    };
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<SadeSettings> t = [] {
      SettingsTable<SadeSettings> s;
      s.integer("variant", &SadeSettings::variant, "mutation variant, 1..18 (pagmo's numbering)", 1, 18)
          .integer("variant_adptv", &SadeSettings::variant_adptv, "adaptation: 1 jDE, 2 iDE", 1, 2);
      return s;
    }();
    Algorithm a = algorithm<SadeSettings>("sade", "self-adaptive differential evolution (jDE / iDE)", t, Run::by_generation,
                                          [](const SadeSettings& s, const Build& b) {
                                            return pagmo::algorithm(
                                                pagmo::sade(b.gen, detail::u32(s.variant), detail::u32(s.variant_adptv), 0, 0, true, b.seed));
                                          });
    a.has_tolerances = true;
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<De1220Settings> t = [] {
      SettingsTable<De1220Settings> s;
      s.integer("variant_adptv", &De1220Settings::variant_adptv, "adaptation: 1 jDE, 2 iDE", 1, 2);
      return s;
    }();
    Algorithm a = algorithm<De1220Settings>(
        "de1220", "pagmo's DE 1220: self-adaptive DE that also adapts the mutation variant", t, Run::by_generation,
        [](const De1220Settings& s, const Build& b) {
          return pagmo::algorithm(pagmo::de1220(b.gen, pagmo::de1220_statics<void>::allowed_variants, detail::u32(s.variant_adptv),
                                                0, 0, true, b.seed));
        });
    a.has_tolerances = true;
    list.push_back(std::move(a));
  }
  static const SettingsTable<PsoSettings> pso_table = [] {
    SettingsTable<PsoSettings> s;
    s.real("omega", &PsoSettings::omega, "inertia weight (or constriction factor)", 0, 1)
        .real("eta1", &PsoSettings::eta1, "social component", 0, 4)
        .real("eta2", &PsoSettings::eta2, "cognitive component", 0, 4)
        .real("max_vel", &PsoSettings::max_vel, "maximum velocity, as a fraction of the box", 0, 1)
        .integer("variant", &PsoSettings::variant, "variant 1..6 (pagmo's numbering; 5: canonical constriction)", 1, 6)
        .integer("neighb_type", &PsoSettings::neighb_type, "swarm topology: 1 gbest, 2 lbest, 3 Von Neumann, 4 adaptive random", 1, 4)
        .integer("neighb_param", &PsoSettings::neighb_param, "topology parameter (lbest: neighbours)", 1, 1e6);
    return s;
  }();
  list.push_back(algorithm<PsoSettings>("pso", "particle swarm optimization", pso_table, Run::by_generation,
                                        [](const PsoSettings& s, const Build& b) {
                                          return pagmo::algorithm(pagmo::pso(b.gen, s.omega, s.eta1, s.eta2, s.max_vel,
                                                                             detail::u32(s.variant), detail::u32(s.neighb_type),
                                                                             detail::u32(s.neighb_param), true, b.seed));
                                        }));
  list.push_back(algorithm<PsoSettings>(
      "pso_gen", "particle swarm optimization, generational (the whole swarm is evaluated as one batch)", pso_table,
      Run::by_generation, [](const PsoSettings& s, const Build& b) {
        pagmo::pso_gen p(b.gen, s.omega, s.eta1, s.eta2, s.max_vel, detail::u32(s.variant), detail::u32(s.neighb_type), detail::u32(s.neighb_param),
                         true, b.seed);
        if (b.batch) p.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
        return pagmo::algorithm(std::move(p));
      }));
  {
    static const SettingsTable<CmaesSettings> t = [] {
      SettingsTable<CmaesSettings> s;
      s.real("cc", &CmaesSettings::cc, "backward time horizon of the evolution path (-1: automatic)", -1, 1)
          .real("cs", &CmaesSettings::cs, "makes partly up for the small variance loss of sigma (-1: automatic)", -1, 1)
          .real("c1", &CmaesSettings::c1, "learning rate of the rank-one update (-1: automatic)", -1, 1)
          .real("cmu", &CmaesSettings::cmu, "learning rate of the rank-mu update (-1: automatic)", -1, 1)
          .real("sigma0", &CmaesSettings::sigma0, "initial step size, in the unit box", 1e-12, 1)
          .boolean("force_bounds", &CmaesSettings::force_bounds,
                   "clip samples into the bounds (pagmo's default false lets G leave its bounds)");
      return s;
    }();
    Algorithm a = algorithm<CmaesSettings>("cmaes", "covariance matrix adaptation evolution strategy", t, Run::by_generation,
                                           [](const CmaesSettings& s, const Build& b) {
                                             return pagmo::algorithm(pagmo::cmaes(b.gen, s.cc, s.cs, s.c1, s.cmu, s.sigma0, 0,
                                                                                  0, true, s.force_bounds, b.seed));
                                           });
    a.has_tolerances = true;
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<XnesSettings> t = [] {
      SettingsTable<XnesSettings> s;
      s.real("eta_mu", &XnesSettings::eta_mu, "learning rate of the mean (-1: automatic)", -1, 1)
          .real("eta_sigma", &XnesSettings::eta_sigma, "learning rate of the step size (-1: automatic)", -1, 1)
          .real("eta_b", &XnesSettings::eta_b, "learning rate of the covariance (-1: automatic)", -1, 1)
          .real("sigma0", &XnesSettings::sigma0, "initial step size in the unit box (-1: automatic)", -1, 1)
          .boolean("force_bounds", &XnesSettings::force_bounds,
                   "clip samples into the bounds (pagmo's default false lets G leave its bounds)");
      return s;
    }();
    Algorithm a = algorithm<XnesSettings>("xnes", "exponential natural evolution strategies", t, Run::by_generation,
                                          [](const XnesSettings& s, const Build& b) {
                                            return pagmo::algorithm(pagmo::xnes(b.gen, s.eta_mu, s.eta_sigma, s.eta_b, s.sigma0,
                                                                                0, 0, true, s.force_bounds, b.seed));
                                          });
    a.has_tolerances = true;
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<BeeSettings> t = [] {
      SettingsTable<BeeSettings> s;
      s.integer("limit", &BeeSettings::limit, "trials without improvement before a food source is abandoned", 1, 1e6);
      return s;
    }();
    Algorithm a = algorithm<BeeSettings>("bee_colony", "artificial bee colony (ABC)", t, Run::whole,
                                         [](const BeeSettings& s, const Build& b) {
                                           return pagmo::algorithm(pagmo::bee_colony(b.gen, detail::u32(s.limit), b.seed));
                                         });
    a.per_generation = [](std::size_t np) { return 2.0 * static_cast<double>(np); };  // employed and onlooker bees
    list.push_back(std::move(a));
  }
  static const SettingsTable<NoSettings> none;
  {
    Algorithm a = algorithm<NoSettings>("sea", "(N+1)-ES simple evolutionary algorithm: one child per generation", none,
                                        Run::by_generation, [](const NoSettings&, const Build& b) {
                                          return pagmo::algorithm(pagmo::sea(b.gen, b.seed));
                                        });
    a.per_generation = [](std::size_t) { return 1.0; };
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<SgaSettings> t = [] {
      SettingsTable<SgaSettings> s;
      s.real("cr", &SgaSettings::cr, "crossover probability", 0, 1)
          .real("eta_c", &SgaSettings::eta_c, "distribution index of sbx crossover", 1, 100)
          .real("m", &SgaSettings::m, "mutation probability", 0, 1)
          .real("param_m", &SgaSettings::param_m, "mutation parameter (polynomial: index; gaussian: std. dev. in the box)", 0, 100)
          .integer("param_s", &SgaSettings::param_s, "selection parameter (tournament size; truncated: survivors)", 1, 1e6)
          .choice("crossover", &SgaSettings::crossover,
                  Choices<std::string>{{"exponential", "exponential"}, {"binomial", "binomial"}, {"single", "single"}, {"sbx", "sbx"}},
                  "crossover operator")
          .choice("mutation", &SgaSettings::mutation,
                  Choices<std::string>{{"polynomial", "polynomial"}, {"gaussian", "gaussian"}, {"uniform", "uniform"}},
                  "mutation operator")
          .choice("selection", &SgaSettings::selection,
                  Choices<std::string>{{"tournament", "tournament"}, {"truncated", "truncated"}}, "selection");
      return s;
    }();
    list.push_back(algorithm<SgaSettings>("sga", "pagmo's simple genetic algorithm", t, Run::by_generation,
                                          [](const SgaSettings& s, const Build& b) {
                                            return pagmo::algorithm(pagmo::sga(b.gen, s.cr, s.eta_c, s.m, s.param_m,
                                                                               detail::u32(s.param_s), s.crossover, s.mutation,
                                                                               s.selection, b.seed));
                                          }));
  }
  {
    static const SettingsTable<SaSettings> t = [] {
      SettingsTable<SaSettings> s;
      s.real("Ts", &SaSettings::Ts, "starting temperature", 1e-12, 1e12)
          .real("Tf", &SaSettings::Tf, "final temperature", 1e-12, 1e12)
          .integer("n_T_adj", &SaSettings::n_T_adj, "temperature adjustments", 1, 1e9)
          .integer("n_range_adj", &SaSettings::n_range_adj, "range adjustments per temperature", 1, 1e9)
          .integer("bin_size", &SaSettings::bin_size, "mutations per range adjustment", 1, 1e9)
          .real("start_range", &SaSettings::start_range, "starting neighbourhood, as a fraction of the box", 1e-12, 1);
      return s;
    }();
    Algorithm a = algorithm<SaSettings>(
        "simulated_annealing", "Corana's simulated annealing from the best initial point (its schedule fixes its length)", t,
        Run::whole, [](const SaSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::simulated_annealing(s.Ts, s.Tf, detail::u32(s.n_T_adj), detail::u32(s.n_range_adj),
                                                             detail::u32(s.bin_size), s.start_range, b.seed));
        });
    a.own_stop = {StopCause::iteration_limit, "annealing_schedule"};
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<CompassSettings> t = [] {
      SettingsTable<CompassSettings> s;
      s.real("start_range", &CompassSettings::start_range, "starting range, as a fraction of the box", 1e-12, 1)
          .real("stop_range", &CompassSettings::stop_range, "stops when the range falls below this", 1e-15, 1)
          .real("reduction_coeff", &CompassSettings::reduction_coeff, "range reduction on failure", 1e-6, 0.999999);
      return s;
    }();
    Algorithm a = algorithm<CompassSettings>(
        "compass_search", "compass search from the best initial point (stops at stop_range)", t, Run::whole,
        [](const CompassSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::compass_search(detail::u32(std::min<std::int64_t>(b.budget, 4'000'000'000)), s.start_range,
                                                        s.stop_range, s.reduction_coeff));
        });
    a.own_stop = {StopCause::converged, "stop_range"};
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<IhsSettings> t = [] {
      SettingsTable<IhsSettings> s;
      s.real("phmcr", &IhsSettings::phmcr, "probability of choosing from memory", 0, 1)
          .real("ppar_min", &IhsSettings::ppar_min, "minimum pitch adjustment rate", 0, 1)
          .real("ppar_max", &IhsSettings::ppar_max, "maximum pitch adjustment rate", 0, 1)
          .real("bw_min", &IhsSettings::bw_min, "minimum distance bandwidth (unit box)", 1e-15, 1)
          .real("bw_max", &IhsSettings::bw_max, "maximum distance bandwidth (unit box)", 1e-15, 1);
      return s;
    }();
    Algorithm a = algorithm<IhsSettings>("ihs", "improved harmony search (one new point per generation; constrained form)",
                                         t, Run::whole, [](const IhsSettings& s, const Build& b) {
                                           return pagmo::algorithm(
                                               pagmo::ihs(b.gen, s.phmcr, s.ppar_min, s.ppar_max, s.bw_min, s.bw_max, b.seed));
                                         });
    a.takes_constraints = true;
    a.per_generation = [](std::size_t) { return 1.0; };
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<GacoSettings> t = [] {
      SettingsTable<GacoSettings> s;
      s.integer("ker", &GacoSettings::ker, "solutions kept in the archive (at most the population)", 1, 1e6)
          .real("q", &GacoSettings::q, "convergence speed parameter", 0, 1e6)
          .real("oracle", &GacoSettings::oracle, "oracle parameter of the penalty (0: automatic)", -1e300, 1e300)
          .real("acc", &GacoSettings::acc, "accuracy parameter of the penalty", 0, 1e6)
          .integer("threshold", &GacoSettings::threshold, "generation from which the focus starts", 1, 1e9)
          .integer("n_gen_mark", &GacoSettings::n_gen_mark, "standard deviation convergence speed", 1, 1e9)
          .integer("impstop", &GacoSettings::impstop, "generations without improvement before it stops", 1, 4e9)
          .integer("evalstop", &GacoSettings::evalstop, "evaluations without improvement before it stops", 1, 4e9)
          .real("focus", &GacoSettings::focus, "focus parameter (0: none)", 0, 1e6);
      return s;
    }();
    Algorithm a = algorithm<GacoSettings>(
        "gaco", "extended ant colony optimization (constrained form; the population is evaluated as one batch)", t,
        Run::by_generation, [](const GacoSettings& s, const Build& b) {
          pagmo::gaco g(b.gen, detail::u32(s.ker), s.q, s.oracle, s.acc, detail::u32(s.threshold), detail::u32(s.n_gen_mark), detail::u32(s.impstop),
                        detail::u32(s.evalstop), s.focus, true, b.seed);
          if (b.batch) g.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
          return pagmo::algorithm(std::move(g));
        });
    a.takes_constraints = true;
    a.check = [](const Options& own, const Options& common) {
      if (own.integer("ker") <= common.integer("population")) return;
      SourceLocation where = own.where("ker");
      if (where.file.empty()) where = common.where("population");
      throw InputError(where, "optimizer.options.gaco.ker",
                       std::to_string(own.integer("ker")) + " exceeds the population (" +
                           std::to_string(common.integer("population")) + "); gaco's archive must fit in it");
    };
    list.push_back(std::move(a));
  }
  {
    Algorithm a = algorithm<NoSettings>("gwo", "grey wolf optimizer", none, Run::whole,
                                        [](const NoSettings&, const Build& b) {
                                          return pagmo::algorithm(pagmo::gwo(b.gen, b.seed));
                                        });
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<MbhSettings> t = [] {
      SettingsTable<MbhSettings> s;
      s.text("inner", &MbhSettings::inner, "the algorithm monotonic basin hopping runs from each perturbed point (any but mbh)")
          .integer("inner_generations", &MbhSettings::inner_generations,
                   "generations of the inner algorithm per hop (compass_search: evaluations)", 1, 1e9)
          .integer("stop", &MbhSettings::stop, "consecutive hops without improvement before it stops", 1, 1e9)
          .real("perturb", &MbhSettings::perturb, "perturbation, as a fraction of the box", 1e-12, 1);
      return s;
    }();
    Algorithm a = algorithm<MbhSettings>(
        "mbh", "monotonic basin hopping around another algorithm (option mbh.inner, with its default settings)", t,
        Run::whole, [](const MbhSettings& s, const Build& b) {
          const Algorithm& inner = find_algorithm(s.inner, {});
          if (inner.wraps_another) throw InputError({}, "optimizer.options.mbh.inner", "mbh cannot hop around itself");
          const Options defaults = Options::resolve(inner.specs, {}, "optimizer.options.mbh");
          pagmo::algorithm local =
              inner.make(defaults, Build{detail::u32(s.inner_generations), s.inner_generations, b.seed ^ 0x9e3779b9u, b.batch});
          return pagmo::algorithm(pagmo::mbh(std::move(local), detail::u32(s.stop), s.perturb, b.seed));
        });
    a.wraps_another = true;
    a.own_stop = {StopCause::converged, "mbh_stop"};
    list.push_back(std::move(a));
  }
  return list;
}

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
  static const Choices<std::string> methods{{"death", "death penalty"}, {"kuri", "kuri"}, {"weighted", "weighted"},
                                            {"ignore_c", "ignore_c"},   {"ignore_o", "ignore_o"}};
  return methods;
}

std::vector<OptionSpec> common_specs() {
  std::vector<OptionSpec> specs{
      {"population", OptionType::integer, std::int64_t{20},
       "individuals (pagmo has no default; single-point algorithms start from the best of them)", {}, 1, 1e6},
      {"start", OptionType::text, std::string("random"),
       "random: the initial population uniform in the box; best: the best point so far (a chain's previous stage) "
       "replaces its first member",
       {"random", "best"}},
      {"generations", OptionType::integer, std::int64_t{0},
       "generations at most (0: until the budget; 100 when the budget has no evaluation limit)", {}, 0, 1e9},
      {"form", OptionType::text, std::string("auto"),
       "problem form: auto (constrained for gaco, ihs and cstrs, else fitness), fitness, constrained, unconstrained",
       {"auto", "fitness", "constrained", "unconstrained"}},
      {"unconstrain", OptionType::text, std::string("death"), "form unconstrained: pagmo's unconstrain method",
       {"death", "kuri", "weighted", "ignore_c", "ignore_o"}},
      {"penalty_weight", OptionType::real, 1.0, "unconstrain weighted: the weight of every constraint", {}, 0, 1e300},
      {"cstrs", OptionType::boolean, false,
       "run the algorithm inside pagmo's cstrs_self_adaptive (self-adaptive constraint handling; constrained form)", {}},
      {"ftol", OptionType::real, 0.0,
       "de, sade, de1220, cmaes, xnes: stop when the population's fitness spread is below this (0: off; pagmo's 1e-6 "
       "stops runs on the infeasible plateau, where every point scores 0)",
       {}, 0, 1e300},
      {"xtol", OptionType::real, 0.0,
       "de, sade, de1220, cmaes, xnes: stop when best and worst differ by less than this in the unit box (0: off)", {}, 0,
       1e300},
      {"constraint_tolerance", OptionType::real, 0.0, "constrained form: tolerance of c_i <= 0 as pagmo ranks points", {}, 0,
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
  if (requested == "auto") form_ = constrained_capable ? PagmoForm::constrained : PagmoForm::fitness;
  else if (requested == "fitness") form_ = PagmoForm::fitness;
  else if (requested == "unconstrained") form_ = PagmoForm::unconstrained;
  else form_ = PagmoForm::constrained;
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
      const auto at = [](const std::vector<double>& v, std::size_t k) { return v.begin() + static_cast<std::ptrdiff_t>(k); };
      pagmo::vector_double x(at(flat, i * n), at(flat, (i + 1) * n));
      if (batch) pop.push_back(x, pagmo::vector_double(at(f, i * w), at(f, (i + 1) * w)));
      else pop.push_back(x);  // evaluated through unconstrain, one by one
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
  try {
    if (a.run == Run::whole) {
      // Enough generations to spend the budget (the budget ends the run at its exact count).
      std::int64_t gen = own_limit;
      if (gen == 0)
        gen = unlimited ? 100
                        : static_cast<std::int64_t>(std::ceil(static_cast<double>(remaining) / a.per_generation(np))) + 1;
      pagmo::algorithm algo = a.make(own_, Build{detail::u32(std::min<std::int64_t>(gen, 4'000'000'000)),
                                                 unlimited ? 100'000 : remaining, algorithm_seed, batch});
      pop = evolve(algo, pop);
      return a.own_stop;
    }
    const std::int64_t limit = own_limit > 0 ? own_limit : (unlimited ? 100 : std::numeric_limits<std::int64_t>::max());
    const double ftol = options_.real("ftol"), xtol = options_.real("xtol");
    // An algorithm that carries nothing from one generation to the next but its population and its
    // random engine (Algorithm::memoryless: DE with donors all drawn at random): one evolve of many
    // generations is the same run as an evolve per generation, without pagmo's preamble to each
    // call (it copies the population's vectors three times over). The evaluator records the
    // generations; the budget still ends the run at its exact count.
    if (record && ftol == 0.0 && xtol == 0.0 && a.memoryless(own_)) {
      if (objective.done()) return {};
      const std::int64_t gen =
          unlimited ? limit
                    : std::min(limit, (remaining + static_cast<std::int64_t>(np) - 1) / static_cast<std::int64_t>(np) + 1);
      pagmo::algorithm algo = a.make(own_, Build{detail::u32(std::min<std::int64_t>(gen, 4'000'000'000)), remaining, algorithm_seed, batch});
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
  entry.options.push_back(OptionSpec{"algorithm", OptionType::text, std::string("de"), "pagmo algorithm",
                                     pagmo_algorithm_names()});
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
