#pragma once
// Whether this build compiles the instruction-set versions (baseline, AVX2, AVX-512) of the batched
// kinematics and of the families' Bernstein tables; kinematics_path() picks one at run time. GCC on
// x86-64 only (target attributes), and not under ASan. With contraction to FMA off (see
// src/CMakeLists.txt) every version computes the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define SEXTIC_VECTOR_VERSIONS 1
#else
#define SEXTIC_VECTOR_VERSIONS 0
#endif
