#pragma once
// The trajectory families (docs/problem.md, "Trajectory families") in one table, which the config
// reader, the JSON writer, the benchmarks and Python read: each family's name (trajectory.type),
// the key and the largest value of its count, and whether its duration may be free. A new family
// is a row here and its parameterization (sextic/problem/parameterization.hpp, make_parameterization).

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace sextic {

enum class FamilyKind { sextic, polynomial, bspline };

// A scenario's family: the paper's sextic, or a richer one with `coefficients` free values per
// joint (free_coefficients of the polynomial, control_points of the B-spline).
struct TrajectoryFamily {
  FamilyKind kind = FamilyKind::sextic;
  std::size_t coefficients = 1;
};

struct FamilyInfo {
  FamilyKind kind;
  std::string_view name;       // trajectory.type
  std::string_view count_key;  // the count's field under trajectory:, empty when it has none (the sextic)
  std::size_t max_count;       // the largest count the family's exact maxima are built for
  bool free_duration;          // whether T may be a decision variable (motion.duration: [min, max])
};

// Every family, in the order docs/config.md lists them.
std::span<const FamilyInfo> trajectory_families();
const FamilyInfo& family_info(FamilyKind kind);
// The family called `name`, or nullptr.
const FamilyInfo* find_family(std::string_view name);
// "sextic, polynomial, bspline": for messages.
std::string family_names();

}  // namespace sextic
