"""A time-to-collision shield: the controller's command, unless it comes near a person, else
the safe command nearest to it.

:meth:`Shield.command` scores a fixed set of ``(v, w)`` commands around the controller's
(its own, slower ones, a stop, a slow backing-off, turns either way) by rolling each out as
an arc over ``horizon`` s, every ``time_step`` s (from the robot's current speeds, changed
toward the command within the acceleration limits: a command the robot cannot reach at
once is judged by what it would do), against

* **people**: the tracks, predicted at constant velocity; a command is unsafe when the
  gap between the robot and a person (discs of ``robot_radius`` and the track's radius,
  plus ``person_margin``) falls below zero within ``horizon``. People do not walk through
  walls: when a scan hit lies on a person's way ahead, they may also turn back
  ``wall_clearance`` before it, and that path is checked too (walkers who turned at the end
  of a hall walked into robots that the straight prediction had let stand in their way).
  A person slower than ``walking_speed`` may speed up to it (one who has just turned is
  slow for a moment), and that path is checked too, for people within ``speed_up_reach``
  (farther, a walker who speeds up is seen doing so in time). The people passed in may
  include the tracker's hypotheses of people out of view
  (:meth:`~cae_explore.perception.people.PeopleTracker.hazards`);
* **static points**: the scan's hits (people's included), held still; a replacement is
  unsafe when the robot comes within ``static_margin`` of a hit within ``static_horizon`` s.

Walls are the safety layer's concern, not the shield's: the controller's command passes
unchanged unless it comes near a person (a shield that also vetoed commands for passing
near a wall stalled the robot between parked cars and in narrow corridors, where the safety
layer lets it drive). When it does come near one, the command is replaced by the safe one
nearest to it (clear of people and of the walls; speeds scaled by the limits, nearness to
the previous command counted too); when none is safe, by one clear of the walls that comes
least near a person, its contact latest. A gap that is already below its margin and only
grows along a command does not make it unsafe, so the robot can always leave a tight spot
the way it came. So a standing robot that a person walks at steps aside or backs off, and a
robot is never stopped while a safe move exists.

The laser does not see behind the robot: backing off is limited to ``back_off_speed``, and
checked only against what the scan shows (0 turns it off). Everything is in the robot
frame (x forward, y left), m, s, rad. The values are our choice (the paper has none): a 3 s
constant-velocity horizon, as in the crowd-navigation planners that do as well with it as
with learned predictors; 0.15 m from people, and 0.05 m from static points, where the
safety layer's own braking margin lies.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..frames import to_local
from ..params import check_bool, check_int, check_number
from ..robot import TURTLEBOT2


@dataclass(frozen=True)
class ShieldParams:
    """Attributes:
        robot_radius: m.
        horizon: s people are predicted ahead at constant velocity.
        static_horizon: s of driving checked against the scan's static points.
        time_step: s between the poses of a rolled-out command.
        person_margin: m kept between the robot and a person, beyond both radii.
        min_person_radius: m; a track's radius is taken at least this (the laser sees
            a leg or the near side of a body; a body is about 0.25 m round).
        static_margin: m an evasion keeps between the robot and a scan hit.
        turn_at_walls: also predict that a person whose straight path runs into a wall
            turns back there.
        wall_clearance: m between a person's edge and a scan hit at which they turn back
            (our choice, as the paper has no shield: the best of 0-0.3 m on env2's
            validation seeds, experiments/shield_contacts).
        walking_speed: m/s; a moving person slower than this is also predicted to speed
            up to it along their heading (a person who has just turned or started
            walking is slow for a moment; 0: never). Our choice, with
            ``min_person_radius``: the best of 1.0-1.4 m/s and 0.15-0.25 m on env1's and
            env2's validation seeds (a brisk walk is 1.4 m/s).
        person_accel: m/s^2 at which such a person speeds up.
        speed_up_reach: m, robot centre to person centre; only people this near are
            predicted to speed up. Our choice: of 2.5 and 3 m (and everyone), 2.5 m kept
            env2's validation collisions and cut the cafeteria's time on its validation
            seeds from 79.2 s to 75.8 s (71.1 s without the shield), where walkers 1.3-4.7
            m away had been credited with a brisk walk (experiments/shield_contacts).
        back_off_speed: m/s of the backing-off commands (0: never back off).
        speed_steps, turn_steps: how many forward speeds in ``(0, v_max]`` and turn rates
            in ``(0, w_max]`` (each way) make the command set, besides the controller's
            own, a stop and straight ahead.
        v_max (m/s), w_max (rad/s): the fastest commands of the set.
        a_max (m/s^2), alpha_max (rad/s^2): the robot's acceleration limits.
        keep_weight: how much nearness to the shield's previous command counts against
            nearness to the controller's when a command must be changed (so that an
            evasion is carried through, not dithered).
    """

    robot_radius: float = TURTLEBOT2.radius
    horizon: float = 3.0
    static_horizon: float = 0.8
    time_step: float = 0.1
    person_margin: float = 0.15
    min_person_radius: float = 0.25
    static_margin: float = 0.05
    turn_at_walls: bool = True
    wall_clearance: float = 0.2
    walking_speed: float = 1.4
    person_accel: float = 1.5
    speed_up_reach: float = 2.5
    back_off_speed: float = 0.1
    speed_steps: int = 4
    turn_steps: int = 3
    v_max: float = TURTLEBOT2.v_max
    w_max: float = TURTLEBOT2.w_max
    a_max: float = TURTLEBOT2.a_max
    alpha_max: float = TURTLEBOT2.alpha_max
    keep_weight: float = 0.5

    @classmethod
    def for_controller(cls, robot, v_max, w_max, **settings):
        """The shield's parameters for ``robot`` (its radius and limits) guarding a
        controller of ``v_max`` (m/s) and ``w_max`` (rad/s), the other fields from
        ``settings``. Its speeds are no faster than the controller's: the shield does not
        escape faster than the controller it guards ever drives (a fast escape past a
        person who was stepping aside too ran into them)."""
        return cls(robot_radius=robot.radius, v_max=min(robot.v_max, v_max),
                   w_max=min(robot.w_max, w_max), a_max=robot.a_max,
                   alpha_max=robot.alpha_max, **settings)

    def __post_init__(self):
        check_number("shield.robot_radius", self.robot_radius, 0, 5, "m", low_open=True)
        check_number("shield.horizon", self.horizon, 0, 20, "s", low_open=True)
        check_number("shield.static_horizon", self.static_horizon, 0, 20, "s", low_open=True)
        check_number("shield.time_step", self.time_step, 0.01,
                     min(self.horizon, self.static_horizon), "s")
        check_number("shield.person_margin", self.person_margin, 0, 2, "m")
        check_number("shield.min_person_radius", self.min_person_radius, 0, 2, "m")
        check_number("shield.static_margin", self.static_margin, 0, 2, "m")
        check_bool("shield.turn_at_walls", self.turn_at_walls)
        check_number("shield.wall_clearance", self.wall_clearance, 0, 2, "m")
        check_number("shield.walking_speed", self.walking_speed, 0, 5, "m/s")
        check_number("shield.person_accel", self.person_accel, 0, 20, "m/s^2", low_open=True)
        check_number("shield.speed_up_reach", self.speed_up_reach, 0, 100, "m")
        check_number("shield.back_off_speed", self.back_off_speed, 0, self.v_max, "m/s")
        check_int("shield.speed_steps", self.speed_steps, 1, 20)
        check_int("shield.turn_steps", self.turn_steps, 1, 20)
        check_number("shield.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("shield.w_max", self.w_max, 0, 20, "rad/s", low_open=True)
        check_number("shield.a_max", self.a_max, 0, 100, "m/s^2", low_open=True)
        check_number("shield.alpha_max", self.alpha_max, 0, 100, "rad/s^2", low_open=True)
        check_number("shield.keep_weight", self.keep_weight, 0, 10)


@dataclass
class People:
    """People in the odom frame at one time: ``xy`` and ``velocity`` ``(P, 2)`` m and m/s,
    ``radius`` ``(P,)`` m."""

    xy: np.ndarray
    velocity: np.ndarray
    radius: np.ndarray

    @classmethod
    def none(cls):
        return cls(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0))


def people_now(tracks, time):
    """:class:`People` from tracks (anything with ``position``, ``velocity``, ``radius`` and
    ``time``, s, the time of its state), moved on at constant velocity to ``time`` s;
    tracks with non-finite numbers are left out."""
    if not tracks:
        return People.none()
    xy = np.array([t.position for t in tracks], np.float64).reshape(-1, 2)
    vel = np.array([t.velocity for t in tracks], np.float64).reshape(-1, 2)
    radius = np.array([t.radius for t in tracks], np.float64)
    ahead = np.array([max(time - t.time, 0.0) for t in tracks])
    xy = xy + vel * ahead[:, None]
    ok = np.isfinite(xy).all(axis=1) & np.isfinite(vel).all(axis=1) & np.isfinite(radius)
    return People(xy[ok], vel[ok], radius[ok])


class Shield:
    """``last_reason``: why the last command was changed: ``None``, ``"people"`` or
    ``"not finite"``; ``previous``: the last command sent, taken as the
    robot's current speeds."""

    def __init__(self, params=ShieldParams()):
        self.params = params
        self.last_reason = None
        self.previous = (0.0, 0.0)
        p = params
        self.times = np.arange(0.0, p.horizon + 1e-9, p.time_step)  # (T,)
        self.static_steps = int(round(p.static_horizon / p.time_step)) + 1

    def commands(self, v, w):
        """``(C, 2)`` the command set: the controller's ``(v, w)`` first."""
        p = self.params
        speeds = [v, 0.0] + [p.v_max * (k + 1) / p.speed_steps for k in range(p.speed_steps)]
        if p.back_off_speed > 0.0:
            speeds.append(-p.back_off_speed)
        turns = [w, 0.0]
        for k in range(p.turn_steps):
            turns += [p.w_max * (k + 1) / p.turn_steps, -p.w_max * (k + 1) / p.turn_steps]
        grid = np.array([(a, b) for a in speeds for b in turns], np.float64)
        return np.vstack([[v, w], grid[1:]])  # (the first pair of the grid is (v, w))

    def rollout(self, commands, current=(0.0, 0.0)):
        """``(C, T, 2)`` robot positions at ``self.times`` for each command, the speeds
        moving from ``current`` ``(v, w)`` toward it within the acceleration limits."""
        p = self.params
        t = self.times[None, :]
        v0, w0 = current
        dv = np.clip(commands[:, 0, None] - v0, -p.a_max * t, p.a_max * t)
        dw = np.clip(commands[:, 1, None] - w0, -p.alpha_max * t, p.alpha_max * t)
        v, w = v0 + dv, w0 + dw  # (C, T) speeds at each time
        # heading and position by the trapezoid rule over the steps
        step = np.diff(self.times)[None, :]
        yaw = np.concatenate([np.zeros((len(commands), 1)),
                              np.cumsum(0.5 * (w[:, 1:] + w[:, :-1]) * step, axis=1)], axis=1)
        vx, vy = v * np.cos(yaw), v * np.sin(yaw)
        x = np.concatenate([np.zeros((len(commands), 1)),
                            np.cumsum(0.5 * (vx[:, 1:] + vx[:, :-1]) * step, axis=1)], axis=1)
        y = np.concatenate([np.zeros((len(commands), 1)),
                            np.cumsum(0.5 * (vy[:, 1:] + vy[:, :-1]) * step, axis=1)], axis=1)
        return np.stack([x, y], axis=-1)

    @staticmethod
    def first_intrusion(gap, times):
        """``(C, ...)`` the first time each row of ``gap`` ``(C, T, ...)`` (m) falls below
        zero while below its start (an intrusion that only shrinks is none); inf for none."""
        closing = (gap < 0.0) & (gap < gap[:, :1] - 1e-3)
        first = np.argmax(closing, axis=1)
        return np.where(closing.any(axis=1), times[first], np.inf)

    def command(self, v, w, pose, points, people, current=None):
        """The command to send: ``(v, w)`` m/s and rad/s, always finite.

        Args:
            v, w: the controller's command.
            current: the robot's ``(v, w)`` now (None: the last command this sent; pass
                what the robot was last sent when a later layer changed it).
            pose: the robot's ``(x, y, yaw)`` in the odom frame, m and rad.
            points: ``(H, 2)`` the scan's hits in the robot frame, m.
            people: :class:`People` in the odom frame, now.
        """
        p = self.params
        self.last_reason = None
        v, w = float(v), float(w)
        if not (math.isfinite(v) and math.isfinite(w)):
            self.last_reason = "not finite"
            self.previous = (0.0, 0.0)
            return self.previous
        v = min(max(v, -p.v_max), p.v_max)
        w = min(max(w, -p.w_max), p.w_max)
        commands = self.commands(v, w)
        if current is not None and np.all(np.isfinite(current)):
            self.previous = (float(current[0]), float(current[1]))
        path = self.rollout(commands, self.previous)  # (C, T, 2)
        person_hit, person_gap = self._people_contact(path, pose, people, points)
        if np.isinf(person_hit[0]):  # clear of people: walls are the safety layer's
            self.previous = (v, w)
            return v, w
        self.last_reason = "people"
        static_hit = self._static_contact(path[:, :self.static_steps], points)
        best = self._replacement(commands, person_hit, person_gap, static_hit)
        self.previous = (float(commands[best, 0]), float(commands[best, 1]))
        return self.previous

    def _replacement(self, commands, person_hit, person_gap, static_hit):
        """The index of the command that replaces the controller's (``commands[0]``), from
        each command's time to its first contact with a person and with a wall (s, inf:
        none) and its smallest gap to a person (m)."""
        p = self.params
        v, w = commands[0]
        first = np.minimum(person_hit, static_hit)
        safe = np.isinf(first)
        def nearness(a, b):
            return np.abs(commands[:, 0] - a) / p.v_max + np.abs(commands[:, 1] - b) / p.w_max
        distance = nearness(v, w) + p.keep_weight * nearness(*self.previous)
        if safe.any():
            best = np.flatnonzero(safe)[np.argmin(distance[safe])]
        else:
            # Clear of the walls if it can be; then the one that comes least near a person
            # (a step out of their way, where driving on only delays the contact), then the
            # latest contact, then the nearest command.
            pool = np.flatnonzero(np.isinf(static_hit))
            if len(pool) == 0:
                pool = np.flatnonzero(static_hit == static_hit.max())
            pool = pool[person_gap[pool] >= person_gap[pool].max() - 0.02]
            pool = pool[first[pool] == first[pool].max()]
            best = pool[np.argmin(distance[pool])]
        return best

    def _people_contact(self, path, pose, people, points):
        """``(C,)`` s to each command's first intrusion on a person (inf: none), and
        ``(C,)`` m, the smallest gap to a person along it (inf: no people)."""
        p = self.params
        if len(people.xy) == 0:
            return np.full(len(path), np.inf), np.full(len(path), np.inf)
        xy = to_local(pose, people.xy)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        vel = people.velocity @ np.array([[c, -s], [s, c]])  # odom -> robot frame
        ahead = xy[None, :, :] + self.times[:, None, None] * vel[None, :, :]  # (T, P, 2)
        radius = np.maximum(people.radius, p.min_person_radius)
        paths, radii = [ahead], [radius]
        if p.turn_at_walls:
            turned, who = self._turned_back(xy, vel, radius, points)
            paths.append(turned)
            radii.append(radius[who])
        if p.walking_speed > 0.0:
            faster, who = self._sped_up(xy, vel)
            paths.append(faster)
            radii.append(radius[who])
        ahead, radius = np.concatenate(paths, axis=1), np.concatenate(radii)
        reach = p.robot_radius + radius + p.person_margin
        d = np.hypot(path[:, :, None, 0] - ahead[None, :, :, 0],
                     path[:, :, None, 1] - ahead[None, :, :, 1])  # (C, T, P)
        gap = d - reach[None, None, :]
        # each person on its own: a gap to one that grows does not excuse another
        return self.first_intrusion(gap, self.times).min(axis=1), gap.min(axis=(1, 2))

    def _turned_back(self, xy, vel, radius, points):
        """``(T, Q, 2)`` the paths of the ``Q`` people (at ``xy``, walking at ``vel``, both
        ``(P, 2)`` in the robot frame) whose straight path runs into a scan hit within the
        horizon, turned back ``wall_clearance`` before it, and ``(Q,)`` which people they
        are. A hit blocks a person when it lies ahead of them, less than their radius off
        their line (a wall they walk beside does not)."""
        p = self.params
        points = np.asarray(points, np.float64).reshape(-1, 2)
        speed = np.hypot(vel[:, 0], vel[:, 1])
        moving = np.flatnonzero(speed > 0.1)  # m/s; standing people do not turn
        if len(points) == 0 or len(moving) == 0:
            return np.zeros((len(self.times), 0, 2)), np.zeros(0, int)
        heading = vel[moving] / speed[moving, None]
        rel = points[None, :, :] - xy[moving, None, :]  # (M, H, 2)
        along = rel[..., 0] * heading[:, None, 0] + rel[..., 1] * heading[:, None, 1]
        across = np.abs(rel[..., 1] * heading[:, None, 0] - rel[..., 0] * heading[:, None, 1])
        r = radius[moving, None]
        blocks = (across < r) & (along > r)
        walk = np.where(blocks, along - r - p.wall_clearance, np.inf).min(axis=1)  # (M,) m
        turn_time = np.maximum(walk, 0.0) / speed[moving]
        turns = turn_time < self.times[-1]
        who, turn_time = moving[turns], turn_time[turns]
        # where they walk: on to the turn, then back the way they came (at their speed:
        # speeding up to walking_speed after the turn too was worse on env2's validation
        # seeds, experiments/shield_contacts)
        out = np.minimum(self.times[:, None], turn_time[None, :])  # (T, Q)
        back = self.times[:, None] - out
        turned = xy[None, who] + (out - back)[:, :, None] * vel[None, who]
        return turned, who

    def _speeding_up(self, s0, t):
        """``(T, Q)`` m walked in ``t`` s by people starting at ``s0`` ``(1, Q)`` m/s, below
        ``walking_speed``, who speed up to it at ``person_accel``."""
        p = self.params
        rising = np.minimum(t, (p.walking_speed - s0) / p.person_accel)  # s speeding up
        return (s0 * rising + 0.5 * p.person_accel * rising ** 2
                + p.walking_speed * (t - rising))

    def _sped_up(self, xy, vel):
        """``(T, Q, 2)`` the paths of the ``Q`` moving people (at ``xy``, walking at
        ``vel``, both ``(P, 2)`` in the robot frame) within ``speed_up_reach`` and slower
        than ``walking_speed``, speeding up to it along their heading at ``person_accel``,
        and ``(Q,)`` which people they are."""
        p = self.params
        speed = np.hypot(vel[:, 0], vel[:, 1])
        near = np.hypot(xy[:, 0], xy[:, 1]) <= p.speed_up_reach
        who = np.flatnonzero((speed > 0.1) & (speed < p.walking_speed) & near)
        if len(who) == 0:
            return np.zeros((len(self.times), 0, 2)), who
        walked = self._speeding_up(speed[who][None, :], self.times[:, None])  # (T, Q) m
        heading = vel[who] / speed[who, None]
        return xy[None, who] + walked[:, :, None] * heading[None], who

    def _static_contact(self, path, points):
        """``(C,)`` s to each command's first intrusion within ``static_margin`` of a hit."""
        p = self.params
        times = self.times[:path.shape[1]]
        points = np.asarray(points, np.float64).reshape(-1, 2)
        reach = p.robot_radius + p.static_margin
        # only hits the fastest command could come near matter
        far = p.v_max * p.static_horizon + reach
        points = points[np.hypot(points[:, 0], points[:, 1]) <= far]
        if len(points) == 0:
            return np.full(len(path), np.inf)
        d = np.hypot(path[:, :, None, 0] - points[None, None, :, 0],
                     path[:, :, None, 1] - points[None, None, :, 1])
        return self.first_intrusion(d.min(axis=2) - reach, times)
