"""Solvers from Python: SciPy on the problem, and Python solvers registered beside the built-in
ones, run under sextic.plan with the Objective counting, keeping the best and enforcing the budget."""

import numpy as np
import pytest
from scipy.optimize import differential_evolution

import sextic
from conftest import PAPER


def test_scipy_differential_evolution_finds_a_feasible_trajectory(paper):
    result = differential_evolution(paper.fitness, paper.bounds, seed=1, maxiter=40, popsize=10,
                                    polish=False, tol=0)
    evaluation = paper.evaluate(result.x)
    assert evaluation["feasible"] and not evaluation["collision"]
    assert result.fun == evaluation["fitness"] < -0.05
    # The same run on whole populations (SciPy's vectorized mode) finds the same point.
    batch = differential_evolution(lambda X: paper.fitness_batch(X.T), paper.bounds, seed=1, maxiter=40,
                                   popsize=10, polish=False, tol=0, vectorized=True, updating="deferred")
    assert paper.evaluate(batch.x)["feasible"]


class RandomSearch:
    """Uniform random points in the bounds, a batch at a time (a test solver)."""

    calls = []

    def __init__(self, batch, scale):
        self.batch = batch
        self.scale = scale

    def minimize(self, objective, seed):
        RandomSearch.calls.append((self.batch, self.scale, seed))
        rng = np.random.default_rng(seed)
        lower, upper = objective.lower * self.scale, objective.upper * self.scale
        seen = []
        while not objective.done():
            points = rng.uniform(lower, upper, size=(self.batch, objective.dimension))
            fitness = objective.evaluate_batch(points)
            seen.append((points, fitness))
            objective.record_generation(len(seen) - 1, fitness)
        RandomSearch.seen = seen
        RandomSearch.objective = objective
        return ("iteration_limit", "batches")


sextic.register_optimizer("test_random", RandomSearch,
                          options={"batch": (40, "points per batch"), "scale": 0.6})


def test_python_solver_runs_under_plan(paper):
    result = sextic.plan(paper, optimizer="test_random", options={"batch": 30}, max_evaluations=100, seed=9)
    assert RandomSearch.calls[-1] == (30, 0.6, 9)
    # Counted, budgeted, best kept by the Objective: 4 batches of 30, the last one cut to 10.
    assert result.evaluations == 100
    assert result.stop_reason == "max_evaluations"
    points = np.vstack([p for p, _ in RandomSearch.seen])
    fitness = np.concatenate([f for _, f in RandomSearch.seen])
    assert len(fitness) == 120 and np.isinf(fitness[100:]).all()
    np.testing.assert_array_equal(fitness[:100], paper.fitness_batch(points[:100]))
    best = int(np.argmin(fitness[:100]))
    np.testing.assert_array_equal(result.params, points[best])
    assert result.fitness == fitness[best]
    assert result.evaluation == paper.evaluate(points[best])
    assert [g["generation"] for g in result.generations] == [0, 1, 2, 3]
    assert result.generations[0]["best_fitness"] == fitness[:30].min()
    # The history is the best so far at each improvement.
    running = np.minimum.accumulate(fitness[:100])
    improved = [i + 1 for i in range(100) if i == 0 or running[i] < running[i - 1]]
    assert [h["evaluations"] for h in result.history] == improved
    # Reproducible: the same seed gives the same run.
    again = sextic.plan(paper, optimizer="test_random", options={"batch": 30}, max_evaluations=100, seed=9)
    np.testing.assert_array_equal(again.params, result.params)
    # The objective is lent for the run only.
    with pytest.raises(RuntimeError, match="finished run"):
        RandomSearch.objective(points[0])


def test_python_solver_is_listed_with_its_options():
    entry = next(o for o in sextic.optimizers() if o["name"] == "test_random")
    assert entry["python"] and entry["description"].startswith("Uniform random points")
    assert [(o["name"], o["type"], o["default"]) for o in entry["options"]] == [("batch", "int", 40), ("scale", "real", 0.6)]
    with pytest.raises(sextic.InputError) as info:
        sextic.plan(sextic.Problem.paper(), optimizer="test_random", options={"batch": 2.5}, max_evaluations=10)
    assert info.value.field == "optimizer.options.batch"
    with pytest.raises(ValueError, match="registered already"):
        sextic.register_optimizer("ga", RandomSearch)
    with pytest.raises(ValueError, match="other options"):
        sextic.register_optimizer("test_random", RandomSearch, options={"batch": 3})
    # A name goes into suite files, -o options and result folders: "", "my solver", "a/b" were accepted.
    for bad in ("", "my solver", "a/b", "1st", "x" * 65, "tab\tname", "dé"):
        with pytest.raises(ValueError, match=r"^register_optimizer: name .*: a solver's name is a letter followed by"):
            sextic.register_optimizer(bad, RandomSearch)
        assert all(o["name"] != bad for o in sextic.optimizers())
    sextic.register_optimizer("test-dash_2", RandomSearch)
    assert any(o["name"] == "test-dash_2" for o in sextic.optimizers())


class ScalarDescent:
    """Coordinate steps from the middle, one evaluation at a time; uses the forms (a test solver)."""

    def __init__(self):
        pass

    def minimize(self, objective, seed):
        x = (objective.lower + objective.upper) / 2
        best = objective(x)
        cost, c = objective.constrained(x)
        value, gradient = objective.penalty(x)
        ScalarDescent.forms = (cost, c, value, gradient)
        step = (objective.upper - objective.lower) / 8
        while not objective.done():
            improved = False
            for j in range(objective.dimension):
                for sign in (1, -1):
                    y = x.copy()
                    y[j] += sign * step[j]
                    f = objective(y)
                    if f < best:
                        x, best, improved = y, f, True
            if not improved:
                step /= 2
                if step.max() < 1e-9:
                    return "converged"
        return "budget"


def test_scalar_python_solver_and_forms(paper):
    sextic.register_optimizer("test_descent", ScalarDescent)
    result = sextic.plan(paper, optimizer="test_descent", max_evaluations=60, seed=1)
    assert result.evaluations == 60  # objective(x), constrained and penalty each count once
    cost, c, value, gradient = ScalarDescent.forms
    middle = np.zeros(6)
    expected_cost, expected_c = paper.constrained(middle)
    assert cost == expected_cost
    np.testing.assert_array_equal(c, expected_c)
    expected_value, expected_gradient = paper.penalty(middle)
    assert value == expected_value
    np.testing.assert_array_equal(gradient, expected_gradient)


class Failing:
    def minimize(self, objective, seed):
        objective(objective.lower)
        raise ZeroDivisionError("solver bug")


def test_python_solver_errors_propagate(paper):
    sextic.register_optimizer("test_failing", Failing)
    with pytest.raises(ZeroDivisionError, match="solver bug"):
        sextic.plan(paper, optimizer="test_failing", max_evaluations=10)


def test_bad_stop_reason_is_reported(paper):
    class Odd:
        def minimize(self, objective, seed):
            return 42

    sextic.register_optimizer("test_odd", Odd)
    with pytest.raises(TypeError, match="must return None, a str"):
        sextic.plan(paper, optimizer="test_odd", max_evaluations=10)


class Outside:
    """Evaluates points outside the bounds (a test solver that breaks the rules)."""

    def minimize(self, objective, seed):
        x = np.zeros(objective.dimension)
        x[0] = objective.upper[0] * 5
        objective(x)
        objective.evaluate_batch(np.array([x, np.zeros(objective.dimension), -x]))
        objective.constrained(x)
        objective.penalty(x)
        return "converged"


def test_the_objective_owns_the_bounds_for_python_solvers(paper):
    # Issue 28: a point outside objective.bounds was evaluated as it was and returned as the
    # run's result; in a bench it beat cmaes, which keeps to the bounds.
    sextic.register_optimizer("test_outside", Outside)
    result = sextic.plan(paper, optimizer="test_outside", max_evaluations=100, seed=1)
    assert result.evaluations == 6
    assert result.clipped_evaluations == 5  # all but the zero row
    lower, upper = np.array(paper.lower), np.array(paper.upper)
    assert (result.params >= lower).all() and (result.params <= upper).all()
    clamped = np.zeros(6)
    clamped[0] = upper[0]
    candidates = {tuple(clamped): paper.fitness(clamped), tuple(np.zeros(6)): paper.fitness(np.zeros(6)),
                  tuple(-clamped): paper.fitness(-clamped)}
    best = min(candidates, key=candidates.get)
    np.testing.assert_array_equal(result.params, best)
    assert result.fitness == candidates[best]
    assert result.json["clipped_evaluations"] == 5
    # In a bench, runs.jsonl and sextic.bench.load carry the count.
    import pathlib, tempfile
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "outside.yaml"
        suite.write_text(f"name: outside\nseed: 1\nseeds: 1\nscenarios:\n  - {PAPER}\n"
                         "solvers:\n  - {label: out, optimizer: test_outside}\n  - {label: ga, optimizer: ga}\n"
                         "budgets:\n  - {max_evaluations: 100}\n")
        sextic.bench.run(suite, out=pathlib.Path(tmp) / "out", threads=1)
        frame = sextic.bench.load(pathlib.Path(tmp) / "out").set_index("solver")
        assert frame.loc["out", "clipped_evaluations"] == 5 and frame.loc["ga", "clipped_evaluations"] == 0
    # The built-in solvers keep to the bounds.
    assert sextic.plan(paper, optimizer="ga", max_evaluations=200, seed=1).clipped_evaluations == 0
