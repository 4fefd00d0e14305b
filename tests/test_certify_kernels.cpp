// The bulk certification's vector loops (src/problem/certify_kernels.hpp) against the scalar
// expressions they stand for (the loops certification.cpp ran before them, with std::min and
// std::max), in every instruction set this machine runs, to the bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "problem/certify_kernels.hpp"
#include "sextic/support/instruction_set.hpp"

namespace certify_kernels_test {

using namespace sextic;
using certify_kernels::Ends;

constexpr std::size_t kLanes = 29;  // not a multiple of any vector width: the loops' tails run too

// The same bits, or both not a number (a NaN's payload is not compared).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}

// Six coordinate rows of kLanes lanes: a segment's two ends. Some lanes put both ends at one point,
// some an end on a face of the box or inside it, so that ties and zero gaps are tested too, and a
// few hold -0, +0, an infinity or a NaN, where the order of a selection's operands decides.
struct Segments {
  std::vector<double> row[6];
  Ends ends() const {
    return {{row[0].data(), row[1].data(), row[2].data()}, {row[3].data(), row[4].data(), row[5].data()}};
  }
};

Segments segments(std::mt19937_64& rng, const Aabb& box, bool points) {
  std::uniform_real_distribution<double> c(-400, 400);
  Segments s;
  for (auto& r : s.row) r.resize(kLanes);
  for (std::size_t k = 0; k < kLanes; ++k) {
    for (int i = 0; i < 3; ++i) {
      s.row[i][k] = c(rng);
      s.row[i + 3][k] = points || k % 7 == 3 ? s.row[i][k] : c(rng);
    }
    if (k % 5 == 1) s.row[0][k] = box.lo.x();  // on a face
    if (k % 5 == 2)
      for (int i = 0; i < 3; ++i) s.row[i][k] = 0.5 * (box.lo[i] + box.hi[i]);  // inside
  }
  s.row[1][4] = -0.0;
  s.row[4][4] = 0.0;
  s.row[2][9] = std::numeric_limits<double>::infinity();
  s.row[3][13] = -std::numeric_limits<double>::infinity();
  s.row[0][17] = std::numeric_limits<double>::quiet_NaN();
  s.row[5][23] = std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace certify_kernels_test

using namespace certify_kernels_test;

TEST_CASE("certification loops: box gaps, least rows, pair bounds and speeds are the scalar loops' to the bit, "
          "in every instruction set") {
  std::mt19937_64 rng(29);
  const Aabb box{Vec3(-50, -120, 10), Vec3(80, 40, 200)};
  const Aabb zero_faced{Vec3(0, -300, -40), Vec3(120, 0, 0)};  // faces at 0: gaps of -0 and +0
  for (const InstructionSet set : supported_instruction_sets()) {
    INFO(std::string(instruction_set_name(set)));
    const certify_kernels::Kernels& loops = certify_kernels::kernels(set);
    std::size_t zero_gaps = 0, positive_gaps = 0;
    for (int trial = 0; trial < 30; ++trial) {
      const Segments s = segments(rng, box, trial % 3 == 0);
      const Segments t = segments(rng, box, trial % 3 == 0);
      // Box gaps, accumulated over two boxes as the bulk pass accumulates them, from values of
      // its own (a loop that overwrote them would fail).
      std::uniform_real_distribution<double> start(0, 2e5);
      std::vector<double> gap2(kLanes), want(kLanes);
      for (std::size_t k = 0; k < kLanes; ++k) gap2[k] = want[k] = start(rng);
      gap2[5] = want[5] = std::numeric_limits<double>::infinity();
      for (const Aabb& b : {box, zero_faced}) {
        loops.box_gaps(s.ends(), kLanes, b, gap2.data());
        for (std::size_t k = 0; k < kLanes; ++k) {
          const double ax = s.row[0][k], ay = s.row[1][k], az = s.row[2][k];
          const double bx = s.row[3][k], by = s.row[4][k], bz = s.row[5][k];
          const double dx = std::max(0.0, std::max(b.lo.x() - std::max(ax, bx), std::min(ax, bx) - b.hi.x()));
          const double dy = std::max(0.0, std::max(b.lo.y() - std::max(ay, by), std::min(ay, by) - b.hi.y()));
          const double dz = std::max(0.0, std::max(b.lo.z() - std::max(az, bz), std::min(az, bz) - b.hi.z()));
          want[k] = std::min(want[k], dx * dx + dy * dy + dz * dz);
          CHECK(same_bits(gap2[k], want[k]));
        }
      }
      for (std::size_t k = 0; k < kLanes; ++k) (want[k] == 0.0 ? zero_gaps : positive_gaps) += 1;
      // The pairs' midpoint bounds, for capsules and for two spheres.
      const bool spheres = trial % 3 == 0;
      const double radii = 17.5;
      std::vector<double> half(kLanes), least(kLanes, 3.0);
      loops.pair_gaps(s.ends(), t.ends(), spheres, radii, kLanes, half.data(), least.data());
      for (std::size_t k = 0; k < kLanes; ++k) {
        double h = 0.0;
        if (spheres) {
          const double dx = (s.row[0][k] + s.row[0][k]) - (t.row[0][k] + t.row[0][k]);
          const double dy = (s.row[1][k] + s.row[1][k]) - (t.row[1][k] + t.row[1][k]);
          const double dz = (s.row[2][k] + s.row[2][k]) - (t.row[2][k] + t.row[2][k]);
          h = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
        } else {
          double d[3], e[3], f[3];
          for (int i = 0; i < 3; ++i) {
            d[i] = (s.row[i][k] + s.row[i + 3][k]) - (t.row[i][k] + t.row[i + 3][k]);
            e[i] = s.row[i + 3][k] - s.row[i][k];
            f[i] = t.row[i + 3][k] - t.row[i][k];
          }
          const double apart = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) -
                               std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) -
                               std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
          h = 0.5 * apart;
        }
        CHECK(same_bits(half[k], h));
        CHECK(same_bits(least[k], std::min(3.0, h - radii)));
      }
    }
    CHECK(zero_gaps > 20);  // both branches of the gap were exercised
    CHECK(positive_gaps > 300);

    // The least of two rows: std::min(least, value), lane by lane; -0 against +0 and a NaN on
    // either side decide which operand a selection keeps.
    {
      std::uniform_real_distribution<double> u(-5, 5);
      std::vector<double> values(kLanes), least(kLanes), want(kLanes);
      for (std::size_t k = 0; k < kLanes; ++k) {
        values[k] = std::round(u(rng));  // ties too
        least[k] = std::round(u(rng));
      }
      values[2] = -0.0;
      least[2] = 0.0;
      values[3] = 0.0;
      least[3] = -0.0;
      values[6] = std::numeric_limits<double>::quiet_NaN();
      least[8] = std::numeric_limits<double>::quiet_NaN();
      values[11] = -std::numeric_limits<double>::infinity();
      least[12] = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k + 2 < kLanes; ++k) want[k] = std::min(least[k], values[k]);
      want[kLanes - 2] = least[kLanes - 2];  // past the count: untouched
      want[kLanes - 1] = least[kLanes - 1];
      values[kLanes - 2] = values[kLanes - 1] = -1e300;
      loops.lower(values.data(), kLanes - 2, least.data());
      for (std::size_t k = 0; k < kLanes; ++k) CHECK(same_bits(least[k], want[k]));
      CHECK(std::bit_cast<std::uint64_t>(least[2]) == std::bit_cast<std::uint64_t>(0.0));
      CHECK(std::bit_cast<std::uint64_t>(least[3]) == std::bit_cast<std::uint64_t>(-0.0));
      CHECK(std::isnan(least[8]));
    }

    // Speeds: joint-ordered sums from 0.0 and their largest; a NaN rate is passed over as
    // std::max(largest, x) passes it over.
    for (const std::size_t entries : {std::size_t{0}, std::size_t{5}, std::size_t{61}, std::size_t{600}}) {
      constexpr std::size_t kJoints = 7;
      std::uniform_real_distribution<double> u(0, 3);
      std::vector<double> rate(kJoints), rows(kJoints * entries), out(entries);
      for (double& r : rate) r = u(rng);
      for (double& r : rows) r = u(rng) * 400;
      for (std::size_t e = 0; e < entries; e += 9) rows[e] = 0.0;  // some speeds 0 at joint 0
      double largest = loops.speeds(rate.data(), kJoints, rows.data(), entries, out.data());
      double want_largest = 0.0;
      for (std::size_t e = 0; e < entries; ++e) {
        double v = 0.0 + rate[0] * rows[e];
        for (std::size_t j = 1; j < kJoints; ++j) v += rate[j] * rows[j * entries + e];
        CHECK(same_bits(out[e], v));
        want_largest = std::max(want_largest, v);
      }
      CHECK(same_bits(largest, want_largest));
      rate[3] = std::numeric_limits<double>::quiet_NaN();
      largest = loops.speeds(rate.data(), kJoints, rows.data(), entries, out.data());
      CHECK(same_bits(largest, 0.0));
    }

    // The tight test: exactly where (before + after) - margin > speed h fails.
    std::uniform_real_distribution<double> g(-1, 30), v(0, 1500);
    std::vector<double> before(61), after(61), speed(61);
    std::vector<std::int64_t> tight(61, 7);
    for (std::size_t e = 0; e < before.size(); ++e) {
      before[e] = g(rng);
      after[e] = g(rng);
      speed[e] = v(rng);
    }
    speed[10] = (before[10] + after[10] - 1e-6) / 0.04;  // on the edge: not clear
    before[3] = std::numeric_limits<double>::quiet_NaN();  // not a number: never clear
    after[7] = std::numeric_limits<double>::infinity();
    speed[12] = std::numeric_limits<double>::infinity();
    const bool any = loops.tight(before.data(), after.data(), speed.data(), 0.04, 1e-6, before.size(), tight.data());
    std::size_t tight_count = 0;
    for (std::size_t e = 0; e < before.size(); ++e) {
      const bool want = !(before[e] + after[e] - 1e-6 > speed[e] * 0.04);
      CHECK(tight[e] == (want ? 1 : 0));
      tight_count += want ? 1 : 0;
    }
    CHECK(any == (tight_count > 0));
    CHECK(tight_count > 5);
    CHECK(tight_count < before.size() - 5);
    std::fill(speed.begin(), speed.end(), 0.0);
    std::fill(before.begin(), before.end(), 1.0);
    const bool want_any = std::any_of(after.begin(), after.end(), [](double a) { return !(1.0 + a - 1e-6 > 0.0); });
    CHECK(loops.tight(before.data(), after.data(), speed.data(), 0.04, 1e-6, before.size(), tight.data()) == want_any);
  }
}

namespace certify_kernels_test {
// The boxes least_box_gaps() computes, counted through a copy of the loops.
std::size_t box_gap_calls = 0;
void (*real_box_gaps)(const Ends&, std::size_t, const Aabb&, double*) = nullptr;
void counting_box_gaps(const Ends& link, std::size_t count, const Aabb& box, double* gap2) {
  ++box_gap_calls;
  real_box_gaps(link, count, box, gap2);
}
}  // namespace certify_kernels_test

TEST_CASE("certification loops: the least box gaps through the tree are the loop's over every box, to the bit") {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> where(-1500, 1500), size(10, 200), step(-15, 15), start(0, 4e5);
  for (const InstructionSet set : supported_instruction_sets()) {
    INFO(std::string(instruction_set_name(set)));
    certify_kernels::Kernels loops = certify_kernels::kernels(set);
    real_box_gaps = loops.box_gaps;
    loops.box_gaps = counting_box_gaps;
    std::size_t calls = 0, plain_calls = 0;
    for (const std::size_t count : {std::size_t{3}, std::size_t{15}, std::size_t{60}, std::size_t{400}}) {
      std::vector<Aabb> boxes(count);
      for (Aabb& b : boxes) {
        b.lo = Vec3(where(rng), where(rng), where(rng));
        b.hi = b.lo + Vec3(size(rng), size(rng), size(rng));
      }
      boxes[count - 1] = boxes[0];  // two boxes alike: a tie
      const ObstacleTree tree(boxes);
      for (int trial = 0; trial < 40; ++trial) {
        CAPTURE(count, trial);
        // A link moving through kLanes samples, as in a block (ends a spheres' point twice in some
        // trials); in every eighth trial the lanes of segments() with its infinities and NaNs.
        Segments s;
        if (trial % 8 == 7) {
          s = segments(rng, boxes[0], false);
        } else {
          for (auto& r : s.row) r.resize(kLanes);
          Vec3 a(where(rng), where(rng), where(rng)), b = a + Vec3(step(rng), step(rng), step(rng)) * 20.0;
          if (trial % 4 == 0) b = a;
          for (std::size_t k = 0; k < kLanes; ++k) {
            for (int i = 0; i < 3; ++i) {
              s.row[i][k] = a[i];
              s.row[i + 3][k] = b[i];
            }
            const Vec3 d(step(rng), step(rng), step(rng));
            a += d;
            b += trial % 4 == 0 ? Vec3::Zero() : Vec3(d + Vec3(step(rng), step(rng), step(rng)) * 0.2);
            if (trial % 4 == 0) b = a;
          }
        }
        // From infinity, as the bulk pass starts, or from values of the caller's own.
        std::vector<double> got(kLanes, std::numeric_limits<double>::infinity());
        if (trial % 3 == 2)
          for (double& v : got) v = start(rng);
        std::vector<double> want = got;
        for (const Aabb& b : boxes) real_box_gaps(s.ends(), kLanes, b, want.data());
        box_gap_calls = 0;
        certify_kernels::least_box_gaps(loops, tree, boxes, s.ends(), kLanes, got.data());
        for (std::size_t k = 0; k < kLanes; ++k) CHECK(same_bits(got[k], want[k]));
        (count >= ObstacleTree::kMinObstacles && trial % 8 != 7 ? calls : plain_calls) += box_gap_calls;
        if (trial % 8 == 7 || count < ObstacleTree::kMinObstacles) CHECK(box_gap_calls == count);
      }
    }
    // Through the tree only a small part of the boxes is computed (60 and 400 boxes, 35 trials each).
    CHECK(calls < (60 + 400) * 35 / 4);
    CHECK(plain_calls > 0);
  }
}
