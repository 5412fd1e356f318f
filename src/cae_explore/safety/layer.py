"""The safety layer between any local controller (TD3 policy, go-to-point) and ``cmd_vel``.

:meth:`SafetyLayer.filter` takes the controller's ``(v, w)`` and returns what the robot may
do now:

1. **Stale sensors**: zero when the newest scan or odometry is older than ``stale_after``
   (or newer than now: a clock that moved back).
2. **Bad numbers**: a NaN or infinite command becomes zero; the result is always finite.
3. **Obstacle in the driving direction**: the robot (a disc of ``robot_radius``) is swept
   along its arc for ``reaction_time`` at ``v`` and then while braking at ``a_max``; if
   any laser hit ahead comes within ``robot_radius + margin`` of that swept path, the
   forward (or backward) speed is cut to zero. A disc turning on the spot touches nothing new, so the
   turn is kept, and when the controller asked for almost none the layer turns toward the
   freer side (``escape_turn``) so that the robot turns away instead of freezing.
   **Wedged**: when the controller has asked to drive and been blocked for
   ``back_off_after`` s with no unblocked drive (``DRIVING``) between, the robot backs off straight at
   ``back_off_speed`` for ``back_off_time`` (as long as backing is not blocked itself),
   then the controller has it again. A robot pressed against a maze's wall tip turned to
   and fro, blocked both ways, until the explorer gave up on the way past the tip.
4. **Limits**: ``|v| <= v_max``, ``|w| <= w_max``, and the change since the previous
   command within ``a_max`` and ``alpha_max`` (stops are never delayed by them).

Everything is in the robot frame (x forward, y left), m, s, rad. The values are our choice
(TurtleBot2 limits; the paper has no safety layer).
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_number
from ..robot import TURTLEBOT2


DRIVING = 0.05  # m/s: an unblocked command at least this fast ends a wedge (see the doc)


@dataclass(frozen=True)
class SafetyParams:
    """Attributes:
        robot_radius: m. margin: extra clearance the swept path must keep, m.
        reaction_time: s of motion added to the braking time (one scan period and latency).
        stale_after: s; scan or odometry older than this stops the robot.
        escape_turn: rad/s turned toward the freer side when blocked and not turning.
        back_off_after (s), back_off_speed (m/s), back_off_time (s): the wedged robot's
            back-off (see the module doc; 0.1 m/s for 1.5 s backs 0.15 m, less than
            nav2's BackUp recovery's 0.3 m: the laser may not see behind). Our choice.
        v_max (m/s), w_max (rad/s), a_max (m/s^2), alpha_max (rad/s^2): Kobuki's limits.
    """

    robot_radius: float = TURTLEBOT2.radius
    margin: float = 0.05
    reaction_time: float = 0.2
    stale_after: float = 0.15
    escape_turn: float = 0.8
    back_off_after: float = 2.0
    back_off_speed: float = 0.1
    back_off_time: float = 1.5
    v_max: float = TURTLEBOT2.v_max
    w_max: float = TURTLEBOT2.w_max
    a_max: float = TURTLEBOT2.a_max
    alpha_max: float = TURTLEBOT2.alpha_max

    @classmethod
    def for_robot(cls, robot, **settings):
        """The layer's parameters for ``robot`` (a RobotDescription or the simulator's
        RobotParams: its radius and limits), the other fields from ``settings``."""
        return cls(robot_radius=robot.radius, v_max=robot.v_max, w_max=robot.w_max,
                   a_max=robot.a_max, alpha_max=robot.alpha_max, **settings)

    def __post_init__(self):
        check_number("safety.robot_radius", self.robot_radius, 0, 5, "m", low_open=True)
        check_number("safety.margin", self.margin, 0, 2, "m")
        check_number("safety.reaction_time", self.reaction_time, 0, 5, "s")
        check_number("safety.stale_after", self.stale_after, 0, 10, "s", low_open=True)
        check_number("safety.escape_turn", self.escape_turn, 0, 20, "rad/s")
        check_number("safety.back_off_after", self.back_off_after, 0, 60, "s", low_open=True)
        check_number("safety.back_off_speed", self.back_off_speed, 0, 1, "m/s")
        check_number("safety.back_off_time", self.back_off_time, 0, 10, "s")
        check_number("safety.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("safety.w_max", self.w_max, 0, 20, "rad/s", low_open=True)
        check_number("safety.a_max", self.a_max, 0, 100, "m/s^2", low_open=True)
        check_number("safety.alpha_max", self.alpha_max, 0, 100, "rad/s^2", low_open=True)


class SafetyLayer:
    """State between commands: the previous output and its time.

    ``last_reason`` says why the last command was changed: ``None``, ``"stale"``,
    ``"not finite"``, ``"blocked"`` or ``"backing off"`` (for throttled log messages).
    """

    def __init__(self, params=SafetyParams()):
        self.params = params
        self.previous = (0.0, 0.0)
        self.sent_at = None
        self.last_reason = None
        self._driven_at = None  # when a drive last went unblocked (or the first command)
        self._backing_until = None  # s: backing off until then (None: not backing)

    def filter(self, now, v, w, points, scan_time, odom_time):
        """The command to send now.

        Args:
            now: s (the caller's clock, the same as the stamps').
            v, w: the controller's command, m/s and rad/s.
            points: ``(H, 2)`` laser hits in the robot frame, m (None: no scan).
            scan_time, odom_time: s when the newest scan and odometry arrived (None: never).
        Returns:
            ``(v, w)``, finite and within the limits.
        """
        p = self.params
        self.last_reason = None
        fresh = (points is not None and scan_time is not None and odom_time is not None
                 and 0.0 <= now - scan_time <= p.stale_after
                 and 0.0 <= now - odom_time <= p.stale_after)  # from the future: stale
        if not fresh:
            return self._stop(now, "stale")
        v, w = float(v), float(w)
        if not (math.isfinite(v) and math.isfinite(w)):
            return self._stop(now, "not finite")
        v = min(max(v, -p.v_max), p.v_max)
        w = min(max(w, -p.w_max), p.w_max)
        if self._driven_at is None:
            self._driven_at = now
        back = -p.back_off_speed
        if self._backing_until is not None:
            if now < self._backing_until and back != 0.0 and not self.blocked(back, 0.0, points):
                return self._back_off(now)
            self._backing_until, self._driven_at = None, now
        v, w = self._limit_rates(now, v, w)
        if v != 0.0 and self.blocked(v, w, points):
            if (v > 0.0 and back != 0.0 and now - self._driven_at >= p.back_off_after
                    and not self.blocked(back, 0.0, points)):
                self._backing_until = now + p.back_off_time
                return self._back_off(now)
            self.last_reason = "blocked"
            if abs(w) < 0.5 * p.escape_turn:
                w = p.escape_turn * self._freer_side(points)
            v = 0.0
        elif abs(v) >= DRIVING or w == 0.0:  # (a creep or a turn on the spot is no drive)
            self._driven_at = now
        self.previous, self.sent_at = (v, w), now
        return v, w

    def _back_off(self, now):
        """The wedged robot's command: straight back at back_off_speed (the rate limits
        are not applied: it starts from a stand)."""
        self.last_reason = "backing off"
        command = (-self.params.back_off_speed, 0.0)
        self.previous, self.sent_at = command, now
        return command

    def blocked(self, v, w, points):
        """Whether a hit lies within reach of the path the robot sweeps while it reacts
        (``reaction_time`` at ``v``) and then brakes at ``a_max``, on its current arc."""
        p = self.params
        points = np.asarray(points, np.float64).reshape(-1, 2)
        if len(points) == 0:
            return False
        speed = abs(v)
        travel = speed * p.reaction_time + speed * speed / (2.0 * p.a_max)
        reach = p.robot_radius + p.margin
        # Only what is that near and lies ahead in the direction of travel can be driven into.
        near = np.hypot(points[:, 0], points[:, 1]) <= travel + reach
        near &= math.copysign(1.0, v) * points[:, 0] > 0.0
        if not near.any():
            return False
        ahead = points[near]
        # Poses along the arc (curvature w / v), at most half the margin apart.
        s = np.linspace(0.0, travel, max(2, int(math.ceil(travel / (0.5 * p.margin + 1e-3))) + 1))
        k = w / v
        if abs(k * travel) < 1e-6:
            x, y = s, np.zeros_like(s)
        else:
            x, y = np.sin(k * s) / k, (1.0 - np.cos(k * s)) / k
        x = math.copysign(1.0, v) * x  # backwards: the same arc mirrored
        dx = ahead[:, 0, None] - x[None, :]
        dy = ahead[:, 1, None] - y[None, :]
        return bool(np.any(dx * dx + dy * dy <= reach * reach))

    def _freer_side(self, points):
        """+1 (left) or -1 (right): the side whose nearest hit ahead is farther."""
        ahead = points[points[:, 0] > -self.params.robot_radius]
        left, right = ahead[ahead[:, 1] >= 0], ahead[ahead[:, 1] < 0]
        d_left = np.hypot(left[:, 0], left[:, 1]).min() if len(left) else np.inf
        d_right = np.hypot(right[:, 0], right[:, 1]).min() if len(right) else np.inf
        return 1.0 if d_left >= d_right else -1.0

    def _limit_rates(self, now, v, w):
        p = self.params
        if self.sent_at is None:
            return v, w
        dt = max(now - self.sent_at, 1e-3)
        v0, w0 = self.previous
        dv = min(max(v - v0, -p.a_max * dt), p.a_max * dt)
        dw = min(max(w - w0, -p.alpha_max * dt), p.alpha_max * dt)
        return v0 + dv, w0 + dw

    def _stop(self, now, reason):
        self.last_reason = reason
        self.previous, self.sent_at = (0.0, 0.0), now
        return 0.0, 0.0
