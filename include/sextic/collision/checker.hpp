#pragma once
// Collision checkers test the arm's capsules (by default the polyline's segments, each inflated by the
// link radius) against the obstacles, and, when the world lists pairs of capsules, the capsules
// against each other. They are chosen by name from a registry; see docs/collision.md.

#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/model/link_geometry.hpp"
#include "sextic/model/obstacle.hpp"
#include "sextic/support/options.hpp"
#include "sextic/support/registry.hpp"

namespace sextic {

struct World {
  std::vector<Obstacle> obstacles;
  double link_radius = 0.0;  // mm; of the polyline's segments when `capsules` is empty
  // The arm's capsules over the points the checkers are given; empty: the polyline's segments
  // [i, i + 1], each with link_radius.
  std::vector<LinkCapsule> capsules = {};
  // Pairs of capsules tested against each other (self-collision); empty: none.
  std::vector<CapsulePair> self_pairs = {};
};

// The closest approach of one arm pose, in the checker's own clearance measure (mm, negative when
// penetrating). link is the capsule's index (the polyline's segment by default), obstacle the
// obstacle's; for two capsules of the arm (self-collision) obstacle is -1 and other_link the
// second capsule.
struct PoseClearance {
  double clearance = std::numeric_limits<double>::infinity();
  int link = -1;
  int obstacle = -1;
  int other_link = -1;
};

// The links a checker tests: World::capsules, or the polyline's segments. Capsules of equal radius
// form a group (checkers that inflate the obstacles by the radius keep one copy per group).
class ArmLinks {
 public:
  ArmLinks() = default;
  explicit ArmLinks(const World& world);
  // f(link, a, b, group) for every link of an arm of `points` points, in index order.
  template <class F>
  void each(std::size_t points, F&& f) const {
    if (capsules_.empty()) {
      for (std::size_t i = 0; i + 1 < points; ++i) f(i, i, i + 1, std::size_t{0});
      return;
    }
    for (std::size_t k = 0; k < capsules_.size(); ++k) f(k, capsules_[k].a, capsules_[k].b, group_[k]);
  }
  // The group of link `link`.
  std::size_t group_of(std::size_t link) const noexcept { return capsules_.empty() ? 0 : group_[link]; }
  // The radius of each group (one group, link_radius, for the polyline).
  const std::vector<double>& radii() const noexcept { return radii_; }
  double max_radius() const noexcept;

 private:
  std::vector<LinkCapsule> capsules_;
  std::vector<std::size_t> group_;
  std::vector<double> radii_;
};

// How fast the arm may move over a stretch of time, for certification's steps: link[c] (mm/s)
// bounds the speed of every point of link c (ArmLinks order), pair[p] how fast the gap of
// self-collision pair p (World::self_pairs order) can shrink, and any_point the speed of any point
// of the arm (at least every link's).
struct LinkSpeeds {
  std::span<const double> link;
  std::span<const double> pair;
  double any_point = 0.0;
};

// What a checker's clearance measures against the obstacles' true shapes (docs/collision.md).
enum class ClearanceMeasure {
  exact,         // the true signed distance: a pose it passes clears the true shapes
  conservative,  // a surface that encloses each shape: it never passes a pose in contact
  approximate,   // a surface that may cut into a shape (the paper's superquadric rounds a box's corners)
};

// What a certificate by this checker is a certificate against, in the words every output uses
// ("the superquadric checker's surfaces, which may cut into the true shapes").
std::string certified_against(std::string_view checker, ClearanceMeasure measure);

class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  virtual std::string_view name() const noexcept = 0;

  // What its clearance and hit test measure; a checker that does not say is taken as approximate.
  virtual ClearanceMeasure measure() const noexcept { return ClearanceMeasure::approximate; }

  // True when any link of the pose hits any obstacle. May stop at the first hit; the hot path.
  virtual bool in_collision(std::span<const Vec3> arm) const = 0;

  // The smallest clearance over all links and obstacles. clearance <= 0 exactly when
  // in_collision() is true.
  virtual PoseClearance clearance(std::span<const Vec3> arm) const = 0;

  // The same where it is below `cutoff` (value and pair, to the bit: a report's least clearance
  // relies on it); pairs of link and obstacle that provably cannot come below it may be skipped,
  // and then the result is only known to be >= cutoff (a value >= cutoff; +inf will do). For
  // callers that want the minimum over many poses.
  virtual PoseClearance clearance_below(std::span<const Vec3> arm, double cutoff) const {
    (void)cutoff;
    return clearance(arm);
  }

  // A cheap lower bound on clearance(arm).clearance, for skipping poses that cannot hold the
  // minimum over many poses; -inf (the default) never skips.
  virtual double clearance_lower_bound(std::span<const Vec3> arm) const {
    (void)arm;
    return -std::numeric_limits<double>::infinity();
  }

  // A lower bound (mm) on the Euclidean distance between the arm's links (with their radius) and
  // the checker's collision geometry; at most 0 when they may touch. Continuous-time
  // certification advances in time by this distance over a bound on the arm's speed.
  virtual double distance_lower_bound(std::span<const Vec3> arm) const = 0;

  // A lower bound (s) on how long the arm, moving within `speeds` from this pose, stays out of
  // contact with the checker's collision geometry: each link's distance over its own speed (and
  // each pair's gap over its rate), at most 0 when it may touch; +inf when nothing that could touch
  // moves. The default is distance_lower_bound() over speeds.any_point; checkers override it so
  // that a slow link near an obstacle does not slow the steps of the whole arm.
  virtual double time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const;

  // Whether time_lower_bound(arm, speeds) > 0 proves in_collision(arm) false for every link and
  // pair that moves under `speeds` (those at rest keep their contacts): true when each one it
  // counts is measured by the very distance in_collision() decides by, or by a lower bound on it.
  // Certification then spares the contact test at the times it steps to between two checks.
  virtual bool time_bound_clears_contact() const { return false; }

  // Whether clearance(arm).clearance <= 0 is in_collision(arm) to the bit at every pose (the
  // contract above, with no tolerance between the two tests): a report, which measures the
  // clearance at each time it checks, then needs no contact test there.
  virtual bool clearance_decides_contact() const { return false; }

  // distance_lower_bound() for link `link` alone (ArmLinks order), its segment's ends at a and b;
  // -inf (the default) when the checker cannot tell one link's distance apart: certification then
  // checks the interval step by step.
  virtual double link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const {
    (void)link, (void)a, (void)b;
    return -std::numeric_limits<double>::infinity();
  }

  // Boxes (base frame) outside of which no link segment touches an obstacle: a link that meets
  // none of them is in contact with no obstacle (self-collision pairs, World::self_pairs, are not
  // bounded by them). Certification clears whole intervals between samples with them, and the
  // pairs with their own gaps. Empty with obstacles (the default): certification checks time
  // step by time step.
  virtual std::span<const Aabb> contact_bounds() const { return {}; }

  // The first sample of the block at which in_collision() would be true, or batch.samples when
  // there is none: the fitness's hot path. The default asks in_collision() sample by sample;
  // checkers override it to reject a link over the whole block, or over vectors of samples, first.
  virtual std::size_t first_collision(const ArmBatch& batch) const;
};

// The time (s) to close `distance` (mm) at `speed` (mm/s): 0 when already within reach, +inf when
// nothing moves.
inline double time_to_cover(double distance, double speed) noexcept {
  if (!(distance > 0.0)) return 0.0;
  return speed > 0.0 ? distance / speed : std::numeric_limits<double>::infinity();
}

// A radius around obstacle_center() that contains the obstacle.
double bounding_radius(const Obstacle& obstacle);

// Lower bound on the distance between segment [a, b] inflated by `radius` and the obstacle.
double distance_lower_bound(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double radius);

struct CheckerEntry {
  std::string name;
  std::string description;
  std::vector<OptionSpec> options;
  std::function<std::unique_ptr<CollisionChecker>(const World&, const Options&)> make;
};

class CheckerRegistry final : public NamedRegistry<CheckerEntry> {
 public:
  static CheckerRegistry& instance();

 private:
  CheckerRegistry();
};

// Builds the checker `name` for `world`; throws InputError at `where` naming the valid checkers
// when the name is unknown, or an option when it is invalid.
std::unique_ptr<CollisionChecker> make_checker(const std::string& name, const World& world,
                                               const RawOptions& options = {}, const SourceLocation& where = {});

}  // namespace sextic
