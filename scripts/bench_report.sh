#!/usr/bin/env bash
# Regenerates a bench folder's summaries and plots from its runs.jsonl:
#   scripts/bench_report.sh BENCH_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:?usage: scripts/bench_report.sh BENCH_DIR}
build/bin/sextic bench summarize "$dir"
/usr/bin/python3 scripts/plot_bench.py "$dir"
