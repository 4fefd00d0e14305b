#!/usr/bin/env bash
# Debian's python3 (with python3-matplotlib from scripts/install-deps.sh), whatever else is on PATH.
# Reproduces docs/paper-reproduction.md: the paper's GA experiment over 30 seeds, the summary
# table, and the figures (PNG) from the best run's CSV files.
#   scripts/reproduce_paper.sh [OUT_DIR [CONFIG [FIGURE_DIR]]]
#   defaults: results/paper-30, configs/paper.yaml, docs/figures
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/paper-30}
config=${2:-configs/paper.yaml}
figures=${3:-docs/figures}
bin=build/bin/sextic
[ -x "$bin" ] || { echo "build first: make build" >&2; exit 2; }
mkdir -p "$out"
for seed in $(seq 1 30); do
  "$bin" plan "$config" --seed "$seed" --threads 1 --out "$out/seed-$seed" --json > /dev/null
done
/usr/bin/python3 scripts/summarize_runs.py "$out" | tee "$out/summary.md"
best=$(/usr/bin/python3 scripts/summarize_runs.py "$out" --best-dir)
/usr/bin/python3 scripts/plot_run.py "$best" "$figures"
echo "figures from $best written to $figures"
