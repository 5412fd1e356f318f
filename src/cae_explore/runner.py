"""Headless trials: the simulator, the explorer and a local controller in one process.

The same core the ROS nodes call, stepped as fast as the machine allows. The explorer
sees only what a robot has: the scan and the odometry; the goal is handed over in the
map frame (which starts as the odom frame, at the robot's start pose), as the explorer
node receives it. The ground truth only scores: ``pose_error_m``.
"""
import math
import time as wallclock
from dataclasses import dataclass

import numpy as np

from .command import decision_command
from .frames import to_local
from .params import check_number
from .perception import check_scan
from .planning import Explorer, ExplorerParams, GoToPointParams, go_to_point
from .planning.controller import pursue
from .planning.dijkstra import DijkstraFollower
from .perception.people import PeopleTracker, detect_people
from .safety import SafetyLayer, SafetyParams, Shield, ShieldParams, people_now
from .sim import Simulator, load_world


@dataclass
class TrialResult:
    """One trial's numbers (the columns of the benchmark tables)."""

    world: str
    method: str
    seed: int
    outcome: str
    reached: int
    time_s: float
    distance_m: float
    candidates: int
    map_area_m2: float
    collisions: int
    min_clearance_m: float
    wall_s: float
    pose_error_m: float = float("nan")  # RMS of the map-frame pose's position error over
    # the run's steps against the ground truth (absolute trajectory error), m
    stalls: int = 0  # stalls the explorer's progress watch answered with a recovery step
    longest_no_progress_s: float = 0.0  # the longest time without progress, s


def run_trial(world, method="cae", seed=0, start=None, goal=None, time_limit=600.0, dt=0.1,
              explorer_params=None, controller=GoToPointParams(), on_step=None, bag=None,
              policy=None, shield=True):
    """Run one exploration trial to its outcome.

    Args:
        world: a World or a path to a world file.
        method: ``cae``, ``gdae``, ``frontier`` (see :class:`ExplorerParams`) or
            ``dijkstra`` (plans on the full map: the baseline).
        start, goal: override the world's, world frame.
        time_limit: simulated seconds before ``timeout``.
        dt: control period, s (one scan per step).
        controller: :class:`GoToPointParams` of the simple go-to-point controller, used
            when ``policy`` is None.
        policy: optional path of a numpy actor (``models/*.npz``): the TD3 policy drives
            to the explorer's waypoints through :class:`PolicyDriver`, as the policy node
            does, for every method: the Dijkstra baseline's carrot on its planned path
            too, so that the methods differ only in how they choose where to go. Every
            command passes the :class:`SafetyLayer`, as on the robot. With the simple
            controller, Dijkstra's carrot is followed by the go-to-point controller, and
            by pure pursuit (:func:`~cae_explore.planning.controller.pursue`) where that
            finds no free heading.
        shield: track people from the scans (:mod:`~cae_explore.perception.people`, on the
            explorer's map) and pass every command through the time-to-collision
            :class:`~cae_explore.safety.Shield` before the safety layer, as the policy
            node does with ``~shield`` (both on by default).
        on_step: optional ``f(sim, explorer, decision)`` called after every step.
        bag: optional path: write /odom (every step), /cae_explorer/status (2 Hz and at
            the end), and the final /map and /cae_explorer/candidates there, as
            ``rosbag record`` would (needs rosbags).
    Returns:
        ``(TrialResult, explorer, simulator)``.
    """
    check_number("time_limit", time_limit, 0, 1e7, "s", low_open=True)
    check_number("dt", dt, 0, 10, "s", low_open=True)
    if not hasattr(world, "segments"):
        world = load_world(world, start=start, goal=goal)
    sim = Simulator(world)
    result = sim.reset(seed=seed, start=start, goal=goal)
    start_pose = (result.ground_truth.x, result.ground_truth.y, result.ground_truth.yaw)
    if sim.goal is None:
        raise ValueError(f"{world.path}: the world has no goal: pass one")
    if method == "dijkstra":
        explorer = DijkstraFollower(world, start_pose, sim.goal)
    else:
        params = explorer_params or ExplorerParams(method=method)
        explorer = Explorer(to_local(start_pose, sim.goal), params)  # the odom frame
    driver = None
    if policy is not None:
        from .policy.actor import NumpyActor
        from .policy.driver import DriverParams, PolicyDriver
        driver = PolicyDriver(NumpyActor.load(policy), DriverParams.for_robot(sim.robot))
    drive_to = _local_controller(method, driver, controller)
    safety = SafetyLayer(SafetyParams.for_robot(sim.robot))
    limits = controller if driver is None else driver.actor.observation  # its v_max, w_max
    guard = (Shield(ShieldParams.for_controller(sim.robot, limits.v_max, limits.w_max))
             if shield else None)
    sees_people = driver is not None and driver.actor.observation.people > 0
    tracker = PeopleTracker() if shield or sees_people else None
    lp = sim.laser
    mount = (lp.mount_x, lp.mount_y, lp.mount_yaw)
    collisions, min_clear = 0, math.inf
    squared_error, error_steps = 0.0, 0  # of the map-frame position against the truth
    wall0 = wallclock.perf_counter()
    decision = None
    writer = None
    if bag is not None:
        from .analysis.bags import RunBagWriter
        writer = RunBagWriter(bag, {"world": world.name, "method": method, "seed": seed,
                                    "robot_radius": sim.robot.radius})
    next_status = 0.0
    while True:
        scan = result.scan
        beams = check_scan(scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max,
                           scan.ranges, scan.angle_max, mount)
        odom = result.odom
        pose = (odom.x, odom.y, odom.yaw)
        if result.collision is not None:
            collisions += 1
            if writer is not None:
                gt = result.ground_truth
                writer.write_contact(result.time, result.collision, (gt.x, gt.y))
            decision = explorer.finish("collision")
        elif result.time >= time_limit:
            decision = explorer.finish("timeout")
        else:
            decision = explorer.update(result.time, pose, beams)
        if on_step is not None:
            on_step(sim, explorer, decision)
        if writer is not None:
            writer.write_odom(result.time, pose)
            if result.time >= next_status or decision.state == "done":
                writer.write_status(result.time, explorer, method, decision.turn)
                next_status += 0.5
        if decision.state == "done":
            break
        # The map-frame pose (scan matched): the waypoint, the map and the people are there.
        pose = explorer.pose
        people = None
        if tracker is not None:  # (after the explorer's update: its map has this scan)
            tracked = tracker.update(result.time, detect_people(beams, pose, tracker.params,
                                                                explorer.grid))
            people = tracked if sees_people else None
        v, w = decision_command(decision.waypoint, decision.turn,
                                lambda waypoint: drive_to(waypoint, pose, beams, result.time,
                                                          people))
        if guard is not None:
            v, w = guard.command(v, w, pose, beams.points(),
                                 people_now(tracker.hazards(result.time), result.time))
        v, w = safety.filter(result.time, v, w, beams.points(), result.time, result.time)
        truth = to_local(start_pose, (result.ground_truth.x, result.ground_truth.y))
        squared_error += float((pose[0] - truth[0]) ** 2 + (pose[1] - truth[1]) ** 2)
        error_steps += 1
        result = sim.step(v, w, dt)
        gt = result.ground_truth
        # The exact clearance only where the distance field (at most field.error above it)
        # cannot rule out a new minimum: most steps are plainly farther.
        if world.field.distance_at(gt.x, gt.y) - world.field.error - sim.robot.radius < min_clear:
            min_clear = min(min_clear, world.clearance_at(gt.x, gt.y, reach=1.0) - sim.robot.radius)
    summary = TrialResult(
        world=world.name, method=method, seed=seed, outcome=explorer.outcome,
        reached=int(explorer.outcome == "reached"), time_s=round(result.time, 3),
        distance_m=round(explorer.distance, 3), candidates=explorer.store.generated,
        map_area_m2=round(explorer.grid.known_area(), 3), collisions=collisions,
        min_clearance_m=round(min_clear, 3) if math.isfinite(min_clear) else float("nan"),
        wall_s=round(wallclock.perf_counter() - wall0, 3),
        pose_error_m=round(math.sqrt(squared_error / error_steps), 4) if error_steps
        else float("nan"), stalls=len(explorer.recoveries),
        longest_no_progress_s=round(explorer.stall_report(result.time)[1], 1))
    if writer is not None:
        writer.write_map(result.time, explorer.grid)
        writer.write_candidates(result.time, explorer.store)
        writer.write_trajectory(result.time, explorer.trajectory)
        writer.close()
    return summary, explorer, sim


def _local_controller(method, driver, controller):
    """``f(waypoint, pose, beams, now, people=None) -> (v, w)``: how this trial drives to a
    waypoint (``people``: the tracker's, for a policy that sees them)."""
    if driver is not None:
        return lambda waypoint, pose, beams, now, people=None: driver.command(
            now, beams, now, pose, now, waypoint, people)
    if method == "dijkstra":
        def follow_path(waypoint, pose, beams, now, people=None):
            # Round people like the explorers; where the scan leaves no free heading (a
            # doorway the planned path threads exactly), pure pursuit of the path.
            v, w = go_to_point(controller, pose, waypoint, beams)
            if v == 0.0:  # half way to the carrot: cuts the doorway's corner less
                v, w = pursue(controller, pose, 0.5 * (np.asarray(pose[:2]) + waypoint))
            return v, w
        return follow_path
    return lambda waypoint, pose, beams, now, people=None: go_to_point(controller, pose, waypoint,
                                                                      beams)
