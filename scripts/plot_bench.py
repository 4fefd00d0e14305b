#!/usr/bin/env python3
"""Plots for a `sextic bench` folder (runs.jsonl and suite.json):

    plot_bench.py BENCH_DIR [OUT_DIR]      (default BENCH_DIR/plots)

- convergence.png: median (line) and quartiles (band) of the gap to the best-known value against
  evaluations, over every scenario and run, per solver configuration;
- ecdf.png: COCO-style ECDF of the evaluations needed to reach each target, over all
  (scenario, run, target) triples; runs that never reach a target keep the curve below 1;
- final_fitness.png: box plots of the final F relative to the best known (1 = best known,
  0 = infeasible), per solver configuration, over all scenarios;
- convergence_<scenario>.png: the same convergence view for each scenario.
"""
import json
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_stats import best_known  # noqa: E402,F401  (one definition of F*, also for overall_table.py)


def load(bench):
    suite = json.loads((bench / "suite.json").read_text())
    runs = [json.loads(line) for line in (bench / "runs.jsonl").read_text().splitlines() if line.strip()]
    return suite, runs


def gap_curve(run, f_star, grid):
    """Relative gap (F - f*)/|f*| of the best-so-far at each grid point (1 while nothing feasible)."""
    out = np.ones(len(grid))
    hist = run["history"]
    j, best = 0, 0.0
    for i, g in enumerate(grid):
        while j < len(hist) and hist[j][0] <= g:
            if hist[j][2] is not None:
                best = min(best, hist[j][2])
            j += 1
        out[i] = (best - f_star) / abs(f_star) if best < 0 else 1.0
    return out


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    bench = Path(sys.argv[1])
    out = Path(sys.argv[2]) if len(sys.argv) > 2 else bench / "plots"
    out.mkdir(parents=True, exist_ok=True)
    suite, runs = load(bench)
    best = best_known(suite, runs)
    labels = [s["label"] for s in suite["solvers"]]
    max_evals = max(r["evaluations"] for r in runs)
    grid = np.unique(np.round(np.logspace(0, np.log10(max(2, max_evals)), 80)).astype(int))
    targets = suite.get("targets", [0.1, 0.01, 0.001])

    def convergence(selected, path, title):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for label in labels:
            curves = [gap_curve(r, best[r["scenario"]], grid) for r in selected
                      if r["solver"] == label and best[r["scenario"]] < 0]
            if not curves:
                continue
            c = np.array(curves)
            med, q1, q3 = np.median(c, 0), np.quantile(c, 0.25, 0), np.quantile(c, 0.75, 0)
            line, = ax.plot(grid, np.maximum(med, 1e-5), label=label)
            ax.fill_between(grid, np.maximum(q1, 1e-5), np.maximum(q3, 1e-5), alpha=0.15, color=line.get_color())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("gap to best known, (F − F*) / |F*|")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    convergence(runs, out / "convergence.png", f"{suite['name']}: median and quartiles over all scenarios")
    for sc in suite["scenarios"]:
        convergence([r for r in runs if r["scenario"] == sc["name"]], out / f"convergence_{sc['name']}.png", sc["name"])

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label in labels:
        hits = []
        total = 0
        for r in runs:
            if r["solver"] != label or best[r["scenario"]] >= 0:
                continue
            for t in targets:
                total += 1
                target = best[r["scenario"]] * (1 - t)
                for e, _, f in r["history"]:
                    if f is not None and f <= target:
                        hits.append(e)
                        break
        if total == 0:
            continue
        hits = np.sort(hits)
        ax.step(grid, [np.searchsorted(hits, g, side="right") / total for g in grid], where="post", label=label)
    ax.set_xscale("log")
    ax.set_ylim(0, 1)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("fraction of (run, target) pairs reached")
    ax.set_title(f"ECDF of evaluations to targets {targets} (gap to best known)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "ecdf.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    data = []
    for label in labels:
        data.append([(r["fitness"] / best[r["scenario"]]) if (r["feasible"] and best[r["scenario"]] < 0) else 0.0
                     for r in runs if r["solver"] == label])
    ax.boxplot(data, labels=labels, whis=1.5)
    ax.set_ylabel("final F / best known (1 = best known, 0 = infeasible)")
    ax.set_title("Final fitness over all scenarios and runs")
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "final_fitness.png", dpi=110)
    plt.close(fig)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
