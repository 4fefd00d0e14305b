"""sextic.Problem: loading, errors with their location, the primitives, batches, the forms."""

import hashlib
import math
import os
import threading
import time

import numpy as np
import pytest

import sextic
from conftest import PAPER, PAPER_G, cli_json, run_cli

# The paper scenario written out as a dict with the config's schema (configs/paper.yaml).
PAPER_DICT = {
    "name": "paper",
    "robot": {
        "convention": "modified",
        "dh": [
            {"a": 0, "alpha": 0, "d": 144, "offset": 0},
            {"a": 0, "alpha": "pi/2", "d": 0, "offset": "-pi/2"},
            {"a": -264, "alpha": 0, "d": 0, "offset": 0},
            {"a": -236, "alpha": 0, "d": 106, "offset": "-pi/2"},
            {"a": 0, "alpha": "pi/2", "d": 114, "offset": 0},
            {"a": 0, "alpha": "-pi/2", "d": 67, "offset": 0},
        ],
        "link_radius": 0,
    },
    "motion": {"start": ["2*pi/5", "pi/4", "pi/2", 0, 0, 0], "goal": ["-pi/5", "pi/4", "pi/4", 0, "pi/4", 0],
               "duration": 10, "samples": 101},
    "limits": {"velocity": 0.5, "acceleration": 0.4},
    "fitness": {"n1": 1, "n2": 0.005},
    "obstacles": [{"type": "box", "center": [-400, -200, 0], "size": [300, 200, 500]}],
    "bounds": {"lower": -12e-5, "upper": 12e-5},
    "collision": "superquadric",
}


def sample_points(problem, count, seed=3):
    """Points around the middle of the bounds, a mix of feasible and infeasible ones."""
    rng = np.random.default_rng(seed)
    lower, upper = problem.lower, problem.upper
    return rng.uniform(0.6 * lower, 0.6 * upper, size=(count, problem.dimension))


def test_bounds_and_shape(paper):
    assert paper.dimension == 6
    assert paper.name == "paper"
    np.testing.assert_array_equal(paper.lower, np.full(6, -12e-5))
    np.testing.assert_array_equal(paper.upper, np.full(6, 12e-5))
    assert paper.bounds == [(-12e-5, 12e-5)] * 6
    assert len(paper.sample_times) == 101 and paper.sample_times[-1] == 10.0
    assert paper.constraint_count == 13
    assert paper.checker == "superquadric"


def test_paper_g_fitness_matches_the_cli(paper, paper_g):
    # `sextic evaluate` prints the same evaluation; every field must agree exactly.
    done = run_cli("evaluate", PAPER, "--params", ",".join(repr(x) for x in paper_g), "--json")
    assert done.returncode == 0, done.stderr
    import json
    cli = json.loads(done.stdout)
    evaluation = paper.evaluate(paper_g)
    cli_eval = cli.get("evaluation", cli)
    for key, value in evaluation.items():
        assert cli_eval[key] == value, key
    assert evaluation["feasible"]
    assert paper.fitness(paper_g) == evaluation["fitness"] < 0
    assert paper.feasible(paper_g)


def test_from_dict_is_the_same_problem(paper, paper_g):
    problem = sextic.Problem.from_dict(PAPER_DICT)
    points = sample_points(paper, 50)
    np.testing.assert_array_equal(problem.fitness_batch(points), paper.fitness_batch(points))
    assert problem.evaluate(paper_g) == paper.evaluate(paper_g)
    assert sextic.Problem.paper().fitness(paper_g) == paper.fitness(paper_g)


def test_input_error_from_a_file_has_its_location(tmp_path):
    text = PAPER.read_text().replace("duration: 10", "duration: -3")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "duration: -3" in l)
    column = text.splitlines()[line - 1].index("-3") + 1
    with pytest.raises(sextic.InputError) as info:
        sextic.Problem.from_yaml(bad)
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.file, e.line, e.column, e.field) == (str(bad), line, column, "motion.duration")
    # The same one line as the command line's message.
    done = run_cli("plan", bad, "--out", tmp_path / "out")
    assert done.returncode == 2
    assert done.stderr.splitlines()[0] == "sextic: " + str(e)
    assert str(e).startswith(f"{bad}:{line}:{column}: motion.duration: ")


def test_input_error_from_a_dict_names_the_field():
    config = {**PAPER_DICT, "motion": {**PAPER_DICT["motion"], "samples": "many"}}
    with pytest.raises(sextic.InputError) as info:
        sextic.Problem.from_dict(config)
    e = info.value
    assert e.field == "motion.samples"
    assert e.file == "<dict>" and e.line is None and e.column is None
    assert str(e).startswith("<dict>: motion.samples: ")
    with pytest.raises(sextic.InputError) as info:
        sextic.Problem.from_dict({**PAPER_DICT, "obstacle": []})
    assert "obstacle" in str(info.value)


def test_missing_file_and_unknown_checker(tmp_path):
    with pytest.raises(sextic.InputError) as info:
        sextic.Problem.from_yaml(tmp_path / "none.yaml")
    assert info.value.file == str(tmp_path / "none.yaml")
    with pytest.raises(sextic.InputError) as info:
        sextic.Problem.from_yaml(PAPER, collision="superquadrik")
    assert "superquadric" in str(info.value)  # did you mean


def test_fitness_batch_equals_row_by_row(paper):
    points = sample_points(paper, 1000)
    expected = np.array([paper.fitness(g) for g in points])
    assert (expected < 0).sum() > 50 and (expected == 0).sum() > 50  # both kinds are in the batch
    for threads in (0, 1, 2, 3):
        np.testing.assert_array_equal(paper.fitness_batch(points, threads=threads), expected)
    # Any array-like of the right shape; row order kept.
    np.testing.assert_array_equal(paper.fitness_batch(points[::-1].tolist()), expected[::-1])
    assert paper.fitness_batch(np.zeros((0, 6))).shape == (0,)


def test_shape_errors(paper):
    with pytest.raises(ValueError, match="6 values"):
        paper.fitness([0.0] * 5)
    with pytest.raises(ValueError, match=r"\(N, 6\)"):
        paper.fitness_batch(np.zeros((4, 5)))
    with pytest.raises(ValueError):
        paper.fitness_batch(np.zeros(6))


def quintic_plus_g(q0, qf, duration, g, t):
    """q, qd, qdd of q0 + (qf - q0)(10 s^3 - 15 s^4 + 6 s^5) + G t^3 (t - T)^3, s = t / T, by
    NumPy's polynomials (docs/problem.md)."""
    P = np.polynomial.Polynomial
    s = P([0, 1 / duration])
    q = q0 + (qf - q0) * (10 * s**3 - 15 * s**4 + 6 * s**5) + g * P([0, 1]) ** 3 * P([-duration, 1]) ** 3
    return q(t), q.deriv(1)(t), q.deriv(2)(t)


def test_trajectory_is_the_sextic(paper, paper_g):
    start = np.array([2 * math.pi / 5, math.pi / 4, math.pi / 2, 0, 0, 0])
    goal = np.array([-math.pi / 5, math.pi / 4, math.pi / 4, 0, math.pi / 4, 0])
    times = np.linspace(0, 10, 37)
    q, qd, qdd = paper.trajectory(paper_g, times)
    assert q.shape == qd.shape == qdd.shape == (37, 6)
    for j in range(6):
        rq, rqd, rqdd = quintic_plus_g(start[j], goal[j], 10.0, paper_g[j], times)
        np.testing.assert_allclose(q[:, j], rq, rtol=0, atol=1e-12)
        np.testing.assert_allclose(qd[:, j], rqd, rtol=0, atol=1e-12)
        np.testing.assert_allclose(qdd[:, j], rqdd, rtol=0, atol=1e-12)
    np.testing.assert_allclose(q[0], start, atol=1e-15)
    np.testing.assert_allclose(q[-1], goal, atol=1e-12)
    # Default times: the samples; the maxima agree with evaluate's.
    q, qd, qdd = paper.trajectory(paper_g)
    assert q.shape == (101, 6)
    evaluation = paper.evaluate(paper_g)
    assert np.abs(qd).max() <= evaluation["max_velocity"] + 1e-12
    assert np.abs(qd).max() > 0.95 * evaluation["max_velocity"]


def test_end_effector_path_length_is_f_c(paper, paper_g):
    q, _, _ = paper.trajectory(paper_g)
    tips = paper.end_effector(q)
    assert tips.shape == (101, 3)
    np.testing.assert_array_equal(paper.end_effector(q[0]), tips[0])
    evaluation = paper.evaluate(paper_g)
    f_c = np.linalg.norm(np.diff(tips, axis=0), axis=1).sum()
    f_theta = np.abs(np.diff(q, axis=0)).sum()
    assert f_c == pytest.approx(evaluation["f_c"], rel=1e-12)
    assert f_theta == pytest.approx(evaluation["f_theta"], rel=1e-12)
    # The paper's fitness, eq. (13), from the parts (fp = fj = fs = 1 when feasible).
    assert evaluation["fitness"] == pytest.approx(-1 / (1 * f_theta + 0.005 * f_c), rel=1e-12)
    arm = paper.arm_points(q[0])
    np.testing.assert_allclose(arm[-1], tips[0], atol=1e-9)
    np.testing.assert_allclose(arm[0], [0, 0, 0], atol=1e-12)


def test_fk_matches_the_cli_and_the_end_effector(paper, paper_g):
    # Python's fk is the CLI's `sextic fk --json`, and its tool point is end_effector's.
    q = [0.3, 0.7, 1.1, -0.4, 0.2, 0.5]
    fk = paper.fk(q)
    np.testing.assert_array_equal(fk["tool"], paper.end_effector(q))
    assert len(fk["frames"]) == 6
    cli = cli_json("fk", PAPER, "--q", ",".join(map(str, q)), "--json")
    np.testing.assert_allclose(fk["tool"], cli["tool"], rtol=0, atol=1e-12)
    for mine, theirs in zip(fk["frames"], cli["frames"]):
        np.testing.assert_allclose(mine["origin"], theirs["origin"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(mine["rotation"], theirs["rotation"], rtol=0, atol=1e-12)
    assert [l["name"] for l in fk["links"]] == [l["name"] for l in cli["links"]]
    # The paper arm's first joint (modified DH, d = 144 mm, about z): frame 1's origin is (0, 0, 144)
    # and its rotation turns x by q1 about z, by hand.
    np.testing.assert_allclose(fk["frames"][0]["origin"], [0, 0, 144], atol=1e-12)
    c, s = math.cos(q[0]), math.sin(q[0])
    np.testing.assert_allclose(fk["frames"][0]["rotation"], [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-12)
    with pytest.raises(ValueError):
        paper.fk([0.0] * 5)


def test_kinematics_take_joint_angles_not_the_decision_vector():
    # A B-spline problem with a free duration has 57 decision variables for 7 joints: the
    # kinematics take the 7 angles.
    if not {"urdf", "fcl"} <= set(sextic.built_backends()):
        pytest.skip("needs the URDF and FCL back ends")
    problem = sextic.Problem.from_yaml(
        PAPER.parent / "motionbenchmaker/panda/box_panda/box_panda-0001.yaml")
    assert problem.dimension == 57
    start = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    tip = problem.end_effector(start)
    assert tip.shape == (3,)
    np.testing.assert_array_equal(problem.fk(start)["tool"], tip)
    assert problem.arm_points(start).shape[1] == 3
    assert problem.end_effector(np.array([start, start])).shape == (2, 3)


def test_constrained_form(paper, paper_g):
    cost, c = paper.constrained(paper_g)
    np.testing.assert_array_equal(c, paper.constraints(paper_g))
    evaluation = paper.evaluate(paper_g)
    assert cost == pytest.approx(evaluation["f_theta"] + 0.005 * evaluation["f_c"], rel=1e-12)
    assert cost == paper.cost(paper_g)
    assert c[0] == pytest.approx(-evaluation["min_clearance"], rel=1e-9)
    np.testing.assert_allclose(c[1:7], np.array(evaluation["max_velocity_per_joint"]) / 0.5 - 1, rtol=1e-12)
    np.testing.assert_allclose(c[7:13], np.array(evaluation["max_acceleration_per_joint"]) / 0.4 - 1, rtol=1e-12)
    assert (c <= 0).all()
    over = [0.0, 12e-5, 0.0, 0.0, 0.0, 0.0]  # breaks joint 2's acceleration limit
    assert paper.constraints(over)[8] > 0


def test_penalty_gradient_against_finite_differences(paper):
    # G = 0 (the quintic) is in collision, so the separation terms are active; the second point
    # breaks joint 1's velocity limit, so a limit term is.
    in_collision = np.zeros(6)
    over_limit = np.array([-6e-5, 3e-5, 2e-5, -1e-5, 1e-5, 0.0])
    assert paper.evaluate(in_collision)["collision"]
    assert paper.constraints(over_limit)[1] > 0
    for g in (in_collision, over_limit):
        value, gradient = paper.penalty(g, weight=1.0)
        assert value == paper.penalty(g, gradient=False)
        h = 1e-9
        for j in range(6):
            e = np.zeros(6)
            e[j] = h
            numeric = (paper.penalty(g + e, gradient=False) - paper.penalty(g - e, gradient=False)) / (2 * h)
            assert gradient[j] == pytest.approx(numeric, rel=1e-5, abs=1e-6 * np.abs(gradient).max())
        # A higher weight raises the penalty part only: by 9 times it at weight 10.
        smooth_cost = paper.penalty(g, weight=0.0, gradient=False)
        assert paper.penalty(g, weight=10.0, gradient=False) - smooth_cost == \
            pytest.approx(10 * (value - smooth_cost), rel=1e-12)


def overlap_in_time(work):
    """Whether two threads' calls overlap in time: with the GIL held through a call, the other
    thread cannot even take its start time until the call returns, whatever the load."""
    spans = [[], []]

    def run(k):
        for _ in range(20):
            start = time.perf_counter()
            work()
            spans[k].append((start, time.perf_counter()))

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return any(a0 < b1 and b0 < a1 for a0, a1 in spans[0] for b0, b1 in spans[1])


def parallel_speedups(works, enough, seconds=15.0):
    """For each function in `works`: the best time of two threads doing it at once over the best
    time of doing it twice in a row, over tries taken in turn until the first work's ratio is below
    `enough` or `seconds` have passed (the machine is shared by others; the best of each is its
    time in a quiet moment). The two threads live through all tries (a new thread
    starts on its parent's core, and under load it may stay there for longer than one try)."""
    start, finish = threading.Barrier(3), threading.Barrier(3)
    job = [None]

    def worker():
        while True:
            start.wait()
            if job[0] is None:
                return
            job[0]()
            finish.wait()

    threads = [threading.Thread(target=worker) for _ in range(2)]
    for t in threads:
        t.start()

    def timed(f):
        begin = time.perf_counter()
        f()
        return time.perf_counter() - begin

    def parallel():
        start.wait()
        finish.wait()

    best = {name: {"serial": math.inf, "parallel": math.inf} for name in works}
    ratios = lambda: {name: b["parallel"] / b["serial"] for name, b in best.items()}
    first = next(iter(works))
    deadline = time.perf_counter() + seconds
    try:
        for _ in range(1000):
            for name, work in works.items():
                best[name]["serial"] = min(best[name]["serial"], timed(lambda: (work(), work())))
                job[0] = work
                best[name]["parallel"] = min(best[name]["parallel"], timed(parallel))
            if ratios()[first] < enough or time.perf_counter() > deadline:
                break
    finally:
        job[0] = None
        start.wait()
        for t in threads:
            t.join()
    return ratios()


def test_gil_is_released(paper):
    """Two Python threads evaluating at once overlap in time (single calls and batches), which they
    can only if the GIL is released (with it held they would take turns)."""
    if (os.cpu_count() or 1) < 2:
        pytest.skip("needs two cores")
    # Points near the paper's G, feasible or nearly: each is evaluated in full (no early exit).
    rng = np.random.default_rng(5)
    points = np.array(PAPER_G) * rng.uniform(0.9, 1.1, size=(1500, 6))
    # Single calls on a scenario with 20 times the samples: a paper call (a few microseconds) is
    # shorter than handing the GIL from one thread to the other, which would hide the overlap.
    fine = sextic.Problem.from_dict({**PAPER_DICT, "motion": {**PAPER_DICT["motion"], "samples": 2001}})

    def batch():
        paper.fitness_batch(points, threads=1)

    def loop():
        for g in points[:40]:
            fine.fitness(g)

    for work in (batch, loop):
        assert overlap_in_time(work), work.__name__

    # How much faster two threads are than one is a report, not an assertion (it depends on the
    # machine's load): printed beside a control, two threads hashing a buffer, which CPython does
    # without the GIL. The overlap above is what shows the GIL released.
    buffer = bytes(4 << 20)

    def control():
        hashlib.sha256(buffer).digest()

    ratios = parallel_speedups({"batch": batch, "control": control}, enough=0.8)
    print(f"two threads' time over one's: {ratios} (below 1: faster together)")


def test_bad_arguments_get_one_clear_line(paper, paper_g):
    # A negative thread count was pybind11's TypeError with the whole array in it.
    points = np.tile(paper_g, (5, 1))
    with pytest.raises(ValueError, match=r"^threads: expected 0 \(one per core\) or a count from 1 to 256, got -1$"):
        paper.fitness_batch(points, threads=-1)
    with pytest.raises(ValueError, match="got 100000"):
        paper.fitness_batch(points, threads=100000)
    # A NaN in row 3 named by its row and column (it was "G of joint 1", whichever row).
    points[3, 2] = np.nan
    with pytest.raises(ValueError, match=r"^points\[3, 2\]: not a finite number \(nan\)$"):
        paper.fitness_batch(points)
    points[3, 2] = np.inf
    with pytest.raises(ValueError, match=r"^points\[3, 2\]: not a finite number \(inf\)$"):
        paper.fitness_batch(points)


def test_trajectory_is_defined_on_the_motion_only(paper, paper_g):
    # Beyond [0, T] the sextic runs off (1e11 rad at 1000 s) and NaN came back silently.
    for bad, index in (([0.0, 5.0, 10.0 + 1e-9], 2), ([-1e-12], 0), ([1e3], 0), ([0.0, np.nan], 1), ([np.inf], 0)):
        with pytest.raises(ValueError, match=rf"^times\[{index}\]: .* s is outside the motion \[0, T\], T = 10.0 s$"):
            paper.trajectory(paper_g, bad)
    q, _, _ = paper.trajectory(paper_g, [0.0, 10.0])  # both ends are in
    assert np.isfinite(q).all()
