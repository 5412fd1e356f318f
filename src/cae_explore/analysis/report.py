"""Pictures and files from bags: one run's report, and a world's comparison figure.

``write_run_report(bag, out)`` writes what ``make demo`` promises for one run: the built map
(``map.pgm`` + ``map.yaml``, map_server's format), ``trajectory.png`` (the path over the
built map with the start, the goal and the candidate points) and ``summary.json`` (the
results row). ``world_figure(runs, png)`` draws one panel per method for one world, as
the paper's Figs. 10-12 do. Offline only (rosbags, matplotlib).
"""
from collections import defaultdict
from pathlib import Path

import numpy as np

from .. import jsonout
from ..mapping import save_map_files
from .bags import BagError, read_bag

# Candidate states (cae_explore/Candidate): open, visited, failed, deleted.
STATE_COLOURS = {0: "tab:green", 1: "tab:blue", 2: "tab:orange", 3: "lightgrey"}
STATE_NAMES = {0: "open", 1: "visited", 2: "failed", 3: "deleted"}


def write_run_report(bag, out):
    """Map files, picture and summary of one bag into ``out``; returns the results row."""
    run = read_bag(bag)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if run.map is not None:
        data, resolution, origin = run.map
        save_map_files(out / "map.yaml", data, resolution, origin)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 6))
    draw_run(ax, run)
    ax.set_title(_title(run.row))
    ax.legend(loc="best", fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "trajectory.png", dpi=120)
    plt.close(fig)
    (out / "summary.json").write_text(jsonout.dumps(run.row, indent=2))
    return run.row


def draw_run(ax, run):
    """The built map (grey unknown, white free, black occupied), the candidates by state,
    the trajectory, the start (purple) and the goal (green), as the paper draws them."""
    if run.map is not None:
        data, resolution, (ox, oy) = run.map
        shade = np.full(data.shape, 0.75)
        shade[(data >= 0) & (data < 50)] = 1.0
        shade[data >= 50] = 0.0
        h, w = data.shape
        ax.imshow(shade, cmap="gray", vmin=0, vmax=1, origin="lower", interpolation="nearest",
                  extent=(ox, ox + w * resolution, oy, oy + h * resolution))
    for state, colour in STATE_COLOURS.items():
        pick = run.candidate_states == state
        if pick.any():
            ax.scatter(run.candidates[pick, 0], run.candidates[pick, 1], s=4, c=colour,
                       label=f"candidates: {STATE_NAMES[state]}", zorder=2)
    ax.plot(run.trajectory[:, 0], run.trajectory[:, 1], color="tab:red", lw=1.5,
            label="trajectory", zorder=3)
    ax.scatter(*run.trajectory[0], s=60, c="purple", marker="o", label="start", zorder=4)
    ax.scatter(*run.goal, s=80, c="limegreen", marker="*", edgecolors="k", label="goal",
               zorder=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")


def world_figures(bags, out):
    """One PNG per world in ``out``: a panel per method (its lowest seed). Returns paths.

    Bags that cannot be read are left out (``analyze`` reports them).
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    by_world = defaultdict(dict)
    for bag in bags:
        try:
            run = read_bag(bag)
        except BagError:  # analyze_bags names it
            continue
        key = run.row["method"]
        best = by_world[run.row["world"]].get(key)
        if best is None or run.row["seed"] < best.row["seed"]:
            by_world[run.row["world"]][key] = run
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for world, runs in sorted(by_world.items()):
        methods = sorted(runs)
        fig, axes = plt.subplots(1, len(methods), figsize=(6 * len(methods), 5), squeeze=False)
        for ax, method in zip(axes[0], methods):
            draw_run(ax, runs[method])
            ax.set_title(_title(runs[method].row), fontsize=9)
        axes[0][0].legend(loc="best", fontsize=6)
        fig.suptitle(f"{world}: trajectories over each method's built map")
        fig.tight_layout()
        path = out / f"{world}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def result_line(row, where):
    """The one-line result ``make demo`` prints."""
    return (f"{row['world']} {row['method']} seed {row['seed']}: {row['outcome']} in "
            f"{row['time_s']:.1f} s sim, {row['distance_m']:.1f} m, {row['candidates']} "
            f"candidates, {row['map_area_m2']:.0f} m^2 mapped -> {where}")


def _title(row):
    return (f"{row['world']} / {row['method']} / seed {row['seed']}: {row['outcome']}, "
            f"{row['time_s']:.0f} s, {row['distance_m']:.1f} m, {row['candidates']} cand.")
