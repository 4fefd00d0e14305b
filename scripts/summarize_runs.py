#!/usr/bin/env python3
"""Summarizes a folder of `sextic plan` results (one sub-folder per run with result.json).

    summarize_runs.py DIR              prints a Markdown table
    summarize_runs.py DIR --best-dir   prints the folder of the best feasible run
    summarize_runs.py DIR --row LABEL  prints one table row (for scripts/compare_solvers.sh)
"""
import json
import statistics
import sys
from pathlib import Path


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(sys.argv[1])
    runs = []
    for path in sorted(root.glob("*/result.json")):
        with open(path) as f:
            runs.append((path.parent, json.load(f)))
    if not runs:
        print(f"{root}: no result.json found", file=sys.stderr)
        return 2
    feasible = [(d, r) for d, r in runs if r["feasible"]]
    if "--best-dir" in sys.argv:
        pool = feasible or runs
        print(min(pool, key=lambda dr: dr[1]["fitness"])[0])
        return 0
    fitness = sorted(r["fitness"] for _, r in feasible)
    if "--row" in sys.argv:
        label = sys.argv[sys.argv.index("--row") + 1]
        evals = [r["evaluations"] for _, r in runs]
        wall = [r["wall_seconds"] for _, r in runs]
        certified = sum(1 for _, r in feasible if r.get("certified_collision_free"))
        inside = sum(1 for _, r in feasible if r["evaluation"]["min_distance"] < 0)
        cells = [label, f"{len(feasible)}/{len(runs)}"]
        cells += [f"{fitness[0]:.5f}", f"{statistics.median(fitness):.5f}", f"{fitness[-1]:.5f}"] if fitness else ["-"] * 3
        cells += [f"{statistics.median(evals):.0f}", f"{1000 * statistics.median(wall):.1f} ms",
                  f"{certified}/{len(feasible)}", f"{inside}/{len(feasible)}"]
        print("| " + " | ".join(cells) + " |")
        return 0
    exact = [r["evaluation"]["min_distance"] for _, r in feasible]
    evals = [r["evaluations"] for _, r in runs]
    wall = [r["wall_seconds"] for _, r in runs]
    print(f"| runs | feasible | best F | median F | worst F | evaluations | median wall time |")
    print(f"|---|---|---|---|---|---|---|")
    if fitness:
        print(f"| {len(runs)} | {len(feasible)} | {fitness[0]:.5f} | {statistics.median(fitness):.5f} | "
              f"{fitness[-1]:.5f} | {statistics.median(evals):.0f} | {1000 * statistics.median(wall):.1f} ms |")
    else:
        print(f"| {len(runs)} | 0 | - | - | - | {statistics.median(evals):.0f} | {1000 * statistics.median(wall):.1f} ms |")
    if exact:
        inside = sum(1 for d in exact if d < 0)
        print()
        certified = sum(1 for _, r in feasible if r.get("certified_collision_free"))
        print(f"Exact distance to the true obstacles at the samples (feasible runs): min {min(exact):.2f} mm, "
              f"median {statistics.median(exact):.2f} mm; {inside} of {len(exact)} feasible runs are inside "
              f"an obstacle at some sample; {certified} of {len(exact)} are certified collision-free over [0, T] "
              f"by their checker.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
