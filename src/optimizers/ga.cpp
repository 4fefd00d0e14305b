#include "sextic/optimizers/ga.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sextic {
namespace {

std::vector<std::size_t> ranking(std::span<const double> scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable, and NaN sorts last, so ties and bad values cannot make the order depend on anything
  // but the scores.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double x = scores[a], y = scores[b];
    if (std::isnan(x)) return false;
    if (std::isnan(y)) return true;
    return x < y;
  });
  return order;
}

std::vector<double> cumulative(std::span<const double> expectation) {
  std::vector<double> wheel(expectation.size());
  std::partial_sum(expectation.begin(), expectation.end(), wheel.begin());
  return wheel;
}

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(GaSettings settings, SourceLocation where) : settings_(std::move(settings)) {
  if (settings_.elite_count >= settings_.population)
    throw InputError(std::move(where), "optimizer.options.elite_count",
                     "must be below the population (" + std::to_string(settings_.population) + ")");
}

GeneticAlgorithm::Composition GeneticAlgorithm::composition(const GaSettings& s) {
  Composition c;
  c.elites = static_cast<std::size_t>(std::min(s.elite_count, s.population));
  const std::size_t rest = static_cast<std::size_t>(s.population) - c.elites;
  c.crossover = static_cast<std::size_t>(std::lround(s.crossover_fraction * static_cast<double>(rest)));
  c.mutation = rest - c.crossover;
  return c;
}

std::vector<double> GeneticAlgorithm::rank_scaling(std::span<const double> scores, std::size_t parents) {
  const std::vector<std::size_t> order = ranking(scores);
  std::vector<double> expectation(scores.size());
  double total = 0.0;
  for (std::size_t r = 0; r < order.size(); ++r) {
    expectation[order[r]] = 1.0 / std::sqrt(static_cast<double>(r + 1));
    total += expectation[order[r]];
  }
  for (double& e : expectation) e *= static_cast<double>(parents) / total;
  return expectation;
}

std::vector<double> GeneticAlgorithm::proportional_scaling(std::span<const double> scores, std::size_t parents) {
  // For minimization: proportional to how far below the worst finite score a point is.
  double worst = -std::numeric_limits<double>::infinity();
  for (double s : scores)
    if (std::isfinite(s)) worst = std::max(worst, s);
  std::vector<double> expectation(scores.size(), 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (std::isfinite(scores[i])) expectation[i] = worst - scores[i];
    total += expectation[i];
  }
  if (!(total > 0.0)) {  // all equal: every point equally likely
    std::fill(expectation.begin(), expectation.end(), 1.0);
    total = static_cast<double>(scores.size());
  }
  for (double& e : expectation) e *= static_cast<double>(parents) / total;
  return expectation;
}

std::vector<std::size_t> GeneticAlgorithm::select_roulette(std::span<const double> expectation, std::size_t count,
                                                           Random& random) {
  const std::vector<double> wheel = cumulative(expectation);
  std::vector<std::size_t> chosen(count);
  for (auto& c : chosen) {
    const double r = random.uniform() * wheel.back();
    const auto it = std::upper_bound(wheel.begin(), wheel.end(), r);
    c = std::min<std::size_t>(static_cast<std::size_t>(it - wheel.begin()), wheel.size() - 1);
  }
  return chosen;
}

std::vector<std::size_t> GeneticAlgorithm::select_stochastic_uniform(std::span<const double> expectation,
                                                                     std::size_t count, Random& random) {
  const std::vector<double> wheel = cumulative(expectation);
  const double step = wheel.back() / static_cast<double>(count);
  double position = random.uniform() * step;
  std::vector<std::size_t> chosen(count);
  std::size_t j = 0;
  for (auto& c : chosen) {
    while (j + 1 < wheel.size() && wheel[j] <= position) ++j;
    c = j;
    position += step;
  }
  return chosen;
}

std::vector<std::size_t> GeneticAlgorithm::select_tournament(std::span<const double> expectation, std::size_t count,
                                                             std::size_t size, Random& random) {
  std::vector<std::size_t> chosen(count);
  for (auto& c : chosen) {
    std::size_t best = random.below(expectation.size());
    for (std::size_t k = 1; k < size; ++k) {
      const std::size_t candidate = random.below(expectation.size());
      if (expectation[candidate] > expectation[best]) best = candidate;
    }
    c = best;
  }
  return chosen;
}

std::int64_t GeneticAlgorithm::planned_generations(const GaSettings& s, std::int64_t remaining, bool has_budget) {
  if (s.generations > 0) return s.generations;
  if (remaining == std::numeric_limits<std::int64_t>::max())
    return has_budget ? std::numeric_limits<std::int64_t>::max() : kPaperGenerations;
  const std::int64_t children = std::max<std::int64_t>(1, s.population - s.elite_count);
  return std::max(kPaperGenerations, (remaining - s.population) / children);
}

std::map<std::string, OptionValue> GeneticAlgorithm::resolved_options() const {
  if (planned_ == 0) return {};
  return {{"generations", planned_}};
}

StopReason GeneticAlgorithm::minimize(Objective& objective, std::uint64_t seed) {
  const GaSettings& s = settings_;
  // Under a budget the GA runs until the budget (whole generations), not to a default of its own.
  const std::int64_t generations = planned_generations(s, objective.remaining(), objective.has_budget());
  const bool until_time = generations == std::numeric_limits<std::int64_t>::max();
  // The gaussian mutation's shrink needs a horizon: the planned generations, or the paper's 20 when
  // a time budget ends the run (the std. dev. then stays at its last value).
  const std::int64_t horizon = until_time ? kPaperGenerations : generations;
  planned_ = until_time ? 0 : generations;
  Random random(seed);
  const std::size_t n = objective.dimension();
  const auto lo = objective.lower();
  const auto hi = objective.upper();
  const std::size_t size = static_cast<std::size_t>(s.population);
  const Composition comp = composition(s);

  std::vector<std::vector<double>> population(size, std::vector<double>(n));
  for (auto& x : population)
    for (std::size_t j = 0; j < n; ++j) x[j] = random.uniform(lo[j], hi[j]);
  // Drawn like the others, then replaced, so that the rest of the population does not change.
  if (s.start == GaStart::quintic)
    for (std::size_t j = 0; j < n; ++j) population[0][j] = std::clamp(0.0, lo[j], hi[j]);
  if (s.start == GaStart::best && objective.best_point().size() == n)
    for (std::size_t j = 0; j < n; ++j) population[0][j] = std::clamp(objective.best_point()[j], lo[j], hi[j]);
  std::vector<double> scores(size);
  objective.evaluate_batch(population, scores);
  objective.record_generation(0, scores);

  std::vector<double> best_per_generation{*std::min_element(scores.begin(), scores.end())};
  double step = 1.0;  // adaptive-feasible mutation step, as a fraction of the bound range
  std::vector<std::vector<double>> kids(size - comp.elites, std::vector<double>(n));
  std::vector<double> kid_scores(kids.size());

  for (std::int64_t generation = 1; generation <= generations; ++generation) {
    if (objective.done()) return {};  // the budget says why
    const std::vector<std::size_t> order = ranking(scores);
    const std::vector<double> expectation = s.scaling == GaScaling::rank ? rank_scaling(scores, comp.parents())
                                                                         : proportional_scaling(scores, comp.parents());
    std::vector<std::size_t> parents;
    switch (s.selection) {
      case GaSelection::roulette: parents = select_roulette(expectation, comp.parents(), random); break;
      case GaSelection::stochastic_uniform:
        parents = select_stochastic_uniform(expectation, comp.parents(), random);
        break;
      case GaSelection::tournament:
        parents = select_tournament(expectation, comp.parents(), static_cast<std::size_t>(s.tournament_size), random);
        break;
    }
    random.shuffle(parents);

    // Crossover children from consecutive pairs of parents.
    for (std::size_t k = 0; k < comp.crossover; ++k) {
      const auto& a = population[parents[2 * k]];
      const auto& b = population[parents[2 * k + 1]];
      auto& child = kids[k];
      switch (s.crossover) {
        case GaCrossover::scattered:
          for (std::size_t j = 0; j < n; ++j) child[j] = random.uniform() < 0.5 ? a[j] : b[j];
          break;
        case GaCrossover::intermediate:
          for (std::size_t j = 0; j < n; ++j)
            child[j] = std::clamp(a[j] + random.uniform() * s.intermediate_ratio * (b[j] - a[j]), lo[j], hi[j]);
          break;
        case GaCrossover::arithmetic: {
          const double w = random.uniform();
          for (std::size_t j = 0; j < n; ++j) child[j] = w * a[j] + (1.0 - w) * b[j];
          break;
        }
      }
    }

    // Mutation children.
    if (s.mutation == GaMutation::adaptive_feasible && generation > 1) {
      const bool improved = best_per_generation.back() < best_per_generation[best_per_generation.size() - 2];
      step = improved ? std::min(1.0, step * 4.0) : std::max(1e-12, step / 4.0);
    }
    const double sigma =
        s.mutation_scale * (1.0 - s.mutation_shrink * static_cast<double>(std::min(generation, horizon) - 1) /
                                      static_cast<double>(std::max<std::int64_t>(1, horizon)));
    std::vector<double> direction(n);
    for (std::size_t k = 0; k < comp.mutation; ++k) {
      const auto& parent = population[parents[2 * comp.crossover + k]];
      auto& child = kids[comp.crossover + k];
      if (s.mutation == GaMutation::adaptive_feasible) {
        // A random direction in bound-normalized space; the step halves until the child is
        // within the bounds, so no child ever leaves them.
        double norm = 0.0;
        for (double& d : direction) {
          d = random.normal();
          norm += d * d;
        }
        norm = std::sqrt(norm);
        double t = step;
        bool inside = false;
        for (int attempt = 0; attempt < 40 && !inside; ++attempt, t *= 0.5) {
          inside = true;
          for (std::size_t j = 0; j < n; ++j) {
            child[j] = parent[j] + t * direction[j] / norm * (hi[j] - lo[j]);
            inside = inside && child[j] >= lo[j] && child[j] <= hi[j];
          }
        }
        if (!inside) child = parent;
      } else {  // gaussian, clipped to the bounds
        for (std::size_t j = 0; j < n; ++j)
          child[j] = std::clamp(parent[j] + std::max(0.0, sigma) * (hi[j] - lo[j]) * random.normal(), lo[j], hi[j]);
      }
    }

    objective.evaluate_batch(kids, kid_scores);
    std::vector<std::vector<double>> next;
    std::vector<double> next_scores;
    next.reserve(size);
    next_scores.reserve(size);
    for (std::size_t e = 0; e < comp.elites; ++e) {
      next.push_back(population[order[e]]);
      next_scores.push_back(scores[order[e]]);
    }
    for (std::size_t k = 0; k < kids.size(); ++k) {
      next.push_back(kids[k]);
      next_scores.push_back(kid_scores[k]);
    }
    population.swap(next);
    scores.swap(next_scores);
    objective.record_generation(generation, scores);
    if (until_time) planned_ = generation;  // reported: the generations the time allowed (the last may be cut short)
    best_per_generation.push_back(
        std::min(best_per_generation.back(), *std::min_element(scores.begin(), scores.end())));

    if (s.stall_generations > 0 && generation >= s.stall_generations) {
      const double now = best_per_generation.back();
      const double then =
          best_per_generation[best_per_generation.size() - 1 - static_cast<std::size_t>(s.stall_generations)];
      if (then - now <= s.function_tolerance * std::max(1.0, std::abs(now)))
        return {StopCause::converged, "stall_generations"};
    }
  }
  return {StopCause::iteration_limit, "generations"};
}

const SettingsTable<GaSettings>& GeneticAlgorithm::settings_table() {
  static const SettingsTable<GaSettings> table = [] {
    using S = GaSettings;
    SettingsTable<S> t;
    t.integer("population", &S::population, "individuals per generation", 2, 1e6)
        .integer("generations", &S::generations,
                 "generations after the initial population (0: as many whole generations as the evaluation budget "
                 "holds, at least 20; until a time budget ends the run; 20 without a budget)",
                 0, 1e7)
        .integer("elite_count", &S::elite_count, "best individuals copied unchanged", 0, 1e6)
        .real("crossover_fraction", &S::crossover_fraction, "share of the non-elite children made by crossover", 0, 1)
        .choice("selection", &S::selection,
                Choices<GaSelection>{{"roulette", GaSelection::roulette},
                                     {"stochastic_uniform", GaSelection::stochastic_uniform},
                                     {"tournament", GaSelection::tournament}},
                "parent selection")
        .integer("tournament_size", &S::tournament_size, "players per tournament", 2, 1000)
        .choice("scaling", &S::scaling,
                Choices<GaScaling>{{"rank", GaScaling::rank}, {"proportional", GaScaling::proportional}},
                "fitness scaling feeding the selection")
        .choice("crossover", &S::crossover,
                Choices<GaCrossover>{{"scattered", GaCrossover::scattered},
                                     {"intermediate", GaCrossover::intermediate},
                                     {"arithmetic", GaCrossover::arithmetic}},
                "crossover operator")
        .real("intermediate_ratio", &S::intermediate_ratio, "intermediate crossover: child = a + U(0,1)*ratio*(b - a)",
              0, 10)
        .choice("mutation", &S::mutation,
                Choices<GaMutation>{{"adaptive_feasible", GaMutation::adaptive_feasible},
                                    {"gaussian", GaMutation::gaussian}},
                "mutation operator")
        .real("mutation_scale", &S::mutation_scale, "gaussian: initial std. dev. as a fraction of the bound range", 0,
              10)
        .real("mutation_shrink", &S::mutation_shrink, "gaussian: fraction by which the std. dev. shrinks by the end", 0,
              1)
        .integer("stall_generations", &S::stall_generations,
                 "stop when the best improves by less than function_tolerance over this many generations (0: never)", 0,
                 1e7)
        .real("function_tolerance", &S::function_tolerance, "relative improvement that counts for the stall test", 0,
              1)
        .choice("start", &S::start,
                Choices<GaStart>{{"random", GaStart::random}, {"quintic", GaStart::quintic}, {"best", GaStart::best}},
                "initial population: uniform in the bounds, or its first member at x = 0 (G = 0; a B-spline's "
                "S-curve on the straight joint-space line), or at the best point so far (a chain's earlier stage; a "
                "chain sets it for a later GA stage), clamped to the bounds");
    return t;
  }();
  return table;
}

OptimizerEntry GeneticAlgorithm::registry_entry() {
  OptimizerEntry entry;
  entry.name = "ga";
  entry.description =
      "the paper's genetic algorithm (MATLAB ga semantics: elites, rank scaling, roulette, "
      "scattered crossover, adaptive feasible mutation)";
  entry.options = settings_table().specs();
  entry.make = [](const Options& o) {
    return std::make_unique<GeneticAlgorithm>(
        settings_table().read(o), o.where("elite_count").file.empty() ? o.where("population") : o.where("elite_count"));
  };
  return entry;
}

}  // namespace sextic
