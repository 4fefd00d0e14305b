#pragma once
// The limits on input values, and why (docs/reliability.md lists them for users). Inside them the
// arithmetic of the problem is valid; outside them an input is refused with exit 2.

#include <cstddef>

namespace sextic {

// Time samples per trajectory. 10,000 samples of a 10 s motion are 1 ms apart, finer than any arm
// moves in a meaningful way; certifying the time between samples is the job of
// `collision_time: continuous`, not of more samples. More only makes every evaluation and the
// written CSVs (arm.csv is ~8 MB at 10,000) proportionally larger.
inline constexpr std::size_t kMaxSamples = 10'000;

// Config and suite files are read whole before parsing; real ones are a few kB. The limit keeps a
// wrong path (a log, /dev/zero) from exhausting memory.
inline constexpr std::size_t kMaxInputBytes = 16u << 20;

// Obstacle centres and sizes, |x| in mm: a workspace of a kilometre holds every real cell, and
// keeps squared distances (~1e12) far from overflow and rounding trouble in double precision.
inline constexpr double kWorkspaceMm = 1e6;

// Joint angles (start, goal, DH offsets and angles), |q| in rad: 1e4 rad is 1,600 turns; beyond
// it sin and cos lose digits and nothing is physical.
inline constexpr double kMaxJointAngle = 1e4;

}  // namespace sextic
