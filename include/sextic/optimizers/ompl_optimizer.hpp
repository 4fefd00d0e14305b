#pragma once
// OMPL's geometric planners (RRTConnect, RRTstar, BITstar, PRM, KPIECE1, LazyPRM, ...) as one
// solver: planning in joint space within the robot's position range (the problem's JointSpace),
// with the scenario's own checker for poses and continuous-time certification for edges, a path
// simplified by name, then fitted to the scenario's trajectory family and judged by the same exact
// evaluation as every solver's result (docs/ompl.md). Pose checks count toward the evaluation
// budget (Objective::record_pose_checks), so budgets mean the same for a planner as for a GA.

#include <map>
#include <string>
#include <vector>

#include "sextic/optimizers/optimizer.hpp"
#include "sextic/support/settings.hpp"

namespace sextic {

enum class PathSimplification { none, shortcut, full };

struct OmplSettings {
  std::string planner = "RRTConnect";
  // s, the planner's own limit on one plan. 0 (the default): none under a budget, whose pose checks
  // end a plan reproducibly (a wall-time limit makes the result depend on the machine's load); 5 s
  // per plan for a run with no budget at all.
  double time = 0.0;
  PathSimplification simplify = PathSimplification::full;
  double simplify_time = 0.0;  // s, the simplifier's own limit (0: none: it ends when it converges or at the budget)
  std::int64_t refits = 30;    // weighted refits where the fitted motion is in contact (one evaluation each)
  std::int64_t attempts = 8;   // plans (each from its own stream of the seed) until a fit is feasible
  bool smooth = false;         // OMPL's B-spline smoothing after the simplification (each change certified)
};

class OmplOptimizer final : public Optimizer {
 public:
  explicit OmplOptimizer(Options options);
  StopReason minimize(Objective& objective, std::uint64_t seed) override;
  // ompl.json: the plan's figures (pose and edge checks, vertices and lengths before and after
  // simplification, planning and simplification time, the fit's deviation and duration).
  std::map<std::string, std::string> output_files() const override { return files_; }

  static OptimizerEntry registry_entry();
  static const SettingsTable<OmplSettings>& settings_table();
  // The planners by name, with the parameters each takes as planner.NAME options.
  static std::vector<std::string> planner_names();
  static std::vector<std::string> planner_parameters(const std::string& planner);

 private:
  Options options_;
  OmplSettings settings_;
  std::map<std::string, std::string> files_;
};

}  // namespace sextic
