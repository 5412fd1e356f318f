#!/usr/bin/env python3
"""Simulator speed, on one thread, measured in this run (machines here are shared and noisy).

1. Real-time factor (simulated s per wall s) on the cafeteria world with its pedestrians and
   the UTM-30LX laser (1081 beams), 0.1 s steps with a scan every step, random commands;
   after a collision the run is reset, and only the steps are timed. Target >= 200x.
2. Time of one 1081-beam scan on a map-image world of 40 m x 20 m at 0.04 m/px
   (worlds/office_map.yaml). Target <= 2 ms.
3. Baseline measured in the same run: the cafeteria scan cast brute force (every beam
   against every segment and disc, vectorised numpy), against our angular-culled cast.

Each figure is the median of several repeats; the spread is printed beside it.
Run: tools/env.sh python bench/bench_sim.py [--steps N] [--repeats K]
"""
import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

import numpy as np  # noqa: E402

from cae_explore.sim import PROFILES, Simulator, load_world  # noqa: E402


def real_time_factor(steps, dt=0.1):
    sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"), laser=PROFILES["utm30lx"])
    sim.reset(seed=0)
    rng = np.random.default_rng(0)
    commands = [(rng.uniform(0.0, 0.5), rng.uniform(-1.0, 1.0)) for _ in range(steps)]
    wall, collisions = 0.0, 0
    for v, w in commands:
        start = time.perf_counter()
        result = sim.step(v, w, dt)
        wall += time.perf_counter() - start
        if result.collision is not None:  # keep the robot moving: restart from the start pose
            collisions += 1  # (a reset is episode set-up, not simulation: not timed)
            sim.reset(seed=collisions)
    return steps * dt / wall, collisions


def scan_time(scans):
    world = load_world(REPO / "worlds" / "office_map.yaml", start=(2.0, 10.0, 0.0))
    sim = Simulator(world, laser=PROFILES["utm30lx"])
    sim.reset(seed=0)
    rng = np.random.default_rng(1)
    poses = []
    while len(poses) < scans:  # random free poses all over the floor
        x, y = rng.uniform(0.5, 39.5), rng.uniform(0.5, 19.5)
        if world.is_free(np.array([[x, y]]), 0.2)[0]:
            poses.append((x, y, rng.uniform(-np.pi, np.pi)))
    start = time.perf_counter()
    for pose in poses:
        sim.pose = list(pose)
        sim.scan()  # the whole scan: geometry, noise, range limits, LaserScan fields
    return (time.perf_counter() - start) / scans * 1e3


def brute_force_ratio(scans):
    """(brute-force ms, ours ms) per 1081-beam cafeteria scan, same poses, same run."""
    sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"), laser=PROFILES["utm30lx"])
    sim.reset(seed=0)
    segments = sim._laser_segments  # static discs, then the pedestrians where they stand
    circles = np.vstack([sim.world.circles, sim.crowd.states()[:, [0, 1, 4]]])
    angles = sim.laser.beam_angles
    rng = np.random.default_rng(2)
    poses = [(rng.uniform(1, 29), rng.uniform(1, 15), rng.uniform(-3, 3)) for _ in range(scans)]

    def brute(x, y, yaw):
        d = np.stack([np.cos(angles + yaw), np.sin(angles + yaw)], axis=1)[:, None, :]
        p, q = segments[None, :, :2] - [x, y], segments[None, :, 2:] - [x, y]
        e = q - p
        denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (p[..., 0] * e[..., 1] - p[..., 1] * e[..., 0]) / denom
            u = (p[..., 0] * d[..., 1] - p[..., 1] * d[..., 0]) / denom
        t = np.where((t >= 0) & (u >= 0) & (u <= 1), t, np.inf).min(axis=1)
        c = circles[None, :, :2] - [x, y]
        b = np.sum(d * c, axis=2)
        disc = b * b - (np.sum(c * c, axis=2) - circles[None, :, 2] ** 2)
        tc = np.where((disc >= 0) & (b > 0), b - np.sqrt(np.abs(disc)), np.inf).min(axis=1)
        return np.minimum(t, tc)

    timings = []
    for cast_fn in (brute, sim.true_ranges):
        start = time.perf_counter()
        for pose in poses:
            cast_fn(*pose)
        timings.append((time.perf_counter() - start) / scans * 1e3)
    return timings


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=3000, help="steps per repeat (0.1 s each)")
    parser.add_argument("--scans", type=int, default=500, help="scans per repeat")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rtfs = [real_time_factor(args.steps)[0] for _ in range(args.repeats)]
    ms = [scan_time(args.scans) for _ in range(args.repeats)]
    rtf, scan_ms = statistics.median(rtfs), statistics.median(ms)
    brute_ms, ours_ms = brute_force_ratio(max(20, args.scans // 5))
    print(f"cafeteria + 10 pedestrians + UTM-30LX, 0.1 s steps: real-time factor "
          f"{rtf:.1f}x (runs: {', '.join(f'{r:.1f}' for r in rtfs)}; target >= 200x: "
          f"{'met' if rtf >= 200 else 'MISSED'})")
    print(f"office map 40 m x 20 m at 0.04 m/px, 1081-beam scan: {scan_ms:.2f} ms "
          f"(runs: {', '.join(f'{m:.2f}' for m in ms)}; target <= 2 ms: "
          f"{'met' if scan_ms <= 2.0 else 'MISSED'})")
    print(f"cafeteria 1081-beam cast: brute force {brute_ms:.2f} ms, ours {ours_ms:.2f} ms: "
          f"{brute_ms / ours_ms:.1f}x faster (same run)")


if __name__ == "__main__":
    main()
