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
// instruction_set() picks (only the baseline without vector versions).
#if SEXTIC_VECTOR_VERSIONS
#define SEXTIC_PICK_VERSION(name) ::sextic::detail::pick_version(name##_baseline, name##_avx2, name##_avx512)
namespace sextic::detail {
template <class F>
F pick_version(F baseline, F avx2, F avx512) {
  switch (instruction_set()) {
    case InstructionSet::avx512: return avx512;
    case InstructionSet::avx2: return avx2;
    case InstructionSet::baseline: break;
  }
  return baseline;
}
}  // namespace sextic::detail
#else
#define SEXTIC_PICK_VERSION(name) name##_baseline
#endif
