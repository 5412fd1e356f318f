"""The explorer's last resort: a path over the built map to its best reachable frontier.

Scan candidates see only what one scan shows; round a corner, or after every stored
candidate has been visited, the built map may still hold places where known free space
meets unknown space (frontiers). Before the explorer declares the goal unreachable it
plans to one of them (our choice; the paper's Algorithm 2 is lost, and explore_lite works
from frontiers alone):

1. The map is pooled to ``resolution`` cells: a cell is occupied if any of its map cells
   is, unknown if all are, free otherwise; free cells closer than ``robot_radius +
   inflation`` to an occupied cell are not traversable.
2. Frontier cells are traversable cells with an unknown 4-neighbour, in an unknown patch
   (4-connected) of at least ``min_pocket_area`` or holding the goal.
3. Dijkstra from the robot's cell over traversable cells (8-connected; a step nearer
   than ``preferred_clearance`` to an occupied cell costs more, so that paths keep to the
   middle of doors and off wall tips); among the reachable frontier cells farther than
   ``min_distance`` from the robot and from every excluded point, the one with the
   least ``path length + goal_weight x distance to the goal`` is chosen, the distance
   measured over the built map, unknown cells passable, as the selection heuristic's
   (:mod:`.geodesic`; ``goal_distance``).
4. With ``through_vacated`` and no frontier reachable, the plan is made once more with
   occupied cells that were free at an earlier scan taken as free: in a building full of
   people those are mostly people seen standing in a passage, or the trace of one walking
   along the laser's line of sight (where they left is hidden behind them). A path
   through a real obstacle is given up on by the stall check and excluded; and when for
   ``vacated_give_up`` s every plan has led only through such cells, the explorer ends
   ``unreachable`` (round a sealed room, rays grazing its thin walls had marked wall
   cells free once, and paths through them kept the robot circling to the time limit).

All in the grid's (odom) frame, m.
"""
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt, label
from scipy.sparse.csgraph import dijkstra

from ..params import check_bool, check_choice, check_int, check_number
from ..robot import TURTLEBOT2
from ..sim.geometry import nearest_on_segments
from .geodesic import distances_to_goal
from .graph import cell_centres, clearance_cost, grid_graph, pool_blocks, trace_path


@dataclass(frozen=True)
class FrontierParams:
    """Attributes (m unless said):
        resolution: planning cell (the map is pooled to it).
        robot_radius, inflation: free cells this near an occupied one are not traversable.
        goal_weight: weight of a frontier's distance to the goal in its cost.
        goal_distance: ``map`` (over the built map, unknown cells passable, walls seen
            so far in the way, at this resolution and clearance) or ``straight``. By a
            straight line the unknown patches along the near side of the goal room's
            wall had looked 3 m from the goal in the car park, and the robot followed
            them along the wall, away from the room's door (our choice).
        min_pocket_area: m^2; an unknown patch smaller than this that does not hold the
            goal makes no frontier: the inside of a box, whose outline a grazing ray
            opens for a scan now and then. In a sealed room the robot had driven to
            and fro for 35 s by a box whose inside came and went as a frontier (our
            choice).
        min_distance: frontiers nearer the robot than this are not chosen.
        exclusion_radius: frontiers this near an excluded point are not chosen.
        lookahead: the waypoint is this far along the path (the carrot the controller
            drives to), or nearer where the straight way there would pass an occupied
            cell within robot_radius (round a wall's tip).
        carrot_min: a carrot nearer the robot than this is moved on along the path to a
            point at least this far, clear way or not: the policy driver stops within
            0.3 m of its local goal (``policy.goal_tolerance``), and a robot pressed
            against a maze's wall tip with its carrot 0.29 m away stood for 40 s, until
            the frontier was given up on. Our choice.
        replan_period: s between plans while following a path.
        stall_distance, stall_time (s): a frontier is given up on when the robot has not
            moved stall_distance in stall_time while following the path to it.
        through_vacated: bool; plan through once-free occupied cells when nothing else
            is reachable (step 4).
        give_up_after: s; the run ends ``unreachable`` only when every plan for this long
            (one each replan_period, turning on the spot between them) found no frontier.
            People standing in a passage mark it occupied until the robot sees them leave;
            the corridor's bypass pedestrian takes 11 s a leg. Our choice.
        vacated_give_up: s; the run also ends ``unreachable`` when for this long every
            plan found a frontier only through once-free occupied cells (step 4). People
            leave a doorway within it; walls do not. Our choice.
        preferred_clearance, clearance_weight: a step nearer than preferred_clearance
            to an occupied cell costs more, by up to ``1 + clearance_weight`` times at the
            traversable cells' edge (:func:`~.graph.clearance_cost`), so that a path keeps
            to the middle of a door: one hugging the inflation edge had pressed the robot
            against a maze's wall tip until the frontier was given up on. Our choice:
            the Dijkstra baseline's 0.6 m and 3 (on the true map) sent the paths round
            the TurtleBot3 world's pillars instead of between them, 4x slower.
        attempts: before ``unreachable``, a frontier given up on (stalled or overdue)
            fewer than this many times is tried again even without progress since the
            last retry (people in a corridor had made the robot give up twice on the
            only way on, and the goal was declared unreachable with it open). Our choice.
    """

    resolution: float = 0.2
    robot_radius: float = TURTLEBOT2.radius
    inflation: float = 0.08
    goal_weight: float = 1.0
    goal_distance: str = "map"
    min_pocket_area: float = 1.0
    min_distance: float = 1.0
    exclusion_radius: float = 1.5
    lookahead: float = 1.2
    carrot_min: float = 0.5
    replan_period: float = 2.0
    stall_distance: float = 0.3
    stall_time: float = 10.0
    give_up_after: float = 20.0
    through_vacated: bool = True
    vacated_give_up: float = 60.0
    preferred_clearance: float = 0.45
    clearance_weight: float = 1.0
    attempts: int = 3

    def __post_init__(self):
        check_bool("frontier.through_vacated", self.through_vacated)
        check_choice("frontier.goal_distance", self.goal_distance, {"map", "straight"})
        check_int("frontier.attempts", self.attempts, 1, 100)
        for name in ("resolution", "robot_radius", "lookahead", "replan_period",
                     "stall_distance", "stall_time"):
            check_number(f"frontier.{name}", getattr(self, name), 0, 100, low_open=True)
        for name in ("inflation", "goal_weight", "min_distance", "exclusion_radius",
                     "give_up_after", "vacated_give_up", "carrot_min",
                     "preferred_clearance", "clearance_weight", "min_pocket_area"):
            check_number(f"frontier.{name}", getattr(self, name), 0, 100)


def plan_to_frontier(grid, robot_xy, goal_xy, params=FrontierParams(), excluded=()):
    """The path ``(K, 2)`` (first point at the robot, last at the frontier), or None."""
    return plan_to_frontier_through(grid, robot_xy, goal_xy, params, excluded)[0]


def plan_to_frontier_through(grid, robot_xy, goal_xy, params=FrontierParams(), excluded=()):
    """``(path, vacated)``: :func:`plan_to_frontier`'s path, and whether it leads through
    once-free occupied cells (step 4)."""
    data = grid.to_msg_data()
    path = _plan(data, grid, robot_xy, goal_xy, params, excluded)
    if path is None and params.through_vacated:
        vacated = (data == 100) & grid.was_free
        if vacated.any():
            path = _plan(np.where(vacated, np.int8(0), data), grid, robot_xy, goal_xy, params,
                         excluded)
            return path, path is not None
    return path, False


def plan_to_goal(grid, robot_xy, goal_xy, params=FrontierParams(), within=1.0):
    """The path ``(K, 2)`` over the built map's known free cells (traversable as for the
    frontier plans) from the robot to the reachable cell nearest the goal within
    ``within`` m of it (m, map frame), or None."""
    cells = _traversable(grid.to_msg_data(), grid, params)
    if cells is None:
        return None
    traversable, unknown, centres, res, cost = cells
    start = _nearest_traversable(traversable, centres, robot_xy)
    if start is None:
        return None
    gap = np.hypot(*(centres - goal_xy).T)
    near = np.flatnonzero(traversable.ravel() & (gap <= within))
    if len(near) == 0:
        return None
    lengths, pred = dijkstra(grid_graph(traversable, res, cost), directed=False, indices=start,
                             return_predecessors=True)
    near = near[np.isfinite(lengths[near])]
    if len(near) == 0:
        return None
    return centres[trace_path(pred, start, near[int(np.argmin(gap[near]))])]


def _traversable(data, grid, params):
    """``(traversable, unknown, centres, res, cost)`` of the pooled map (planning cells
    ``(ny, nx)`` bool each, their centres ``(ny * nx, 2)`` m, the cell m, and the cells'
    step costs for :func:`~.graph.grid_graph`, None for all 1), or None for an empty map:
    free cells farther than ``robot_radius + inflation`` from an occupied one."""
    cells = pool_blocks(data, max(1, int(round(params.resolution / grid.resolution))))
    if cells is None:
        return None
    occupied, unknown, res = cells[0], cells[1], grid.resolution * cells[2]
    ny, nx = occupied.shape
    free = ~occupied & ~unknown
    clearance = distance_transform_edt(~occupied) * res
    edge = params.robot_radius + params.inflation
    traversable = free & (clearance > edge)
    cost = clearance_cost(clearance, edge, params.preferred_clearance, params.clearance_weight)
    return traversable, unknown, cell_centres(grid.origin, res, ny, nx), res, cost


def _plan(data, grid, robot_xy, goal_xy, params, excluded):
    """Steps 1-3 on the OccupancyGrid-style ``data`` ``(H, W)`` laid out as ``grid``."""
    cells = _traversable(data, grid, params)
    if cells is None:
        return None
    traversable, unknown, centres, res, cost = cells
    frontier = traversable & _touches(_without_pockets(unknown, res, grid.origin, goal_xy,
                                                       params.min_pocket_area))
    start = _nearest_traversable(traversable, centres, robot_xy)
    if start is None or not frontier.any():
        return None
    lengths, pred = dijkstra(grid_graph(traversable, res, cost), directed=False, indices=start,
                             return_predecessors=True)
    options = np.flatnonzero(frontier.ravel() & np.isfinite(lengths))
    if len(options) == 0:
        return None
    xy = centres[options]
    keep = np.hypot(*(xy - robot_xy).T) >= params.min_distance
    for point in excluded:
        keep &= np.hypot(*(xy - point).T) >= params.exclusion_radius
    if not keep.any():
        return None
    options, xy = options[keep], xy[keep]
    to_goal = np.hypot(*(xy - goal_xy).T)
    if params.goal_distance == "map":
        over_map = distances_to_goal(grid, goal_xy, xy, params.resolution,
                                     params.robot_radius + params.inflation)
        # Those the map cuts off from the goal last, by their straight distance among
        # themselves (all cut off, a sealed goal: as by a straight line).
        to_goal = np.where(np.isfinite(over_map), over_map, to_goal + 1e3)
    cost = lengths[options] + params.goal_weight * to_goal
    target = options[int(np.argmin(cost))]
    return centres[trace_path(pred, start, target)]


def carrot(path, robot_xy, lookahead, grid=None, clearance=0.0, least=0.0):
    """The point ``lookahead`` m along ``path`` past its point nearest the robot; with
    ``grid`` (an :class:`~cae_explore.mapping.OccupancyGrid`), the farthest path point up
    to there whose straight way from the robot keeps ``clearance`` m from every occupied
    cell (else the next path point). Round a wall's tip the point 1.2 m on lies behind
    the tip: a controller heading straight at it drove into the tip and stalled there.
    A robot already nearer an occupied cell than ``clearance`` (pressed against a tip)
    keeps its own distance instead: with the full clearance no way from it was clear,
    the carrot stayed a path cell ahead, and the policy stood before it (a maze's robot
    for 40 s, until the frontier was given up on). A carrot nearer than ``least`` m is
    the first path point on at least that far from the robot (the path's end if none)."""
    nearest = int(np.argmin(np.hypot(*(path - robot_xy).T)))
    steps = np.hypot(*np.diff(path[nearest:], axis=0).T)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    last = min(nearest + int(np.searchsorted(along, lookahead)), len(path) - 1)
    if grid is not None:
        walls = _occupied_near(grid, np.vstack([robot_xy, path[nearest:last + 1]]), clearance)
        if len(walls):
            own = float(np.sqrt(np.min(np.sum((walls - robot_xy) ** 2, axis=1))))
            clearance = min(clearance, own - 0.01)  # (a centimetre: not its very start)
        chosen = min(nearest + 1, len(path) - 1)
        for k in range(last, nearest + 1, -1):
            if _clear_way(grid, robot_xy, path[k], clearance, walls):
                chosen = k
                break
        last = chosen
    if np.hypot(*(path[last] - robot_xy)) < least:
        far = np.flatnonzero(np.hypot(*(path[last:] - robot_xy).T) >= least)
        last = last + int(far[0]) if len(far) else len(path) - 1
    return path[last].copy()


def _clear_way(grid, start, end, clearance, walls=None):
    """Whether the segment ``start`` -> ``end`` (m) keeps ``clearance`` m from the centres
    of the grid's occupied cells (``walls``: those near it, :func:`_occupied_near`, if
    already gathered)."""
    if walls is None:
        walls = _occupied_near(grid, np.array([start, end], np.float64), clearance)
    if len(walls) == 0:
        return True
    way = np.array([[start[0], start[1], end[0], end[1]]], np.float64)
    return bool(nearest_on_segments(walls, way)[0].min() > clearance)


def _occupied_near(grid, points, margin):
    """``(M, 2)`` centres (m) of the grid's occupied cells in the box round ``points``
    ``(K, 2)`` grown by ``margin`` m and a cell: every cell within ``margin`` of a segment
    between two of the points."""
    res = grid.resolution
    lo = np.floor((points.min(axis=0) - margin - res - grid.origin) / res).astype(int)
    hi = np.ceil((points.max(axis=0) + margin + res - grid.origin) / res).astype(int)
    h, w = grid.logodds.shape
    x0, y0 = max(lo[0], 0), max(lo[1], 0)
    x1, y1 = min(hi[0], w), min(hi[1], h)
    if x0 >= x1 or y0 >= y1:
        return np.zeros((0, 2))
    iy, ix = np.nonzero(grid.logodds[y0:y1, x0:x1] >= grid.params.occupied_logodds)
    return grid.origin + (np.column_stack([ix + x0, iy + y0]) + 0.5) * res


def _without_pockets(unknown, res, origin, goal_xy, min_area):
    """``unknown`` ``(ny, nx)`` without its 4-connected patches smaller than ``min_area``
    m^2, except the one holding the goal (m, the grid's frame)."""
    if min_area <= 0.0 or not unknown.any():
        return unknown
    labels, count = label(unknown)
    sizes = np.bincount(labels.ravel(), minlength=count + 1) * res * res
    keep = sizes >= min_area
    keep[0] = False  # (the known cells)
    gx, gy = np.floor((np.asarray(goal_xy) - origin) / res).astype(int)
    if 0 <= gy < unknown.shape[0] and 0 <= gx < unknown.shape[1]:
        keep[labels[gy, gx]] = labels[gy, gx] > 0
    return keep[labels]


def _touches(mask):
    """Cells with a 4-neighbour in ``mask``."""
    out = np.zeros_like(mask)
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def _nearest_traversable(traversable, centres, robot_xy, reach=2.0):
    """Node of the traversable cell nearest the robot within ``reach`` m, or None."""
    nodes = np.flatnonzero(traversable.ravel())
    if len(nodes) == 0:
        return None
    d = np.hypot(*(centres[nodes] - robot_xy).T)
    k = int(np.argmin(d))
    return int(nodes[k]) if d[k] <= reach else None
