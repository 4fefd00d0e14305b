#pragma once
// Whether this build compiles the instruction-set versions (baseline, AVX2, AVX-512) of the batched
// kinematics and of the families' Bernstein tables; instruction_set() picks one at run time. GCC on
// x86-64 only (target attributes), and not under ASan. With contraction to FMA off (see
// src/CMakeLists.txt) every version computes the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define SEXTIC_VECTOR_VERSIONS 1
#else
#define SEXTIC_VECTOR_VERSIONS 0
#endif

#include "sextic/support/instruction_set.hpp"

// The version of name_baseline / name_avx2 / name_avx512 for the instruction set
// instruction_set() picks, or (SEXTIC_VERSION_FOR) for `set` (only the baseline without vector
// versions).
#if SEXTIC_VECTOR_VERSIONS
#define SEXTIC_PICK_VERSION(name) SEXTIC_VERSION_FOR(::sextic::instruction_set(), name)
#define SEXTIC_VERSION_FOR(set, name) ::sextic::detail::version_for(set, name##_baseline, name##_avx2, name##_avx512)
namespace sextic::detail {
template <class T>
const T& version_for(InstructionSet set, const T& baseline, const T& avx2, const T& avx512) {
  switch (set) {
    case InstructionSet::avx512: return avx512;
    case InstructionSet::avx2: return avx2;
    case InstructionSet::baseline: break;
  }
  return baseline;
}
}  // namespace sextic::detail
#else
#define SEXTIC_PICK_VERSION(name) name##_baseline
#define SEXTIC_VERSION_FOR(set, name) ((void)(set), name##_baseline)
#endif

namespace sextic::detail {
// std::min and std::max by value: the same selections (the second operand when it is strictly
// less, or greater), which GCC turns into vector selects at every width (with
// -fno-trapping-math); through std::min's references it keeps a branch below AVX-512 and leaves
// the loop scalar.
[[gnu::always_inline]] inline double least_of(double a, double b) { return b < a ? b : a; }
[[gnu::always_inline]] inline double most_of(double a, double b) { return a < b ? b : a; }
}  // namespace sextic::detail
