#!/usr/bin/env python3
"""rostest node: explore.launch reaches the corridor goal; its bag analyses to the same run.

With ``~check_bag: false`` only the outcome is checked (the laser-profile tests).

Waits for the explorer's outcome, stops ``rosbag record`` (which closes the bag), then
reads the bag with ``cae_explore.analysis.bags`` (rosbags), as ``cae-explore analyze`` does.
"""
import os
import threading
import time
import unittest

import rosnode
import rospy
import rostest

from cae_explore.msg import ExplorationStatus


class ExploreCorridorTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status = None
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.keep)

    def keep(self, msg):
        with self.lock:
            self.status = msg

    def test_goal_reached_and_bag_agrees(self):
        limit = rospy.get_param("~sim_time_limit")
        bag = rospy.get_param("~bag", "")
        while not rospy.is_shutdown():
            with self.lock:
                status = self.status
            if status is not None and status.outcome:
                break
            if status is not None and status.elapsed > limit:
                self.fail("no outcome after %.0f s of sim time (state %s, %.1f m)"
                          % (status.elapsed, status.state, status.distance_travelled))
            rospy.sleep(0.5)
        self.assertEqual(status.outcome, "reached", "outcome %r after %.1f s, %.1f m"
                         % (status.outcome, status.elapsed, status.distance_travelled))
        if not rospy.get_param("~check_bag", True):
            return
        rospy.sleep(1.0)  # let the record node write the final status messages
        with self.lock:
            reported = self.status.distance_travelled
        rosnode.kill_nodes(["/record"])
        deadline = time.time() + 30.0
        while time.time() < deadline and (os.path.exists(bag + ".active")
                                          or not os.path.exists(bag)):
            time.sleep(0.2)
        self.assertTrue(os.path.exists(bag), "rosbag record did not close %s" % bag)

        from cae_explore.analysis.bags import analyze_bag  # needs rosbags (the .venv)
        row = analyze_bag(bag)
        print("explore_corridor: status %.3f m, bag %.3f m, row %s" % (reported, row["distance_m"], row))
        self.assertEqual(row["reached"], 1, row)
        self.assertEqual(row["world"], "corridor", row)
        self.assertEqual(row["method"], "cae", row)
        self.assertGreater(row["distance_m"], 40.0, row)
        self.assertLess(abs(row["distance_m"] - reported) / reported, 0.02,
                        "bag %.2f m vs status %.2f m" % (row["distance_m"], reported))


if __name__ == "__main__":
    rospy.init_node("explore_corridor_test")
    rostest.rosrun("cae_explore", "explore_corridor", ExploreCorridorTest)
