#include "pagmo_catalogue.hpp"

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
#include <limits>

#include "pagmo_support.hpp"
#include "sextic/support/settings.hpp"

namespace sextic::pagmo_catalogue {
namespace {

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

std::vector<Algorithm> make_algorithms() {
  std::vector<Algorithm> list;
  {
    static const SettingsTable<DeSettings> t = [] {
      SettingsTable<DeSettings> s;
      s.real("F", &DeSettings::F, "weight coefficient", 0, 2)
          .real("CR", &DeSettings::CR, "crossover probability", 0, 1)
          .integer("variant", &DeSettings::variant, "mutation variant, 1..10 (pagmo's numbering; 2: rand/1/exp)", 1,
                   10);
      return s;
    }();
    Algorithm a = algorithm<DeSettings>(
        "de", "differential evolution (Storn and Price)", t, Run::by_generation,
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
    Algorithm a =
        algorithm<SadeSettings>("sade", "self-adaptive differential evolution (jDE / iDE)", t, Run::by_generation,
                                [](const SadeSettings& s, const Build& b) {
                                  return pagmo::algorithm(pagmo::sade(
                                      b.gen, detail::u32(s.variant), detail::u32(s.variant_adptv), 0, 0, true, b.seed));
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
          return pagmo::algorithm(pagmo::de1220(b.gen, pagmo::de1220_statics<void>::allowed_variants,
                                                detail::u32(s.variant_adptv), 0, 0, true, b.seed));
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
        .integer("neighb_type", &PsoSettings::neighb_type,
                 "swarm topology: 1 gbest, 2 lbest, 3 Von Neumann, 4 adaptive random", 1, 4)
        .integer("neighb_param", &PsoSettings::neighb_param, "topology parameter (lbest: neighbours)", 1, 1e6);
    return s;
  }();
  list.push_back(algorithm<PsoSettings>(
      "pso", "particle swarm optimization", pso_table, Run::by_generation, [](const PsoSettings& s, const Build& b) {
        return pagmo::algorithm(pagmo::pso(b.gen, s.omega, s.eta1, s.eta2, s.max_vel, detail::u32(s.variant),
                                           detail::u32(s.neighb_type), detail::u32(s.neighb_param), true, b.seed));
      }));
  list.push_back(algorithm<PsoSettings>(
      "pso_gen", "particle swarm optimization, generational (the whole swarm is evaluated as one batch)", pso_table,
      Run::by_generation, [](const PsoSettings& s, const Build& b) {
        pagmo::pso_gen p(b.gen, s.omega, s.eta1, s.eta2, s.max_vel, detail::u32(s.variant), detail::u32(s.neighb_type),
                         detail::u32(s.neighb_param), true, b.seed);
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
    Algorithm a =
        algorithm<CmaesSettings>("cmaes", "covariance matrix adaptation evolution strategy", t, Run::by_generation,
                                 [](const CmaesSettings& s, const Build& b) {
                                   return pagmo::algorithm(pagmo::cmaes(b.gen, s.cc, s.cs, s.c1, s.cmu, s.sigma0, 0, 0,
                                                                        true, s.force_bounds, b.seed));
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
    Algorithm a =
        algorithm<XnesSettings>("xnes", "exponential natural evolution strategies", t, Run::by_generation,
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
    Algorithm a = algorithm<BeeSettings>(
        "bee_colony", "artificial bee colony (ABC)", t, Run::whole, [](const BeeSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::bee_colony(b.gen, detail::u32(s.limit), b.seed));
        });
    a.per_generation = [](std::size_t np) { return 2.0 * static_cast<double>(np); };  // employed and onlooker bees
    list.push_back(std::move(a));
  }
  static const SettingsTable<NoSettings> none;
  {
    Algorithm a = algorithm<NoSettings>(
        "sea", "(N+1)-ES simple evolutionary algorithm: one child per generation", none, Run::by_generation,
        [](const NoSettings&, const Build& b) { return pagmo::algorithm(pagmo::sea(b.gen, b.seed)); });
    a.per_generation = [](std::size_t) { return 1.0; };
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<SgaSettings> t = [] {
      SettingsTable<SgaSettings> s;
      s.real("cr", &SgaSettings::cr, "crossover probability", 0, 1)
          .real("eta_c", &SgaSettings::eta_c, "distribution index of sbx crossover", 1, 100)
          .real("m", &SgaSettings::m, "mutation probability", 0, 1)
          .real("param_m", &SgaSettings::param_m,
                "mutation parameter (polynomial: index; gaussian: std. dev. in the box)", 0, 100)
          .integer("param_s", &SgaSettings::param_s, "selection parameter (tournament size; truncated: survivors)", 1,
                   1e6)
          .choice("crossover", &SgaSettings::crossover,
                  Choices<std::string>{
                      {"exponential", "exponential"}, {"binomial", "binomial"}, {"single", "single"}, {"sbx", "sbx"}},
                  "crossover operator")
          .choice("mutation", &SgaSettings::mutation,
                  Choices<std::string>{{"polynomial", "polynomial"}, {"gaussian", "gaussian"}, {"uniform", "uniform"}},
                  "mutation operator")
          .choice("selection", &SgaSettings::selection,
                  Choices<std::string>{{"tournament", "tournament"}, {"truncated", "truncated"}}, "selection");
      return s;
    }();
    list.push_back(algorithm<SgaSettings>(
        "sga", "pagmo's simple genetic algorithm", t, Run::by_generation, [](const SgaSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::sga(b.gen, s.cr, s.eta_c, s.m, s.param_m, detail::u32(s.param_s), s.crossover,
                                             s.mutation, s.selection, b.seed));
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
        "simulated_annealing",
        "Corana's simulated annealing from the best initial point (its schedule fixes its length)", t, Run::whole,
        [](const SaSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::simulated_annealing(s.Ts, s.Tf, detail::u32(s.n_T_adj),
                                                             detail::u32(s.n_range_adj), detail::u32(s.bin_size),
                                                             s.start_range, b.seed));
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
          return pagmo::algorithm(pagmo::compass_search(detail::u32(std::min<std::int64_t>(b.budget, 4'000'000'000)),
                                                        s.start_range, s.stop_range, s.reduction_coeff));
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
    Algorithm a = algorithm<IhsSettings>(
        "ihs", "improved harmony search (one new point per generation; constrained form)", t, Run::whole,
        [](const IhsSettings& s, const Build& b) {
          return pagmo::algorithm(pagmo::ihs(b.gen, s.phmcr, s.ppar_min, s.ppar_max, s.bw_min, s.bw_max, b.seed));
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
          pagmo::gaco g(b.gen, detail::u32(s.ker), s.q, s.oracle, s.acc, detail::u32(s.threshold),
                        detail::u32(s.n_gen_mark), detail::u32(s.impstop), detail::u32(s.evalstop), s.focus, true,
                        b.seed);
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
    Algorithm a = algorithm<NoSettings>(
        "gwo", "grey wolf optimizer", none, Run::whole,
        [](const NoSettings&, const Build& b) { return pagmo::algorithm(pagmo::gwo(b.gen, b.seed)); });
    list.push_back(std::move(a));
  }
  {
    static const SettingsTable<MbhSettings> t = [] {
      SettingsTable<MbhSettings> s;
      s.text("inner", &MbhSettings::inner,
             "the algorithm monotonic basin hopping runs from each perturbed point (any but mbh)")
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
          pagmo::algorithm local = inner.make(
              defaults, Build{detail::u32(s.inner_generations), s.inner_generations, b.seed ^ 0x9e3779b9u, b.batch});
          return pagmo::algorithm(pagmo::mbh(std::move(local), detail::u32(s.stop), s.perturb, b.seed));
        });
    a.wraps_another = true;
    a.own_stop = {StopCause::converged, "mbh_stop"};
    list.push_back(std::move(a));
  }
  return list;
}

}  // namespace

// One evolve of any algorithm above, the population moved in and out (pagmo_support.hpp).
pagmo::population evolve(const pagmo::algorithm& algo, pagmo::population& pop) {
  return detail::evolve_moving<pagmo::de, pagmo::sade, pagmo::de1220, pagmo::pso, pagmo::pso_gen, pagmo::cmaes,
                               pagmo::xnes, pagmo::sea, pagmo::sga, pagmo::gaco, pagmo::cstrs_self_adaptive,
                               pagmo::bee_colony, pagmo::simulated_annealing, pagmo::compass_search, pagmo::ihs,
                               pagmo::gwo, pagmo::mbh>(algo, pop);
}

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

}  // namespace sextic::pagmo_catalogue
