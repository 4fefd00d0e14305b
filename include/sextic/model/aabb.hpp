#pragma once
// Axis-aligned boxes in the base frame, for cheap rejection before exact collision tests.

#include <limits>

#include "sextic/model/robot.hpp"

namespace sextic {

// An axis-aligned box; empty (lo > hi) by default.
struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  bool overlaps(const Aabb& other) const {
    return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
  }
};

}  // namespace sextic
