#!/usr/bin/env python3
"""rostest node: relays the simulator's scans, kills the relay, watches /cmd_vel.

Checks, in sim time: the robot is driving before; the first zero command comes within
0.2 s of the last scan; every command for the next 2 s is zero; after the relay comes back
the robot drives again within 2 s.
"""
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from sensor_msgs.msg import LaserScan


class ScanLossTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.relay = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.relaying = True
        self.last_relayed = None
        self.commands = []  # (sim time received, v, w)
        rospy.Subscriber("scan_sim", LaserScan, self.on_scan, queue_size=1)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=50)

    def on_scan(self, msg):
        with self.lock:
            if self.relaying:
                self.relay.publish(msg)
                self.last_relayed = rospy.get_time()

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def wait_until(self, t):
        while not rospy.is_shutdown() and rospy.get_time() < t:
            rospy.sleep(0.05)

    def moving_between(self, t0, t1):
        with self.lock:
            return [c for c in self.commands if t0 <= c[0] <= t1 and abs(c[1]) > 0.05]

    def test_stop_on_scan_loss_and_resume(self):
        while not rospy.is_shutdown() and rospy.get_time() < 1.0:
            rospy.sleep(0.05)  # sim time starts
        self.wait_until(8.0)
        self.assertTrue(self.moving_between(2.0, 8.0), "the robot never drove before the kill")
        with self.lock:  # the scan publisher dies
            self.relaying = False
            self.relay.unregister()
            killed_at = self.last_relayed
        self.wait_until(killed_at + 2.5)
        with self.lock:
            after = [c for c in self.commands if c[0] > killed_at]
        self.assertTrue(after, "no cmd_vel at all after the scans stopped")
        zero_from = next((t for t, v, w in after if v == 0.0 and w == 0.0), None)
        self.assertIsNotNone(zero_from, "cmd_vel never went to zero")
        self.assertLessEqual(zero_from - killed_at, 0.2,
                             "first zero command %.3f s after the last scan" % (zero_from - killed_at))
        late = [c for c in after if zero_from <= c[0] <= killed_at + 2.5]
        self.assertGreater(len(late), 20, "the zero commands are not repeated")
        self.assertTrue(all(v == 0.0 and w == 0.0 for _, v, w in late),
                        "a non-zero command while the scans were gone")
        with self.lock:  # the scans return
            self.relay = rospy.Publisher("scan", LaserScan, queue_size=1)
            self.relaying = True
            back_at = rospy.get_time()
        self.wait_until(back_at + 4.0)
        self.assertTrue(self.moving_between(back_at, back_at + 4.0),
                        "the robot did not drive again after the scans returned")
        print("scan_loss: first zero %.3f s after the last scan; %d zero commands in 2.5 s"
              % (zero_from - killed_at, len(late)))


if __name__ == "__main__":
    rospy.init_node("scan_loss_test")
    rostest.rosrun("cae_explore", "scan_loss", ScanLossTest)
