// OMPL's geometric planners on a problem's joint space (sextic/optimizers/ompl_optimizer.hpp,
// docs/ompl.md).

#include "sextic/optimizers/ompl_optimizer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sextic/problem/joint_space.hpp"
#include "sextic/support/error.hpp"
#include "sextic/support/random.hpp"

namespace sextic {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL draws its generators' seeds from one process-wide sequence. Every generator a run uses is
// reseeded from the run's seed below (the samplers, the planner's and the simplifier's own); this
// fixes the sequence for the few that cannot be reached (see reproducible in the table), and
// keeps OMPL's informational messages off the terminal (warnings and errors still show).
void configure_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::RNG::setSeed(1);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

// A 32-bit seed for OMPL's generators: the run's seed and a stream number, mixed (SplitMix64).
std::uint_fast32_t mixed_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<std::uint_fast32_t>(z & 0xffffffffULL) | 1U;  // never 0
}

// Planners whose own generator is reachable (a protected rng_), reseeded at construction.
template <class Planner>
class Seeded final : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : Planner(si) { this->rng_.setLocalSeed(seed); }
};

class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

struct PlannerInfo {
  std::string name;
  std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, std::uint_fast32_t)> make;
  // Same seed, same path, whatever else runs in the process: every generator it uses is reseeded
  // from the run's seed, and it plans in one thread. PRM grows its roadmap while another thread
  // looks for a solution (when it stops depends on timing); the informed samplers (BITstar,
  // InformedRRTstar) and KPIECE's discretization keep a generator of their own that OMPL does not
  // let a caller seed (drawn from OMPL's process-wide sequence: the same in one `plan`, not in a bench).
  bool reproducible = true;
};

template <class P>
PlannerInfo seeded(std::string name, bool reproducible = true) {
  return {std::move(name),
          [](const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) -> ob::PlannerPtr {
            return std::make_shared<Seeded<P>>(si, seed);
          },
          reproducible};
}
template <class P>
PlannerInfo unseeded(std::string name, bool reproducible) {
  return {std::move(name),
          [](const ob::SpaceInformationPtr& si, std::uint_fast32_t) -> ob::PlannerPtr { return std::make_shared<P>(si); },
          reproducible};
}

const std::vector<PlannerInfo>& planners() {
  static const std::vector<PlannerInfo> table = {
      seeded<og::RRTConnect>("RRTConnect"),
      seeded<og::RRT>("RRT"),
      seeded<og::RRTstar>("RRTstar"),
      seeded<og::InformedRRTstar>("InformedRRTstar", false),
      unseeded<og::BITstar>("BITstar", false),
      seeded<og::LazyRRT>("LazyRRT"),
      seeded<og::TRRT>("TRRT"),
      {"PRM",
       [](const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) -> ob::PlannerPtr {
         return std::make_shared<Seeded<og::PRM>>(si, seed);
       },
       false},
      {"PRMstar",
       [](const ob::SpaceInformationPtr& si, std::uint_fast32_t) -> ob::PlannerPtr {
         return std::make_shared<og::PRMstar>(si);
       },
       false},
      unseeded<og::LazyPRM>("LazyPRM", true),
      unseeded<og::LazyPRMstar>("LazyPRMstar", true),
      seeded<og::KPIECE1>("KPIECE1", false),
      seeded<og::BKPIECE1>("BKPIECE1", false),
      seeded<og::LBKPIECE1>("LBKPIECE1", false),
      seeded<og::EST>("EST"),
      seeded<og::BiEST>("BiEST"),
      seeded<og::SBL>("SBL"),
      seeded<og::STRIDE>("STRIDE"),
      unseeded<og::FMT>("FMT", true),
  };
  return table;
}

const PlannerInfo& planner_info(const std::string& name) {
  for (const PlannerInfo& p : planners())
    if (p.name == name) return p;
  throw std::logic_error("an unknown planner passed the option check: " + name);
}

// Counts every pose the planner has checked (the validity checker's and the motion validator's),
// for the budget; atomic because PRM checks from a second thread.
struct CheckCounter {
  std::atomic<std::uint64_t> poses{0}, states{0}, edges{0};
  // Past this many pose checks (the planning's share of the budget) every state and edge is
  // reported invalid without a check, so that no planner runs past its budget between two looks
  // at its termination condition.
  std::uint64_t cap = std::numeric_limits<std::uint64_t>::max();
  bool spent() const noexcept { return poses.load(std::memory_order_relaxed) >= cap; }
};

std::span<const double> values_of(const ob::State* state, std::size_t n) {
  return {state->as<ob::RealVectorStateSpace::StateType>()->values, n};
}

class PoseValidity final : public ob::StateValidityChecker {
 public:
  PoseValidity(const ob::SpaceInformationPtr& si, const JointSpace& space, CheckCounter& counter)
      : ob::StateValidityChecker(si), space_(space), counter_(counter) {}
  bool isValid(const ob::State* state) const override {
    if (counter_.spent()) return false;
    counter_.poses.fetch_add(1, std::memory_order_relaxed);
    counter_.states.fetch_add(1, std::memory_order_relaxed);
    return space_.pose_free(values_of(state, space_.joint_count()));
  }

 private:
  const JointSpace& space_;
  CheckCounter& counter_;
};

// Exact in Sextic's sense: an edge is valid when certification clears it in continuous time at
// the scenario's tolerance (JointSpace::edge_free), not at a fixed resolution.
class CertifiedMotion final : public ob::MotionValidator {
 public:
  CertifiedMotion(const ob::SpaceInformationPtr& si, const JointSpace& space, CheckCounter& counter)
      : ob::MotionValidator(si), space_(space), counter_(counter) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return check(s1, s2).free;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const EdgeCheck e = check(s1, s2);
    if (!e.free) {
      last_valid.second = e.last_free;
      if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, e.last_free, last_valid.first);
    }
    return e.free;
  }

 private:
  EdgeCheck check(const ob::State* s1, const ob::State* s2) const {
    const std::size_t n = space_.joint_count();
    if (counter_.spent()) return {false, 0, 0.0};
    const EdgeCheck e = space_.edge_free(values_of(s1, n), values_of(s2, n));
    counter_.poses.fetch_add(e.poses, std::memory_order_relaxed);
    counter_.edges.fetch_add(1, std::memory_order_relaxed);
    if (e.free)
      ++valid_;
    else
      ++invalid_;
    return e;
  }
  const JointSpace& space_;
  CheckCounter& counter_;
};

JointPath joint_path(const og::PathGeometric& path, std::size_t n) {
  JointPath out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const std::span<const double> q = values_of(path.getState(static_cast<unsigned int>(i)), n);
    out.emplace_back(q.begin(), q.end());
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The planner.NAME options into the planner's own parameters; InputError at the option for a name
// the planner does not have or a value it refuses.
void set_parameters(ob::Planner& planner, const std::string& name, const RawOptions& parameters) {
  for (const auto& [key, raw] : parameters)
    if (!planner.params().setParam(key, raw.text)) {
      std::vector<std::string> known;
      planner.params().getParamNames(known);
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(raw.where, "optimizer.options.planner." + key,
                       "not a parameter of " + name + " or not a value it takes (its parameters: " + list + ")");
    }
}

ob::SpaceInformationPtr unit_space() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(1);
  space->setBounds(0.0, 1.0);
  return std::make_shared<ob::SpaceInformation>(space);
}

}  // namespace

std::vector<std::string> OmplOptimizer::planner_names() {
  std::vector<std::string> names;
  for (const PlannerInfo& p : planners()) names.push_back(p.name);
  return names;
}

std::vector<std::string> OmplOptimizer::planner_parameters(const std::string& planner) {
  std::vector<std::string> names;
  planner_info(planner).make(unit_space(), 1)->params().getParamNames(names);
  return names;
}

const SettingsTable<OmplSettings>& OmplOptimizer::settings_table() {
  static const SettingsTable<OmplSettings> table = [] {
    using S = OmplSettings;
    SettingsTable<S> t;
    t.text("planner", &S::planner,
           "the OMPL geometric planner; its own parameters as planner.NAME (see docs/ompl.md; e.g. planner.range)",
           planner_names())
        .real("time", &S::time,
              "s, the planner's own limit on one plan (0: none under a budget, which ends plans reproducibly; 5 s for "
              "a run without any budget); the run's budget applies too",
              0, 1e9)
        .choice("simplify", &S::simplify,
                Choices<PathSimplification>{{"none", PathSimplification::none},
                                            {"shortcut", PathSimplification::shortcut},
                                            {"full", PathSimplification::full}},
                "the path's simplification: none; shortcut (OMPL's reduceVertices and shortcutPath); full (OMPL's "
                "simplify: shortcuts, vertex collapsing and B-spline smoothing, each edge certified)")
        .real("simplify_time", &S::simplify_time, "s, the simplifier's own limit (0: none)", 0, 1e9)
        .integer("refits", &S::refits,
                 "refits when the fitted motion is in contact, each weighting the fit more where the last one "
                 "touched (one evaluation each)",
                 0, 1000)
        .integer("attempts", &S::attempts,
                 "plans, each from its own stream of the seed, until one's fit is feasible (the budget counts them all)",
                 1, 1000)
        .boolean("smooth", &S::smooth,
                 "then OMPL's B-spline smoothing (smoothBSpline: corners rounded, each change certified), so that "
                 "the trajectory family can follow the path closely");
    return t;
  }();
  return table;
}

OmplOptimizer::OmplOptimizer(Options options) : options_(std::move(options)), settings_(settings_table().read(options_)) {
  configure_ompl_once();
  // The planner's parameters are checked now, so that a bad one is an error before anything runs.
  if (!options_.extra().empty())
    set_parameters(*planner_info(settings_.planner).make(unit_space(), 1), settings_.planner, options_.extra());
}

StopReason OmplOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  const JointSpace* joint_space = objective.problem().joint_space();
  if (!joint_space)
    throw InputError({}, "optimizer", "ompl plans in a problem's joint space, and this problem has none");
  const JointSpace& js = *joint_space;
  const OmplSettings& s = settings_;
  const std::size_t n = js.joint_count();
  const PlannerInfo& info = planner_info(s.planner);
  const auto started = std::chrono::steady_clock::now();
  files_.clear();

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(n));
  for (std::size_t j = 0; j < n; ++j) {
    bounds.setLow(static_cast<unsigned int>(j), js.position_lower()[j]);
    bounds.setHigh(static_cast<unsigned int>(j), js.position_upper()[j]);
  }
  space->setBounds(bounds);
  // Every sampler the planner allocates gets its own stream of the run's seed, in allocation order.
  auto streams = std::make_shared<std::atomic<std::uint64_t>>(0);
  space->setStateSamplerAllocator([seed, streams](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(sp, mixed_seed(seed, 100 + streams->fetch_add(1)));
  });
  // The projection of KPIECE and friends: OMPL's default is random from its own generator; this
  // one is random from the run's seed (onto 2 dimensions, as OMPL's default for 7 joints).
  if (n > 2) {
    // Its cells are a twentieth of the projected range (OMPL infers them by sampling otherwise).
    Random random(mixed_seed(seed, 3));
    ob::ProjectionMatrix::Matrix projection(2, static_cast<Eigen::Index>(n));
    std::vector<double> cells(2, 0.0);
    for (Eigen::Index r = 0; r < projection.rows(); ++r) {
      for (Eigen::Index c = 0; c < projection.cols(); ++c) {
        projection(r, c) = random.uniform(-1.0, 1.0);
        const std::size_t j = static_cast<std::size_t>(c);
        cells[static_cast<std::size_t>(r)] +=
            std::abs(projection(r, c)) * (js.position_upper()[j] - js.position_lower()[j]) / 20.0;
      }
    }
    space->registerDefaultProjection(
        std::make_shared<ob::RealVectorLinearProjectionEvaluator>(space.get(), cells, projection));
  }
  auto si = std::make_shared<ob::SpaceInformation>(space);
  CheckCounter counter;
  si->setStateValidityChecker(std::make_shared<PoseValidity>(si, js, counter));
  si->setMotionValidator(std::make_shared<CertifiedMotion>(si, js, counter));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  for (std::size_t j = 0; j < n; ++j) {
    start[static_cast<unsigned int>(j)] = js.start_pose()[j];
    goal[static_cast<unsigned int>(j)] = js.goal_pose()[j];
  }
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  // The budget: the run's evaluations left, less a reserve for the fitted points' evaluations, at
  // JointSpace::poses_per_evaluation() pose checks to one evaluation; and the run's time.
  // Set again at each attempt, from what the earlier attempts' checks and fits have left.
  const std::uint64_t per_evaluation = js.poses_per_evaluation();
  const bool limited = objective.remaining() < std::numeric_limits<std::int64_t>::max();
  std::uint64_t pose_budget = 0;
  auto set_cap = [&] {
    if (!limited) return;
    const std::int64_t left = objective.remaining();
    const std::int64_t reserve = std::min<std::int64_t>(1 + s.refits, std::max<std::int64_t>(1, left / 4));
    pose_budget = counter.poses.load() + static_cast<std::uint64_t>(std::max<std::int64_t>(0, left - reserve)) * per_evaluation;
    counter.cap = pose_budget;
  };
  set_cap();
  auto out_of_budget = [&] {
    return objective.done() || (limited && counter.poses.load(std::memory_order_relaxed) >= pose_budget);
  };
  auto condition = [&](double limit, std::chrono::steady_clock::time_point since) {
    return ob::PlannerTerminationCondition([&, limit, since] {
      return out_of_budget() || (limit > 0.0 && seconds_since(since) >= limit);
    });
  };
  constexpr double kUnbudgetedPlanTime = 5.0;  // s: a run with no budget still ends
  const double plan_time = s.time > 0.0 ? s.time : objective.has_budget() ? 0.0 : kUnbudgetedPlanTime;
  const Problem& problem = objective.problem();
  nlohmann::json report = {{"planner", s.planner}, {"reproducible", info.reproducible}, {"attempts", nlohmann::json::array()}};
  StopReason reason;
  std::uint64_t charged = 0;  // pose checks already recorded in the objective

  // One attempt: plan, simplify, fit, judge, refit where the fit touches. True when the point is feasible.
  auto attempt = [&](std::int64_t index) {
    set_cap();
    const auto planning = std::chrono::steady_clock::now();
    const std::uint64_t poses_before = counter.poses.load();
    ob::PlannerPtr planner = info.make(si, mixed_seed(seed, 1000 * static_cast<std::uint64_t>(index) + 1));
    set_parameters(*planner, s.planner, options_.extra());
    pdef->clearSolutionPaths();
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(condition(plan_time, planning));
    nlohmann::json a = {{"status", status.asString()},
                        {"planning_seconds", seconds_since(planning)},
                        {"planning_pose_checks", counter.poses.load() - poses_before}};
    JointPath path;
    const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (solved) {
      auto& geometric = *pdef->getSolutionPath()->as<og::PathGeometric>();
      const JointPath raw = joint_path(geometric, n);
      a["raw_vertices"] = raw.size();
      a["raw_length"] = cumulative_lengths(raw).back();
      const auto simplifying = std::chrono::steady_clock::now();
      SeededSimplifier simplifier(si, mixed_seed(seed, 1000 * static_cast<std::uint64_t>(index) + 2));
      if (s.simplify == PathSimplification::shortcut && !out_of_budget()) {
        simplifier.reduceVertices(geometric);
        simplifier.shortcutPath(geometric);
      } else if (s.simplify == PathSimplification::full && !out_of_budget()) {
        simplifier.simplify(geometric, condition(s.simplify_time, simplifying));
      }
      if (s.smooth && !out_of_budget()) simplifier.smoothBSpline(geometric);
      path = joint_path(geometric, n);
      a["simplify_seconds"] = seconds_since(simplifying);
      a["vertices"] = path.size();
      a["length"] = cumulative_lengths(path).back();
      reason = {StopCause::converged, "path found"};
    } else {
      // No path: the run's point is the straight line's, judged like any other (infeasible).
      path = {std::vector<double>(js.start_pose().begin(), js.start_pose().end()),
              std::vector<double>(js.goal_pose().begin(), js.goal_pose().end())};
      if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL)
        reason = {StopCause::failed, status == ob::PlannerStatus::INVALID_START ? "invalid start" : "invalid goal"};
      else if (const std::optional<StopReason> budget = objective.budget_stop_reason())
        reason = *budget;
      else if (limited && counter.poses.load() >= pose_budget)
        reason = {StopCause::max_evaluations};  // the pose checks' share of the budget ended the plan
      else if (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        reason = {StopCause::iteration_limit, "no path within the planner's time"};
      else
        reason = {StopCause::failed, "no path: " + status.asString()};
    }
    objective.record_pose_checks(counter.poses.load() - charged, per_evaluation);
    charged = counter.poses.load();

    // The fit, judged by the exact evaluation and counted like any solver's point; where its motion
    // touches an obstacle (the family cannot follow the path exactly), refit with more weight there.
    // Feasible points have a negative fitness (-1/cost, docs/problem.md) and infeasible ones 0 or
    // more, so only a negative one is asked again (the evaluation's own verdict, not counted).
    auto judged_feasible = [&](const PathFit& f) { return objective(f.x) < 0.0 && problem.feasible(f.x); };
    PathFit fit = js.fit_path(path);
    bool feasible = judged_feasible(fit);
    std::vector<std::pair<double, double>> emphasis;
    std::int64_t refits = 0;
    for (; solved && !feasible && refits < s.refits && !objective.done(); ++refits) {
      const double contact = js.first_contact(fit.x);
      if (contact < 0.0) break;  // certified free, infeasible for another reason (a limit): no weight helps
      constexpr double kSameContact = 0.02, kFirstWeight = 10.0, kGrowth = 4.0;
      auto same = std::find_if(emphasis.begin(), emphasis.end(),
                               [&](const auto& e) { return std::abs(e.first - contact) < kSameContact; });
      if (same != emphasis.end())
        same->second *= kGrowth;
      else
        emphasis.emplace_back(contact, kFirstWeight);
      fit = js.fit_path(path, emphasis);
      feasible = judged_feasible(fit);
    }
    a["fit"] = {{"max_deviation_rad", fit.max_deviation},
                {"duration", fit.duration},
                {"clamped", fit.clamped},
                {"refits", refits},
                {"feasible", feasible}};
    if (!fit.note.empty()) a["fit"]["note"] = fit.note;
    report["attempts"].push_back(a);
    return solved && feasible;
  };

  // Another attempt only while the budget lasts (a plan the budget ended is not tried again).
  std::int64_t attempts = 0;
  while (attempts < s.attempts && !objective.done() && !out_of_budget())
    if (attempt(attempts++)) break;
  if (reason.detail == "path found" && !objective.best_point().empty() && !problem.feasible(objective.best_point()))
    reason = {StopCause::failed, "path found, but no fit of it is feasible after " + std::to_string(attempts) +
                                     " attempt(s)"};
  report["pose_checks"] = counter.poses.load();
  report["state_checks"] = counter.states.load();
  report["edge_checks"] = counter.edges.load();
  report["pose_checks_per_evaluation"] = per_evaluation;
  report["seconds"] = seconds_since(started);
  files_["ompl.json"] = report.dump(2) + "\n";
  return reason;
}

OptimizerEntry OmplOptimizer::registry_entry() {
  configure_ompl_once();
  OptimizerEntry entry;
  entry.name = "ompl";
  // Each planner with the parameters it takes (as planner.NAME), as OMPL declares them.
  std::string names;
  for (const PlannerInfo& p : planners()) {
    std::string parameters;
    for (const std::string& name : planner_parameters(p.name)) parameters += (parameters.empty() ? "" : " ") + name;
    names += (names.empty() ? "" : "; ") + p.name + (p.reproducible ? "" : "*") + " (" + parameters + ")";
  }
  entry.description =
      "OMPL's geometric planners in the joint space (edges certified in continuous time), the path simplified, "
      "fitted to the trajectory family and timed within the limits; planners, with their parameters as "
      "planner.NAME: " +
      names + " (*: not reproducible from the seed)";
  entry.options = settings_table().specs();
  entry.passthrough_prefix = "planner.";
  entry.make = [](const Options& o) { return std::make_unique<OmplOptimizer>(o); };
  return entry;
}

}  // namespace sextic
