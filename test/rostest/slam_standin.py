#!/usr/bin/env python3
"""A stand-in for a robot's SLAM node (slam_toolbox, gmapping...), for rostests: it
publishes the world's walls as ``map`` (latched, frame ``map`` = the world frame) and the
TF ``map -> odom`` that puts the odometry on the simulator's ground truth (so it moves as
the odometry drifts). ``~world``: the world file the simulator runs."""
import threading

import rospy
import tf2_ros
from nav_msgs.msg import OccupancyGrid, Odometry

from cae_explore.frames import compose, inverse, yaw_of_quaternion
from cae_explore.planning.dijkstra import known_map
from cae_explore.ros import convert
from cae_explore.sim import load_world


def pose_of(msg):
    p = msg.pose.pose
    return (p.position.x, p.position.y, yaw_of_quaternion(p.orientation.z, p.orientation.w))


class SlamStandIn:
    def __init__(self):
        world = load_world(rospy.get_param("~world"))
        self.lock = threading.Lock()
        self.truth = {}
        self.tf = tf2_ros.TransformBroadcaster()
        self.pub_map = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.pub_map.publish(convert.grid_msg(known_map(world, (0.0, 0.0, 0.0)), "map",
                                              rospy.Time.now()))
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth, queue_size=20)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=20)

    def on_truth(self, msg):
        with self.lock:
            self.truth[msg.header.stamp] = pose_of(msg)
            while len(self.truth) > 200:
                self.truth.pop(min(self.truth))

    def on_odom(self, msg):
        rospy.sleep(0.01)  # (the truth of the same stamp may come just after)
        with self.lock:
            truth = self.truth.get(msg.header.stamp)
        if truth is None:
            return
        x, y, yaw = compose(truth, inverse(pose_of(msg)))
        self.tf.sendTransform(convert.transform_msg(x, y, yaw, "map", "odom",
                                                    msg.header.stamp + rospy.Duration(0.1)))


if __name__ == "__main__":
    rospy.init_node("slam_standin")
    SlamStandIn()
    rospy.spin()
