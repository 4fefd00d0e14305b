#pragma once
// The optional back ends (NLopt, Ipopt, FCL) are libraries of their own, so the core links none of
// them. register_backends() puts the ones this build has into the optimizer and checker registries;
// a program that looks solvers or checkers up by name calls it once at start. Link sextic::backends.

#include <string>
#include <vector>

namespace sextic {

// Idempotent and thread-safe.
void register_backends();

// The back ends built in: any of "nlopt", "ipopt", "pagmo", "fcl", "ompl", "urdf".
std::vector<std::string> built_backends();

}  // namespace sextic
