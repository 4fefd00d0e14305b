#!/usr/bin/env python3
"""The bench's OMPL benchmark logs read back by OMPL's own ompl_benchmark_statistics (ompl-demos):
the Planner Arena database holds every run, per configuration, with the same solved flags, fitness
and evaluations as the bench's runs.jsonl.

usage: check_planner_arena.py SEXTIC SOURCE_DIR WORK_DIR [--with-ompl]"""
import json
import os
import shutil
import sqlite3
import subprocess
import sys

sextic, source, work = sys.argv[1:4]
with_ompl = "--with-ompl" in sys.argv
statistics = shutil.which("ompl_benchmark_statistics")
if not statistics:
    print("ompl_benchmark_statistics not installed (Debian package ompl-demos); skipped")
    sys.exit(77)

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
solvers = ["  - {label: ga, optimizer: ga, options: {generations: 3}}"]
if with_ompl:
    solvers.append("  - {label: ompl, optimizer: ompl, options: {planner: RRTConnect}}")
suite = os.path.join(work, "arena.yaml")
with open(suite, "w") as f:
    f.write("name: arena\nseed: 5\nseeds: 2\nscenarios:\n  - %s/configs/paper.yaml\nsolvers:\n%s\n"
            "budgets:\n  - {max_evaluations: 400}\n" % (source, "\n".join(solvers)))
out = os.path.join(work, "bench")
subprocess.run([sextic, "bench", suite, "--out", out, "--quiet", "--threads", "2"], check=True)
log = os.path.join(out, "ompl", "paper.log")
database = os.path.join(work, "arena.db")
subprocess.run([statistics, "-d", database, log], check=True, cwd=work, stdout=subprocess.DEVNULL)

runs = [json.loads(line) for line in open(os.path.join(out, "runs.jsonl"))]
db = sqlite3.connect(database)
rows = db.execute("select p.name, r.solved, r.fitness, r.evaluations from runs r "
                  "join plannerConfigs p on r.plannerid = p.id").fetchall()
assert len(rows) == len(runs) == 2 * len(solvers), (len(rows), len(runs))
by_label = {}
for r in runs:
    by_label.setdefault(r["solver"], []).append(r)
for label, group in by_label.items():
    mine = sorted((int(bool(r["feasible"])), r["evaluations"]) for r in group)
    theirs = sorted((int(s), int(e)) for name, s, f, e in rows if name == label)
    assert mine == theirs, (label, mine, theirs)
    fitness = sorted(round(r["fitness"], 6) for r in group)
    arena = sorted(round(f, 6) for name, s, f, e in rows if name == label)
    assert fitness == arena, (label, fitness, arena)
print("Planner Arena database: %d runs of %d configurations, as the bench's runs.jsonl" % (len(rows), len(by_label)))
