#include "sextic/collision/superquadric.hpp"
#include "support/vector_versions.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/support/overloaded.hpp"
#include "support/safeguarded_newton.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sextic {
namespace {

inline double ipow(double x, int e) {
  double r = 1.0;
  for (int i = 0; i < e; ++i) r *= x;
  return r;
}

// phi(s) = sum_k (alpha_k + s beta_k)^(e_k) and its first two derivatives.
struct Phi {
  Vec3 alpha;
  Vec3 beta;
  std::array<int, 3> e;
  double value(double s) const {
    double v = 0.0;
    for (int k = 0; k < 3; ++k) v += ipow(alpha[k] + s * beta[k], e[static_cast<std::size_t>(k)]);
    return v;
  }
  void derivatives(double s, double& d1, double& d2) const {
    d1 = 0.0;
    d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int n = e[static_cast<std::size_t>(k)];
      const double u = alpha[k] + s * beta[k];
      const double u_n2 = ipow(u, n - 2);
      d1 += n * beta[k] * u_n2 * u;
      d2 += n * (n - 1) * beta[k] * beta[k] * u_n2;
    }
  }
};

// The same with the exponents known at compile time (those of boxes, spheres and cylinders): the
// same operations in the same order, unrolled, so the same bits.
template <int E0, int E1, int E2>
struct FixedPhi {
  Vec3 alpha;
  Vec3 beta;
  template <int N>
  static double power(double x) {
    double r = 1.0;
    for (int i = 0; i < N; ++i) r *= x;
    return r;
  }
  template <int N>
  static void add_derivatives(double u, double b, double& d1, double& d2) {
    const double u_n2 = power<N - 2>(u);
    d1 += N * b * u_n2 * u;
    d2 += N * (N - 1) * b * b * u_n2;
  }
  double value(double s) const {
    double v = 0.0;
    v += power<E0>(alpha[0] + s * beta[0]);
    v += power<E1>(alpha[1] + s * beta[1]);
    v += power<E2>(alpha[2] + s * beta[2]);
    return v;
  }
  void derivatives(double s, double& d1, double& d2) const {
    d1 = 0.0;
    d2 = 0.0;
    add_derivatives<E0>(alpha[0] + s * beta[0], beta[0], d1, d2);
    add_derivatives<E1>(alpha[1] + s * beta[1], beta[1], d1, d2);
    add_derivatives<E2>(alpha[2] + s * beta[2], beta[2], d1, d2);
  }
};

// Minimum of the convex phi on [0, 1]. It returns as soon as a value at or below `stop_below` is
// seen, or the minimum is known to stay above it (the hit test needs no more; pass a negative value
// for the true minimum).
template <class PhiT>
SuperquadricChecker::SegmentMinimum minimize(const PhiT& phi, double stop_below) {
  const double f0 = phi.value(0.0);
  if (f0 <= stop_below) return {f0, 0.0};
  const double f1 = phi.value(1.0);
  if (f1 <= stop_below) return {f1, 1.0};
  double g0 = 0.0, h0 = 0.0, g1 = 0.0, h1 = 0.0;
  phi.derivatives(0.0, g0, h0);
  if (g0 >= 0.0) return {f0, 0.0};
  phi.derivatives(1.0, g1, h1);
  if (g1 <= 0.0) return {f1, 1.0};
  // phi' is increasing with phi'(0) < 0 < phi'(1): Newton on phi' (phi'' >= 0 by convexity), kept
  // inside the bracket, from the secant's root. The smallest phi seen is the minimum; a value at or
  // below stop_below ends the search.
  double best = std::min(f0, f1), best_s = f0 <= f1 ? 0.0 : 1.0;
  double curvature = 0.0;
  // The hit test (stop_below >= 0) needs only whether the minimum reaches stop_below. phi is convex,
  // so over the bracket [ta, tb] around its minimum it lies above both end tangents, and where they
  // cross is a lower bound on the minimum: once that clears stop_below (by a margin far above the
  // rounding of these few operations) it is a miss, decided without converging.
  const bool decide = stop_below >= 0.0;
  double ta = 0.0, fa = f0, ga = g0, tb = 1.0, fb = f1, gb = g1;
  auto clears = [&] {
    const double s = (fb - fa + ga * ta - gb * tb) / (ga - gb);
    return fa + ga * (s - ta) > stop_below + 1e-9 * (1.0 + std::abs(fa) + std::abs(fb));
  };
  if (decide && clears()) return {best, best_s};
  auto slope_of_phi = [&](double s) -> std::optional<double> {
    const double f = phi.value(s);
    if (f < best) {
      best = f;
      best_s = s;
    }
    if (f <= stop_below) return std::nullopt;
    double g = 0.0;
    phi.derivatives(s, g, curvature);
    if (decide) {
      (g < 0.0 ? ta : tb) = s;
      (g < 0.0 ? fa : fb) = f;
      (g < 0.0 ? ga : gb) = g;
      if (clears()) return std::nullopt;
    }
    return g;
  };
  detail::safeguarded_newton(
      slope_of_phi, [&](double) { return curvature; }, 0.0, 1.0, g0, -g0 / (g1 - g0),
      detail::NewtonSettings{1e-13, 1e-14, 100});
  return {best, best_s};
}

// minimize() over phi with its exponents fixed at compile time where they are a shape's.
SuperquadricChecker::SegmentMinimum minimize(const Vec3& alpha, const Vec3& beta, const std::array<int, 3>& e,
                                             double stop_below) {
  auto is = [&](int e0, int e1, int e2) { return e[0] == e0 && e[1] == e1 && e[2] == e2; };
  if (is(8, 8, 8)) return minimize(FixedPhi<8, 8, 8>{alpha, beta}, stop_below);
  if (is(2, 2, 2)) return minimize(FixedPhi<2, 2, 2>{alpha, beta}, stop_below);
  if (is(2, 2, 8)) return minimize(FixedPhi<2, 2, 8>{alpha, beta}, stop_below);
  return minimize(Phi{alpha, beta, e}, stop_below);
}

}  // namespace

double SuperquadricChecker::conservative_scale(const Obstacle& obstacle) {
  return std::visit(Overloaded{
                        [](const Sphere&) { return 1.0; },  // exponent 2: the surface is the sphere
                        [](const Box&) { return std::pow(3.0, 1.0 / 8.0); },
                        [](const Cylinder&) {
                          // (2, 2, 8): the rim (radial 1, axial 1) is the farthest point; solve s^-2 + s^-8 = 1.
                          double lo = 1.0, hi = 2.0;
                          for (int i = 0; i < 200; ++i) {
                            const double s = 0.5 * (lo + hi);
                            (std::pow(s, -2.0) + std::pow(s, -8.0) > 1.0 ? lo : hi) = s;
                          }
                          return hi;
                        },
                    },
                    obstacle);
}

SuperquadricChecker::Surface SuperquadricChecker::surface(const Obstacle& obstacle, double radius, bool conservative) {
  Surface out;
  std::visit(Overloaded{
                 [&](const Box& box) {
                   out.half = box.half_extents();
                   out.exponent = {8, 8, 8};
                 },
                 [&](const Sphere& sphere) {
                   out.half = Vec3::Constant(sphere.radius);
                   out.exponent = {2, 2, 2};
                 },
                 [&](const Cylinder& c) {
                   out.half = Vec3(c.radius, c.radius, 0.5 * c.length);
                   out.exponent = {2, 2, 8};
                 },
             },
             obstacle);
  const double scale = conservative ? conservative_scale(obstacle) : 1.0;
  out.half = (out.half.array() + radius).matrix() * scale;
  return out;
}

SuperquadricChecker::SuperquadricChecker(const World& world, bool conservative)
    : name_(conservative ? "superquadric_conservative" : "superquadric"), conservative_(conservative), links_(world) {
  for (const double r : links_.radii()) {
    ShapeSet set;
    for (const Obstacle& obstacle : world.obstacles) {
      Shape shape;
      const Surface surface_shape = surface(obstacle, r, conservative);
      shape.half = surface_shape.half;
      shape.exponent = surface_shape.exponent;
      shape.center = obstacle_center(obstacle);
      Mat3 rotation = Mat3::Identity();
      bool round = false;  // a sphere: its own bound is tighter than a box
      std::visit(Overloaded{
                     [&](const Box& box) { rotation = box.rotation; },
                     [&](const Sphere&) { round = true; },
                     [&](const Cylinder& c) { rotation = c.rotation; },
                 },
                 obstacle);
      shape.inv_half = shape.half.cwiseInverse();
      shape.to_local = rotation.transpose();
      // Every point with sum |u_k|^e_k <= 1 has |u_k| <= 1: the box of half-extents h contains the
      // superquadric (for a sphere, the sphere itself is tighter).
      if (round)
        shape.bound = Sphere{shape.center, shape.half.x()};
      else
        shape.bound = Box{shape.center, 2.0 * shape.half, rotation};
      // The local box [-h, h] rotated into the base frame: its extent on axis i is sum_j |R_ij| h_j.
      const Vec3 extent = rotation.cwiseAbs() * shape.half;
      shape.world_bounds = Aabb{shape.center - extent, shape.center + extent};
      set.shapes.push_back(shape);
    }
    std::vector<Aabb> cubes;
    for (const Shape& shape : set.shapes) {
      const double reach = 2.0 * shape.half.norm();
      cubes.push_back(Aabb{shape.center.array() - reach, shape.center.array() + reach});
    }
    set.tree = ObstacleTree(std::move(cubes));
    std::vector<Aabb> gauge_cubes;
    for (std::size_t k = 0; k < set.shapes.size(); ++k) {
      const Shape& shape = set.shapes[k];
      if (shape.exponent[0] != shape.exponent[1] || shape.exponent[1] != shape.exponent[2]) {
        set.other_shapes.push_back(k);
        continue;
      }
      const double reach = shape.half.norm();
      set.gauge_shapes.push_back(k);
      gauge_cubes.push_back(Aabb{shape.center.array() - reach, shape.center.array() + reach});
      // 1 % over the exact ratio: rounding in the clearance may not turn a skip into a wrong one.
      set.slope = std::max(set.slope, 1.01 * reach / shape.half.minCoeff());
    }
    set.gauge_tree = ObstacleTree(std::move(gauge_cubes));
    sets_.push_back(std::move(set));
  }
  // The bounds at the largest radius hold those at every other.
  const std::size_t widest =
      static_cast<std::size_t>(std::max_element(links_.radii().begin(), links_.radii().end()) - links_.radii().begin());
  for (const Shape& shape : sets_[widest].shapes) contact_bounds_.push_back(shape.world_bounds);
}

SuperquadricChecker::SegmentMinimum SuperquadricChecker::segment_minimum(const Vec3& a, const Vec3& b,
                                                                         std::size_t obstacle,
                                                                         std::size_t group) const {
  ++obstacle_tests();
  const Shape& shape = sets_.at(group).shapes.at(obstacle);
  const Vec3 la = shape.to_local * (a - shape.center);
  const Vec3 lb = shape.to_local * (b - shape.center);
  return minimize(la.cwiseProduct(shape.inv_half), (lb - la).cwiseProduct(shape.inv_half), shape.exponent, -1.0);
}

bool SuperquadricChecker::segment_hits(const Vec3& a, const Vec3& b, const Shape& shape) const {
  // The same arithmetic, in the same order, as first_collision()'s vector loops, so both agree.
  const Mat3& m = shape.to_local;
  auto local = [&](const Vec3& p) {
    const double dx = p.x() - shape.center.x(), dy = p.y() - shape.center.y(), dz = p.z() - shape.center.z();
    return Vec3(m(0, 0) * dx + m(0, 1) * dy + m(0, 2) * dz, m(1, 0) * dx + m(1, 1) * dy + m(1, 2) * dz,
                m(2, 0) * dx + m(2, 1) * dy + m(2, 2) * dz);
  };
  const Vec3 la = local(a);
  const Vec3 lb = local(b);
  // The surface lies inside the box of half-extents h, so a segment whose bounding box misses
  // that box misses the surface.
  for (int axis = 0; axis < 3; ++axis)
    if (std::min(la[axis], lb[axis]) > shape.half[axis] || std::max(la[axis], lb[axis]) < -shape.half[axis])
      return false;
  return segment_meets_surface(la, lb, shape);
}

bool SuperquadricChecker::segment_meets_surface(const Vec3& la, const Vec3& lb, const Shape& shape) {
  ++obstacle_tests();
  return minimize(la.cwiseProduct(shape.inv_half), (lb - la).cwiseProduct(shape.inv_half), shape.exponent, 1.0).value <=
         1.0;
}

namespace {

// A shape's frame for the candidate test: base -> local rotation (row-major), centre, and the
// half-extents of the box that holds its surface.
struct LocalFrame {
  double m[9];
  double c[3];
  double h[3];
};

// Per lane k < lanes, in vector loops: both ends of the link in the shape's frame, and whether the
// segment's bounding box meets the box that holds the surface (segment_hits' first step).
[[gnu::always_inline]] inline void local_candidates_body(const ArmBatch& batch, std::size_t a, std::size_t b,
                                                         const LocalFrame& f, std::size_t lanes,
                                                         double (&lx)[2][kBatchSamples], double (&ly)[2][kBatchSamples],
                                                         double (&lz)[2][kBatchSamples], int* candidate) {
  const double m00 = f.m[0], m01 = f.m[1], m02 = f.m[2], m10 = f.m[3], m11 = f.m[4], m12 = f.m[5], m20 = f.m[6],
               m21 = f.m[7], m22 = f.m[8];
  const double cx = f.c[0], cy = f.c[1], cz = f.c[2], hx = f.h[0], hy = f.h[1], hz = f.h[2];
  for (std::size_t end = 0; end < 2; ++end) {
    const std::size_t point = end == 0 ? a : b;
    const double* px = batch.x[point];
    const double* py = batch.y[point];
    const double* pz = batch.z[point];
    for (std::size_t k = 0; k < lanes; ++k) {
      const double dx = px[k] - cx, dy = py[k] - cy, dz = pz[k] - cz;
      lx[end][k] = m00 * dx + m01 * dy + m02 * dz;
      ly[end][k] = m10 * dx + m11 * dy + m12 * dz;
      lz[end][k] = m20 * dx + m21 * dy + m22 * dz;
    }
  }
  for (std::size_t k = 0; k < lanes; ++k) {
    const bool clear_x = std::min(lx[0][k], lx[1][k]) > hx || std::max(lx[0][k], lx[1][k]) < -hx;
    const bool clear_y = std::min(ly[0][k], ly[1][k]) > hy || std::max(ly[0][k], ly[1][k]) < -hy;
    const bool clear_z = std::min(lz[0][k], lz[1][k]) > hz || std::max(lz[0][k], lz[1][k]) < -hz;
    candidate[k] = !(clear_x || clear_y || clear_z);
  }
}

using LocalCandidates = void (*)(const ArmBatch&, std::size_t, std::size_t, const LocalFrame&, std::size_t,
                                 double (&)[2][kBatchSamples], double (&)[2][kBatchSamples],
                                 double (&)[2][kBatchSamples], int*);

void local_candidates_baseline(const ArmBatch& batch, std::size_t a, std::size_t b, const LocalFrame& f,
                               std::size_t lanes, double (&lx)[2][kBatchSamples], double (&ly)[2][kBatchSamples],
                               double (&lz)[2][kBatchSamples], int* candidate) {
  local_candidates_body(batch, a, b, f, lanes, lx, ly, lz, candidate);
}
#if SEXTIC_VECTOR_VERSIONS
__attribute__((target("arch=x86-64-v3"))) void local_candidates_avx2(const ArmBatch& batch, std::size_t a,
                                                                     std::size_t b, const LocalFrame& f,
                                                                     std::size_t lanes, double (&lx)[2][kBatchSamples],
                                                                     double (&ly)[2][kBatchSamples],
                                                                     double (&lz)[2][kBatchSamples], int* candidate) {
  local_candidates_body(batch, a, b, f, lanes, lx, ly, lz, candidate);
}
__attribute__((target("arch=x86-64-v4"))) void local_candidates_avx512(
    const ArmBatch& batch, std::size_t a, std::size_t b, const LocalFrame& f, std::size_t lanes,
    double (&lx)[2][kBatchSamples], double (&ly)[2][kBatchSamples], double (&lz)[2][kBatchSamples], int* candidate) {
  local_candidates_body(batch, a, b, f, lanes, lx, ly, lz, candidate);
}
#endif

LocalCandidates local_candidates_version() { return SEXTIC_PICK_VERSION(local_candidates); }

}  // namespace

void SuperquadricChecker::first_collision_with(const ArmBatch& batch, std::size_t a, std::size_t b, const Shape& shape,
                                               std::size_t& first) const {
  static const LocalCandidates local_candidates = local_candidates_version();
  alignas(64) double lx[2][kBatchSamples], ly[2][kBatchSamples], lz[2][kBatchSamples];
  alignas(64) int candidate[kBatchSamples];
  LocalFrame frame;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) frame.m[3 * r + c] = shape.to_local(r, c);
    frame.c[r] = shape.center[r];
    frame.h[r] = shape.half[r];
  }
  local_candidates(batch, a, b, frame, vector_lanes(first), lx, ly, lz, candidate);
  // Only samples before the earliest hit found so far can change the answer.
  for (std::size_t k = 0; k < first; ++k)
    if (candidate[k] &&
        segment_meets_surface(Vec3(lx[0][k], ly[0][k], lz[0][k]), Vec3(lx[1][k], ly[1][k], lz[1][k]), shape)) {
      first = k;
      break;
    }
}

std::size_t SuperquadricChecker::first_collision(const ArmBatch& batch) const {
  std::size_t first = batch.samples;
  links_.each(batch.points, [&](std::size_t, std::size_t a, std::size_t b, std::size_t group) {
    const ShapeSet& set = sets_[group];
    const Aabb swept = link_bounds(batch, a, b, 0.0);
    // The earliest hit is a minimum over shapes: the order they are visited in does not matter.
    if (set.tree.active()) {
      set.tree.overlapping(swept, [&](std::size_t k) {
        if (swept.overlaps(set.shapes[k].world_bounds)) first_collision_with(batch, a, b, set.shapes[k], first);
      });
      return;
    }
    for (const Shape& shape : set.shapes) {
      if (!swept.overlaps(shape.world_bounds)) continue;  // the link stays clear over the whole block
      first_collision_with(batch, a, b, shape, first);
    }
  });
  return first;
}

double SuperquadricChecker::segment_clearance(const Vec3& a, const Vec3& b, std::size_t obstacle,
                                              std::size_t group) const {
  const Shape& shape = sets_.at(group).shapes.at(obstacle);
  const SegmentMinimum m = segment_minimum(a, b, obstacle, group);
  const Vec3 u = (shape.to_local * (a + m.s * (b - a) - shape.center)).cwiseProduct(shape.inv_half);
  Vec3 grad;  // of phi with respect to the local point
  for (int k = 0; k < 3; ++k) {
    const int n = shape.exponent[static_cast<std::size_t>(k)];
    grad[k] = n * ipow(u[k], n - 1) * shape.inv_half[k];
  }
  const double grad_norm = grad.norm();
  if (grad_norm <= 1e-300) return -shape.half.minCoeff();  // at the centre
  const bool uniform = shape.exponent[0] == shape.exponent[1] && shape.exponent[1] == shape.exponent[2];
  // Unequal exponents (a cylinder): phi itself, whose step (phi - 1) / |grad phi| grows without
  // bound near the centre where the gradient vanishes; no point is deeper than the largest
  // half-extent, so the value is kept above minus that (clearance_below's pruning relies on it).
  if (!uniform) return std::max((m.value - 1.0) / grad_norm, -shape.half.maxCoeff());
  // F = phi^(1/e) is the gauge of the shape: 1 on the surface, growing linearly with the scale.
  const double e = shape.exponent[0];
  const double f = std::pow(m.value, 1.0 / e);
  return (f - 1.0) / (f / (e * m.value) * grad_norm);
}

bool SuperquadricChecker::in_collision(std::span<const Vec3> arm) const {
  bool hit = false;
  links_.each(arm.size(), [&](std::size_t, std::size_t i, std::size_t j, std::size_t group) {
    if (hit) return;
    const ShapeSet& set = sets_[group];
    if (set.tree.active()) {
      // A segment whose box misses a shape's cube misses the box segment_hits() tests first.
      set.tree.overlapping(segment_box(arm[i], arm[j]),
                           [&](std::size_t k) { hit = hit || segment_hits(arm[i], arm[j], set.shapes[k]); });
      return;
    }
    for (const Shape& shape : set.shapes)
      if (segment_hits(arm[i], arm[j], shape)) {
        hit = true;
        return;
      }
  });
  return hit;
}

namespace {
// The pair (link, obstacle) a loop over links, then obstacles in index order, would keep: the
// least clearance, and of equal ones the first. The tree visits obstacles in another order.
void keep_least(PoseClearance& best, double c, std::size_t link, std::size_t obstacle) {
  const int i = static_cast<int>(link), k = static_cast<int>(obstacle);
  if (c < best.clearance || (c == best.clearance && best.link == i && k < best.obstacle)) best = {c, i, k};
}
}  // namespace

double SuperquadricChecker::pair_bound(const Vec3& a, const Vec3& b, const Shape& shape) {
  // A lower bound on segment_clearance(a, b, shape). Boxes and spheres (equal exponents): the
  // clearance is the gauge's first-order distance (F - 1) / |grad F| at the segment's least F, with
  // |grad F| <= 1 / r (r, R: in- and circumradius of the surface). So it is at least (r / R)(d - R)
  // at distance d from the centre (F >= d / R), -R anywhere, and, the shape lying in the box of its
  // half-extents (F >= max_k |u_k|, u the local point over the half-extents), r (m - 1) where m,
  // the largest over the axes of the least |u_k| along the segment, is at least 1 (a link beside a
  // face, which the first bound sees only from beyond the circumscribed ball). Cylinders: only the
  // floor -max half that segment_clearance keeps. (The distance to the shape's box is no such
  // bound: the first-order clearance is below the distance.)
  const bool uniform = shape.exponent[0] == shape.exponent[1] && shape.exponent[1] == shape.exponent[2];
  if (!uniform) return -shape.half.maxCoeff();
  const double r = shape.half.minCoeff();
  const bool round = shape.exponent[0] == 2;
  const double R = round ? r : shape.half.norm();  // the sphere's gauge is exact
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((shape.center - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const double d = (a + t * ab - shape.center).norm();
  double bound = d >= R ? (r / R) * (d - R) : -R;
  if (!round) {
    const Vec3 ua = (shape.to_local * (a - shape.center)).cwiseProduct(shape.inv_half);
    const Vec3 ub = (shape.to_local * (b - shape.center)).cwiseProduct(shape.inv_half);
    const double m = ua.cwiseMin(ub).cwiseMax(-ua.cwiseMax(ub)).maxCoeff();
    if (m >= 1.0) bound = std::max(bound, r * (m - 1.0));
  }
  return bound - 1e-9 * (1.0 + std::abs(bound));  // room for rounding in either value
}

void SuperquadricChecker::link_clearance(const Vec3& a, const Vec3& b, std::size_t link, std::size_t group,
                                         PoseClearance& best) const {
  const ShapeSet& set = sets_[group];
  if (set.tree.active()) {
    for (const std::size_t k : set.other_shapes) keep_least(best, segment_clearance(a, b, k, group), link, k);
    // A box or sphere whose cube is at least slope * best away has a clearance above the best
    // (see ShapeSet); with best <= 0 any gap will do (its clearance is then positive).
    auto reach = [&] { return best.clearance > 0.0 ? set.slope * best.clearance : 0.0; };
    double cutoff = reach();
    set.gauge_tree.near(segment_box(a, b), 0.0, cutoff, [&](std::size_t leaf) {
      const std::size_t k = set.gauge_shapes[leaf];
      keep_least(best, segment_clearance(a, b, k, group), link, k);
      cutoff = reach();
    });
    return;
  }
  for (std::size_t k = 0; k < set.shapes.size(); ++k) {
    const double c = segment_clearance(a, b, k, group);
    if (c < best.clearance) best = {c, static_cast<int>(link), static_cast<int>(k)};
  }
}

PoseClearance SuperquadricChecker::clearance(std::span<const Vec3> arm) const {
  PoseClearance best;
  links_.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t group) {
    link_clearance(arm[i], arm[j], link, group, best);
  });
  return best;
}

double SuperquadricChecker::link_lower_bound(const Vec3& a, const Vec3& b, const ShapeSet& set, double bound) const {
  if (set.tree.active()) {
    for (const std::size_t k : set.other_shapes) bound = std::min(bound, pair_bound(a, b, set.shapes[k]));
    auto reach = [&] { return bound > 0.0 ? set.slope * bound : 0.0; };
    double cutoff = reach();
    set.gauge_tree.near(segment_box(a, b), 0.0, cutoff, [&](std::size_t leaf) {
      bound = std::min(bound, pair_bound(a, b, set.shapes[set.gauge_shapes[leaf]]));
      cutoff = reach();
    });
    return bound;
  }
  for (const Shape& shape : set.shapes) bound = std::min(bound, pair_bound(a, b, shape));
  return bound;
}

double SuperquadricChecker::clearance_lower_bound(std::span<const Vec3> arm) const {
  // The least pair_bound(); with the tree, boxes and spheres whose cube is too far to go below the
  // bound so far are skipped by the same argument as in clearance().
  double bound = std::numeric_limits<double>::infinity();
  links_.each(arm.size(), [&](std::size_t, std::size_t i, std::size_t j, std::size_t group) {
    bound = link_lower_bound(arm[i], arm[j], sets_[group], bound);
  });
  return bound;
}

void SuperquadricChecker::link_clearance_below(const Vec3& a, const Vec3& b, std::size_t link, std::size_t group,
                                               double cutoff, PoseClearance& best,
                                               std::vector<std::size_t>& near) const {
  const ShapeSet& set = sets_[group];
  if (set.tree.active()) {
    // With no finite limit (a pose with no least yet) every shape may be the least: clearance()'s
    // search, which narrows its reach as it finds nearer ones, is this loop's result to the bit.
    const double limit = std::min(cutoff, best.clearance);
    if (limit == std::numeric_limits<double>::infinity()) {
      link_clearance(a, b, link, group, best);
      return;
    }
    // The shapes the loop below would measure have pair_bound() < min(cutoff, best): the
    // cylinders, and the boxes and spheres the gauge tree finds within slope times that (see
    // clearance()). They are measured in the loop's order, by its rule.
    near.clear();
    auto keep = [&](std::size_t k) {
      if (pair_bound(a, b, set.shapes[k]) < limit) near.push_back(k);
    };
    for (const std::size_t k : set.other_shapes) keep(k);
    const double reach = limit > 0.0 ? set.slope * limit : 0.0;
    set.gauge_tree.near(segment_box(a, b), 0.0, reach, [&](std::size_t leaf) { keep(set.gauge_shapes[leaf]); });
    std::sort(near.begin(), near.end());
    for (const std::size_t k : near) {
      if (pair_bound(a, b, set.shapes[k]) >= std::min(cutoff, best.clearance)) continue;
      const double c = segment_clearance(a, b, k, group);
      if (c < best.clearance) best = {c, static_cast<int>(link), static_cast<int>(k)};
    }
    return;
  }
  for (std::size_t k = 0; k < set.shapes.size(); ++k) {
    if (pair_bound(a, b, set.shapes[k]) >= std::min(cutoff, best.clearance)) continue;
    const double c = segment_clearance(a, b, k, group);
    if (c < best.clearance) best = {c, static_cast<int>(link), static_cast<int>(k)};
  }
}

PoseClearance SuperquadricChecker::clearance_below(std::span<const Vec3> arm, double cutoff) const {
  PoseClearance best;
  std::vector<std::size_t> near;
  links_.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t group) {
    link_clearance_below(arm[i], arm[j], link, group, cutoff, best, near);
  });
  return best;
}

double SuperquadricChecker::link_distance_bound(const Vec3& a, const Vec3& b, const ShapeSet& set,
                                                double cutoff) const {
  double bound = cutoff;
  if (set.tree.active()) {
    // The distance to `bound` is at least the gap between the segment's box and the cube.
    set.tree.near(segment_box(a, b), 1e-3, bound, [&](std::size_t k) {
      bound = std::min(bound, segment_signed_distance(set.shapes[k].bound, a, b, 1e-3) - 1e-3);
    });
    return bound;
  }
  // The same pruning as the tree's, by each shape's own box: a shape whose box is `bound` away
  // cannot lower it (the skipped distances would not have been below it: the same result).
  const Aabb segment = segment_box(a, b);
  for (const Shape& shape : set.shapes) {
    const double gap = ObstacleTree::gap(shape.world_bounds, segment);
    if (gap > 0.0 && gap - 1e-3 - 1e-6 * (1.0 + gap) >= bound) continue;
    bound = std::min(bound, segment_signed_distance(shape.bound, a, b, 1e-3) - 1e-3);
  }
  return bound;
}

double SuperquadricChecker::time_lower_bound(std::span<const Vec3> arm, const LinkSpeeds& speeds) const {
  double best = std::numeric_limits<double>::infinity();
  links_.each(arm.size(), [&](std::size_t link, std::size_t i, std::size_t j, std::size_t group) {
    const double speed = link < speeds.link.size() ? speeds.link[link] : speeds.any_point;
    if (!(speed > 0.0)) return;  // a link at rest: its distance holds until the next check
    // Shapes farther than the link covers in `best` cannot lower it.
    const double reach = speed * best;
    const double bound = link_distance_bound(arm[i], arm[j], sets_[group], reach);
    if (bound < reach) best = std::min(best, time_to_cover(bound, speed));
  });
  return best;
}

double SuperquadricChecker::link_distance_lower_bound(std::size_t link, const Vec3& a, const Vec3& b) const {
  return link_distance_bound(a, b, sets_[links_.group_of(link)], std::numeric_limits<double>::infinity());
}

double SuperquadricChecker::distance_lower_bound(std::span<const Vec3> arm) const {
  double bound = std::numeric_limits<double>::infinity();
  links_.each(arm.size(), [&](std::size_t, std::size_t i, std::size_t j, std::size_t group) {
    bound = link_distance_bound(arm[i], arm[j], sets_[group], bound);
  });
  return bound;
}

}  // namespace sextic
