#include <algorithm>
#include <cmath>
#include <sstream>

#include "sextic/optimizers/optimizer.hpp"

namespace sextic {

Objective::Objective(const Problem& problem, Budget budget, ThreadPool& pool, Observer* observer,
                     const std::atomic<bool>* stop)
    : problem_(problem),
      budget_(std::move(budget)),
      stop_(stop),
      pool_(pool),
      observer_(observer),
      start_(std::chrono::steady_clock::now()) {}

double Objective::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() - waiting_;
}

std::int64_t Objective::remaining() const noexcept {
  if (stop_ && stop_->load(std::memory_order_relaxed)) return 0;
  std::int64_t left = std::numeric_limits<std::int64_t>::max();
  if (budget_.max_evaluations > 0) left = std::max<std::int64_t>(0, budget_.max_evaluations - evaluations_);
  if (stage_limit_ > 0) left = std::min(left, std::max<std::int64_t>(0, stage_limit_ - evaluations_));
  return left;
}

std::optional<StopReason> Objective::budget_stop_reason() const {
  if (stop_ && stop_->load(std::memory_order_relaxed)) return StopReason{StopCause::interrupted};
  if (failure_) return failure_;
  if (budget_.target_fitness && best_fitness_ <= *budget_.target_fitness) return StopReason{StopCause::target_reached};
  if (budget_.max_evaluations > 0 && evaluations_ >= budget_.max_evaluations)
    return StopReason{StopCause::max_evaluations};
  if (stage_limit_ > 0 && evaluations_ >= stage_limit_) return StopReason{StopCause::max_evaluations};
  if (budget_.max_seconds > 0.0 && elapsed_seconds() >= budget_.max_seconds) return StopReason{StopCause::max_seconds};
  return std::nullopt;
}

void Objective::record_pose_checks(std::uint64_t poses, std::uint64_t per_evaluation) noexcept {
  pose_checks_ += poses;
  const std::uint64_t whole = pose_checks_ / std::max<std::uint64_t>(1, per_evaluation);
  evaluations_ += static_cast<std::int64_t>(whole - pose_evaluations_);
  pose_evaluations_ = whole;
}

bool Objective::done() const { return budget_stop_reason().has_value(); }

void Objective::record(std::span<const double> x, double fitness) {
  ++evaluations_;
  if (std::isnan(fitness)) {  // never the best, but a run always has some point to report
    if (best_point_.empty()) best_point_.assign(x.begin(), x.end());
    return;
  }
  if (fitness < best_fitness_) {
    best_fitness_ = fitness;
    best_point_.assign(x.begin(), x.end());
    history_.push_back({evaluations_, elapsed_seconds(), best_fitness_});
    if (observer_) observer_->on_improvement(history_.back());
  }
}

bool Objective::refuse_non_finite(std::span<const double> x) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (std::isfinite(x[j])) continue;
    if (best_point_.empty()) return false;  // nothing to report yet: let the problem's error stand
    if (!failure_) {
      std::ostringstream why;
      why << "non_finite_point: the solver proposed G of joint " << j + 1 << " = " << x[j] << " after " << evaluations_
          << " evaluations; the best point so far is reported";
      failure_ = StopReason{StopCause::failed, why.str()};
    }
    return true;
  }
  return false;
}

std::span<const double> Objective::clip_to_bounds(std::span<const double> x, std::vector<double>& scratch) {
  const auto lo = lower(), hi = upper();
  bool outside = false;
  for (std::size_t j = 0; j < x.size() && !outside; ++j) {
    const double slack = kBoundsTolerance * (hi[j] - lo[j]);
    outside = x[j] < lo[j] - slack || x[j] > hi[j] + slack;
  }
  if (!outside) return x;
  scratch.assign(x.begin(), x.end());
  for (std::size_t j = 0; j < x.size(); ++j) scratch[j] = std::clamp(scratch[j], lo[j], hi[j]);
  ++clipped_;
  return scratch;
}

std::optional<std::span<const double>> Objective::admit(std::span<const double> x, std::vector<double>& scratch) {
  if (refuse_non_finite(x)) return std::nullopt;
  return clip_to_bounds(x, scratch);
}

double Objective::operator()(std::span<const double> x) {
  if (remaining() <= 0) return std::numeric_limits<double>::infinity();
  std::vector<double> scratch;
  const auto y = admit(x, scratch);
  if (!y) return std::numeric_limits<double>::infinity();
  const double f = problem_.fitness(*y);
  record(*y, f);
  return f;
}

bool Objective::feasible(std::span<const double> x) {
  if (remaining() <= 0) return false;
  std::vector<double> scratch;
  const auto y = admit(x, scratch);
  if (!y) return false;
  record(*y, problem_.fitness(*y));
  return problem_.feasible(*y);
}

std::size_t Objective::evaluate_batch(const std::vector<std::vector<double>>& points, std::span<double> fitness) {
  std::size_t n =
      static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(points.size()), remaining()));
  // Evaluated in index order up to the first point that is not finite; rows outside the bounds
  // are evaluated at their clamped copies.
  std::vector<std::span<const double>> rows(n);
  std::vector<std::vector<double>> clamped(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = admit(points[i], clamped[i]);
    if (!row) {
      n = i;
      break;
    }
    rows[i] = *row;
  }
  pool_.parallel_for(n, [&](std::size_t i) { fitness[i] = problem_.fitness(rows[i]); });
  for (std::size_t i = 0; i < n; ++i) record(rows[i], fitness[i]);
  for (std::size_t i = n; i < points.size(); ++i) fitness[i] = std::numeric_limits<double>::infinity();
  return n;
}

void Objective::record_generation(std::int64_t generation, std::span<const double> fitness) {
  GenerationRecord record{generation_offset_ + generation, evaluations_, std::numeric_limits<double>::infinity(), 0.0,
                          stage_};
  std::size_t finite = 0;
  for (double f : fitness) {
    if (!std::isfinite(f)) continue;
    record.best_fitness = std::min(record.best_fitness, f);
    record.mean_fitness += f;
    ++finite;
  }
  record.mean_fitness = finite ? record.mean_fitness / static_cast<double>(finite) : record.best_fitness;
  generations_.push_back(record);
  if (observer_) observer_->on_generation(record);
}

void Objective::begin_stage(std::int64_t stage) noexcept {
  stage_ = stage;
  generation_offset_ = generations_.empty() ? 0 : generations_.back().generation + 1;
}

}  // namespace sextic
