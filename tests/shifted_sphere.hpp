#pragma once
// A test problem with a known minimum: f(x) = sum (x_i - c_i)^2 on [-5, 5]^3, 0 at c = (1, -2, 0.5).

#include <span>
#include <vector>

#include "sextic/problem/problem.hpp"

namespace sextic_test {

class ShiftedSphere : public sextic::Problem {
 public:
  std::size_t dimension() const noexcept override { return 3; }
  std::span<const double> lower() const noexcept override { return lo_; }
  std::span<const double> upper() const noexcept override { return hi_; }
  double fitness(std::span<const double> x) const override {
    double f = 0.0;
    for (std::size_t i = 0; i < 3; ++i) f += (x[i] - c_[i]) * (x[i] - c_[i]);
    return f;
  }

 private:
  std::vector<double> lo_{-5, -5, -5}, hi_{5, 5, 5}, c_{1.0, -2.0, 0.5};
};

// The same, remembering every point it is asked for, in order (one thread only).
class LoggedSphere final : public ShiftedSphere {
 public:
  double fitness(std::span<const double> x) const override {
    seen.emplace_back(x.begin(), x.end());
    return ShiftedSphere::fitness(x);
  }
  mutable std::vector<std::vector<double>> seen;
};

}  // namespace sextic_test
