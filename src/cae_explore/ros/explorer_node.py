"""The explorer as a ROS node: scans and odometry in, local goal, map and status out.

Subscribes ``scan`` (LaserScan) and ``odom`` (Odometry); the goal comes from ``~goal``
(``[x, y]`` in ``~odom_frame``) or ``/move_base_simple/goal`` (RViz's 2D Nav Goal; other
frames are transformed with TF). Publishes ``~waypoint`` (PoseStamped), ``~candidates``
(cae_explore/CandidateArray), ``~candidate_markers`` (MarkerArray), ``map``
(OccupancyGrid), ``~trajectory`` (Path), ``~status`` (cae_explore/ExplorationStatus) and,
with ``~controller: simple``, ``cmd_vel``. Every decision becomes a command through
:func:`cae_explore.command.decision_command`, here or in the policy node (which reads the
look-around turn from ``~status``). All parameters are private: the node's own
(:class:`~cae_explore.node_params.ExplorerNodeParams`), the robot's (``~robot``,
:class:`~cae_explore.robot.RobotDescription`) and the exploration's
(:class:`~cae_explore.planning.ExplorerParams`); defaults in params/explorer.yaml and
params/robot.yaml. Bad scans, NaN or jumping odometry and goals in unknown frames are
refused with a throttled warning (:mod:`cae_explore.ros.inputs`); nothing bad becomes a
candidate or a command.
"""
import json
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from cae_explore.command import decision_command
from cae_explore.errors import CaeError
from cae_explore.frames import to_parent, yaw_of_quaternion
from cae_explore.msg import CandidateArray, ExplorationStatus
from cae_explore.node_params import explorer_node_params
from cae_explore.perception.pose_history import PoseHistory
from cae_explore.planning import Explorer, GoToPointParams, go_to_point
from cae_explore.ros import convert
from cae_explore.ros.inputs import SensorInputs
from cae_explore.safety import SafetyLayer, SafetyParams


class ExplorerNode:
    def __init__(self):
        self.p, self.robot, self.explorer_params = explorer_node_params(rospy.get_param("~", {}))
        self.controller = GoToPointParams(robot_radius=self.robot.radius)
        # With ~controller simple this node commands the robot: through the safety layer.
        self.safety = SafetyLayer(SafetyParams.for_robot(self.robot))
        self.lock = threading.Lock()
        self.explorer = None
        self.turn = 0.0           # rad/s the last decision turns on the spot (no waypoint)
        # Each scan is mapped with the pose at its own stamp (no smeared walls).
        self.poses = PoseHistory(max_extrapolation=self.p.scan_odom_tolerance)
        self.goal_time = None
        self.last_state = None    # the last decision's state (transitions are logged)
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.inputs = SensorInputs("cae_explorer", self.p.max_odom_jump, self.p.laser_mount,
                                   self.robot, self.tf_buffer)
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
            {"world": self.p.world, "method": self.explorer_params.method,
             "seed": self.p.seed})))
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Subscriber("/move_base_simple/goal", PoseStamped, self.on_goal, queue_size=1)
        if self.p.goal is not None:
            self.start(self.p.goal)
        rospy.Timer(rospy.Duration(1.0 / self.p.status_rate), self.publish_status)
        rospy.Timer(rospy.Duration(1.0 / self.p.candidates_rate), self.publish_candidates)
        rospy.Timer(rospy.Duration(1.0 / self.p.map_rate), self.publish_map)

    # ------------------------------------------------------------------ inputs

    def start(self, goal_xy):
        with self.lock:
            self.explorer = Explorer(np.asarray(goal_xy, np.float64), self.explorer_params)
            self.goal_time = rospy.get_time()
        rospy.loginfo("cae_explorer: goal (%.2f, %.2f) in %s, method %s", goal_xy[0], goal_xy[1],
                      self.p.odom_frame, self.explorer_params.method)

    def on_goal(self, msg):
        frame = msg.header.frame_id or self.p.odom_frame
        x, y = msg.pose.position.x, msg.pose.position.y
        if not (np.isfinite(x) and np.isfinite(y)):
            rospy.logwarn_throttle(5.0, "goal ignored: non-finite position")
            return
        if frame != self.p.odom_frame:
            try:
                t = self.tf_buffer.lookup_transform(self.p.odom_frame, frame, rospy.Time(0),
                                                    rospy.Duration(0.5))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException) as exc:
                rospy.logwarn_throttle(5.0, "goal ignored: no transform from %s to %s (%s)"
                                       % (frame, self.p.odom_frame, exc))
                return
            tr, q = t.transform.translation, t.transform.rotation
            x, y = to_parent((tr.x, tr.y, yaw_of_quaternion(q.z, q.w)), (x, y))
        self.start((float(x), float(y)))

    def on_odom(self, msg):
        with self.lock:
            pose = self.inputs.odometry(msg)
            if pose is not None:
                self.poses.add(self.inputs.odom_stamp, pose)

    def on_scan(self, msg):
        with self.lock:
            beams = self.inputs.scan(msg)
            if beams is None or self.explorer is None or self.inputs.pose is None:
                return
            stamp = msg.header.stamp.to_sec()
            # stamp 0: the driver sets none; the newest odometry then
            pose = self.inputs.pose if stamp == 0.0 else self.poses.at(stamp)
            if pose is None:
                rospy.logwarn_throttle(5.0, "cae_explorer: scan ignored: no odometry at its "
                                       "stamp: %s" % self.poses.reason)
                return
            now = rospy.get_time()
            if self.p.time_limit > 0 and now - self.goal_time > self.p.time_limit:
                decision = self.explorer.finish("timeout")
            else:
                decision = self.explorer.update(now, pose, beams)
        self.act(decision, pose, beams, msg.header.stamp)

    # ------------------------------------------------------------------ outputs

    def act(self, decision, pose, beams, stamp):
        """Publish the decision: the waypoint (the policy node drives to it) or, with no
        waypoint, the turn in ~status; with ~controller simple also the command."""
        changed = decision.state != self.last_state
        if changed:  # what the explorer decided, for the log
            where = "" if decision.waypoint is None else \
                ", waypoint (%.2f, %.2f)" % tuple(decision.waypoint)
            rospy.loginfo("cae_explorer: %s -> %s at (%.2f, %.2f)%s" % (
                self.last_state, decision.state, pose[0], pose[1], where))
            self.last_state = decision.state
        self.turn = decision.turn if decision.waypoint is None else 0.0
        if decision.waypoint is not None:
            self.pub_waypoint.publish(convert.pose_stamped(decision.waypoint, self.p.odom_frame,
                                                          stamp))
        if changed or decision.state == "done":  # at once, not at status_rate: the policy
            self.publish_status()                # node learns of a look-around or the end
        if self.p.controller == "simple":
            now = rospy.get_time()
            v, w = decision_command(decision.waypoint, decision.turn,
                                    lambda waypoint: go_to_point(self.controller, pose,
                                                                 waypoint, beams))
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = self.safety.filter(now, v, w, beams.points(), now,
                                                             self.inputs.odom_time)
            self.pub_cmd.publish(cmd)
        elif decision.state == "done":
            self.pub_cmd.publish(Twist())
        if decision.state == "done":
            rospy.loginfo_once("cae_explorer: finished: %s" % decision.outcome)
            if self.p.shutdown_on_done:
                rospy.signal_shutdown("exploration finished: %s" % decision.outcome)

    def publish_status(self, _event=None):
        with self.lock:
            ex = self.explorer
            msg = ExplorationStatus(method=self.explorer_params.method)
            msg.header.stamp = rospy.Time.now()
            msg.header.frame_id = self.p.odom_frame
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
                msg.turn = self.turn
        self.pub_status.publish(msg)

    def publish_candidates(self, _event=None):
        with self.lock:
            ex = self.explorer
            if ex is None or self.inputs.pose is None:
                return
            store = ex.store
            costs = np.full(len(store), np.nan)
            idx, open_costs = ex.open_costs(np.array(self.inputs.pose[:2]))
            costs[idx] = open_costs
            stamp = rospy.Time.now()
            frame = self.p.odom_frame
            self.pub_candidates.publish(convert.candidates_msg(store, costs, frame, stamp))
            self.pub_markers.publish(convert.candidate_markers(store, ex.waypoint, frame, stamp))
            self.pub_path.publish(convert.path_msg(ex.trajectory, frame, stamp))

    def publish_map(self, _event=None):
        with self.lock:
            if self.explorer is None:
                return
            msg = convert.grid_msg(self.explorer.grid, self.p.odom_frame, rospy.Time.now())
        self.pub_map.publish(msg)


def main():
    rospy.init_node("cae_explorer")
    try:
        ExplorerNode()
    except CaeError as exc:
        rospy.logfatal("cae_explorer cannot start: %s", exc)
        raise SystemExit(1)
    rospy.spin()
