#!/usr/bin/env python3
"""rostest node: explore.launch runs to the expected outcome, its bag analyses to the same
run, the headless runner agrees, and nothing listens beyond loopback.

Parameters: ``~world`` (the world file the launch runs), ``~method`` (the explorer's,
default ``cae``), ``~expect`` (outcome, default ``reached``), ``~sim_time_limit`` (s),
``~bag``, ``~check_bag`` (false: only the outcome, for the laser-profile tests),
``~pedestrians`` (false: the world was run without its people), ``~shield`` (false: the
launch ran without the time-to-collision shield), ``~compare_headless`` (the headless
trial of the same world, method and seed with the same model: ``outcome``, the same
outcome and contacts; ``all``, also time and distance within 10 %; ``""``: none).

Waits for the explorer's outcome, stops ``rosbag record`` (which closes the bag), then
reads the bag with ``cae_explore.analysis.bags`` (rosbags), as ``cae-explore analyze`` does.
"""
import os
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospkg
import rospy
import rostest

from cae_explore.msg import ExplorationStatus
from listening import is_loopback, listening_addresses


class ExploreCorridorTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status = None
        rospy.Subscriber("cae_explorer/status", ExplorationStatus, self.keep)

    def keep(self, msg):
        with self.lock:
            self.status = msg

    def test_1_master_and_nodes_listen_on_loopback_only(self):
        """As make demo runs them (through tools/env.sh): no socket on another interface."""
        master = rosgraph.Master("/explore_corridor_test")
        needed = {"/cae_sim", "/cae_explorer", "/cae_policy"}
        deadline = time.time() + 60.0
        while not needed <= set(rosnode.get_node_names()) and time.time() < deadline:
            time.sleep(0.5)
        self.assertLessEqual(needed, set(rosnode.get_node_names()))
        pids = {"master": master.getPid()}
        for name in rosnode.get_node_names():
            uri = rosnode.get_api_uri(master, name, skip_cache=True)
            code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/explore_corridor_test")
            self.assertEqual(code, 1, name)
            pids[name] = pid
        for name, pid in sorted(pids.items()):
            addresses = listening_addresses(pid)
            self.assertTrue(addresses, "%s (pid %d) listens on nothing?" % (name, pid))
            wide = [a for a in addresses if not is_loopback(a[0])]
            self.assertEqual(wide, [], "%s listens beyond loopback: %s" % (name, wide))
        print("explore_corridor: %d processes listen on loopback only" % len(pids))

    def test_2_outcome_and_bag_agree(self):
        limit = rospy.get_param("~sim_time_limit")
        expect = rospy.get_param("~expect", "reached")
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
        self.assertEqual(status.outcome, expect, "outcome %r after %.1f s, %.1f m"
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
        print("explore_corridor: status %.3f m, bag %.3f m, row %s"
              % (reported, row["distance_m"], row))
        world = os.path.basename(rospy.get_param("~world")).rsplit(".", 1)[0]
        method = rospy.get_param("~method", "cae")
        self.assertEqual((row["outcome"], row["world"], row["method"]), (expect, world, method))
        self.assertEqual(row["collisions"], int(expect == "collision"), row)
        self.assertLessEqual(abs(row["distance_m"] - reported), max(0.02 * reported, 0.3),
                             "bag %.2f m vs status %.2f m" % (row["distance_m"], reported))
        compare = rospy.get_param("~compare_headless", "")
        if compare:
            self.compare_headless(row, limit, numbers=compare == "all")

    def compare_headless(self, row, limit, numbers):
        from cae_explore.runner import run_trial
        model = os.path.join(rospkg.RosPack().get_path("cae_explore"), "models", "pretrained.npz")
        import dataclasses
        from cae_explore.sim import load_world
        world = load_world(rospy.get_param("~world"))
        if not rospy.get_param("~pedestrians", True):  # as the launch ran it
            world = dataclasses.replace(world, pedestrians=[])
        headless, _, _ = run_trial(world, method=rospy.get_param("~method", "cae"), seed=0,
                                   policy=model, time_limit=limit,
                                   shield=rospy.get_param("~shield", True))
        print("explore_corridor: headless %s" % (headless,))
        self.assertEqual(headless.outcome, row["outcome"], headless)
        self.assertEqual(headless.collisions, row["collisions"], headless)
        for key in ("time_s", "distance_m") if numbers else ():
            ours, theirs = row[key], getattr(headless, key)
            self.assertLessEqual(abs(ours - theirs), 0.1 * theirs,
                                 "%s: ROS %.2f vs headless %.2f (more than 10 %%)"
                                 % (key, ours, theirs))


if __name__ == "__main__":
    rospy.init_node("explore_corridor_test")
    rostest.rosrun("cae_explore", "explore_corridor", ExploreCorridorTest)
