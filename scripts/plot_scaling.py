#!/usr/bin/env python3
"""COCO-style scaling plots for the scaling study (configs/suites/scaling*.yaml):

    plot_scaling.py BENCH_DIR [OUT_DIR]      (default BENCH_DIR/plots)

Scenario names are <source>-k<k>[-freeT]; the dimension is 6 k (+ 1 with a free duration).
- scaling_ert.png: ERT (evaluations, to the target gap 0.01 of the best-known F*, summed over the
  sources' runs as COCO does: all evaluations spent / successes) against dimension, per solver; a
  solver that never reached the target at a dimension has no point there;
- scaling_median.png: median over runs and sources of F / F* (1 = best known, 0 = infeasible) against
  dimension, per solver;
- scaling.csv: the numbers behind both, also printed.
Fixed and free duration are drawn as separate lines (solid and dashed).
"""
import json
import re
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_stats import best_known  # noqa: E402

TARGET = 0.01


def main():
    bench = Path(sys.argv[1])
    out = Path(sys.argv[2]) if len(sys.argv) > 2 else bench / "plots"
    out.mkdir(parents=True, exist_ok=True)
    suite = json.loads((bench / "suite.json").read_text())
    runs = [json.loads(line) for line in (bench / "runs.jsonl").read_text().splitlines() if line.strip()]
    # F* per scenario: the recorded best known or the best in the log, whichever is lower.
    best = defaultdict(lambda: 0.0, best_known(suite, runs))
    # (solver, free, dimension) -> evaluations spent, successes, ratios F/F*
    spent, successes, ratios = defaultdict(float), defaultdict(int), defaultdict(list)
    for r in runs:
        m = re.match(r"(.+)-k(\d+)(-freeT)?$", r["scenario"])
        if not m:
            continue
        k, free = int(m.group(2)), bool(m.group(3))
        dim = 6 * k + (1 if free else 0)
        key = (r["solver"], free, dim)
        fstar = best[r["scenario"]]
        f = r["fitness"] if r.get("feasible") else 0.0
        ratios[key].append(f / fstar if fstar < 0 else 0.0)
        target = fstar * (1 - TARGET)
        hit = None
        for evals, _seconds, value in r.get("history", []):
            if value <= target:
                hit = evals
                break
        if hit is not None:
            spent[key] += hit
            successes[key] += 1
        else:
            spent[key] += r["evaluations"]
    solvers = sorted({key[0] for key in ratios})
    rows = []
    for key in sorted(ratios):
        ert = spent[key] / successes[key] if successes[key] else float("inf")
        rows.append((*key, len(ratios[key]), successes[key], ert, float(np.median(ratios[key]))))
    lines = ["solver,free_duration,dimension,runs,successes,ert_evaluations,median_f_over_fstar"]
    lines += [f"{s},{int(fr)},{d},{n},{ok},{e:.6g},{m:.4f}" for s, fr, d, n, ok, e, m in rows]
    (out / "scaling.csv").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    colors = {s: plt.cm.tab10(i % 10) for i, s in enumerate(solvers)}
    for name, column, ylabel, log in (("scaling_ert.png", 5, f"ERT (evaluations) to gap {TARGET}", True),
                                      ("scaling_median.png", 6, "median F / F*", False)):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for s in solvers:
            for free in (False, True):
                pts = [(row[2], row[column]) for row in rows if row[0] == s and row[1] == free and np.isfinite(row[column])]
                if not pts:
                    continue
                xs, ys = zip(*pts)
                ax.plot(xs, ys, "o--" if free else "o-", color=colors[s], label=s + (" (free T)" if free else ""))
        ax.set_xscale("log", base=2)
        ax.set_xticks([6, 12, 24, 48])
        ax.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
        if log:
            ax.set_yscale("log")
        ax.set_xlabel("dimension (6 k, + 1 with a free duration)")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(out / name, dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
