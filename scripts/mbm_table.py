#!/usr/bin/env python3
"""The MotionBenchMaker table of docs/motionbenchmaker.md from a bench folder.

    scripts/mbm_table.py RESULTS_DIR [--problems configs/motionbenchmaker/panda]

Per problem set and solver: the set's valid and total problems (the invalid ones are not run);
problems solved (feasible and certified collision-free over continuous time) of those run, with a
95 % Wilson interval;
the median optimizer time of a run (every run, solved or not: runs.jsonl's wall_seconds, from the
optimizer's start to its end, the final report excluded); and, among solved runs, the median joint-space path length (L2, rad; VAMP's cost),
its median ratio to the straight joint-space line from start to goal, and the median fitness F.
Reads runs.jsonl and, for the straight lines and the invalid counts, the imported problems.
"""
import argparse
import json
import math
import pathlib
import statistics
import sys

import yaml


def wilson(k, n, z=1.959964):
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def median(values):
    return statistics.median(values) if values else math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--problems", default="configs/motionbenchmaker/panda")
    args = parser.parse_args()
    problems = pathlib.Path(args.problems)
    runs = [json.loads(line) for line in open(pathlib.Path(args.results) / "runs.jsonl")]
    if not runs:
        sys.exit(f"{args.results}/runs.jsonl: no runs")
    straight = {}
    for run in runs:
        name = run["scenario"]
        if name in straight:
            continue
        problem_set = name.rsplit("-", 1)[0]
        path = problems / problem_set / f"{name}.yaml"
        motion = yaml.safe_load(open(path))["motion"]
        straight[name] = math.dist(motion["start"], motion["goal"])
    valid, total = {}, {}
    for folder in sorted(problems.iterdir()):
        if not folder.is_dir():
            continue
        log = folder / "invalid.jsonl"
        invalid = sum(1 for line in open(log) if line.strip()) if log.exists() else 0
        valid[folder.name] = len(list(folder.glob("*.yaml")))
        total[folder.name] = valid[folder.name] + invalid
    suite = pathlib.Path(args.results) / "suite.json"
    labels = [solver["label"] for solver in json.load(open(suite))["solvers"]] if suite.exists() else []
    solvers = [label for label in labels if any(r["solver"] == label for r in runs)]
    solvers += [name for name in dict.fromkeys(r["solver"] for r in runs) if name not in solvers]
    sets = sorted({run["scenario"].rsplit("-", 1)[0] for run in runs})

    def number(value, digits):
        return "—" if math.isnan(value) else f"{value:.{digits}f}"

    def seconds(value):  # ms resolution below a second, where the sampling planner's runs are
        return number(value, 3 if value < 1 else 1)

    print("| set | valid / total in the set | solver | solved / run (95 % interval) | median time (s) "
          "| median L2 path (rad), solved | × straight line | median F, solved |")
    print("|---|---|---|---|---|---|---|---|")
    for problem_set in sets + ["all"]:
        in_set = sets if problem_set == "all" else [problem_set]
        counts = f"{sum(valid.get(x, 0) for x in in_set)} / {sum(total.get(x, 0) for x in in_set)}"
        for solver in solvers:
            group = [r for r in runs if r["solver"] == solver and r["scenario"].rsplit("-", 1)[0] in in_set]
            solved = [r for r in group if r["feasible"] and r["certified_collision_free"]]
            low, high = wilson(len(solved), len(group))
            known = [r for r in solved if r.get("joint_path_length") is not None]
            lengths = [r["joint_path_length"] for r in known]
            ratios = [r["joint_path_length"] / straight[r["scenario"]] for r in known]
            print(f"| {problem_set} | {counts} | {solver} | {len(solved)} / {len(group)} ({100 * low:.0f}–{100 * high:.0f} %) "
                  f"| {seconds(median([r['wall_seconds'] for r in group]))} | {number(median(lengths), 2)} "
                  f"| {number(median(ratios), 2)} | {number(median([r['fitness'] for r in solved]), 4)} |")

if __name__ == "__main__":
    main()
