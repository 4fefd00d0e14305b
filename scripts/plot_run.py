#!/usr/bin/env python3
"""Draws the paper's figures from one `sextic plan` output folder.

    plot_run.py RUN_DIR OUT_DIR

Writes fitness_per_generation.png (paper Fig. 9), arm_motion.png (Fig. 10), joint_angles.png
(Fig. 11), joint_velocities.png (Fig. 12) and joint_accelerations.png (Fig. 13).
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if r[k] != "" else float("nan") for r in rows] for k in rows[0]}


def joint_plot(data, kind, ylabel, title, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    n = sum(1 for k in data if k.startswith(kind) and k[len(kind):].isdigit())
    for j in range(1, n + 1):
        ax.plot(data["t"], data[f"{kind}{j}"], label=f"joint {j}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def box_faces(center, size):
    cx, cy, cz = center
    hx, hy, hz = (s / 2 for s in size)
    v = [(cx + sx * hx, cy + sy * hy, cz + sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    idx = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [[v[i] for i in face] for face in idx]


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    run, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    with open(run / "result.json") as f:
        result = json.load(f)

    gens = read_csv(run / "generations.csv")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(gens["generation"], gens["best_fitness"], "o-", label="best")
    ax.plot(gens["generation"], gens["mean_fitness"], "s--", label="mean")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness F (eq. 13)")
    ax.set_title(f"GA, seed {result['seed']}: best {result['fitness']:.4f}")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "fitness_per_generation.png", dpi=120)
    plt.close(fig)

    traj = read_csv(run / "trajectory.csv")
    joint_plot(traj, "q", "angle (rad)", "Joint angles", out / "joint_angles.png")
    joint_plot(traj, "qd", "velocity (rad/s)", "Joint velocities", out / "joint_velocities.png")
    joint_plot(traj, "qdd", "acceleration (rad/s²)", "Joint accelerations", out / "joint_accelerations.png")

    arm = read_csv(run / "arm.csv")
    times = sorted(set(arm["t"]))
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    for obstacle in result["scenario"]["obstacles"]:
        ax.add_collection3d(Poly3DCollection(box_faces(obstacle["center"], obstacle["size"]),
                                             facecolor="tab:red", alpha=0.25, edgecolor="tab:red"))
    shown = times[:: max(1, len(times) // 20)]
    cmap = plt.get_cmap("viridis")
    for i, t in enumerate(shown):
        pts = [(x, y, z) for tt, x, y, z in zip(arm["t"], arm["x"], arm["y"], arm["z"]) if tt == t]
        xs, ys, zs = zip(*pts)
        ax.plot(xs, ys, zs, "-o", color=cmap(i / max(1, len(shown) - 1)), markersize=2, linewidth=1)
    tip = [(x, y, z) for p, x, y, z in zip(arm["point"], arm["x"], arm["y"], arm["z"]) if p == max(arm["point"])]
    xs, ys, zs = zip(*tip)
    ax.plot(xs, ys, zs, "k-", linewidth=2, label="end-effector path")
    # Axes that hold both the arm and every obstacle, at equal scale.
    xs_all, ys_all, zs_all = list(arm["x"]), list(arm["y"]), list(arm["z"])
    for obstacle in result["scenario"]["obstacles"]:
        for corner in (-0.5, 0.5):
            xs_all.append(obstacle["center"][0] + corner * obstacle["size"][0])
            ys_all.append(obstacle["center"][1] + corner * obstacle["size"][1])
            zs_all.append(obstacle["center"][2] + corner * obstacle["size"][2])
    for setter, values in ((ax.set_xlim, xs_all), (ax.set_ylim, ys_all), (ax.set_zlim, zs_all)):
        setter(min(values) - 20, max(values) + 20)
    ax.set_box_aspect((max(xs_all) - min(xs_all), max(ys_all) - min(ys_all), max(zs_all) - min(zs_all)))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title("Arm motion past the box (colour: time)")
    ax.legend()
    ax.view_init(elev=25, azim=-130)
    fig.tight_layout()
    fig.savefig(out / "arm_motion.png", dpi=120)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
