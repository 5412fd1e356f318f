"""The TD3 policy as a ROS node: drives to the explorer's local goal.

Subscribes ``scan``, ``odom``, ``waypoint`` (PoseStamped, the explorer's ``~waypoint``) and
``status`` (the explorer's ExplorationStatus); publishes ``cmd_vel`` once per scan (and
zero from a 50 Hz watchdog when scans stop). Stops when there is no goal, when scan or
odometry is older than ``~stale_after``, and when the explorer's run is over. Every
command passes the :class:`~cae_explore.safety.SafetyLayer` (``~safety_*``: stale sensors
within ``~safety_stale_after``, obstacles in the driving direction, limits). Refuses to
start on a missing or mismatched model or a parameter out of range. The laser mount comes
from ``~laser_*`` or tf (``~laser_mount``, :mod:`cae_explore.ros.laser_mount`). Parameters:
params/policy.yaml.
"""
import math
import threading

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from cae_explore.errors import CaeError
from cae_explore.msg import ExplorationStatus
from cae_explore.params import check_number
from cae_explore.policy import NumpyActor
from cae_explore.policy.driver import DriverParams, PolicyDriver
from cae_explore.perception.odometry import OdometryGate
from cae_explore.perception.stamps import StampOrder
from cae_explore.ros import convert
from cae_explore.ros.laser_mount import LaserMount
from cae_explore.safety import SafetyLayer, SafetyParams

# ~safety_NAME parameters -> SafetyParams fields (the limits are the driver's).
SAFETY_KEYS = {"safety_margin": "margin", "safety_reaction_time": "reaction_time",
               "safety_stale_after": "stale_after", "safety_escape_turn": "escape_turn",
               "robot_radius": "robot_radius"}


class PolicyNode:
    def __init__(self):
        model = rospy.get_param("~model", "")
        if not model:
            raise CaeError("~model: required: the path of an actor .npz (see models/)")
        actor = NumpyActor.load(model)  # PolicyModelError names the file and the problem
        limits = {k: rospy.get_param("~" + k, v) for k, v in DriverParams().__dict__.items()}
        self.driver = PolicyDriver(actor, DriverParams(**limits))
        safety = {field: rospy.get_param("~" + key, getattr(SafetyParams(), field))
                  for key, field in SAFETY_KEYS.items()}
        self.safety = SafetyLayer(SafetyParams(
            v_max=limits["v_max"], w_max=limits["w_max"], a_max=limits["a_max"],
            alpha_max=limits["alpha_max"], **safety))
        self.mount = LaserMount("cae_policy")  # ~laser_mount, ~laser_*
        self.base_frame = None  # the odometry's child frame (None: no odometry yet)
        self.odom_gate = OdometryGate(check_number(
            "~max_odom_jump", rospy.get_param("~max_odom_jump", 1.0), 0, 1000, "m",
            low_open=True))
        self.lock = threading.Lock()
        self.scan_order = StampOrder()  # stamps going back
        self.pose = self.odom_time = self.goal = None
        self.scan_time = None
        self.finished = False
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("waypoint", PoseStamped, self.on_goal, queue_size=1)
        rospy.Subscriber("status", ExplorationStatus, self.on_status, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Timer(rospy.Duration(0.02), self.watchdog)
        rospy.loginfo("cae_policy: model %s (%s)", model, actor.meta.get("layout", "")[:40])

    def on_odom(self, msg):
        pose = self.odom_gate.accept(msg.header.stamp.to_sec(), *convert.odometry_fields(msg))
        if pose is None:  # not used: the odometry goes stale and the watchdog stops the robot
            rospy.logwarn_throttle(5.0, "cae_policy: odom ignored: %s (~max_odom_jump)"
                                   % self.odom_gate.reason)
            return
        with self.lock:
            self.pose, self.odom_time = pose, rospy.get_time()
            self.base_frame = msg.child_frame_id

    def on_goal(self, msg):
        x, y = msg.pose.position.x, msg.pose.position.y
        if math.isfinite(x) and math.isfinite(y):
            with self.lock:
                self.goal = (x, y)

    def on_status(self, msg):
        with self.lock:
            self.finished = msg.outcome != ""
            if self.finished or not msg.has_waypoint:
                self.goal = None

    def on_scan(self, msg):
        if not self.scan_order.accept(msg.header.stamp.to_sec()):
            rospy.logwarn_throttle(5.0, "cae_policy: scan ignored: %s" % self.scan_order.reason)
            return
        mount = self.mount.for_scan(msg.header.frame_id, self.base_frame)
        beams = None if mount is None else convert.beams_from_msg(msg, mount)
        if beams is None:
            return
        now = rospy.get_time()
        with self.lock:
            self.scan_time = now
            goal = None if self.finished else self.goal
            v, w = self.driver.command(now, beams, now, self.pose, self.odom_time, goal)
            v, w = self.safety.filter(now, v, w, beams.points(), now, self.odom_time)
            reason = self.safety.last_reason
        if reason is not None:
            rospy.logwarn_throttle(5.0, "cae_policy: safety layer: %s" % reason)
        self.publish(v, w)

    def watchdog(self, _event):
        """Zero the robot when scans or odometry stop arriving (the scan callback no longer
        runs, or runs on old odometry)."""
        now = rospy.get_time()
        with self.lock:
            limit = min(self.driver.params.stale_after, self.safety.params.stale_after)
            stale = (self.scan_time is None or now - self.scan_time > limit
                     or self.odom_time is None or now - self.odom_time > limit)
            if stale:
                self.driver.command(now, None, None, self.pose, None, None)
                self.safety.filter(now, 0.0, 0.0, None, None, None)
        if stale:
            if self.scan_time is not None:
                rospy.logwarn_throttle(5.0, "cae_policy: scan or odometry stale: stopping")
            self.publish(0.0, 0.0)

    def publish(self, v, w):
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        self.pub.publish(cmd)


def main():
    rospy.init_node("cae_policy")
    try:
        PolicyNode()
    except CaeError as exc:
        rospy.logfatal("cae_policy cannot start: %s", exc)
        raise SystemExit(1)
    rospy.spin()
