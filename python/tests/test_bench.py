"""sextic.bench: the CLI's bench runs to the last bit, a Python solver in a bench, the DataFrame."""

import json

import numpy as np
import pytest

import sextic
from conftest import PAPER, run_cli


def write_suite(path, solvers, seeds=2, evaluations=300):
    lines = [f"name: {path.stem}", "seed: 11", f"seeds: {seeds}", "scenarios:", f"  - {PAPER}", "solvers:"]
    lines += [f"  - {s}" for s in solvers]
    lines += ["budgets:", f"  - {{max_evaluations: {evaluations}}}", "checkpoints: [100, 300]"]
    path.write_text("\n".join(lines) + "\n")
    return path


def runs_by_id(directory):
    with open(directory / "runs.jsonl") as f:
        return {r["run_id"]: r for r in map(json.loads, f)}


def test_bench_run_is_bit_identical_to_the_cli(tmp_path):
    suite = write_suite(tmp_path / "ga_only.yaml", ["{label: ga, optimizer: ga}",
                                                    "{label: ga_small, optimizer: ga, options: {population: 20}}"])
    summary = sextic.bench.run(suite, out=tmp_path / "py", threads=2)
    assert summary["planned"] == summary["ran"] == 4 and summary["failed"] == 0
    done = run_cli("bench", suite, "--out", tmp_path / "cli", "--threads", 1, "--quiet")
    assert done.returncode == 0, done.stderr
    py, cli = runs_by_id(tmp_path / "py"), runs_by_id(tmp_path / "cli")
    assert py.keys() == cli.keys()
    for run_id, run in py.items():
        for key in ("params", "fitness", "evaluations", "stop_reason", "seed", "feasible"):
            assert run[key] == cli[run_id][key], (run_id, key)
    for name in ("summary.csv", "summary.md", "suite.json"):
        assert (tmp_path / "py" / name).exists()


class Sampler:
    """Random points near the middle of the bounds, in batches (a test solver)."""

    def __init__(self, batch):
        self.batch = batch

    def minimize(self, objective, seed):
        rng = np.random.default_rng(seed)
        while not objective.done():
            objective.evaluate_batch(rng.uniform(0.5 * objective.lower, 0.5 * objective.upper,
                                                 size=(self.batch, objective.dimension)))
        return "converged"


def test_python_solver_in_a_bench(tmp_path):
    sextic.register_optimizer("test_sampler", Sampler, options={"batch": 25})
    suite = write_suite(tmp_path / "mixed.yaml", ["{label: ga, optimizer: ga}",
                                                  "{label: sampler, optimizer: test_sampler, options: {batch: 50}}"],
                        seeds=3, evaluations=200)
    seen = []
    summary = sextic.bench.run(suite, out=tmp_path / "out", threads=2,
                               progress=lambda done, total, elapsed: seen.append((done, total)))
    assert summary["ran"] == 6 and summary["failed"] == 0 and not summary["interrupted"]
    assert sorted(seen) == [(i, 6) for i in range(1, 7)]
    frame = sextic.bench.load(tmp_path / "out")
    assert len(frame) == 6
    assert sorted(frame["solver"].unique()) == ["ga", "sampler"]
    sampler = frame[frame["solver"] == "sampler"]
    assert (sampler["evaluations"] == 200).all() and (sampler["stop_reason"] == "max_evaluations").all()
    assert (frame["max_evaluations"] == 200).all()
    # Each bench run is the run sextic.plan makes with its seed and budget.
    problem = sextic.Problem.from_yaml(PAPER)
    for _, run in sampler.iterrows():
        again = sextic.plan(problem, optimizer="test_sampler", options={"batch": 50}, seed=run["seed"],
                            max_evaluations=200)
        np.testing.assert_array_equal(again.params, run["params"])
        assert again.fitness == run["fitness"]
    table = sextic.bench.summary(tmp_path / "out")
    assert set(table["solver"]) == {"ga", "sampler"}
    # The files `sextic bench` writes, by the same code (issue 28: only the runs and summary were).
    out = tmp_path / "out"
    assert summary["statistics"] == "written"
    for name in ("manifest.json", "summary.csv", "summary.md", "report.html", "statistics.md", "statistics.json"):
        assert (out / name).is_file(), name
    assert list((out / "replays").glob("*.html")) and (out / "ioh").is_dir()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["command"][0] == "sextic.bench.run" and manifest["sextic"]["version"]
    assert "sampler" in (out / "report.html").read_text()
    # summary.md's advice works for a folder with a Python solver: the CLI's summarize (it said
    # "unknown optimizer 'test_sampler'"), and the same from Python.
    (out / "statistics.md").unlink()
    done = run_cli("bench", "summarize", out)
    assert done.returncode == 0, done.stderr
    assert (out / "statistics.md").is_file()
    assert sextic.bench.summarize(out) == {"out": str(out), "statistics": "written"}
    # Resuming a finished bench runs nothing more.
    assert sextic.bench.run(suite, out=tmp_path / "out", resume=True)["ran"] == 0


def test_failing_python_solver_is_a_failed_run(tmp_path):
    class Broken:
        def minimize(self, objective, seed):
            raise RuntimeError("broken on purpose")

    sextic.register_optimizer("test_broken", Broken)
    suite = write_suite(tmp_path / "broken.yaml", ["{label: broken, optimizer: test_broken}"], seeds=1)
    summary = sextic.bench.run(suite, out=tmp_path / "out", threads=1)
    assert summary["failed"] == 1
    frame = sextic.bench.load(tmp_path / "out")
    assert "broken on purpose" in frame["error"][0] and not frame["feasible"][0]


def test_bad_suite_is_an_input_error(tmp_path):
    suite = write_suite(tmp_path / "bad.yaml", ["{label: x, optimizer: no_such_solver}"])
    with pytest.raises(sextic.InputError) as info:
        sextic.bench.run(suite, out=tmp_path / "out")
    assert info.value.file == str(suite) and info.value.line == 7


class InterruptedOnce:
    """Raises KeyboardInterrupt in its second run, as Ctrl-C in a Python solver's code does."""

    runs = 0

    def minimize(self, objective, seed):
        InterruptedOnce.runs += 1
        objective(np.zeros(objective.dimension))
        if InterruptedOnce.runs == 2:
            raise KeyboardInterrupt
        while not objective.done():
            objective(np.zeros(objective.dimension))
        return "converged"


def test_ctrl_c_in_a_python_solver_interrupts_the_bench(tmp_path):
    # Issue 28: the interrupted run was logged as a failed run ("KeyboardInterrupt", 0 evaluations),
    # bench.run returned interrupted: False, and resume=True then skipped it.
    sextic.register_optimizer("test_interrupted", InterruptedOnce)
    suite = write_suite(tmp_path / "ctrl_c.yaml", ["{label: once, optimizer: test_interrupted}"], seeds=4,
                        evaluations=50)
    with pytest.raises(KeyboardInterrupt):
        sextic.bench.run(suite, out=tmp_path / "out", threads=1)
    logged = runs_by_id(tmp_path / "out")
    assert len(logged) == 1  # the first run; the second was interrupted, no more were started
    assert all(r["stop_reason"] == "max_evaluations" and "error" not in r for r in logged.values())
    summary = sextic.bench.run(suite, out=tmp_path / "out", threads=1, resume=True)
    assert summary["skipped"] == 1 and summary["ran"] == 3 and summary["failed"] == 0
    assert not summary["interrupted"]
    assert len(runs_by_id(tmp_path / "out")) == 4
    # Under plan, the same interruption is raised as it was (nothing is returned).
    InterruptedOnce.runs = 1
    with pytest.raises(KeyboardInterrupt):
        sextic.plan(sextic.Problem.from_yaml(PAPER), optimizer="test_interrupted", max_evaluations=50)
