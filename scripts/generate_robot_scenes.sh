#!/usr/bin/env bash
# Regenerates configs/robot-scenes/: one problem per shipped robot x shipped scene (15 files) with
# `sextic scenarios generate --robot R --scene S` (docs/robots.md, "Robot and scene problems").
#   scripts/generate_robot_scenes.sh [OUT_DIR [SEARCH_EVALUATIONS [SEED [GEOMETRY]]]]
#   defaults: configs/robot-scenes, 20000, 7, capsules (the URDF's collision capsules with
#   self-collision; `polyline` writes the arm as its joint frames' polyline with a link radius)
# Same arguments, same files (any --threads). About 4 minutes on one core.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-configs/robot-scenes}
evaluations=${2:-20000}
seed=${3:-7}
geometry=${4:-capsules}
bin=build/bin/sextic
[ -x "$bin" ] || { echo "build first: make build" >&2; exit 2; }
for robot in ur5e panda iiwa7; do
  for scene in table shelf bookshelf bin cage; do
    "$bin" scenarios generate --robot "$robot" --scene "$scene" --geometry "$geometry" --seed "$seed" \
      --search-evaluations "$evaluations" --threads 1 --out "$out" >/dev/null
  done
done
echo "wrote 15 scenarios to $out"
