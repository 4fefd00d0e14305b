// sextic.bench.run: a suite run as `sextic bench` runs it, with the same files.

#include <atomic>
#include <optional>

#include <filesystem>

#include "bench_report.hpp"
#include "common.hpp"
#include "manifest.hpp"
#include "sextic/bench/bench.hpp"

namespace sextic::python {
namespace {

// The statistics report's outcome as bench.run and bench.summarize return it.
const char* outcome_name(cli::ReportOutcome outcome) {
  switch (outcome) {
    case cli::ReportOutcome::written: return "written";
    case cli::ReportOutcome::python_missing: return "python_missing";
    case cli::ReportOutcome::failed: break;
  }
  return "failed";
}

py::dict run_bench(const py::object& suite_path, const std::optional<std::string>& out, std::int64_t threads,
                   bool resume, const py::object& progress) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(suite_path)).cast<std::string>();
  const bench::Suite suite = bench::load_suite(path);
  const std::string dir = out ? *out : "results/bench/" + suite.name;
  bench::RunOptions options;
  options.threads = thread_count(threads);
  options.resume = resume;
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> error;
  options.stop = &stop;
  // After each finished run: the caller's progress callback, and a look for Ctrl-C, under the GIL.
  // A signal stops the bench as `sextic bench` stops: running runs end, the finished ones are kept.
  options.progress = [&](std::size_t done, std::size_t total, double elapsed) {
    py::gil_scoped_acquire gil;
    if (stop) return;
    try {
      if (!progress.is_none()) progress(done, total, elapsed);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      error.emplace(std::move(e));
      stop = true;
    }
  };
  bench::RunSummary summary;
  cli::ReportOutcome statistics{};
  take_pending_interrupt();
  // What manifest.json says ran the bench: this call, and the interpreter's command line.
  nlohmann::json manifest = cli::manifest_json();
  manifest["command"] = {"sextic.bench.run", path, "out=" + dir, "threads=" + std::to_string(options.threads),
                         std::string("resume=") + (resume ? "True" : "False")};
  manifest["python_argv"] = to_json_value(py::module_::import("sys").attr("argv"));
  // Ctrl-C inside a Python solver ends the bench's other running runs too (interrupted, not logged).
  set_interrupt_stop(&stop);
  struct Unset {
    ~Unset() { set_interrupt_stop(nullptr); }  // with the GIL: the release below has ended by then
  } unset;
  {
    py::gil_scoped_release release;
    summary = bench::run_suite(suite, dir, options);
    // The files `sextic bench` writes after its runs, by the same code.
    cli::write_manifest(dir, manifest);
    statistics = cli::write_bench_summary(suite, dir);
  }
  if (error) throw *error;
  // Ctrl-C inside a Python solver: that run was not logged (resume runs it), and Python sees the
  // interruption as Python code would.
  if (auto interrupt = take_pending_interrupt()) throw *interrupt;
  py::dict d;
  d["suite"] = suite.name;
  d["out"] = dir;
  d["planned"] = summary.planned;
  d["skipped"] = summary.skipped;
  d["ran"] = summary.ran;
  d["failed"] = summary.failed;
  d["interrupted"] = summary.interrupted;
  d["statistics"] = outcome_name(statistics);
  return d;
}

// sextic.bench.summarize: `sextic bench summarize DIR` with this process's solvers registered.
py::dict summarize_bench(const py::object& directory) {
  const std::filesystem::path dir = py::str(py::module_::import("os").attr("fspath")(directory)).cast<std::string>();
  const bench::Suite suite = cli::suite_of_folder(dir);
  cli::ReportOutcome statistics{};
  {
    py::gil_scoped_release release;
    statistics = cli::write_bench_summary(suite, dir);
  }
  py::dict d;
  d["out"] = dir.string();
  d["statistics"] = outcome_name(statistics);
  return d;
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def("_bench_run", &run_bench, py::arg("suite"), py::arg("out") = py::none(), py::arg("threads") = 0,
        py::arg("resume") = false, py::arg("progress") = py::none());
  m.def("_bench_summarize", &summarize_bench, py::arg("directory"));
}

}  // namespace sextic::python
