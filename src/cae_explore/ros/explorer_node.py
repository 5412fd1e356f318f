"""The explorer as a ROS node: scans and odometry in, local goal, map and status out.

Subscribes ``scan`` (LaserScan) and ``odom`` (Odometry); the goal comes from ``~goal``
(``[x, y]`` in ``~map_frame``) or ``/move_base_simple/goal`` (RViz's 2D Nav Goal; other
frames are transformed with TF). Frames follow REP 105: with ``~map_source: internal``
each scan is matched to the node's own map (:mod:`cae_explore.mapping.matching`), which it
publishes on ``map`` in ``~map_frame`` with the TF ``map -> odom``; with ``external`` a SLAM
node publishes both, and this node reads ``map`` and looks the transform up at each scan.
Publishes ``~waypoint`` (PoseStamped, in ``~odom_frame`` for a driver that follows it by
odometry), ``~candidates`` (cae_explore/CandidateArray), ``~candidate_markers``
(MarkerArray), ``map`` (OccupancyGrid), ``~trajectory`` (Path), ``~status``
(cae_explore/ExplorationStatus),
``~decided`` (std_msgs/Header: the stamp of each scan taken, for the simulator's lockstep),
``~people`` (cae_explore/People: the laser people tracker's people, on the explorer's map,
for the policy node's shield; in ``~odom_frame``) with ``~people_markers`` (MarkerArray),
``~people_unseen`` (cae_explore/People: the tracker's hypotheses of people who walked out
of the laser's view, turned back, for the shield too; one id per lost person) with
``~people_unseen_markers`` (MarkerArray) and, with
``~controller: simple``, ``cmd_vel`` (through the shield, with ``~shield``). Every
decision becomes a command through :func:`cae_explore.command.decision_command`, here or
in the policy node (which reads the look-around turn from ``~status``). All parameters
are private: the node's own (:class:`~cae_explore.node_params.ExplorerNodeParams`), the robot's (``~robot``,
:class:`~cae_explore.robot.RobotDescription`) and the exploration's
(:class:`~cae_explore.planning.ExplorerParams`); defaults in params/explorer.yaml and
params/robot.yaml. Bad scans, NaN or jumping odometry and goals in unknown frames are
refused with one warning per fault (:mod:`cae_explore.ros.inputs`); nothing bad becomes a
candidate or a command. A contact event on ``contacts`` (the simulator's
cae_explore/Contact) ends the run with outcome ``collision`` (``~end_on_contact``); a jump
back of ROS time restarts the exploration toward the same goal; a goal farther than
``~max_goal_distance`` is refused.
"""
import json
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

from cae_explore.command import decision_command
from cae_explore.errors import CaeError
from cae_explore.frames import to_parent, yaw_of_quaternion
from cae_explore.msg import CandidateArray, Contact, ExplorationStatus, People
from cae_explore.node_params import explorer_node_params
from cae_explore.perception.people import PeopleTracker, detect_people
from cae_explore.perception.pose_history import PoseHistory
from cae_explore.planning import Explorer, GoToPointParams, go_to_point
from cae_explore.ros import convert
from cae_explore.ros.inputs import SensorInputs
from cae_explore.ros.tf_input import TfInput
from cae_explore.ros.timers import RosTimer, WallTimer
from cae_explore.safety import SafetyLayer, SafetyParams, Shield, ShieldParams, people_now


class ExplorerNode:
    def __init__(self):
        self.p, self.robot, self.explorer_params = explorer_node_params(rospy.get_param("~", {}))
        self.controller = GoToPointParams(robot_radius=self.robot.radius)
        # With ~controller simple this node commands the robot: through the safety layer.
        self.safety = SafetyLayer(SafetyParams.for_robot(self.robot))
        self.shield = self._shield()
        self.tracker = PeopleTracker()
        self.lock = threading.RLock()  # (act publishes the status, which reads under it)
        self.explorer = None
        self.turn = 0.0           # rad/s the last decision turns on the spot (no waypoint)
        # Each scan is mapped with the pose at its own stamp (no smeared walls).
        self.poses = self._pose_history()
        self.goal_time = None
        self.last_state = None    # the last decision's state (transitions are logged)
        self.logged_recoveries = 0  # the explorer's recovery steps logged so far
        self.lag_reported = False  # a scan skipped for want of odometry at its stamp was said
        self.ended_after = None   # s of ROS time from the goal to the end of the run
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_input = TfInput(self.tf_buffer)  # (a clock jump is handled here: see it)
        self.tf_broadcaster = tf2_ros.TransformBroadcaster()
        self.slam_map = None  # the SLAM node's newest map (~map_source external), a grid
        self.slam_reported = set()  # what a missing SLAM input was said for (once each)
        self.inputs = SensorInputs("cae_explorer", self.p, self.robot, self.tf_buffer)
        self.pub_cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        self.pub_waypoint = rospy.Publisher("~waypoint", PoseStamped, queue_size=1)
        self.pub_candidates = rospy.Publisher("~candidates", CandidateArray, queue_size=1)
        self.pub_markers = rospy.Publisher("~candidate_markers", MarkerArray, queue_size=1)
        self.internal = self.p.map_source == "internal"
        if self.internal:
            self.pub_map = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        else:
            rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1, buff_size=2 ** 24)
        self.pub_path = rospy.Publisher("~trajectory", Path, queue_size=1)
        self.pub_status = rospy.Publisher("~status", ExplorationStatus, queue_size=1)
        self.pub_decided = rospy.Publisher("~decided", Header, queue_size=1)
        self.pub_people = rospy.Publisher("~people", People, queue_size=1)
        self.pub_people_markers = rospy.Publisher("~people_markers", MarkerArray, queue_size=1)
        self.pub_people_unseen = rospy.Publisher("~people_unseen", People, queue_size=1)
        self.pub_unseen_markers = rospy.Publisher("~people_unseen_markers", MarkerArray,
                                                  queue_size=1)
        # Names the run in recorded bags (cae-explore analyze reads it), latched.
        self.pub_info = rospy.Publisher("/cae_explore/run_info", String, queue_size=1, latch=True)
        self.pub_info.publish(String(data=json.dumps(
            {"world": self.p.world, "method": self.explorer_params.method,
             "seed": self.p.seed, "robot_radius": self.robot.radius})))
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Subscriber("/move_base_simple/goal", PoseStamped, self.on_goal, queue_size=1)
        rospy.Subscriber("contacts", Contact, self.on_contact, queue_size=10)
        if self.p.goal is not None:
            self.start(self.p.goal)
        # They outlive a restarted /clock; the watchdog also a stopped one (see timers).
        self.timers = [
            RosTimer(1.0 / self.p.status_rate, self.publish_status, "cae_explorer status"),
            RosTimer(1.0 / self.p.candidates_rate, self.publish_candidates,
                     "cae_explorer candidates")]
        if self.internal:  # (external: the SLAM node publishes the map)
            self.timers.append(RosTimer(1.0 / self.p.map_rate, self.publish_map,
                                        "cae_explorer map"))
        if self.p.controller == "simple":
            self.timers.append(WallTimer(0.02, self.watchdog, "cae_explorer watchdog"))

    # ------------------------------------------------------------------ inputs

    def start(self, goal_xy):
        """Explore toward ``goal_xy`` (m, map frame) from now, if it lies within
        ~max_goal_distance of the robot (of the map origin before the first odometry)."""
        with self.lock:
            here = (0.0, 0.0) if self.inputs.pose is None else self.map_pose(self.inputs.pose)[:2]
            distance = float(np.hypot(goal_xy[0] - here[0], goal_xy[1] - here[1]))
            refused = distance > self.p.max_goal_distance
            if not refused:
                self._restart(goal_xy)
        if refused:
            self.refuse_goal("(%.4g, %.4g) is %.4g m away, more than ~max_goal_distance %g m"
                             % (goal_xy[0], goal_xy[1], distance, self.p.max_goal_distance))
            return
        rospy.loginfo("cae_explorer: goal (%.2f, %.2f) in %s, method %s", goal_xy[0], goal_xy[1],
                      self.p.map_frame, self.explorer_params.method)

    def _shield(self):
        """A new shield for the simple controller (its speed limits, the robot's body)."""
        return Shield(ShieldParams.for_controller(self.robot, self.controller.v_max,
                                                  self.controller.w_max))

    def _pose_history(self):
        """An empty history of odometry poses (at start, after a clock jump or a new
        odometry stream)."""
        return PoseHistory(max_extrapolation=self.p.scan_odom_tolerance)

    def map_pose(self, odom_pose):
        """An odom-frame pose in the map frame, with the exploration's correction (none
        before the first goal)."""
        if self.explorer is None:
            return tuple(odom_pose)
        return self.explorer.matcher.to_map(odom_pose)

    def _restart(self, goal_xy):
        """A new exploration toward ``goal_xy`` (under the lock). Its map frame starts as
        the odom frame (internal) or is the SLAM node's."""
        correction = None if self.explorer is None else self.explorer.matcher.correction
        self.explorer = Explorer(np.asarray(goal_xy, np.float64), self.explorer_params)
        if not self.internal:
            self.explorer.use_slam(correction or (0.0, 0.0, 0.0), self.slam_map)
        self.tracker.reset()  # its map is new: tracks are judged on it
        self.goal_time = rospy.get_time()
        self.last_state = None
        self.logged_recoveries = 0
        self.ended_after = None
        self.turn = 0.0

    def _check_clock(self, msg):
        """A jump back of ROS time: a new run (the simulator, world or bag restarted), so
        the pose history and the exploration start again toward the same goal."""
        goal = None if self.explorer is None else self.explorer.goal
        then = "" if goal is None else "; exploration restarted toward (%.2f, %.2f)" % tuple(goal)
        if not self.inputs.clock_moved_back(msg.header.stamp.to_sec(), then):
            return
        self.poses = self._pose_history()
        self.tf_input.clear()  # transforms from the future of the new run's clock
        self.safety = SafetyLayer(SafetyParams.for_robot(self.robot))
        self.shield = self._shield()
        self.tracker.reset()
        self.pub_cmd.publish(Twist())
        if goal is not None:
            self._restart(goal)

    def refuse_goal(self, why):
        """A goal that cannot be explored to: the exploration stops (the robot with it)
        until a good goal comes."""
        with self.lock:
            self.explorer = None
            rospy.logwarn("cae_explorer: goal refused: %s: stopping until a new goal" % why)
            self.pub_cmd.publish(Twist())
            self.publish_status()

    def on_goal(self, msg):
        frame = msg.header.frame_id or self.p.map_frame
        x, y = msg.pose.position.x, msg.pose.position.y
        if not (np.isfinite(x) and np.isfinite(y)):
            self.refuse_goal("non-finite position (%s, %s)" % (x, y))
            return
        if frame == self.p.odom_frame:  # with this node's own correction (TF may lag it)
            with self.lock:
                x, y = self.map_pose((x, y, 0.0))[:2]
        elif frame != self.p.map_frame:
            try:
                t = self.tf_buffer.lookup_transform(self.p.map_frame, frame, rospy.Time(0),
                                                    rospy.Duration(0.5))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException) as exc:
                self.refuse_goal("no transform from %s to %s (%s)" % (frame, self.p.map_frame,
                                                                       exc))
                return
            tr, q = t.transform.translation, t.transform.rotation
            x, y = to_parent((tr.x, tr.y, yaw_of_quaternion(q.z, q.w)), (x, y))
        self.start((float(x), float(y)))

    def on_map(self, msg):
        """A SLAM node's map (~map_source external): the exploration's map from now on."""
        try:
            grid = convert.grid_from_msg(msg, self.explorer_params.grid)
        except convert.MapMessageError as exc:
            rospy.logwarn_throttle(10.0, "cae_explorer: map refused: %s" % exc)
            return
        if msg.header.frame_id and msg.header.frame_id != self.p.map_frame:
            rospy.logwarn_throttle(10.0, "cae_explorer: map refused: in frame %r, not "
                                   "~map_frame %r" % (msg.header.frame_id, self.p.map_frame))
            return
        with self.lock:
            self.slam_map = grid
            if self.explorer is not None:
                self.explorer.use_slam(self.explorer.matcher.correction, grid)

    def slam_correction(self, stamp):
        """The SLAM node's ``map -> odom`` at ``stamp`` (the newest if it has none that
        late), or None (said once per cause) when TF has none."""
        for when in (stamp, rospy.Time(0)):
            try:
                t = self.tf_buffer.lookup_transform(self.p.map_frame, self.p.odom_frame, when)
            except tf2_ros.ExtrapolationException:
                continue
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException) as exc:
                self._say_once("tf", "no transform %s -> %s from the SLAM node (%s): scans "
                               "wait for it" % (self.p.map_frame, self.p.odom_frame, exc))
                return None
            tr, q = t.transform.translation, t.transform.rotation
            return (tr.x, tr.y, yaw_of_quaternion(q.z, q.w))
        return None

    def _say_once(self, key, text):
        if key not in self.slam_reported:
            self.slam_reported.add(key)
            rospy.logwarn("cae_explorer: %s" % text)

    def on_odom(self, msg):
        with self.lock:
            self._check_clock(msg)
            pose = self.inputs.odometry(msg)
            if pose is not None:
                if self.inputs.odom_gate.resettled is not None:  # a new stream: the old
                    self.poses = self._pose_history()
                self.poses.add(self.inputs.odom_stamp, pose)

    def on_contact(self, msg):
        """A contact from the simulator: the run ends ``collision`` (~end_on_contact), as
        a headless trial does, or it is logged and the run goes on."""
        with self.lock:
            running = self.explorer is not None and self.explorer.state != "done"
            end = running and self.p.end_on_contact
            decision = self.explorer.finish("collision") if end else None
        rospy.logwarn("cae_explorer: robot touches %s %d at (%.2f, %.2f)%s" % (
            msg.kind, msg.index, msg.position.x, msg.position.y,
            ": the run ends" if end else ""))
        if decision is not None:
            self.end(decision)

    def on_scan(self, msg):
        try:
            self.decide(msg)
        finally:  # each scan taken, decided on or not: the simulator's lockstep waits for it
            self.pub_decided.publish(Header(stamp=msg.header.stamp))

    def decide(self, msg):
        with self.lock:
            self._check_clock(msg)
            beams = self.inputs.scan(msg)
            if beams is None and self.p.controller == "simple":  # refused (logged): stop now
                self.safety.filter(rospy.get_time(), 0.0, 0.0, None, None, None)
                self.pub_cmd.publish(Twist())
            if beams is not None and self.internal and (
                    self.explorer is None or self.explorer.state == "done"):
                self.publish_correction(msg.header.stamp)  # (TF stays up: RViz, others)
            if beams is None or self.explorer is None or self.inputs.pose is None:
                return
            finished = self.explorer.state == "done"
            stamp = msg.header.stamp.to_sec()
            # stamp 0: the driver sets none; the newest odometry then
            pose = self.inputs.pose if stamp == 0.0 else self.poses.at(stamp)
            if pose is None and not finished:
                # Skipped, not a fault (the policy still drives): said once, with the remedy.
                if "odom" not in self.inputs.faults.active and not self.lag_reported:
                    self.lag_reported = True
                    rospy.logwarn("cae_explorer: a scan skipped: no odometry at its stamp: %s "
                                  "(odometry lags the scans: raise ~scan_odom_tolerance if "
                                  "this is frequent; said once)" % self.poses.reason)
                return
            if finished:  # the run is over: the robot stays stopped
                self.pub_cmd.publish(Twist())
                return
            if not self.internal:  # the SLAM node's pose and map, or wait for them
                correction = self.slam_correction(msg.header.stamp)
                if correction is None or self.slam_map is None:
                    if self.slam_map is None:
                        self._say_once("map", "no map from the SLAM node yet on %s: scans "
                                       "wait for it" % rospy.resolve_name("map"))
                    if self.p.controller == "simple":
                        self.pub_cmd.publish(Twist())
                    return
                self.explorer.use_slam(correction)
            now = rospy.get_time()
            if self.p.time_limit > 0 and now - self.goal_time > self.p.time_limit:
                decision = self.explorer.finish("timeout")
            else:
                decision = self.explorer.update(now, pose, beams)
            if self.internal:
                self.publish_correction(msg.header.stamp)
            pose = self.map_pose(pose)  # the scan's pose in the map frame
            self.track_people(pose, beams, msg.header.stamp)
            # Under the lock: a goal refused or a clock jump meanwhile cannot be overtaken
            # by this (older) decision's waypoint.
            self.act(decision, pose, beams, msg.header.stamp)

    # ------------------------------------------------------------------ outputs

    def publish_correction(self, stamp):
        """TF ``map -> odom``: the scan matcher's correction (none before the first goal),
        dated ~transform_tolerance past the scan it came from."""
        x, y, yaw = (0.0, 0.0, 0.0) if self.explorer is None else self.explorer.matcher.correction
        self.tf_broadcaster.sendTransform(convert.transform_msg(
            x, y, yaw, self.p.map_frame, self.p.odom_frame,
            stamp + rospy.Duration(self.p.transform_tolerance)))

    def act(self, decision, pose, beams, stamp):
        """Publish the decision: the waypoint (the policy node drives to it) or, with no
        waypoint, the turn in ~status; with ~controller simple also the command. ``pose``
        is the map-frame pose of the scan."""
        changed = decision.state != self.last_state
        if changed:  # what the explorer decided, for the log
            where = "" if decision.waypoint is None else \
                ", waypoint (%.2f, %.2f)" % tuple(decision.waypoint)
            rospy.loginfo("cae_explorer: %s -> %s at (%.2f, %.2f)%s" % (
                self.last_state, decision.state, pose[0], pose[1], where))
            self.last_state = decision.state
        recoveries = self.explorer.recoveries
        if len(recoveries) > self.logged_recoveries:  # a stall: no progress for the window
            started, step, _ = recoveries[-1]
            earlier = recoveries[-2][2] if len(recoveries) > 1 else None
            rospy.logwarn("cae_explorer: no progress for %.0f s at (%.2f, %.2f): recovery "
                          "step %s%s" % (self.explorer.params.progress.window, pose[0], pose[1],
                                         step, "" if earlier is None else
                                         " (the one before: %s)" % earlier))
            self.logged_recoveries = len(recoveries)
        self.turn = decision.turn if decision.waypoint is None else 0.0
        if decision.waypoint is not None:  # (a driver by odometry follows it there)
            self.pub_waypoint.publish(convert.pose_stamped(
                self.explorer.to_odom(decision.waypoint), self.p.odom_frame, stamp))
        if changed and decision.state != "done":  # at once, not at status_rate: the policy
            self.publish_status()                  # node learns of a look-around (end: end())
        if decision.state == "done":
            self.end(decision)
        elif self.p.controller == "simple":
            now = rospy.get_time()
            v, w = decision_command(decision.waypoint, decision.turn,
                                    lambda waypoint: go_to_point(self.controller, pose,
                                                                 waypoint, beams))
            if self.p.shield:
                v, w = self.shield.command(v, w, pose, beams.points(),
                                           people_now(self.tracker.hazards(stamp.to_sec()),
                                                      stamp.to_sec()),
                                           self.safety.previous)
            v, w = self.safety.filter(now, v, w, beams.points(), now,
                                      self.inputs.odom_time(now))
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = v, w
            self.pub_cmd.publish(cmd)

    def track_people(self, pose, beams, stamp):
        """Update the people tracker with this scan (after the explorer's map took it)
        and publish its people."""
        people = self.tracker.update(stamp.to_sec(), detect_people(
            beams, pose, self.tracker.params, self.explorer.grid))
        # Tracked on the map; published in the odom frame, where the policy node's shield
        # places the robot by odometry.
        in_odom = convert.transform_people(people, self.explorer.matcher.correction)
        self.pub_people.publish(convert.people_msg(in_odom, self.p.odom_frame, stamp))
        self.pub_people_markers.publish(convert.people_markers(in_odom, self.p.odom_frame,
                                                               stamp))
        unseen = convert.transform_people(self.tracker.unseen(stamp.to_sec()),
                                          self.explorer.matcher.correction)
        self.pub_people_unseen.publish(convert.people_msg(unseen, self.p.odom_frame, stamp))
        self.pub_unseen_markers.publish(convert.unseen_markers(unseen, self.p.odom_frame, stamp))

    def end(self, decision):
        """The run is over: zero the robot, publish the final status, log the outcome."""
        with self.lock:
            if self.ended_after is None:
                self.ended_after = rospy.get_time() - self.goal_time
        self.pub_cmd.publish(Twist())
        self.publish_status()
        rospy.loginfo_once("cae_explorer: finished: %s" % decision.outcome)
        if self.p.shutdown_on_done:
            rospy.signal_shutdown("exploration finished: %s" % decision.outcome)

    def watchdog(self):
        """With ~controller simple: zero the robot when accepted scans or odometry are
        older than the safety layer's stale limit on the wall clock."""
        with self.lock:
            stale = self.inputs.stale(self.safety.params.stale_after)
            if stale:
                self.safety.filter(rospy.get_time(), 0.0, 0.0, None, None, None)
        if stale:
            self.pub_cmd.publish(Twist())

    def publish_status(self):
        with self.lock:
            ex = self.explorer
            msg = ExplorationStatus(method=self.explorer_params.method)
            msg.header.stamp = rospy.Time.now()
            msg.header.frame_id = self.p.map_frame
            if ex is None:
                msg.state = "waiting_for_goal"
            else:
                msg.state, msg.outcome = ex.state, ex.outcome or ""
                msg.goal.x, msg.goal.y = float(ex.goal[0]), float(ex.goal[1])
                msg.has_waypoint = ex.waypoint is not None
                if ex.waypoint is not None:
                    msg.waypoint.x, msg.waypoint.y = float(ex.waypoint[0]), float(ex.waypoint[1])
                msg.distance_travelled = ex.distance
                msg.elapsed = (rospy.get_time() - self.goal_time if self.ended_after is None
                               else self.ended_after)  # the run's, not the node's
                msg.candidates_generated = ex.store.generated
                msg.candidates_open = len(ex.store.open_indices())
                msg.map_area = ex.grid.known_area()
                msg.matches = ex.matcher.matched
                msg.matches_refused = sum(ex.matcher.refused.values())
                msg.turn = self.turn
                (msg.since_progress, msg.longest_no_progress, msg.stalls, msg.recovery,
                 msg.recovery_outcome) = ex.stall_report(rospy.get_time())
        self.pub_status.publish(msg)

    def publish_candidates(self):
        with self.lock:
            ex = self.explorer
            if ex is None or self.inputs.pose is None:
                return
            store = ex.store
            costs = np.full(len(store), np.nan)
            idx, open_costs = ex.open_costs(np.array(self.map_pose(self.inputs.pose)[:2]))
            costs[idx] = open_costs
            stamp = rospy.Time.now()
            frame = self.p.map_frame
            self.pub_candidates.publish(convert.candidates_msg(store, costs, frame, stamp))
            self.pub_markers.publish(convert.candidate_markers(store, ex.waypoint, frame, stamp))
            self.pub_path.publish(convert.path_msg(ex.trajectory, frame, stamp))

    def publish_map(self):
        with self.lock:
            if self.explorer is None:
                return
            msg = convert.grid_msg(self.explorer.grid, self.p.map_frame, rospy.Time.now())
        self.pub_map.publish(msg)


def main():
    rospy.init_node("cae_explorer")
    try:
        ExplorerNode()
    except CaeError as exc:
        rospy.logfatal("cae_explorer cannot start: %s", exc)
        raise SystemExit(1)
    rospy.spin()
