"""Distances over the built map, for the selection heuristic: how far a candidate really is
from the goal once the walls seen so far are in the way.

A straight-line distance to the goal ranks a candidate at the mouth of a dead end, or on the
near side of a long wall, as well as one on the way round it. Here the map is pooled to
``cell`` blocks (occupied if any map cell is, unknown if all are); cells nearer than
``clearance`` to an occupied block are blocked, every other cell, unknown ones included,
is passable (optimistic: the unseen part of the building may be open). One Dijkstra from
the goal's cell (8-connected, scipy's csgraph) gives the distance of every candidate. The
raster is cut (or grown with unknown cells) to the box round its known cells, the goal
and every candidate. A point whose cell is blocked (a candidate next to a
wall, at this coarse cell) takes its least distance over the 3 x 3 cells round it; one no
path reaches gets ``inf``. All in the grid's (odom) frame, m. Our choice: the paper's
heuristic is lost.
"""
import numpy as np
from scipy.ndimage import distance_transform_edt
from scipy.sparse.csgraph import dijkstra

from .graph import grid_graph, pool_blocks


def distances_to_goal(grid, goal_xy, points_xy, cell, clearance):
    """Shortest-path distances from points to the goal over the built map.

    Args:
        grid: :class:`~cae_explore.mapping.OccupancyGrid`.
        goal_xy: ``(2,)`` m. points_xy: ``(P, 2)`` m, the candidates.
        cell: planning cell, m (the map is pooled to about this).
        clearance: blocks nearer than this to an occupied block are blocked, m.
    Returns:
        ``(P,)`` m; ``inf`` where no path reaches.
    """
    points = np.asarray(points_xy, np.float64).reshape(-1, 2)
    if len(points) == 0:
        return np.zeros(0)
    factor = max(1, int(round(cell / grid.resolution)))
    pooled = pool_blocks(grid.to_msg_data(), factor)
    res = grid.resolution * factor
    if pooled is None:
        occupied, known = np.zeros((1, 1), bool), np.zeros((1, 1), bool)
    else:
        occupied, known = pooled[0], ~pooled[1]
    occupied, origin = _window(occupied, known, grid.origin, res,
                               np.vstack([points, goal_xy]))
    ny, nx = occupied.shape
    passable = distance_transform_edt(~occupied) * res > clearance
    gx, gy = _cell(goal_xy, origin, res)
    passable[gy, gx] = True  # where the paths start, blocked or not (a goal by a wall)
    lengths = dijkstra(grid_graph(passable, res), directed=False, indices=gy * nx + gx)
    ix, iy = _cell(points, origin, res)
    best = np.full(len(points), np.inf)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            jx, jy = np.clip(ix + dx, 0, nx - 1), np.clip(iy + dy, 0, ny - 1)
            best = np.minimum(best, lengths[jy * nx + jx])
    return best


def _cell(xy, origin, res):
    """``(ix, iy)`` integer cell indices of points (``(2,)`` or ``(P, 2)``)."""
    idx = np.floor((np.asarray(xy, np.float64) - origin) / res).astype(np.int64)
    return idx[..., 0], idx[..., 1]


def _window(occupied, known, origin, res, points, margin=2):
    """The part of ``occupied`` ``(NY, NX)`` that matters: the box round its known cells
    and every point, ``margin`` cells wider, padded with free (unknown) cells where it
    leaves the raster. The map grows in wide unknown margins that no shortest path needs
    (Dijkstra's cost is in the cells). Returns ``(occupied, origin)``."""
    rows, cols = np.nonzero(known)
    cells = np.floor((points - origin) / res).astype(np.int64)
    lo_x, hi_x = cells[:, 0].min(), cells[:, 0].max()
    lo_y, hi_y = cells[:, 1].min(), cells[:, 1].max()
    if len(rows):
        lo_x, hi_x = min(lo_x, cols.min()), max(hi_x, cols.max())
        lo_y, hi_y = min(lo_y, rows.min()), max(hi_y, rows.max())
    lo_x, lo_y, hi_x, hi_y = lo_x - margin, lo_y - margin, hi_x + margin, hi_y + margin
    ny, nx = occupied.shape
    out = np.zeros((hi_y - lo_y + 1, hi_x - lo_x + 1), bool)
    # The overlap of the wanted box with the raster, in raster and in window indices.
    x0, x1, y0, y1 = max(lo_x, 0), min(hi_x, nx - 1), max(lo_y, 0), min(hi_y, ny - 1)
    if x0 <= x1 and y0 <= y1:
        out[y0 - lo_y:y1 - lo_y + 1, x0 - lo_x:x1 - lo_x + 1] = occupied[y0:y1 + 1, x0:x1 + 1]
    return out, np.asarray(origin, np.float64) + res * np.array([lo_x, lo_y])
