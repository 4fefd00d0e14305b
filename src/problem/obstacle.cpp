#include "sextic/obstacle.hpp"

#include <algorithm>
#include <cmath>

namespace sextic {
namespace {

double box_distance(const Vec3& half, const Vec3& local) {
  const Vec3 q = local.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

}  // namespace

Mat3 rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

const char* shape_name(const Obstacle& obstacle) {
  switch (obstacle.index()) {
    case 0: return "box";
    case 1: return "sphere";
    default: return "cylinder";
  }
}

Vec3 obstacle_center(const Obstacle& obstacle) {
  return std::visit([](const auto& shape) { return shape.center; }, obstacle);
}

double signed_distance(const Obstacle& obstacle, const Vec3& p) {
  if (const auto* box = std::get_if<Box>(&obstacle))
    return box_distance(box->half_extents(), box->rotation.transpose() * (p - box->center));
  if (const auto* sphere = std::get_if<Sphere>(&obstacle)) return (p - sphere->center).norm() - sphere->radius;
  const Cylinder& c = std::get<Cylinder>(obstacle);
  const Vec3 local = c.rotation.transpose() * (p - c.center);
  const double radial = std::hypot(local.x(), local.y()) - c.radius;
  const double axial = std::abs(local.z()) - 0.5 * c.length;
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
}

double segment_signed_distance(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double tolerance) {
  const double length = (b - a).norm();
  auto f = [&](double s) { return signed_distance(obstacle, a + s * (b - a)); };
  if (length == 0.0) return f(0.0);
  // Golden-section search on [0, 1]; the bracket ends shorter than tolerance/length in s, so the
  // point is within `tolerance` mm of the minimizer and, f being 1-Lipschitz, so is the value.
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  const double stop = std::max(tolerance / length, 1e-16);
  while (hi - lo > stop) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

}  // namespace sextic
