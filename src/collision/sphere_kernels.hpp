#pragma once
// Vector loops over a robot's spheres (links whose two ends are one arm point, as a spherized
// robot's 59 are): which spheres may touch an obstacle or each other, and their exact distances to
// each obstacle, many spheres per instruction. The checkers use them as filters before their exact
// scalar tests, or, for the distances, in place of them: every distance is the scalar
// signed_distance()'s expression in its order, so each value is the same to the bit (tested in
// tests/test_sphere_kernels.cpp), whatever the instruction set.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sextic/model/aabb.hpp"
#include "sextic/model/link_geometry.hpp"
#include "sextic/model/obstacle.hpp"
#include "sextic/model/robot.hpp"
#include "sextic/support/instruction_set.hpp"

namespace sextic::sphere_kernels {

// An obstacle in the form the loops read: its centre, its rotation's transpose row by row (a point's
// coordinates in the shape's frame), and its sizes (a box's half extents; a sphere's radius; a
// cylinder's radius and half length).
struct ShapeForm {
  enum class Kind { box, sphere, cylinder } kind = Kind::box;
  double center[3] = {0, 0, 0};
  double to_local[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double size[3] = {0, 0, 0};
};
ShapeForm shape_form(const Obstacle& obstacle);

struct Kernels {
  // x, y, z[k] = the coordinates of arm point point[k] (`arm`: three packed coordinates per point);
  // false when one of them is not finite.
  bool (*gather)(const double* arm, const std::uint32_t* point, std::size_t count, double* x, double* y, double* z);
  // near[k] = 1 where centre k lies in `box` (closed), else 0; whether any does. A NaN centre is in
  // no box.
  bool (*in_box)(const double* x, const double* y, const double* z, std::size_t count, const Aabb& box,
                 std::int64_t* near);
  // least[k] = min(least[k], signed_distance(shape, centre k) - radius[k]).
  void (*lower_distance)(const double* x, const double* y, const double* z, const double* radius, std::size_t count,
                         const ShapeForm& shape, double* least);
  // near[k] = 1 where centre c = {x, y, z} and centre k, (x, y, z)[k], may lie within reach[k] of
  // each other (a filter for a row of pairs, whose partners lie side by side: their distance is at
  // most reach[k] + 1e-6 mm, with a relative margin of 1e-9 on its square for the rounding, or not a
  // number), else 0; whether any may.
  bool (*row_within)(const double* c, const double* x, const double* y, const double* z, const double* reach,
                     std::size_t count, std::int64_t* near);
  // The row's gaps, c = {x, y, z, radius}: gap[k] = segment_pair_distance(c, c, k, k).distance - c's
  // radius - r[k], to the bit.
  void (*row_gaps)(const double* c, const double* x, const double* y, const double* z, const double* r,
                   std::size_t count, double* gap);
};

// The loops for the instruction set instruction_set() picks, or for `set` (the baseline's in a
// build without the vector versions; the caller checks that the CPU runs `set`).
const Kernels& kernels();
const Kernels& kernels(InstructionSet set);

// A robot's sphere centres side by side, as the loops read them: x, y, z[k] of arm point point[k].
struct Centres {
  alignas(64) std::array<double, kMaxArmPoints> x, y, z;
  // Gathers them (at most kMaxArmPoints); false when one is not finite.
  bool gather(std::span<const Vec3> arm, std::span<const std::uint32_t> point) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "arm points are three packed coordinates");
    return kernels().gather(arm.data()->data(), point.data(), point.size(), x.data(), y.data(), z.data());
  }
};

// A robot's spheres (capsules whose two ends are one arm point) among a fixed set of obstacles, as
// the loops read them. Empty without obstacles, with more than kMaxObstacles (one obstacle-tree query
// per sphere then visits fewer; chosen, not measured beyond the MotionBenchMaker scenes' 7 to 21), or
// with more spheres than a robot has arm points.
struct SphereSet {
  static constexpr std::size_t kMaxObstacles = 64;
  std::vector<std::uint32_t> point;  // each sphere's centre, an arm point
  std::vector<double> radius;
  std::vector<std::size_t> capsule;  // its index among the capsules
  std::vector<ShapeForm> forms;      // per obstacle

  SphereSet() = default;
  SphereSet(std::span<const LinkCapsule> capsules, std::span<const Obstacle> obstacles);
  bool active() const noexcept { return !point.empty(); }
  // out[k] = min over the obstacles of signed_distance(obstacle, centre k) - radius[k].
  void least(const Centres& c, double* out) const;
  // The same values, taken from those this thread last remembered when they were computed for these
  // centres by a set of the same spheres and obstacles (both to the bit): a report asks for them at
  // one pose for its clearance, its time bound and its exact distances, through the checker and the
  // problem, each with a set of its own. `remember` keeps these for the next call.
  void least_reusing(const Centres& c, double* out, bool remember) const;
  // The same spheres and obstacles, to the bit.
  bool same_as(const SphereSet& other) const noexcept;
  // How many times least() has run on this thread (for the tests of the reuse).
  static std::uint64_t computed_on_this_thread() noexcept;

  // Which construction the members come from (a copy's are the same; they must not be changed
  // after it): sets of one construction need no comparison. 0 for a set the constructor did not
  // fill, which is then compared in full.
  std::uint64_t serial = 0;
};

// Walks the spheres along the capsules (or ArmLinks::each()'s links, in the same order): at(l) is
// the sphere's index when capsule l is the next sphere (SphereSet::capsule is in that order), else
// SIZE_MAX.
struct SphereCursor {
  std::span<const std::size_t> capsules;
  std::size_t next = 0;
  std::size_t at(std::size_t l) noexcept { return next < capsules.size() && capsules[next] == l ? next++ : SIZE_MAX; }
};

}  // namespace sextic::sphere_kernels
