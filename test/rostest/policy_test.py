#!/usr/bin/env python3
"""rostest node: the policy commands at the scan rate while a goal is set, every command is
finite and inside the limits, and cmd_vel is zero within 0.5 s after the scans stop; while
the explorer looks around (no waypoint, a turn in its status) the robot turns on the spot
at that rate, as the headless runner turns it."""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from sensor_msgs.msg import LaserScan

from cae_explore.msg import ExplorationStatus

SCAN_HZ = 10.0  # urg04lx profile of test/data/open_room.yaml


class PolicyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # One relay for both tests (unittest makes an instance per test; a subscriber made
        # per instance would keep relaying after the other test stopped the scans).
        cls.lock = threading.Lock()
        cls.relay = True
        cls.commands = []  # (ros time, v, w)
        cls.pub_scan = rospy.Publisher("policy_scan", LaserScan, queue_size=1)
        cls.pub_goal = rospy.Publisher("test_waypoint", PoseStamped, queue_size=1, latch=True)
        cls.pub_status = rospy.Publisher("status", ExplorationStatus, queue_size=1, latch=True)
        rospy.Subscriber("scan", LaserScan, cls.on_scan)
        rospy.Subscriber("cmd_vel", Twist, cls.on_cmd)

    @classmethod
    def on_scan(cls, msg):
        if cls.relay:
            cls.pub_scan.publish(msg)

    @classmethod
    def on_cmd(cls, msg):
        with cls.lock:
            cls.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def test_look_around_turns_on_the_spot(self):
        while rospy.get_time() < 2.0:
            rospy.sleep(0.1)
        self.pub_status.publish(ExplorationStatus(state="look_around", has_waypoint=False,
                                                  turn=0.8))
        rospy.sleep(1.5)  # alpha_max 2 rad/s^2: 0.4 s to reach the turn
        with self.lock:
            self.commands.clear()
        rospy.sleep(2.0)
        with self.lock:
            window = list(self.commands)
        self.assertGreater(len(window), 10)
        for _, v, w in window:
            self.assertEqual(v, 0.0, "the robot drove while looking around")
            self.assertAlmostEqual(w, 0.8, places=6)
        self.pub_status.publish(ExplorationStatus(state="drive", has_waypoint=True))
        rospy.sleep(0.5)

    def test_rate_limits_and_stop(self):
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x, goal.pose.orientation.w = 6.0, 1.0  # 6 m ahead in odom
        deadline = rospy.get_time() + 20.0
        while rospy.get_time() < 2.0 and rospy.get_time() < deadline:
            rospy.sleep(0.1)
        self.pub_goal.publish(goal)
        rospy.sleep(1.0)
        with self.lock:
            self.commands.clear()
        t0 = rospy.get_time()
        rospy.sleep(4.0)
        with self.lock:
            window = [c for c in self.commands if c[0] >= t0]
        duration = rospy.get_time() - t0
        rate = len(window) / duration
        self.assertGreater(rate, 0.7 * SCAN_HZ, "cmd_vel at %.1f Hz" % rate)
        moving = [c for c in window if c[1] > 0.05]
        self.assertGreater(len(moving), 0, "the policy never drove toward the goal")
        for _, v, w in window:
            self.assertTrue(math.isfinite(v) and math.isfinite(w))
            self.assertLessEqual(abs(v), 0.7 + 1e-6)
            self.assertLessEqual(abs(w), math.pi + 1e-6)

        PolicyTest.relay = False
        t_stop = rospy.get_time()
        rospy.sleep(1.5)
        with self.lock:
            after = [c for c in self.commands if c[0] >= t_stop + 0.5]
        self.assertGreater(len(after), 0, "no command after the scans stopped (no watchdog)")
        for _, v, w in after:
            self.assertEqual((v, w), (0.0, 0.0), "cmd_vel not zero 0.5 s after the scans stopped")


if __name__ == "__main__":
    rospy.init_node("policy_test")
    rostest.rosrun("cae_explore", "policy_test", PolicyTest)
