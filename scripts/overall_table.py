#!/usr/bin/env python3
"""The all-scenario table of docs/comparison.md from a `sextic bench` folder:

    overall_table.py BENCH_DIR

Per solver configuration, over every scenario and run: feasible and certified shares, the median and
quartiles of F/F* (F* = each scenario's best-known value, as the summary uses; an infeasible run
counts 0), runs within 1 % of F*, the median wall time per run, and the mean ranks that
`sextic bench summarize` writes to summary.md.
"""
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from plot_bench import best_known, load  # noqa: E402


def main():
    bench = Path(sys.argv[1])
    suite, runs = load(bench)
    f_star = best_known(suite, runs)
    summary = (bench / "summary.md").read_text()
    print("| solver | feasible | certified free | median F/F* | Q1–Q3 of F/F* | runs within 1 % of F* | median time per run |")
    print("|---|---|---|---|---|---|---|")
    for solver in [s["label"] for s in suite["solvers"]]:
        mine = [r for r in runs if r["solver"] == solver]
        ratio = np.array([r["fitness"] / f_star[r["scenario"]] if r["feasible"] else 0.0 for r in mine])
        feasible = np.mean([r["feasible"] for r in mine])
        certified = np.mean([r["feasible"] and r["certified_collision_free"] for r in mine])
        q1, med, q3 = np.quantile(ratio, [0.25, 0.5, 0.75])
        within = np.mean(ratio >= 0.99)
        seconds = np.median([r["wall_seconds"] for r in mine])
        print(f"| {solver} | {100 * feasible:.1f} % | {100 * certified:.1f} % | {med:.3f} | {q1:.3f}–{q3:.3f} | "
              f"{100 * within:.1f} % | {1000 * seconds:.0f} ms |")
    for line in summary.splitlines():
        if re.search(r"rank", line, re.IGNORECASE):
            print(line)


if __name__ == "__main__":
    main()
