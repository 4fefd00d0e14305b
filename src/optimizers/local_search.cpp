#include "local_search.hpp"

#include <algorithm>
#include <cmath>

#include "sextic/expression.hpp"

namespace sextic::detail {

UnitBox::UnitBox(const Objective& objective) {
  for (std::size_t j = 0; j < objective.dimension(); ++j) {
    lower_.push_back(objective.lower()[j]);
    range_.push_back(objective.upper()[j] - objective.lower()[j]);
  }
}

void UnitBox::to_problem(const double* u, std::vector<double>& g) const {
  g.resize(lower_.size());
  for (std::size_t j = 0; j < lower_.size(); ++j) g[j] = lower_[j] + std::clamp(u[j], 0.0, 1.0) * range_[j];
}

std::vector<double> UnitBox::to_unit(std::span<const double> g) const {
  std::vector<double> u(g.size());
  for (std::size_t j = 0; j < g.size(); ++j) u[j] = std::clamp((g[j] - lower_[j]) / range_[j], 0.0, 1.0);
  return u;
}

std::vector<OptionSpec> start_options() {
  return {
      {"start", OptionType::text, std::string("quintic"), "where a local solve starts",
       {"quintic", "center", "random", "given"}},
      {"start_point", OptionType::text, std::string(""), "with start: given, G as comma-separated values", {}},
  };
}

std::vector<double> start_point(const Objective& objective, const Options& options, Random& random) {
  const std::size_t n = objective.dimension();
  const auto lo = objective.lower();
  const auto hi = objective.upper();
  std::vector<double> g(n);
  const std::string& start = options.text("start");
  if (start == "given") {
    const std::string& text = options.text("start_point");
    std::vector<std::string> items;
    for (std::size_t begin = 0;;) {
      const std::size_t comma = text.find(',', begin);
      items.push_back(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    if (items.size() != n)
      throw InputError(options.where("start_point"), "optimizer.options.start_point",
                       "expected " + std::to_string(n) + " comma-separated values (one per joint), got " +
                           std::to_string(items.size()));
    for (std::size_t j = 0; j < n; ++j) {
      try {
        g[j] = evaluate_expression(items[j]);
      } catch (const std::invalid_argument& e) {
        throw InputError(options.where("start_point"), "optimizer.options.start_point",
                         "value " + std::to_string(j + 1) + ": " + e.what());
      }
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (start == "quintic") g[j] = 0.0;
    else if (start == "center") g[j] = 0.5 * (lo[j] + hi[j]);
    else if (start == "random") g[j] = random.uniform(lo[j], hi[j]);
    g[j] = std::clamp(g[j], lo[j], hi[j]);
  }
  return g;
}

std::vector<OptionSpec> penalty_options() {
  return {
      {"penalty", OptionType::real, 1.0, "initial weight of the penalty terms", {}, 1e-12, 1e12},
      {"penalty_growth", OptionType::real, 10.0, "factor by which the weight grows per round", {}, 1.0, 1e6},
      {"max_rounds", OptionType::integer, std::int64_t{8}, "penalty rounds at most", {}, 1, 1000},
      {"margin", OptionType::real, 1.0, "mm: clearance below this is penalized", {}, 0, 1e6},
      {"smooth_angle", OptionType::real, 1e-4, "rad: smoothing of |dq| in f_theta", {}, 1e-12, 1},
      {"smooth_length", OptionType::real, 1e-2, "mm: smoothing of |dp| in f_c", {}, 1e-12, 100},
  };
}

PenaltySettings penalty_settings(const Options& options) {
  PenaltySettings s;
  s.weight = options.real("penalty");
  s.margin = options.real("margin");
  s.smooth_angle = options.real("smooth_angle");
  s.smooth_length = options.real("smooth_length");
  return s;
}

std::string penalty_continuation(Objective& objective, const Options& options, std::vector<double>& x,
                                 const std::function<std::string(const PenaltySettings&, std::vector<double>&)>& solve) {
  PenaltySettings settings = penalty_settings(options);
  const double growth = options.real("penalty_growth");
  const std::int64_t rounds = options.integer("max_rounds");
  std::string status;
  for (std::int64_t round = 1; round <= rounds; ++round) {
    status = solve(settings, x);
    if (objective.done()) return status;
    // Judged by the exact evaluation, whatever was optimized.
    if (objective(x) < 0.0) return "feasible after " + std::to_string(round) + " round(s): " + status;
    if (objective.done()) return status;
    settings.weight *= growth;
  }
  return "infeasible after " + std::to_string(rounds) + " round(s): " + status;
}

}  // namespace sextic::detail
