#include "local_search.hpp"

#include <algorithm>
#include <cmath>

#include "sextic/support/expression.hpp"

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
      {"start",
       OptionType::text,
       std::string("quintic"),
       "where a local solve starts",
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
                       "expected " + std::to_string(n) +
                           " comma-separated values (one per decision variable, in the problem's order), got " +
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
    if (start == "quintic")
      g[j] = 0.0;
    else if (start == "center")
      g[j] = 0.5 * (lo[j] + hi[j]);
    else if (start == "random")
      g[j] = random.uniform(lo[j], hi[j]);
    g[j] = std::clamp(g[j], lo[j], hi[j]);
  }
  return g;
}

}  // namespace sextic::detail
