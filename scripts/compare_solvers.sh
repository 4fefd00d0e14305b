#!/usr/bin/env bash
# docs/comparison.md's table: every solver on one scenario, 30 seeds each, the same evaluation
# budget, one thread per run.
#   scripts/compare_solvers.sh [CONFIG [OUT_DIR [BUDGET]]]
#   defaults: configs/paper.yaml, results/compare-<config name>, 1000
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-configs/paper.yaml}
out=${2:-results/compare-$(basename "$config" .yaml)}
budget=${3:-1000}
bin=build/bin/sextic
[ -x "$bin" ] || { echo "build first: make build" >&2; exit 2; }
solvers=(
  "ga|--optimizer ga"
  "crs2|--optimizer crs2"
  "isres|--optimizer isres"
  "nlopt LN_COBYLA|--optimizer nlopt -o algorithm=LN_COBYLA -o start=random"
  "nlopt LD_SLSQP|--optimizer nlopt -o algorithm=LD_SLSQP -o start=random"
  "ipopt|--optimizer ipopt -o start=random"
  "ipopt constraints|--optimizer ipopt -o formulation=constraints -o start=random"
)
echo "| solver | feasible | best F | median F | worst F | evaluations (median) | wall time (median) | certified free | inside the true box at a sample |"
echo "|---|---|---|---|---|---|---|---|---|"
for entry in "${solvers[@]}"; do
  label=${entry%%|*}
  args=${entry#*|}
  dir="$out/${label// /-}"
  mkdir -p "$dir"
  for seed in $(seq 1 30); do
    # shellcheck disable=SC2086
    "$bin" plan "$config" $args --seed "$seed" --threads 1 --max-evaluations "$budget" --out "$dir/seed-$seed" --json > /dev/null
  done
  /usr/bin/python3 scripts/summarize_runs.py "$dir" --row "$label"
done
