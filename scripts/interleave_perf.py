#!/usr/bin/env python3
"""Time two sextic-perf binaries side by side: rounds alternate which runs first, each round runs
the filtered benchmarks with 3 repetitions on one core, and the CPU-time medians over the rounds are
printed per binary (docs/performance.md). On a shared machine the noise between rounds is large;
interleaving keeps it common to both binaries.

usage: scripts/interleave_perf.py BEFORE_PERF AFTER_PERF [ROUNDS [FILTER [CPU]]]"""
import json
import math
import statistics
import subprocess
import sys


def four_digits(value: float) -> str:
    """At least four significant digits, never in exponent form (2.095, 64.21, 24018)."""
    places = max(0, 3 - math.floor(math.log10(abs(value)))) if value else 0
    return f"{value:.{places}f}"


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    binaries = {"before": sys.argv[1], "after": sys.argv[2]}
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 14
    pattern = sys.argv[4] if len(sys.argv) > 4 else "PandaShelfCapsules/[02]$|BM_Fitness/0$|BM_Fitness_PandaShelf/[02]$"
    cpu = sys.argv[5] if len(sys.argv) > 5 else "1"
    times = {label: {} for label in binaries}
    for r in range(rounds):
        order = list(binaries.items()) if r % 2 == 0 else list(reversed(binaries.items()))
        for label, path in order:
            out = subprocess.run(["taskset", "-c", cpu, path, "--benchmark_filter=" + pattern,
                                  "--benchmark_repetitions=3", "--benchmark_min_time=0.2", "--benchmark_format=json"],
                                 capture_output=True, text=True, check=True).stdout
            for bm in json.loads(out)["benchmarks"]:
                if bm.get("aggregate_name") == "median":
                    times[label].setdefault((bm["run_name"], bm["time_unit"]), []).append(bm["cpu_time"])
    for label in binaries:
        for (name, unit), values in sorted(times[label].items()):
            # Each benchmark's own unit (ns, us, ms).
            print(f"{label:6s} {name:36s} median {four_digits(statistics.median(values)):>9s} {unit}   "
                  f"min {four_digits(min(values)):>9s}   max {four_digits(max(values)):>9s}   rounds {len(values)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
