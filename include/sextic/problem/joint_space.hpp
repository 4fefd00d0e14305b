#pragma once
// What a sampling-based planner (OMPL, sextic/optimizers/ompl_optimizer.hpp) needs of a problem:
// the configuration space (the joints' position range, the start and the goal), whether one pose
// is free, whether a straight joint-space edge is free in continuous time, and the way back from a
// joint-space path to the problem's own decision vector (its trajectory family, timed within the
// limits). A problem offers it through Problem::joint_space(), as it offers its smooth side.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace sextic {

// A path through joint space: its vertices, start and goal included, joined by straight edges.
using JointPath = std::vector<std::vector<double>>;

// Its length (L2 in joint space, rad) from the start to each vertex; the last is the whole length.
std::vector<double> cumulative_lengths(const JointPath& path);

// The answer for one straight edge q(s) = a + s (b - a), s in [0, 1].
struct EdgeCheck {
  bool free = true;           // no contact deeper than the problem's certification tolerance
  std::uint64_t poses = 0;    // poses checked (the cost, counted toward the budget)
  double last_free = 1.0;     // the largest s checked free before the first contact (1 when free)
};

// A joint-space path fitted to the trajectory family.
struct PathFit {
  std::vector<double> x;           // the decision vector (inside the problem's bounds)
  double max_deviation = 0.0;      // rad: the largest |q(t) - path| over the fit's points, any joint
  double duration = 0.0;           // s: T chosen (the smallest within every limit, for a free duration)
  bool clamped = false;            // a coefficient or the duration was clamped into its bounds
  std::string note;                // what limited it, in words (empty when nothing did)
};

class JointSpace {
 public:
  virtual ~JointSpace() = default;

  virtual std::size_t joint_count() const noexcept = 0;
  // Each joint's position range (rad): its limit, or +-pi around the start for a joint without one.
  virtual std::span<const double> position_lower() const noexcept = 0;
  virtual std::span<const double> position_upper() const noexcept = 0;
  virtual std::span<const double> start_pose() const noexcept = 0;
  virtual std::span<const double> goal_pose() const noexcept = 0;

  // The number of poses one evaluation of the fitness checks (its time samples): a planner's pose
  // checks count toward an evaluation budget at this rate, so budgets mean the same for a planner
  // as for a GA.
  virtual std::size_t poses_per_evaluation() const noexcept = 0;

  // Whether pose q is within the position range and free of contact (obstacles and the
  // self-collision pairs), as the problem's checker judges it. Thread-safe.
  virtual bool pose_free(std::span<const double> q) const = 0;

  // Whether the straight edge from a to b is free in continuous time: conservative advancement
  // with the checker's distance bounds, as the problem's certification of a trajectory, so that no
  // contact deeper than the tolerance falls between two checked poses. `a` is taken as checked
  // (OMPL's contract for motion validators); b is checked. Thread-safe.
  virtual EdgeCheck edge_free(std::span<const double> a, std::span<const double> b) const = 0;

  // The decision vector whose motion follows `path` (from the start pose to the goal pose) most
  // closely in joint space, in the family's own timing (the straight line gives the family's
  // straight-line point), and the shortest duration within the velocity, acceleration and jerk
  // limits when the duration is free. std::invalid_argument when the path does not join the start
  // to the goal.
  // `emphasis`: times (fractions of the duration, in [0, 1]) and weights; fit points near each
  // (within a few hundredths) count that many times more, to pull the motion onto the path where an
  // earlier fit left it in contact.
  virtual PathFit fit_path(const JointPath& path, std::span<const std::pair<double, double>> emphasis = {}) const = 0;

  // The first time (a fraction of the duration) at which the motion of x is in contact, over
  // continuous time (the certification's), or a negative number when it is certified free.
  virtual double first_contact(std::span<const double> x) const = 0;
};

}  // namespace sextic
