#!/usr/bin/env python3
"""rostest node: a fake robot with scripted faults, and what the real nodes do about them.

The fake robot is the core simulator on the corridor world, stepped here on the wall
clock at real time: it publishes /clock, scan and odom and drives by cmd_vel. For each
fault, from a robot driving toward the goal: within 0.2 s of wall time of the fault
``cmd_vel`` is zero and stays zero while the fault lasts; the robot drives again when the
inputs are good again; each node that sees the fault says so in exactly one warning line
naming itself and the cause.
"""
import math
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import LaserScan

from cae_explore.ros import convert
from cae_explore.sim import Simulator, load_world

STEP = 0.05      # s of sim and wall time per step; a scan every other step (10 Hz)
REACT = 0.2      # s of wall time from the fault to a zero cmd_vel
MOVING = 0.05    # m/s: a command faster than this drives


class FakeRobot:
    """The simulator behind ROS topics, with switches for faults."""

    def __init__(self):
        path = rospkg.RosPack().get_path("cae_explore") + "/worlds/corridor.yaml"
        self.sim = Simulator(load_world(path))
        self.sim.reset(seed=0)
        self.lock = threading.Lock()
        self.command = (0.0, 0.0, -math.inf)  # v, w, wall time
        self.ranges = None       # a value every beam reads (a blind laser), or None
        self.frame = "base_laser_link"  # the scans' frame_id
        self.paused = False      # nothing is published: a dead simulator
        self.odom_offset = 0.0   # m added to the odometry's x (a relocalising driver)
        self.clock_base = 0.0    # s: ROS time = clock_base + sim time
        self.last_published = None  # wall time of the last message
        self.scan_changed_at = None  # wall time of the first scan since ranges or frame changed
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=2)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=5)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=1)
        threading.Thread(target=self.run, daemon=True).start()

    def on_cmd(self, msg):
        with self.lock:
            self.command = (msg.linear.x, msg.angular.z, time.monotonic())

    def restart(self):
        """The simulator restarts: the robot back at its start, ROS time back to zero."""
        with self.lock:
            self.sim.reset(seed=0)
            self.clock_base = 0.0
            self.odom_offset = 0.0

    def run(self):
        due, steps = time.monotonic(), 0
        while not rospy.is_shutdown():
            due += STEP
            time.sleep(max(0.0, due - time.monotonic()))
            with self.lock:
                if self.paused:
                    continue
                v, w, at = self.command
                if time.monotonic() - at > 0.5:
                    v, w = 0.0, 0.0
                steps += 1
                result = self.sim.step(v, w, STEP, scan=steps % 2 == 0)
                stamp = rospy.Time.from_sec(self.clock_base + result.time)
                ranges, offset, frame = self.ranges, self.odom_offset, self.frame
            self.pub_clock.publish(Clock(clock=stamp))
            o = result.odom
            odom = convert.odometry_msg(o, "odom", "base_footprint", stamp)
            odom.pose.pose.position.x += offset
            self.pub_odom.publish(odom)
            if result.scan is not None:
                msg = convert.scan_to_msg(result.scan, frame, stamp)
                if ranges is not None:
                    msg.ranges = [ranges] * len(msg.ranges)
                sent = time.monotonic()  # (before: a node's warning can arrive before
                self.pub_scan.publish(msg)  # publish returns, and must count as after it)
                if self.scan_changed_at is None:
                    self.scan_changed_at = sent
            self.last_published = time.monotonic()


class FaultsTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.commands = []  # (wall time, v, w)
        self.warnings = []  # (wall time, node, text)
        self.infos = []
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=100)
        rospy.Subscriber("/rosout", Log, self.on_log, queue_size=100)
        self.goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1,
                                        latch=True)
        self.robot = FakeRobot()

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((time.monotonic(), msg.linear.x, msg.angular.z))

    def on_log(self, msg):
        with self.lock:
            if msg.level >= Log.WARN:
                self.warnings.append((time.monotonic(), msg.name, msg.msg))
            elif msg.level == Log.INFO:
                self.infos.append((time.monotonic(), msg.name, msg.msg))

    # ---------------------------------------------------------------- helpers

    def wait_driving(self, within=20.0):
        """Wall time when the robot drives (a command above MOVING), failing after ``within``."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < within:
            with self.lock:
                moving = [t for t, v, _ in self.commands if t > t0 and abs(v) > MOVING]
            if len(moving) >= 3:
                return moving[-1]
            time.sleep(0.05)
        self.fail("the robot did not drive within %g s" % within)

    def commands_between(self, t0, t1):
        with self.lock:
            return [c for c in self.commands if t0 <= c[0] <= t1]

    def check_stop(self, name, fault_at, until, hold=True):
        """A zero command within REACT of ``fault_at``, and (``hold``) only zero until
        ``until``."""
        after = self.commands_between(fault_at, until)
        zero = next((t for t, v, w in after if v == 0.0 and w == 0.0), None)
        self.assertIsNotNone(zero, "%s: cmd_vel never zero" % name)
        self.assertLessEqual(zero - fault_at, REACT, "%s: first zero %.3f s after the fault"
                             % (name, zero - fault_at))
        moving = [(round(t - fault_at, 3), v, w) for t, v, w in after
                  if hold and t > zero and (v != 0.0 or w != 0.0)]
        self.assertEqual(moving, [], "%s: non-zero commands during the fault" % name)
        print("faults: %-22s first zero %.3f s after it, %d zero commands while it lasted"
              % (name, zero - fault_at, len(after)))

    def check_warned(self, name, since, pattern, nodes=("/cae_policy", "/cae_explorer")):
        """Exactly one warning line from each node since ``since``: it matches ``pattern``
        and names the node."""
        time.sleep(0.3)  # /rosout latency
        with self.lock:
            lines = [(n, m) for t, n, m in self.warnings if t >= since]
        for node in nodes:
            mine = [m for n, m in lines if n == node]
            self.assertEqual(len(mine), 1, "%s: %s: expected one warning, got %s"
                             % (name, node, mine))
            self.assertRegex(mine[0], pattern)
            self.assertTrue(mine[0].startswith(node.lstrip("/") + ":"), mine[0])

    def inject(self, name, start, stop, pattern, duration=2.0, react=0.0, nodes=None,
               lasting=True):
        """Drive, apply the fault, check the stop and the warnings, undo it, drive again.
        ``react``: s the fault is allowed to last before it counts (a documented time);
        ``lasting`` False: the fault is over at once (a clock jump: the new run's inputs are
        good), only the stop counts."""
        self.wait_driving()
        fault_at = start()
        time.sleep(duration)
        self.check_stop(name, fault_at + react, time.monotonic(), hold=lasting)
        self.check_warned(name, fault_at, pattern, **({} if nodes is None else
                                                       {"nodes": nodes}))
        stop()
        self.wait_driving()

    # ---------------------------------------------------------------- the faults

    def blind(self, value):
        def start():  # the fault starts with the first blind scan
            with self.robot.lock:
                self.robot.ranges, self.robot.scan_changed_at = value, None
            while self.robot.scan_changed_at is None:
                time.sleep(0.005)
            return self.robot.scan_changed_at

        def stop():
            with self.robot.lock:
                self.robot.ranges = None
        return start, stop

    def test_faults_stop_the_robot_and_are_reported_once(self):
        while not rospy.is_shutdown() and rospy.get_time() < 1.0:
            time.sleep(0.05)
        self.wait_driving()
        time.sleep(0.3)
        with self.lock:  # a good start warns of nothing (no "stale" before the first scan)
            self.assertEqual([m for _, n, m in self.warnings
                              if n in ("/cae_policy", "/cae_explorer")], [])
        # A blind laser (REP 117): errors and too-near readings at once, no-return after
        # the documented 0.5 s (~max_no_return_time).
        for value in (math.nan, -1.0, 0.0, 0.01):
            self.inject("blind laser %g" % value, *self.blind(value), r"laser blind: no usable")
        self.inject("blind laser +inf", *self.blind(math.inf), r"laser blind: no return",
                    react=0.5)

        # Scans from another frame than the laser's (a second laser, a misconfigured driver).
        def other_frame():  # the fault starts with the first scan from it
            with self.robot.lock:
                self.robot.frame, self.robot.scan_changed_at = "other_laser", None
            while self.robot.scan_changed_at is None:
                time.sleep(0.005)
            return self.robot.scan_changed_at

        def laser_frame():
            with self.robot.lock:
                self.robot.frame = "base_laser_link"
        self.inject("scan from another frame", other_frame, laser_frame,
                    r"scan ignored: scan from frame 'other_laser', but the laser's is "
                    r"'base_laser_link'")

        # A dead clock: the simulator stops publishing anything.
        def pause():
            with self.robot.lock:
                self.robot.paused = True
                return self.robot.last_published

        def resume():
            with self.robot.lock:
                self.robot.paused = False
        self.inject("dead clock", pause, resume, r"no (scan|odometry)( and no \w+)? for more than",
                    nodes=("/cae_policy",))

        # An odometry jump of 9 m: refused, then the new stream accepted after 1 s.
        def jump():
            with self.robot.lock:
                self.robot.odom_offset = -9.0
            return time.monotonic()
        self.inject("odometry jump", jump, lambda: None, r"odometry ignored: jumped \d\.\d\d m",
                    duration=0.8)
        with self.lock:
            accepted = [m for _, n, m in self.infos if "odometry accepted again" in m]
        self.assertTrue(any(m.startswith("cae_policy:") for m in accepted), accepted)

        # The clock jumps back: the simulator restarts (robot at its start, time 0).
        def restart():
            self.robot.restart()
            return time.monotonic()
        self.inject("clock jump back", restart, lambda: None, r"ROS time moved back",
                    duration=0.3, lasting=False)

        # Goals out of bounds: refused, the robot stops until a good goal comes.
        for x in (1e12, 3e4, math.nan):
            def far_goal(x=x):
                goal = PoseStamped()
                goal.header.frame_id = "odom"
                goal.pose.position.x, goal.pose.orientation.w = x, 1.0
                self.goal_pub.publish(goal)
                return time.monotonic()

            def good_goal():
                goal = PoseStamped()
                goal.header.frame_id = "odom"
                goal.pose.position.x, goal.pose.orientation.w = 46.0, 1.0
                self.goal_pub.publish(goal)
            self.inject("goal x=%g" % x, far_goal, good_goal, r"goal refused",
                        nodes=("/cae_explorer",))


if __name__ == "__main__":
    rospy.init_node("faults_test")
    rostest.rosrun("cae_explore", "faults", FaultsTest)
