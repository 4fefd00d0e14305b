#!/bin/sh
# Imports the 7 MotionBenchMaker Panda sets of data/motionbenchmaker into configs/motionbenchmaker/panda
# (docs/motionbenchmaker.md). Usage: scripts/import_motionbenchmaker.sh [SEXTIC_BINARY]
set -eu
bin=${1:-build/bin/sextic}
data=data/motionbenchmaker/panda
for set in "$data"/*_panda; do
  name=$(basename "$set")
  "$bin" scenarios import motionbenchmaker "$set" --urdf "$data/panda_spherized.urdf" --srdf "$data/panda.srdf" \
    --out "configs/motionbenchmaker/panda/$name"
done
