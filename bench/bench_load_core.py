#!/usr/bin/env python3
"""Load test of the core alone: explorer + policy + safety fed 1081-beam scans at 40 Hz,
in one thread (``bench/bench_load.py`` is the same load through the ROS nodes).

A UTM-30LX in the cafeteria (ten people) produces a scan every 25 ms of wall time; one
thread takes the newest scan, runs the explorer update, the TD3 policy and the safety
layer, and steps the simulated robot with the command. A scan whose slot passes while the
previous one is still being processed is dropped (only the newest is used, as the nodes
do with queue size 1). The simulator producing the scans runs on the same core (a real
laser would not: pessimistic). When a run ends (goal reached, or the run gives up) a new
one starts, so the explorer's state is created and thrown away many times.

Reports: scans produced and dropped, processing latency (scan slot to command) p50 and
p99, and resident memory after a warm-up and at the end. Targets: p99 < 25 ms, memory
growth under 10 %.

Run: tools/env.sh python bench/bench_load_core.py [--minutes 10] [--warmup 30]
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

from cae_explore.perception import check_scan  # noqa: E402
from cae_explore.planning import Explorer  # noqa: E402
from cae_explore.policy import NumpyActor  # noqa: E402
from cae_explore.policy.driver import DriverParams, PolicyDriver  # noqa: E402
from cae_explore.frames import to_local  # noqa: E402
from cae_explore.safety import SafetyLayer  # noqa: E402
from cae_explore.sim import PROFILES, Simulator, load_world  # noqa: E402

PERIOD = 0.025  # s: a UTM-30LX scans at 40 Hz
TARGET_P99_MS, TARGET_GROWTH = 25.0, 0.10


def rss_bytes():
    """Resident set size of this process (Linux /proc), bytes."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


class System:
    """The simulated robot and the three stages the robot runs for each scan."""

    def __init__(self, seed):
        self.sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"),
                             laser=PROFILES["utm30lx"])
        self.actor = NumpyActor.load(REPO / "models" / "pretrained.npz")
        self.seed = seed
        self.runs = 0
        self.new_run()

    def new_run(self):
        result = self.sim.reset(seed=self.seed + self.runs)
        gt = result.ground_truth
        self.explorer = Explorer(to_local((gt.x, gt.y, gt.yaw), self.sim.goal))
        self.driver = PolicyDriver(self.actor, DriverParams())
        self.safety = SafetyLayer()
        self.result = result
        self.runs += 1

    def process(self, now):
        """Explorer, policy and safety for the newest scan: the command ``(v, w)``."""
        scan, odom, lp = self.result.scan, self.result.odom, self.sim.laser
        beams = check_scan(scan.angle_min, scan.angle_increment, scan.range_min,
                           scan.range_max, scan.ranges, scan.angle_max,
                           (lp.mount_x, lp.mount_y, lp.mount_yaw))
        pose = (odom.x, odom.y, odom.yaw)
        decision = self.explorer.update(now, pose, beams)
        if decision.state == "done" or self.result.collision is not None:
            return None
        if decision.waypoint is not None:
            v, w = self.driver.command(now, beams, now, pose, now, decision.waypoint)
        else:
            v, w = 0.0, decision.turn
        return self.safety.filter(now, v, w, beams.points(), now, now)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=10.0, help="wall time, min")
    parser.add_argument("--warmup", type=float, default=30.0,
                        help="s before the baseline memory reading")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    system = System(args.seed)
    latencies, produced, dropped = [], 0, 0
    rss_start = None
    t0 = time.perf_counter()
    slot = t0
    end = t0 + 60.0 * args.minutes
    while slot < end:
        now = time.perf_counter()
        if now < slot:
            time.sleep(slot - now)
        # The scan of this slot arrives; those whose slots passed meanwhile were dropped.
        missed = int((time.perf_counter() - slot) // PERIOD)
        produced += 1 + missed
        dropped += missed
        slot += missed * PERIOD
        sim_now = system.sim.time
        command = system.process(sim_now)
        latencies.append(time.perf_counter() - slot)
        if command is None:
            system.new_run()
        else:
            system.result = system.sim.step(command[0], command[1], PERIOD)
        if rss_start is None and time.perf_counter() - t0 >= args.warmup:
            rss_start = rss_bytes()
        slot += PERIOD
    rss_end = rss_bytes()
    lat = np.array(latencies) * 1e3
    p50, p99 = np.percentile(lat, [50, 99])
    growth = (rss_end - rss_start) / rss_start if rss_start else float("nan")
    print(f"load test: {args.minutes:g} min at 40 Hz, 1081-beam scans, {system.runs} runs")
    print(f"scans produced {produced}, processed {len(lat)}, dropped {dropped} "
          f"({100.0 * dropped / max(produced, 1):.2f} %)")
    print(f"latency (scan slot to command): p50 {p50:.2f} ms, p99 {p99:.2f} ms, max "
          f"{lat.max():.2f} ms (target p99 < {TARGET_P99_MS:g} ms: "
          f"{'met' if p99 < TARGET_P99_MS else 'MISSED'})")
    print(f"resident memory: {rss_start / 2**20:.1f} MiB after {args.warmup:g} s, "
          f"{rss_end / 2**20:.1f} MiB at the end: {100 * growth:+.1f} % (target < "
          f"{100 * TARGET_GROWTH:g} %: {'met' if growth < TARGET_GROWTH else 'MISSED'})")


if __name__ == "__main__":
    main()
