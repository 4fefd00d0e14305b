#!/usr/bin/env bash
# A short fuzz run of each target over its corpus (fuzz/corpus/<target>), as part of `make test`.
# New inputs go to a scratch folder, so the committed corpus changes only by hand:
#   scripts/fuzz_smoke.sh BUILD_DIR SECONDS
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-fuzz}
seconds=${2:-20}
targets=(config evaluate scene urdf)
for target in "${targets[@]}"; do
  if [ ! -x "$build/bin/fuzz_$target" ]; then  # fuzz_urdf needs SEXTIC_WITH_URDF
    echo "fuzz_$target: not built in $build, skipped"
    continue
  fi
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  echo "fuzz_$target: ${seconds}s over fuzz/corpus/$target"
  # A crash, leak or hang (30 s on one input: a valid generated scenario with fcl takes up to 6 s of
  # CPU under ASan) fails the run; its input is kept in $build/artifacts to reproduce it.
  mkdir -p "$build/artifacts"
  rm -f "$build"/artifacts/crash-* "$build"/artifacts/timeout-* "$build"/artifacts/oom-* "$build"/artifacts/leak-*
  log="$build/artifacts/fuzz_$target.log"
  # urdfdom's own leaks on files it gives up on (fuzz/lsan_urdfdom.supp says which) are not Sextic's.
  suppressions=""
  [ "$target" = urdf ] && suppressions="suppressions=$PWD/fuzz/lsan_urdfdom.supp"
  if ! LSAN_OPTIONS="$suppressions" "$build/bin/fuzz_$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/" "$scratch" "fuzz/corpus/$target" >"$log" 2>&1; then
    # Say what failed and on which input (the stack alone hides both), then the input itself.
    grep -E "^(==[0-9]+== ?ERROR|ALARM|SUMMARY|artifact_prefix|Test unit written)" "$log" || tail -n 40 "$log"
    grep -m 12 -E "^ +#[0-9]+ .* in (sextic|YAML|LLVMFuzzer)" "$log" || true
    for unit in "$build"/artifacts/crash-* "$build"/artifacts/timeout-* "$build"/artifacts/oom-* "$build"/artifacts/leak-*; do
      [ -f "$unit" ] && { echo "--- $unit (base64):"; base64 "$unit"; }
    done
    exit 1
  fi
  tail -n 6 "$log"
  rm -rf "$scratch"
done
echo "fuzz smoke: ${#targets[@]} passed, 0 failed"
