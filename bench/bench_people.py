#!/usr/bin/env python3
"""The laser people tracker against the simulator's ground truth, as a table.

For each scene (env1, env2, the cafeteria, the car park) and laser (URG-04LX, UTM-30LX),
the robot explores toward the scene's goal (the explorer with the go-to-point controller:
the tracker must cope with a moving robot; a run that ends starts the scene again) while
:mod:`cae_explore.perception.people` tracks from its scans. Ground truth: the people in
line of sight within 8 m (the beam toward a person's centre reaches it), against the
tracks where the laser looks within 8 m. Per scene:
recall and precision (a match within 0.35 m), MOTA, MOTP and identity switches per
person-minute (CLEAR-MOT by motmetrics), position and velocity RMSE of matched tracks
older than 0.5 s, and the tracker's time per scan (detection and update), p99. Targets:
recall and precision >= 0.90, velocity RMSE <= 0.20 m/s, p99 <= 1 ms per 1081-beam scan.

Run: tools/env.sh python bench/bench_people.py [--seconds 60] [--seeds 2]
"""
import argparse
import math
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
import motmetrics as mm  # noqa: E402
import numpy as np  # noqa: E402

from cae_explore.frames import to_local, to_parent  # noqa: E402
from cae_explore.perception import check_scan  # noqa: E402
from cae_explore.perception.people import PeopleTracker, detect_people  # noqa: E402
from cae_explore.planning import Explorer, GoToPointParams, go_to_point  # noqa: E402
from cae_explore.sim import PROFILES, Simulator, load_world  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
SCENES = ("env1", "env2", "cafeteria", "car_park")
MATCH, SIGHT, OLD = 0.35, 8.0, 0.5  # m, m, s


def visible(beams, gt_pose, people):
    """Indices of the ``people`` ``(P, 5)`` (world frame) the laser sees: within SIGHT and
    the laser's range, in its field of view, and not behind something nearer."""
    seen = []
    rel = to_local(gt_pose, people[:, :2]) - beams.origin if len(people) else np.zeros((0, 2))
    for i, (px, py) in enumerate(rel):
        dist = math.hypot(px, py)
        if dist > SIGHT or dist - people[i, 4] > beams.range_max:
            continue
        off = np.abs((beams.angle - math.atan2(py, px) + math.pi) % (2 * math.pi) - math.pi)
        j = int(np.argmin(off))
        if off[j] > 0.05:  # outside the field of view
            continue
        reach = beams.range[j]
        if beams.hit[j] and reach < dist - people[i, 4] - 0.1:  # something nearer in the way
            continue
        seen.append(i)
    return seen


def run(scene, laser, seed, seconds):
    sim = Simulator(load_world(REPO / "worlds" / f"{scene}.yaml"), laser=PROFILES[laser])
    lp = sim.laser
    result = sim.reset(seed=seed)
    gt = result.ground_truth
    explorer = Explorer(to_local((gt.x, gt.y, gt.yaw), sim.goal))
    tracker, controller = PeopleTracker(), GoToPointParams(robot_radius=sim.robot.radius)
    acc = mm.MOTAccumulator(auto_id=True)
    times, pos_err, vel_err, person_s = [], [], [], 0.0
    dt = 1.0 / lp.rate_hz
    runs, elapsed = 0, 0.0  # sim s over all runs (a run that ends starts the scene again)
    while elapsed < seconds:
        elapsed += dt
        s = result.scan
        beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                           s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))
        odom = (result.odom.x, result.odom.y, result.odom.yaw)
        gt_pose = (result.ground_truth.x, result.ground_truth.y, result.ground_truth.yaw)
        decision = explorer.update(result.time, odom, beams)
        # Tracked on the explorer's map, as the nodes and the runner track: its frame is the
        # scan-matched pose's, which leaves odometry's as matching corrects it.
        pose = explorer.pose
        t0 = time.perf_counter()
        detections = detect_people(beams, pose, tracker.params, explorer.grid)
        tracks = tracker.update(result.time, detections)
        times.append(time.perf_counter() - t0)
        people = result.pedestrians
        seen = visible(beams, gt_pose, people)
        person_s += len(seen) * dt
        # Ground truth in the map frame (the robot's true pose put at its map pose).
        truth = to_parent(pose, to_local(gt_pose, people[seen, :2])) if seen else np.zeros((0, 2))
        # Scored: the tracks where the laser looks, within SIGHT (a person the tracker
        # keeps behind the robot is for the shield, not a detection).
        hyp_xy = np.array([t.position for t in tracks]).reshape(-1, 2)
        near = np.hypot(*(hyp_xy - np.asarray(pose[:2])).T) <= SIGHT
        tracks = [t for t, ok in zip(tracks, near & detections.in_view(hyp_xy)) if ok]
        hyp = np.array([t.position for t in tracks]).reshape(-1, 2)
        d2 = mm.distances.norm2squared_matrix(truth, hyp, max_d2=MATCH ** 2)
        # (ids of a new run are new people: a track of the last run is not a switch)
        acc.update([1000 * runs + i for i in seen], [100000 * runs + t.id for t in tracks], d2)
        turn = gt_pose[2] - pose[2]  # world -> map rotation of velocities
        for r, c in zip(*np.nonzero(np.isfinite(d2))):
            track = tracks[c]
            if result.time - track.born < OLD:
                continue
            if d2[r, c] == np.nanmin(d2[r]):
                v = to_parent((0.0, 0.0, -turn), people[seen[r], 2:4][None])[0]
                pos_err.append(d2[r, c])
                vel_err.append(float(np.sum((track.velocity - v) ** 2)))
        if decision.state == "done" or result.collision is not None:
            runs += 1
            result = sim.reset(seed=seed + 1000 * runs)  # a new run of the same scene
            gt = result.ground_truth
            explorer = Explorer(to_local((gt.x, gt.y, gt.yaw), sim.goal))
            tracker.reset()
            continue
        v, w = (0.0, decision.turn) if decision.waypoint is None else \
            go_to_point(controller, pose, decision.waypoint, beams)  # (a map-frame waypoint)
        result = sim.step(v, w, dt)
    return acc, times, pos_err, vel_err, person_s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="sim time per run, s")
    parser.add_argument("--seeds", type=int, default=2)
    args = parser.parse_args()
    print("| scene | laser | recall | precision | MOTA | MOTP (RMS m) | ID switches / person-min "
          "| pos RMSE (m) | vel RMSE (m/s) | p99 per scan (ms) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    mh = mm.metrics.create()
    for scene in SCENES:
        for laser in ("urg04lx", "utm30lx"):
            accs, times, pos, vel, person_s = [], [], [], [], 0.0
            for seed in range(args.seeds):
                acc, t, p, v, s = run(scene, laser, seed, args.seconds)
                accs.append(acc)
                times += t
                pos += p
                vel += v
                person_s += s
            summary = mh.compute_many(accs, metrics=["recall", "precision", "mota", "motp",
                                                     "num_switches"], generate_overall=True)
            row = summary.loc["OVERALL"]
            per_min = row["num_switches"] / max(person_s / 60.0, 1e-9)
            print(f"| {scene} | {laser} | {row['recall']:.3f} | {row['precision']:.3f} | "
                  f"{row['mota']:.3f} | {math.sqrt(row['motp']):.3f} | {per_min:.2f} | "
                  f"{math.sqrt(np.mean(pos)) if pos else float('nan'):.3f} | "
                  f"{math.sqrt(np.mean(vel)) if vel else float('nan'):.3f} | "
                  f"{1e3 * np.percentile(times, 99):.2f} |")


if __name__ == "__main__":
    main()
