#pragma once
// report.html of a bench folder: per scenario, interactive convergence and ECDF plots and the
// summary tables, with a replay (replays/*.html) of each group's best and median run.

#include <filesystem>
#include <vector>

#include "sextic/bench/bench.hpp"
#include "statistics_report.hpp"

namespace sextic::cli {

// Everything a bench folder holds besides its runs and manifest, from its runs.jsonl: summary.csv,
// summary.md and ompl/ (the C++ summary first, so that nothing is lost if the Python statistics
// cannot run), report.html and replays/, then the statistics report. What `sextic bench`,
// `bench summarize`, `bench merge` and sextic.bench.run write.
ReportOutcome write_bench_summary(const bench::Suite& suite, const std::filesystem::path& dir);

// The suite a bench folder's runs were made with (its suite.json's source, which must still hash
// the same); its solvers need not be registered in this process.
bench::Suite suite_of_folder(const std::filesystem::path& dir);

// Writes DIR/report.html and DIR/replays/; returns the number of replays written.
std::size_t write_bench_html(const bench::Suite& suite, const std::vector<bench::RunRecord>& runs,
                             const bench::Report& report, const std::filesystem::path& dir);

}  // namespace sextic::cli
