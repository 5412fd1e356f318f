#!/usr/bin/env python3
"""rostest node: with ~map_source external the explorer takes the SLAM stand-in's map and
map -> odom: it publishes no map of its own, its status is in the stand-in's map frame
(the goal where it was given there, the known area that of the stand-in's map), its
waypoints in odom are its map waypoints moved by the stand-in's transform, and it reaches
the U-trap's goal."""
import math
import threading
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid

from cae_explore.frames import to_parent, yaw_of_quaternion
from cae_explore.msg import ExplorationStatus

SIM_TIME_LIMIT = 150.0  # s (the headless U-trap run takes about 40 s)


class ExploreSlamTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status, self.map, self.pairs = None, None, []
        self.tf = tf2_ros.Buffer(rospy.Duration(600.0))  # (the whole run)
        self.listener = tf2_ros.TransformListener(self.tf)
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.on_status)
        rospy.Subscriber("cae_explorer/waypoint", PoseStamped, self.on_waypoint)
        rospy.Subscriber("map", OccupancyGrid, self.on_map)

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def on_waypoint(self, msg):
        with self.lock:
            self.pairs.append((msg, self.status))

    def on_map(self, msg):
        with self.lock:
            self.map = msg

    def test_slam_map_and_transform_are_used(self):
        deadline = rospy.get_time() + SIM_TIME_LIMIT
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            with self.lock:
                if self.status is not None and self.status.outcome:
                    break
            rospy.sleep(0.5)
        with self.lock:
            status, grid, pairs = self.status, self.map, list(self.pairs)
        self.assertIsNotNone(status, "no status")
        self.assertEqual(status.outcome, "reached", "state %s after %.1f s" % (
            status.state, status.elapsed))
        self.assertEqual(status.header.frame_id, "map")
        self.assertAlmostEqual(status.goal.x, 9.0, places=6)
        self.assertAlmostEqual(status.goal.y, 0.0, places=6)
        known = sum(1 for v in grid.data if v != -1) * grid.info.resolution ** 2
        self.assertAlmostEqual(status.map_area, known, delta=1e-6 * known + 1e-9)
        publishers, _, _ = rosgraph.Master("/explore_slam_test").getSystemState()
        topic_publishers = dict((topic, nodes) for topic, nodes in publishers)
        self.assertEqual(topic_publishers.get("/map"), ["/slam_standin"])
        checked = 0
        for waypoint, st in pairs[-40:]:
            if st is None or not st.has_waypoint:
                continue
            try:
                t = self.tf.lookup_transform("map", "odom", waypoint.header.stamp,
                                             rospy.Duration(1.0))
            except tf2_ros.TransformException:
                continue
            tr, q = t.transform.translation, t.transform.rotation
            c = (tr.x, tr.y, yaw_of_quaternion(q.z, q.w))
            in_map = to_parent(c, (waypoint.pose.position.x, waypoint.pose.position.y))
            if math.hypot(in_map[0] - st.waypoint.x, in_map[1] - st.waypoint.y) < 0.05:
                checked += 1
        print("explore_slam: reached in %.1f s, %d waypoints matched through the stand-in's "
              "TF" % (status.elapsed, checked))
        self.assertGreater(checked, 5)


if __name__ == "__main__":
    rospy.init_node("explore_slam_test")
    rostest.rosrun("cae_explore", "explore_slam", ExploreSlamTest)
