#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

#include <unsupported/Eigen/Polynomials>

#include "sextic/collision/superquadric.hpp"

using namespace sextic;

namespace {

World one_box(double link_radius = 0.0) { return World{{Box{Vec3(-400, -200, 0), Vec3(300, 200, 500)}}, link_radius}; }

// The paper's test done literally: expand sum ((p(s) - c)/h)^8 - 1 into its degree-8 coefficients
// and look for a real root on [0, 1] (or an endpoint inside).
bool literal_root_test(const Vec3& a, const Vec3& b, const Vec3& center, const Vec3& half) {
  Eigen::Matrix<double, 9, 1> c = Eigen::Matrix<double, 9, 1>::Zero();
  const std::array<double, 9> binomial{1, 8, 28, 56, 70, 56, 28, 8, 1};
  for (int k = 0; k < 3; ++k) {
    const double alpha = (a[k] - center[k]) / half[k];
    const double beta = (b[k] - a[k]) / half[k];
    for (int i = 0; i <= 8; ++i)
      c[i] += binomial[static_cast<std::size_t>(i)] * std::pow(alpha, 8 - i) * std::pow(beta, i);
  }
  c[0] -= 1.0;
  if (c[0] <= 0.0) return true;  // the start point is inside
  double end = 0.0;
  for (int i = 0; i <= 8; ++i) end += c[i];
  if (end <= 0.0) return true;
  int degree = 8;
  while (degree > 0 && std::abs(c[degree]) < 1e-300) --degree;
  if (degree == 0) return false;
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(c.head(degree + 1));
  for (const auto& r : solver.roots())
    if (std::abs(r.imag()) < 1e-7 && r.real() >= 0.0 && r.real() <= 1.0) return true;
  return false;
}

}  // namespace

TEST_CASE("superquadric: simple cases") {
  const SuperquadricChecker checker(one_box());
  const auto hits = [&](Vec3 a, Vec3 b) { return checker.in_collision(std::array<Vec3, 2>{a, b}); };
  CHECK(hits({-400, -200, -1000}, {-400, -200, 1000}));        // straight through the centre
  CHECK(hits({-400, -200, 0}, {-400, -200, 1}));               // wholly inside
  CHECK(hits({-400, -200, 0}, {0, 0, 1000}));                  // starts inside
  CHECK_FALSE(hits({0, 0, 0}, {0, 0, 144}));                   // the base link, far away
  CHECK_FALSE(hits({-240, -200, -1000}, {-240, -200, 1000}));  // 10 mm outside the x face
  CHECK(hits({-260, -200, -1000}, {-260, -200, 1000}));        // 10 mm inside the x face
  // Near a corner the surface leaves the box: a segment 5 mm inside both faces of an edge still
  // misses the superquadric (this is why a conservative variant exists).
  CHECK_FALSE(hits({-255, -105, -1000}, {-255, -105, 1000}));
}

TEST_CASE("superquadric: the convex-minimum test equals the literal root test on random segments") {
  const World world = one_box();
  const SuperquadricChecker checker(world);
  const Vec3 center(-400, -200, 0), half(150, 100, 250);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(-700, -100), y(-450, 50), z(-500, 500);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec3 a(x(rng), y(rng), z(rng));
    const Vec3 b = a + Vec3(x(rng) + 400, y(rng) + 200, z(rng)) * 0.3;
    const bool expected = literal_root_test(a, b, center, half);
    const bool got = checker.in_collision(std::array<Vec3, 2>{a, b});
    // Grazing segments (minimum within 1e-6 of the surface) may go either way in floating point.
    if (std::abs(checker.segment_minimum(a, b, 0).value - 1.0) < 1e-6) continue;
    REQUIRE(got == expected);
    (expected ? hits : misses)++;
  }
  CHECK(hits > 500);
  CHECK(misses > 500);
}

TEST_CASE("superquadric: clearance sign matches the hit test, and the link radius inflates") {
  const SuperquadricChecker checker(one_box());
  const std::array<Vec3, 2> outside{Vec3(-200, -200, -1000), Vec3(-200, -200, 1000)};
  // 50 mm from the x face, along its normal: the first-order distance is exact there.
  CHECK(checker.clearance(outside).clearance == Approx(50.0).margin(1e-6));
  const std::array<Vec3, 2> inside{Vec3(-300, -200, -1000), Vec3(-300, -200, 1000)};
  CHECK(checker.clearance(inside).clearance < 0.0);
  CHECK(checker.clearance(inside).clearance == Approx(-50.0).margin(2.0));
  const SuperquadricChecker inflated(one_box(60.0));
  CHECK(inflated.in_collision(outside));
  CHECK(inflated.clearance(outside).clearance == Approx(-10.0).margin(1e-6));
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x(-700, -100), y(-450, 50), z(-500, 500);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::array<Vec3, 2> seg{Vec3(x(rng), y(rng), z(rng)), Vec3(x(rng), y(rng), z(rng))};
    const double c = checker.clearance(seg).clearance;
    if (std::abs(c) < 1e-6) continue;
    CHECK((c <= 0.0) == checker.in_collision(seg));
  }
}

TEST_CASE("superquadric: beside a box's face the clearance lower bound is the clearance, nearly") {
  // Beside the face across a box's shortest half-extent r (inflated by the link radius) the bound
  // r (m - 1) (m: the largest over the axes of the least |u_k| along the segment) is the distance
  // to the face. The first-order clearance is exactly that distance where the segment's nearest
  // point is on the shortest axis (there grad F is that axis over r), and exceeds it elsewhere only
  // by the rounding of the face's edges (the box is a superquadric of high exponent). Links
  // parallel to that face, 1 um to 100 mm from it, boxes rotated at random: centred on the axis,
  // the bound below the clearance by no more than its rounding margin (1e-9 (1 + |bound|) mm);
  // anywhere over the middle of the face, below it, and from 1 mm within 10 % of it (the bound from
  // the circumscribed ball is mostly -R there).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(20.0, 300.0);
  constexpr double kRadius = 10.0;
  int checked = 0;
  for (int t = 0; t < 300; ++t) {
    const Vec3 centre(300 * unit(rng), 300 * unit(rng), 300 * unit(rng));
    const Mat3 r = rotation_from_rpy(3 * unit(rng), 3 * unit(rng), 3 * unit(rng));
    const Vec3 full(size(rng), size(rng), size(rng));
    const SuperquadricChecker checker(World{{Box{centre, full, r}}, kRadius});
    const Vec3 half = full / 2 + Vec3::Constant(kRadius);
    Eigen::Index shortest = 0;
    half.minCoeff(&shortest);
    const Eigen::Index along = (shortest + 1) % 3;
    for (const double gap : {1e-3, 0.1, 1.0, 10.0, 100.0}) {
      const double side = unit(rng) < 0.0 ? -1.0 : 1.0;
      for (const bool centred : {true, false}) {
        Vec3 ua = Vec3::Zero(), ub = Vec3::Zero();
        if (centred) {
          ua[along] = -0.5 * half[along];
          ub[along] = 0.5 * half[along];
        } else {
          for (Eigen::Index k = 0; k < 3; ++k) {
            ua[k] = 0.5 * half[k] * unit(rng);
            ub[k] = 0.5 * half[k] * unit(rng);
          }
        }
        ua[shortest] = ub[shortest] = side * (half[shortest] + gap);
        const std::vector<Vec3> link{centre + r * ua, centre + r * ub};
        const double bound = checker.clearance_lower_bound(link), exact = checker.clearance(link).clearance;
        CAPTURE(t, gap, centred, half.transpose(), bound, exact);
        CHECK(bound <= exact);
        if (centred)
          CHECK(bound >= exact - 2e-9 * (1.0 + exact));
        else if (gap >= 1.0)  // nearer, the edges' rounding (a few um off the axis) is a large share
          CHECK(bound >= 0.9 * exact);
        ++checked;
      }
    }
  }
  CHECK(checked == 3000);
}

TEST_CASE("superquadric: the clearance lower bound is below the clearance, for every shape") {
  // The bound the exact smallest clearance over the samples (the constrained form's c[0]) prunes
  // poses and pairs with. Random segments against random boxes, spheres and cylinders, one at a time
  // and 40 at once (the obstacle tree on). The bound used before this test was the distance to the
  // shape's box, which the first-order clearance goes below (by up to 760 mm for cylinders).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(10.0, 200.0);
  auto random_obstacle = [&](int kind) -> Obstacle {
    const Vec3 c(300 * unit(rng), 300 * unit(rng), 300 * unit(rng));
    const Mat3 r = rotation_from_rpy(3 * unit(rng), 3 * unit(rng), 3 * unit(rng));
    if (kind == 0) return Box{c, Vec3(size(rng), size(rng), size(rng)), r};
    if (kind == 1) return Sphere{c, size(rng)};
    return Cylinder{c, size(rng) / 2, size(rng), r};
  };
  auto random_point = [&] { return Vec3(500 * unit(rng), 500 * unit(rng), 500 * unit(rng)); };
  for (const bool conservative : {false, true}) {
    for (int kind = 0; kind < 3; ++kind) {
      int below = 0;
      for (int t = 0; t < 4000; ++t) {
        const SuperquadricChecker checker(World{{random_obstacle(kind)}, 10.0}, conservative);
        const std::vector<Vec3> link{random_point(), random_point()};
        const double bound = checker.clearance_lower_bound(link);
        const PoseClearance exact = checker.clearance(link);
        CHECK(bound <= exact.clearance);
        below += bound < exact.clearance - 1.0;
        // clearance_below() with a cutoff above the clearance finds it; below, it only says so.
        CHECK(checker.clearance_below(link, exact.clearance + 1.0).clearance == exact.clearance);
        CHECK(checker.clearance_below(link, exact.clearance - 1.0).clearance >= exact.clearance - 1.0);
      }
      CHECK(below > 100);  // the cases are not all trivial
    }
    World many{{}, 10.0};
    for (int i = 0; i < 40; ++i) many.obstacles.push_back(random_obstacle(i % 3));
    const SuperquadricChecker checker(many, conservative);
    for (int t = 0; t < 2000; ++t) {
      const std::vector<Vec3> arm{random_point(), random_point(), random_point(), random_point()};
      const PoseClearance exact = checker.clearance(arm);
      CHECK(checker.clearance_lower_bound(arm) <= exact.clearance);
      const PoseClearance found = checker.clearance_below(arm, exact.clearance + 1.0);
      CHECK(found.clearance == exact.clearance);
      CHECK(found.link == exact.link);
      CHECK(found.obstacle == exact.obstacle);
    }
  }
}
