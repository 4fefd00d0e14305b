#include "sextic/forms/sample_constraints_form.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sextic {
namespace {

class ConstraintSink final : public SmoothTermsSink {
 public:
  ConstraintSink(double margin, std::size_t n, std::span<double> values, std::span<double> jacobian)
      : margin_(margin), n_(n), values_(values), jacobian_(jacobian) {}
  void separation(std::size_t index, double d, const double* dd) override {
    values_[index] = d - margin_;
    if (dd)
      for (std::size_t j = 0; j < n_; ++j) jacobian_[index * n_ + j] = dd[j];
  }
  void limits(std::span<const LimitTerm> block) override {
    for (const LimitTerm& t : block) {
      values_[t.index] = 1.0 - t.value / t.limit;
      if (jacobian_.empty()) continue;
      const auto row = jacobian_.begin() + static_cast<long>(t.index * n_);
      std::fill(row, row + static_cast<long>(n_), 0.0);
      for (std::size_t i = 0; i < t.variables.size(); ++i)
        row[static_cast<long>(t.variables[i])] = -t.derivatives[i] / t.limit;
    }
  }

 private:
  double margin_;
  std::size_t n_;
  std::span<double> values_, jacobian_;
};

}  // namespace

SampleConstraintsForm::SampleConstraintsForm(Objective& objective, SampleConstraintSettings settings)
    : objective_(objective), terms_(required_smooth_terms(objective.problem())), settings_(std::move(settings)) {
  if (settings_.smoothing.empty()) settings_.smoothing = terms_.default_smoothing();
  if (settings_.smoothing.size() != terms_.smoothing_names().size())
    throw std::invalid_argument("the per-sample form needs one smoothing width per smoothed part of the cost");
}

double SampleConstraintsForm::evaluate(std::span<const double> x, std::span<double> values, std::span<double> jacobian,
                                       std::span<double> cost_gradient) {
  std::vector<double> clamped;
  const auto admitted = objective_.admit(x, clamped);
  if (!admitted) {
    std::fill(values.begin(), values.end(), std::numeric_limits<double>::infinity());
    std::fill(jacobian.begin(), jacobian.end(), 0.0);
    std::fill(cost_gradient.begin(), cost_gradient.end(), 0.0);
    return std::numeric_limits<double>::infinity();
  }
  x = *admitted;
  if (!cost_gradient.empty()) std::fill(cost_gradient.begin(), cost_gradient.end(), 0.0);
  ConstraintSink sink(settings_.margin, x.size(), values, jacobian);
  SmoothTermsRequest request;
  request.smoothing = settings_.smoothing;
  request.cost_gradient = cost_gradient;
  request.term_gradients = !jacobian.empty();
  const double cost = terms_.smooth_terms(x, request, sink);
  objective_.record_evaluation(x, objective_.problem().fitness(x));
  return cost;
}

}  // namespace sextic
