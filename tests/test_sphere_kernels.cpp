// The spheres' vector loops (src/collision/sphere_kernels.hpp) against the scalar functions they
// stand for, in every instruction set this machine runs: distances to the bit, filters that never
// drop a sphere or a pair that touches; and the self-collision checker that uses them against brute
// force over every pair.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "collision/sphere_kernels.hpp"
#include "sextic/collision/checker.hpp"
#include "sextic/collision/self_collision.hpp"
#include "sextic/model/obstacle.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/support/instruction_set.hpp"

using namespace sextic;
using sphere_kernels::Kernels;

namespace {

constexpr std::size_t kCount = 61;  // not a multiple of any vector width: the loops' tails run too

std::vector<Obstacle> shapes(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-3, 3), size(20, 300), c(-200, 200);
  std::vector<Obstacle> out;
  for (int i = 0; i < 12; ++i) {
    const Vec3 center(c(rng), c(rng), c(rng));
    const Mat3 rotation = rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    switch (i % 3) {
      case 0: out.push_back(Box{center, Vec3(size(rng), size(rng), size(rng)), rotation}); break;
      case 1: out.push_back(Sphere{center, 0.5 * size(rng)}); break;
      default: out.push_back(Cylinder{center, 0.5 * size(rng), size(rng), rotation}); break;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("sphere loops: each distance is signed_distance's to the bit, in every instruction set") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-450, 450), radius(0, 80);
  const std::vector<Obstacle> obstacles = shapes(rng);
  for (const InstructionSet set : supported_instruction_sets()) {
    INFO(std::string(instruction_set_name(set)));
    const Kernels& kernels = sphere_kernels::kernels(set);
    std::size_t inside = 0;
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<double> x(kCount), y(kCount), z(kCount), r(kCount);
      for (std::size_t k = 0; k < kCount; ++k) {
        x[k] = coordinate(rng);
        y[k] = coordinate(rng);
        z[k] = coordinate(rng);
        r[k] = radius(rng);
      }
      std::vector<double> least(kCount, std::numeric_limits<double>::infinity());
      for (const Obstacle& o : obstacles) {
        const sphere_kernels::ShapeForm form = sphere_kernels::shape_form(o);
        std::vector<double> one(kCount, std::numeric_limits<double>::infinity());
        kernels.lower_distance(x.data(), y.data(), z.data(), r.data(), kCount, form, one.data());
        for (std::size_t k = 0; k < kCount; ++k) {
          const double expected = signed_distance(o, Vec3(x[k], y[k], z[k])) - r[k];
          REQUIRE(one[k] == expected);  // to the bit (both are finite)
          least[k] = std::min(least[k], expected);
          inside += expected < 0.0 ? 1 : 0;
        }
      }
      std::vector<double> all(kCount, std::numeric_limits<double>::infinity());
      for (const Obstacle& o : obstacles)
        kernels.lower_distance(x.data(), y.data(), z.data(), r.data(), kCount, sphere_kernels::shape_form(o),
                               all.data());
      CHECK(all == least);
    }
    CHECK(inside > 200);  // inside and outside shapes alike
  }
}

TEST_CASE("sphere loops: the box and pair filters keep everything that can touch, and refuse non-finite centres") {
  for (const InstructionSet set : supported_instruction_sets()) {
    INFO(std::string(instruction_set_name(set)));
    const Kernels& kernels = sphere_kernels::kernels(set);
    std::mt19937_64 rng(12);  // the same data for every instruction set
    std::uniform_real_distribution<double> coordinate(-300, 300), radius(0, 60);
    // Arm points, three packed coordinates each; spheres at every point; one of them inside the box
    // below.
    std::vector<double> arm(3 * kCount);
    for (double& v : arm) v = coordinate(rng);
    arm[3 * 5] = 10.0, arm[3 * 5 + 1] = 15.0, arm[3 * 5 + 2] = -95.0;
    std::vector<std::uint32_t> point(kCount);
    for (std::size_t k = 0; k < kCount; ++k) point[k] = static_cast<std::uint32_t>((7 * k) % kCount);
    std::vector<double> x(kCount), y(kCount), z(kCount);
    REQUIRE(kernels.gather(arm.data(), point.data(), kCount, x.data(), y.data(), z.data()));
    for (std::size_t k = 0; k < kCount; ++k) {
      CHECK(x[k] == arm[3 * point[k]]);
      CHECK(z[k] == arm[3 * point[k] + 2]);
    }
    const Aabb box{Vec3(-100, -50, -200), Vec3(120, 80, 10)};
    std::vector<std::int64_t> near(kCount);
    const bool any = kernels.in_box(x.data(), y.data(), z.data(), kCount, box, near.data());
    bool expected_any = false;
    for (std::size_t k = 0; k < kCount; ++k) {
      const Vec3 c(x[k], y[k], z[k]);
      const bool in = (c.array() >= box.lo.array()).all() && (c.array() <= box.hi.array()).all();
      CHECK(near[k] == (in ? 1 : 0));
      expected_any = expected_any || in;
    }
    CHECK(any == expected_any);
    CHECK(expected_any);
    // A row of pairs, sphere 0 against the gathered centres: every pair whose exact distance is
    // within its reach is kept; far ones are dropped.
    const double first[3] = {x[0], y[0], z[0]};
    std::vector<double> reach(kCount);
    std::size_t kept = 0, touching = 0;
    auto distance = [&](std::size_t k) {
      const Vec3 p(first[0], first[1], first[2]), q(x[k], y[k], z[k]);
      return segment_pair_distance(p, p, q, q).distance;
    };
    // Half the pairs exactly at their reach, the hardest case for a filter.
    for (std::size_t k = 0; k < kCount; ++k) reach[k] = k % 2 ? distance(k) : radius(rng) * 4;
    REQUIRE(kernels.row_within(first, x.data(), y.data(), z.data(), reach.data(), kCount, near.data()));
    for (std::size_t k = 0; k < kCount; ++k) {
      const double d = distance(k);
      if (d <= reach[k]) {
        ++touching;
        CHECK(near[k] == 1);
      }
      if (d > reach[k] + 1e-3) CHECK(near[k] == 0);
      kept += near[k] == 1 ? 1 : 0;
    }
    CHECK(touching >= kCount / 2);
    CHECK(kept < kCount);
    // Rows: one sphere against spheres side by side; the gaps to the bit, the filter keeping every
    // touching pair, and a NaN pair.
    const double centre[4] = {x[0], y[0], z[0], 30.0};
    std::vector<double> r(kCount), row_gap(kCount);
    std::vector<double> radii(kCount);
    for (std::size_t k = 0; k < kCount; ++k) {
      r[k] = 100.0 + radius(rng) * 3;
      radii[k] = centre[3] + r[k];
    }
    kernels.row_gaps(centre, x.data(), y.data(), z.data(), r.data(), kCount, row_gap.data());
    REQUIRE(kernels.row_within(centre, x.data(), y.data(), z.data(), radii.data(), kCount, near.data()));
    std::size_t row_touching = 0, row_kept = 0;
    for (std::size_t k = 0; k < kCount; ++k) {
      const Vec3 c(centre[0], centre[1], centre[2]), q(x[k], y[k], z[k]);
      const double expected = segment_pair_distance(c, c, q, q).distance - centre[3] - r[k];
      REQUIRE(row_gap[k] == expected);
      if (expected <= 0.0) {
        ++row_touching;
        CHECK(near[k] == 1);
      }
      if (expected > 1e-3) CHECK(near[k] == 0);
      row_kept += near[k] == 1 ? 1 : 0;
    }
    CHECK(row_touching >= 2);
    CHECK(row_kept < kCount);
    std::vector<double> x_nan = x;
    x_nan[kCount - 1] = std::numeric_limits<double>::quiet_NaN();
    kernels.row_within(centre, x_nan.data(), y.data(), z.data(), radii.data(), kCount, near.data());
    CHECK(near[kCount - 1] == 1);  // kept: the exact test decides
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      std::vector<double> spoiled = arm;
      spoiled[3 * point[kCount - 1] + 1] = bad;  // the last sphere: the loop's tail
      CHECK_FALSE(kernels.gather(spoiled.data(), point.data(), kCount, x.data(), y.data(), z.data()));
    }
  }
}

TEST_CASE("self-collision between spheres: contact is clearance <= 0, and the step is every pair's, as by brute force") {
  // Spheres on five links, every pair of spheres on two different links tested (their pairs in
  // blocks by link, filtered by the vector loops), beside a capsule's pairs; one obstacle, far
  // enough that its time leaves each pair a reach of tens to hundreds of mm, so that the filters keep
  // some pairs and drop others. Each link's spheres side by side (rows of pairs, as a spherized
  // URDF's are) or interleaved (one pair a row: the pairs' own loop).
  const bool side_by_side = GENERATE(true, false);
  INFO("side by side: " << side_by_side);
  World world{{Sphere{Vec3(2000, 2000, 2000), 10}}, 0.0};
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coordinate(-250, 250), radius(5, 45);
  constexpr std::size_t kSpheres = 30;
  for (std::size_t k = 0; k < kSpheres; ++k)
    world.capsules.push_back({k, k, radius(rng), "link" + std::to_string(side_by_side ? k / 6 : k % 5)});
  world.capsules.push_back({kSpheres, kSpheres + 1, 20.0, "link0"});
  for (std::size_t i = 0; i < world.capsules.size(); ++i)
    for (std::size_t j = i + 1; j < world.capsules.size(); ++j)
      if (world.capsules[i].link != world.capsules[j].link) world.self_pairs.push_back({i, j});
  const auto checker = make_checker("superquadric", world);
  const auto* self = dynamic_cast<const SelfCollisionChecker*>(checker.get());
  REQUIRE(self);
  int hits = 0, frees = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> arm(kSpheres + 2);
    // Spread out in most trials, so that some poses are free of contact.
    const double spread = trial % 3 ? 4.0 : 1.0;
    for (Vec3& p : arm) p = spread * Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
    const bool hit = checker->in_collision(arm);
    const PoseClearance least = self->self_clearance(arm);
    REQUIRE(hit == (least.clearance <= 0.0));
    // The least gap by brute force, the first of equals kept, as the pairs are listed.
    PoseClearance brute;
    for (const CapsulePair& pair : world.self_pairs) {
      const LinkCapsule& a = world.capsules[pair[0]];
      const LinkCapsule& b = world.capsules[pair[1]];
      const double d = segment_pair_distance(arm[a.a], arm[a.b], arm[b.a], arm[b.b]).distance - a.radius - b.radius;
      if (d < brute.clearance) brute = {d, static_cast<int>(pair[0]), -1, static_cast<int>(pair[1])};
    }
    CHECK(least.clearance == brute.clearance);
    CHECK(least.link == brute.link);
    CHECK(least.other_link == brute.other_link);
    // Below a cutoff (deep, shallow, around the least gap itself, far): the same pair and gap
    // wherever the least is below it, else nothing below it.
    for (const double cutoff : {-60.0, -5.0, 0.0, brute.clearance, std::nextafter(brute.clearance, 1e9),
                                brute.clearance + 3.0, 40.0, 400.0}) {
      const PoseClearance below = self->self_clearance_below(arm, cutoff);
      INFO("cutoff " << cutoff << ", least " << brute.clearance);
      if (brute.clearance < cutoff) {
        CHECK(below.clearance == brute.clearance);
        CHECK(below.link == brute.link);
        CHECK(below.other_link == brute.other_link);
      } else {
        CHECK(below.clearance >= cutoff);
      }
    }
    (hit ? hits : frees) += 1;
    std::vector<double> rates(world.self_pairs.size());
    for (double& r : rates) r = 50.0 + 400.0 * std::abs(coordinate(rng)) / 250.0;
    if (trial % 4 == 0) rates[trial % rates.size()] = 0.0;  // two links moving as one body
    const LinkSpeeds speeds{{}, rates, 5000.0};
    double expected = self->inner().time_lower_bound(arm, speeds);
    for (std::size_t p = 0; p < world.self_pairs.size(); ++p) {
      if (!(rates[p] > 0.0)) continue;
      const LinkCapsule& a = world.capsules[world.self_pairs[p][0]];
      const LinkCapsule& b = world.capsules[world.self_pairs[p][1]];
      const double gap =
          segment_pair_distance(arm[a.a], arm[a.b], arm[b.a], arm[b.b]).distance - a.radius - b.radius - 1e-6;
      expected = std::min(expected, time_to_cover(gap, rates[p]));
    }
    CHECK(checker->time_lower_bound(arm, speeds) == expected);
  }
  CHECK(hits > 30);
  CHECK(frees > 30);
}

TEST_CASE("self-collision between spheres: of equal least gaps, the first pair in pair order") {
  // Pairs 1 and 3 share a block (links a and b), pair 2 has its own (links c and d), so the blocks
  // visit pair 3 before pair 2. Pairs 2 and 3 have the same least gap (centres 100 mm apart, radii
  // 10: 80 mm exactly); the answer is pair 2, as a scan of the pairs in their order gives it. Pair
  // 0's gap is not a number (a centre that is not), which the scan never took.
  World world{{Sphere{Vec3(5000, 5000, 5000), 10}}, 0.0};
  world.capsules = {{0, 0, 10.0, "a"}, {1, 1, 10.0, "b"}, {2, 2, 10.0, "c"},
                    {3, 3, 10.0, "d"}, {4, 4, 10.0, "a"}, {5, 5, 10.0, "e"}};
  world.self_pairs = {{5, 0}, {0, 1}, {2, 3}, {4, 1}};
  const auto checker = make_checker("superquadric", world);
  const auto* self = dynamic_cast<const SelfCollisionChecker*>(checker.get());
  REQUIRE(self);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> arm{Vec3(0, 0, 0),   Vec3(300, 0, 0), Vec3(0, 500, 0),
                              Vec3(0, 600, 0), Vec3(200, 0, 0), Vec3(nan, 0, 0)};
  for (const double cutoff : {std::numeric_limits<double>::infinity(), 100.0, 80.5}) {
    const PoseClearance least = self->self_clearance_below(arm, cutoff);
    CHECK(least.clearance == 80.0);
    CHECK(least.link == 2);
    CHECK(least.other_link == 3);
  }
  CHECK(self->self_clearance_below(arm, 80.0).clearance >= 80.0);  // nothing below the cutoff
}

TEST_CASE("two spheres' midpoint bound is their distance to the bit, as certification's bulk test takes it") {
  // Certification computes, for a pair of spheres at a and b, half of |(a + a) - (b + b)| and uses it
  // as their exact distance (segment_pair_distance's for two points): doubling commutes with rounding.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared = 0;
  for (const double scale : {1e-3, 1.0, 350.0, 1e5}) {
    for (int trial = 0; trial < 20000; ++trial) {
      const Vec3 a = scale * Vec3(unit(rng), unit(rng), unit(rng));
      // Close pairs too: b a hair away from a.
      const Vec3 b = trial % 2 ? Vec3(scale * Vec3(unit(rng), unit(rng), unit(rng))) : Vec3(a + 1e-9 * scale * Vec3(unit(rng), 0, 0));
      const double dx = (a.x() + a.x()) - (b.x() + b.x()), dy = (a.y() + a.y()) - (b.y() + b.y()),
                   dz = (a.z() + a.z()) - (b.z() + b.z());
      REQUIRE(0.5 * std::sqrt(dx * dx + dy * dy + dz * dz) == segment_pair_distance(a, a, b, b).distance);
      REQUIRE(segment_pair_distance_lower_bound(a, a, b, b) == segment_pair_distance(a, a, b, b).distance);
      ++compared;
    }
  }
  CHECK(compared == 80000);
}

TEST_CASE("sphere sets: remembered distances are reused only by a set of the same spheres and obstacles") {
  // A report asks for the spheres' distances at one pose through its checker and its problem, each
  // with a set of its own: the second takes the first's values, when the sets are the same to the
  // bit. A set that differs in one obstacle, one radius or one sphere's centre point computes its own.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> coordinate(-450, 450), radius(1, 80);
  const std::vector<Obstacle> obstacles = shapes(rng);
  std::vector<LinkCapsule> capsules;
  std::vector<Vec3> arm;
  for (std::size_t k = 0; k < kCount; ++k) {
    arm.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    capsules.push_back({k, k, radius(rng), "sphere " + std::to_string(k)});
  }
  capsules.push_back({0, 1, 5.0, "a capsule, not a sphere"});
  const sphere_kernels::SphereSet first(capsules, obstacles), same(capsules, obstacles), copy = first;
  std::vector<Obstacle> nudged = obstacles;
  std::get<Box>(nudged[0]).center.x() = std::nextafter(std::get<Box>(nudged[0]).center.x(), 1e9);
  std::vector<Obstacle> moved = obstacles;
  std::get<Box>(moved[0]).center.x() += 1.0;
  std::vector<LinkCapsule> wider = capsules, shifted = capsules;
  wider[7].radius = std::nextafter(wider[7].radius, 1e9);
  shifted[7].a = shifted[7].b = 8;
  const sphere_kernels::SphereSet one_ulp(capsules, nudged), other(capsules, moved), wider_set(wider, obstacles),
      shifted_set(shifted, obstacles);
  REQUIRE(first.point.size() == kCount);
  CHECK(first.same_as(same));
  CHECK(same.same_as(first));
  CHECK(copy.serial == first.serial);
  CHECK(same.serial != first.serial);
  CHECK_FALSE(first.same_as(one_ulp));
  CHECK_FALSE(first.same_as(other));
  CHECK_FALSE(first.same_as(wider_set));
  CHECK_FALSE(first.same_as(shifted_set));

  sphere_kernels::Centres c;
  REQUIRE(c.gather(arm, first.point));
  auto distances = [&](const sphere_kernels::SphereSet& set, bool reusing, bool remember) {
    std::vector<double> out(set.point.size());
    if (reusing)
      set.least_reusing(c, out.data(), remember);
    else
      set.least(c, out.data());
    return out;
  };
  const std::vector<double> expected = distances(first, false, false);
  // Reused: no distances computed; computed: one computation, and the set's own values.
  auto reused = [&](const sphere_kernels::SphereSet& set, bool remember, const std::vector<double>& values) {
    const std::uint64_t before = sphere_kernels::SphereSet::computed_on_this_thread();
    const bool same_values = distances(set, true, remember) == values;
    return same_values && sphere_kernels::SphereSet::computed_on_this_thread() == before;
  };
  auto computed = [&](const sphere_kernels::SphereSet& set, bool remember) {
    const std::vector<double> own = distances(set, false, false);
    const std::uint64_t before = sphere_kernels::SphereSet::computed_on_this_thread();
    const bool same_values = distances(set, true, remember) == own;
    return same_values && sphere_kernels::SphereSet::computed_on_this_thread() == before + 1;
  };
  CHECK(computed(first, true));  // and remembered
  CHECK(reused(first, false, expected));
  CHECK(reused(same, false, expected));  // compared in full, then known to be the same
  CHECK(reused(copy, false, expected));
  CHECK(reused(same, false, expected));
  // A set that differs computes its own: the moved box changes some sphere's distance.
  REQUIRE(distances(other, false, false) != expected);
  CHECK(computed(other, false));
  CHECK(computed(wider_set, false));
  CHECK(computed(one_ulp, false));
  CHECK(reused(first, false, expected));  // still remembered
  // Another set remembers at the same centres: `same`, known to be the same as `first` until then,
  // now computes its own.
  CHECK(computed(other, true));
  CHECK(computed(same, false));
  // Sets the constructor did not fill (serial 0) are compared in full, whatever their serials say.
  sphere_kernels::SphereSet by_hand = first, other_by_hand = other;
  by_hand.serial = other_by_hand.serial = 0;
  CHECK(computed(by_hand, true));
  CHECK(computed(other_by_hand, false));
  CHECK(reused(first, false, expected));
}
