#pragma once
// The paper's genetic algorithm, with MATLAB `ga` semantics for a bounded problem:
//   generation 0: `population` points drawn uniformly within the bounds;
//   each generation: the `elite_count` best are copied; the rest are children of parents picked by
//   the selection function from the scaled fitness (the "expectation"): round(crossover_fraction *
//   (population - elite_count)) crossover children and the others mutation children. With the
//   paper's settings (50, 3 elites, 0.8) that is 38 crossover and 9 mutation children, from
//   2*38 + 9 = 85 parents, shuffled before they are paired.
// See docs/optimizers.md for every option and where this follows MATLAB's published behaviour.

#include <map>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/support/random.hpp"
#include "sextic/support/settings.hpp"

namespace sextic {

enum class GaSelection { roulette, stochastic_uniform, tournament };
enum class GaScaling { rank, proportional };
enum class GaCrossover { scattered, intermediate, arithmetic };
enum class GaMutation { adaptive_feasible, gaussian };
// The initial population: uniform in the bounds (the paper's), or with its first member at the
// family's zero point (G = 0, the quintic; a B-spline's S-curve along the straight joint-space line),
// or at the best point so far (a chain's earlier stage, e.g. OMPL's fitted path; uniform when none).
enum class GaStart { random, quintic, best };

// The defaults are the paper's (MATLAB's) settings; settings_table() declares each option once.
struct GaSettings {
  std::int64_t population = 50;
  // 0: the budget's (as many whole generations as the evaluation budget holds, at least the paper's
  // 20; until a time-only budget ends the run; 20 without a budget). Set, it caps the run.
  std::int64_t generations = 0;
  std::int64_t elite_count = 3;
  double crossover_fraction = 0.8;
  GaSelection selection = GaSelection::roulette;
  std::int64_t tournament_size = 4;
  GaScaling scaling = GaScaling::rank;
  GaCrossover crossover = GaCrossover::scattered;
  double intermediate_ratio = 1.0;
  GaMutation mutation = GaMutation::adaptive_feasible;
  double mutation_scale = 1.0;          // gaussian: initial std. dev. as a fraction of the bound range
  double mutation_shrink = 1.0;         // gaussian: how far the std. dev. shrinks by the last generation
  std::int64_t stall_generations = 50;  // stop when the best improves by less than tolerance over this many
  double function_tolerance = 1e-6;
  GaStart start = GaStart::random;
};

class GeneticAlgorithm final : public Optimizer {
 public:
  // `where` locates elite_count or population for the error when elites fill the population.
  explicit GeneticAlgorithm(GaSettings settings, SourceLocation where = {});
  StopReason minimize(Objective& objective, std::uint64_t seed) override;
  // The generations the run planned (result.json's options.generations), once it has run.
  std::map<std::string, OptionValue> resolved_options() const override;

  static constexpr std::int64_t kPaperGenerations = 20;  // the paper's (MATLAB's) setting
  // The generations a run plans: `generations` when set; else, from the evaluations the run has
  // left (`remaining`, max of int64 when unlimited), as many whole generations of children as fit
  // after the initial population, at least the paper's 20 (so a small budget is spent to its last
  // evaluation, as before); unlimited under a time-only budget; 20 without a budget.
  static std::int64_t planned_generations(const GaSettings& settings, std::int64_t remaining, bool has_budget);

  static OptimizerEntry registry_entry();
  // Every option: name, description and range, bound to its GaSettings member.
  static const SettingsTable<GaSettings>& settings_table();
  const GaSettings& settings() const noexcept { return settings_; }

  struct Composition {
    std::size_t elites = 0;
    std::size_t crossover = 0;
    std::size_t mutation = 0;
    std::size_t parents() const noexcept { return 2 * crossover + mutation; }
  };
  static Composition composition(const GaSettings& settings);

  // The building blocks, exposed for testing. Scores are minimized.
  // Rank scaling: the i-th best gets 1/sqrt(i), scaled so the expectations sum to `parents`.
  static std::vector<double> rank_scaling(std::span<const double> scores, std::size_t parents);
  static std::vector<double> proportional_scaling(std::span<const double> scores, std::size_t parents);
  static std::vector<std::size_t> select_roulette(std::span<const double> expectation, std::size_t count,
                                                  Random& random);
  static std::vector<std::size_t> select_stochastic_uniform(std::span<const double> expectation, std::size_t count,
                                                            Random& random);
  static std::vector<std::size_t> select_tournament(std::span<const double> expectation, std::size_t count,
                                                    std::size_t size, Random& random);

 private:
  GaSettings settings_;
  std::int64_t planned_ = 0;  // set by minimize
};

}  // namespace sextic
