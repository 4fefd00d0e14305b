#!/usr/bin/env python3
"""Statistics for a `sextic bench` folder (suite.json, runs.jsonl), with SciPy:

    bench_stats.py BENCH_DIR [--alpha 0.05] [--seed 2024] [--resamples 10000] [--ert-replicates 1000]

`sextic bench` and `sextic bench summarize` run it after writing summary.md. It writes

- statistics.json   every number below, for other tools;
- statistics.md     per scenario and budget: intervals and the pairwise tests;
- summary.md        its "Findings" block (between the bench_stats markers) in words;
- plots/cd_b<K>.png the critical-difference diagram of budget K (needs 2+ scenarios, 3+ solvers);
- ioh/              the runs in the IOHprofiler data format, for IOHanalyzer.

Per scenario and budget, on the final F of each run (an infeasible run counts as F = 0, as in the
summary): two-sided Mann-Whitney U for every pair of solver configurations, Holm-corrected over the
pairs, with the Vargha-Delaney A12; percentile-bootstrap 95 % intervals of the median F and of the
ERT (simulated restarts, as in COCO); Wilson intervals of the feasible and certified rates. Across
scenarios, per budget: the Friedman test on the per-scenario ranks of median F, Nemenyi's critical
difference and Holm-corrected Wilcoxon signed-rank tests. Multi-objective configurations (runs with a
front) also get the median hypervolume with its bootstrap interval and pairwise Mann-Whitney U on
the hypervolume, Holm over those pairs. docs/bench.md explains each one.
"""
import argparse
import json
import math
import os
import re
import shutil
import sys
import zlib
from collections import defaultdict
from pathlib import Path

import numpy as np
from scipy import stats

BEGIN = "<!-- bench_stats:begin -->"
END = "<!-- bench_stats:end -->"


# ---------------------------------------------------------------------------------------------
# Reading a bench folder


def load(bench):
    suite = json.loads((bench / "suite.json").read_text())
    runs, lines = [], {}
    for number, line in enumerate((bench / "runs.jsonl").read_text().splitlines(), start=1):
        if not line.strip():
            continue
        run = json.loads(line)
        if run["run_id"] in lines:  # a run counted twice would inflate every count (sextic refuses it too)
            sys.exit(f"{bench / 'runs.jsonl'}:{number}: run_id: run {run['run_id']} is already on line "
                     f"{lines[run['run_id']]}: a run may appear once; remove the extra line")
        lines[run["run_id"]] = number
        runs.append(run)
    return suite, runs


def recorded_best_known(scenario):
    """The scenario's recorded best fitness, as suite.json carries it (`best_known`), or None.
    Bench folders written before suite.json carried it: read from the scenario file."""
    if "best_known" in scenario:
        return scenario["best_known"]
    try:
        text = Path(scenario["file"]).read_text()
    except OSError:
        return None
    m = re.search(r"^best_known:\s*\n(?:\s+.*\n)*?\s+fitness:\s*([-+0-9.eE]+)", text, re.M)
    return float(m.group(1)) if m else None


def best_known(suite, runs):
    """F* per scenario: min(recorded best known, 0, every feasible run), as sextic's summary uses."""
    best = {}
    for sc in suite["scenarios"]:
        recorded = recorded_best_known(sc)
        best[sc["name"]] = min(0.0, recorded) if recorded is not None else 0.0
    for r in runs:
        if r["feasible"] and r["fitness"] is not None and r["scenario"] in best:
            best[r["scenario"]] = min(best[r["scenario"]], r["fitness"])
    return best


def final_f(run):
    """The paper's convention: an infeasible (or failed) run has F = 0."""
    return float(run["fitness"]) if run["feasible"] and run["fitness"] is not None else 0.0


def hypervolume(run):
    """A multi-objective run's front hypervolume; a run without one (failed) counts as 0."""
    hv = run.get("hypervolume")
    return float(hv) if hv is not None else 0.0


def first_hit(run, target):
    """Evaluations until the best-so-far reached `target`, or None."""
    for evaluations, _, f in run["history"]:
        if f is not None and f <= target:
            return evaluations
    return None


# ---------------------------------------------------------------------------------------------
# The statistics, each small enough to check by hand (tests/python/test_bench_stats.py does)


def rng_for(seed, *key):
    """A generator that depends on the seed and the group's identity only, not on the order."""
    return np.random.default_rng([seed, zlib.crc32("/".join(map(str, key)).encode())])


def holm(pvalues):
    """Holm's step-down adjustment: p_(i) * (m - i + 1), made monotone, capped at 1."""
    p = np.asarray(pvalues, dtype=float)
    m = len(p)
    order = np.argsort(p, kind="stable")
    adjusted = np.empty(m)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        adjusted[i] = running
    return adjusted


def a12(x, y):
    """Vargha-Delaney A12 for minimization: P(X < Y) + P(X = Y) / 2 (0.5 = no effect)."""
    x = np.asarray(x, dtype=float)[:, None]
    y = np.asarray(y, dtype=float)[None, :]
    return float(((x < y).sum() + 0.5 * (x == y).sum()) / (x.size * y.size))


def p_cell(p):
    return fmt_p(p).replace("p = ", "")


def a12_magnitude(a):
    d = abs(a - 0.5)
    return "negligible" if d < 0.06 else "small" if d < 0.14 else "medium" if d < 0.21 else "large"


def mann_whitney(x, y):
    """Two-sided Mann-Whitney U (SciPy's choice of exact or normal approximation with tie and
    continuity correction). Identical samples have no evidence of a difference: p = 1."""
    if np.ptp(np.concatenate([x, y])) == 0:
        return float(len(x) * len(y) / 2), 1.0
    result = stats.mannwhitneyu(x, y, alternative="two-sided")
    return float(result.statistic), float(result.pvalue)


def wilson(k, n, confidence=0.95):
    if n == 0:
        return [math.nan, math.nan]
    ci = stats.binomtest(int(k), int(n)).proportion_ci(confidence_level=confidence, method="wilson")
    return [float(ci.low), float(ci.high)]


def median_ci(values, rng, resamples, confidence=0.95):
    """Percentile bootstrap of the median (percentile rather than BCa: medians of runs that
    share values, e.g. many F = 0, make BCa's acceleration undefined)."""
    values = np.asarray(values, dtype=float)
    if values.size < 2 or np.ptp(values) == 0:
        return [float(np.median(values))] * 2 if values.size else [math.nan, math.nan]
    res = stats.bootstrap((values,), np.median, n_resamples=resamples, confidence_level=confidence,
                          method="percentile", random_state=rng, vectorized=True)
    return [float(res.confidence_interval.low), float(res.confidence_interval.high)]


def ert(costs, hits):
    """ERT = (evaluations of every run until it hit the target, or its whole budget) / hits."""
    successes = int(np.sum(hits))
    return float(np.sum(costs) / successes) if successes else math.inf


def simulated_restarts(costs, hits, rng, count):
    """`count` running times of a restarted solver (COCO): draw runs uniformly with replacement
    until one reaches the target; the time is the sum of the failures' budgets plus the
    successful run's evaluations to the target. Their mean estimates the ERT."""
    costs = np.asarray(costs, dtype=float)
    hits = np.asarray(hits, dtype=bool)
    fail, succ = costs[~hits], costs[hits]
    p = succ.size / costs.size
    restarts = rng.geometric(p, size=count) - 1  # failed draws before the first success
    total = rng.choice(succ, size=count)
    if fail.size and restarts.sum():
        drawn = rng.choice(fail, size=int(restarts.sum()))
        owner = np.repeat(np.arange(count), restarts)
        total += np.bincount(owner, weights=drawn, minlength=count)
    return total


def ert_ci(costs, hits, rng, replicates, confidence=0.95):
    """Bootstrap interval of the ERT: each replicate is the mean of n simulated restarted runs
    (n = the number of runs); the interval is the replicates' percentile range."""
    n = len(costs)
    if not np.any(hits):
        return [math.inf, math.inf]
    times = simulated_restarts(costs, hits, rng, n * replicates).reshape(replicates, n).mean(axis=1)
    tail = (1 - confidence) / 2 * 100
    low, high = np.percentile(times, [tail, 100 - tail])
    return [float(low), float(high)]


def nemenyi_q(k, alpha):
    """Critical value q_alpha of the Nemenyi test: the studentized range quantile / sqrt(2)."""
    return float(stats.studentized_range.ppf(1 - alpha, k, np.inf) / math.sqrt(2))


def nemenyi_p(rank_a, rank_b, k, n):
    z = abs(rank_a - rank_b) / math.sqrt(k * (k + 1) / (6 * n))
    return float(stats.studentized_range.sf(z * math.sqrt(2), k, np.inf))


def wilcoxon(x, y):
    """Two-sided Wilcoxon signed-rank test on paired values (zero differences dropped)."""
    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    if np.all(d == 0):
        return 0.0, 1.0
    result = stats.wilcoxon(x, y, alternative="two-sided")
    return float(result.statistic), float(result.pvalue)


def friedman(matrix):
    """Friedman's chi-square over blocks (rows) and treatments (columns), and the Iman-Davenport
    F that Demsar (2006) recommends over it."""
    n, k = matrix.shape
    if np.all(np.ptp(matrix, axis=1) == 0):
        return {"chi2": 0.0, "p": 1.0, "iman_davenport_f": 0.0, "iman_davenport_p": 1.0}
    chi2, p = stats.friedmanchisquare(*matrix.T)
    chi2, p = float(chi2), float(p)
    denominator = n * (k - 1) - chi2
    if denominator > 0:
        f = (n - 1) * chi2 / denominator
        pf = float(stats.f.sf(f, k - 1, (k - 1) * (n - 1)))
    else:
        f, pf = math.inf, 0.0
    return {"chi2": chi2, "p": p, "iman_davenport_f": float(f), "iman_davenport_p": pf}


# ---------------------------------------------------------------------------------------------
# The analysis


def analyse(suite, runs, alpha=0.05, seed=2024, resamples=10000, ert_replicates=1000):
    labels = [s["label"] for s in suite["solvers"]]
    scenarios = [s["name"] for s in suite["scenarios"]]
    budgets = list(range(len(suite.get("budgets", [{}]))))
    targets = suite.get("targets", [])
    f_star = best_known(suite, runs)
    grouped = defaultdict(list)
    for r in runs:
        grouped[(r["scenario"], r["solver"], r["budget"])].append(r)
    for group in grouped.values():
        group.sort(key=lambda r: r["seed_index"])
    out = {"settings": {"alpha": alpha, "seed": seed, "median_resamples": resamples,
                        "ert_replicates": ert_replicates, "confidence": 0.95,
                        "final_f": "infeasible runs count as F = 0"},
           "best_known": f_star, "groups": [], "pairwise": [], "across": [], "pairwise_hypervolume": []}

    medians = {}
    for sc in scenarios:
        for b in budgets:
            for label in labels:
                group = grouped.get((sc, label, b))
                if not group:
                    continue
                f = np.array([final_f(r) for r in group])
                n = len(group)
                feasible = sum(bool(r["feasible"]) for r in group)
                certified = sum(bool(r["feasible"] and r["certified_collision_free"]) for r in group)
                g = {"scenario": sc, "solver": label, "budget": b, "runs": n,
                     "feasible": feasible, "feasible_ci": wilson(feasible, n),
                     "certified": certified, "certified_ci": wilson(certified, n),
                     "median": float(np.median(f)),
                     "median_ci": median_ci(f, rng_for(seed, "median", sc, label, b), resamples),
                     "ert": []}
                medians[(sc, label, b)] = g["median"]
                if any("hypervolume" in r for r in group):  # a multi-objective solver's group
                    hv = np.array([hypervolume(r) for r in group])
                    g["hypervolume"] = {"median": float(np.median(hv)),
                                        "median_ci": median_ci(hv, rng_for(seed, "hypervolume", sc, label, b), resamples)}
                if f_star[sc] < 0:
                    for gap in targets:
                        target = f_star[sc] * (1 - gap)
                        first = [first_hit(r, target) for r in group]
                        hits = np.array([e is not None for e in first])
                        costs = np.array([e if e is not None else r["evaluations"] for e, r in zip(first, group)],
                                         dtype=float)
                        g["ert"].append({"gap": gap, "target": target, "successes": int(hits.sum()),
                                         "ert": ert(costs, hits),
                                         "ci": ert_ci(costs, hits, rng_for(seed, "ert", sc, label, b, gap),
                                                      ert_replicates)})
                out["groups"].append(g)
            present = [label for label in labels if grouped.get((sc, label, b))]
            pairs = [(present[i], present[j]) for i in range(len(present)) for j in range(i + 1, len(present))]
            rows = []
            for a, c in pairs:
                x = np.array([final_f(r) for r in grouped[(sc, a, b)]])
                y = np.array([final_f(r) for r in grouped[(sc, c, b)]])
                u, p = mann_whitney(x, y)
                rows.append({"scenario": sc, "budget": b, "a": a, "b": c, "U": u, "p": p, "a12": a12(x, y)})
            for row, adjusted in zip(rows, holm([r["p"] for r in rows]) if rows else []):
                row["p_holm"] = float(adjusted)
            out["pairwise"].extend(rows)
            # The multi-objective configurations again, on their fronts' hypervolume (larger is
            # better, so A12 is computed on -hypervolume: A12 > 0.5 means a's fronts are larger).
            fronts = [label for label in present if any("hypervolume" in r for r in grouped[(sc, label, b)])]
            rows = []
            for i in range(len(fronts)):
                for j in range(i + 1, len(fronts)):
                    a, c = fronts[i], fronts[j]
                    x = np.array([hypervolume(r) for r in grouped[(sc, a, b)]])
                    y = np.array([hypervolume(r) for r in grouped[(sc, c, b)]])
                    u, p = mann_whitney(x, y)
                    rows.append({"scenario": sc, "budget": b, "a": a, "b": c, "U": u, "p": p, "a12": a12(-x, -y)})
            for row, adjusted in zip(rows, holm([r["p"] for r in rows]) if rows else []):
                row["p_holm"] = float(adjusted)
            out["pairwise_hypervolume"].extend(rows)

    for b in budgets:
        blocks = [sc for sc in scenarios if all((sc, label, b) in medians for label in labels)]
        entry = {"budget": b, "scenarios": len(blocks), "solvers": labels}
        if not blocks:
            out["across"].append(entry)
            continue
        matrix = np.array([[medians[(sc, label, b)] for label in labels] for sc in blocks])
        ranks = np.array([stats.rankdata(row) for row in matrix])
        entry["mean_ranks"] = dict(zip(labels, map(float, ranks.mean(axis=0))))
        k, n = len(labels), len(blocks)
        if n >= 2 and k >= 3:
            entry["friedman"] = friedman(matrix)
            q = nemenyi_q(k, alpha)
            entry["nemenyi"] = {"q_alpha": q, "cd": q * math.sqrt(k * (k + 1) / (6 * n)), "pairs": []}
        wil = []
        for i in range(k):
            for j in range(i + 1, k):
                a, c = labels[i], labels[j]
                pair_rows = [r for r in out["pairwise"] if r["budget"] == b and r["a"] == a and r["b"] == c]
                wins_a = sum(r["p_holm"] < alpha and r["a12"] > 0.5 for r in pair_rows)
                wins_b = sum(r["p_holm"] < alpha and r["a12"] < 0.5 for r in pair_rows)
                row = {"a": a, "b": c, "wins_a": wins_a, "wins_b": wins_b, "scenarios": len(pair_rows),
                       "mean_a12": float(np.mean([r["a12"] for r in pair_rows])) if pair_rows else math.nan}
                if n >= 2:
                    row["statistic"], row["p"] = wilcoxon(matrix[:, i], matrix[:, j])
                if "nemenyi" in entry:
                    entry["nemenyi"]["pairs"].append(
                        {"a": a, "b": c, "p": nemenyi_p(entry["mean_ranks"][a], entry["mean_ranks"][c], k, n)})
                wil.append(row)
        if n >= 2 and wil:
            for row, adjusted in zip(wil, holm([r["p"] for r in wil])):
                row["p_holm"] = float(adjusted)
        entry["pairs"] = wil
        out["across"].append(entry)
    return out


# ---------------------------------------------------------------------------------------------
# Writing


def fmt(v, digits=5):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "never" if v > 0 else "-inf"
    return f"{v:.{digits}f}"


def fmt_p(p):
    """"p = 0.012", "p = 3.3e-05", "p < 1e-6"."""
    return "p < 1e-6" if p < 1e-6 else f"p = {p:.2g}" if p < 0.001 else f"p = {p:.3f}"


def budget_label(suite, b):
    budget = suite["budgets"][b] if b < len(suite.get("budgets", [])) else {}
    text = f"{budget.get('max_evaluations', 0)} evaluations"
    if budget.get("max_seconds"):
        text += f", {budget['max_seconds']} s"
    return text


def findings(suite, result):
    """The Findings block of summary.md: every significant difference as a sentence."""
    alpha = result["settings"]["alpha"]
    lines = ["## Findings", "",
             f"Two-sided tests at α = {alpha}, Holm-corrected; A12 is the probability that a run of the first "
             "solver ends with a lower (better) F than a run of the second (0.5 = no effect). Intervals, per-scenario "
             "tests and the method: `statistics.md`, docs/bench.md.", ""]
    multi = len(suite.get("budgets", [])) > 1
    for entry in result["across"]:
        b = entry["budget"]
        prefix = f"Budget {b} ({budget_label(suite, b)}): " if multi else ""
        # How many runs each configuration ended feasible and certified collision-free over continuous
        # time, beside feasible at the samples: a run that grazes an obstacle between samples can have
        # the better F without being a solution.
        counts = []
        for solver in suite["solvers"]:
            label = solver["label"]
            groups = [g for g in result["groups"] if g["budget"] == b and g["solver"] == label]
            if groups:
                runs = sum(g["runs"] for g in groups)
                counts.append(f"{label} {sum(g['certified'] for g in groups)} of {runs} "
                              f"({sum(g['feasible'] for g in groups)} feasible at the samples)")
        if counts:
            lines += [f"{prefix}Runs feasible and certified collision-free over continuous time: " + "; ".join(counts) + ".",
                      ""]
        n = entry["scenarios"]
        pairs = entry.get("pairs", [])
        if not pairs:
            lines += [f"- {prefix}fewer than two solver configurations ran on every scenario: nothing to compare.", ""]
            continue
        if n == 1:
            sc = next(g["scenario"] for g in result["groups"] if g["budget"] == b)
            lines.append(f"{prefix}On {sc} (Mann-Whitney U on final F over {len(suite['solvers'])} configurations' "
                         f"runs, Holm over {len(pairs)} pairs):")
            lines.append("")
            rows = {(r["a"], r["b"]): r for r in result["pairwise"] if r["budget"] == b}
            for pair in pairs:
                r = rows[(pair["a"], pair["b"])]
                better, worse, a = (r["a"], r["b"], r["a12"]) if r["a12"] >= 0.5 else (r["b"], r["a"], 1 - r["a12"])
                if r["p_holm"] < alpha:
                    lines.append(f"- **{better} beats {worse}** at p < {alpha} after Holm ({fmt_p(r['p_holm'])}; "
                                 f"A12 = {a:.2f}, {a12_magnitude(a)}).")
                else:
                    lines.append(f"- {better} and {worse}: no significant difference ({fmt_p(r['p_holm'])} after "
                                 f"Holm; A12 = {a:.2f}).")
            lines += ["", "Tests across scenarios (Friedman, Nemenyi, Wilcoxon) need at least two scenarios; this "
                      "suite has one.", ""]
            continue
        lines.append(f"{prefix}Over {n} scenarios (per scenario: Mann-Whitney U on final F, Holm over "
                     f"{len(pairs)} pairs; across scenarios: Wilcoxon signed-rank on median F, Holm over the pairs):")
        lines.append("")
        ranks = entry["mean_ranks"]
        for pair in sorted(pairs, key=lambda p: (min(ranks[p["a"]], ranks[p["b"]]), p["a"], p["b"])):
            a, c, wa, wc, a12v = pair["a"], pair["b"], pair["wins_a"], pair["wins_b"], pair["mean_a12"]
            if wc > wa or (wa == wc and a12v < 0.5):
                a, c, wa, wc, a12v = c, a, wc, wa, 1 - a12v
            across = f"Wilcoxon {fmt_p(pair['p_holm'])} after Holm"
            if wa == 0 and wc == 0:
                text = f"{a} and {c}: no significant difference on any scenario"
            else:
                text = f"**{a} beats {c} on {wa} of {n} scenarios** at p < {alpha} after Holm"
                if wc:
                    text += f" ({c} beats {a} on {wc})"
            text += f"; mean A12 = {a12v:.2f}; {across}"
            if pair["p_holm"] < alpha:
                text += f" ({a if ranks[a] < ranks[c] else c} ranks better over the scenarios)"
            else:
                text += " (no significant difference over the scenarios)"
            lines.append(f"- {text}.")
        lines.append("")
        ranking = " < ".join(f"{label} ({ranks[label]:.2f})" for label in sorted(ranks, key=ranks.get))
        lines.append(f"Mean ranks of median F (1 = best): {ranking}.")
        if "friedman" in entry:
            fr, ne = entry["friedman"], entry["nemenyi"]
            verdict = "the configurations differ" if fr["p"] < alpha else "no significant difference between the configurations"
            lines.append(f"Friedman test: χ² = {fr['chi2']:.2f}, {fmt_p(fr['p'])} (Iman-Davenport F = "
                         f"{fr['iman_davenport_f']:.2f}, {fmt_p(fr['iman_davenport_p'])}): {verdict}.")
            sig = [p for p in ne["pairs"] if p["p"] < alpha]
            text = f"Nemenyi critical difference CD = {ne['cd']:.2f} (q = {ne['q_alpha']:.3f}): "
            if not sig:
                text += "no two configurations' mean ranks differ by more."
            else:
                text += "significantly different (mean ranks further apart than the CD): " + "; ".join(
                    f"{x} better than {y} ({fmt_p(p['p'])})" for p in sig
                    for x, y in [(p["a"], p["b"]) if ranks[p["a"]] < ranks[p["b"]] else (p["b"], p["a"])]) + "."
                if fr["p"] >= alpha:
                    text += " (The Friedman test is not significant, so these post-hoc differences are not claimed.)"
            lines.append(text)
            lines.append(f"![critical difference diagram](plots/cd_b{b}.png)")
        else:
            lines.append("The Friedman and Nemenyi tests need at least three configurations.")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def details(suite, result):
    """statistics.md: per scenario and budget, the intervals and the pairwise tests."""
    alpha = result["settings"]["alpha"]
    s = result["settings"]
    lines = [f"# Statistics: {suite['name']}", "",
             f"95 % intervals: median F by percentile bootstrap ({s['median_resamples']} resamples), ERT by "
             f"bootstrap with simulated restarts ({s['ert_replicates']} replicates), rates by Wilson's score "
             f"interval; resampling seeded with {s['seed']} and each group's identity. Pairwise: two-sided "
             f"Mann-Whitney U on final F (infeasible = 0), Holm over the pairs of the scenario and budget; "
             "A12 = P(F_a < F_b) + P(F_a = F_b)/2. See docs/bench.md.", ""]
    targets = suite.get("targets", [])
    for sc in [x["name"] for x in suite["scenarios"]]:
        for b in range(len(suite.get("budgets", [{}]))):
            groups = [g for g in result["groups"] if g["scenario"] == sc and g["budget"] == b]
            if not groups:
                continue
            lines += [f"## {sc}, budget {b} ({budget_label(suite, b)})", "",
                      f"Best known F = {fmt(result['best_known'][sc])}", ""]
            head = "| solver | feasible [95 % CI] | certified [95 % CI] | median F [95 % CI]"
            for t in targets:
                head += f" | ERT, gap {t} [95 % CI]"
            lines += [head + " |", "|---" * (4 + len(targets)) + "|"]
            for g in groups:
                row = (f"| {g['solver']} | {g['feasible']}/{g['runs']} [{fmt(g['feasible_ci'][0], 2)}, "
                       f"{fmt(g['feasible_ci'][1], 2)}] | {g['certified']}/{g['runs']} [{fmt(g['certified_ci'][0], 2)}, "
                       f"{fmt(g['certified_ci'][1], 2)}] | {fmt(g['median'])} [{fmt(g['median_ci'][0])}, "
                       f"{fmt(g['median_ci'][1])}]")
                for e in g["ert"]:
                    interval = f" [{fmt(e['ci'][0], 0)}, {fmt(e['ci'][1], 0)}]" if e["successes"] else ""
                    row += f" | {fmt(e['ert'], 0)}{interval} ({e['successes']}/{g['runs']})"
                row += " | -" * (len(targets) - len(g["ert"]))
                lines.append(row + " |")
            rows = [r for r in result["pairwise"] if r["scenario"] == sc and r["budget"] == b]
            if rows:
                lines += ["", "| a | b | U | p | p (Holm) | A12 (a better) | |", "|---|---|---|---|---|---|---|"]
                for r in rows:
                    verdict = (f"{r['a'] if r['a12'] > 0.5 else r['b']} better" if r["p_holm"] < alpha
                               else "no significant difference")
                    lines.append(f"| {r['a']} | {r['b']} | {r['U']:.1f} | {p_cell(r['p'])} | {p_cell(r['p_holm'])} | "
                                 f"{r['a12']:.3f} ({a12_magnitude(r['a12'])}) | {verdict} |")
            fronts = [g for g in groups if "hypervolume" in g]
            if fronts:
                lines += ["", "Multi-objective configurations: the hypervolume of their (f_theta, f_c) fronts (larger is "
                          "better; a failed run counts as 0), median with its 95 % percentile-bootstrap interval; "
                          "pairwise Mann-Whitney U on it, Holm over these pairs, A12 = P(a's front larger).", "",
                          "| solver | median hypervolume [95 % CI] |", "|---|---|"]
                for g in fronts:
                    h = g["hypervolume"]
                    lines.append(f"| {g['solver']} | {fmt(h['median'], 2)} [{fmt(h['median_ci'][0], 2)}, "
                                 f"{fmt(h['median_ci'][1], 2)}] |")
                rows = [r for r in result["pairwise_hypervolume"] if r["scenario"] == sc and r["budget"] == b]
                if rows:
                    lines += ["", "| a | b | U | p | p (Holm) | A12 (a larger) | |", "|---|---|---|---|---|---|---|"]
                    for r in rows:
                        verdict = (f"{r['a'] if r['a12'] > 0.5 else r['b']} larger" if r["p_holm"] < alpha
                                   else "no significant difference")
                        lines.append(f"| {r['a']} | {r['b']} | {r['U']:.1f} | {p_cell(r['p'])} | {p_cell(r['p_holm'])} | "
                                     f"{r['a12']:.3f} ({a12_magnitude(r['a12'])}) | {verdict} |")
            lines.append("")
    for entry in result["across"]:
        if entry.get("scenarios", 0) < 2 or not entry.get("pairs"):
            continue
        lines += [f"## Across scenarios, budget {entry['budget']}", "",
                  "| a | b | wins a | wins b | mean A12 | Wilcoxon W | p | p (Holm) | Nemenyi p |",
                  "|---|---|---|---|---|---|---|---|---|"]
        nem = {(p["a"], p["b"]): p["p"] for p in entry.get("nemenyi", {}).get("pairs", [])}
        for p in entry["pairs"]:
            lines.append(f"| {p['a']} | {p['b']} | {p['wins_a']} | {p['wins_b']} | {p['mean_a12']:.3f} | "
                         f"{p['statistic']:.1f} | {p_cell(p['p'])} | {p_cell(p['p_holm'])} | "
                         f"{p_cell(nem[(p['a'], p['b'])]) if (p['a'], p['b']) in nem else '-'} |")
        lines.append("")
    return "\n".join(lines)


def cd_diagram(entry, alpha, path, title):
    """Demsar's (2006) critical-difference diagram: mean ranks on an axis, the CD as a bar, and
    thick lines joining configurations whose ranks are within the CD of each other."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ranks = entry["mean_ranks"]
    names = sorted(ranks, key=ranks.get)
    k = len(names)
    cd = entry["nemenyi"]["cd"]
    half = (k + 1) // 2
    fig_h = 1.6 + 0.32 * half
    fig, ax = plt.subplots(figsize=(7.5, fig_h))
    ax.set_xlim(0.5, k + 0.5)
    ax.set_ylim(-(half + 1.2), 2.0)
    ax.axis("off")
    ax.plot([1, k], [0, 0], color="black", lw=1)
    for r in range(1, k + 1):
        ax.plot([r, r], [0, 0.15], color="black", lw=1)
        ax.text(r, 0.3, str(r), ha="center", va="bottom", fontsize=9)
    ax.plot([1, 1 + cd], [1.3, 1.3], color="black", lw=1.5)
    for x in (1, 1 + cd):
        ax.plot([x, x], [1.2, 1.4], color="black", lw=1)
    ax.text(1 + cd / 2, 1.5, f"CD = {cd:.2f}", ha="center", va="bottom", fontsize=9)
    for i, name in enumerate(names):
        r = ranks[name]
        if i < half:
            y, x_text, ha = -(i + 1) * 0.7, 0.6, "left"
        else:
            y, x_text, ha = -(k - i) * 0.7, k + 0.4, "right"
        ax.plot([r, r, x_text + (0.9 if ha == "left" else -0.9)], [0, y, y], color="black", lw=0.8)
        ax.text(x_text, y, f"{name} ({r:.2f})", ha=ha, va="center", fontsize=9)
    # Maximal groups of consecutive (by rank) configurations within the CD of each other.
    groups = []
    for i in range(k):
        j = i
        while j + 1 < k and ranks[names[j + 1]] - ranks[names[i]] < cd:
            j += 1
        if j > i and not any(a <= i and j <= b for a, b in groups):
            groups.append((i, j))
    for n, (i, j) in enumerate(groups):
        y = -0.25 - 0.18 * n
        ax.plot([ranks[names[i]] - 0.03, ranks[names[j]] + 0.03], [y, y], color="black", lw=3.5,
                solid_capstyle="butt")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def json_safe(value):
    """Strict JSON: an infinite ERT ("never reached") becomes null, like runs.jsonl's."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


def write_text(path, text):
    temp = path.with_name(path.name + f".tmp-{os.getpid()}")
    temp.write_text(text)
    os.replace(temp, path)


def replace_findings(summary_path, block):
    text = summary_path.read_text() if summary_path.exists() else ""
    new = f"{BEGIN}\n{block}{END}"
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + new + text[text.index(END) + len(END):]
    else:
        text = text.rstrip() + "\n\n" + new + "\n"
    write_text(summary_path, text)


# ---------------------------------------------------------------------------------------------
# IOHprofiler export (docs/bench.md, "IOHprofiler export", gives the mapping)

IOH_HEADER = '"function evaluation" "current f(x)" "best-so-far f(x)" "current af(x)+b" "best af(x)+b"'


def ioh_text(text):
    """A quoted .info value: IOHanalyzer splits the header at commas and strips quotes."""
    return "'" + re.sub(r"[',\n]", "_", str(text)) + "'"


def ioh_number(v):
    return repr(float(v))


def export_ioh(suite, runs, out):
    """Writes out/<algorithm>/IOHprofiler_f<i>_<scenario>.info and
    out/<algorithm>/data_f<i>_<scenario>/IOHprofiler_f<i>_DIM<d>.dat per solver configuration
    (per budget when there are several), scenario i (1-based, in the suite's order)."""
    temp = out.with_name(out.name + f".tmp-{os.getpid()}")
    shutil.rmtree(temp, ignore_errors=True)
    temp.mkdir(parents=True)
    multi = len(suite.get("budgets", [])) > 1
    grouped = defaultdict(list)
    for r in runs:
        grouped[(r["scenario"], r["solver"], r["budget"])].append(r)
    for b in range(len(suite.get("budgets", [{}]))):
        for solver in suite["solvers"]:
            alg = solver["label"] + (f"_b{b}" if multi else "")
            for fid, sc in enumerate(suite["scenarios"], start=1):
                group = sorted(grouped.get((sc["name"], solver["label"], b), []), key=lambda r: r["seed_index"])
                if not group:
                    continue
                dim = max(len(r["params"]) for r in group) or 1
                folder = f"data_f{fid}_{sc['name']}"
                dat_name = f"IOHprofiler_f{fid}_DIM{dim}.dat"
                (temp / alg / folder).mkdir(parents=True, exist_ok=True)
                dat, records = [], []
                for r in group:
                    rows, best = [], math.inf
                    for evaluations, _, f in r["history"]:
                        value = 0.0 if f is None else float(f)
                        if value < best and evaluations >= 1:
                            best = value
                            rows.append((int(evaluations), best))
                    if not rows:  # a run that never recorded a value (a failed solver): F = 0
                        rows.append((1, 0.0))
                    max_rt = max(int(r["evaluations"]), rows[-1][0])
                    final = final_f(r) if r["feasible"] else rows[-1][1]
                    if r["feasible"] and final < rows[-1][1]:
                        rows.append((max_rt, final))
                    dat.append(IOH_HEADER)
                    dat += [f"{e} {ioh_number(v)} {ioh_number(v)} {ioh_number(v)} {ioh_number(v)}" for e, v in rows]
                    records.append(f"1:{max_rt}|{ioh_number(rows[-1][1])}")
                (temp / alg / folder / dat_name).write_text("\n".join(dat) + "\n")
                info = (f"suite = {ioh_text('sextic-' + suite['name'])}, funcId = {fid}, funcName = {ioh_text(sc['name'])}, "
                        f"DIM = {dim}, maximization = F, algId = {ioh_text(alg)}, "
                        f"algInfo = {ioh_text(solver['optimizer'] + ' budget ' + str(b))}\n"
                        f"% sextic bench {suite['name']} (hash {suite.get('hash', '')}): F minimized; infeasible = 0\n"
                        f"{folder}/{dat_name}, " + ", ".join(records) + "\n")
                (temp / alg / f"IOHprofiler_f{fid}_{sc['name']}.info").write_text(info)
    old = out.with_name(out.name + f".old-{os.getpid()}")
    if out.exists():
        os.replace(out, old)
    os.replace(temp, out)
    shutil.rmtree(old, ignore_errors=True)


# ---------------------------------------------------------------------------------------------


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bench", type=Path)
    parser.add_argument("--alpha", type=float, default=0.05)
    parser.add_argument("--seed", type=int, default=2024, help="seed of the bootstrap resampling")
    parser.add_argument("--resamples", type=int, default=10000, help="bootstrap resamples of the median")
    parser.add_argument("--ert-replicates", type=int, default=1000, help="bootstrap replicates of the ERT")
    args = parser.parse_args(argv)
    bench = args.bench
    suite, runs = load(bench)
    if not runs:
        print(f"bench_stats: {bench}/runs.jsonl holds no runs; nothing to test", file=sys.stderr)
        replace_findings(bench / "summary.md", "## Findings\n\nNo runs yet.\n")
        return 0
    result = analyse(suite, runs, args.alpha, args.seed, args.resamples, args.ert_replicates)
    (bench / "plots").mkdir(exist_ok=True)
    for entry in result["across"]:
        if "nemenyi" in entry:
            cd_diagram(entry, args.alpha, bench / "plots" / f"cd_b{entry['budget']}.png",
                       f"{suite['name']}: mean rank of median F over {entry['scenarios']} scenarios "
                       f"(Nemenyi, α = {args.alpha})")
    export_ioh(suite, runs, bench / "ioh")
    write_text(bench / "statistics.json", json.dumps(json_safe(result), indent=1, allow_nan=False) + "\n")
    write_text(bench / "statistics.md", details(suite, result))
    block = findings(suite, result)
    replace_findings(bench / "summary.md", block)
    for line in block.splitlines()[4:]:
        if line.startswith(("- ", "Friedman", "Nemenyi", "Mean ranks")):
            print((line[2:] if line.startswith("- ") else line).replace("**", ""))
    print(f"wrote {bench}/statistics.md, statistics.json, ioh/ and the Findings in summary.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
