#!/usr/bin/env bash
# The pagmo wrapper's overhead (docs/comparison.md): instructions per run, counted by callgrind, of
# pagmo `de` through Sextic's wrapper, of the same `de` on a bare pagmo problem and of a plain loop,
# all three over the same 1000 evaluations of the paper scenario (perf/perf.cpp, BM_PagmoDe*).
# Instruction counts do not depend on the machine's load, so they are the number to compare; the
# timed medians follow with the load average.
#   scripts/pagmo_overhead.sh [SEXTIC_PERF_BINARY] [--no-timing] [--annotate DIR]
# --annotate DIR keeps each callgrind output in DIR, and in DIR/FUNCTION.txt the instructions of one
# run by function (self and inclusive), as callgrind_annotate lists them.
set -euo pipefail
perf=build/bin/sextic-perf
timing=1
keep=
while [ $# -gt 0 ]; do
  case $1 in
    --no-timing) timing= ;;
    --annotate) keep=$2; shift ;;
    *) perf=$1 ;;
  esac
  shift
done
command -v valgrind >/dev/null || { echo "pagmo_overhead.sh: valgrind is needed (scripts/install-deps.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Instructions inside FUNCTION over N calls (each benchmark repetition runs its body once).
count() {
  local function=$1 filter=$2 n=$3 out=$work/$1.$3
  valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect="*$function*" \
    "$perf" --benchmark_filter="^$filter\$" --benchmark_min_time=1e-9 --benchmark_repetitions="$n" \
    --benchmark_out="$out.json" >/dev/null 2>"$out.log"
  python3 - "$out.json" "$n" <<'PY'
import json, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") == "iteration"]
if len(runs) != int(sys.argv[2]) or any(b["iterations"] != 1 for b in runs) or any(b.get("error_occurred") for b in runs):
    sys.exit("pagmo_overhead.sh: expected %s runs of one iteration each: %s" % (sys.argv[2], sys.argv[1]))
PY
  [ -z "$keep" ] || { mkdir -p "$keep"; cp "$out" "$keep/$function.$n.callgrind"; }
  sed -n 's/^summary: //p' "$out"
}

# Steady state: the cost of the 2nd and 3rd calls (the first also binds symbols and fills caches).
declare -A ir
for pair in pagmo_wrapper_run:BM_PagmoDeRun pagmo_bare_run:BM_PagmoDeBare pagmo_plain_loop:BM_PagmoDePlainLoop; do
  function=${pair%%:*} filter=${pair#*:}
  one=$(count "$function" "$filter" 1)
  three=$(count "$function" "$filter" 3)
  ir[$function]=$(( (three - one) / 2 ))
  [ -z "$keep" ] || python3 - "$keep/$function.1.callgrind" "$keep/$function.3.callgrind" >"$keep/$function.txt" <<'PY'
import re, subprocess, sys
def costs(path, inclusive):
    args = ["callgrind_annotate", "--threshold=100"] + (["--inclusive=yes"] if inclusive else []) + [path]
    listing = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    cost = {}
    for line in listing.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+(.*)$", line)
        if m and "PROGRAM TOTALS" not in line:
            name = re.sub(r" \[[^\]]*\]$", "", m.group(2))
            cost[name] = cost.get(name, 0) + int(m.group(1).replace(",", ""))
    return cost
for inclusive in (False, True):
    one, three = costs(sys.argv[1], inclusive), costs(sys.argv[2], inclusive)
    rows = sorted(((three.get(k, 0) - one.get(k, 0)) / 2, k) for k in set(one) | set(three))
    print("instructions of one run (calls 2 and 3 halved), %s, by function:" % ("inclusive" if inclusive else "self"))
    for cost, name in reversed(rows):
        if abs(cost) >= 500: print("%12.0f  %s" % (cost, name))
    print()
PY
done
python3 - "${ir[pagmo_wrapper_run]}" "${ir[pagmo_bare_run]}" "${ir[pagmo_plain_loop]}" <<'PY'
import sys
wrapper, bare, plain = (int(v) for v in sys.argv[1:])
print("instructions per run of 1000 evaluations (callgrind, steady state):")
print("  wrapper run  %12d  (%.0f per evaluation)" % (wrapper, wrapper / 1000))
print("  bare pagmo   %12d  (%.0f per evaluation)" % (bare, bare / 1000))
print("  plain loop   %12d  (%.0f per evaluation)" % (plain, plain / 1000))
print("  wrapper over bare pagmo  %+.2f %%" % (100 * (wrapper / bare - 1)))
print("  bare pagmo over plain    %+.2f %%" % (100 * (bare / plain - 1)))
print("  wrapper over plain       %+.2f %%" % (100 * (wrapper / plain - 1)))
PY

[ -n "$timing" ] || exit 0
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$perf" --benchmark_filter='^BM_PagmoDe' --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true \
  --benchmark_out="$work/timed.json" >/dev/null 2>&1
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$work/timed.json" <<'PY'
import json, sys
rows = {b["run_name"]: b["cpu_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
wrapper, bare, plain = rows["BM_PagmoDeRun"], rows["BM_PagmoDeBare"], rows["BM_PagmoDePlainLoop"]
print("CPU time per run, median of 9 interleaved repetitions:")
print("  wrapper run  %.3f ms" % wrapper)
print("  bare pagmo   %.3f ms" % bare)
print("  plain loop   %.3f ms" % plain)
print("  wrapper over bare pagmo  %+.1f %%" % (100 * (wrapper / bare - 1)))
print("  bare pagmo over plain    %+.1f %%" % (100 * (bare / plain - 1)))
print("  wrapper over plain       %+.1f %%" % (100 * (wrapper / plain - 1)))
PY
