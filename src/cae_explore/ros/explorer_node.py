"""The explorer as a ROS node: scans and odometry in, local goal, map and status out.

Subscribes ``scan`` (LaserScan) and ``odom`` (Odometry); the goal comes from ``~goal``
(``[x, y]`` in ``~odom_frame``) or ``/move_base_simple/goal`` (RViz's 2D Nav Goal; other
frames are transformed with TF). Publishes ``~waypoint`` (PoseStamped), ``~candidates``
(cae_explore/CandidateArray), ``~candidate_markers`` (MarkerArray), ``map``
(OccupancyGrid), ``~trajectory`` (Path), ``~status`` (cae_explore/ExplorationStatus) and,
with ``~controller: simple``, ``cmd_vel``. All parameters are private and documented in
params/explorer.yaml: the node's own (NODE_DEFAULTS below) and the exploration's
(:class:`~cae_explore.planning.ExplorerParams`, ``~method`` choosing cae or gdae).
Bad scans, NaN or jumping odometry and goals in unknown frames are refused with a
throttled warning; nothing bad becomes a candidate or a command. The laser mount comes
from ``~laser_*`` or tf (``~laser_mount``, :mod:`cae_explore.ros.laser_mount`).
"""
import json
import math
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from cae_explore.errors import CaeError
from cae_explore.msg import CandidateArray, ExplorationStatus
from cae_explore.params import check_bool, check_choice, check_number
from cae_explore.planning import Explorer, GoToPointParams, go_to_point
from cae_explore.planning.config import explorer_params_from_dict
from cae_explore.perception.pose_history import PoseHistory
from cae_explore.perception.odometry import OdometryGate
from cae_explore.perception.stamps import StampOrder
from cae_explore.ros import convert
from cae_explore.ros.laser_mount import LaserMount
from cae_explore.safety import SafetyLayer, SafetyParams


class ExplorerNode:
    def __init__(self):
        private = rospy.get_param("~", {})
        self.p = read_params(private)
        self.explorer_params = explorer_params_from_dict(
            {k: v for k, v in private.items() if k not in NODE_DEFAULTS})
        self.controller = GoToPointParams(robot_radius=self.explorer_params.clusters.robot_radius)
        # With ~controller simple this node commands the robot: through the safety layer.
        self.safety = SafetyLayer(SafetyParams(
            robot_radius=self.explorer_params.clusters.robot_radius))
        self.odom_time = None
        self.lock = threading.Lock()
        self.scan_order = StampOrder()  # stamps going back
        self.odom_gate = OdometryGate(self.p["max_odom_jump"])
        self.explorer = None
        self.odom = None          # (x, y, yaw) last accepted
        # Each scan is mapped with the pose at its own stamp (no smeared walls).
        self.poses = PoseHistory(max_extrapolation=self.p["scan_odom_tolerance"])
        self.goal_time = None
        self.last_state = None    # the last decision's state (transitions are logged)
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.mount = LaserMount("cae_explorer", self.tf_buffer)  # ~laser_mount, ~laser_*
        self.base_frame = None  # the odometry's child frame (None: no odometry yet)
        self.pub_cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        self.pub_waypoint = rospy.Publisher("~waypoint", PoseStamped, queue_size=1)
        self.pub_candidates = rospy.Publisher("~candidates", CandidateArray, queue_size=1)
        self.pub_markers = rospy.Publisher("~candidate_markers", MarkerArray, queue_size=1)
        self.pub_map = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.pub_path = rospy.Publisher("~trajectory", Path, queue_size=1)
        self.pub_status = rospy.Publisher("~status", ExplorationStatus, queue_size=1)
        # Names the run in recorded bags (cae-explore analyze reads it), latched.
        self.pub_info = rospy.Publisher("/cae_explore/run_info", String, queue_size=1, latch=True)
        self.pub_info.publish(String(data=json.dumps(
            {"world": self.p["world"], "method": self.explorer_params.method,
             "seed": self.p["seed"]})))
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Subscriber("/move_base_simple/goal", PoseStamped, self.on_goal, queue_size=1)
        if self.p["goal"] is not None:
            self.start(self.p["goal"])
        rospy.Timer(rospy.Duration(1.0 / self.p["status_rate"]), self.publish_status)
        rospy.Timer(rospy.Duration(1.0 / self.p["candidates_rate"]), self.publish_candidates)
        rospy.Timer(rospy.Duration(1.0 / self.p["map_rate"]), self.publish_map)

    # ------------------------------------------------------------------ inputs

    def start(self, goal_xy):
        with self.lock:
            self.explorer = Explorer(np.asarray(goal_xy, np.float64), self.explorer_params)
            self.goal_time = rospy.get_time()
        rospy.loginfo("cae_explorer: goal (%.2f, %.2f) in %s, method %s", goal_xy[0], goal_xy[1],
                      self.p["odom_frame"], self.explorer_params.method)

    def on_goal(self, msg):
        frame = msg.header.frame_id or self.p["odom_frame"]
        x, y = msg.pose.position.x, msg.pose.position.y
        if not (math.isfinite(x) and math.isfinite(y)):
            rospy.logwarn_throttle(5.0, "goal ignored: non-finite position")
            return
        if frame != self.p["odom_frame"]:
            try:
                t = self.tf_buffer.lookup_transform(self.p["odom_frame"], frame, rospy.Time(0),
                                                    rospy.Duration(0.5))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException) as exc:
                rospy.logwarn_throttle(5.0, "goal ignored: no transform from %s to %s (%s)"
                                       % (frame, self.p["odom_frame"], exc))
                return
            tr, q = t.transform.translation, t.transform.rotation
            yaw = 2 * math.atan2(q.z, q.w)
            x, y = tr.x + math.cos(yaw) * x - math.sin(yaw) * y, tr.y + math.sin(yaw) * x + \
                math.cos(yaw) * y
        self.start((x, y))

    def on_odom(self, msg):
        pose = self.odom_gate.accept(msg.header.stamp.to_sec(), *convert.odometry_fields(msg))
        if pose is None:
            rospy.logwarn_throttle(5.0, "cae_explorer: odom ignored: %s (~max_odom_jump)"
                                   % self.odom_gate.reason)
            return
        with self.lock:
            self.odom, self.odom_time = pose, rospy.get_time()
            self.base_frame = msg.child_frame_id
            self.poses.add(msg.header.stamp.to_sec(), pose)

    def on_scan(self, msg):
        if not self.scan_order.accept(msg.header.stamp.to_sec()):
            rospy.logwarn_throttle(5.0, "cae_explorer: scan ignored: %s" % self.scan_order.reason)
            return
        mount = self.mount.for_scan(msg.header.frame_id, self.base_frame)
        beams = None if mount is None else convert.beams_from_msg(msg, mount)
        if beams is None:
            return
        with self.lock:
            if self.explorer is None or self.odom is None:
                return
            stamp = msg.header.stamp.to_sec()
            pose = self.odom if stamp == 0.0 else self.poses.at(stamp)  # 0: driver sets none
            if pose is None:
                rospy.logwarn_throttle(5.0, "cae_explorer: scan ignored: no odometry at its "
                                       "stamp: %s" % self.poses.reason)
                return
            now = rospy.get_time()
            if self.p["time_limit"] > 0 and now - self.goal_time > self.p["time_limit"]:
                decision = self.explorer.finish("timeout")
            else:
                decision = self.explorer.update(now, pose, beams)
        self.act(decision, pose, beams, msg.header.stamp)

    # ------------------------------------------------------------------ outputs

    def act(self, decision, pose, beams, stamp):
        if decision.state != self.last_state:  # what the explorer decided, for the log
            where = "" if decision.waypoint is None else \
                ", waypoint (%.2f, %.2f)" % tuple(decision.waypoint)
            rospy.loginfo("cae_explorer: %s -> %s at (%.2f, %.2f)%s" % (
                self.last_state, decision.state, pose[0], pose[1], where))
            self.last_state = decision.state
        cmd = Twist()
        if decision.waypoint is not None:
            self.pub_waypoint.publish(convert.pose_stamped(decision.waypoint, self.p["odom_frame"],
                                                          stamp))
            if self.p["controller"] == "simple":
                v, w = go_to_point(self.controller, pose, decision.waypoint, beams)
                now = rospy.get_time()
                cmd.linear.x, cmd.angular.z = self.safety.filter(now, v, w, beams.points(), now,
                                                                 self.odom_time)
        elif decision.state == "look_around":
            cmd.angular.z = decision.turn
            if self.p["controller"] == "external":
                # The policy turns only toward a goal: give it one beside the robot.
                x, y, yaw = pose
                side = (x + math.cos(yaw + math.pi / 2), y + math.sin(yaw + math.pi / 2))
                self.pub_waypoint.publish(convert.pose_stamped(side, self.p["odom_frame"], stamp))
        if self.p["controller"] == "simple" or decision.state == "done":
            self.pub_cmd.publish(cmd)
        if decision.state == "done":
            rospy.loginfo_once("cae_explorer: finished: %s" % decision.outcome)
            self.publish_status()
            if self.p["shutdown_on_done"]:
                rospy.signal_shutdown("exploration finished: %s" % decision.outcome)

    def publish_status(self, _event=None):
        with self.lock:
            ex = self.explorer
            msg = ExplorationStatus(method=self.explorer_params.method)
            msg.header.stamp = rospy.Time.now()
            msg.header.frame_id = self.p["odom_frame"]
            if ex is None:
                msg.state = "waiting_for_goal"
            else:
                msg.state, msg.outcome = ex.state, ex.outcome or ""
                msg.goal.x, msg.goal.y = float(ex.goal[0]), float(ex.goal[1])
                msg.has_waypoint = ex.waypoint is not None
                if ex.waypoint is not None:
                    msg.waypoint.x, msg.waypoint.y = float(ex.waypoint[0]), float(ex.waypoint[1])
                msg.distance_travelled = ex.distance
                msg.elapsed = rospy.get_time() - self.goal_time
                msg.candidates_generated = ex.store.generated
                msg.candidates_open = len(ex.store.open_indices())
                msg.map_area = ex.grid.known_area()
        self.pub_status.publish(msg)

    def publish_candidates(self, _event=None):
        with self.lock:
            ex = self.explorer
            if ex is None or self.odom is None:
                return
            store = ex.store
            costs = np.full(len(store), np.nan)
            idx, open_costs = ex.open_costs(np.array(self.odom[:2]))
            costs[idx] = open_costs
            stamp = rospy.Time.now()
            frame = self.p["odom_frame"]
            self.pub_candidates.publish(convert.candidates_msg(store, costs, frame, stamp))
            self.pub_markers.publish(convert.candidate_markers(store, ex.waypoint, frame, stamp))
            self.pub_path.publish(convert.path_msg(ex.trajectory, frame, stamp))

    def publish_map(self, _event=None):
        with self.lock:
            if self.explorer is None:
                return
            msg = convert.grid_msg(self.explorer.grid, self.p["odom_frame"], rospy.Time.now())
        self.pub_map.publish(msg)


NODE_DEFAULTS = {
    "goal": None,             # [x, y] in odom_frame, m; else /move_base_simple/goal
    "controller": "simple",   # simple: publish cmd_vel; external: only ~waypoint (policy node)
    "odom_frame": "odom",
    "status_rate": 2.0,       # Hz
    "candidates_rate": 2.0,   # Hz
    "map_rate": 1.0,          # Hz
    "time_limit": 0.0,        # s after the goal, 0 = none
    "max_odom_jump": 1.0,     # m in one odometry message
    "scan_odom_tolerance": 0.1,  # s a scan's stamp may lie outside the odometry received
    "shutdown_on_done": False,
    "laser_mount": "parameters",  # the mount from the four below, or from tf (LaserMount)
    "laser_x": 0.0, "laser_y": 0.0, "laser_yaw": 0.0,  # laser mount on base_link, m, rad
    "laser_upside_down": False,  # rolled over: its beam angles are mirrored
    "world": "",              # run name for /cae_explore/run_info (bags), e.g. the world
    "seed": 0,                # recorded in /cae_explore/run_info
}


def read_params(private):
    """The node's own parameters from the private namespace, checked (CaeError names the
    bad one); the other private keys are the exploration's."""
    g = dict(NODE_DEFAULTS)
    g.update({k: v for k, v in private.items() if k in NODE_DEFAULTS})
    goal = g["goal"]
    if goal is not None and (not isinstance(goal, list) or len(goal) != 2):
        raise CaeError("~goal: expected [x, y] in m, got %r" % (goal,))
    return {
        "goal": None if goal is None else [check_number("~goal", v) for v in goal],
        "controller": check_choice("~controller", g["controller"], {"simple", "external"}),
        "odom_frame": str(g["odom_frame"]),
        "status_rate": check_number("~status_rate", g["status_rate"], 0, 100, "Hz",
                                    low_open=True),
        "candidates_rate": check_number("~candidates_rate", g["candidates_rate"], 0, 100, "Hz",
                                        low_open=True),
        "map_rate": check_number("~map_rate", g["map_rate"], 0, 100, "Hz", low_open=True),
        "time_limit": check_number("~time_limit", g["time_limit"], 0, 1e7, "s"),
        "max_odom_jump": check_number("~max_odom_jump", g["max_odom_jump"], 0, 1000, "m",
                                      low_open=True),
        "scan_odom_tolerance": check_number("~scan_odom_tolerance", g["scan_odom_tolerance"],
                                            0, 1, "s"),
        "shutdown_on_done": bool(g["shutdown_on_done"]),
        "world": str(g["world"]),
        "seed": int(check_number("~seed", g["seed"], 0, 2 ** 31)),
    }


def main():
    rospy.init_node("cae_explorer")
    try:
        ExplorerNode()
    except CaeError as exc:
        rospy.logfatal("cae_explorer cannot start: %s", exc)
        raise SystemExit(1)
    rospy.spin()
