#!/usr/bin/env python3
"""rostest node: bad scans, odometry and goals never become candidates or commands."""
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan

from cae_explore.msg import ExplorationStatus


def scan(ranges, angle_min=-1.5, angle_increment=0.01, angle_max=None):
    msg = LaserScan()
    msg.header.stamp, msg.header.frame_id = rospy.Time.now(), "base_laser_link"
    msg.angle_min, msg.angle_increment = angle_min, angle_increment
    msg.angle_max = angle_min + angle_increment * (len(ranges) - 1) if angle_max is None else angle_max
    msg.range_min, msg.range_max = 0.05, 5.6
    msg.ranges = ranges
    return msg


def odom(x, y):
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = rospy.Time.now(), "odom"
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.w = 1.0
    return msg


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status, self.commands, self.warnings = None, [], []
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.on_status)
        rospy.Subscriber("/rosout", Log, self.on_log)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=10)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=10)
        self.pub_goal = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        rospy.sleep(1.5)  # connections

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def on_log(self, msg):
        if msg.name == "/cae_explorer" and msg.level == Log.WARN:
            with self.lock:
                self.warnings.append(msg.msg)

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((msg.linear.x, msg.angular.z))

    def send(self, msgs, pub):
        for m in msgs:
            pub.publish(m)
            rospy.sleep(0.1)

    def drive_once(self):
        """A good scan with fresh odometry: the robot drives toward the goal (5, 0)."""
        for _ in range(3):
            self.pub_odom.publish(odom(0.0, 0.0))
            rospy.sleep(0.02)
            self.pub_scan.publish(scan([4.0] * 301))
            rospy.sleep(0.08)

    def test_bad_inputs_are_refused(self):
        self.drive_once()
        rospy.sleep(0.3)
        with self.lock:
            forward = [v for v, _ in self.commands if v > 0.0]
            self.commands = []
        self.assertTrue(forward, "a good scan gave no forward command (the checks below "
                                 "would see nothing)")
        nan_scan = scan([float("nan")] * 301)
        negative = scan([-1.0] * 301)
        empty = scan([])
        zero_increment = scan([1.0] * 301, angle_increment=0.0, angle_max=1.5)
        mismatch = scan([1.0] * 301, angle_max=2.9)
        for bad in [nan_scan, negative, empty, zero_increment, mismatch] * 2:
            self.pub_odom.publish(odom(0.0, 0.0))  # fresh odometry: only the scan is bad
            self.pub_scan.publish(bad)
            rospy.sleep(0.1)
        rospy.sleep(0.5)
        with self.lock:
            status, commands = self.status, list(self.commands)
        self.assertIsNotNone(status)
        self.assertGreaterEqual(len(commands), 10, "each refused scan zeroes cmd_vel")
        self.assertEqual(set(commands), {(0.0, 0.0)}, "a bad scan made the robot move")

        # NaN and jumping odometry are refused: the distance travelled stays 0.
        bad_odom = odom(float("nan"), 0.0)
        self.send([bad_odom, odom(50.0, 0.0), odom(0.0, 0.0)], self.pub_odom)
        self.drive_once()
        rospy.sleep(1.0)
        with self.lock:
            self.assertLess(self.status.distance_travelled, 1e-6)

        # A goal in a frame with no transform is refused: the exploration stops.
        goal = PoseStamped()
        goal.header.frame_id = "nowhere"
        goal.pose.position.x, goal.pose.orientation.w = -7.0, 1.0
        self.pub_goal.publish(goal)
        rospy.sleep(1.5)
        with self.lock:
            self.assertEqual(self.status.state, "waiting_for_goal")
            warnings = "\n".join(self.warnings)
        # Each kind of bad input was reported, by name, once.
        for expected in ("laser blind: no usable reading", "scan ignored: scan has no ranges",
                         "scan ignored: scan angle_increment is 0",
                         "scan ignored: scan has 301 ranges but", "odometry ignored: odometry pose",
                         "odometry ignored: jumped", "goal refused: no transform"):
            self.assertEqual(warnings.count(expected), 1, "%r in %s" % (expected, warnings))


if __name__ == "__main__":
    rospy.init_node("explorer_bad_input_test")
    rostest.rosrun("cae_explore", "explorer_bad_input_test", BadInputTest)
