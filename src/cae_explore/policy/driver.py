"""From a scan, the odometry and a local goal to a safe velocity command, with the actor.

The policy node calls :meth:`PolicyDriver.command` once per scan. It returns zero when
there is no goal, when the scan or odometry is older than ``stale_after``, or when the
goal is reached; otherwise the actor's action, scaled, limited to the robot's speeds and
to its accelerations since the last command, and never NaN or infinite (an actor's
non-finite action is a stop, not a clipped speed).
"""
import math
from dataclasses import dataclass

import numpy as np

from ..frames import to_local
from ..params import check_number
from ..robot import TURTLEBOT2
from .observation import MotionCue, observe, scale_action


@dataclass(frozen=True)
class DriverParams:
    """Attributes: stale_after (s), goal_tolerance (m, stop this near the local goal),
    v_max (m/s), w_max (rad/s), a_max (m/s^2), alpha_max (rad/s^2): TurtleBot2 limits."""

    stale_after: float = 0.5
    goal_tolerance: float = 0.3
    v_max: float = TURTLEBOT2.v_max
    w_max: float = TURTLEBOT2.w_max
    a_max: float = TURTLEBOT2.a_max
    alpha_max: float = TURTLEBOT2.alpha_max

    @classmethod
    def for_robot(cls, robot, **settings):
        """The driver's parameters for ``robot``'s limits, the other fields from ``settings``."""
        return cls(v_max=robot.v_max, w_max=robot.w_max, a_max=robot.a_max,
                   alpha_max=robot.alpha_max, **settings)

    def __post_init__(self):
        check_number("policy.stale_after", self.stale_after, 0, 10, "s", low_open=True)
        check_number("policy.goal_tolerance", self.goal_tolerance, 0, 10, "m")
        check_number("policy.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("policy.w_max", self.w_max, 0, 20, "rad/s", low_open=True)
        check_number("policy.a_max", self.a_max, 0, 100, "m/s^2", low_open=True)
        check_number("policy.alpha_max", self.alpha_max, 0, 100, "rad/s^2", low_open=True)


class PolicyDriver:
    """State between commands: the previous command and when it was sent."""

    def __init__(self, actor, params=DriverParams()):
        self.actor, self.params = actor, params
        self.previous = (0.0, 0.0)
        self.sent_at = None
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
        obs = observe(beams, to_local(pose, goal_xy), self.previous,
                      self.actor.observation, self.motion, scan_time,
                      None if people is None else list(people), pose)
        action = np.asarray(self.actor(obs), np.float64)
        if not np.all(np.isfinite(action)):  # scaling would clip NaN into a speed: stop
            return self._send(now, 0.0, 0.0, hard_stop=True)
        v, w = scale_action(action, self.actor.observation)
        return self._send(now, v, w, hard_stop=False)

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
