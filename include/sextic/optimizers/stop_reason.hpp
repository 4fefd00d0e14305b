#pragma once
// Why a run ended: a cause that programs act on, and the solver's own word for it that reports
// show (result.json's `stop_reason`, e.g. "stall_generations", "xtol_reached", "max_evaluations").

#include <optional>
#include <stdexcept>
#include <string>

namespace sextic {

enum class StopCause {
  // Set by the Objective: the budget or the user ended the run.
  interrupted,
  max_evaluations,
  max_seconds,
  target_reached,
  // Set by the solver.
  iteration_limit,  // its own limit on generations, iterations or rounds
  converged,        // its own convergence rule: a stall, a tolerance, a local optimum
  failed,           // it gave up: a failed step, a non-finite point, an error status
  other,            // anything else; the detail says what
};

struct StopReason {
  StopCause cause = StopCause::other;
  std::string detail;  // the solver's own word; empty for the budget's causes

  StopReason() = default;
  StopReason(StopCause c, std::string d = {}) : cause(c), detail(std::move(d)) {}

  // The name in outputs: the budget's causes by their names, the solver's by its detail.
  std::string name() const;
  bool from_budget() const noexcept { return cause <= StopCause::target_reached; }
};

// The budget's cause named `name` ("interrupted", "max_evaluations", ...), or nothing.
std::optional<StopCause> budget_cause(const std::string& name);

// Thrown by a solver whose own code saw the run interrupted from outside (Python's
// KeyboardInterrupt raised inside a Python solver): the run ends as interrupted, not as a failed
// run, so a bench does not log it (--resume runs it) and starts no more runs.
struct RunInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sextic
