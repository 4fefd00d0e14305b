#include <algorithm>
#include <stdexcept>

#include "sextic/ga.hpp"
#include "sextic/ipopt_optimizer.hpp"
#include "sextic/nlopt_optimizer.hpp"
#include "sextic/optimizer.hpp"

namespace sextic {

OptimizerRegistry::OptimizerRegistry() : NamedRegistry("optimizer") {
  // Built-in solvers are listed here rather than self-registered from their own files: a static
  // registrar in a static library is dropped by the linker when nothing else references its file.
  add(GeneticAlgorithm::registry_entry());
  add(NloptOptimizer::registry_entry());
  add(IpoptOptimizer::registry_entry());
  add(NloptOptimizer::short_entry("crs2", "GN_CRS2_LM", "NLopt's controlled random search with local mutation (GN_CRS2_LM) on the paper's fitness"));
  add(NloptOptimizer::short_entry("isres", "GN_ISRES", "NLopt's improved stochastic ranking evolution strategy (GN_ISRES) on the constrained form"));
}

OptimizerRegistry& OptimizerRegistry::instance() {
  static OptimizerRegistry registry;
  return registry;
}

bool register_optimizer(OptimizerEntry entry) {
  OptimizerRegistry::instance().add(std::move(entry));
  return true;
}

OptimizerResult run_optimizer(const TrajectoryProblem& problem, const RunSettings& settings) {
  const OptimizerRegistry& registry = OptimizerRegistry::instance();
  const OptimizerEntry* entry = registry.find(settings.optimizer);
  if (!entry) throw InputError(settings.where, "optimizer.name", registry.unknown(settings.optimizer));
  const Options options = entry->passthrough_prefix.empty()
                              ? Options::resolve(entry->options, settings.options, "optimizer.options")
                              : Options::resolve_with_extra(entry->options, settings.options, "optimizer.options",
                                                            entry->passthrough_prefix);
  std::unique_ptr<Optimizer> optimizer = entry->make(options);
  ThreadPool pool(settings.threads);
  Objective objective(problem, settings.budget, pool, settings.observer);
  const std::string own_reason = optimizer->minimize(objective, settings.seed);

  OptimizerResult result;
  result.optimizer = entry->name;
  result.options = options.values();
  for (const auto& [name, raw] : options.extra()) result.options[entry->passthrough_prefix + name] = raw.text;
  result.seed = settings.seed;
  result.threads = pool.size();
  result.evaluations = objective.evaluations();
  result.wall_seconds = objective.elapsed_seconds();
  const std::string budget_reason = objective.budget_stop_reason();
  result.stop_reason = budget_reason.empty() ? own_reason : budget_reason;
  result.params = objective.best_point();
  if (result.params.empty()) result.params.assign(problem.dimension(), 0.0);
  result.evaluation = problem.evaluate(result.params);
  result.history = objective.history();
  result.generations = objective.generations();
  return result;
}

}  // namespace sextic
