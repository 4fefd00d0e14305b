#!/usr/bin/env bash
# Debian's python3 (with python3-matplotlib from scripts/install-deps.sh), whatever else is on PATH.
# Reproduces docs/paper-reproduction.md: the paper's GA experiment over 30 seeds, the summary
# table, and the figures (PNG) from the best run's CSV files.
#   scripts/reproduce_paper.sh [OUT_DIR]      (default results/paper-30)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/paper-30}
bin=build/bin/sextic
[ -x "$bin" ] || { echo "build first: make build" >&2; exit 2; }
mkdir -p "$out"
for seed in $(seq 1 30); do
  "$bin" plan configs/paper.yaml --seed "$seed" --threads 1 --out "$out/seed-$seed" --json > /dev/null
done
/usr/bin/python3 scripts/summarize_runs.py "$out" | tee "$out/summary.md"
best=$(/usr/bin/python3 scripts/summarize_runs.py "$out" --best-dir)
/usr/bin/python3 scripts/plot_run.py "$best" docs/figures
echo "figures from $best written to docs/figures"
