"""The one input path of the explorer and the policy nodes: scans and odometry, checked.

Each odometry message passes the :class:`~cae_explore.perception.odometry.OdometryGate`
(stamps in order, a real pose, no jump beyond ``max_odom_jump``); each scan passes the
:class:`~cae_explore.perception.stamps.StampOrder`, the laser mount
(:class:`~cae_explore.ros.laser_mount.LaserMount`) and the scan checks
(:func:`~cae_explore.perception.check_scan`). What is refused is logged, throttled, with
the node's name and the reason, and never reaches the core.
"""
import rospy

from cae_explore.perception import ScanError
from cae_explore.perception.odometry import OdometryGate
from cae_explore.perception.stamps import StampOrder
from cae_explore.ros import convert
from cae_explore.ros.laser_mount import LaserMount


class SensorInputs:
    """The last accepted odometry and the checks for the next scan.

    Attributes (read under the node's lock): ``pose`` ``(x, y, yaw)`` (m, rad, odom frame)
    of the last accepted odometry, ``odom_time`` (s, ROS time it arrived), ``odom_stamp``
    (s, its header stamp) and ``base_frame`` (its child frame); all None before the first.
    """

    def __init__(self, node_name, max_odom_jump, laser_mount, robot, tf_buffer=None):
        self.node_name = node_name
        self.odom_gate = OdometryGate(max_odom_jump)
        self.scan_order = StampOrder()
        self.mount = LaserMount(node_name, laser_mount, robot.mount, tf_buffer)
        self.pose = self.odom_time = self.odom_stamp = self.base_frame = None

    def odometry(self, msg):
        """Accept an Odometry message: its pose, or None (logged) when refused."""
        stamp = msg.header.stamp.to_sec()
        pose = self.odom_gate.accept(stamp, *convert.odometry_fields(msg))
        if pose is None:
            hint = " (~max_odom_jump)" if self.odom_gate.jumped else ""
            rospy.logwarn_throttle(5.0, "%s: odom ignored: %s%s"
                                   % (self.node_name, self.odom_gate.reason, hint))
            return None
        self.pose, self.odom_time, self.odom_stamp = pose, rospy.get_time(), stamp
        self.base_frame = msg.child_frame_id
        return pose

    def scan(self, msg):
        """A LaserScan's checked :class:`~cae_explore.perception.Beams`, or None (logged)."""
        if not self.scan_order.accept(msg.header.stamp.to_sec()):
            rospy.logwarn_throttle(5.0, "%s: scan ignored: %s"
                                   % (self.node_name, self.scan_order.reason))
            return None
        mount = self.mount.for_scan(msg.header.frame_id, self.base_frame)
        if mount is None:
            return None
        try:
            return convert.beams_from_msg(msg, mount)
        except ScanError as exc:
            rospy.logwarn_throttle(5.0, "%s: scan ignored: %s" % (self.node_name, exc))
            return None
