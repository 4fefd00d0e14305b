#!/usr/bin/env python3
"""Charts of how evaluation cost grows, from sextic-perf JSON (scripts/perf_report.sh).

usage: plot_perf.py RESULTS_DIR FIGURE_DIR
"""
import json
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def medians(path):
    """Benchmark name (without the _median suffix) -> (real time in ns, counters)."""
    data = json.loads(pathlib.Path(path).read_text())
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        out[name] = (b["real_time"] * scale[b["time_unit"]], b)
    return out


def series(results, pattern):
    points = []
    for name, (ns, b) in results.items():
        m = re.fullmatch(pattern, name)
        if m:
            points.append((m.groups(), ns, b))
    return points


def main():
    results_dir, figure_dir = map(pathlib.Path, sys.argv[1:3])
    figure_dir.mkdir(parents=True, exist_ok=True)
    r = medians(results_dir / "single_core.json")

    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    pts = sorted((int(g[0]), ns / 1e3) for g, ns, _ in series(r, r"BM_Scaling_Samples/(\d+)"))
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label="fitness (superquadric)")
    ax.set_xlabel("time samples")
    ax.set_ylabel("one evaluation (µs)")
    ax.set_title("Cost against time samples (paper scenario, one core)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(figure_dir / "samples.png", dpi=120)

    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    names = {"0": "superquadric", "2": "fcl"}
    for checker, label in names.items():
        pts = sorted((int(g[1]), ns / 1e3) for g, ns, _ in series(r, r"BM_Scaling_Obstacles/checker:(\d)/obstacles:(\d+)")
                     if g[0] == checker)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
    ax.set_xscale("log")
    ax.set_xlabel("boxes (the paper's and scattered ones)")
    ax.set_ylabel("one evaluation (µs)")
    ax.set_title("Cost against obstacles (broadphase by bounding boxes)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figure_dir / "obstacles.png", dpi=120)

    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    pairs = [
        ("kinematics", "BM_ForwardKinematics_Reference", "BM_ForwardKinematics"),
        ("fitness, superquadric", "BM_Fitness_Reference/0", "BM_Fitness/0"),
        ("fitness, fcl", "BM_Fitness_Reference/2", "BM_Fitness/2"),
        ("limit broken", "BM_EarlyExit_Reference", "BM_EarlyExit"),
    ]
    labels = [p[0] for p in pairs]
    ratios = [r[ref][0] / r[fast][0] for _, ref, fast in pairs]
    # The batched kinematics computes 32 poses per call.
    labels.insert(1, "kinematics, batched")
    ratios.insert(1, r["BM_ForwardKinematics_Reference"][0] / (r["BM_ForwardKinematics_Batched"][0] / 32))
    ax.barh(labels, ratios)
    for i, v in enumerate(ratios):
        ax.text(v, i, f" {v:.0f}x", va="center")
    ax.set_xscale("log")
    ax.set_xlabel("reference time / fast time (same binary, same run)")
    ax.set_title("Speed-up of the fast path over the reference")
    fig.tight_layout()
    fig.savefig(figure_dir / "speedup.png", dpi=120)
    print(f"wrote {figure_dir}/samples.png, obstacles.png, speedup.png")


if __name__ == "__main__":
    main()
