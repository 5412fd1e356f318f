#!/usr/bin/env python3
"""rostest node: the policy commands at the scan rate while a goal is set, every command is
finite and inside the limits, and cmd_vel is zero within 0.5 s after the scans stop."""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from sensor_msgs.msg import LaserScan

SCAN_HZ = 10.0  # urg04lx profile of test/data/open_room.yaml


class PolicyTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.relay = True
        self.commands = []  # (ros time, v, w)
        self.pub_scan = rospy.Publisher("policy_scan", LaserScan, queue_size=1)
        self.pub_goal = rospy.Publisher("test_waypoint", PoseStamped, queue_size=1, latch=True)
        rospy.Subscriber("scan", LaserScan, self.on_scan)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)

    def on_scan(self, msg):
        if self.relay:
            self.pub_scan.publish(msg)

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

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

        self.relay = False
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
