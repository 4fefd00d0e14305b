"""The result of sextic.plan."""

import numpy as np


class PlanResult:
    """One optimizer run, as ``sextic plan`` writes it to result.json.

    Attributes: ``params`` (the best g, a NumPy array), ``fitness``, ``feasible``,
    ``evaluation`` (every metric of ``params``, result.json's ``evaluation`` dict),
    ``history`` (best fitness so far at each improvement: dicts with ``evaluations``,
    ``seconds``, ``best_fitness``), ``generations`` (for population solvers: dicts with
    ``generation``, ``evaluations``, ``best_fitness``, ``mean_fitness``, ``stage``), ``optimizer``,
    ``options``, ``seed``, ``threads``, ``evaluations``, ``clipped_evaluations`` (those of points
    outside the bounds, evaluated at their nearest point within them), ``wall_seconds``,
    ``stop_reason``. ``json`` is the whole result.json dict (non-finite numbers as None).
    """

    def __init__(self, json):
        self.json = json
        self.params = np.array(json["params"], dtype=float)
        self.evaluation = json["evaluation"]
        self.history = json["history"]
        self.generations = json["generations"]
        for key in ("optimizer", "options", "seed", "threads", "evaluations", "clipped_evaluations", "wall_seconds",
                    "stop_reason", "feasible"):
            setattr(self, key, json[key])
        # result.json writes a non-finite fitness as null.
        self.fitness = float("inf") if json["fitness"] is None else json["fitness"]

    def __repr__(self):
        return (f"<sextic.PlanResult {self.optimizer} seed {self.seed}: fitness {self.fitness:.6g}"
                f" ({'feasible' if self.feasible else 'INFEASIBLE'}), {self.evaluations} evaluations,"
                f" stopped by {self.stop_reason}>")
