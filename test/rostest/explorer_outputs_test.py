#!/usr/bin/env python3
"""rostest node: the explorer's markers are valid for RViz, its map and candidates are
consistent, and it reaches the U-trap goal (status outcome 'reached') in time."""
import threading
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import Marker, MarkerArray

from cae_explore.msg import CandidateArray, ExplorationStatus

SIM_TIME_LIMIT = 150.0  # s of sim time for the whole run (the headless run takes ~40 s)


class ExplorerOutputsTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.last = {}
        for topic, kind in (("cae_explorer/candidate_markers", MarkerArray),
                            ("cae_explorer/candidates", CandidateArray),
                            ("cae_explorer/status", ExplorationStatus),
                            ("map", OccupancyGrid)):
            rospy.Subscriber(topic, kind, self.keep, callback_args=topic)

    def keep(self, msg, topic):
        with self.lock:
            self.last[topic] = msg

    def get(self, topic):
        with self.lock:
            return self.last.get(topic)

    def wait_for(self, predicate, limit):
        deadline = rospy.get_time() + limit
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            if predicate():
                return True
            rospy.sleep(0.2)
        return predicate()

    def test_markers_map_candidates_and_goal(self):
        self.assertTrue(self.wait_for(lambda: self.get("cae_explorer/candidate_markers")
                                      is not None, 30.0), "no markers")
        markers = self.get("cae_explorer/candidate_markers").markers
        self.assertGreater(len(markers), 0)
        for m in markers:
            self.assertEqual(m.header.frame_id, "map")
            self.assertIn(m.type, (Marker.SPHERE_LIST, Marker.SPHERE))
            self.assertIn(m.action, (Marker.ADD, Marker.DELETE))
            if m.action == Marker.ADD:
                self.assertGreater(min(m.scale.x, m.scale.y, m.scale.z), 0.0)
                self.assertGreater(m.color.a, 0.0)
                self.assertAlmostEqual(m.pose.orientation.w, 1.0)
        self.assertTrue(self.wait_for(lambda: self.get("map") is not None, 30.0), "no map")
        grid = self.get("map")
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertTrue(set(grid.data) <= {-1, 0, 100})
        self.assertIn(0, grid.data)
        candidates = self.get("cae_explorer/candidates")
        self.assertGreater(candidates.generated, 0)
        self.assertEqual(candidates.header.frame_id, "map")
        self.assertEqual(grid.header.frame_id, "map")

        def finished():
            status = self.get("cae_explorer/status")
            return status is not None and status.outcome != ""
        self.assertTrue(self.wait_for(finished, SIM_TIME_LIMIT), "exploration did not end")
        status = self.get("cae_explorer/status")
        self.assertEqual(status.outcome, "reached")
        self.assertGreater(status.distance_travelled, 7.0)
        self.assertGreater(status.map_area, 10.0)
        # The progress watch's report: measured, and no stall on the way to the U-trap's goal.
        self.assertGreater(status.longest_no_progress, 0.0)
        self.assertLess(status.longest_no_progress, status.elapsed + 1.0)
        self.assertEqual((status.stalls, status.recovery, status.recovery_outcome), (0, "", ""))


if __name__ == "__main__":
    rospy.init_node("explorer_outputs_test")
    rostest.rosrun("cae_explore", "explorer_outputs_test", ExplorerOutputsTest)
