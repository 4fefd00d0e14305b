#pragma once
// JSON forms of the library's results. Non-finite numbers become null, so every file is valid JSON.

#include <nlohmann/json.hpp>

#include "sextic/optimizers/run.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic::cli {

nlohmann::json number_or_null(double value);
// [x, y, z], and a rotation as three rows of three.
nlohmann::json json_of(const Vec3& v);
nlohmann::json json_of(const Mat3& m);
nlohmann::json to_json(const Evaluation& evaluation, const Scenario& scenario);

// The one sentence every output gives for a certification, saying against what it was made
// (sextic::certified_against): plan's and evaluate's summaries, result.json's
// evaluation.certification.statement, the view.
std::string certification_statement(const Scenario& scenario, const Evaluation& evaluation);
nlohmann::json to_json(const Scenario& scenario);
nlohmann::json to_json(const OptionValue& value);
// The evaluation's headline fields at the top of result.json (and of a bench run's replay record).
void add_evaluation_summary(nlohmann::json& j, const Evaluation& evaluation);
// result.json: the run, the best point's full evaluation, the scenario echo and the history.
nlohmann::json to_json(const OptimizerResult& result, const TrajectoryProblem& problem);

}  // namespace sextic::cli
