#pragma once
// One run of a named optimizer on a trajectory problem: the settings (name, options, budget, seed,
// threads), the result (the best point and its exact evaluation, the counts, the records) and
// run_optimizer(), which plan, bench, the chain's callers and Python all go through.

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {

struct OptimizerResult {
  std::string optimizer;
  std::map<std::string, OptionValue> options;
  std::uint64_t seed = 0;
  std::size_t threads = 1;
  std::vector<double> params;  // best G found
  Evaluation evaluation;       // its exact evaluation
  std::int64_t evaluations = 0;
  std::int64_t clipped_evaluations = 0;  // of points outside the bounds, evaluated clamped (Objective::admit)
  double wall_seconds = 0.0;
  StopReason stop_reason;
  std::vector<HistoryPoint> history;
  std::vector<GenerationRecord> generations;
  std::map<std::string, std::string> files;  // the solver's own output files (Optimizer::output_files)
};

struct RunSettings {
  std::string optimizer;  // registry name
  RawOptions options;
  SourceLocation where;  // of the optimizer's name, for messages
  Budget budget;
  const std::atomic<bool>* stop = nullptr;  // set by a signal: end the run as soon as possible
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores
  Observer* observer = nullptr;
};

// Builds the named optimizer (InputError on an unknown name or a bad option), runs it on the
// problem and evaluates the best point exactly.
OptimizerResult run_optimizer(const TrajectoryProblem& problem, const RunSettings& settings);

}  // namespace sextic
