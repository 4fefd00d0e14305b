#pragma once
// The bulk certification's loops across a block's samples and over its links and pairs
// (src/problem/certification.cpp), as vector loops for each instruction set: every value is the
// scalar loop's expression in its order (the same selections as std::min and std::max, no FMA), so
// the same bits whatever the set (tests/test_certify_kernels.cpp).

#include <cstddef>
#include <cstdint>
#include <span>

#include "sextic/model/aabb.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/support/instruction_set.hpp"

namespace sextic::certify_kernels {

// A segment's two ends over the lanes of a block: a[0..2][k] and b[0..2][k] are the x, y, z of
// its ends at lane k (one point twice for a sphere).
struct Ends {
  const double* a[3];
  const double* b[3];
};

struct Kernels {
  // gap2[k] = min(gap2[k], the squared gap between segment k's box and `box`), k < count.
  void (*box_gaps)(const Ends& link, std::size_t count, const Aabb& box, double* gap2);
  // least[k] = std::min(least[k], values[k]) (the same selection, in that operand order), k < count.
  void (*lower)(const double* values, std::size_t count, double* least);
  // Two links' midpoint bound: half[k] = (|(u0 + u1) - (v0 + v1)| - |u1 - u0| - |v1 - v0|) / 2 (for
  // two spheres |2 u - 2 v| / 2), and least[k] = min(least[k], half[k] - radii), k < count.
  void (*pair_gaps)(const Ends& u, const Ends& v, bool spheres, double radii, std::size_t count, double* half,
                    double* least);
  // out[e] = ((0.0 + rate[0] rows[e]) + rate[1] rows[entries + e]) + ..., joint by joint, e < entries;
  // the largest of them (0 if none is larger; a NaN is passed over, as std::max(largest, out[e])
  // passes it over).
  double (*speeds)(const double* rate, std::size_t joints, const double* rows, std::size_t entries, double* out);
  // tight[e] = 1 where !((before[e] + after[e]) - margin > speed[e] h), else 0, e < count; whether
  // any is.
  bool (*tight)(const double* before, const double* after, const double* speed, double h, double margin,
                std::size_t count, std::int64_t* tight);
};

// The loops for the instruction set instruction_set() picks, or for `set` (the caller checks that
// the CPU runs it).
const Kernels& kernels();
const Kernels& kernels(InstructionSet set);

// kernels.box_gaps(link, count, box, gap2) for every box of `boxes`.
inline void every_box_gaps(const Kernels& kernels, std::span<const Aabb> boxes, const Ends& link, std::size_t count,
                           double* gap2) {
  for (const Aabb& box : boxes) kernels.box_gaps(link, count, box, gap2);
}

// every_box_gaps(), with `tree` (over `boxes`, active) passing over the boxes that cannot lower any
// lane's least: the same bits, fewer boxes when they are many and far.
void tree_box_gaps(const Kernels& kernels, const ObstacleTree& tree, std::span<const Aabb> boxes, const Ends& link,
                   std::size_t count, double* gap2);

// The same bits by the tree when it is active, else over every box (inline: certification calls it
// for every link of every block, and most scenes have too few boxes for a tree).
inline void least_box_gaps(const Kernels& kernels, const ObstacleTree& tree, std::span<const Aabb> boxes,
                           const Ends& link, std::size_t count, double* gap2) {
  if (tree.active())
    tree_box_gaps(kernels, tree, boxes, link, count, gap2);
  else
    every_box_gaps(kernels, boxes, link, count, gap2);
}

}  // namespace sextic::certify_kernels
