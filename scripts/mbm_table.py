#!/usr/bin/env python3
"""The MotionBenchMaker table of docs/motionbenchmaker.md from a bench folder.

    scripts/mbm_table.py RESULTS_DIR [--problems configs/motionbenchmaker/panda]

Per problem set and solver: problems solved (feasible and certified collision-free over continuous
time) of those run, with a 95 % Wilson interval; the invalid problems of the set, which are not run;
the median wall time of a run (every run, solved or not: the time from the loaded problem to its
evaluated result); and, among solved runs, the median joint-space path length (L2, rad; VAMP's cost),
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
    invalid = {}
    for folder in sorted(problems.iterdir()):
        log = folder / "invalid.jsonl"
        if log.exists():
            invalid[folder.name] = sum(1 for line in open(log) if line.strip())
    solvers = list(dict.fromkeys(run["solver"] for run in runs))
    sets = sorted({run["scenario"].rsplit("-", 1)[0] for run in runs})
    print("| set | solver | solved / run (95 % interval) | invalid in set | median time (s) | median L2 path (rad), solved | × straight line | median F, solved |")
    print("|---|---|---|---|---|---|---|---|")
    totals = {solver: [0, 0] for solver in solvers}
    for problem_set in sets + ["all"]:
        for solver in solvers:
            group = [r for r in runs if r["solver"] == solver and (problem_set == "all" or r["scenario"].rsplit("-", 1)[0] == problem_set)]
            solved = [r for r in group if r["feasible"] and r["certified_collision_free"]]
            low, high = wilson(len(solved), len(group))
            lengths = [r["joint_path_length"] for r in solved if r.get("joint_path_length") is not None]
            ratios = [r["joint_path_length"] / straight[r["scenario"]] for r in solved if r.get("joint_path_length") is not None]
            invalid_count = sum(invalid.values()) if problem_set == "all" else invalid.get(problem_set, 0)
            print(f"| {problem_set} | {solver} | {len(solved)} / {len(group)} ({100 * low:.0f}–{100 * high:.0f} %) | {invalid_count} "
                  f"| {median([r['wall_seconds'] for r in group]):.1f} | {median(lengths):.2f} | {median(ratios):.3f} "
                  f"| {median([r['fitness'] for r in solved]):.4f} |")


if __name__ == "__main__":
    main()
