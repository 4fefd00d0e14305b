#include "sextic/collision/fcl_checker.hpp"
#include "sextic/support/overloaded.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "collision/sphere_kernels.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sextic {
namespace {

using S = double;

// Contact is decided by FCL's GJK, whose tolerance is about 1e-6 mm; the bounding-box rejection
// before it keeps this much slack so it never rejects a pair GJK would call touching.
constexpr double kBoundsSlack = 1e-5;

bool segment_overlaps(const Vec3& a, const Vec3& b, const Aabb& box) {
  for (int axis = 0; axis < 3; ++axis)
    if (std::min(a[axis], b[axis]) > box.hi[axis] || std::max(a[axis], b[axis]) < box.lo[axis]) return false;
  return true;
}

fcl::Transform3<S> pose(const Mat3& rotation, const Vec3& center) {
  fcl::Transform3<S> tf = fcl::Transform3<S>::Identity();
  tf.linear() = rotation;
  tf.translation() = center;
  return tf;
}

// The capsule around segment [a, b]: FCL capsules are centred, with their axis along local z.
// FCL holds geometry by shared_ptr, so making one per query would allocate on the hot path; each
// thread keeps one capsule and reshapes it instead.
struct LinkObject {
  std::shared_ptr<fcl::Capsule<S>> geometry = std::make_shared<fcl::Capsule<S>>(1.0, 1.0);
  fcl::CollisionObject<S> object{geometry};
  fcl::CollisionResult<S> result;  // reused: clear() keeps its storage

  void place(const Vec3& a, const Vec3& b, double radius) {
    geometry->radius = radius;
    geometry->lz = std::max((b - a).norm(), 1e-12);
    geometry->computeLocalAABB();
    object.setTransform(
        pose(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), b - a).toRotationMatrix(), 0.5 * (a + b)));
    object.computeAABB();
  }
};

LinkObject& link_object(const Vec3& a, const Vec3& b, double radius) {
  thread_local LinkObject link;
  link.place(a, b, radius);
  return link;
}

}  // namespace

struct FclChecker::Impl {
  ArmLinks links;
  std::vector<Obstacle> shapes;
  std::vector<std::unique_ptr<fcl::CollisionObject<S>>> obstacles;
  // Per radius group of `links`: each obstacle's bounds grown by the radius and GJK's tolerance,
  // and a tree over them.
  struct Group {
    double radius = 0.0;
    std::vector<Aabb> bounds;
    ObstacleTree tree;
  };
  std::vector<Group> groups;
  // Every link is a sphere (World::capsules, each with one end point): each one's contact is then
  // decided by its exact distance (link_hits()), the distance the time bound uses.
  bool all_spheres = false;
  // The links that are spheres (both ends one arm point, as a spherized robot's are), as the vector
  // loops read them: tested all at once against each obstacle's box (obstacle_boxes) and then in
  // closed form (spheres_hit()), when there are few enough obstacles; the other links go through
  // each().
  struct Spheres : sphere_kernels::SphereSet {
    std::vector<Aabb> obstacle_boxes;  // grown by the largest radius and kBoundsSlack
    bool only = false;                 // every link is a sphere
  } spheres;
};

FclChecker::FclChecker(const World& world) : impl_(std::make_unique<Impl>()) {
  impl_->links = ArmLinks(world);
  impl_->shapes = world.obstacles;
  const double widest = impl_->links.max_radius();
  for (const Obstacle& obstacle : world.obstacles) {
    // A capsule of radius r touches the shape only where its segment comes within r of it.
    const Aabb bounds = obstacle_bounds(obstacle);
    contact_bounds_.push_back({bounds.lo.array() - widest, bounds.hi.array() + widest});
    std::shared_ptr<fcl::CollisionGeometry<S>> geometry;
    fcl::Transform3<S> tf;
    std::visit(Overloaded{
                   [&](const Box& box) {
                     geometry = std::make_shared<fcl::Box<S>>(box.size);
                     tf = pose(box.rotation, box.center);
                   },
                   [&](const Sphere& sphere) {
                     geometry = std::make_shared<fcl::Sphere<S>>(sphere.radius);
                     tf = pose(Mat3::Identity(), sphere.center);
                   },
                   [&](const Cylinder& c) {
                     geometry = std::make_shared<fcl::Cylinder<S>>(c.radius, c.length);
                     tf = pose(c.rotation, c.center);
                   },
               },
               obstacle);
    auto object = std::make_unique<fcl::CollisionObject<S>>(geometry, tf);
    object->computeAABB();  // after placing it: FCL's narrow phase starts from the boxes
    impl_->obstacles.push_back(std::move(object));
  }
  for (const double radius : impl_->links.radii()) {
    Impl::Group group;
    group.radius = radius;
    for (const Obstacle& obstacle : world.obstacles) {
      const Aabb box = obstacle_bounds(obstacle);
      group.bounds.push_back({box.lo.array() - (radius + kBoundsSlack), box.hi.array() + (radius + kBoundsSlack)});
    }
    group.tree = ObstacleTree(group.bounds);
    impl_->groups.push_back(std::move(group));
  }
  impl_->all_spheres = !world.capsules.empty() && std::all_of(world.capsules.begin(), world.capsules.end(),
                                                               [](const LinkCapsule& c) { return c.a == c.b; });
  Impl::Spheres& spheres = impl_->spheres;
  static_cast<sphere_kernels::SphereSet&>(spheres) = sphere_kernels::SphereSet(world.capsules, world.obstacles);
  if (spheres.active()) {
    const double reach = *std::max_element(spheres.radius.begin(), spheres.radius.end()) + kBoundsSlack;
    for (const Obstacle& obstacle : world.obstacles) {
      const Aabb box = obstacle_bounds(obstacle);
      spheres.obstacle_boxes.push_back({box.lo.array() - reach, box.hi.array() + reach});
    }
    spheres.only = spheres.point.size() == world.capsules.size();
  }
}

FclChecker::~FclChecker() = default;

namespace {
// FCL asserts (and aborts the process) on non-finite coordinates; refuse them here instead.
void require_finite(const Vec3& a, const Vec3& b) {
  if (!a.allFinite() || !b.allFinite())
    throw std::invalid_argument("an arm point is not finite; the fcl checker cannot test it");
}
}  // namespace

double FclChecker::segment_distance(const Vec3& a, const Vec3& b, int* obstacle, std::size_t group_index,
                                   double cutoff) const {
  if (impl_->obstacles.empty()) return cutoff;
  const Impl::Group& group = impl_->groups.at(group_index);
  require_finite(a, b);
  // The exact signed distance from the shapes' distance functions (closest_on_segment: closed
  // form for boxes and spheres, Brent's search for cylinders): apart, FCL's GJK distance
  // agrees with it to GJK's tolerance, about 1e-6 mm (tests/test_collision.cpp), at several times
  // the cost; in contact it is minus the depth of the link's deepest point, which FCL 0.7 cannot
  // give safely (its EPA can fail an assertion and abort the process). FCL still decides contact
  // for capsules; for spheres this very expression does (link_hits()).
  double best = cutoff;
  if (group.tree.active()) {
    // A shape lies in its box: its distance is at least the gap to the link's box. Of equal
    // distances the lowest index is kept, as the loop below keeps it.
    int nearest = -1;
    group.tree.near(segment_box(a, b), group.radius, best, [&](std::size_t i) {
      const double d = closest_on_segment(impl_->shapes[i], a, b, 1e-9).distance - group.radius;
      if (d < best || (d == best && static_cast<int>(i) < nearest)) {
        best = d;
        nearest = static_cast<int>(i);
      }
    });
    if (obstacle && nearest >= 0) *obstacle = nearest;
    return best;
  }
  // The tree's pruning, shape by shape: a shape whose box is `best` away cannot come nearer.
  const Aabb segment = segment_box(a, b);
  for (std::size_t i = 0; i < impl_->shapes.size(); ++i) {
    const double gap = ObstacleTree::gap(group.bounds[i], segment);
    if (gap > 0.0 && gap - group.radius - 1e-6 * (1.0 + gap) >= best) continue;
    const double d = closest_on_segment(impl_->shapes[i], a, b, 1e-9).distance - group.radius;
    if (d < best) {
      best = d;
      if (obstacle) *obstacle = static_cast<int>(i);
    }
  }
  return best;
}

bool FclChecker::link_hits(const Vec3& a, const Vec3& b, std::size_t obstacle, double radius) const {
  ++obstacle_tests();
  require_finite(a, b);
  // A sphere (a link whose ends are one point, as the spherized robots' are) has a closed-form
  // exact distance to every shape: clearance() computes this very expression, so the verdict is
  // clearance <= 0 to the bit, at a small part of GJK's cost (its setup alone is most of a test).
  if (a == b) return signed_distance(impl_->shapes[obstacle], a) - radius <= 0.0;
  // Apart by more than FCL's tolerances and the rounding of the link's placement (both far below a
  // micrometre): its test could only say no, and costs about seven times the closed-form bound.
  constexpr double kApart = 1e-3;  // mm
  if (segment_distance_lower_bound(impl_->shapes[obstacle], a, b) - radius > kApart) return false;
  LinkObject& link = link_object(a, b, radius);
  fcl::CollisionRequest<S> request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  link.result.clear();
  fcl::collide(&link.object, impl_->obstacles[obstacle].get(), request, link.result);
  return link.result.isCollision();
}

namespace {
using sphere_kernels::SphereCursor;
using sphere_kernels::Centres;
void gather_centres(std::span<const Vec3> arm, std::span<const std::uint32_t> point, Centres& out) {
  if (!out.gather(arm, point)) throw std::invalid_argument("an arm point is not finite; the fcl checker cannot test it");
}
}  // namespace

bool FclChecker::spheres_hit(std::span<const Vec3> arm) const {
  const Impl::Spheres& spheres = impl_->spheres;
  const std::size_t count = spheres.point.size();
  Centres c;
  gather_centres(arm, spheres.point, c);
  alignas(64) std::array<std::int64_t, kMaxArmPoints> near;
  const auto& kernels = sphere_kernels::kernels();
  for (std::size_t o = 0; o < spheres.obstacle_boxes.size(); ++o) {
    if (!kernels.in_box(c.x.data(), c.y.data(), c.z.data(), count, spheres.obstacle_boxes[o], near.data())) continue;
    for (std::size_t k = 0; k < count; ++k) {
      if (near[k] == 0) continue;
      ++obstacle_tests();
      // link_hits()'s test for a sphere: clearance()'s expression, so the verdict is clearance <= 0.
      if (signed_distance(impl_->shapes[o], arm[spheres.point[k]]) - spheres.radius[k] <= 0.0) return true;
    }
  }
  return false;
}

void FclChecker::sphere_distances(std::span<const Vec3> arm, std::span<double> least, bool remember) const {
  // Remembered per thread: a report's steps ask for the clearance (which remembers) and then the
  // time bound at one pose, and its samples the clearance and then the problem's exact distances.
  Centres c;
  gather_centres(arm, impl_->spheres.point, c);
  impl_->spheres.least_reusing(c, least.data(), remember);
}

bool FclChecker::in_collision(std::span<const Vec3> arm) const {
  // Bounding boxes, then FCL's narrow phase for the pairs that may touch (the same tests as
  // first_collision()); the spheres first, all at once, when spheres_hit() takes them (the verdict
  // is an "or": the order does not change it).
  // A non-finite sphere centre is refused first, whatever the links before it.
  const bool have_spheres = impl_->spheres.active();
  if (have_spheres) {
    if (spheres_hit(arm)) return true;
    if (impl_->spheres.only) return false;
  }
  bool hit = false;
  impl_->links.each(arm.size(), [&](std::size_t, std::size_t i, std::size_t j, std::size_t g) {
    if (hit || (have_spheres && i == j)) return;
    require_finite(arm[i], arm[j]);
    const Impl::Group& group = impl_->groups[g];
    auto test = [&](std::size_t o) {
      hit = hit || (segment_overlaps(arm[i], arm[j], group.bounds[o]) && link_hits(arm[i], arm[j], o, group.radius));
    };
    if (group.tree.active()) {
      group.tree.overlapping(segment_box(arm[i], arm[j]), test);
      return;
    }
    for (std::size_t o = 0; o < impl_->obstacles.size() && !hit; ++o) test(o);
  });
  return hit;
}

std::size_t FclChecker::first_collision(const ArmBatch& batch) const {
  std::size_t first = batch.samples;
  impl_->links.each(batch.points, [&](std::size_t, std::size_t ia, std::size_t ib, std::size_t g) {
    const Impl::Group& group = impl_->groups[g];
    const Aabb swept = link_bounds(batch, ia, ib, 0.0);
    if (!swept.lo.allFinite() || !swept.hi.allFinite())
      throw std::invalid_argument("an arm point is not finite; the fcl checker cannot test it");
    // The earliest hit is a minimum over obstacles: the order of the visits does not matter.
    auto earliest = [&](std::size_t o) {
      if (!swept.overlaps(group.bounds[o])) return;  // clear over the whole block
      for (std::size_t k = 0; k < first; ++k) {
        const Vec3 a = batch.point(ia, k), b = batch.point(ib, k);
        if (segment_overlaps(a, b, group.bounds[o]) && link_hits(a, b, o, group.radius)) {
          first = k;
          break;
        }
      }
    };
    if (group.tree.active())
      group.tree.overlapping(swept, earliest);
    else
      for (std::size_t o = 0; o < impl_->obstacles.size(); ++o) earliest(o);
  });
  return first;
}

int FclChecker::nearest_obstacle(std::span<const Vec3> arm, std::size_t sphere, double distance) const {
  // segment_distance()'s choice: the lowest index among the nearest. The loops' distances are the
  // scalar ones to the bit (tested); should they ever differ, the nearest by the scalar ones.
  const Impl::Spheres& spheres = impl_->spheres;
  int nearest = -1;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < impl_->shapes.size(); ++o) {
    const double d = signed_distance(impl_->shapes[o], arm[spheres.point[sphere]]) - spheres.radius[sphere];
    if (d == distance) return static_cast<int>(o);
    if (d < least) {
      least = d;
      nearest = static_cast<int>(o);
    }
  }
  return nearest;
}

PoseClearance FclChecker::clearance(std::span<const Vec3> arm) const {
  // Link by link in order, the first nearest kept; the spheres' distances from the vector loops
  // (segment_distance()'s values, to the bit), and the obstacle of the nearest one found after.
  const Impl::Spheres& spheres = impl_->spheres;
  alignas(64) std::array<double, kMaxArmPoints> least;
  SphereCursor sphere{spheres.capsule};
  std::size_t nearest_sphere = SIZE_MAX;
  if (spheres.active()) sphere_distances(arm, least, true);
  PoseClearance best;
  impl_->links.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t g) {
    if (const std::size_t k = sphere.at(link); k != SIZE_MAX) {
      if (least[k] < best.clearance) {
        best = {least[k], static_cast<int>(link), -1};
        nearest_sphere = k;
      }
      return;
    }
    int obstacle = -1;
    const double d = segment_distance(arm[i], arm[j], &obstacle, g);
    if (d < best.clearance) {
      best = {d, static_cast<int>(link), obstacle};
      nearest_sphere = SIZE_MAX;
    }
  });
  if (nearest_sphere != SIZE_MAX) best.obstacle = nearest_obstacle(arm, nearest_sphere, best.clearance);
  return best;
}

double FclChecker::clearance_lower_bound(std::span<const Vec3> arm) const {
  // Apart, the distance between a link's box and an obstacle's box (grown by the link radius) is
  // no more than that between the shapes they contain.
  double bound = std::numeric_limits<double>::infinity();
  impl_->links.each(arm.size(), [&](std::size_t, std::size_t i, std::size_t j, std::size_t g) {
    const Impl::Group& group = impl_->groups[g];
    const Vec3 lo = arm[i].cwiseMin(arm[j]), hi = arm[i].cwiseMax(arm[j]);
    auto lower = [&](std::size_t o) {
      const Aabb& box = group.bounds[o];
      const Vec3 gap = (box.lo - hi).cwiseMax(lo - box.hi).cwiseMax(0.0);
      // Boxes that overlap allow contact, whose clearance is minus a depth: at most the link radius
      // plus the obstacle's bounding radius.
      const double b = gap.squaredNorm() > 0.0 ? gap.norm() - kBoundsSlack
                                               : -(group.radius + sextic::bounding_radius(impl_->shapes[o]));
      bound = std::min(bound, b);
    };
    // A node's gap is at most its members' gaps: skipped members cannot lower the minimum.
    if (group.tree.active())
      group.tree.near(Aabb{lo, hi}, kBoundsSlack, bound, lower);
    else
      for (std::size_t o = 0; o < group.bounds.size(); ++o) lower(o);
  });
  return bound;
}

PoseClearance FclChecker::clearance_below(std::span<const Vec3> arm, double cutoff) const {
  // As clearance(), with the links that cannot come below `cutoff` skipped: a sphere when its
  // distance is not below it (its exact distance is at hand), another link when no obstacle's bound
  // is.
  const Impl::Spheres& spheres = impl_->spheres;
  alignas(64) std::array<double, kMaxArmPoints> least;
  SphereCursor sphere{spheres.capsule};
  std::size_t nearest_sphere = SIZE_MAX;
  // Remembered, as clearance() does: a report's measuring steps ask for the time bound next.
  if (spheres.active()) sphere_distances(arm, least, true);
  PoseClearance best;
  impl_->links.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t g) {
    if (const std::size_t k = sphere.at(link); k != SIZE_MAX) {
      if (least[k] < std::min(cutoff, best.clearance)) {
        best = {least[k], static_cast<int>(link), -1};
        nearest_sphere = k;
      }
      return;
    }
    const Impl::Group& group = impl_->groups[g];
    bool near = false;
    const double limit = std::min(cutoff, best.clearance);
    // The bounding-sphere bound is exact for a link aimed at a sphere's centre: room for its rounding.
    auto may_be_near = [&](const Obstacle& o) {
      const double bound = sextic::distance_lower_bound(o, arm[i], arm[j], group.radius);
      return bound - 1e-9 * (1.0 + std::abs(bound)) < limit;
    };
    if (group.tree.active()) {
      // Obstacles the tree skips are at least `limit` away; the result is then only known to be
      // >= cutoff, as the interface allows. One obstacle that may be near settles it: the search
      // then keeps to the boxes that overlap (with no finite limit it would visit every obstacle).
      double reach = limit;
      group.tree.near(segment_box(arm[i], arm[j]), group.radius, reach, [&](std::size_t o) {
        if (near || !may_be_near(impl_->shapes[o])) return;
        near = true;
        reach = -std::numeric_limits<double>::infinity();
      });
    } else {
      for (const Obstacle& o : impl_->shapes) near = near || may_be_near(o);
    }
    if (!near) return;
    int obstacle = -1;
    const double d = segment_distance(arm[i], arm[j], &obstacle, g);
    if (d < best.clearance) {
      best = {d, static_cast<int>(link), obstacle};
      nearest_sphere = SIZE_MAX;
    }
  });
  if (nearest_sphere != SIZE_MAX) best.obstacle = nearest_obstacle(arm, nearest_sphere, best.clearance);
  return best;
}

double FclChecker::distance_lower_bound(std::span<const Vec3> arm) const {
  // The clearances are exact up to the cylinders' search tolerance (1e-9 mm); the margin keeps the
  // bound a bound with room to spare.
  return clearance(arm).clearance - 1e-3;
}

double FclChecker::time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const {
  double best = std::numeric_limits<double>::infinity();
  // The spheres' distances all at once (the values segment_distance() gives them, to the bit);
  // each link's step in the ArmLinks order as below.
  const Impl::Spheres& spheres = impl_->spheres;
  alignas(64) std::array<double, kMaxArmPoints> least;
  SphereCursor sphere{spheres.capsule};
  if (spheres.active()) sphere_distances(arm, least, false);
  impl_->links.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t g) {
    const std::size_t k = sphere.at(link);
    const double speed = link < speeds.link.size() ? speeds.link[link] : speeds.any_point;
    if (!(speed > 0.0)) return;  // a link at rest: its distance holds until the next check
    // Obstacles farther than the link covers in `best` cannot lower it.
    const double reach = speed * best;
    const double d = k != SIZE_MAX ? std::min(least[k], reach) : segment_distance(arm[i], arm[j], nullptr, g, reach);
    // As distance_lower_bound(): a margin for the cylinders' search tolerance.
    if (d < reach) best = std::min(best, time_to_cover(d - 1e-3, speed));
  });
  return best;
}

bool FclChecker::time_bound_clears_contact() const { return impl_->all_spheres; }

// (With no obstacle, the clearance asks nothing of the arm, while the contact test refuses a
// non-finite one: it keeps the test.)
bool FclChecker::clearance_decides_contact() const { return impl_->all_spheres && !impl_->shapes.empty(); }

double FclChecker::link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const {
  // As distance_lower_bound(), for one link.
  return segment_distance(a, b, nullptr, impl_->links.group_of(link)) - 1e-3;
}

CheckerEntry FclChecker::registry_entry() {
  return {"fcl",
          "exact: each link a capsule (of the link radius, or the robot's capsules) against the true shapes with "
          "FCL/libccd "
          "(bounding boxes first), spheres in closed form; clearance: exact distance (mm), or minus the depth of the "
          "deepest point in contact",
          {},
          [](const World& world, const Options&) { return std::make_unique<FclChecker>(world); }};
}

}  // namespace sextic
