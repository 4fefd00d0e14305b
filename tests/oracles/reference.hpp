#pragma once
// A straightforward evaluation of the paper's fitness, kept as the yardstick for the fast path:
// generic 4x4 homogeneous DH transforms with std::sin/std::cos, the limits' maxima from the generic
// polynomial root finder, every sample tested, no early exit, no batching. Benchmarked beside
// TrajectoryProblem::fitness (build/bin/sextic-perf) and tested to give the same metrics.

#include <span>
#include <vector>

#include "sextic/collision/checker.hpp"
#include "sextic/problem/scenario.hpp"

namespace sextic {

struct ReferenceMetrics {
  double fitness = 0.0;
  double f_theta = 0.0;
  double f_c = 0.0;
  double max_velocity = 0.0;
  double max_acceleration = 0.0;
  bool within_limits = true;
  bool collision = false;
  double min_clearance = 0.0;  // the checker's clearance, smallest over the samples (if measured)
};

// The arm polyline by the textbook product of 4x4 link transforms (std::cos, std::sin).
std::vector<Vec3> reference_arm_points(const Robot& robot, std::span<const double> q);

// measure_clearance: also the checker's clearance at every sample (for tests; not part of the fitness).
ReferenceMetrics reference_evaluate(const Scenario& scenario, const CollisionChecker& checker,
                                    std::span<const double> g, bool measure_clearance = false);

}  // namespace sextic
