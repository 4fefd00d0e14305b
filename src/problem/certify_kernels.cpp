#include "problem/certify_kernels.hpp"

#include <algorithm>
#include <cmath>

#include "support/vector_versions.hpp"

namespace sextic::certify_kernels {

namespace {

using detail::least_of;
using detail::most_of;

[[gnu::always_inline]] inline void box_gaps_body(const Ends& link, std::size_t count, const Aabb& box,
                                                 double* __restrict gap2) {
  const double *__restrict ax = link.a[0], *__restrict ay = link.a[1], *__restrict az = link.a[2];
  const double *__restrict bx = link.b[0], *__restrict by = link.b[1], *__restrict bz = link.b[2];
  const double lx = box.lo.x(), ly = box.lo.y(), lz = box.lo.z();
  const double hx = box.hi.x(), hy = box.hi.y(), hz = box.hi.z();
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = most_of(0.0, most_of(lx - most_of(ax[k], bx[k]), least_of(ax[k], bx[k]) - hx));
    const double dy = most_of(0.0, most_of(ly - most_of(ay[k], by[k]), least_of(ay[k], by[k]) - hy));
    const double dz = most_of(0.0, most_of(lz - most_of(az[k], bz[k]), least_of(az[k], bz[k]) - hz));
    gap2[k] = least_of(gap2[k], dx * dx + dy * dy + dz * dz);
  }
}

[[gnu::always_inline]] inline void lower_body(const double* __restrict values, std::size_t count,
                                              double* __restrict least) {
  for (std::size_t k = 0; k < count; ++k) least[k] = least_of(least[k], values[k]);
}

[[gnu::always_inline]] inline void pair_gaps_body(const Ends& u, const Ends& v, bool spheres, double radii,
                                                  std::size_t count, double* __restrict half,
                                                  double* __restrict least) {
  const double *__restrict ux0 = u.a[0], *__restrict uy0 = u.a[1], *__restrict uz0 = u.a[2];
  const double *__restrict vx0 = v.a[0], *__restrict vy0 = v.a[1], *__restrict vz0 = v.a[2];
  if (spheres) {
    // Both lengths are 0: the same expression without them (x + x, sqrt(0) and the subtractions
    // of 0 are exact), at a third of the square roots.
    for (std::size_t k = 0; k < count; ++k) {
      const double dx = (ux0[k] + ux0[k]) - (vx0[k] + vx0[k]), dy = (uy0[k] + uy0[k]) - (vy0[k] + vy0[k]),
                   dz = (uz0[k] + uz0[k]) - (vz0[k] + vz0[k]);
      half[k] = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
      least[k] = least_of(least[k], half[k] - radii);
    }
    return;
  }
  const double *__restrict ux1 = u.b[0], *__restrict uy1 = u.b[1], *__restrict uz1 = u.b[2];
  const double *__restrict vx1 = v.b[0], *__restrict vy1 = v.b[1], *__restrict vz1 = v.b[2];
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = (ux0[k] + ux1[k]) - (vx0[k] + vx1[k]), dy = (uy0[k] + uy1[k]) - (vy0[k] + vy1[k]),
                 dz = (uz0[k] + uz1[k]) - (vz0[k] + vz1[k]);
    const double ex = ux1[k] - ux0[k], ey = uy1[k] - uy0[k], ez = uz1[k] - uz0[k];
    const double fx = vx1[k] - vx0[k], fy = vy1[k] - vy0[k], fz = vz1[k] - vz0[k];
    const double apart = std::sqrt(dx * dx + dy * dy + dz * dz) - std::sqrt(ex * ex + ey * ey + ez * ez) -
                         std::sqrt(fx * fx + fy * fy + fz * fz);
    half[k] = 0.5 * apart;
    least[k] = least_of(least[k], half[k] - radii);
  }
}

[[gnu::always_inline]] inline double speeds_body(const double* __restrict rate, std::size_t joints,
                                                 const double* __restrict rows, std::size_t entries,
                                                 double* __restrict out) {
  // Each sum from 0.0, as a loop over the joints would start it (0.0 + x is x but for -0.0).
  for (std::size_t e = 0; e < entries; ++e) out[e] = 0.0 + rate[0] * rows[e];
  for (std::size_t j = 1; j < joints; ++j) {
    const double r = rate[j];
    const double* __restrict row = rows + j * entries;
    for (std::size_t e = 0; e < entries; ++e) out[e] += r * row[e];
  }
  // The largest, lane by lane (selections, so a vector loop) and then over the lanes: the maximum
  // of the numbers does not depend on the order, and a NaN never replaces a value.
  constexpr std::size_t kLanes = 8;
  double lane[kLanes] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t e = 0;
  for (; e + kLanes <= entries; e += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) lane[l] = most_of(lane[l], out[e + l]);
  double largest = 0.0;
  for (; e < entries; ++e) largest = most_of(largest, out[e]);
  for (std::size_t l = 0; l < kLanes; ++l) largest = most_of(largest, lane[l]);
  return largest;
}

[[gnu::always_inline]] inline bool tight_body(const double* __restrict before, const double* __restrict after,
                                              const double* __restrict speed, double h, double margin,
                                              std::size_t count, std::int64_t* __restrict tight) {
  std::int64_t any = 0;
  for (std::size_t e = 0; e < count; ++e) {
    const std::int64_t t = static_cast<std::int64_t>(!(before[e] + after[e] - margin > speed[e] * h));
    tight[e] = t;
    any |= t;
  }
  return any != 0;
}

#define SEXTIC_CERTIFY_KERNELS(suffix, attributes)                                                              \
  attributes void box_gaps_##suffix(const Ends& link, std::size_t count, const Aabb& box, double* gap2) {       \
    box_gaps_body(link, count, box, gap2);                                                                      \
  }                                                                                                             \
  attributes void lower_##suffix(const double* values, std::size_t count, double* least) {                      \
    lower_body(values, count, least);                                                                           \
  }                                                                                                             \
  attributes void pair_gaps_##suffix(const Ends& u, const Ends& v, bool spheres, double radii, std::size_t count, \
                                     double* half, double* least) {                                             \
    pair_gaps_body(u, v, spheres, radii, count, half, least);                                                   \
  }                                                                                                             \
  attributes double speeds_##suffix(const double* rate, std::size_t joints, const double* rows,                 \
                                    std::size_t entries, double* out) {                                         \
    return speeds_body(rate, joints, rows, entries, out);                                                       \
  }                                                                                                             \
  attributes bool tight_##suffix(const double* before, const double* after, const double* speed, double h,      \
                                 double margin, std::size_t count, std::int64_t* tight) {                       \
    return tight_body(before, after, speed, h, margin, count, tight);                                           \
  }                                                                                                             \
  const Kernels kernels_##suffix{box_gaps_##suffix, lower_##suffix, pair_gaps_##suffix, speeds_##suffix,        \
                                  tight_##suffix};

SEXTIC_CERTIFY_KERNELS(baseline, )
#if SEXTIC_VECTOR_VERSIONS
SEXTIC_CERTIFY_KERNELS(avx2, __attribute__((target("arch=x86-64-v3"))))
SEXTIC_CERTIFY_KERNELS(avx512, __attribute__((target("arch=x86-64-v4"))))
#endif
#undef SEXTIC_CERTIFY_KERNELS

}  // namespace

const Kernels& kernels(InstructionSet set) { return SEXTIC_VERSION_FOR(set, kernels); }

const Kernels& kernels() {
  static const Kernels& picked = kernels(instruction_set());
  return picked;
}

// The least is exact and the same whatever the order the boxes come in (each squared gap is a
// number >= +0: the selections against 0 drop a NaN). A lane with a coordinate that is not finite,
// which the box around the lanes need not hold, makes the whole call the plain loop.
void tree_box_gaps(const Kernels& kernels, const ObstacleTree& tree, std::span<const Aabb> boxes, const Ends& link,
                   std::size_t count, double* gap2) {
  Aabb around;
  bool finite = true;
  for (int axis = 0; axis < 3; ++axis)
    for (std::size_t k = 0; k < count; ++k)
      for (const double v : {link.a[axis][k], link.b[axis][k]}) {
        finite = finite && std::isfinite(v);
        around.lo[axis] = std::min(around.lo[axis], v);
        around.hi[axis] = std::max(around.hi[axis], v);
      }
  if (!finite) {
    every_box_gaps(kernels, boxes, link, count, gap2);
    return;
  }
  // Every lane's segment lies in `around`, and a box's squared gap to a lane is at least its gap to
  // `around` squared: a box farther from `around` than the square root of the largest least so far
  // lowers no lane's least (the tree skips with a margin for the rounding of either gap).
  auto widest = [&] {
    double w = 0.0;
    for (std::size_t k = 0; k < count; ++k) w = std::max(w, gap2[k]);
    return std::sqrt(w);
  };
  double cutoff = widest();
  tree.near(around, 0.0, cutoff, [&](std::size_t i) {
    kernels.box_gaps(link, count, boxes[i], gap2);
    cutoff = widest();
  });
}

}  // namespace sextic::certify_kernels
