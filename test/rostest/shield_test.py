#!/usr/bin/env python3
"""rostest node: with the shield on, a person walking at the robot never touches it.

Watches the simulator's ground truth (``base_pose_ground_truth``, ``pedestrians``), every
``/cmd_vel`` and the explorer's ``~people`` until the explorer's outcome (or
``~sim_time_limit`` s of simulated time), then asserts: the outcome is ``reached``; the
gap between the robot's and each person's disc stayed above zero at every message of
``pedestrians``; every command was finite; the tracker reported the person coming at
the robot (a track moving toward -x faster than 0.5 m/s); and once the person had walked
past, out of the laser's view behind the robot, the explorer published hypotheses of them
on ``~people_unseen`` (in the odom frame, walking back toward +x), drawn on
``~people_unseen_markers`` (RViz cylinders, namespace ``people_unseen``).
"""
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from visualization_msgs.msg import MarkerArray

from cae_explore.msg import ExplorationStatus, PedestrianArray, People
from cae_explore.robot import TURTLEBOT2


class ShieldTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.robot = None
        self.min_gap = math.inf
        self.commands, self.bad_commands = 0, []
        self.oncoming = 0
        self.unseen_messages, self.unseen_back, self.unseen_frames = 0, 0, set()
        self.unseen_drawn = 0  # markers of hypotheses
        self.status = None
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth)
        rospy.Subscriber("pedestrians", PedestrianArray, self.on_pedestrians)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        rospy.Subscriber("cae_explorer/people", People, self.on_people)
        rospy.Subscriber("cae_explorer/people_unseen", People, self.on_unseen)
        rospy.Subscriber("cae_explorer/people_unseen_markers", MarkerArray,
                         self.on_unseen_markers)
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.on_status)

    def on_truth(self, msg):
        with self.lock:
            self.robot = (msg.pose.pose.position.x, msg.pose.pose.position.y)

    def on_pedestrians(self, msg):
        with self.lock:
            if self.robot is None:
                return
            for p in msg.pedestrians:
                gap = (math.hypot(p.position.x - self.robot[0], p.position.y - self.robot[1])
                       - p.radius - TURTLEBOT2.radius)
                self.min_gap = min(self.min_gap, gap)

    def on_cmd(self, msg):
        with self.lock:
            self.commands += 1
            if not (math.isfinite(msg.linear.x) and math.isfinite(msg.angular.z)):
                self.bad_commands.append((msg.linear.x, msg.angular.z))

    def on_people(self, msg):
        with self.lock:
            self.oncoming += sum(1 for p in msg.people if p.velocity.x < -0.5)

    def on_unseen(self, msg):
        with self.lock:
            self.unseen_messages += 1
            self.unseen_frames.add(msg.header.frame_id)
            self.unseen_back += sum(1 for p in msg.people if p.velocity.x > 0.5)

    def on_unseen_markers(self, msg):
        with self.lock:
            self.unseen_drawn += sum(1 for m in msg.markers if m.ns == "people_unseen")

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def test_the_robot_keeps_clear_of_a_person_walking_at_it(self):
        limit = rospy.get_param("~sim_time_limit")
        deadline = time.time() + 140.0
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                status = self.status
            if status is not None and (status.outcome or status.elapsed > limit):
                break
            time.sleep(0.2)
        with self.lock:
            status, gap = self.status, self.min_gap
            commands, bad, oncoming = self.commands, list(self.bad_commands), self.oncoming
            unseen, back, frames = self.unseen_messages, self.unseen_back, self.unseen_frames
            drawn = self.unseen_drawn
        print("shield: outcome %r after %.1f s, smallest gap %.3f m, %d commands, %d oncoming "
              "track reports, %d people_unseen messages with %d hypotheses walking back"
              % (status and status.outcome, status and status.elapsed, gap, commands, oncoming,
                 unseen, back))
        self.assertIsNotNone(status, "no explorer status")
        self.assertEqual(status.outcome, "reached")
        self.assertGreater(gap, 0.0, "the person touched the robot")
        self.assertGreater(commands, 100)
        self.assertEqual(bad, [], "non-finite commands on /cmd_vel")
        self.assertGreater(oncoming, 0, "the tracker never reported the person walking at it")
        self.assertGreater(unseen, 100, "~people_unseen is not published once per scan")
        self.assertEqual(frames, {"odom"})
        self.assertGreater(back, 0, "no hypothesis of the person who walked out of view")
        self.assertGreater(drawn, 0, "no marker of a hypothesis on ~people_unseen_markers")


if __name__ == "__main__":
    rospy.init_node("shield_test")
    rostest.rosrun("cae_explore", "shield", ShieldTest)
