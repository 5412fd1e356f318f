#!/usr/bin/env python3
"""Explorer benchmarks, on one thread.

1. Candidates per scan, CAE against GDAE, on the paper's three worlds: both extractors run
   on the very same scans, taken along a CAE exploration run of each world.
2. Time of one full explorer update (scan check, points, scan matching, clustering, store,
   selection, map update) for 1081-beam UTM-30LX scans in the cafeteria, with scan
   matching off and on over the same scans: p50 and p99, against the 25 ms a UTM-30LX
   leaves between scans. Target: p99 <= 5 ms with matching on.

Run: tools/env.sh python bench/bench_explorer.py [--seconds S]
"""
import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

import numpy as np  # noqa: E402

from cae_explore.perception import check_scan, cluster_candidates, gdae_points  # noqa: E402
from cae_explore.mapping.matching import MatchParams  # noqa: E402
from cae_explore.planning import Explorer, ExplorerParams  # noqa: E402
from cae_explore.frames import to_local  # noqa: E402
from cae_explore.runner import run_trial  # noqa: E402
from cae_explore.sim import PROFILES, Simulator, load_world  # noqa: E402


def candidates_per_scan(world_name, seconds):
    counts = {"cae": [], "gdae": []}

    def on_step(sim, explorer, decision):
        scan = sim.scan()
        lp = sim.laser
        beams = check_scan(scan.angle_min, scan.angle_increment, scan.range_min,
                           scan.range_max, scan.ranges, scan.angle_max,
                           (lp.mount_x, lp.mount_y, lp.mount_yaw))
        counts["cae"].append(cluster_candidates(beams).generated)
        counts["gdae"].append(gdae_points(beams).generated)

    run_trial(REPO / "worlds" / f"{world_name}.yaml", method="cae", seed=0,
              time_limit=seconds, on_step=on_step)
    return {k: float(np.mean(v)) for k, v in counts.items()}, len(counts["cae"])


def update_times(steps):
    """``{matching: (N,) ms}``: one explorer update with scan matching off and on, on the
    very same scans (two explorers fed in turn, alternating which goes first)."""
    world = load_world(REPO / "worlds" / "cafeteria.yaml")
    sim = Simulator(world, laser=PROFILES["utm30lx"])
    rng = np.random.default_rng(0)
    times = {False: [], True: []}
    while len(times[True]) < steps:
        result = sim.reset(seed=len(times[True]))  # a fresh run after each contact
        explorers = {m: Explorer(to_local(world.start, world.goal),
                                 ExplorerParams(matching=MatchParams(enabled=m)))
                     for m in (False, True)}
        while result.collision is None and len(times[True]) < steps:
            scan, odom = result.scan, result.odom
            for matching in ((False, True) if len(times[True]) % 2 else (True, False)):
                start = time.perf_counter()
                beams = check_scan(scan.angle_min, scan.angle_increment, scan.range_min,
                                   scan.range_max, scan.ranges, scan.angle_max)
                explorers[matching].update(result.time, (odom.x, odom.y, odom.yaw), beams)
                times[matching].append(time.perf_counter() - start)
            result = sim.step(rng.uniform(0.0, 0.5), rng.uniform(-0.8, 0.8), 0.1)
    return {m: np.array(t) * 1e3 for m, t in times.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=120.0,
                        help="simulated seconds of exploration per world for the counts")
    parser.add_argument("--updates", type=int, default=1000)
    args = parser.parse_args()
    for name in ("corridor", "cafeteria", "car_park"):
        means, scans = candidates_per_scan(name, args.seconds)
        print(f"{name:10s} candidates per scan over {scans} scans: CAE {means['cae']:.2f}, "
              f"GDAE {means['gdae']:.2f} (CAE/GDAE = {means['cae'] / max(means['gdae'], 1e-9):.2f})")
    runs = update_times(args.updates)
    for matching, ms in runs.items():
        p50, p99 = np.percentile(ms, 50), np.percentile(ms, 99)
        print(f"explorer update, 1081-beam scans, cafeteria, scan matching "
              f"{'on ' if matching else 'off'}: p50 {p50:.2f} ms, p99 {p99:.2f} ms over "
              f"{len(ms)} updates = {p99 / 25.0:.0%} of the 25 ms between UTM-30LX scans "
              f"(target p99 <= 5 ms: {'met' if p99 <= 5.0 else 'MISSED'})")
    on, off = runs[True], runs[False]
    print(f"scan matching costs {np.median(on) - np.median(off):.2f} ms per update at the "
          f"median (on/off p50 {np.median(on) / np.median(off):.2f}x, "
          f"p99 {np.percentile(on, 99) / np.percentile(off, 99):.2f}x)")


if __name__ == "__main__":
    main()
