#include "collision/sphere_kernels.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "sextic/support/overloaded.hpp"
#include "support/vector_versions.hpp"

namespace sextic::sphere_kernels {

ShapeForm shape_form(const Obstacle& obstacle) {
  ShapeForm form;
  auto frame = [&](const Vec3& center, const Mat3& rotation) {
    for (int i = 0; i < 3; ++i) {
      form.center[i] = center[i];
      for (int j = 0; j < 3; ++j) form.to_local[3 * i + j] = rotation(j, i);
    }
  };
  std::visit(Overloaded{
                 [&](const Box& box) {
                   form.kind = ShapeForm::Kind::box;
                   frame(box.center, box.rotation);
                   const Vec3 half = box.half_extents();
                   for (int i = 0; i < 3; ++i) form.size[i] = half[i];
                 },
                 [&](const Sphere& sphere) {
                   form.kind = ShapeForm::Kind::sphere;
                   frame(sphere.center, Mat3::Identity());
                   form.size[0] = sphere.radius;
                 },
                 [&](const Cylinder& c) {
                   form.kind = ShapeForm::Kind::cylinder;
                   frame(c.center, c.rotation);
                   form.size[0] = c.radius;
                   form.size[1] = 0.5 * c.length;
                 },
             },
             obstacle);
  return form;
}

SphereSet::SphereSet(std::span<const LinkCapsule> capsules, std::span<const Obstacle> obstacles) {
  if (obstacles.empty() || obstacles.size() > kMaxObstacles) return;
  for (std::size_t l = 0; l < capsules.size(); ++l)
    if (const LinkCapsule& c = capsules[l]; c.a == c.b) {
      point.push_back(static_cast<std::uint32_t>(c.a));
      radius.push_back(c.radius);
      capsule.push_back(l);
    }
  if (point.size() > kMaxArmPoints) {  // more than a robot has: each capsule on its own
    *this = {};
    return;
  }
  if (!active()) return;
  for (const Obstacle& obstacle : obstacles) forms.push_back(shape_form(obstacle));
  static std::atomic<std::uint64_t> constructions{0};
  serial = ++constructions;
}

namespace {
thread_local std::uint64_t computations = 0;
}  // namespace

std::uint64_t SphereSet::computed_on_this_thread() noexcept { return computations; }

void SphereSet::least(const Centres& c, double* out) const {
  ++computations;
  std::fill_n(out, point.size(), std::numeric_limits<double>::infinity());
  const Kernels& loops = kernels();
  for (const ShapeForm& form : forms)
    loops.lower_distance(c.x.data(), c.y.data(), c.z.data(), radius.data(), point.size(), form, out);
}

bool SphereSet::same_as(const SphereSet& other) const noexcept {
  auto same_bits = [](const auto& u, const auto& v) {
    return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(u[0])) == 0;
  };
  if (!same_bits(point, other.point) || !same_bits(radius, other.radius) || !same_bits(capsule, other.capsule) ||
      forms.size() != other.forms.size())
    return false;
  // Field by field: the padding after `kind` holds no value.
  constexpr std::size_t kNumbers = sizeof(ShapeForm::center) + sizeof(ShapeForm::to_local) + sizeof(ShapeForm::size);
  static_assert(offsetof(ShapeForm, size) + sizeof(ShapeForm::size) - offsetof(ShapeForm, center) == kNumbers,
                "a form's numbers lie side by side");
  for (std::size_t o = 0; o < forms.size(); ++o)
    if (forms[o].kind != other.forms[o].kind || std::memcmp(forms[o].center, other.forms[o].center, kNumbers) != 0)
      return false;
  return true;
}

void SphereSet::least_reusing(const Centres& c, double* out, bool remember) const {
  thread_local struct {
    bool valid = false;
    SphereSet set;            // the spheres and obstacles they are of
    std::uint64_t alias = 0;  // the serial of another set found the same as `set`
    Centres c;
    alignas(64) std::array<double, kMaxArmPoints> least;
  } last;
  auto same_set = [&] {
    // (Serial 0 is a set the constructor did not fill: compared in full.)
    if (serial != 0 && (serial == last.set.serial || serial == last.alias)) return true;
    if (!same_as(last.set)) return false;
    last.alias = serial;
    return true;
  };
  const std::size_t count = point.size();
  const std::size_t bytes = count * sizeof(double);
  if (last.valid && std::memcmp(last.c.x.data(), c.x.data(), bytes) == 0 &&
      std::memcmp(last.c.y.data(), c.y.data(), bytes) == 0 && std::memcmp(last.c.z.data(), c.z.data(), bytes) == 0 &&
      same_set()) {
    std::copy_n(last.least.begin(), count, out);
    return;
  }
  least(c, out);
  if (!remember) return;
  if (!last.valid || !same_set()) {
    last.set = *this;
    last.alias = 0;
  }
  last.valid = true;
  std::copy_n(c.x.begin(), count, last.c.x.begin());
  std::copy_n(c.y.begin(), count, last.c.y.begin());
  std::copy_n(c.z.begin(), count, last.c.z.begin());
  std::copy_n(out, count, last.least.begin());
}

namespace {

// The loops' bodies, compiled once per instruction set below. Flags are 64 bits wide, as the
// coordinates are, so that each loop stays in one vector width; there is no branch per element.
// The distances follow signed_distance() (src/model/obstacle.cpp) operation by operation: Eigen's
// products and norms of 3-vectors sum left to right, ((x0 + x1) + x2) (Eigen 3.4 reduces a 3-vector
// as one 2-wide packet, then the third; a build without Eigen's vectorization would sum otherwise,
// and tests/test_sphere_kernels.cpp, which compares the bits, would say so), and so do these.

using detail::least_of;
using detail::most_of;

[[gnu::always_inline]] inline bool gather_body(const double* __restrict arm, const std::uint32_t* __restrict point,
                                               std::size_t count, double* __restrict x, double* __restrict y,
                                               double* __restrict z) {
  for (std::size_t k = 0; k < count; ++k) {
    const double* c = arm + 3 * std::size_t{point[k]};
    x[k] = c[0];
    y[k] = c[1];
    z[k] = c[2];
  }
  // v - v is 0 for a finite v, NaN otherwise; over the copies, in a vector loop.
  std::int64_t bad = 0;
  for (std::size_t k = 0; k < count; ++k)
    bad |= static_cast<std::int64_t>(!((x[k] - x[k]) == 0.0)) | static_cast<std::int64_t>(!((y[k] - y[k]) == 0.0)) |
           static_cast<std::int64_t>(!((z[k] - z[k]) == 0.0));
  return bad == 0;
}

[[gnu::always_inline]] inline bool in_box_body(const double* x, const double* y, const double* z, std::size_t count,
                                               const Aabb& box, std::int64_t* near) {
  const double lx = box.lo.x(), ly = box.lo.y(), lz = box.lo.z();
  const double hx = box.hi.x(), hy = box.hi.y(), hz = box.hi.z();
  std::int64_t any = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::int64_t in = static_cast<std::int64_t>(x[k] >= lx) & static_cast<std::int64_t>(x[k] <= hx) &
                            static_cast<std::int64_t>(y[k] >= ly) & static_cast<std::int64_t>(y[k] <= hy) &
                            static_cast<std::int64_t>(z[k] >= lz) & static_cast<std::int64_t>(z[k] <= hz);
    near[k] = in;
    any |= in;
  }
  return any != 0;
}

[[gnu::always_inline]] inline void box_distance_body(const double* x, const double* y, const double* z,
                                                     const double* radius, std::size_t count, const ShapeForm& s,
                                                     double* least) {
  const double cx = s.center[0], cy = s.center[1], cz = s.center[2];
  const double t0 = s.to_local[0], t1 = s.to_local[1], t2 = s.to_local[2], t3 = s.to_local[3],
               t4 = s.to_local[4], t5 = s.to_local[5], t6 = s.to_local[6], t7 = s.to_local[7], t8 = s.to_local[8];
  const double s0 = s.size[0], s1 = s.size[1], s2 = s.size[2];
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = x[k] - cx, dy = y[k] - cy, dz = z[k] - cz;
    const double q0 = std::abs((t0 * dx + t1 * dy) + t2 * dz) - s0;
    const double q1 = std::abs((t3 * dx + t4 * dy) + t5 * dz) - s1;
    const double q2 = std::abs((t6 * dx + t7 * dy) + t8 * dz) - s2;
    const double m0 = most_of(q0, 0.0), m1 = most_of(q1, 0.0), m2 = most_of(q2, 0.0);
    const double d =
        (std::sqrt((m0 * m0 + m1 * m1) + m2 * m2) + least_of(most_of(most_of(q0, q1), q2), 0.0)) - radius[k];
    least[k] = least_of(least[k], d);
  }
}

[[gnu::always_inline]] inline void sphere_distance_body(const double* x, const double* y, const double* z,
                                                        const double* radius, std::size_t count, const ShapeForm& s,
                                                        double* least) {
  const double cx = s.center[0], cy = s.center[1], cz = s.center[2], s0 = s.size[0];
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = x[k] - cx, dy = y[k] - cy, dz = z[k] - cz;
    const double d = (std::sqrt((dx * dx + dy * dy) + dz * dz) - s0) - radius[k];
    least[k] = least_of(least[k], d);
  }
}

[[gnu::always_inline]] inline void cylinder_distance_body(const double* x, const double* y, const double* z,
                                                          const double* radius, std::size_t count,
                                                          const ShapeForm& s, double* least) {
  const double cx = s.center[0], cy = s.center[1], cz = s.center[2];
  const double t0 = s.to_local[0], t1 = s.to_local[1], t2 = s.to_local[2], t3 = s.to_local[3],
               t4 = s.to_local[4], t5 = s.to_local[5], t6 = s.to_local[6], t7 = s.to_local[7], t8 = s.to_local[8];
  const double s0 = s.size[0], s1 = s.size[1];
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = x[k] - cx, dy = y[k] - cy, dz = z[k] - cz;
    const double lx = (t0 * dx + t1 * dy) + t2 * dz;
    const double ly = (t3 * dx + t4 * dy) + t5 * dz;
    const double lz = (t6 * dx + t7 * dy) + t8 * dz;
    const double radial = std::sqrt(lx * lx + ly * ly) - s0;
    const double axial = std::abs(lz) - s1;
    const double mr = most_of(radial, 0.0), ma = most_of(axial, 0.0);
    const double d = (std::sqrt(mr * mr + ma * ma) + least_of(most_of(radial, axial), 0.0)) - radius[k];
    least[k] = least_of(least[k], d);
  }
}

[[gnu::always_inline]] inline void lower_distance_body(const double* x, const double* y, const double* z,
                                                       const double* radius, std::size_t count, const ShapeForm& s,
                                                       double* least) {
  switch (s.kind) {
    case ShapeForm::Kind::box: box_distance_body(x, y, z, radius, count, s, least); break;
    case ShapeForm::Kind::sphere: sphere_distance_body(x, y, z, radius, count, s, least); break;
    case ShapeForm::Kind::cylinder: cylinder_distance_body(x, y, z, radius, count, s, least); break;
  }
}

[[gnu::always_inline]] inline bool row_within_body(const double* c, const double* __restrict x,
                                                   const double* __restrict y, const double* __restrict z,
                                                   const double* __restrict reach, std::size_t count,
                                                   std::int64_t* __restrict near) {
  const double cx = c[0], cy = c[1], cz = c[2];
  std::int64_t any = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = cx - x[k], dy = cy - y[k], dz = cz - z[k];
    const double limit = reach[k] + 1e-6;
    // Written as "not farther", so that a NaN keeps the pair (the exact test then decides).
    const std::int64_t in = static_cast<std::int64_t>(!(dx * dx + dy * dy + dz * dz > limit * limit * (1.0 + 1e-9)));
    near[k] = in;
    any |= in;
  }
  return any != 0;
}

[[gnu::always_inline]] inline void row_gaps_body(const double* c, const double* __restrict x,
                                                 const double* __restrict y, const double* __restrict z,
                                                 const double* __restrict r, std::size_t count,
                                                 double* __restrict gap) {
  const double cx = c[0], cy = c[1], cz = c[2], cr = c[3];
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = cx - x[k], dy = cy - y[k], dz = cz - z[k];
    gap[k] = (std::sqrt((dx * dx + dy * dy) + dz * dz) - cr) - r[k];
  }
}

#define SEXTIC_SPHERE_KERNELS(suffix, attributes)                                                                    \
  attributes bool gather_##suffix(const double* arm, const std::uint32_t* point, std::size_t count, double* x,     \
                                  double* y, double* z) {                                                          \
    return gather_body(arm, point, count, x, y, z);                                                                \
  }                                                                                                                \
  attributes bool in_box_##suffix(const double* x, const double* y, const double* z, std::size_t count,            \
                                  const Aabb& box, std::int64_t* near) {                                           \
    return in_box_body(x, y, z, count, box, near);                                                                 \
  }                                                                                                                \
  attributes void lower_distance_##suffix(const double* x, const double* y, const double* z, const double* radius, \
                                          std::size_t count, const ShapeForm& shape, double* least) {              \
    lower_distance_body(x, y, z, radius, count, shape, least);                                                     \
  }                                                                                                                \
  attributes bool row_within_##suffix(const double* c, const double* x, const double* y, const double* z,          \
                                      const double* reach, std::size_t count, std::int64_t* near) {                \
    return row_within_body(c, x, y, z, reach, count, near);                                                        \
  }                                                                                                                \
  attributes void row_gaps_##suffix(const double* c, const double* x, const double* y, const double* z,            \
                                    const double* r, std::size_t count, double* gap) {                             \
    row_gaps_body(c, x, y, z, r, count, gap);                                                                      \
  }                                                                                                                \
  const Kernels kernels_##suffix{gather_##suffix, in_box_##suffix, lower_distance_##suffix, row_within_##suffix,   \
                                 row_gaps_##suffix};

SEXTIC_SPHERE_KERNELS(baseline, )
#if SEXTIC_VECTOR_VERSIONS
SEXTIC_SPHERE_KERNELS(avx2, __attribute__((target("arch=x86-64-v3"))))
SEXTIC_SPHERE_KERNELS(avx512, __attribute__((target("arch=x86-64-v4"))))
#endif
#undef SEXTIC_SPHERE_KERNELS

}  // namespace

const Kernels& kernels(InstructionSet set) { return SEXTIC_VERSION_FOR(set, kernels); }

const Kernels& kernels() {
  static const Kernels& picked = kernels(instruction_set());
  return picked;
}

}  // namespace sextic::sphere_kernels
