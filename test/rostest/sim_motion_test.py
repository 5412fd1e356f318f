#!/usr/bin/env python3
"""rostest node: drive the simulated robot through cmd_vel and check what it did.

1. A 0.3 m/s command for 2 s of sim time moves the robot v * (t_last - t_first + timeout)
   metres (the acceleration and braking ramps cancel), within one physics step's travel.
2. After the last command the watchdog stops the robot: zero velocity once the
   cmd_vel timeout and the braking time have passed, and no more motion after that.
3. A NaN command is ignored: the robot stays still.
4. The reset service puts the robot back at the start.
"""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty

V = 0.3           # m/s
DRIVE_TIME = 2.0  # s of sim time
TIMEOUT = 0.2     # s, params/sim.yaml cmd_vel_timeout
A_MAX = 1.0       # m/s^2, TurtleBot2 profile
STEP = 1.0 / 40   # s, params/sim.yaml update_rate


class SimMotionTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth = None
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth)
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        deadline = rospy.get_rostime() + rospy.Duration(30.0)
        while self.latest() is None and rospy.get_rostime() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.assertIsNotNone(self.latest(), "no base_pose_ground_truth received")
        rospy.wait_for_service("reset_positions", 10.0)
        rospy.ServiceProxy("reset_positions", Empty)()
        rospy.sleep(0.5)

    def on_truth(self, msg):
        with self.lock:
            self.truth = msg

    def latest(self):
        with self.lock:
            return self.truth

    def position(self):
        m = self.latest()
        return m.pose.pose.position.x, m.pose.pose.position.y

    def test_drive_watchdog_nan_reset(self):
        x0, y0 = self.position()
        rate = rospy.Rate(20)
        t_first = rospy.get_rostime().to_sec()
        t_last = t_first
        while t_last - t_first < DRIVE_TIME and not rospy.is_shutdown():
            self.cmd.publish(Twist(linear=self._vec(V)))
            t_last = rospy.get_rostime().to_sec()
            rate.sleep()
        # Braking ends TIMEOUT + V / A_MAX after the last command; wait well past that.
        rospy.sleep(TIMEOUT + V / A_MAX + 0.5)
        x1, y1 = self.position()
        driven = math.hypot(x1 - x0, y1 - y0)
        expected = V * (t_last - t_first + TIMEOUT)
        # Commands land up to one physics step (and one 20 Hz publish period) off.
        self.assertAlmostEqual(driven, expected, delta=V * (STEP + 0.05) + 0.01,
                               msg="drove %.3f m, expected %.3f m" % (driven, expected))
        self.assertLess(abs(y1 - y0), 0.01, "a straight command must not turn")
        twist = self.latest().twist.twist
        self.assertEqual((twist.linear.x, twist.angular.z), (0.0, 0.0),
                         "watchdog did not stop the robot")
        rospy.sleep(1.0)
        x2, y2 = self.position()
        self.assertLess(math.hypot(x2 - x1, y2 - y1), 1e-9, "robot moved after the watchdog stop")

        # A NaN command is ignored (and logged), never integrated.
        for _ in range(10):
            self.cmd.publish(Twist(linear=self._vec(float("nan"))))
            rate.sleep()
        x3, y3 = self.position()
        self.assertLess(math.hypot(x3 - x2, y3 - y2), 1e-9, "a NaN command moved the robot")

        rospy.ServiceProxy("reset_positions", Empty)()
        rospy.sleep(0.5)
        x4, y4 = self.position()
        self.assertLess(math.hypot(x4 - x0, y4 - y0), 1e-6, "reset did not restore the start")

    @staticmethod
    def _vec(x):
        t = Twist().linear
        t.x = x
        return t


if __name__ == "__main__":
    rospy.init_node("sim_motion_test")
    rostest.rosrun("cae_explore", "sim_motion_test", SimMotionTest)
