// The evaluation hot path must not touch the heap: this executable replaces the global operator
// new to count allocations, and evaluates many G with every checker.

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "sextic/backends.hpp"
#include "sextic/problem/trajectory_problem.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Every form of the global operator new and delete, so that no allocation escapes the count and
// every pointer is freed by the function matching the one that made it (AddressSanitizer checks).
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace sextic;

TEST_CASE("fitness() allocates nothing, with the superquadric checkers") {
  for (const char* checker : {"superquadric", "superquadric_conservative"}) {
    Scenario s = paper_scenario();
    s.collision = checker;
    const TrajectoryProblem problem(s);
    std::mt19937_64 rng(2);
    // Points of every kind: the paper's G (feasible), random G within the bounds (mostly
    // colliding) and beyond them (limits broken).
    std::vector<std::vector<double>> points{{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4}};
    for (int i = 0; i < 200; ++i) {
      const double scale = i % 4 == 0 ? 2.0 : 0.15;
      std::vector<double> g(6);
      for (std::size_t j = 0; j < 6; ++j)
        g[j] = std::uniform_real_distribution<double>(scale * problem.lower()[j], scale * problem.upper()[j])(rng);
      points.push_back(g);
    }
    int broken = 0, colliding = 0, feasible = 0;
    for (const auto& g : points) {
      const Evaluation e = problem.evaluate(g);
      broken += !(e.within_velocity_limit && e.within_acceleration_limit);
      colliding += e.within_velocity_limit && e.within_acceleration_limit && e.collision;
      feasible += e.feasible;
    }
    INFO("limits broken " << broken << ", colliding " << colliding << ", feasible " << feasible);
    CHECK(broken > 25);
    CHECK(colliding > 25);
    CHECK(feasible > 5);
    double sum = problem.fitness(points[0]);  // first use: lazily built state, if any
    const long before = g_allocations.load();
    for (const auto& g : points) sum += problem.fitness(g);
    const long allocations = g_allocations.load() - before;
    INFO(checker);
    CHECK(allocations == 0);
    CHECK(sum < 0.0);  // the paper's G counted: the loop really evaluated
  }
}

TEST_CASE("with the fcl checker only FCL's narrow phase allocates") {
  if (!sextic_test::has_backend("fcl")) return;  // a core-only build
  // FCL 0.7 wraps both shapes in new libccd objects for every GJK query (GJKInitializer::
  // createGJKObject); Sextic's side, including the bounding-box rejection and the reused capsule,
  // allocates nothing. So evaluations that never reach the narrow phase allocate nothing.
  Scenario s = paper_scenario();
  s.collision = "fcl";
  const TrajectoryProblem problem(s);
  const std::vector<double> over_limit{0.0, 12e-5, 0.0, 0.0, 0.0, 0.0};
  const std::vector<double> no_obstacle_near{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  Scenario far = s;
  far.obstacles = {Box{Vec3(5000, 5000, 5000), Vec3(100, 100, 100), Mat3::Identity()}};
  const TrajectoryProblem far_problem(far);
  double sum = problem.fitness(over_limit) + far_problem.fitness(no_obstacle_near);
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) sum += problem.fitness(over_limit) + far_problem.fitness(no_obstacle_near);
  CHECK(g_allocations.load() - before == 0);
  CHECK(sum < 0.0);
}

TEST_CASE("the counter sees allocations") {
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  CHECK(g_allocations.load() - before == 2);
  delete v;
}

int main(int argc, char** argv) {
  sextic::register_backends();
  return Catch::Session().run(argc, argv);
}
