"""How well the explorer knows where it is and what its map shows, on drifting odometry.

One trial (:func:`drift_trial`) runs a world with an odometry profile (the world's
``robot`` odometry values scaled by ``noise``: 0 is exact, 1 the TurtleBot2 profile, 2
twice it) with scan matching on or off, and scores against the simulator's ground truth,
which the explorer never sees:

* ``pose_error_m``: the map-frame position's RMS error over the trial (absolute trajectory
  error, ATE), m;
* ``map_within_2_cells``: the share of the built map's occupied cells whose centre lies
  within two cells of a true obstacle (a wall, a box or a pedestrian's start position is
  not one: people count against it, as a map that keeps them is wrong);
* the trial's outcome, time and distance, as the benchmark tables give them.
"""
import dataclasses
import math

import numpy as np

from ..frames import to_parent
from ..sim.robot import TURTLEBOT2_ODOMETRY

DRIFT_FIELDS = ["world", "noise", "matching", "seed", "outcome", "reached", "time_s",
                "distance_m", "collisions", "pose_error_m", "map_within_2_cells",
                "matches", "refused"]


def with_odometry_noise(world, noise):
    """``world`` whose robot has the TurtleBot2 odometry profile scaled by ``noise`` (0:
    exact odometry)."""
    robot = {**world.robot, **{k: v * noise for k, v in TURTLEBOT2_ODOMETRY.items()}}
    robot.pop("odometry", None)
    return dataclasses.replace(world, robot=robot)


def map_accuracy(grid, world, start_pose, cells=2.0):
    """Share of ``grid``'s occupied cells (map frame, which starts at ``start_pose`` in the
    world) whose centre lies within ``cells`` cells of a true obstacle; NaN with none.

    The world's distance field decides where it can (its lookup is at most ``error`` above
    and ``error_below`` below the truth), the exact distance elsewhere."""
    iy, ix = np.nonzero(grid.to_msg_data() == 100)
    if len(iy) == 0:
        return float("nan")
    centres = grid.origin + (np.column_stack([ix, iy]) + 0.5) * grid.resolution
    xy = to_parent(start_pose, centres)
    limit = cells * grid.resolution
    field = world.field
    approx, _ = field.lookup(xy)
    near = approx <= limit - field.error  # surely within (lookups overstate by <= error)
    unsure = ~near & (approx - field.error_below <= limit)
    for i in np.flatnonzero(unsure):
        near[i] = world.clearance_at(xy[i, 0], xy[i, 1], reach=limit + 0.1) <= limit
    return float(np.count_nonzero(near) / len(near))


def drift_trial(job):
    """One trial: ``job`` holds ``path`` (a world file), ``world`` (its name), ``noise``,
    ``matching`` (bool), ``seed``, ``time_limit`` (s) and ``policy`` (actor path or None).
    Returns ``(row, files)`` for :func:`cae_explore.jobs.run_jobs` (no files)."""
    from ..mapping.matching import MatchParams
    from ..planning import ExplorerParams
    from ..runner import run_trial
    from ..sim import load_world
    world = with_odometry_noise(load_world(job["path"]), job["noise"])
    params = ExplorerParams(matching=MatchParams(enabled=bool(job["matching"])))
    result, explorer, sim = run_trial(world, method="cae", seed=job["seed"],
                                      time_limit=job["time_limit"], explorer_params=params,
                                      policy=job["policy"])
    start = sim.start_pose
    accuracy = map_accuracy(explorer.grid, world, start)
    row = {"world": job["world"], "noise": job["noise"], "matching": int(job["matching"]),
           "seed": job["seed"], "outcome": result.outcome, "reached": result.reached,
           "time_s": result.time_s, "distance_m": result.distance_m,
           "collisions": result.collisions, "pose_error_m": result.pose_error_m,
           "map_within_2_cells": round(accuracy, 4) if math.isfinite(accuracy) else accuracy,
           "matches": explorer.matcher.matched,
           "refused": sum(explorer.matcher.refused.values())}
    return row, {}


def drift_tables(rows):
    """Markdown: per world and condition (noise, matching), reached / trials, mean time and
    distance, the worst and the mean ATE, the worst map accuracy; then each trial's row."""
    groups = {}
    for r in rows:
        groups.setdefault((r["world"], float(r["noise"]), int(r["matching"])), []).append(r)
    out = ["| world | odometry noise | matching | reached | time s (mean) | distance m (mean) "
           "| ATE m (max) | ATE m (mean) | map within 2 cells (min) | collisions |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for (world, noise, matching), rs in sorted(groups.items()):
        def col(name):
            return np.array([float(r[name]) for r in rs])
        out.append(
            f"| {world} | {noise:g}x | {'on' if matching else 'off'} "
            f"| {int(col('reached').sum())}/{len(rs)} | {col('time_s').mean():.1f} "
            f"| {col('distance_m').mean():.1f} | {np.nanmax(col('pose_error_m')):.3f} "
            f"| {np.nanmean(col('pose_error_m')):.3f} "
            f"| {np.nanmin(col('map_within_2_cells')):.3f} | {int(col('collisions').sum())} |")
    return "\n".join(out) + "\n"
