#include "sextic/ga.hpp"

#include <algorithm>
#include <cmath>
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

std::vector<std::size_t> GeneticAlgorithm::select_tournament(std::span<const double> expectation,
                                                             std::size_t count, std::size_t size, Random& random) {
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

std::string GeneticAlgorithm::minimize(Objective& objective, std::uint64_t seed) {
  const GaSettings& s = settings_;
  Random random(seed);
  const std::size_t n = objective.dimension();
  const auto lo = objective.lower();
  const auto hi = objective.upper();
  const std::size_t size = static_cast<std::size_t>(s.population);
  const Composition comp = composition(s);

  std::vector<std::vector<double>> population(size, std::vector<double>(n));
  for (auto& x : population)
    for (std::size_t j = 0; j < n; ++j) x[j] = random.uniform(lo[j], hi[j]);
  std::vector<double> scores(size);
  objective.evaluate_batch(population, scores);
  objective.record_generation(0, scores);

  std::vector<double> best_per_generation{*std::min_element(scores.begin(), scores.end())};
  double step = 1.0;  // adaptive-feasible mutation step, as a fraction of the bound range
  std::vector<std::vector<double>> kids(size - comp.elites, std::vector<double>(n));
  std::vector<double> kid_scores(kids.size());

  for (std::int64_t generation = 1; generation <= s.generations; ++generation) {
    if (objective.done()) return "";
    const std::vector<std::size_t> order = ranking(scores);
    const std::vector<double> expectation =
        s.scaling == "rank" ? rank_scaling(scores, comp.parents()) : proportional_scaling(scores, comp.parents());
    std::vector<std::size_t> parents =
        s.selection == "roulette"             ? select_roulette(expectation, comp.parents(), random)
        : s.selection == "stochastic_uniform" ? select_stochastic_uniform(expectation, comp.parents(), random)
                                              : select_tournament(expectation, comp.parents(),
                                                                  static_cast<std::size_t>(s.tournament_size), random);
    random.shuffle(parents);

    // Crossover children from consecutive pairs of parents.
    for (std::size_t k = 0; k < comp.crossover; ++k) {
      const auto& a = population[parents[2 * k]];
      const auto& b = population[parents[2 * k + 1]];
      auto& child = kids[k];
      if (s.crossover == "scattered") {
        for (std::size_t j = 0; j < n; ++j) child[j] = random.uniform() < 0.5 ? a[j] : b[j];
      } else if (s.crossover == "intermediate") {
        for (std::size_t j = 0; j < n; ++j)
          child[j] = std::clamp(a[j] + random.uniform() * s.intermediate_ratio * (b[j] - a[j]), lo[j], hi[j]);
      } else {  // arithmetic
        const double w = random.uniform();
        for (std::size_t j = 0; j < n; ++j) child[j] = w * a[j] + (1.0 - w) * b[j];
      }
    }

    // Mutation children.
    if (s.mutation == "adaptive_feasible" && generation > 1) {
      const bool improved = best_per_generation.back() < best_per_generation[best_per_generation.size() - 2];
      step = improved ? std::min(1.0, step * 4.0) : std::max(1e-12, step / 4.0);
    }
    const double sigma = s.mutation_scale *
                         (1.0 - s.mutation_shrink * static_cast<double>(generation - 1) /
                                    static_cast<double>(std::max<std::int64_t>(1, s.generations)));
    std::vector<double> direction(n);
    for (std::size_t k = 0; k < comp.mutation; ++k) {
      const auto& parent = population[parents[2 * comp.crossover + k]];
      auto& child = kids[comp.crossover + k];
      if (s.mutation == "adaptive_feasible") {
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
    best_per_generation.push_back(std::min(best_per_generation.back(), *std::min_element(scores.begin(), scores.end())));

    if (s.stall_generations > 0 && generation >= s.stall_generations) {
      const double now = best_per_generation.back();
      const double then = best_per_generation[best_per_generation.size() - 1 - static_cast<std::size_t>(s.stall_generations)];
      if (then - now <= s.function_tolerance * std::max(1.0, std::abs(now))) return "stall_generations";
    }
  }
  return "generations";
}

OptimizerEntry GeneticAlgorithm::registry_entry() {
  OptimizerEntry entry;
  entry.name = "ga";
  entry.description = "the paper's genetic algorithm (MATLAB ga semantics: elites, rank scaling, roulette, "
                      "scattered crossover, adaptive feasible mutation)";
  entry.options = {
      {"population", OptionType::integer, std::int64_t{50}, "individuals per generation", {}, 2, 1e6},
      {"generations", OptionType::integer, std::int64_t{20}, "generations after the initial population", {}, 0, 1e7},
      {"elite_count", OptionType::integer, std::int64_t{3}, "best individuals copied unchanged", {}, 0, 1e6},
      {"crossover_fraction", OptionType::real, 0.8, "share of the non-elite children made by crossover", {}, 0, 1},
      {"selection", OptionType::text, std::string("roulette"), "parent selection",
       {"roulette", "stochastic_uniform", "tournament"}},
      {"tournament_size", OptionType::integer, std::int64_t{4}, "players per tournament", {}, 2, 1000},
      {"scaling", OptionType::text, std::string("rank"), "fitness scaling feeding the selection",
       {"rank", "proportional"}},
      {"crossover", OptionType::text, std::string("scattered"), "crossover operator",
       {"scattered", "intermediate", "arithmetic"}},
      {"intermediate_ratio", OptionType::real, 1.0, "intermediate crossover: child = a + U(0,1)*ratio*(b - a)", {}, 0,
       10},
      {"mutation", OptionType::text, std::string("adaptive_feasible"), "mutation operator",
       {"adaptive_feasible", "gaussian"}},
      {"mutation_scale", OptionType::real, 1.0, "gaussian: initial std. dev. as a fraction of the bound range", {}, 0,
       10},
      {"mutation_shrink", OptionType::real, 1.0, "gaussian: fraction by which the std. dev. shrinks by the end", {}, 0,
       1},
      {"stall_generations", OptionType::integer, std::int64_t{50},
       "stop when the best improves by less than function_tolerance over this many generations (0: never)", {}, 0,
       1e7},
      {"function_tolerance", OptionType::real, 1e-6, "relative improvement that counts for the stall test", {}, 0, 1},
  };
  entry.make = [](const Options& o) {
    GaSettings s;
    s.population = o.integer("population");
    s.generations = o.integer("generations");
    s.elite_count = o.integer("elite_count");
    s.crossover_fraction = o.real("crossover_fraction");
    s.selection = o.text("selection");
    s.tournament_size = o.integer("tournament_size");
    s.scaling = o.text("scaling");
    s.crossover = o.text("crossover");
    s.intermediate_ratio = o.real("intermediate_ratio");
    s.mutation = o.text("mutation");
    s.mutation_scale = o.real("mutation_scale");
    s.mutation_shrink = o.real("mutation_shrink");
    s.stall_generations = o.integer("stall_generations");
    s.function_tolerance = o.real("function_tolerance");
    return std::make_unique<GeneticAlgorithm>(s, o.where("elite_count").file.empty() ? o.where("population")
                                                                                     : o.where("elite_count"));
  };
  return entry;
}

}  // namespace sextic
