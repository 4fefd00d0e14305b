#pragma once
// Which instruction-set version of the vector code runs: the batched kinematics, the trajectory
// families' Bernstein tables, the superquadric's candidate test, the self-collision prefilter and the
// spheres' loops (src/collision/sphere_kernels.hpp) are each compiled for x86-64, AVX2 and AVX-512
// (src/support/vector_versions.hpp). Every version
// computes the same bits (no FMA contraction, see src/CMakeLists.txt); the choice only changes the
// speed.
//
// By default the widest version the CPU supports runs. The environment variable
// SEXTIC_INSTRUCTION_SET=baseline|avx2|avx512, read once at the first use, forces one (to compare
// them, or to reproduce a run of another machine exactly as it ran); SEXTIC_KINEMATICS, its name
// before it chose more than the kinematics, is read when it is not set.

#include <string_view>
#include <vector>

namespace sextic {

enum class InstructionSet { baseline, avx2, avx512 };

// "baseline" (x86-64), "avx2" (x86-64-v3: AVX2, FMA, BMI2), "avx512" (x86-64-v4: AVX-512 F/BW/CD/DQ/VL).
std::string_view instruction_set_name(InstructionSet set);

// The versions this build has and this CPU can run, narrowest first.
std::vector<InstructionSet> supported_instruction_sets();

// The version in use. Throws InputError (field: the variable) when the variable names an unknown or
// unsupported version; the next call tries again.
InstructionSet instruction_set();

// The environment variable that forces the version ("SEXTIC_INSTRUCTION_SET" or
// "SEXTIC_KINEMATICS"), or empty when neither is set.
std::string_view instruction_set_variable();

}  // namespace sextic
