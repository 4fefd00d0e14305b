#include "sextic/model/obstacle.hpp"
#include "sextic/model/obstacle_tree.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/support/overloaded.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace sextic {
namespace {

double box_distance(const Vec3& half, const Vec3& local) {
  const Vec3 q = local.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// sqrt(x^2 + y^2) without hypot's care for overflow, which costs more than the rest of a distance:
// arm coordinates are bounded by the arm's reach.
double planar_norm(double x, double y) { return std::sqrt(x * x + y * y); }

double cylinder_distance(double radius, double half_length, const Vec3& local) {
  const double radial = planar_norm(local.x(), local.y()) - radius;
  const double axial = std::abs(local.z()) - half_length;
  return planar_norm(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
}

}  // namespace

Mat3 rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

const char* shape_name(const Obstacle& obstacle) {
  return std::visit(Overloaded{
                        [](const Box&) { return "box"; },
                        [](const Sphere&) { return "sphere"; },
                        [](const Cylinder&) { return "cylinder"; },
                    },
                    obstacle);
}

Aabb obstacle_bounds(const Obstacle& obstacle) {
  // The local box [-h, h] rotated: its extent along base axis i is sum_j |R_ij| h_j.
  auto rotated = [](const Vec3& center, const Vec3& half, const Mat3& rotation) {
    const Vec3 extent = rotation.cwiseAbs() * half;
    return Aabb{center - extent, center + extent};
  };
  return std::visit(
      Overloaded{
          [&](const Box& box) { return rotated(box.center, box.half_extents(), box.rotation); },
          [&](const Sphere& sphere) { return rotated(sphere.center, Vec3::Constant(sphere.radius), Mat3::Identity()); },
          [&](const Cylinder& c) { return rotated(c.center, Vec3(c.radius, c.radius, 0.5 * c.length), c.rotation); },
      },
      obstacle);
}

Vec3 obstacle_center(const Obstacle& obstacle) {
  return std::visit([](const auto& shape) { return shape.center; }, obstacle);
}

double signed_distance(const Obstacle& obstacle, const Vec3& p) {
  return std::visit(
      Overloaded{
          [&](const Box& box) { return box_distance(box.half_extents(), box.rotation.transpose() * (p - box.center)); },
          [&](const Sphere& sphere) { return (p - sphere.center).norm() - sphere.radius; },
          [&](const Cylinder& c) {
            return cylinder_distance(c.radius, 0.5 * c.length, c.rotation.transpose() * (p - c.center));
          },
      },
      obstacle);
}

namespace {

double sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

Vec3 distance_gradient(const Box& box, const Vec3& p) {
  const Vec3 local = box.rotation.transpose() * (p - box.center);
  const Vec3 q = local.cwiseAbs() - box.half_extents();
  Vec3 g = Vec3::Zero();
  const Vec3 outside = q.cwiseMax(0.0);
  if (outside.squaredNorm() > 0.0) {
    for (int k = 0; k < 3; ++k) g[k] = sign(local[k]) * outside[k];
    g /= outside.norm();
  } else {
    Eigen::Index k = 0;
    q.maxCoeff(&k);
    g[k] = sign(local[k]);
  }
  return box.rotation * g;
}

Vec3 distance_gradient(const Sphere& sphere, const Vec3& p) {
  const Vec3 d = p - sphere.center;
  const double n = d.norm();
  return n > 0.0 ? Vec3(d / n) : Vec3(Vec3::UnitX());
}

Vec3 distance_gradient(const Cylinder& c, const Vec3& p) {
  const Vec3 local = c.rotation.transpose() * (p - c.center);
  const double rho = std::hypot(local.x(), local.y());
  const Vec3 radial_dir = rho > 0.0 ? Vec3(local.x() / rho, local.y() / rho, 0.0) : Vec3(Vec3::UnitX());
  const Vec3 axial_dir(0.0, 0.0, sign(local.z()));
  const double radial = rho - c.radius;
  const double axial = std::abs(local.z()) - 0.5 * c.length;
  Vec3 g;
  if (radial > 0.0 || axial > 0.0) {
    const double r = std::max(radial, 0.0), a = std::max(axial, 0.0);
    g = (r * radial_dir + a * axial_dir) / std::hypot(r, a);
  } else {
    g = radial > axial ? radial_dir : axial_dir;
  }
  return c.rotation * g;
}

}  // namespace

Vec3 signed_distance_gradient(const Obstacle& obstacle, const Vec3& p) {
  return std::visit(Overloaded{
                        [&](const Box& box) { return distance_gradient(box, p); },
                        [&](const Sphere& sphere) { return distance_gradient(sphere, p); },
                        [&](const Cylinder& cylinder) { return distance_gradient(cylinder, p); },
                    },
                    obstacle);
}

double segment_signed_distance(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance) {
  return closest_on_segment(obstacle, a, b, tolerance).distance;
}

SegmentDistanceGradient segment_distance_gradient(const Obstacle& obstacle, const Vec3& a, const Vec3& b) {
  const SegmentDistance closest = closest_on_segment(obstacle, a, b, 1e-10);
  SegmentDistanceGradient out{closest.distance, closest.s, Vec3::Zero(), Vec3::Zero()};
  const Vec3 d = b - a;
  const double s = closest.s;
  Vec3 g;                         // gradient of the distance at the minimizing point, per unit move of that point
  constexpr double kSide = 1e-6;  // in s: beyond the search's accuracy, well inside one face's piece
  if (s <= kSide || s >= 1.0 - kSide || d.norm() == 0.0) {
    g = signed_distance_gradient(obstacle, a + s * d);
  } else {
    // v = f(s*) with s* where the left and right pieces meet (or a smooth minimum, where both
    // sides agree): dv = lambda dv_left + (1 - lambda) dv_right, lambda = f'_r / (f'_r - f'_l).
    const Vec3 left = signed_distance_gradient(obstacle, a + (s - kSide) * d);
    const Vec3 right = signed_distance_gradient(obstacle, a + (s + kSide) * d);
    const double slope_left = left.dot(d), slope_right = right.dot(d);
    double lambda = 0.5;
    if (slope_right - slope_left > 1e-12 * d.norm())
      lambda = std::clamp(slope_right / (slope_right - slope_left), 0.0, 1.0);
    g = lambda * left + (1.0 - lambda) * right;
  }
  out.d_a = (1.0 - s) * g;
  out.d_b = s * g;
  return out;
}

namespace {

// The minimum of the convex f on [0, 1], to `stop` in s: Brent's method, golden-section steps
// with parabolic interpolation where f is smooth (a handful of evaluations instead of ~50), still
// golden-section where it has kinks. The ends are compared too (the minimum may sit on one).
template <class F>
SegmentDistance minimize_on_unit(F&& f, double stop) {
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  double lo = 0.0, hi = 1.0;
  double x = kGolden, w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double step = 0.0, previous_step = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    const double tol = 0.5 * stop + 1e-16, tol2 = 2.0 * tol;
    if (std::abs(x - mid) <= tol2 - 0.5 * (hi - lo)) break;
    bool golden = true;
    if (std::abs(previous_step) > tol) {
      // The parabola through (x, fx), (w, fw), (v, fv); its vertex if it is a safe step.
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0)
        p = -p;
      else
        q = -q;
      const double older = previous_step;
      previous_step = step;
      if (std::abs(p) < std::abs(0.5 * q * older) && p > q * (lo - x) && p < q * (hi - x)) {
        step = p / q;
        const double u = x + step;
        if (u - lo < tol2 || hi - u < tol2) step = x < mid ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      previous_step = x < mid ? hi - x : lo - x;
      step = kGolden * previous_step;
    }
    const double u = std::abs(step) >= tol ? x + step : x + (step > 0.0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      (u < x ? hi : lo) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? lo : hi) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  SegmentDistance best{fx, x};
  for (const double end : {0.0, 1.0})
    if (const double fe = f(end); fe < best.distance) best = {fe, end};
  return best;
}

// The exact signed distance from segment la + s ld (s in [0, 1], box frame) to the box [-h, h],
// minimized over the segment, and where. Apart, the squared distance is sum_k max(0, |p_k(s)| - h_k)^2: convex and quadratic
// between the (at most 6) parameters where a coordinate crosses a face plane, so its minimum is
// the least of the pieces' minima.
SegmentDistance box_segment_distance(const Vec3& half, const Vec3& la, const Vec3& ld) {
  // Touching? Clip the segment to the three slabs (Liang-Barsky); what is left is inside.
  double enter = 0.0, leave = 1.0;
  for (int k = 0; k < 3 && enter <= leave; ++k) {
    if (ld[k] == 0.0) {
      if (std::abs(la[k]) > half[k]) leave = -1.0;
      continue;
    }
    double t0 = (-half[k] - la[k]) / ld[k], t1 = (half[k] - la[k]) / ld[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter <= leave) {
    // Touching: the minimum lies on the part inside, [enter, leave], where the signed distance is
    // max_k (|p_k(s)| - h_k), a maximum of six linear functions of s. Its minimum is at an end or
    // where two of them cross: try every crossing.
    std::array<double, 2 + 15> candidates{enter, leave};
    int count = 2;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) {
        const int ki = i / 2, kj = j / 2;
        const double si = i % 2 ? -1.0 : 1.0, sj = j % 2 ? -1.0 : 1.0;
        // si (la_ki + s ld_ki) - h_ki = sj (la_kj + s ld_kj) - h_kj
        const double slope = si * ld[ki] - sj * ld[kj];
        if (slope == 0.0) continue;
        const double s = (half[ki] - half[kj] - si * la[ki] + sj * la[kj]) / slope;
        if (s > enter && s < leave) candidates[static_cast<std::size_t>(count++)] = s;
      }
    SegmentDistance best{std::numeric_limits<double>::infinity(), enter};
    for (int i = 0; i < count; ++i) {
      const double s = candidates[static_cast<std::size_t>(i)];
      const double value = box_distance(half, la + s * ld);
      if (value < best.distance) best = {value, s};
    }
    return best;
  }
  std::array<double, 8> knots{0.0, 1.0};
  int count = 2;
  for (int k = 0; k < 3; ++k) {
    if (ld[k] == 0.0) continue;
    for (const double plane : {-half[k], half[k]}) {
      const double s = (plane - la[k]) / ld[k];
      if (s > 0.0 && s < 1.0) knots[static_cast<std::size_t>(count++)] = s;
    }
  }
  for (int i = 1; i < count; ++i)  // insertion sort of at most 8
    for (int j = i; j > 0 && knots[static_cast<std::size_t>(j)] < knots[static_cast<std::size_t>(j - 1)]; --j)
      std::swap(knots[static_cast<std::size_t>(j)], knots[static_cast<std::size_t>(j - 1)]);
  auto squared = [&](double s) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double excess = std::abs(la[k] + s * ld[k]) - half[k];
      if (excess > 0.0) sum += excess * excess;
    }
    return sum;
  };
  SegmentDistance best{squared(0.0), 0.0};
  const double end = squared(1.0);
  if (end < best.distance) best = {end, 1.0};
  for (int i = 0; i + 1 < count; ++i) {
    const double lo = knots[static_cast<std::size_t>(i)], hi = knots[static_cast<std::size_t>(i + 1)];
    if (!(hi > lo)) continue;
    // On this piece each coordinate is either inside its slab or beyond one fixed face: the
    // squared distance is sum over the outside ones of (la_k + s ld_k - face_k)^2.
    const double mid = 0.5 * (lo + hi);
    double qa = 0.0, qb = 0.0;  // f(s) = qa s^2 + qb s + const
    for (int k = 0; k < 3; ++k) {
      const double p = la[k] + mid * ld[k];
      if (std::abs(p) <= half[k]) continue;
      const double face = p > 0.0 ? half[k] : -half[k];
      qa += ld[k] * ld[k];
      qb += 2.0 * ld[k] * (la[k] - face);
    }
    if (qa <= 0.0) continue;
    const double s = std::clamp(-qb / (2.0 * qa), lo, hi);
    const double value = squared(s);
    if (value < best.distance) best = {value, s};
  }
  if (best.distance <= 0.0) return {-1.0, best.s};
  best.distance = std::sqrt(best.distance);
  return best;
}

// closest_on_segment() without the count of tests (for the bound, a filter before tests).
SegmentDistance on_segment(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance) {
  const Vec3 d = b - a;
  const double length = d.norm();
  if (length == 0.0) return {signed_distance(obstacle, a), 0.0};
  return std::visit(Overloaded{
                        [&](const Sphere& sphere) {
                          // Closed form: the segment's point nearest the centre.
                          const double s = std::clamp((sphere.center - a).dot(d) / (length * length), 0.0, 1.0);
                          return SegmentDistance{(a + s * d - sphere.center).norm() - sphere.radius, s};
                        },
                        // In the shape's frame once, rather than at every step.
                        [&](const Box& box) {
                          const Mat3 to_local = box.rotation.transpose();
                          // Exact in closed form, apart and touching.
                          return box_segment_distance(box.half_extents(), to_local * (a - box.center), to_local * d);
                        },
                        [&](const Cylinder& c) {
                          // The search's bracket ends shorter than tolerance/length in s, so the point is within
                          // `tolerance` mm of the minimizer and, the distance being 1-Lipschitz, so is the value.
                          const double stop = std::max(tolerance / length, 1e-16);
                          const Mat3 to_local = c.rotation.transpose();
                          const Vec3 la = to_local * (a - c.center), ld = to_local * d;
                          const double half_length = 0.5 * c.length;
                          return minimize_on_unit(
                              [&](double s) { return cylinder_distance(c.radius, half_length, la + s * ld); }, stop);
                        },
                    },
                    obstacle);
}
}  // namespace

SegmentDistance closest_on_segment(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance) {
  ++obstacle_tests();
  return on_segment(obstacle, a, b, tolerance);
}

double segment_distance_lower_bound(const Obstacle& obstacle, const Vec3& a, const Vec3& b) {
  if (const auto* c = std::get_if<Cylinder>(&obstacle)) {
    const Vec3 half_axis = (0.5 * c->length) * c->rotation.col(2);
    // segment_pair_distance() takes segments within 1e-6 rad of parallel for parallel, which can put
    // its value above their distance by up to 1e-6 of their lengths.
    const double slack = 1e-6 * ((b - a).norm() + c->length);
    return segment_pair_distance(a, b, c->center - half_axis, c->center + half_axis).distance - c->radius - slack;
  }
  return on_segment(obstacle, a, b, 0.0).distance;  // closed form, the tolerance unused
}

}  // namespace sextic
