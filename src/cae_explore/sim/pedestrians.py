"""Pedestrians: discs walking waypoint paths or wandering, moved by a social-force model.

Each pedestrian is pulled toward its current target at its preferred speed and pushed away
from the other pedestrians, from walls and obstacles and (if it reacts) from the robot,
with exponential forces in the style of Helbing and Molnar's social force model. Those who
react to the robot also step aside from it in time: the plain model brakes head-on rather
than sidestepping, so, as in the collision-predicting social force of Zanlungo et al.
(2011), each predicts the closest approach to the robot at the present velocities and, if
it would come within ``evade_margin``, accelerates sideways to the side it already leans
to (its ``passing_side`` when head-on), enough to clear by the time of that approach; and
within ``brake_gap`` of the robot it takes out the part of its velocity toward it (all of
it at contact), so that it never walks into the robot: only the robot can drive into a
person who reacts. After
every sub-step hard constraints take out any overlap left between pedestrians or with
walls, so pedestrians never stand inside each other or inside an obstacle.

The force constants are not in the CAE paper; they are our choice, in the usual
social-force ranges, and are the fields of :class:`SocialForceParams`.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..errors import WorldError
from ..params import check_choice, check_number
from .geometry import nearest_on_segments


@dataclass(frozen=True)
class SocialForceParams:
    """Constants of the social-force model (our choice; forces are per unit mass).

    Attributes:
        relax_time: time to reach the preferred velocity, s.
        ped_strength, ped_range: pedestrian-pedestrian repulsion A (m/s^2) and B (m).
        wall_strength, wall_range: wall repulsion, m/s^2 and m.
        robot_strength, robot_range: repulsion from the robot (reacting pedestrians), m/s^2, m.
        robot_anisotropy: the share of that repulsion felt from a robot right behind (1:
            the same from every side; Helbing and Molnar's lambda).
        max_speed_factor: speed cap as a multiple of the preferred speed (never over 1.5 m/s).
        target_tolerance: a waypoint is reached within this distance, m.
        max_substep: longest integration step, s.
        evade_horizon: s ahead a reacting pedestrian predicts its closest approach to the
            robot.
        evade_margin: m it wants between its body and the robot's at that approach.
        evade_max: m/s^2, the strongest sideways acceleration it takes.
        passing_side: ``right`` or ``left``: the side it steps to when meeting the robot
            head-on (people keep to one side).
        brake_gap: m between its body and the robot's within which it stops walking
            toward the robot.
    """

    relax_time: float = 0.5
    ped_strength: float = 2.0
    ped_range: float = 0.3
    wall_strength: float = 5.0
    wall_range: float = 0.15
    robot_strength: float = 3.0
    robot_range: float = 0.4
    robot_anisotropy: float = 0.3
    max_speed_factor: float = 1.3
    target_tolerance: float = 0.3
    max_substep: float = 0.1
    evade_horizon: float = 3.0
    evade_margin: float = 0.3
    evade_max: float = 3.0
    passing_side: str = "right"
    brake_gap: float = 0.2

    def __post_init__(self):
        for name in ("relax_time", "ped_range", "wall_range", "robot_range",
                     "target_tolerance", "max_substep"):
            check_number(f"social_force.{name}", getattr(self, name), 0, 10, low_open=True)
        for name in ("ped_strength", "wall_strength", "robot_strength"):
            check_number(f"social_force.{name}", getattr(self, name), 0, 100)
        check_number("social_force.max_speed_factor", self.max_speed_factor, 1, 3)
        check_number("social_force.robot_anisotropy", self.robot_anisotropy, 0, 1)
        check_number("social_force.evade_horizon", self.evade_horizon, 0, 20, "s")
        check_number("social_force.evade_margin", self.evade_margin, 0, 5, "m")
        check_number("social_force.evade_max", self.evade_max, 0, 50, "m/s^2")
        check_choice("social_force.passing_side", self.passing_side, {"right", "left"})
        check_number("social_force.brake_gap", self.brake_gap, 0, 5, "m")


MAX_SPEED = 1.5  # m/s: the fastest a simulated person walks


class Crowd:
    """The state of every pedestrian of a world, and its stepping.

    Arrays: ``pos`` and ``vel`` ``(N, 2)`` in m and m/s, ``radius`` and ``speed`` ``(N,)``.
    """

    def __init__(self, world, specs, rng, avoid_points=(), params=SocialForceParams(),
                 reacts_override=None):
        self.world, self.specs, self.rng, self.params = world, specs, rng, params
        n = len(specs)
        self.radius = np.array([s.radius for s in specs], np.float64)
        self.speed = np.array([s.speed for s in specs], np.float64)
        jitter = getattr(world, "pedestrian_jitter", None) or {}
        if jitter.get("speed"):
            s = jitter["speed"]
            self.speed = np.clip(self.speed * rng.uniform(1 - s, 1 + s, n), 0.5, MAX_SPEED)
        start_shift = rng.uniform(0.0, jitter.get("start", 0.0), n) if jitter else np.zeros(n)
        self.reacts = np.array([s.reacts_to_robot if reacts_override is None else reacts_override
                                for s in specs], bool)
        self.pos = np.zeros((n, 2))
        self.vel = np.zeros((n, 2))
        self.target = np.zeros((n, 2))
        self.waypoint_index = np.zeros(n, np.int64)
        self.direction = np.ones(n, np.int64)
        self.slow_time = np.zeros(n)
        # Pair contact distances (diagonal inf: nobody pushes itself) and reacting mask.
        self._reach = self.radius[:, None] + self.radius[None, :]
        np.fill_diagonal(self._reach, -np.inf)
        self._order_sign = np.sign(np.arange(n)[:, None] - np.arange(n)[None, :])  # i > j: +1
        self._robot_gain = params.robot_strength * self.reacts  # m/s^2
        self._any_reacts = bool(self.reacts.any())
        self._wall_watch = self.radius + world.field.error  # m: nearer, check walls exactly
        self._cap = np.minimum(self.speed * params.max_speed_factor, MAX_SPEED)  # m/s
        self._speed = np.zeros(n)
        placed = [np.asarray(p, np.float64) for p in avoid_points]
        for i, spec in enumerate(specs):
            if spec.start is not None:
                self.pos[i] = spec.start
                if len(spec.waypoints) and start_shift[i] > 0:
                    # Along the first leg, never past its end.
                    leg = np.asarray(spec.waypoints[0], np.float64) - self.pos[i]
                    length = float(np.hypot(*leg))
                    if length > 1e-9:
                        self.pos[i] += leg * min(start_shift[i], length) / length
            else:
                point = self._sample_free(spec, self.radius[i], placed)
                if point is None:
                    raise WorldError(world.path, f"pedestrians[{i}]",
                                     "found no free place to start in its area or wander disc")
                self.pos[i] = point
            placed.append(self.pos[i].copy())
            if len(spec.waypoints):
                self.target[i] = spec.waypoints[0]
                if np.hypot(*(self.target[i] - self.pos[i])) < params.target_tolerance:
                    self._advance_waypoint(i)
            else:
                self._new_wander_target(i)
        self._measure()

    def __len__(self):
        return len(self.specs)

    def states(self):
        """``(N, 5)`` array of ``x, y, vx, vy, radius``."""
        return np.concatenate([self.pos, self.vel, self.radius[:, None]], axis=1)

    def step(self, dt, robot_xy=None, robot_radius=0.0, robot_velocity=(0.0, 0.0)):
        """Advance every pedestrian by ``dt`` seconds (sub-stepped); ``robot_velocity``:
        m/s, world frame (for the reacting pedestrians' prediction)."""
        if len(self.specs) == 0 or dt <= 0:
            return
        n_sub = max(1, int(math.ceil(dt / self.params.max_substep - 1e-9)))
        for _ in range(n_sub):
            self._substep(dt / n_sub, robot_xy, robot_radius, robot_velocity)

    # ------------------------------------------------------------------ internals

    def _substep(self, dt, robot_xy, robot_radius, robot_velocity=(0.0, 0.0)):
        """One explicit Euler step of the social forces, then the hard constraints.

        Uses the pair geometry and wall distances measured at the end of the previous
        sub-step (``_measure``), so each is computed once per sub-step.
        """
        p = self.params
        # (np.hypot over the two columns: einsum is slow on arrays this small.)
        to_target = self.target - self.pos
        dist = np.hypot(to_target[:, 0], to_target[:, 1])
        if self._update_targets(dt, dist):
            to_target = self.target - self.pos
            dist = np.hypot(to_target[:, 0], to_target[:, 1])
        # Toward the target at the preferred speed, slowing down on arrival.
        gain = np.minimum(self.speed, dist * (1.0 / p.relax_time)) / np.maximum(dist, 1e-9)
        force = (to_target * gain[:, None] - self.vel) * (1.0 / p.relax_time)
        if len(self.specs) > 1:
            mag = p.ped_strength * np.exp((self._reach - self._pair_dist) * (1.0 / p.ped_range))
            force += self._pair_sum(mag / self._pair_dist)
        force += (p.wall_strength * np.exp((self.radius - self._wall_dist) * (1.0 / p.wall_range))
                  )[:, None] * self._wall_normal
        if robot_xy is not None and self._any_reacts:
            away = self.pos - robot_xy
            d = np.maximum(np.hypot(away[:, 0], away[:, 1]), 1e-9)
            # _robot_gain: robot_strength for those who react, 0 for the others.
            mag = self._robot_gain * np.exp((self.radius + robot_radius - d) / p.robot_range)
            # Helbing's anisotropy: a robot beside or behind pushes less than one ahead
            # (without it a slow walker passing a standing robot stalls at its side).
            ahead = -np.sum(to_target * away, axis=1) / (np.maximum(dist, 1e-9) * d)
            mag = mag * (p.robot_anisotropy + (1.0 - p.robot_anisotropy) * 0.5 * (1.0 + ahead))
            force += away * (mag / d)[:, None]
            force += self._evasion(away, robot_velocity, robot_radius, to_target, dist)
        self.vel += force * dt
        if robot_xy is not None and self._any_reacts and p.brake_gap > 0.0:
            self._brake_before_robot(away, d, robot_radius)  # (positions not yet moved)
        speed = np.hypot(self.vel[:, 0], self.vel[:, 1])
        self.vel *= np.minimum(1.0, self._cap / np.maximum(speed, 1e-9))[:, None]
        self._speed = np.minimum(speed, self._cap)
        self.pos += self.vel * dt
        # Hard constraints: people apart, then out of walls (walls win a conflict).
        self._measure()
        if self._separate_pedestrians() | self._push_out_of_walls():
            self._measure()

    def _brake_before_robot(self, away, d, robot_radius):
        """Reacting pedestrians within ``brake_gap`` of the robot lose the part of their
        velocity toward it in proportion to how near they are (all of it at contact);
        ``away`` ``(N, 2)`` and ``d`` ``(N,)``: m from the robot to each."""
        unit = away / d[:, None]
        gap = d - self.radius - robot_radius
        toward = -np.sum(self.vel * unit, axis=1)  # m/s toward the robot
        cut = self.reacts & (toward > 0.0) & (gap < self.params.brake_gap)
        if cut.any():
            share = 1.0 - np.clip(gap / self.params.brake_gap, 0.0, 1.0)
            self.vel += unit * np.where(cut, toward * share, 0.0)[:, None]

    def _evasion(self, away, robot_velocity, robot_radius, to_target, dist):
        """``(N, 2)`` m/s^2: the sideways step of the reacting pedestrians from a predicted
        close approach to the robot (see the module docstring); ``away``: ``(N, 2)`` m from
        the robot to each, ``to_target``/``dist``: toward each one's target."""
        p = self.params
        rel = self.vel - np.asarray(robot_velocity, np.float64)  # m/s, relative to the robot
        closing = -np.sum(away * rel, axis=1)
        speed2 = np.sum(rel * rel, axis=1)
        when = np.clip(closing / np.maximum(speed2, 1e-9), 0.0, p.evade_horizon)  # s
        miss = away + rel * when[:, None]  # where each is at its closest approach
        miss_dist = np.hypot(miss[:, 0], miss[:, 1])
        reach = self.radius + robot_radius + p.evade_margin
        evading = self.reacts & (closing > 0.0) & (miss_dist < reach) & (when > 0.0)
        if not evading.any():
            return np.zeros_like(self.pos)
        heading = to_target / np.maximum(dist, 1e-9)[:, None]
        left = np.stack([-heading[:, 1], heading[:, 0]], axis=1)  # left of the heading
        lean = np.sum(miss * left, axis=1)
        # head-on (leaning less than 5 cm): the pedestrian's own side
        side = np.where(np.abs(lean) < 0.05, 1.0 if p.passing_side == "left" else -1.0,
                        np.sign(lean))
        # enough to move the rest of the way to reach by the time of the approach
        need = 2.0 * (reach - miss_dist) / np.maximum(when, 0.5) ** 2
        mag = np.where(evading, np.minimum(need, p.evade_max), 0.0)
        return left * (side * mag)[:, None]

    def _measure(self):
        """Pair vectors and distances, and the field's wall distances, at the current pose."""
        if len(self.specs) > 1:
            x, y = self.pos[:, 0], self.pos[:, 1]
            self._pair_dist = np.maximum(np.hypot(x[:, None] - x, y[:, None] - y), 1e-9)
        self._wall_dist, self._wall_normal = self.world.field.lookup(self.pos)

    def _exact_walls(self, rows):
        """Exact distance and away-vector to the nearest static surface for ``rows``."""
        world, pos = self.world, self.pos[rows]
        best = np.full(len(rows), np.inf)
        normal = np.tile([1.0, 0.0], (len(rows), 1))
        candidates = []
        if len(world.segments):
            candidates.append(nearest_on_segments(pos, world.segments)[:2])
        if len(world.circles):
            diff = pos[:, None, :] - world.circles[None, :, :2]
            dc = np.sqrt(diff[..., 0] ** 2 + diff[..., 1] ** 2)
            j = np.argmin(dc - world.circles[None, :, 2], axis=1)
            k = np.arange(len(rows))
            dj = np.maximum(dc[k, j], 1e-9)
            candidates.append((dj - world.circles[j, 2], diff[k, j] / dj[:, None]))
        if world.image is not None:
            candidates.append((world.image.clearance(pos, 1.0), world.field.lookup(pos)[1]))
        for d, nrm in candidates:
            closer = d < best
            best = np.where(closer, d, best)
            normal = np.where(closer[:, None], nrm, normal)
        return best, normal

    def _separate_pedestrians(self):
        """Push overlapping pedestrians apart, half the overlap each. True if any moved."""
        if len(self.specs) < 2:
            return False
        overlap = self._reach + 1e-6 - self._pair_dist
        if np.maximum.reduce(overlap, axis=None) <= 0:
            return False
        overlap = np.maximum(overlap, 0.0)
        push = 0.5 * self._pair_sum(overlap / self._pair_dist)
        # Coincident centres (pair distance clamped to 1e-9): apart along x instead, the
        # higher index to +x (deterministic).
        coincident = (self._pair_dist <= 1e-9) & (overlap > 0)
        if coincident.any():
            push[:, 0] += 0.5 * (overlap * coincident * self._order_sign).sum(axis=1)
        self.pos += push
        return True

    def _pair_sum(self, weight):
        """``(N, 2)``: for each pedestrian i, sum over j of ``weight[i, j] (pos_i - pos_j)``."""
        return self.pos * np.add.reduce(weight, axis=1)[:, None] - weight @ self.pos

    def _push_out_of_walls(self):
        """Move pedestrians that overlap a wall out along its normal. True if any moved."""
        near = self._wall_dist < self._wall_watch
        if not np.logical_or.reduce(near):  # (ndarray.any's wrapper costs more here)
            return False
        rows = np.flatnonzero(near)
        dist, normal = self._exact_walls(rows)
        deficit = self.radius[rows] + 1e-6 - dist
        inside = deficit > 0
        rows, deficit, normal = rows[inside], deficit[inside], normal[inside]
        if len(rows) == 0:
            return False
        self.pos[rows] += deficit[:, None] * normal
        # Keep only the velocity along the wall.
        into = np.sum(self.vel[rows] * normal, axis=1)
        self.vel[rows] -= np.minimum(into, 0.0)[:, None] * normal
        return True

    def _update_targets(self, dt, dist):
        """Next waypoint on arrival; a new wander target on arrival or after 5 s stuck.

        Returns True if any target changed."""
        self.slow_time += dt
        self.slow_time *= self._speed < 0.1
        if (np.minimum.reduce(dist) >= self.params.target_tolerance
                and np.maximum.reduce(self.slow_time) <= 5.0):
            return False  # (the usual case, in two cheap reductions)
        due = (dist < self.params.target_tolerance) | (self.slow_time > 5.0)
        for i in np.nonzero(due)[0]:
            spec = self.specs[i]
            self.slow_time[i] = 0.0
            if len(spec.waypoints):
                if dist[i] < self.params.target_tolerance:
                    self._advance_waypoint(i)
            else:
                self._new_wander_target(i)
        return True

    def _new_wander_target(self, i):
        point = self._sample_free(self.specs[i], self.radius[i], [])
        # No free target found: stand still until the next try.
        self.target[i] = self.pos[i] if point is None else point

    def _advance_waypoint(self, i):
        spec = self.specs[i]
        k = len(spec.waypoints)
        if k == 1:
            return
        j = self.waypoint_index[i] + self.direction[i]
        if spec.mode == "loop":
            j %= k
        elif j < 0 or j >= k:
            self.direction[i] *= -1
            j = self.waypoint_index[i] + self.direction[i]
        self.waypoint_index[i] = j
        self.target[i] = spec.waypoints[j]

    def _sample_free(self, spec, radius, placed, tries=500):
        """A random point with clearance for ``radius`` in the spec's area or wander disc.

        Points in ``placed`` are kept ``2 radius + 0.3`` m away. None if no try succeeds.
        """
        for _ in range(tries):
            if spec.area is not None:
                x0, y0, x1, y1 = spec.area
                point = np.array([self.rng.uniform(x0, x1), self.rng.uniform(y0, y1)])
            else:
                cx, cy, r = spec.wander
                angle, rad = self.rng.uniform(0, 2 * math.pi), r * math.sqrt(self.rng.uniform())
                point = np.array([cx + rad * math.cos(angle), cy + rad * math.sin(angle)])
            if not self.world.is_free_at(point[0], point[1], radius + 0.05):
                continue
            if all(np.hypot(*(point - q)) > 2 * radius + 0.3 for q in placed):
                return point
        return None
