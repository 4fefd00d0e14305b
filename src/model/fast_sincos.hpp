#pragma once
// sin and cos together, branch-free, so that a loop over many angles becomes vector code (glibc's
// sin/cos are scalar calls). Used by every kinematics path, scalar and batched, so they agree to the
// last bit. Accuracy: within 2.5 ulp of the correctly rounded value for |x| <= kFastSincosRange (tested
// against sinl/cosl in tests/test_fast_paths.cpp); beyond it callers use std::sin/std::cos.

#include <bit>
#include <cmath>
#include <cstdint>

namespace sextic::detail {

// Cody-Waite reduction by pi/2 in three parts: n * kPio2Hi is exact while |n| < 2^20.
inline constexpr double kFastSincosRange = 1e5;

[[gnu::always_inline]] inline void fast_sincos(double x, double& sin_out, double& cos_out) noexcept {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2Mid = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPio2Lo = 2.02226624879595063154e-21;   // the rest
  constexpr double kRound = 6755399441055744.0;            // 1.5 * 2^52: adding it rounds to an integer
  const double shifted = x * kTwoOverPi + kRound;
  const double n = shifted - kRound;
  // The low bits of the shifted number are n mod 4: the quadrant.
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);
  double r = x - n * kPio2Hi;
  r = r - n * kPio2Mid;
  r = r - n * kPio2Lo;
  const double r2 = r * r;
  // Taylor series on |r| <= pi/4: the first omitted terms are below 1e-16 relative.
  const double sin_r =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
                                                                                r2 * (1.0 / 6227020800 +
                                                                                      r2 * (-1.0 / 1307674368000)))))));
  const double cos_r =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 +
           r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                                                        r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 +
                                                                                      r2 * (1.0 / 20922789888000)))))));
  // Odd quadrants swap sin and cos; sin is negated in quadrants 2, 3, cos in 1, 2. Integer masks
  // rather than branches or selects, so that loops of this vectorize.
  const std::uint64_t swap = 0 - (quadrant & 1);
  const std::uint64_t sin_bits = std::bit_cast<std::uint64_t>(sin_r), cos_bits = std::bit_cast<std::uint64_t>(cos_r);
  const std::uint64_t sin_sign = (quadrant & 2) << 62;
  const std::uint64_t cos_sign = ((quadrant + 1) & 2) << 62;
  sin_out = std::bit_cast<double>(((sin_bits & ~swap) | (cos_bits & swap)) ^ sin_sign);
  cos_out = std::bit_cast<double>(((cos_bits & ~swap) | (sin_bits & swap)) ^ cos_sign);
}

// The entry point for one angle: the fast form within its range, libm beyond.
inline void sincos(double x, double& s, double& c) noexcept {
  if (std::abs(x) <= kFastSincosRange) {
    fast_sincos(x, s, c);
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

}  // namespace sextic::detail
