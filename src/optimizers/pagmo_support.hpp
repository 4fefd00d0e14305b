#pragma once
// Pieces the single- and multi-objective pagmo back ends share.

#include <cstdint>
#include <exception>
#include <string>
#include <utility>

#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>

namespace sextic::detail {

// Thrown from an evaluation once the budget is spent: it ends pagmo's evolve, whose population
// state is then of no use.
struct BudgetSpent {};

// splitmix64: independent 32-bit seeds for pagmo's generators, all from the run's seed.
inline std::uint32_t derive_seed(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<std::uint32_t>((z ^ (z >> 31)) >> 32);
}

// pagmo::algorithm::evolve takes the population by const reference and every pagmo algorithm takes
// it by value, so each call copies the population with its problem (once per generation when a run
// goes generation by generation). Handing the population straight to the algorithm, when it is one
// of `Uda...`, moves it in instead: the same evolve, without the copy. `pop` is left moved from.
template <class Uda, class... Rest>
pagmo::population evolve_moving(const pagmo::algorithm& algorithm, pagmo::population& pop) {
  if (const Uda* uda = algorithm.extract<Uda>()) return uda->evolve(std::move(pop));
  if constexpr (sizeof...(Rest) > 0)
    return evolve_moving<Rest...>(algorithm, pop);
  else
    return algorithm.evolve(pop);
}

// pagmo's settings are unsigned where Sextic's options are 64-bit integers (checked in range).
inline unsigned u32(std::int64_t v) { return static_cast<unsigned>(v); }

// pagmo's messages carry its source location on the lines before "what: ".
inline std::string pagmo_message(const std::exception& e) {
  std::string m = e.what();
  if (const auto at = m.find("what: "); at != std::string::npos) m = m.substr(at + 6);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  return m;
}

}  // namespace sextic::detail
