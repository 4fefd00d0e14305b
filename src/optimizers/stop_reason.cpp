#include "sextic/optimizers/stop_reason.hpp"

namespace sextic {
namespace {

const char* budget_name(StopCause cause) {
  switch (cause) {
    case StopCause::interrupted: return "interrupted";
    case StopCause::max_evaluations: return "max_evaluations";
    case StopCause::max_seconds: return "max_seconds";
    case StopCause::target_reached: return "target_reached";
    default: return nullptr;
  }
}

}  // namespace

std::string StopReason::name() const {
  if (const char* budget = budget_name(cause)) return budget;
  return detail;
}

std::optional<StopCause> budget_cause(const std::string& name) {
  for (StopCause c :
       {StopCause::interrupted, StopCause::max_evaluations, StopCause::max_seconds, StopCause::target_reached})
    if (name == budget_name(c)) return c;
  return std::nullopt;
}

}  // namespace sextic
