// Measures how often the collision checkers agree on random segments against random boxes
// (half axis-aligned, half in random orientations), the table in docs/collision.md:
//   build/bin/sextic-agreement [TRIALS] [SEED]

#include <array>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "sextic/backends.hpp"
#include "sextic/collision/fcl_checker.hpp"
#include "sextic/collision/superquadric.hpp"

int main(int argc, char** argv) {
  sextic::register_backends();
  using namespace sextic;
  const int trials = argc > 1 ? std::atoi(argv[1]) : 100000;
  const unsigned long seed = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), side(50.0, 400.0), angle(-std::numbers::pi, std::numbers::pi);
  long hit = 0, miss = 0, fcl_only = 0, sq_only = 0, cons_extra = 0, cons_missed = 0, grazing = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Box box;
    box.center = Vec3(unit(rng), unit(rng), unit(rng)) * 100.0;
    box.size = Vec3(side(rng), side(rng), side(rng));
    box.rotation = trial % 2 ? rotation_from_rpy(angle(rng), angle(rng), angle(rng)) : Mat3::Identity();
    const World world{{box}, 0.0};
    const SuperquadricChecker sq(world, false), conservative(world, true);
    const FclChecker fcl(world);
    const std::array<Vec3, 2> seg{box.center + Vec3(unit(rng), unit(rng), unit(rng)) * 300.0,
                                  box.center + Vec3(unit(rng), unit(rng), unit(rng)) * 300.0};
    if (std::abs(segment_signed_distance(box, seg[0], seg[1], 1e-9)) < 1e-3) {
      ++grazing;
      continue;
    }
    const bool f = fcl.in_collision(seg), s = sq.in_collision(seg), c = conservative.in_collision(seg);
    if (f && s)
      ++hit;
    else if (!f && !s)
      ++miss;
    else if (f)
      ++fcl_only;
    else
      ++sq_only;
    if (c && !f) ++cons_extra;
    if (f && !c) ++cons_missed;
  }
  const double n = static_cast<double>(trials - grazing);
  const auto pct = [n](long count) { return 100.0 * static_cast<double>(count) / n; };
  std::printf(
      "| segments | both hit | both miss | FCL only (edge/corner) | superquadric only | conservative extra | "
      "conservative missed |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::printf("| %ld | %ld (%.2f%%) | %ld (%.2f%%) | %ld (%.2f%%) | %ld | %ld (%.2f%%) | %ld |\n", static_cast<long>(n),
              hit, pct(hit), miss, pct(miss), fcl_only, pct(fcl_only), sq_only, cons_extra, pct(cons_extra),
              cons_missed);
  return 0;
}
