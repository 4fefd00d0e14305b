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
  explicit BoundingSphereChecker(sextic::World world) : world_(std::move(world)) {}
  std::string_view name() const noexcept override { return "bounding_spheres"; }
  bool in_collision(std::span<const sextic::Vec3> arm) const override { return clearance(arm).clearance <= 0.0; }
  sextic::PoseClearance clearance(std::span<const sextic::Vec3> arm) const override {
    sextic::PoseClearance best;
    for (std::size_t i = 0; i + 1 < arm.size(); ++i)
      for (std::size_t o = 0; o < world_.obstacles.size(); ++o) {
        // The library's bound: segment midpoint to sphere centre, less both radii and the link's.
        const double d = sextic::distance_lower_bound(world_.obstacles[o], arm[i], arm[i + 1], world_.link_radius);
        if (d < best.clearance) best = {d, static_cast<int>(i), static_cast<int>(o)};
      }
    return best;
  }
  double distance_lower_bound(std::span<const sextic::Vec3> arm) const override {
    return std::max(0.0, clearance(arm).clearance);  // its clearance is a true distance to the spheres
  }

 private:
  sextic::World world_;
};

const bool registered = [] {
  sextic::CheckerRegistry::instance().add(
      {"bounding_spheres", "each obstacle as its bounding sphere (conservative, coarse)", {},
       [](const sextic::World& world, const sextic::Options&) { return std::make_unique<BoundingSphereChecker>(world); }});
  return true;
}();

}  // namespace
