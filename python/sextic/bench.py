"""Method comparisons (docs/bench.md) from Python: run a suite, load its runs as a DataFrame."""

import json as _json
import math as _math
import os as _os

from . import _sextic

__all__ = ["run", "load", "summary", "summarize"]


def run(suite, out=None, threads=0, resume=False, progress=None):
    """Runs a suite file as ``sextic bench SUITE --out OUT --threads N`` does, writing the same
    files by the same code in ``out`` (default results/bench/<suite name>): runs.jsonl,
    suite.json, manifest.json, summary.csv, summary.md, ompl/, report.html, replays/ and, with
    SciPy, statistics.md, statistics.json and ioh/. Solvers registered from Python run beside the
    built-in ones. ``progress(done, total, elapsed_seconds)`` is called after every finished run.
    Ctrl-C (here or in a Python solver) stops the bench with its finished runs saved and raises
    KeyboardInterrupt; continue with resume=True. Returns a dict: suite, out, planned, skipped,
    ran, failed, interrupted, statistics ("written", "python_missing" or "failed")."""
    return _sextic._bench_run(_os.fspath(suite), None if out is None else _os.fspath(out), threads,
                              resume, progress)


def summarize(directory):
    """Rewrites a bench folder's summary, report, replays and statistics from its runs.jsonl, as
    ``sextic bench summarize DIR`` does (which also reads folders of Python solvers). Returns a
    dict: out, statistics."""
    return _sextic._bench_summarize(_os.fspath(directory))


def _number(value):
    return _math.inf if value is None else value  # runs.jsonl writes non-finite numbers as null


def load(directory):
    """The runs of a bench folder as a pandas DataFrame, one row per run (runs.jsonl's fields).

    Columns: run_id, scenario, solver, optimizer, budget (index into the suite's budgets),
    max_evaluations, max_seconds, seed_index, seed, feasible, certified_collision_free, fitness,
    f_theta, f_c, joint_path_length (NaN in logs written before it), min_distance, evaluations,
    clipped_evaluations (0 unless the solver asked for points outside the bounds), wall_seconds, stop_reason, error, params (arrays),
    history (lists of [evaluations, seconds, best_fitness]). Non-finite numbers (null in the
    file) are inf.
    """
    import numpy as np
    import pandas as pd

    directory = _os.fspath(directory)
    with open(_os.path.join(directory, "suite.json"), encoding="utf-8") as f:
        suite = _json.load(f)
    budgets = suite.get("budgets", [])
    rows = []
    lines = {}
    path = _os.path.join(directory, "runs.jsonl")
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            if not line.endswith("\n"):
                break  # cut short by a kill, as the C++ reader treats it
            if not line.strip():
                continue
            r = _json.loads(line)
            if r["run_id"] in lines:  # as the C++ reader: a run counted twice would inflate every count
                raise ValueError(f"{path}:{number}: run_id: run {r['run_id']} is already on line "
                                 f"{lines[r['run_id']]}: a run may appear once; remove the extra line")
            lines[r["run_id"]] = number
            b = budgets[r["budget"]] if r["budget"] < len(budgets) else {}
            rows.append({
                "run_id": r["run_id"], "scenario": r["scenario"], "solver": r["solver"],
                "optimizer": r["optimizer"], "budget": r["budget"],
                "max_evaluations": b.get("max_evaluations"), "max_seconds": b.get("max_seconds"),
                "seed_index": r["seed_index"], "seed": r["seed"], "feasible": r["feasible"],
                "certified_collision_free": r["certified_collision_free"],
                "fitness": _number(r["fitness"]), "f_theta": _number(r["f_theta"]),
                "f_c": _number(r["f_c"]), "joint_path_length": (_number(r["joint_path_length"]) if "joint_path_length" in r
                                      else _math.nan),  # logs written before it
                "min_distance": _number(r["min_distance"]),
                "evaluations": r["evaluations"], "clipped_evaluations": r.get("clipped_evaluations", 0),
                "wall_seconds": r["wall_seconds"],
                "stop_reason": r["stop_reason"], "error": r.get("error", ""),
                "params": np.array(r["params"], dtype=float),
                "history": [[h[0], h[1], _number(h[2])] for h in r["history"]],
            })
    columns = ["run_id", "scenario", "solver", "optimizer", "budget", "max_evaluations", "max_seconds",
               "seed_index", "seed", "feasible", "certified_collision_free", "fitness", "f_theta", "f_c",
               "joint_path_length", "min_distance", "evaluations", "clipped_evaluations", "wall_seconds", "stop_reason",
               "error", "params", "history"]
    return pd.DataFrame(rows, columns=columns)


def summary(directory):
    """summary.csv of a bench folder (one row per scenario, solver and budget) as a DataFrame."""
    import pandas as pd

    return pd.read_csv(_os.path.join(_os.fspath(directory), "summary.csv"))
