"""Choosing the next local goal among the open candidates: lowest heuristic cost wins.

Two heuristics:

* ``cae`` (ours, the default): ``d(c, goal) + w_robot d(robot, c)
  - w_unknown x (unknown fraction of the map round c) + penalties`` where the penalties
  grow near visited candidates and near failed ones / blacklisted areas (Gaussian bumps).
  It prefers candidates that lead toward the goal, are near, open onto unexplored space,
  and do not send the robot back where it was. With ``distance = "map"`` d(c, goal) is the
  shortest path over the built map, unknown space passable (:mod:`.geodesic`), so a
  candidate behind a wall seen so far, or at the mouth of a dead end, costs what the way
  round costs; ``"straight"``: a straight line. With ``robot_distance = "map"``
  d(robot, c) is measured over the map as well (a second Dijkstra, from the robot): a
  candidate made through a gap stays in the store after the robot has driven on, and by
  a straight line one behind a row of parked cars had looked 10 m away when the way round
  was 14 m; the robot turned toward the cars and dithered for 20 s. Over the car park's
  seeds 0-14 the mean distance fell from 84.3 m to 77.4 m; the corridor's and the
  cafeteria's seeds 0-4 and the suite's reachable pairs drove the same.
* ``gdae``: GDAE / IDLE's published form,
  ``tanh(exp((d_rc/l1)^2) / exp((l2/l1)^2)) l2 + d_cg + min(50, exp(mean map value))``
  over a 15 x 15 cell window, with map values unknown 0, free 1, obstacle 5.

All weights are our choice unless said (GDAE's l1 = 5 m, l2 = 10 m).
"""
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..params import check_choice, check_number
from .geodesic import map_distances
from .store import FAILED, VISITED


@dataclass(frozen=True)
class SelectionParams:
    """Attributes:
        heuristic: ``cae`` or ``gdae``.
        w_robot: weight of the robot-candidate distance (cae). 1: with both distances
            over the map, a candidate costs the length of the way through it (our choice;
            over the car park's seeds 0-14, 74.7 m at 1 against 79.6 m at 0.5, the way
            to the goal room crossing the rows of cars earlier).
        w_unknown: bonus (m) for a window round the candidate that is all unknown (cae).
        window: half-width of the map window round a candidate, m.
        visited_penalty, failed_penalty: height of the bump at a visited / failed place, m.
        penalty_sigma: width of the bumps, m.
        l1, l2: GDAE's distance scales, m.
        switch_ratio: a new candidate replaces the current waypoint only if its cost is
            below switch_ratio x the current one (hysteresis), (0, 1].
        distance: ``map`` or ``straight``, how cae measures d(c, goal).
        robot_distance: ``map`` or ``straight``, how cae measures d(robot, c) (our
            choice, see above).
        map_cell: planning cell of the map distances, m.
        map_clearance: cells nearer an obstacle than this are not passable, m (the robot
            radius 0.177 plus 0.08, as the frontier planner's).
        unreachable_cost: added (m) to the straight d(c, goal) of a candidate from which no
            path over the map reaches the goal.
    """

    heuristic: str = "cae"
    w_robot: float = 1.0
    w_unknown: float = 3.0
    window: float = 1.5
    visited_penalty: float = 4.0
    failed_penalty: float = 30.0
    penalty_sigma: float = 1.5
    l1: float = 5.0
    l2: float = 10.0
    switch_ratio: float = 0.8
    distance: str = "map"
    robot_distance: str = "map"
    map_cell: float = 0.2
    map_clearance: float = 0.257
    unreachable_cost: float = 100.0

    def __post_init__(self):
        check_choice("selection.heuristic", self.heuristic, {"cae", "gdae"})
        check_choice("selection.distance", self.distance, {"map", "straight"})
        check_choice("selection.robot_distance", self.robot_distance, {"map", "straight"})
        check_number("selection.map_cell", self.map_cell, 0.01, 5, "m")
        check_number("selection.map_clearance", self.map_clearance, 0, 5, "m")
        check_number("selection.unreachable_cost", self.unreachable_cost, 0, 1e6, "m")
        for name in ("w_robot", "w_unknown", "visited_penalty", "failed_penalty"):
            check_number(f"selection.{name}", getattr(self, name), 0, 1000)
        for name in ("window", "penalty_sigma", "l1", "l2"):
            check_number(f"selection.{name}", getattr(self, name), 0, 1000, "m", low_open=True)
        check_number("selection.switch_ratio", self.switch_ratio, 0, 1, low_open=True)


class Ranking(NamedTuple):
    """The costs of local goals and what they are made of, for the stall watch.

    Attributes:
        costs: ``(K,)`` heuristic costs, m.
        near: ``(K,)`` the part of each cost that the robot's distance to the goal makes,
            m (what driving toward any of them lowers).
        to_goal: the robot's distance to the goal, m: over the map where the heuristic
            measures over it (the same Dijkstra), else straight.
    """

    costs: np.ndarray
    near: np.ndarray
    to_goal: float


def candidate_costs(params, store, indices, robot_xy, goal_xy, grid, blacklist=(),
                    detail=False):
    """Heuristic cost of the candidates ``indices`` of ``store`` (lower is better).

    Args:
        robot_xy, goal_xy: map-frame positions, m.
        grid: :class:`~cae_explore.mapping.OccupancyGrid` (map frame) or None.
        blacklist: ``[(x, y, radius), ...]`` areas given up on.
        detail: return a :class:`Ranking` instead.
    Returns:
        ``(len(indices),)`` float costs, m.
    """
    return point_costs(params, store.xy[indices], store, robot_xy, goal_xy, grid, blacklist,
                       detail)


def point_costs(params, xy, store, robot_xy, goal_xy, grid, blacklist=(), detail=False):
    """The heuristic cost of local goals at ``xy`` ``(K, 2)`` (map frame, m), stored or
    not (a frontier's, to weigh against the candidates'), ``store`` giving the visited
    and failed places; the rest as :func:`candidate_costs`. Returns ``(K,)`` m, or with
    ``detail`` a :class:`Ranking`."""
    c = np.asarray(xy, np.float64).reshape(-1, 2)
    to_goal = float(np.hypot(*(np.asarray(goal_xy) - robot_xy)))
    if len(c) == 0:  # nothing open (the status and candidate topics ask anyway)
        return Ranking(np.zeros(0), np.zeros(0), to_goal) if detail else np.zeros(0)
    d_rc = np.hypot(*(c - robot_xy).T)
    d_cg = np.hypot(*(c - goal_xy).T)
    if params.heuristic == "gdae":
        l1, l2 = params.l1, params.l2
        near = np.tanh(np.exp((d_rc / l1) ** 2) / math.exp((l2 / l1) ** 2)) * l2
        info = np.minimum(50.0, np.exp(_window_values(grid, c, 7, gdae=True)))
        cost = near + d_cg + info
        return Ranking(cost, near, to_goal) if detail else cost
    if params.distance == "map" and grid is not None:
        # (The robot's own distance from the same Dijkstra, when asked; the robot's
        # distances from a second source on the same raster.)
        asked = np.vstack([c, np.reshape(robot_xy, (1, 2))]) if detail else c
        sources = [goal_xy, robot_xy] if params.robot_distance == "map" else [goal_xy]
        over_map = map_distances(grid, sources, asked, params.map_cell, params.map_clearance)
        if detail:
            over_map, to_goal = over_map[:, :-1], float(over_map[0, -1])
        d_cg = np.where(np.isfinite(over_map[0]), over_map[0], d_cg + params.unreachable_cost)
        if params.robot_distance == "map":  # (one cut off is costed goal-side)
            d_rc = np.where(np.isfinite(over_map[1]), over_map[1], d_rc)
    near = params.w_robot * d_rc
    cost = d_cg + near
    if grid is not None:
        half = max(1, int(round(params.window / grid.resolution)))
        cost -= params.w_unknown * _window_values(grid, c, half, gdae=False)
    for state, height in ((VISITED, params.visited_penalty), (FAILED, params.failed_penalty)):
        places = store.xy[store.state == state]
        if len(places):
            d2 = ((c[:, None, :] - places[None, :, :]) ** 2).sum(axis=2)
            cost += height * np.exp(-d2 / (2 * params.penalty_sigma ** 2)).max(axis=1)
    for x, y, radius in blacklist:
        inside = np.hypot(c[:, 0] - x, c[:, 1] - y) < radius
        cost += np.where(inside, params.failed_penalty * 3, 0.0)
    return Ranking(cost, near, to_goal) if detail else cost


def _window_values(grid, xy, half, gdae):
    """Per point: GDAE's mean map value, or (cae) the unknown fraction, over a window."""
    if grid is None:
        return np.zeros(len(xy))
    data = grid.to_msg_data()
    h, w = data.shape
    idx = np.floor((xy - grid.origin) / grid.resolution).astype(np.int64)
    offs = np.arange(-half, half + 1)
    ix = idx[:, 0, None, None] + offs[None, None, :]
    iy = idx[:, 1, None, None] + offs[None, :, None]
    ix, iy = np.broadcast_arrays(ix, iy)
    inside = (ix >= 0) & (ix < w) & (iy >= 0) & (iy < h)
    vals = np.full(ix.shape, -1, np.int16)
    vals[inside] = data[iy[inside], ix[inside]]
    if gdae:
        mapped = np.where(vals == -1, 0.0, np.where(vals == 100, 5.0, 1.0))
        return mapped.reshape(len(xy), -1).mean(axis=1)
    return (vals == -1).reshape(len(xy), -1).mean(axis=1)
