#pragma once
// What a solver optimizes through: the Objective wraps a problem and, not the solver, counts
// evaluations, keeps the best point, records best-so-far against evaluations (and generations) and
// enforces the budget, so every back end is measured the same way. The Observer hears every
// improvement and generation as it happens.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "sextic/optimizers/stop_reason.hpp"
#include "sextic/problem/budget.hpp"
#include "sextic/problem/problem.hpp"
#include "sextic/support/thread_pool.hpp"

namespace sextic {

// Best fitness so far, recorded at every improvement.
struct HistoryPoint {
  std::int64_t evaluations = 0;
  double seconds = 0.0;
  double best_fitness = 0.0;
};

// For population methods: one row per generation (generation 0 is the initial population). In a
// chain, generations count on across the stages and `stage` says whose each one is.
struct GenerationRecord {
  std::int64_t generation = 0;
  std::int64_t evaluations = 0;
  double best_fitness = 0.0;
  double mean_fitness = 0.0;
  std::int64_t stage = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_improvement(const HistoryPoint&) {}
  virtual void on_generation(const GenerationRecord&) {}
};

class Objective {
 public:
  // `stop`, set from outside (a signal), ends the run as soon as the solver next asks.
  Objective(const Problem& problem, Budget budget, ThreadPool& pool, Observer* observer = nullptr,
            const std::atomic<bool>* stop = nullptr);

  const Problem& problem() const noexcept { return problem_; }
  std::size_t dimension() const noexcept { return problem_.dimension(); }
  std::span<const double> lower() const noexcept { return problem_.lower(); }
  std::span<const double> upper() const noexcept { return problem_.upper(); }

  // The paper's fitness of one point (counted). Past the budget it returns +inf without evaluating.
  double operator()(std::span<const double> x);

  // Fitness of many points, evaluated in parallel and recorded in index order (so the result does
  // not depend on the thread count). Points past the evaluation budget get +inf and are not
  // evaluated; returns how many were.
  std::size_t evaluate_batch(const std::vector<std::vector<double>>& points, std::span<double> fitness);

  // Whether x is feasible, as the problem judges it; counted and recorded like operator() (false
  // past the budget, without evaluating).
  bool feasible(std::span<const double> x);

  // For form adapters (sextic/forms/): counts one evaluation of x, whose fitness the adapter
  // computed, and records it like any other.
  void record_evaluation(std::span<const double> x, double fitness) { record(x, fitness); }

  // For planners that check poses rather than evaluate points (OMPL): `poses` more pose checks,
  // counted toward the evaluation budget at `per_evaluation` poses to one evaluation (the poses one
  // fitness evaluation checks, JointSpace::poses_per_evaluation()), so that a budget means the same
  // work for a planner as for a GA. Whole evaluations only; the remainder carries to the next call.
  void record_pose_checks(std::uint64_t poses, std::uint64_t per_evaluation) noexcept;
  std::uint64_t pose_checks() const noexcept { return pose_checks_; }

  // True once the evaluation or time budget is spent or the target reached.
  bool done() const;
  // Evaluations left (max of int64 when unlimited), within the stage limit when one is set.
  std::int64_t remaining() const noexcept;
  // For a chain of solvers: the current stage ends (done(), reason max_evaluations) once the run has
  // made `evaluations` in all; 0 lifts the limit. Counting and the best point stay the run's.
  void set_stage_limit(std::int64_t evaluations) noexcept { stage_limit_ = evaluations; }
  // Why done() holds (interrupted, a refused non-finite point, max_evaluations, max_seconds or
  // target_reached), or nothing.
  std::optional<StopReason> budget_stop_reason() const;
  // True when the run has an evaluation or time budget (a solver's own default cap must then not apply).
  bool has_budget() const noexcept { return budget_.max_evaluations > 0 || budget_.max_seconds > 0.0; }
  // The point a solver's x is evaluated at; every evaluation passes here, and forms call it before
  // evaluating. Nothing when x is refused: a point with a coordinate that is not finite is the
  // solver's failure, not an evaluation; once a finite point has been evaluated, the run stops
  // (done()) with the best so far and says why (before that there is nothing to report: x is
  // returned and the problem's error propagates). And the Objective owns the bounds, for built-in
  // and Python solvers alike: a point with a coordinate outside [lower, upper] by more than
  // kBoundsTolerance of the range is evaluated, recorded and reported at its nearest point within
  // them (each coordinate clamped, the copy in `scratch`), and counted in clipped_evaluations(); a
  // point within them (on a bound to rounding too) is x itself, bit for bit.
  static constexpr double kBoundsTolerance = 1e-9;
  std::optional<std::span<const double>> admit(std::span<const double> x, std::vector<double>& scratch);
  std::int64_t clipped_evaluations() const noexcept { return clipped_; }

  std::int64_t evaluations() const noexcept { return evaluations_; }
  // Wall time of the run so far, less any time the solver reported as waiting (for a lock shared
  // with other runs), so runs in parallel are timed fairly.
  double elapsed_seconds() const;
  void exclude_waiting(double seconds) noexcept { waiting_ += seconds; }
  double best_fitness() const noexcept { return best_fitness_; }
  const std::vector<double>& best_point() const noexcept { return best_point_; }

  // `generation` is the solver's own count (0: its initial population); within a chain's stage it
  // is recorded after the previous stages' generations.
  void record_generation(std::int64_t generation, std::span<const double> fitness);
  // For a chain of solvers: the generations recorded from now on are stage `stage`'s, numbered on
  // from the last one recorded, so that a chain's generations.csv counts up across its stages.
  void begin_stage(std::int64_t stage) noexcept;

  const std::vector<HistoryPoint>& history() const noexcept { return history_; }
  const std::vector<GenerationRecord>& generations() const noexcept { return generations_; }
  ThreadPool& pool() noexcept { return pool_; }

 private:
  void record(std::span<const double> x, double fitness);
  bool refuse_non_finite(std::span<const double> x);
  std::span<const double> clip_to_bounds(std::span<const double> x, std::vector<double>& scratch);
  const Problem& problem_;
  Budget budget_;
  const std::atomic<bool>* stop_;
  ThreadPool& pool_;
  Observer* observer_;
  std::chrono::steady_clock::time_point start_;
  double waiting_ = 0.0;
  std::int64_t evaluations_ = 0;
  std::int64_t clipped_ = 0;  // evaluations of points outside the bounds, clamped into them
  std::uint64_t pose_checks_ = 0, pose_evaluations_ = 0;  // record_pose_checks(): poses, and the evaluations they made
  std::int64_t stage_limit_ = 0;
  std::int64_t stage_ = 0, generation_offset_ = 0;
  double best_fitness_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_point_;
  std::vector<HistoryPoint> history_;
  std::vector<GenerationRecord> generations_;
  std::optional<StopReason> failure_;  // a refused non-finite point
};

}  // namespace sextic
