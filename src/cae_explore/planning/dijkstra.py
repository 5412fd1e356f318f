"""The paper's "Dijkstra on a constructed map" baseline: plan on the full map, then follow.

The world's static geometry is rasterised (through its distance field) into a grid whose
cells closer than ``robot_radius + inflation`` to an obstacle are blocked; Dijkstra's
algorithm (scipy's csgraph, 8-connected) gives the path from start to goal. Steps closer
than ``preferred_clearance`` to an obstacle cost more (``clearance_weight``), so that the
path keeps to the middle of passages and swings wide round wall tips where there is room:
a path hugging the inflation edge led the robot to within 0.23 m of a maze's wall tip,
where the safety layer held it for good. With ``clearance_weight`` 0 it is the shortest
way. A follower then feeds the local controller a carrot ``lookahead`` metres along the
path. (A carrot pulled back to the farthest point in a clear straight line was tried and
not kept: among the TurtleBot3 world's pillars it came within the driver's goal tolerance
and the robot stopped.) It knows the map in
advance, so it is an upper bound on what mapless exploration can do, not a competitor.
It localises on that map as a robot with a map given does (amcl's job): each scan is
matched to the known map (:class:`~cae_explore.mapping.matching.ScanMatcher`), so its
odometry may drift as the explorer's does. The interface matches
:class:`~cae_explore.planning.explorer.Explorer` (``update``, ``finish``, ``distance``,
``store``, ``grid``, ``pose``, ``to_odom``), so the same runner drives it.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import dijkstra

from ..mapping import GridParams, MapBoundsError, OccupancyGrid
from ..mapping.matching import MatchParams, ScanMatcher
from ..frames import to_local, to_parent
from ..params import check_number
from ..robot import TURTLEBOT2
from .explorer import DONE, DRIVE, Decision
from .graph import clearance_cost, grid_graph, trace_path
from .store import CandidateStore


@dataclass(frozen=True)
class DijkstraParams:
    """Attributes (m): resolution of the planning grid, inflation beyond the robot radius,
    robot_radius, lookahead of the carrot, goal_tolerance (as the explorer's);
    preferred_clearance: m from an obstacle below which a step costs more, by up to
    ``1 + clearance_weight`` times at the inflation edge (both our choice: the middle of a
    1.2 m door, and a detour of a few cells to get there)."""

    resolution: float = 0.1
    inflation: float = 0.1
    robot_radius: float = TURTLEBOT2.radius
    lookahead: float = 0.8
    goal_tolerance: float = 1.0
    preferred_clearance: float = 0.6
    clearance_weight: float = 3.0

    def __post_init__(self):
        for name in ("resolution", "robot_radius", "lookahead", "goal_tolerance"):
            check_number(f"dijkstra.{name}", getattr(self, name), 0, 100, "m", low_open=True)
        check_number("dijkstra.inflation", self.inflation, 0, 10, "m")
        check_number("dijkstra.preferred_clearance", self.preferred_clearance, 0, 10, "m")
        check_number("dijkstra.clearance_weight", self.clearance_weight, 0, 100)


def shortest_path(world, start_xy, goal_xy, params=DijkstraParams()):
    """The collision-free path on the inflated map, ``(K, 2)`` world points, or None: the
    shortest one with ``params.clearance_weight`` 0, else one that keeps its preferred
    clearance where it can.

    Returns ``(path, length_m)`` (the path's own length); ``(None, inf)`` when the goal
    cannot be reached.
    """
    res = params.resolution
    x0, y0, x1, y1 = world.bounds
    nx, ny = int(math.ceil((x1 - x0) / res)) + 1, int(math.ceil((y1 - y0) / res)) + 1
    gx, gy = np.meshgrid(x0 + (np.arange(nx) + 0.5) * res, y0 + (np.arange(ny) + 0.5) * res)
    centres = np.stack([gx.ravel(), gy.ravel()], axis=1)
    dist, _ = world.field.lookup(centres)
    edge = params.robot_radius + params.inflation + world.field.error
    free = dist > edge
    cost = clearance_cost(dist.reshape(ny, nx), edge, params.preferred_clearance,
                          params.clearance_weight)
    graph = grid_graph(free.reshape(ny, nx), res, cost)

    def cell(p):
        ix = int(np.clip((p[0] - x0) / res, 0, nx - 1))
        iy = int(np.clip((p[1] - y0) / res, 0, ny - 1))
        return iy * nx + ix

    s, g = cell(start_xy), cell(goal_xy)
    if not free.ravel()[s]:
        # Start cell inside the inflation (a tight spot): plan from the nearest free cell.
        near = np.flatnonzero(free.ravel())
        s = near[np.argmin(np.hypot(*(centres[near] - start_xy).T))]
    lengths, pred = dijkstra(graph, directed=False, indices=s, return_predecessors=True)
    if not math.isfinite(lengths[g]):
        return None, math.inf
    path = centres[trace_path(pred, s, g)]
    return path, float(np.hypot(*np.diff(path, axis=0).T).sum())


class DijkstraFollower:
    """Follows the planned path; the same interface as the explorer (for the runner)."""

    def __init__(self, world, start_pose, goal_xy_world, params=DijkstraParams(),
                 grid_params=GridParams(), matching=MatchParams()):
        self.params = params
        path, self.path_length = shortest_path(world, np.array(start_pose[:2]),
                                               np.array(goal_xy_world), params)
        self.path = None if path is None else to_local(start_pose, path)
        self.goal = to_local(start_pose, np.asarray(goal_xy_world, np.float64))
        self.store = CandidateStore()  # plans, generates no candidates
        self.grid = OccupancyGrid(grid_params)
        self.known = known_map(world, start_pose, grid_params)
        self.matcher = ScanMatcher(matching)
        self.pose = None  # map-frame (x, y, yaw) at the last update
        self.state, self.outcome, self.waypoint = DRIVE, None, None
        self.trajectory, self.distance, self._progress = [], 0.0, 0
        self.blacklist = []
        self.recoveries = []  # (no stall watch: it follows a path planned on the true map)

    def stall_report(self, time):
        """As the explorer's; not measured (NaN times)."""
        return math.nan, math.nan, 0, "", ""

    def update(self, time, odom_pose, beams):
        if self.state == DONE:
            return Decision(DONE, outcome=self.outcome)
        pose = self.pose = self.matcher.match(odom_pose, beams.points(), self.known, time)
        robot = np.array(pose[:2])
        if self.trajectory:  # (along the matched poses, on the known map: no drift in it)
            self.distance += float(np.hypot(*(robot - self.trajectory[-1][1:])))
        self.trajectory.append((time, robot[0], robot[1]))
        try:
            self.grid.update(pose, beams.points(), beams.angle[beams.open], laser_xy=beams.origin,
                             open_range=beams.range_max)
        except MapBoundsError:
            return self.finish("map_limit")
        if self.path is None:
            return self.finish("unreachable")
        if np.hypot(*(self.goal - robot)) <= self.params.goal_tolerance:
            return self.finish("reached")
        # Carrot: the first path point lookahead beyond the closest one (never going back).
        window = self.path[self._progress:self._progress + 200]
        nearest = self._progress + int(np.argmin(np.hypot(*(window - robot).T)))
        self._progress = nearest
        ahead = np.hypot(*(self.path[nearest:] - robot).T)
        beyond = np.nonzero(ahead >= self.params.lookahead)[0]
        target = self.path[nearest + beyond[0]] if len(beyond) else self.path[-1]
        self.waypoint = target
        return Decision(DRIVE, waypoint=target.copy())

    def to_odom(self, xy):
        """Map-frame points (m) in the odom frame (see Explorer.to_odom)."""
        return to_local(self.matcher.correction, xy)

    def finish(self, outcome):
        self.state, self.outcome = DONE, outcome
        return Decision(DONE, outcome=outcome)


def known_map(world, start_pose, grid_params=GridParams()):
    """The world's walls as an :class:`OccupancyGrid` in the frame of ``start_pose`` (the
    map frame the follower localises in): a cell is occupied when a surface passes
    through it (the distance field reads 0 there)."""
    x0, y0, x1, y1 = world.bounds
    corners = to_local(start_pose, np.array([[x0, y0], [x0, y1], [x1, y0], [x1, y1]]))
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    grid = OccupancyGrid(grid_params, origin=tuple(lo), size=tuple(hi - lo))
    res = grid.resolution
    h, w = grid.logodds.shape
    gx, gy = np.meshgrid(lo[0] + (np.arange(w) + 0.5) * res, lo[1] + (np.arange(h) + 0.5) * res)
    centres = to_parent(start_pose, np.stack([gx.ravel(), gy.ravel()], axis=1))
    dist, away = world.field.lookup(centres)
    occupied = (dist <= 0.5 * res).reshape(h, w)
    grid.logodds[occupied] = grid_params.occupied_logodds
    grid.observed[occupied] = True
    # Where in each cell the wall lies (for the follower's scan matching): its centre
    # moved onto the surface. Cell centres alone are up to half a cell off a wall, the
    # same way along it, and slid the matched pose along the maze's corridors.
    surface = to_local(start_pose, centres - dist[:, None] * away).reshape(h, w, 2)
    grid.hit_sum[occupied] = surface[occupied]
    grid.hit_count[occupied] = 1.0
    return grid
