"""The TD3 policy as a ROS node: drives to the explorer's local goal.

Subscribes ``scan``, ``odom``, ``waypoint`` (PoseStamped, the explorer's ``~waypoint``) and
``status`` (the explorer's ExplorationStatus); publishes ``cmd_vel`` once per scan (and
zero from a 50 Hz watchdog when scans stop). Stops when there is no goal, when scan or
odometry is older than ``~stale_after``, and when the explorer's run is over. While the explorer
has no waypoint it turns on the spot at the status's ``turn``, as the headless runner does
(:func:`cae_explore.command.decision_command`). Every command passes the
:class:`~cae_explore.safety.SafetyLayer` (``~safety_*``: stale sensors within
``~safety_stale_after``, obstacles in the driving direction, limits). Refuses to start on
a missing or mismatched model, an unknown parameter or one out of range. Parameters: the
node's (:class:`~cae_explore.node_params.PolicyNodeParams`, params/policy.yaml) and the
robot's (``~robot``, params/robot.yaml); scans and odometry come through
:mod:`cae_explore.ros.inputs`.
"""
import math
import threading

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from cae_explore.command import decision_command
from cae_explore.errors import CaeError
from cae_explore.msg import ExplorationStatus
from cae_explore.node_params import PolicyNodeParams, split_params
from cae_explore.policy import NumpyActor
from cae_explore.policy.driver import PolicyDriver
from cae_explore.ros.inputs import SensorInputs
from cae_explore.safety import SafetyLayer


class PolicyNode:
    def __init__(self):
        self.p, self.robot, _ = split_params(rospy.get_param("~", {}), PolicyNodeParams)
        if not self.p.model:
            raise CaeError("~model: required: the path of an actor .npz (see models/)")
        actor = NumpyActor.load(self.p.model)  # PolicyModelError names the file and problem
        self.driver = PolicyDriver(actor, self.p.driver(self.robot))
        self.safety = SafetyLayer(self.p.safety(self.robot))
        self.inputs = SensorInputs("cae_policy", self.p.max_odom_jump, self.p.laser_mount,
                                   self.robot)
        self.lock = threading.Lock()
        self.goal = None
        self.turn = 0.0  # rad/s the explorer turns on the spot while it has no waypoint
        self.scan_time = None
        self.finished = False
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("waypoint", PoseStamped, self.on_goal, queue_size=1)
        rospy.Subscriber("status", ExplorationStatus, self.on_status, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Timer(rospy.Duration(0.02), self.watchdog)
        rospy.loginfo("cae_policy: model %s (%s)", self.p.model, actor.meta.get("layout", "")[:40])

    def on_odom(self, msg):
        with self.lock:  # a refused message is not used: the odometry goes stale and the
            self.inputs.odometry(msg)  # watchdog stops the robot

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
            self.turn = 0.0 if self.finished or msg.has_waypoint else float(msg.turn)

    def on_scan(self, msg):
        now = rospy.get_time()
        with self.lock:
            beams = self.inputs.scan(msg)
            if beams is None:
                return
            self.scan_time = now
            pose, odom_time = self.inputs.pose, self.inputs.odom_time
            fresh = (odom_time is not None
                     and now - odom_time <= self.driver.params.stale_after)
            if self.finished or not fresh:  # the driver's own stop
                v, w = self.driver.command(now, beams, now, pose, odom_time, None)
            else:
                v, w = decision_command(
                    self.goal, self.turn,
                    lambda waypoint: self.driver.command(now, beams, now, pose, odom_time,
                                                         waypoint))
            v, w = self.safety.filter(now, v, w, beams.points(), now, odom_time)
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
            odom_time = self.inputs.odom_time
            stale = (self.scan_time is None or now - self.scan_time > limit
                     or odom_time is None or now - odom_time > limit)
            if stale:
                self.driver.command(now, None, None, self.inputs.pose, None, None)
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
