#pragma once
// The exact geometry of a motion, whatever the checker: each link's capsule against the obstacles'
// true shapes, and the self-collision pairs against each other, at the problem's time samples.
// One implementation for evaluate() (its min_distance), plan's warning, the view and Python.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "sextic/model/robot.hpp"

namespace sextic {

class TrajectoryProblem;

// A closest approach (mm): the exact signed distance, less the capsules' radii (negative: that
// deep inside), with where and between what.
struct ExactApproach {
  double distance = std::numeric_limits<double>::infinity();
  double time = 0.0;  // s
  std::size_t sample = 0;
  int link = -1;        // the capsule (TrajectoryProblem::capsules())
  int obstacle = -1;    // the obstacle; -1 for a self-collision pair
  int other_link = -1;  // the pair's second capsule; -1 for an obstacle
};

// The smallest exact distances over the samples: to the obstacles, and between the pairs.
struct ExactClosest {
  ExactApproach obstacles;
  ExactApproach self;
  double distance() const noexcept { return obstacles.distance < self.distance ? obstacles.distance : self.distance; }
};

// Per capsule and sample: the exact distance to the nearest obstacle and which it is (-1, +inf
// without obstacles).
struct DistanceProfile {
  std::vector<std::vector<double>> distance;  // [capsule][sample]
  std::vector<std::vector<int>> obstacle;
};

// The pair of closest points of a capsule's segment and an obstacle's surface.
struct ClosestPoints {
  Vec3 link_point = Vec3::Zero();
  Vec3 obstacle_point = Vec3::Zero();
};

// Over the samples of x's motion (TrajectoryProblem::exact_pose() at each).
ExactClosest exact_closest(const TrajectoryProblem& problem, std::span<const double> x);
DistanceProfile distance_profile(const TrajectoryProblem& problem, std::span<const double> x);
// At time t of x's motion, for capsule `link` and obstacle `obstacle`.
ClosestPoints closest_points(const TrajectoryProblem& problem, std::span<const double> x, double t, int link,
                             int obstacle);

}  // namespace sextic
