#pragma once
// The pagmo algorithms Sextic offers: each one's options, how it is built and how it is run. The
// back end (pagmo_optimizer.cpp) runs any of them on the problem; chains and bench name them.

#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sextic/optimizers/stop_reason.hpp"
#include "sextic/support/error.hpp"
#include "sextic/support/options.hpp"

namespace sextic::pagmo_catalogue {

// ---------------------------------------------------------------------------------------------
// Algorithms. Each declares its own options once (a settings struct with pagmo's defaults and a
// SettingsTable); `make` builds it for `gen` generations (0 where it has no generations).

enum class Run {
  by_generation,  // gen = 1 repeated, with memory where it has it: splitting changes nothing
  whole,          // its schedule depends on the number of generations (or it keeps no memory of
                  // counters across calls): one evolve, sized to the budget
};

// What an algorithm is built for: its generations, the evaluations left, its seed, and whether
// the problem evaluates batches (pagmo's unconstrain adapter does not).
struct Build {
  unsigned gen = 1;
  std::int64_t budget = 0;
  unsigned seed = 0;
  bool batch = true;
};

struct Algorithm {
  std::string name;
  std::string description;
  std::vector<OptionSpec> specs;
  Run run = Run::by_generation;
  bool takes_constraints = false;
  bool has_tolerances = false;  // ftol / xtol apply
  bool wraps_another = false;   // runs another algorithm of this list (mbh)
  // Why a whole run ends when it ends on its own (Run::whole): its schedule, or its own test.
  StopReason own_stop{StopCause::iteration_limit, "generations"};
  // Whether, with these options, it carries nothing from one generation to the next but its
  // population and its random engine, so that one evolve of many generations is the same run as an
  // evolve per generation (and the evaluator can record the generations).
  std::function<bool(const Options& own)> memoryless = [](const Options&) { return false; };
  // Checks of its options against the common ones (the population), beyond their ranges.
  std::function<void(const Options& own, const Options& common)> check = [](const Options&, const Options&) {};
  // Evaluations per generation for a population of `np` (to size a whole run to the budget).
  std::function<double(std::size_t np)> per_generation = [](std::size_t np) { return static_cast<double>(np); };
  std::function<pagmo::algorithm(const Options& own, const Build& build)> make;
};

// Every algorithm, in the order `sextic list` shows them.
const std::vector<Algorithm>& algorithms();
// The algorithm of that name, or an InputError at `where` naming the known ones.
const Algorithm& find_algorithm(const std::string& name, const SourceLocation& where);
// One evolve of any algorithm of the list, the population moved in and out (pagmo_support.hpp).
pagmo::population evolve(const pagmo::algorithm& algo, pagmo::population& pop);

}  // namespace sextic::pagmo_catalogue
