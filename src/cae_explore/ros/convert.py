"""Conversions between the core's plain data and ROS messages."""
import math

import rospy
from geometry_msgs.msg import Quaternion, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import Marker, MarkerArray

from cae_explore.msg import Pedestrian, PedestrianArray


def yaw_to_quaternion(yaw):
    """A z-axis rotation as a geometry_msgs/Quaternion."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def scan_to_msg(scan, frame_id, stamp):
    """:class:`cae_explore.sim.Scan` -> sensor_msgs/LaserScan."""
    msg = LaserScan()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.angle_min, msg.angle_max = scan.angle_min, scan.angle_max
    msg.angle_increment = scan.angle_increment
    msg.time_increment, msg.scan_time = scan.time_increment, scan.scan_time
    msg.range_min, msg.range_max = scan.range_min, scan.range_max
    msg.ranges = scan.ranges.tolist()
    return msg


def odometry_msg(pose, frame_id, child_frame_id, stamp):
    """:class:`cae_explore.sim.Pose2D` -> nav_msgs/Odometry (twist in the child frame)."""
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.child_frame_id = child_frame_id
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose.x, pose.y
    msg.pose.pose.orientation = yaw_to_quaternion(pose.yaw)
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = pose.v, pose.w
    return msg


def transform_msg(x, y, yaw, frame_id, child_frame_id, stamp, z=0.0):
    """A planar pose as a geometry_msgs/TransformStamped."""
    msg = TransformStamped()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.child_frame_id = child_frame_id
    msg.transform.translation.x, msg.transform.translation.y = x, y
    msg.transform.translation.z = z
    msg.transform.rotation = yaw_to_quaternion(yaw)
    return msg


def pedestrians_msg(states, frame_id, stamp):
    """``(N, 5)`` pedestrian states -> cae_explore/PedestrianArray."""
    msg = PedestrianArray()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    for i, (x, y, vx, vy, r) in enumerate(states):
        p = Pedestrian(id=i, radius=float(r))
        p.position.x, p.position.y = float(x), float(y)
        p.velocity.x, p.velocity.y = float(vx), float(vy)
        msg.pedestrians.append(p)
    return msg


def pedestrian_markers(states, frame_id, stamp):
    """``(N, 5)`` pedestrian states -> a MarkerArray of green cylinders for RViz."""
    markers = MarkerArray()
    for i, (x, y, _, _, r) in enumerate(states):
        m = Marker()
        m.header.stamp, m.header.frame_id = stamp, frame_id
        m.ns, m.id, m.type, m.action = "pedestrians", i, Marker.CYLINDER, Marker.ADD
        m.pose.position.x, m.pose.position.y, m.pose.position.z = float(x), float(y), 0.85
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = 2 * float(r)
        m.scale.z = 1.7
        m.color.r, m.color.g, m.color.b, m.color.a = 0.1, 0.7, 0.3, 0.8
        m.lifetime = rospy.Duration(1.0)
        markers.markers.append(m)
    return markers
