#pragma once
// Pieces shared by the binding files of the `sextic` Python module.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sextic/optimizers/run.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic::python {

namespace py = pybind11;

// A C-contiguous float64 array, converted from any array-like (lists, other dtypes) when needed.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// JSON values to Python objects (null -> None) and back (dicts, lists, tuples, numbers, NumPy
// scalars and arrays, strings, booleans, None).
py::object to_python(const nlohmann::json& value);
nlohmann::json to_json_value(py::handle value);

// A vector of `expected` values from a 1-D array-like; ValueError naming `what` otherwise.
std::span<const double> as_vector(const DoubleArray& array, std::size_t expected, const char* what);
py::array_t<double> to_array(std::span<const double> values);

// An option's value as the text a config file would hold, for Options::resolve: floats by their
// shortest round-trip form, so the value parsed back is the same double.
std::string option_text(py::handle value);
RawOptions raw_options(const py::object& options);
py::object to_python(const OptionValue& value);
py::list describe_options(const std::vector<OptionSpec>& specs);

// A `threads` argument: 0 (one per core) or 1 to ThreadPool::kMaxThreads; ValueError otherwise (a
// plain int in the signature, so a negative count gets this message, not pybind11's list of types).
std::size_t thread_count(std::int64_t threads);

// The trajectory problem as Python sees it: shared, so that results and objectives built from it
// keep it alive.
struct ProblemHandle {
  std::shared_ptr<const TrajectoryProblem> problem;
  std::string config_path;  // empty unless loaded from a file
};

// Thread pools shared by calls that evaluate batches: a call leases the pool of its size, or a
// fresh one when another thread holds it (ThreadPool::parallel_for is not re-entrant).
class PoolLease {
 public:
  explicit PoolLease(std::size_t threads);
  ~PoolLease();
  PoolLease(const PoolLease&) = delete;
  PoolLease& operator=(const PoolLease&) = delete;
  ThreadPool& pool() noexcept { return *pool_; }
  struct Slot;

 private:
  Slot* slot_ = nullptr;             // the shared pool, locked; or
  std::unique_ptr<ThreadPool> own_;  // a pool of this call's own
  ThreadPool* pool_ = nullptr;
};

// Scenarios given as a dict carry this file name; their errors carry no line (there is no text).
inline constexpr const char* kDictSource = "<dict>";

// A KeyboardInterrupt raised inside a Python solver's minimize: kept (under the GIL) while the
// C++ side unwinds as RunInterrupted, and raised again by plan or bench.run when they return.
// Empty when there is none; take_pending_interrupt() empties it.
// `stop`, when set, is raised too, so that a bench ends its other running runs as interrupted, as
// Ctrl-C does on the command line (bench.run sets it for its run; under the GIL).
void set_pending_interrupt(py::error_already_set&& error);
std::optional<py::error_already_set> take_pending_interrupt();
void set_interrupt_stop(std::atomic<bool>* stop);

void bind_problem(py::module_& m);
void bind_solvers(py::module_& m);
void bind_bench(py::module_& m);
void bind_benchmark(py::module_& m);

}  // namespace sextic::python
