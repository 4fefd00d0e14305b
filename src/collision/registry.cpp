#include <algorithm>
#include <array>
#include <cmath>

#include "sextic/collision/checker.hpp"
#include "sextic/collision/self_collision.hpp"
#include "sextic/collision/superquadric.hpp"
#include "sextic/support/overloaded.hpp"

namespace sextic {

std::string certified_against(std::string_view checker, ClearanceMeasure measure) {
  const std::string name(checker);
  switch (measure) {
    case ClearanceMeasure::exact: return "the true shapes (the " + name + " checker's exact distance)";
    case ClearanceMeasure::conservative: return "the " + name + " checker's surfaces, which enclose the true shapes";
    case ClearanceMeasure::approximate: break;
  }
  return "the " + name + " checker's surfaces, which may cut into the true shapes";
}

std::size_t CollisionChecker::first_collision(const ArmBatch& batch) const {
  std::array<Vec3, kMaxArmPoints> arm;
  const std::span<Vec3> view(arm.data(), batch.points);
  for (std::size_t k = 0; k < batch.samples; ++k) {
    batch.gather(k, view);
    if (in_collision(view)) return k;
  }
  return batch.samples;
}

double CollisionChecker::time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const {
  return time_to_cover(distance_lower_bound(arm), speeds.any_point);
}

ArmLinks::ArmLinks(const World& world) : capsules_(world.capsules) {
  if (capsules_.empty()) {
    radii_.push_back(world.link_radius);
    return;
  }
  for (const LinkCapsule& c : capsules_) {
    // Groups by exact radius, in order of first appearance.
    const auto it = std::find(radii_.begin(), radii_.end(), c.radius);
    group_.push_back(static_cast<std::size_t>(it - radii_.begin()));
    if (it == radii_.end()) radii_.push_back(c.radius);
  }
}

double ArmLinks::max_radius() const noexcept { return *std::max_element(radii_.begin(), radii_.end()); }

double bounding_radius(const Obstacle& obstacle) {
  return std::visit(Overloaded{
                        [](const Box& box) { return box.half_extents().norm(); },
                        [](const Sphere& sphere) { return sphere.radius; },
                        [](const Cylinder& c) { return std::hypot(c.radius, 0.5 * c.length); },
                    },
                    obstacle);
}

double distance_lower_bound(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double radius) {
  return (0.5 * (a + b) - obstacle_center(obstacle)).norm() - 0.5 * (b - a).norm() - bounding_radius(obstacle) - radius;
}

CheckerRegistry::CheckerRegistry() : NamedRegistry("collision checker") {
  add({"superquadric",
       "the paper's test: each link segment against the superquadric of each shape (box exponent 8, "
       "inside the box), inflated by the link radius; clearance: first-order distance (mm) to it",
       {},
       [](const World& world, const Options&) { return std::make_unique<SuperquadricChecker>(world, false); }});
  add({"superquadric_conservative",
       "the superquadric test with every shape scaled so its surface encloses it (box: 3^(1/8)); "
       "never misses a contact with the true shape",
       {},
       [](const World& world, const Options&) { return std::make_unique<SuperquadricChecker>(world, true); }});
}

CheckerRegistry& CheckerRegistry::instance() {
  static CheckerRegistry registry;
  return registry;
}

std::unique_ptr<CollisionChecker> make_checker(const std::string& name, const World& world, const RawOptions& options,
                                               const SourceLocation& where) {
  const CheckerRegistry& registry = CheckerRegistry::instance();
  const CheckerEntry* entry = registry.find(name);
  if (!entry) throw InputError(where, "collision", registry.unknown(name));
  std::unique_ptr<CollisionChecker> checker =
      entry->make(world, Options::resolve(entry->options, options, "collision.options"));
  if (world.self_pairs.empty()) return checker;
  return std::make_unique<SelfCollisionChecker>(std::move(checker), world);
}

}  // namespace sextic
