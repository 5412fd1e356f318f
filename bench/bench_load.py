#!/usr/bin/env python3
"""Load test through ROS: the explorer and policy nodes fed 1081-beam scans at 40 Hz.

A real master (roscore on a free port, loopback only) and the shipped nodes
(explorer.launch with ``controller: external``, which tracks people on every scan, and
policy.launch, the default model through the time-to-collision shield, as shipped)
run as separate processes. This process is the robot: the core simulator in the cafeteria
(ten people) with a UTM-30LX, stepped every 25 ms of wall time with the newest
``cmd_vel``, publishing ``odom`` and then ``scan`` (stamped with the wall-clock ROS time;
``/use_sim_time`` false). The policy answers each scan it processes with one ``cmd_vel``
and the explorer with one ``~waypoint`` stamped as the scan.

Measured, per scan: scan published -> its ``cmd_vel`` (the first command after it and
before the next scan; none: the scan was dropped, as queue size 1 does under load), and
scan published -> its waypoint (matched by stamp). Runs end at the outcome (the nodes are
started again, a new seed) or at the time budget. Target: ``cmd_vel`` p99 < 25 ms.
``bench/bench_load_core.py`` is the same load on the core alone, in one thread.

Run: tools/env.sh python bench/bench_load.py [--minutes 3]
"""
import argparse
import os
import socket
import subprocess
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

import numpy as np  # noqa: E402  (cae_explore and its messages: from tools/env.sh's workspace)

PERIOD = 0.025  # s: a UTM-30LX scans at 40 Hz
TARGET_P99_MS = 25.0


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Robot:
    """The simulated robot behind ROS topics, and the latencies of the answers."""

    def __init__(self, rospy, seed):
        from geometry_msgs.msg import PoseStamped, Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan

        from cae_explore.msg import ExplorationStatus
        from cae_explore.sim import PROFILES, Simulator, load_world
        self.rospy = rospy
        self.sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"),
                             laser=PROFILES["utm30lx"])
        self.lock = threading.Lock()
        self.new_run(seed)
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=1)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=10, tcp_nodelay=True)
        rospy.Subscriber("cae_explorer/waypoint", PoseStamped, self.on_waypoint, queue_size=10,
                         tcp_nodelay=True)
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.on_status, queue_size=5)

    def new_run(self, seed):
        with self.lock:
            self.result = self.sim.reset(seed=seed)
            self.command = (0.0, 0.0)
            self.sent = []         # (wall time, stamp s) of each scan
            self.commands = []     # wall time of each cmd_vel
            self.waypoints = {}    # stamp s -> wall time of its waypoint
            self.outcome = ""

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append(time.perf_counter())
            self.command = (msg.linear.x, msg.angular.z)

    def on_waypoint(self, msg):
        with self.lock:
            self.waypoints.setdefault(msg.header.stamp.to_sec(), time.perf_counter())

    def on_status(self, msg):
        if msg.outcome:
            self.outcome = msg.outcome

    def publish(self):
        from cae_explore.ros import convert
        stamp = self.rospy.Time.now()
        self.pub_odom.publish(convert.odometry_msg(self.result.odom, "odom", "base_footprint",
                                                   stamp))
        scan = convert.scan_to_msg(self.result.scan, "base_laser_link", stamp)
        with self.lock:
            self.sent.append((time.perf_counter(), stamp.to_sec()))
        self.pub_scan.publish(scan)

    def step(self):
        with self.lock:
            v, w = self.command
        self.result = self.sim.step(v, w, PERIOD)

    def latencies(self, since):
        """``(policy, explorer)`` latencies in ms of the scans sent after ``since``, and
        the number of scans without a command."""
        with self.lock:
            sent, commands, waypoints = list(self.sent), np.array(self.commands), dict(self.waypoints)
        policy, explorer, missing = [], [], 0
        for k, (t, stamp) in enumerate(sent[:-1]):
            if t < since:
                continue
            nxt = sent[k + 1][0]
            answers = commands[(commands > t) & (commands <= nxt + 0.1)]
            first = answers.min() if len(answers) else None
            if first is None or first > nxt:
                missing += 1
            else:
                policy.append(1e3 * (first - t))
            if stamp in waypoints:
                explorer.append(1e3 * (waypoints[stamp] - t))
        return policy, explorer, missing


def launch_nodes(goal):
    cmd = ["roslaunch", "--wait", "cae_explore", "explorer.launch", "controller:=external",
           "goal:=[%.3f, %.3f]" % goal]
    explorer = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    policy = subprocess.Popen(["roslaunch", "--wait", "cae_explore", "policy.launch"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return [explorer, policy]


def stop(processes):
    for p in processes:
        p.terminate()
    for p in processes:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=3.0, help="measured wall time, min")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    os.environ.setdefault("ROS_IP", "127.0.0.1")
    master = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL,
                              stderr=subprocess.STDOUT)
    import rospy
    from cae_explore.frames import to_local
    try:
        rospy.init_node("bench_load_robot", disable_signals=True)
        rospy.set_param("/use_sim_time", False)
        policy, explorer, missing, runs, measured = [], [], 0, 0, 0.0
        budget = 60.0 * args.minutes
        robot = Robot(rospy, args.seed)
        while budget > 0 and not rospy.is_shutdown():
            robot.new_run(args.seed + runs)
            gt = robot.result.ground_truth
            goal = tuple(to_local((gt.x, gt.y, gt.yaw), robot.sim.goal))
            nodes = launch_nodes(goal)
            runs += 1
            # Until both nodes answer (their start is not measured), then the run.
            slot, started = time.perf_counter(), None
            while True:
                robot.publish()
                if started is None and robot.commands and robot.waypoints:
                    started = time.perf_counter()
                if started is not None and (robot.outcome or robot.result.collision is not None
                                            or time.perf_counter() - started > budget):
                    break
                robot.step()
                slot += PERIOD
                time.sleep(max(0.0, slot - time.perf_counter()))
            budget -= time.perf_counter() - started
            measured += time.perf_counter() - started - 1.0
            p, e, m = robot.latencies(started + 1.0)
            policy += p
            explorer += e
            missing += m
            stop(nodes)
            end = robot.outcome or ("contact" if robot.result.collision is not None else "budget")
            rospy.loginfo("run %d: %s, %d scans" % (runs, end, len(p) + m))
        p50, p99 = np.percentile(policy, [50, 99])
        e50, e99 = np.percentile(explorer, [50, 99])
        total = len(policy) + missing
        print(f"load test through ROS: {args.minutes:g} min at 40 Hz, 1081-beam scans, "
              f"{runs} runs, the shipped explorer and policy nodes")
        print(f"scans {total} ({total / measured:.1f} Hz achieved), answered by cmd_vel "
              f"{len(policy)}, not answered {missing} ({100.0 * missing / max(total, 1):.2f} %)")
        print(f"scan -> cmd_vel: p50 {p50:.2f} ms, p99 {p99:.2f} ms, max {max(policy):.2f} ms "
              f"(target p99 < {TARGET_P99_MS:g} ms: {'met' if p99 < TARGET_P99_MS else 'MISSED'})")
        print(f"scan -> waypoint: p50 {e50:.2f} ms, p99 {e99:.2f} ms ({len(explorer)} scans)")
    finally:
        rospy.signal_shutdown("done")
        master.terminate()
        master.wait(timeout=20)


if __name__ == "__main__":
    main()
