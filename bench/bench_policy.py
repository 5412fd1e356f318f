#!/usr/bin/env python3
"""Policy inference time on one core: observation + numpy actor for a 1081-beam scan.

Prints the median and p99 of (scan check + observation + actor) per scan, against the
0.3 ms target, and the torch actor measured in the same run as the baseline; then of
(scan check + people detection on a map + tracker update + observation with the 4 nearest
people + actor), the pipeline of a model that sees people (the model widened to them),
against 0.5 ms.
Run: tools/env.sh python bench/bench_policy.py [--model models/pretrained.npz]
"""
import argparse
from dataclasses import replace
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

import numpy as np  # noqa: E402

from cae_explore.mapping import OccupancyGrid  # noqa: E402
from cae_explore.perception import check_scan  # noqa: E402
from cae_explore.perception.people import PeopleTracker, detect_people  # noqa: E402
from cae_explore.policy.observation import widen_first_layer  # noqa: E402
from cae_explore.policy import NumpyActor, ObservationParams, observe  # noqa: E402
from cae_explore.sim import PROFILES, Simulator, load_world  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--scans", type=int, default=2000)
    args = parser.parse_args()
    if Path(args.model).exists():
        actor = NumpyActor.load(args.model)
    else:  # same sizes, random weights: the time does not depend on the values
        rng = np.random.default_rng(0)
        sizes = [25, 400, 300, 2]
        actor = NumpyActor([(rng.normal(size=(o, i)) * 0.05, np.zeros(o))
                            for i, o in zip(sizes[:-1], sizes[1:])], ObservationParams())
        print(f"({args.model} not found: timing an actor of the same sizes)")
    sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"), laser=PROFILES["utm30lx"])
    result = sim.reset(seed=0)
    scans, poses = [], []  # the scans, and the true poses they were taken at
    for _ in range(200):
        result = sim.step(0.3, 0.2, 0.1)
        scans.append(result.scan)
        gt = result.ground_truth
        poses.append((gt.x, gt.y, gt.yaw))
    times = []
    for k in range(args.scans):
        s = scans[k % len(scans)]
        start = time.perf_counter()
        beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                           s.angle_max)
        actor(observe(beams, (3.0, 1.0), (0.2, 0.1), actor.observation))
        times.append(time.perf_counter() - start)
    ms = np.array(times) * 1e3
    people_ms = _with_people(actor, scans, poses, args.scans)
    import torch
    torch.set_num_threads(1)
    from cae_explore.policy.config import TD3Config
    from cae_explore.policy.td3 import Actor
    net = Actor(25, TD3Config())
    obs = torch.zeros(1, 25)
    with torch.no_grad():
        t0 = time.perf_counter()
        for _ in range(args.scans):
            net(obs)
        torch_ms = (time.perf_counter() - t0) / args.scans * 1e3
    t0 = time.perf_counter()
    o = np.zeros(25, np.float32)
    for _ in range(args.scans):
        actor(o)
    numpy_ms = (time.perf_counter() - t0) / args.scans * 1e3
    print(f"1081-beam scan -> observation -> numpy actor: median {np.median(ms):.3f} ms, "
          f"p99 {np.percentile(ms, 99):.3f} ms (target median <= 0.3 ms: "
          f"{'met' if np.median(ms) <= 0.3 else 'MISSED'})")
    print(f"actor alone, same run: numpy {numpy_ms:.3f} ms, torch {torch_ms:.3f} ms per call "
          f"(numpy {torch_ms / numpy_ms:.1f}x faster)")
    print(f"1081-beam scan -> tracks -> observation with 4 people -> numpy actor: median "
          f"{np.median(people_ms):.3f} ms, p99 {np.percentile(people_ms, 99):.3f} ms (target "
          f"median <= 0.5 ms: {'met' if np.median(people_ms) <= 0.5 else 'MISSED'})")


def _with_people(actor, scans, poses, n):
    """ms per scan of the people-seeing pipeline: the scans' map first (as the explorer
    node has it when the tracker runs), then detection, tracking, observation, actor."""
    seeing = replace(actor.observation, people=4)
    (w0, b0), *rest = actor.layers
    wide = NumpyActor([(widen_first_layer(w0, seeing), b0), *rest], seeing)
    grid, tracker = OccupancyGrid(), PeopleTracker()
    for s, pose in zip(scans, poses):
        beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                           s.angle_max)
        grid.update(pose, beams.points(), beams.angle[beams.open], open_range=beams.range_max)
    times = []
    for k in range(n):
        s, pose = scans[k % len(scans)], poses[k % len(scans)]
        start = time.perf_counter()
        beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                           s.angle_max)
        people = tracker.update(0.1 * k, detect_people(beams, pose, tracker.params, grid))
        wide(observe(beams, (3.0, 1.0), (0.2, 0.1), seeing, people=people, pose=pose))
        times.append(time.perf_counter() - start)
    return np.array(times) * 1e3


if __name__ == "__main__":
    main()
