// C++ reference timings for scripts/python_perf.py: the loops the Python calls stand for, timed
// in C++ on the same problem and the same points, so the script can say what the binding costs.

#include <chrono>
#include <ctime>
#include <utility>

#include "common.hpp"

namespace sextic::python {
namespace {

volatile double g_sink = 0.0;

// Wall and CPU time (of the whole process, every thread) of one pass: on a shared machine the CPU
// time is what the work costs, whatever else runs.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  static double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  std::pair<double, double> seconds(double divisor = 1.0) const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count() / divisor,
            (cpu_seconds() - cpu) / divisor};
  }
};

// (wall, CPU) seconds of each of `repeat` passes of fitness over every row, on a pool of
// `threads`, as Problem.fitness_batch evaluates them.
std::vector<std::pair<double, double>> time_batch(const ProblemHandle& h, const DoubleArray& points,
                                                  std::int64_t threads, int repeat) {
  const std::size_t n = h.problem->dimension();
  if (points.ndim() != 2 || static_cast<std::size_t>(points.shape(1)) != n) throw py::value_error("points: (N, n)");
  const std::size_t count = static_cast<std::size_t>(points.shape(0));
  const double* x = points.data();
  std::vector<double> fitness(count);
  std::vector<std::pair<double, double>> seconds;
  const std::size_t pool_threads = thread_count(threads);
  py::gil_scoped_release release;
  PoolLease lease(pool_threads);
  const TrajectoryProblem& problem = *h.problem;
  for (int r = 0; r < repeat; ++r) {
    const Stopwatch watch;
    lease.pool().parallel_for(count, [&](std::size_t i) { fitness[i] = problem.fitness({x + i * n, n}); });
    seconds.push_back(watch.seconds());
  }
  return seconds;
}

// (wall, CPU) seconds per call of fitness(g), averaged over `calls` calls, for each of `repeat`
// passes.
std::vector<std::pair<double, double>> time_calls(const ProblemHandle& h, const DoubleArray& g, int calls, int repeat) {
  const auto x = as_vector(g, h.problem->dimension(), "g");
  std::vector<std::pair<double, double>> seconds;
  double sink = 0.0;
  py::gil_scoped_release release;
  for (int r = 0; r < repeat; ++r) {
    const Stopwatch watch;
    for (int i = 0; i < calls; ++i) sink += h.problem->fitness(x);
    seconds.push_back(watch.seconds(calls));
  }
  g_sink = sink;  // keeps the calls from being optimized away
  return seconds;
}

}  // namespace

void bind_benchmark(py::module_& m) {
  py::module_ b = m.def_submodule("_benchmark", "C++ reference timings for scripts/python_perf.py");
  b.def("time_batch", &time_batch, py::arg("problem"), py::arg("points"), py::arg("threads"), py::arg("repeat"));
  b.def("time_calls", &time_calls, py::arg("problem"), py::arg("g"), py::arg("calls"), py::arg("repeat"));
}

}  // namespace sextic::python
