#include "sextic/model/obstacle_tree.hpp"

#include <algorithm>
#include <numeric>

namespace sextic {

std::uint64_t& obstacle_tests() noexcept {
  thread_local std::uint64_t count = 0;
  return count;
}

ObstacleTree::ObstacleTree(std::vector<Aabb> boxes) {
  leaves_ = boxes.size();
  if (boxes.empty()) return;
  std::vector<std::int32_t> items(boxes.size());
  std::iota(items.begin(), items.end(), 0);
  nodes_.reserve(2 * boxes.size());
  nodes_.emplace_back();
  build(0, items, 0, items.size(), boxes);
}

// Median split along the widest axis of the boxes' centres: depth about log2(n), far below the
// traversal stack's 128 (every split halves the items).
void ObstacleTree::build(std::size_t self, std::vector<std::int32_t>& items, std::size_t begin, std::size_t end,
                         const std::vector<Aabb>& boxes) {
  Aabb box;
  Aabb centres;
  for (std::size_t i = begin; i < end; ++i) {
    const Aabb& b = boxes[static_cast<std::size_t>(items[i])];
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
    const Vec3 c = 0.5 * (b.lo + b.hi);
    centres.lo = centres.lo.cwiseMin(c);
    centres.hi = centres.hi.cwiseMax(c);
  }
  nodes_[self].box = box;
  if (end - begin == 1) {
    nodes_[self].item = items[begin];
    return;
  }
  Eigen::Index axis = 0;
  (centres.hi - centres.lo).maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + static_cast<long>(begin), items.begin() + static_cast<long>(mid),
                   items.begin() + static_cast<long>(end), [&](std::int32_t x, std::int32_t y) {
                     const Aabb& bx = boxes[static_cast<std::size_t>(x)];
                     const Aabb& by = boxes[static_cast<std::size_t>(y)];
                     const double cx = bx.lo[axis] + bx.hi[axis], cy = by.lo[axis] + by.hi[axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const std::size_t first = nodes_.size();
  nodes_[self].first_child = static_cast<std::int32_t>(first);
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(first, items, begin, mid, boxes);
  build(first + 1, items, mid, end, boxes);
}

}  // namespace sextic
