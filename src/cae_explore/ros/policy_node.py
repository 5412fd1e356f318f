"""The TD3 policy as a ROS node: drives to the explorer's local goal.

Subscribes ``scan``, ``odom``, ``waypoint`` (PoseStamped, the explorer's ``~waypoint``) and
``status`` (the explorer's ExplorationStatus); publishes ``cmd_vel`` once per scan (and
zero at once for a refused scan, and from a 50 Hz wall-clock watchdog when scans or
odometry stop). Stops when there is no goal, when scan or odometry is older than
``~stale_after`` on the wall clock, and when the explorer's run is over; a jump back of
ROS time starts a new run (histories cleared). While the explorer
has no waypoint it turns on the spot at the status's ``turn``, as the headless runner does
(:func:`cae_explore.command.decision_command`). Every command passes the time-to-collision
:class:`~cae_explore.safety.Shield` (``~shield*``: the people on ``people``, the explorer's
``~people``, and on ``people_unseen``, its hypotheses of people out of view, and a margin
from the scan's hits) and then the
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
from cae_explore.msg import ExplorationStatus, People
from cae_explore.node_params import PolicyNodeParams, split_params
from cae_explore.policy import NumpyActor
from cae_explore.policy.driver import PolicyDriver
from cae_explore.ros import convert
from cae_explore.ros.inputs import SensorInputs
from cae_explore.ros.timers import WallTimer
from cae_explore.safety import SafetyLayer, Shield, people_now


class PolicyNode:
    def __init__(self):
        self.p, self.robot, _ = split_params(rospy.get_param("~", {}), PolicyNodeParams)
        if not self.p.model:
            raise CaeError("~model: required: the path of an actor .npz (see models/)")
        self.actor = NumpyActor.load(self.p.model)  # PolicyModelError names file and problem
        self.inputs = SensorInputs("cae_policy", self.p, self.robot)
        self.lock = threading.Lock()
        self._clear()
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("waypoint", PoseStamped, self.on_goal, queue_size=1)
        rospy.Subscriber("status", ExplorationStatus, self.on_status, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Subscriber("people", People, self.on_people, queue_size=1)
        rospy.Subscriber("people_unseen", People, self.on_people_unseen, queue_size=1)
        self.watchdog_timer = WallTimer(0.02, self.watchdog, "cae_policy watchdog")
        rospy.loginfo("cae_policy: model %s (%s)", self.p.model,
                      self.actor.meta.get("layout", "")[:40])

    def _clear(self):
        """The state of a new run: at start, and when ROS time moves back."""
        self.driver = PolicyDriver(self.actor, self.p.driver(self.robot))
        self.safety = SafetyLayer(self.p.safety(self.robot))
        limits = self.actor.observation  # the policy's own speed limits
        self.shield = Shield(self.p.shield_params(self.robot, limits.v_max, limits.w_max))
        self.people, self.people_time = [], None  # the explorer's newest, and its stamp (s)
        self.unseen, self.unseen_time = [], None  # its people out of view, and their stamp
        self.goal = None
        self.cleared_at = None  # s, ROS time: the explorer's last status with no waypoint
        self.turn = 0.0  # rad/s the explorer turns on the spot while it has no waypoint
        self.idle = False  # no run: over, or none (the explorer waits for a goal)

    def _check_clock(self, msg):
        if self.inputs.clock_moved_back(msg.header.stamp.to_sec()):
            self._clear()
            self.publish(0.0, 0.0)

    def on_odom(self, msg):
        with self.lock:  # a refused message is not used: the odometry goes stale and the
            self._check_clock(msg)  # watchdog stops the robot
            self.inputs.odometry(msg)

    def on_goal(self, msg):
        x, y = msg.pose.position.x, msg.pose.position.y
        if math.isfinite(x) and math.isfinite(y):
            with self.lock:
                # A waypoint decided before the explorer said it has none (it arrived
                # late, on its own connection) is not driven to.
                if self.cleared_at is None or msg.header.stamp.to_sec() >= self.cleared_at:
                    self.goal = (x, y)

    def on_people(self, msg):
        time = msg.header.stamp.to_sec()
        with self.lock:
            self.people = [convert.TrackedFromMsg(person, time) for person in msg.people]
            self.people_time = time

    def on_people_unseen(self, msg):
        time = msg.header.stamp.to_sec()
        with self.lock:
            self.unseen = [convert.TrackedFromMsg(person, time) for person in msg.people]
            self.unseen_time = time

    def on_status(self, msg):
        with self.lock:
            # Over, or no exploration at all (no goal, or one refused): stand still now.
            self.idle = msg.outcome != "" or msg.state == "waiting_for_goal"
            if self.idle or not msg.has_waypoint:
                self.goal = None
                self.cleared_at = msg.header.stamp.to_sec()
            self.turn = 0.0 if self.idle or msg.has_waypoint else float(msg.turn)

    def on_scan(self, msg):
        with self.lock:
            self._check_clock(msg)
            beams = self.inputs.scan(msg)
            now = rospy.get_time()  # ROS time: the limits on acceleration are in it
            self.shield.last_reason = None
            if beams is None or self.idle:  # refused (logged) or no run: stop now (not
                self._stop(now)                  # at the watchdog's tick, nor braking)
                v, w = 0.0, 0.0
            else:
                v, w = self._command(now, beams)
            reason = self.safety.last_reason
            shielded = self.shield.last_reason
            unsticking = self.driver.unsticking is not None
        if unsticking:
            rospy.loginfo_throttle(5.0, "cae_policy: the robot stood still: driving on "
                                   "toward the goal in the policy's stead")
        if reason in ("blocked", "not finite"):  # (stale is the watchdog's to report)
            rospy.logwarn_throttle(5.0, "cae_policy: safety layer: %s" % reason)
        if shielded is not None:
            rospy.loginfo_throttle(5.0, "cae_policy: shield: command changed (%s)" % shielded)
        self.publish(v, w)

    def _command(self, now, beams):
        odom_time = self.inputs.odom_time(now)  # its age on the wall clock
        pose = self.inputs.pose
        fresh = odom_time is not None and now - odom_time <= self.driver.params.stale_after
        def recent(stamp):
            return stamp is not None and 0.0 <= now - stamp <= self.p.shield_people_max_age
        tracked = self.people if recent(self.people_time) else []  # odom frame, as the pose
        if self.driver.actor.observation.people and not recent(self.people_time):
            rospy.logwarn_throttle(10.0, "cae_policy: the model sees tracked people, but none "
                                   "newer than %.1f s on %s: it drives as if nobody were there"
                                   % (self.p.shield_people_max_age, rospy.resolve_name("people")))
        if not fresh:  # the driver's own stop
            v, w = self.driver.command(now, beams, now, pose, odom_time, None)
        else:
            v, w = decision_command(
                self.goal, self.turn,
                lambda waypoint: self.driver.command(now, beams, now, pose, odom_time, waypoint,
                                                     tracked))
        if self.p.shield and pose is not None:
            people = tracked + (self.unseen if recent(self.unseen_time) else [])
            v, w = self.shield.command(v, w, pose, beams.points(), people_now(people, now),
                                       self.safety.previous)
        return self.safety.filter(now, v, w, beams.points(), now, odom_time)

    def _stop(self, now):
        self.driver.command(now, None, None, self.inputs.pose, None, None)
        self.safety.filter(now, 0.0, 0.0, None, None, None)

    def watchdog(self):
        """Zero the robot when accepted scans or odometry are older than the stale limit on
        the wall clock (they stopped, or every one is refused)."""
        with self.lock:
            limit = min(self.driver.params.stale_after, self.safety.params.stale_after)
            stale = self.inputs.stale(limit)
            if stale:
                self._stop(rospy.get_time())
        if stale:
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
