// Pure random search: draw points uniformly within the bounds until the budget ends.
// This file is the whole solver: one class and one registration.

#include <memory>
#include <vector>

#include <sextic/optimizers/optimizer.hpp>
#include <sextic/support/random.hpp>

namespace {

class RandomSearch final : public sextic::Optimizer {
 public:
  explicit RandomSearch(std::int64_t batch) : batch_(static_cast<std::size_t>(batch)) {}

  sextic::StopReason minimize(sextic::Objective& objective, std::uint64_t seed) override {
    sextic::Random random(seed);
    const auto lo = objective.lower();
    const auto hi = objective.upper();
    std::vector<std::vector<double>> points(batch_, std::vector<double>(objective.dimension()));
    std::vector<double> fitness(batch_);
    // Points are drawn on this thread and evaluated as a batch, so the result is the same for any
    // thread count.
    while (!objective.done()) {
      for (auto& x : points)
        for (std::size_t j = 0; j < x.size(); ++j) x[j] = random.uniform(lo[j], hi[j]);
      if (objective.evaluate_batch(points, fitness) == 0) break;
    }
    return {};  // only the budget stops it, and the budget says why
  }

 private:
  std::size_t batch_;
};

// The registration line.
const bool registered = sextic::register_optimizer({
    .name = "random_search",
    .description = "uniform random points within the bounds (out-of-tree example)",
    .options =
        {{"batch", sextic::OptionType::integer, std::int64_t{64}, "points drawn and evaluated together", {}, 1, 1e6}},
    .make = [](const sextic::Options& o) { return std::make_unique<RandomSearch>(o.integer("batch")); },
});

}  // namespace
