"""The simulator: a world, a differential-drive robot with a laser, and pedestrians.

``reset(seed)`` then ``step(v, w, dt)``; each call returns a :class:`StepResult` with the
scan, odometry, ground truth, any collision and the pedestrians. Everything random draws
from one ``numpy.random.Generator`` seeded at reset, so the same seed gives the same run.
"""
import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..frames import to_parent
from ..errors import ParameterError, WorldError
from ..params import check_int, check_number
from .geometry import CastScene, cast, nearest_segment, points_in_polygons
from .generator import generate_layout
from .laser import LaserParams, finish_scan
from .pedestrians import Crowd, SocialForceParams
from .robot import RobotParams, integrate_arc, limit_velocity, odometry_twist, wrap_angle


@dataclass
class Scan:
    """One laser scan, field for field a ``sensor_msgs/LaserScan`` (SI units, rad)."""

    stamp: float
    angle_min: float
    angle_max: float
    angle_increment: float
    time_increment: float
    scan_time: float
    range_min: float
    range_max: float
    ranges: np.ndarray  # (beams,) float32


@dataclass
class Pose2D:
    """A planar pose and twist: x, y (m), yaw (rad), v (m/s, forward), w (rad/s)."""

    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0


@dataclass
class Collision:
    """What the robot touched.

    ``kind`` is ``wall`` (a wall segment), ``polygon`` (a polygon or box), ``circle``,
    ``map`` (an occupied cell of the world's image) or ``pedestrian``; ``index`` numbers
    the thing within its kind in the world's order (-1 for map cells); ``clearance`` is the
    distance from the robot's centre to it, m.
    """

    kind: str
    index: int
    clearance: float


@dataclass
class StepResult:
    """What one step returns. ``pedestrians`` is ``(N, 5)``: x, y, vx, vy, radius."""

    time: float
    scan: Optional[Scan]
    odom: Pose2D
    ground_truth: Pose2D
    collision: Optional[Collision]
    pedestrians: np.ndarray
    goal: Optional[tuple]


class Simulator:
    """Steps one robot through a :class:`~cae_explore.sim.world.World`.

    Args:
        world: the world.
        robot: :class:`RobotParams`; default: TurtleBot2, with the world's ``robot`` overrides.
        laser: :class:`LaserParams`; default: the one the world names.
        pedestrians_react: override every pedestrian's ``reacts_to_robot`` (None keeps them).
        social_force: :class:`SocialForceParams`.
    """

    def __init__(self, world, robot=None, laser=None, pedestrians_react=None,
                 social_force=SocialForceParams()):
        self.base_world = world
        self.robot = robot if robot is not None else RobotParams(**world.robot)
        self.laser = laser if laser is not None else world.laser
        if not isinstance(self.laser, LaserParams) or not isinstance(self.robot, RobotParams):
            raise ParameterError("robot and laser must be RobotParams and LaserParams")
        self.pedestrians_react = pedestrians_react
        self.social_force = social_force
        self.world = world
        self._rng = None
        self.time = 0.0
        self._angles = self.laser.beam_angles
        self._cos_angles, self._sin_angles = np.cos(self._angles), np.sin(self._angles)
        self._n_wall_segments = len(world.segments) - len(world.polygon_edges)

    # ----------------------------------------------------------------- public API

    def reset(self, seed=None, start=None, goal=None):
        """Start a new run. ``start`` ``(x, y, yaw)`` and ``goal`` ``(x, y)`` override the
        world's. Training worlds (with a generator) get a new layout from the seed
        (None or a whole number >= 0, as numpy takes it)."""
        if seed is not None:
            check_int("sim.seed", seed, 0)
        self._rng = np.random.default_rng(seed)
        world = self.base_world
        if world.generator is not None:
            world = generate_layout(world, self._rng, self.robot.radius)
        self.world = world
        self._n_wall_segments = len(world.segments) - len(world.polygon_edges)
        # Everything straight the laser can see: walls, polygon edges, map cell boundaries.
        image_segments = world.image.segments if world.image is not None else np.zeros((0, 4))
        self._laser_segments = np.vstack([world.segments, image_segments])
        self._one_sided = np.zeros(len(self._laser_segments), bool)
        self._one_sided[self._n_wall_segments:len(world.segments)] = True
        start = start if start is not None else world.start
        if start is None:
            raise WorldError(world.path, "start", "the world has no start pose: pass one")
        start = tuple(float(v) for v in start) + ((0.0,) if len(start) == 2 else ())
        self.goal = tuple(goal) if goal is not None else world.goal
        if self._static_contact(start[0], start[1]) is not None:
            raise WorldError(world.path, "start", f"the robot (radius {self.robot.radius:g} m) at "
                             f"({start[0]:g}, {start[1]:g}) overlaps a wall or obstacle")
        self.time = 0.0
        self.pose = [start[0], start[1], wrap_angle(start[2])]
        self.start_pose = tuple(self.pose)  # where odometry (and the map frame) starts
        self.twist = [0.0, 0.0]
        self.odom_pose = [0.0, 0.0, 0.0]
        self.odom_twist = [0.0, 0.0]
        self.crowd = Crowd(world, world.pedestrians, self._rng,
                           avoid_points=[start[:2]], params=self.social_force,
                           reacts_override=self.pedestrians_react)
        circles = np.vstack([world.circles, np.hstack([self.crowd.pos, self.crowd.radius[:, None]])])
        self._laser_scene = CastScene(self._laser_segments, circles, self._one_sided)
        return self._result(scan=True, collision=None)

    def step(self, v, w, dt=0.1, scan=True):
        """Command (v m/s, w rad/s) for ``dt`` s; returns the new :class:`StepResult`.

        The command is held for dt, limited by the robot's speed and acceleration limits.
        Motion is sub-stepped so the robot moves at most a quarter of its radius between
        collision checks. On contact the robot stops where it was (it does not enter the
        obstacle) and the collision is reported. ``scan=False`` skips the laser.
        """
        if self._rng is None:
            raise ParameterError("call reset() before step()")
        v = check_number("v", v, unit="m/s")
        w = check_number("w", w, unit="rad/s")
        dt = check_number("dt", dt, 0.0, 10.0, "s", low_open=True)
        if not (math.isfinite(v) and math.isfinite(w)):
            raise ParameterError(f"command must be finite, got v={v}, w={w}")
        r = self.robot
        # Sub-steps: at most half a radius of travel at full speed (no tunnelling through a
        # thin wall, which needs 2 radii), and no longer than the crowd's own step.
        reach = max(r.v_max, r.w_max * r.radius) * dt
        n_sub = max(int(math.ceil(reach / (r.radius / 2) - 1e-9)),
                    int(math.ceil(dt / self.social_force.max_substep - 1e-9)), 1)
        h = dt / n_sub
        collision = None
        for _ in range(n_sub):
            heading = self.pose[2]
            self.crowd.step(h, robot_xy=self.pose[:2], robot_radius=r.radius,
                            robot_velocity=(self.twist[0] * math.cos(heading),
                                            self.twist[0] * math.sin(heading)))
            clearance, nearest = self._pedestrian_clearance(*self.pose[:2])
            if clearance <= r.radius:  # a person walked into the robot
                collision = Collision("pedestrian", nearest, max(clearance, 0.0))
                self.twist = [0.0, 0.0]
                break
            vt, wt = limit_velocity(r, self.twist[0], self.twist[1], v, w, h)
            # The people stand still while the robot drives at most |vt| h along its arc:
            # only a person within that of touching needs checking on the way.
            moved_for, collision = self._drive(
                vt, wt, h, people_near=clearance - r.radius <= abs(vt) * h + 1e-9)
            vo, wo = odometry_twist(r, vt, wt, self._rng)
            self.odom_pose = list(integrate_arc(*self.odom_pose, vo, wo, moved_for))
            if collision is not None:
                # Stalled against it, as a real base: stops at the contact, wheels still.
                self.twist, self.odom_twist = [0.0, 0.0], [0.0, 0.0]
                break
            self.twist, self.odom_twist = [vt, wt], [vo, wo]
        self.time += dt
        return self._result(scan=scan, collision=collision)

    def _drive(self, v, w, h, people_near=True):
        """Drive (v, w) for h s, stopping just short of the first contact.

        Returns ``(time driven, Collision or None)``. On contact the time of first touch
        is found by bisection to 1/64 of the sub-step (under 1 mm at TurtleBot speeds).
        ``people_near=False`` (no person within reach of this drive) skips the people.
        """
        def contact(x, y):
            return self._static_contact(x, y, moving=True) or (
                self._pedestrian_contact(x, y) if people_near else None)

        x, y, yaw = integrate_arc(*self.pose, v, w, h)
        hit = contact(x, y)
        if hit is None:
            self.pose = [x, y, yaw]
            return h, None
        free_t, hit_t = 0.0, h
        for _ in range(6):
            mid = 0.5 * (free_t + hit_t)
            if contact(*integrate_arc(*self.pose, v, w, mid)[:2]) is None:
                free_t = mid
            else:
                hit_t = mid
        self.pose = list(integrate_arc(*self.pose, v, w, free_t))
        return free_t, hit

    def contact_at(self, x, y):
        """The :class:`Collision` a robot centred at (x, y) would be in now, or None.

        Contact means clearance <= the robot radius: touching counts.
        """
        return self._static_contact(x, y) or self._pedestrian_contact(x, y)

    def scan(self):
        """The laser scan from the current pose (exact geometry, then noise and limits)."""
        lp = self.laser
        yaw = self.pose[2]
        ox, oy = to_parent(self.pose, (lp.mount_x, lp.mount_y))
        ranges = self.true_ranges(ox, oy, yaw + lp.mount_yaw)
        ranges = finish_scan(ranges, lp, self._rng)
        return Scan(stamp=self.time, angle_min=lp.angle_min, angle_max=lp.angle_max,
                    angle_increment=lp.angle_increment, time_increment=0.0,
                    scan_time=1.0 / lp.rate_hz, range_min=lp.range_min,
                    range_max=lp.range_max, ranges=ranges)

    def true_ranges(self, ox, oy, laser_yaw):
        """Exact distance along every beam from (ox, oy), m; ``inf`` past range_max."""
        lp = self.laser
        c, s = math.cos(laser_yaw), math.sin(laser_yaw)
        cos_b = self._cos_angles * c - self._sin_angles * s  # beams rotated into the world
        sin_b = self._sin_angles * c + self._cos_angles * s
        first, increment = laser_yaw + self._angles[0], lp.angle_increment
        reverse = increment < 0
        if reverse:  # the casts want counter-clockwise order
            cos_b, sin_b = cos_b[::-1], sin_b[::-1]
            first, increment = laser_yaw + self._angles[-1], -increment
        # Static discs, then the pedestrians where they stand now.
        self._laser_scene.move_circles(len(self.world.circles), self.crowd.pos)
        ranges = cast(self._laser_scene, ox, oy, first, increment, cos_b, sin_b)
        return ranges[::-1] if reverse else ranges

    # ----------------------------------------------------------------- internals

    def _static_contact(self, x, y, moving=False):
        """The static thing a robot at (x, y) touches (clearance <= radius), or None.

        ``moving=True`` (a sub-step of a drive, which starts outside every solid and moves
        less than a radius) skips the test for a centre inside a polygon: the robot cannot
        get there without touching an edge first.
        """
        r = self.robot.radius
        world = self.world
        if world.field.distance_at(x, y) > r + world.field.error:
            return None  # plainly clear of everything static
        point = np.array([[x, y]])
        # (The box test with a hair of slack, so that rounding never drops a segment the
        # exact test would find touching.)
        d, i = nearest_segment(x, y, world.segment_list, world.segments_near(x, y, r + 1e-9))
        if d <= r:
            if i < self._n_wall_segments:
                return Collision("wall", i, d)
            owner = int(world.polygon_owner[i - self._n_wall_segments])
            return Collision("polygon", owner, d)
        if len(world.circles):
            d = np.hypot(world.circles[:, 0] - x, world.circles[:, 1] - y) - world.circles[:, 2]
            i = int(d.argmin())
            if d[i] <= r:
                return Collision("circle", i, float(max(d[i], 0.0)))
        if world.n_polygons and not moving:
            inside = points_in_polygons(point, world.polygon_edges, world.polygon_owner,
                                        world.n_polygons)
            if inside[0]:  # only reachable by a start pose or a teleport
                return Collision("polygon", -1, 0.0)
        if world.image is not None:
            d = world.image.clearance(point, r)[0]
            if d <= r:
                return Collision("map", -1, float(d))
        return None

    def _pedestrian_clearance(self, x, y):
        """``(clearance m, index)`` from (x, y) to the nearest person's edge; (inf, -1) if none."""
        if not len(self.crowd):
            return math.inf, -1
        d = np.hypot(self.crowd.pos[:, 0] - x, self.crowd.pos[:, 1] - y) - self.crowd.radius
        i = int(d.argmin())
        return float(d[i]), i

    def _pedestrian_contact(self, x, y):
        clearance, i = self._pedestrian_clearance(x, y)
        if clearance <= self.robot.radius:
            return Collision("pedestrian", i, max(clearance, 0.0))
        return None

    def _result(self, scan, collision):
        x, y, yaw = self.pose
        return StepResult(
            time=self.time,
            scan=self.scan() if scan else None,
            odom=Pose2D(*self.odom_pose, *self.odom_twist),
            ground_truth=Pose2D(x, y, yaw, *self.twist),
            collision=collision,
            pedestrians=self.crowd.states(),
            goal=self.goal,
        )
