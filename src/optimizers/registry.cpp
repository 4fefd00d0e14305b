#include <algorithm>
#include <stdexcept>

#include "sextic/optimizers/chain.hpp"
#include "sextic/optimizers/ga.hpp"
#include "sextic/optimizers/optimizer.hpp"
#include "sextic/optimizers/run.hpp"

namespace sextic {

OptimizerRegistry::OptimizerRegistry() : NamedRegistry("optimizer") {
  // The core's solvers are listed here rather than self-registered from their own files: a static
  // registrar in a static library is dropped by the linker when nothing else references its file.
  // The optional back ends are added by register_backends() (sextic/backends.hpp).
  add(GeneticAlgorithm::registry_entry());
  add(ChainOptimizer::registry_entry());
}

OptimizerRegistry& OptimizerRegistry::instance() {
  static OptimizerRegistry registry;
  return registry;
}

Options OptimizerEntry::resolve(const RawOptions& raw, const std::string& field) const {
  return passthrough_prefix.empty() ? Options::resolve(options, raw, field)
                                    : Options::resolve_with_extra(options, raw, field, passthrough_prefix);
}

const OptimizerEntry& find_optimizer(const std::string& name, const SourceLocation& where, const std::string& field) {
  const OptimizerRegistry& registry = OptimizerRegistry::instance();
  const OptimizerEntry* entry = registry.find(name);
  if (!entry) throw InputError(where, field, registry.unknown(name));
  return *entry;
}

bool runs_serialized(const std::string& optimizer, const RawOptions& options) {
  const OptimizerEntry* entry = OptimizerRegistry::instance().find(optimizer);
  if (!entry) return false;
  if (entry->traits.serialized) return true;
  if (entry->traits.runs_others && entry->inner_optimizers)
    for (const std::string& inner : entry->inner_optimizers(options)) {
      const OptimizerEntry* e = OptimizerRegistry::instance().find(inner);
      // An optimizer that runs others cannot be one of them (a chain cannot hold a chain).
      if (e && !e->traits.runs_others && runs_serialized(inner, {})) return true;
    }
  return false;
}

bool register_optimizer(OptimizerEntry entry) {
  OptimizerRegistry::instance().add(std::move(entry));
  return true;
}

OptimizerResult run_optimizer(const TrajectoryProblem& problem, const RunSettings& settings) {
  const OptimizerEntry* entry = &find_optimizer(settings.optimizer, settings.where);
  const Options options = entry->resolve(settings.options, "optimizer.options");
  std::unique_ptr<Optimizer> optimizer = entry->make(options);
  ThreadPool pool(settings.threads);
  Objective objective(problem, settings.budget, pool, settings.observer, settings.stop);
  const StopReason own_reason = optimizer->minimize(objective, settings.seed);

  OptimizerResult result;
  result.optimizer = entry->name;
  result.options = options.values();
  for (const auto& [name, raw] : options.extra()) result.options[entry->passthrough_prefix + name] = raw.text;
  for (const auto& [name, value] : optimizer->resolved_options()) result.options[name] = value;
  result.files = optimizer->output_files();
  result.seed = settings.seed;
  result.threads = pool.size();
  result.evaluations = objective.evaluations();
  result.clipped_evaluations = objective.clipped_evaluations();
  result.wall_seconds = objective.elapsed_seconds();
  result.stop_reason = objective.budget_stop_reason().value_or(own_reason);
  result.params = objective.best_point();
  if (result.params.empty()) result.params.assign(problem.dimension(), 0.0);
  result.evaluation = problem.evaluate(result.params);
  result.history = objective.history();
  result.generations = objective.generations();
  return result;
}

}  // namespace sextic
