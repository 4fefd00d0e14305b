// A collision checker that lives outside Sextic: each obstacle replaced by its bounding sphere.
// Conservative (it never misses a contact with the true shape) and cheap; coarse near boxes.
// This file is the whole checker: one class and one registration.

#include <algorithm>
#include <limits>
#include <memory>

#include <sextic/collision/checker.hpp>

namespace {

class BoundingSphereChecker final : public sextic::CollisionChecker {
 public:
  explicit BoundingSphereChecker(sextic::World world) : world_(std::move(world)), links_(world_) {}
  std::string_view name() const noexcept override { return "bounding_spheres"; }
  sextic::ClearanceMeasure measure() const noexcept override { return sextic::ClearanceMeasure::conservative; }
  bool in_collision(std::span<const sextic::Vec3> arm) const override { return clearance(arm).clearance <= 0.0; }
  sextic::PoseClearance clearance(std::span<const sextic::Vec3> arm) const override {
    sextic::PoseClearance best;
    // Every link: the robot's capsules (each with its radius group), or the polyline's segments.
    links_.each(arm.size(), [&](std::size_t link, std::size_t a, std::size_t b, std::size_t group) {
      for (std::size_t o = 0; o < world_.obstacles.size(); ++o) {
        // The library's bound: segment midpoint to sphere centre, less both radii and the link's.
        const double d = sextic::distance_lower_bound(world_.obstacles[o], arm[a], arm[b], links_.radii()[group]);
        if (d < best.clearance) best = {d, static_cast<int>(link), static_cast<int>(o)};
      }
    });
    return best;
  }
  double distance_lower_bound(std::span<const sextic::Vec3> arm) const override {
    return std::max(0.0, clearance(arm).clearance);  // its clearance is a true distance to the spheres
  }

 private:
  sextic::World world_;
  sextic::ArmLinks links_;  // the links of world_'s arm
};

const bool registered = [] {
  sextic::CheckerRegistry::instance().add({"bounding_spheres",
                                           "each obstacle as its bounding sphere (conservative, coarse)",
                                           {},
                                           [](const sextic::World& world, const sextic::Options&) {
                                             return std::make_unique<BoundingSphereChecker>(world);
                                           }});
  return true;
}();

}  // namespace
