"""From a scan, the odometry and a local goal to a safe velocity command, with the actor.

The policy node calls :meth:`PolicyDriver.command` once per scan. It returns zero when
there is no goal, when the scan or odometry is older than ``stale_after``, or when the
goal is reached; a turn on the spot toward a goal that lies behind the robot's side
(``turn_in_place_above``); a pursuit of the goal where the robot has stood still too long
before an open way (``stuck_after``); otherwise the actor's action, scaled, limited to the
robot's speeds and to its accelerations since the last command, and never NaN or infinite
(an actor's non-finite action is a stop, not a clipped speed).
"""
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ..frames import to_local
from ..params import check_number
from ..planning.controller import GoToPointParams, pursue
from ..robot import TURTLEBOT2
from .observation import MotionCue, observe, scale_action


STUCK_GOAL_MOVE = 0.5  # m a goal may move (a frontier path's carrot, re-planned) and still
# be the one the actor stood before (our choice)


@dataclass(frozen=True)
class DriverParams:
    """Attributes: stale_after (s), goal_tolerance (m, stop this near the local goal),
    v_max (m/s), w_max (rad/s), a_max (m/s^2), alpha_max (rad/s^2): TurtleBot2 limits.

    turn_in_place_above, turn_in_place_until (rad), turn_in_place_clear (m): a goal whose
    bearing is beyond ``turn_in_place_above`` is turned to on the spot at the actor's full
    turn rate, until its bearing is within ``turn_in_place_until``; then the actor drives
    again (pi: never). Only while the way toward it is open: no laser hit in the
    robot-wide lane toward the goal nearer than ``turn_in_place_clear`` (or the goal),
    or the goal's direction outside the laser's field (turning shows it). The shipped
    actor hardly turns toward a goal on the side of a wall: with a wall 3 m to its left
    and a goal 45-150 deg to the left it turns at 0.14-0.3 rad/s at full speed, and in
    the car park it drove 6.6 m away from a waypoint 100 deg to its left. Turning toward a
    goal behind a car, without the lane check, the robot and the actor turned it to and
    fro for 17 s (our choice).
    robot_radius (m): the lane's half width.

    stuck_speed (m/s), stuck_after (s), stuck_clear (m): when the robot has stayed within
    ``stuck_speed x stuck_after`` of where it is for the last ``stuck_after`` s (0: never),
    not turning on the spot and with the same goal (a new one restarts the count: in the
    TurtleBot3 world a goal that had just come behind the robot was pursued at once, into
    the pillars), and the robot-wide lane toward the goal is free for
    ``stuck_clear`` (or to the goal), the driver pursues the goal itself
    (:func:`~cae_explore.planning.controller.pursue`, within the actor's speed limits)
    until the robot is ``stuck_clear`` from where that began or the lane is blocked; then
    the actor drives again. Among the TurtleBot3 world's pillars the shipped actor stood
    for 14 s at 0.00-0.01 m/s, a goal 3.2 m ahead in plain sight and 0.5 rad off its
    heading. Steering instead to any free heading, as the go-to-point controller does,
    turned the Dijkstra baseline away from its path between two pillars, and it timed
    out (our choice)."""

    stale_after: float = 0.5
    goal_tolerance: float = 0.3
    turn_in_place_above: float = math.pi / 2
    turn_in_place_until: float = 0.5
    turn_in_place_clear: float = 1.5
    robot_radius: float = TURTLEBOT2.radius
    stuck_speed: float = 0.05
    stuck_after: float = 3.0
    stuck_clear: float = 0.8
    v_max: float = TURTLEBOT2.v_max
    w_max: float = TURTLEBOT2.w_max
    a_max: float = TURTLEBOT2.a_max
    alpha_max: float = TURTLEBOT2.alpha_max

    @classmethod
    def for_robot(cls, robot, **settings):
        """The driver's parameters for ``robot``'s limits, the other fields from ``settings``."""
        return cls(v_max=robot.v_max, w_max=robot.w_max, a_max=robot.a_max,
                   alpha_max=robot.alpha_max, robot_radius=robot.radius, **settings)

    def __post_init__(self):
        check_number("policy.stale_after", self.stale_after, 0, 10, "s", low_open=True)
        check_number("policy.goal_tolerance", self.goal_tolerance, 0, 10, "m")
        check_number("policy.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("policy.w_max", self.w_max, 0, 20, "rad/s", low_open=True)
        check_number("policy.a_max", self.a_max, 0, 100, "m/s^2", low_open=True)
        check_number("policy.alpha_max", self.alpha_max, 0, 100, "rad/s^2", low_open=True)
        check_number("policy.turn_in_place_above", self.turn_in_place_above, 0, math.pi, "rad",
                     low_open=True)
        check_number("policy.turn_in_place_until", self.turn_in_place_until, 0,
                     self.turn_in_place_above, "rad", low_open=True)
        check_number("policy.turn_in_place_clear", self.turn_in_place_clear, 0, 100, "m")
        check_number("policy.robot_radius", self.robot_radius, 0, 10, "m", low_open=True)
        check_number("policy.stuck_speed", self.stuck_speed, 0, 10, "m/s")
        check_number("policy.stuck_after", self.stuck_after, 0, 1e6, "s")
        check_number("policy.stuck_clear", self.stuck_clear, 0, 100, "m")


class PolicyDriver:
    """State between commands: the previous command and when it was sent."""

    def __init__(self, actor, params=DriverParams()):
        self.actor, self.params = actor, params
        self.previous = (0.0, 0.0)
        self.sent_at = None
        self.turning = False  # turning on the spot toward a goal behind the robot's side
        self.unsticking = None  # (x, y) m where the driver began to pursue the goal in
        # the actor's stead (stuck_after), or None
        self._track = deque()  # (time s, x, y, goal x, goal y m) over the last stuck_after s
        self._pursuit = GoToPointParams(v_max=min(params.v_max, actor.observation.v_max),
                                        w_max=min(params.w_max, actor.observation.w_max))
        self.motion = MotionCue(actor.observation)  # earlier scans' bins (motion_cue only)

    def command(self, now, beams, scan_time, pose, odom_time, goal_xy, people=None):
        """``(v, w)`` for now (s); pose and goal in the odom frame, beams from the scan;
        ``people``: the tracker's (``position``, ``velocity``) in the pose's frame, which an
        actor whose observation holds people needs (a :class:`ParameterError` without)."""
        p = self.params
        fresh = (scan_time is not None and odom_time is not None
                 and 0.0 <= now - scan_time <= p.stale_after
                 and 0.0 <= now - odom_time <= p.stale_after)  # from the future: stale
        if goal_xy is None or not fresh or beams is None:
            return self._send(now, 0.0, 0.0, hard_stop=True)
        if math.hypot(goal_xy[0] - pose[0], goal_xy[1] - pose[1]) <= p.goal_tolerance:
            return self._send(now, 0.0, 0.0, hard_stop=False)
        local = to_local(pose, goal_xy)
        bearing = math.atan2(local[1], local[0])
        self.turning = self._turn_to(beams, local, bearing)
        if self.turning:
            self._track.clear()  # (turning on the spot is no wedge)
            self.unsticking = None
            rate = min(p.w_max, self.actor.observation.w_max)  # (the actor's own turn rate)
            return self._send(now, 0.0, math.copysign(rate, bearing), hard_stop=False)
        obs = observe(beams, local, self.previous,
                      self.actor.observation, self.motion, scan_time,
                      None if people is None else list(people), pose)
        action = np.asarray(self.actor(obs), np.float64)
        if not np.all(np.isfinite(action)):  # scaling would clip NaN into a speed: stop
            return self._send(now, 0.0, 0.0, hard_stop=True)
        v, w = scale_action(action, self.actor.observation)
        if self._unstick(now, pose, goal_xy, beams, local, bearing):
            v, w = pursue(self._pursuit, pose, goal_xy)
        return self._send(now, v, w, hard_stop=False)

    def _turn_to(self, beams, local, bearing):
        """Whether to turn on the spot toward the goal at ``local`` (robot frame, m),
        ``bearing`` rad off the heading (see :class:`DriverParams`)."""
        p = self.params
        if abs(bearing) <= (p.turn_in_place_until if self.turning else p.turn_in_place_above):
            return False
        if not len(beams.angle) or not beams.angle[0] <= bearing <= beams.angle[-1]:
            return True  # (out of the laser's field: turning shows it)
        return self._lane_free(beams, local, bearing, p.turn_in_place_clear)

    def _unstick(self, now, pose, goal_xy, beams, local, bearing):
        """Whether the driver pursues the goal in the actor's stead now: from when the robot
        has stayed within ``stuck_speed x stuck_after`` m of where it is for the last
        ``stuck_after`` s with the same goal (within ``STUCK_GOAL_MOVE``), until it has
        come ``stuck_clear`` m from there or the lane toward the goal is blocked (see
        :class:`DriverParams`)."""
        p, track = self.params, self._track
        if p.stuck_after <= 0.0:
            return False
        if self.unsticking is not None:
            if (math.hypot(pose[0] - self.unsticking[0], pose[1] - self.unsticking[1])
                    < p.stuck_clear and self._lane_free(beams, local, bearing, p.stuck_clear)):
                return True
            self.unsticking = None
            track.clear()  # (a new window: the actor drives on from here)
        if track and math.hypot(goal_xy[0] - track[-1][3], goal_xy[1] - track[-1][4]) > \
                STUCK_GOAL_MOVE:
            track.clear()  # (a new goal: the actor's own try at it first)
        track.append((now, pose[0], pose[1], goal_xy[0], goal_xy[1]))
        while len(track) > 1 and now - track[1][0] >= p.stuck_after:
            track.popleft()  # (the first kept: the latest at least stuck_after old)
        if now - track[0][0] < p.stuck_after:
            return False
        reach = max(math.hypot(x - pose[0], y - pose[1]) for _, x, y, _, _ in track)
        if reach >= p.stuck_speed * p.stuck_after or \
                not self._lane_free(beams, local, bearing, p.stuck_clear):
            return False
        self.unsticking = (pose[0], pose[1])
        return True

    def _lane_free(self, beams, local, bearing, clear):
        """Whether no laser hit lies in the robot-wide lane toward the goal at ``local``
        (robot frame, m; ``bearing`` rad) nearer than ``clear`` m or the goal."""
        hits = beams.points()
        along = hits[:, 0] * math.cos(bearing) + hits[:, 1] * math.sin(bearing)
        across = hits[:, 1] * math.cos(bearing) - hits[:, 0] * math.sin(bearing)
        reach = min(clear, math.hypot(local[0], local[1]))
        return not np.any((along > 0.0) & (along < reach)
                          & (np.abs(across) < self.params.robot_radius))

    def _send(self, now, v, w, hard_stop):
        p = self.params
        v, w = float(v), float(w)
        if not (math.isfinite(v) and math.isfinite(w)):
            v, w = 0.0, 0.0
        v = min(max(v, -p.v_max), p.v_max)
        w = min(max(w, -p.w_max), p.w_max)
        if not hard_stop and self.sent_at is not None:
            dt = max(now - self.sent_at, 1e-3)
            v0, w0 = self.previous
            v = v0 + min(max(v - v0, -p.a_max * dt), p.a_max * dt)
            w = w0 + min(max(w - w0, -p.alpha_max * dt), p.alpha_max * dt)
        self.previous, self.sent_at = (v, w), now
        return v, w
