#!/usr/bin/env python3
"""rostest node: with drifting odometry the explorer's TF map -> odom keeps the robot's
map pose on the ground truth (RMS <= 0.10 m over ``~sim_time`` s, where odometry alone is
off by more), the map and status are in ``map``, and each ``~waypoint`` (odom frame) is the
status's map waypoint moved by the map -> odom of its stamp.

The ground truth (``base_pose_ground_truth``, in the world frame) is taken relative to the
world's start pose, where the map frame starts.
"""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry

from cae_explore.frames import to_local, to_parent, yaw_of_quaternion
from cae_explore.msg import ExplorationStatus
from cae_explore.sim import load_world


class ExploreDriftTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth, self.odom, self.status, self.map_frame = {}, {}, None, None
        self.waypoints = []  # (stamp, x, y) in odom
        self.tf = tf2_ros.Buffer(rospy.Duration(600.0))  # (the whole run)
        self.listener = tf2_ros.TransformListener(self.tf)
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.keep, callback_args="truth")
        rospy.Subscriber("odom", Odometry, self.keep, callback_args="odom")
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.on_status)
        rospy.Subscriber("cae_explorer/waypoint", PoseStamped, self.on_waypoint)
        rospy.Subscriber("map", OccupancyGrid, self.on_map)

    def keep(self, msg, which):
        p = msg.pose.pose
        pose = (p.position.x, p.position.y, yaw_of_quaternion(p.orientation.z, p.orientation.w))
        with self.lock:
            getattr(self, which)[msg.header.stamp] = pose

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def on_waypoint(self, msg):
        with self.lock:
            self.waypoints.append((msg.header.stamp, msg.pose.position.x, msg.pose.position.y,
                                   self.status))

    def on_map(self, msg):
        with self.lock:
            self.map_frame = msg.header.frame_id

    def correction(self, stamp):
        t = self.tf.lookup_transform("map", "odom", stamp, rospy.Duration(1.0))
        tr, q = t.transform.translation, t.transform.rotation
        return (tr.x, tr.y, yaw_of_quaternion(q.z, q.w))

    def test_map_pose_follows_the_truth(self):
        start = load_world(rospy.get_param("~world")).start
        duration = rospy.get_param("~sim_time")
        t0 = None
        while not rospy.is_shutdown():
            with self.lock:
                status = self.status
            if status is not None and status.goal.x != 0.0:
                t0 = t0 or rospy.get_time()
                if rospy.get_time() - t0 > duration or status.outcome:
                    break
            rospy.sleep(0.5)
        self.assertEqual(self.map_frame, "map")
        self.assertEqual(status.header.frame_id, "map")
        with self.lock:
            stamps = sorted(set(self.truth) & set(self.odom))
            truth, odom = dict(self.truth), dict(self.odom)
            waypoints = list(self.waypoints)
        map_errors, odom_errors, turned, failed = [], [], [], []
        for stamp in stamps[::10]:
            try:
                c = self.correction(stamp)
            except tf2_ros.TransformException as exc:
                failed.append(str(exc))
                continue
            real = to_local(start, truth[stamp][:2])
            here = to_parent(c, odom[stamp][:2])
            map_errors.append(math.hypot(*(here - real)))
            odom_errors.append(math.hypot(*(odom[stamp][:2] - real)))
            turned.append(abs(c[2]))
        self.assertGreater(len(map_errors), 100, "%d poses with TF map -> odom of %d (%s)" % (
            len(map_errors), len(stamps), failed[:1] + failed[-1:]))
        rms = math.sqrt(sum(e * e for e in map_errors) / len(map_errors))
        odom_rms = math.sqrt(sum(e * e for e in odom_errors) / len(odom_errors))
        print("explore_drift: %d poses, map pose RMS error %.3f m (odometry's %.3f m), "
              "map -> odom turned up to %.4f rad" % (len(map_errors), rms, odom_rms,
                                                     max(turned)))
        self.assertLessEqual(rms, 0.10)
        self.assertGreater(odom_rms, rms)
        self.assertGreater(max(turned), 1e-3, "map -> odom never corrected anything")
        # Each waypoint in odom is the status's map waypoint moved by that scan's TF.
        checked = 0
        for stamp, x, y, status in waypoints[-50:]:
            if status is None or not status.has_waypoint:
                continue
            try:
                c = self.correction(stamp)
            except tf2_ros.TransformException:
                continue
            in_map = to_parent(c, (x, y))
            gap = math.hypot(in_map[0] - status.waypoint.x, in_map[1] - status.waypoint.y)
            if gap < 0.05:
                checked += 1
        self.assertGreater(checked, 10, "waypoints in odom do not match the map waypoints")


if __name__ == "__main__":
    rospy.init_node("explore_drift_test")
    rostest.rosrun("cae_explore", "explore_drift", ExploreDriftTest)
