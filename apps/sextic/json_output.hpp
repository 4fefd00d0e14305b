#pragma once
// JSON forms of the library's results. Non-finite numbers become null, so every file is valid JSON.

#include <nlohmann/json.hpp>

#include "sextic/problem.hpp"

namespace sextic::cli {

nlohmann::json number_or_null(double value);
nlohmann::json to_json(const Evaluation& evaluation, const Robot& robot);

}  // namespace sextic::cli
