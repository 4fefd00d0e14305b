#!/usr/bin/env bash
# Runs the microbenchmarks as docs/performance.md reports them and redraws its charts:
#   scripts/perf_report.sh [OUT_DIR]     (default results/perf)
# Single-thread benchmarks run pinned to core 0 (medians of 5 repetitions); the population
# benchmark needs both cores and runs unpinned.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/perf}
mkdir -p "$out"
cmake --build build -j2 --target sextic_perf >/dev/null
common=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_out_format=json)
taskset -c 0 build/bin/sextic-perf "${common[@]}" --benchmark_filter='-Population' \
  --benchmark_out="$out/single_core.json"
build/bin/sextic-perf "${common[@]}" --benchmark_filter='^BM_Population' --benchmark_out="$out/population.json"
/usr/bin/python3 scripts/plot_perf.py "$out" docs/figures/performance
