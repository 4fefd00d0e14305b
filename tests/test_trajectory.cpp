#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "sextic/problem/sextic_joint.hpp"

using sextic::SexticJoint;

TEST_CASE("boundary conditions hold for random G to 1e-9") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> g(-12e-5, 12e-5);
  std::uniform_real_distribution<double> duration(0.5, 20.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double q0 = angle(rng), qf = angle(rng), T = duration(rng), G = g(rng);
    const SexticJoint joint(q0, qf, T, G);
    CHECK(joint.position(0.0) == Approx(q0).margin(1e-9));
    CHECK(joint.position(T) == Approx(qf).margin(1e-9));
    CHECK(std::abs(joint.velocity(0.0)) < 1e-9);
    CHECK(std::abs(joint.velocity(T)) < 1e-9);
    CHECK(std::abs(joint.acceleration(0.0)) < 1e-9);
    CHECK(std::abs(joint.acceleration(T)) < 1e-9);
  }
}

TEST_CASE("coefficients are the corrected eq. (12)") {
  const double q0 = 0.3, qf = -1.1, T = 10.0, G = 2e-5, D = qf - q0;
  const SexticJoint joint(q0, qf, T, G);
  CHECK(joint.coefficient(0) == Approx(q0));
  CHECK(joint.coefficient(1) == 0.0);
  CHECK(joint.coefficient(2) == 0.0);
  CHECK(joint.coefficient(3) == Approx(10 * D / std::pow(T, 3) - G * std::pow(T, 3)));
  CHECK(joint.coefficient(4) == Approx(-15 * D / std::pow(T, 4) + 3 * G * T * T));
  CHECK(joint.coefficient(5) == Approx(6 * D / std::pow(T, 5) - 3 * G * T));
  CHECK(joint.coefficient(6) == Approx(G));
  // q = quintic + G t^3 (t - T)^3 at an interior time.
  const SexticJoint quintic(q0, qf, T, 0.0);
  const double t = 3.7;
  CHECK(joint.position(t) == Approx(quintic.position(t) + G * SexticJoint::g_basis(t, T)));
}

TEST_CASE("the paper's printed eq. (12) breaks its own end conditions") {
  // As printed: a3 = 10D/T^3 - G T^3, a4 = -15D/T^4 + G T^2, a5 = 6D/T^5 - G T (no factor 3).
  // Hand derivation: qd(T) = 3 a3 T^2 + 4 a4 T^3 + 5 a5 T^4 + 6 G T^5 = 2 G T^5.
  const double q0 = 2 * std::numbers::pi / 5, qf = -std::numbers::pi / 5, T = 10.0, G = 0.5488e-4, D = qf - q0;
  const double a3 = 10 * D / std::pow(T, 3) - G * std::pow(T, 3);
  const double a4 = -15 * D / std::pow(T, 4) + G * T * T;
  const double a5 = 6 * D / std::pow(T, 5) - G * T;
  const double end_velocity =
      3 * a3 * T * T + 4 * a4 * std::pow(T, 3) + 5 * a5 * std::pow(T, 4) + 6 * G * std::pow(T, 5);
  CHECK(end_velocity == Approx(2 * G * std::pow(T, 5)));
  CHECK(std::abs(end_velocity) > 10.0);  // 10.98 rad/s: far from the required 0
}

TEST_CASE("exact maxima of the quintic match the closed forms") {
  // Quintic: max |qd| = 15/8 |D|/T at T/2, max |qdd| = 10/sqrt(3) |D|/T^2 at T(1/2 -+ sqrt(3)/6).
  const double D = 3 * std::numbers::pi / 5, T = 10.0;
  const SexticJoint joint(2 * std::numbers::pi / 5, -std::numbers::pi / 5, T, 0.0);
  const auto v = joint.max_abs_velocity();
  CHECK(v.value == Approx(15.0 / 8.0 * D / T).epsilon(1e-12));
  CHECK(v.at == Approx(T / 2));
  const auto a = joint.max_abs_acceleration();
  CHECK(a.value == Approx(10.0 / std::sqrt(3.0) * D / (T * T)).epsilon(1e-12));
  CHECK(std::min(std::abs(a.at - T * (0.5 - std::sqrt(3.0) / 6)), std::abs(a.at - T * (0.5 + std::sqrt(3.0) / 6))) <
        1e-9);
}

TEST_CASE("exact maxima bound dense sampling for random G") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> g(-12e-5, 12e-5);
  for (int trial = 0; trial < 100; ++trial) {
    const double T = 10.0;
    const SexticJoint joint(angle(rng), angle(rng), T, g(rng));
    double v = 0.0, a = 0.0;
    for (int i = 0; i <= 100000; ++i) {
      const double t = T * i / 100000.0;
      v = std::max(v, std::abs(joint.velocity(t)));
      a = std::max(a, std::abs(joint.acceleration(t)));
    }
    CHECK(joint.max_abs_velocity().value >= v - 1e-12);
    CHECK(joint.max_abs_velocity().value == Approx(v).epsilon(1e-7));
    CHECK(joint.max_abs_acceleration().value >= a - 1e-12);
    CHECK(joint.max_abs_acceleration().value == Approx(a).epsilon(1e-7));
  }
}

TEST_CASE("closed-form maxima equal the generic polynomial root finder") {
  // The closed forms (factored derivatives) against Polynomial::max_abs on the same motion, over
  // durations, G far outside the paper's bounds, G = 0 and no motion at all.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> exponent(-9.0, 1.0);
  std::uniform_real_distribution<double> duration(0.2, 30.0);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double T = duration(rng);
    const double q0 = angle(rng), qf = trial % 50 == 0 ? q0 : angle(rng);
    const double G = trial % 7 == 0 ? 0.0 : (trial % 2 ? 1.0 : -1.0) * std::pow(10.0, exponent(rng));
    const SexticJoint joint(q0, qf, T, G);
    const auto v = joint.max_abs_velocity(), a = joint.max_abs_acceleration();
    const auto v_ref = joint.velocity_polynomial().max_abs(0.0, T);
    const auto a_ref = joint.acceleration_polynomial().max_abs(0.0, T);
    CHECK(v.value == Approx(v_ref.value).epsilon(1e-11).margin(1e-300));
    CHECK(a.value == Approx(a_ref.value).epsilon(1e-11).margin(1e-300));
    // Where it is attained: the same place, unless two peaks are equally high (G = 0).
    if (v.value > 0.0 && std::abs(joint.velocity(T - v.at) + joint.velocity(v.at)) > 1e-9 * v.value)
      CHECK(std::abs(joint.velocity(v_ref.at)) == Approx(v.value).epsilon(1e-11));
    ++checked;
  }
  CHECK(checked == 20000);
}

TEST_CASE("max |qd| without building the joint is the joint's, value and time, to the bit") {
  // Over durations, G far outside the paper's bounds, G of either zero, no motion, motions whose
  // quintic terms vanish and ones so small that some coefficients are subnormal.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> exponent(-12.0, 2.0);
  std::uniform_real_distribution<double> duration(0.05, 40.0);
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  int interior = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double T = duration(rng);
    // D = 0, a subnormal D from 0 (coefficients subnormal or 0) and a D of one ulp.
    double q0 = angle(rng), qf = angle(rng);
    if (trial % 40 == 0) qf = q0;
    if (trial % 40 == 1) q0 = 0.0, qf = 1e-310;
    if (trial % 40 == 2) qf = std::nextafter(q0, 4.0);
    double G = (trial % 2 ? 1.0 : -1.0) * std::pow(10.0, exponent(rng));
    if (trial % 9 == 0) G = 0.0;
    if (trial % 9 == 1) G = -0.0;
    if (trial % 97 == 5) G = 4.9e-324;
    const auto want = SexticJoint(q0, qf, T, G).max_abs_velocity();
    const auto got = SexticJoint::max_abs_velocity(q0, qf, T, G);
    INFO(q0 << " " << qf << " " << T << " " << G);
    CHECK(bits(got.value) == bits(want.value));
    CHECK(bits(got.at) == bits(want.at));
    interior += want.value > 0.0 ? 1 : 0;
  }
  CHECK(interior > 19000);
}
