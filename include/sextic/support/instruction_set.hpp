#pragma once
// Which instruction-set version of the batched kinematics runs. Every version computes the same
// bits (no FMA contraction, see src/CMakeLists.txt); the choice only changes the speed.
//
// By default the widest version the CPU supports runs. The environment variable
// SEXTIC_KINEMATICS=baseline|avx2|avx512, read once at the first use, forces one (to compare them,
// or to reproduce a run of another machine exactly as it ran).

#include <string_view>
#include <vector>

namespace sextic {

enum class KinematicsPath { baseline, avx2, avx512 };

// "baseline" (x86-64), "avx2" (x86-64-v3: AVX2, FMA, BMI2), "avx512" (x86-64-v4: AVX-512 F/BW/CD/DQ/VL).
std::string_view kinematics_path_name(KinematicsPath path);

// The versions this build has and this CPU can run, narrowest first.
std::vector<KinematicsPath> supported_kinematics_paths();

// The version in use. Throws InputError (field SEXTIC_KINEMATICS) when the variable names an
// unknown or unsupported version; the next call tries again.
KinematicsPath kinematics_path();

}  // namespace sextic
