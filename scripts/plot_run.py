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


def place(obstacle, local):
    """Local point of an obstacle -> base frame."""
    r = obstacle.get("rotation", [[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    c = obstacle["center"]
    return tuple(c[i] + sum(r[i][k] * local[k] for k in range(3)) for i in range(3))


def box_faces(obstacle):
    hx, hy, hz = (s / 2 for s in obstacle["size"])
    v = [place(obstacle, (sx * hx, sy * hy, sz * hz)) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    idx = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [[v[i] for i in face] for face in idx]


def outline_points(obstacle):
    """Surface points of a sphere or cylinder, for a wireframe and for the axis limits."""
    import math
    rings = []
    if obstacle["type"] == "sphere":
        r = obstacle["radius"]
        for lat in range(-60, 61, 30):
            z, rr = r * math.sin(math.radians(lat)), r * math.cos(math.radians(lat))
            rings.append([place(obstacle, (rr * math.cos(a / 10), rr * math.sin(a / 10), z)) for a in range(64)])
    else:
        r, h = obstacle["radius"], obstacle["length"] / 2
        for z in (-h, 0.0, h):
            rings.append([place(obstacle, (r * math.cos(a / 10), r * math.sin(a / 10), z)) for a in range(64)])
    return rings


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
    obstacle_points = []
    for obstacle in result["scenario"]["obstacles"]:
        if obstacle["type"] == "box":
            faces = box_faces(obstacle)
            ax.add_collection3d(Poly3DCollection(faces, facecolor="tab:red", alpha=0.25, edgecolor="tab:red"))
            obstacle_points += [p for face in faces for p in face]
        else:
            for ring in outline_points(obstacle):
                xs, ys, zs = zip(*ring)
                ax.plot(xs, ys, zs, color="tab:red", linewidth=0.8)
                obstacle_points += ring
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
    for x, y, z in obstacle_points:
        xs_all.append(x)
        ys_all.append(y)
        zs_all.append(z)
    for setter, values in ((ax.set_xlim, xs_all), (ax.set_ylim, ys_all), (ax.set_zlim, zs_all)):
        setter(min(values) - 20, max(values) + 20)
    ax.set_box_aspect((max(xs_all) - min(xs_all), max(ys_all) - min(ys_all), max(zs_all) - min(zs_all)))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title("Arm motion past the obstacles (colour: time)")
    ax.legend()
    ax.view_init(elev=25, azim=-130)
    fig.tight_layout()
    fig.savefig(out / "arm_motion.png", dpi=120)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
