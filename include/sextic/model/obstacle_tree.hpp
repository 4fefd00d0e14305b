#pragma once
// A bounding-volume tree over the obstacles' axis-aligned boxes (a broadphase): with many
// obstacles, a query visits only those whose box may matter, so far obstacles cost nothing per
// link and pose. Callers keep their own per-obstacle tests at the leaves, so results are the same
// as a loop over every obstacle. Below kMinObstacles a plain loop is faster, and callers use one.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sextic/model/aabb.hpp"

namespace sextic {

class ObstacleTree {
 public:
  static constexpr std::size_t kMinObstacles = 16;

  ObstacleTree() = default;
  // boxes[i] must contain everything the caller tests for obstacle i.
  explicit ObstacleTree(std::vector<Aabb> boxes);

  // True when queries should go through the tree (enough obstacles to pay for it).
  bool active() const noexcept { return leaves_ >= kMinObstacles; }

  // visit(i) for every obstacle i whose box overlaps `query` (in no particular order).
  template <class Visit>
  void overlapping(const Aabb& query, Visit&& visit) const;

  // visit(i) for every obstacle i whose box may lie within `cutoff + shift` of `query`: a node is
  // skipped only when the gap between its box and `query` is positive and at least cutoff + shift
  // (with a margin for rounding). `cutoff` is re-read after each visit, so a visitor that keeps a
  // minimum can lower it. Nearer nodes are visited first.
  template <class Visit>
  void near(const Aabb& query, double shift, const double& cutoff, Visit&& visit) const;

  // The gap (Euclidean distance) between two boxes, 0 when they overlap.
  static double gap(const Aabb& a, const Aabb& b) noexcept {
    const Vec3 g = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
    return g.norm();
  }

 private:
  struct Node {
    Aabb box;
    // A leaf when first_child < 0: then item is the obstacle index.
    std::int32_t first_child = -1;  // the two children are first_child, first_child + 1
    std::int32_t item = -1;
  };
  void build(std::size_t self, std::vector<std::int32_t>& items, std::size_t begin, std::size_t end,
             const std::vector<Aabb>& boxes);
  std::vector<Node> nodes_;
  std::size_t leaves_ = 0;
};

// The box of segment [a, b], and the cube around its midpoint that holds every point of it.
inline Aabb segment_box(const Vec3& a, const Vec3& b) { return Aabb{a.cwiseMin(b), a.cwiseMax(b)}; }
inline Aabb midpoint_cube(const Vec3& a, const Vec3& b) {
  const Vec3 mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a).norm();
  return Aabb{mid.array() - half, mid.array() + half};
}

// Per thread, how many obstacle-level tests (a narrow-phase distance or contact test of one link
// against one obstacle) have run: tests check that far obstacles are not tested at all.
std::uint64_t& obstacle_tests() noexcept;

template <class Visit>
void ObstacleTree::overlapping(const Aabb& query, Visit&& visit) const {
  if (nodes_.empty()) return;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!node.box.overlaps(query)) continue;
    if (node.first_child < 0) {
      visit(static_cast<std::size_t>(node.item));
      continue;
    }
    stack[top++] = node.first_child;
    stack[top++] = node.first_child + 1;
  }
}

template <class Visit>
void ObstacleTree::near(const Aabb& query, double shift, const double& cutoff, Visit&& visit) const {
  if (nodes_.empty()) return;
  // The gap is computed in floating point; a node is skipped only with room to spare.
  auto skip = [&](double g) { return g > 0.0 && g - shift - 1e-6 * (1.0 + g) >= cutoff; };
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (skip(gap(node.box, query))) continue;
    if (node.first_child < 0) {
      visit(static_cast<std::size_t>(node.item));
      continue;
    }
    const std::int32_t a = node.first_child, b = node.first_child + 1;
    const double ga = gap(nodes_[static_cast<std::size_t>(a)].box, query);
    const double gb = gap(nodes_[static_cast<std::size_t>(b)].box, query);
    // The nearer child last, so it is popped first.
    if (ga <= gb) {
      stack[top++] = b;
      stack[top++] = a;
    } else {
      stack[top++] = a;
      stack[top++] = b;
    }
  }
}

}  // namespace sextic
