"""Distances over the built map, for the selection heuristic: how far a candidate really is
from the goal once the walls seen so far are in the way.

A straight-line distance to the goal ranks a candidate at the mouth of a dead end, or on the
near side of a long wall, as well as one on the way round it. Here the map is pooled to
``cell`` blocks (occupied if any map cell is, unknown if all are); cells nearer than
``clearance`` to an occupied block are blocked, every other cell, unknown ones included,
is passable (optimistic: the unseen part of the building may be open). One Dijkstra from
the goal's cell (8-connected, scipy's csgraph) gives the distance of every candidate. The
raster is cut (or grown with unknown cells) to the box round its known cells and every
candidate (Dijkstra's cost is in the cells). A goal outside that box, in unknown space, is
joined to each passable cell on the box's edge by the 8-connected distance across free
cells (octile: a straight and a diagonal run), which is exact there, as all outside the
box is unknown and so free: a goal 46 m down a corridor no longer adds the cells on the
way to it. A point whose cell is blocked (a candidate next to a
wall, at this coarse cell) takes its least distance over the 3 x 3 cells round it; one no
path reaches gets ``inf``. All in the grid's (odom) frame, m. Our choice: the paper's
heuristic is lost.
"""
import numpy as np
from scipy.ndimage import binary_dilation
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
    return map_distances(grid, [goal_xy], points_xy, cell, clearance)[0]


def map_distances(grid, sources_xy, points_xy, cell, clearance):
    """:func:`distances_to_goal` from each of several sources (the goal, the robot) at
    once: one pooled raster and graph, one Dijkstra per source.

    Returns:
        ``(S, P)`` m for ``S`` sources ``(S, 2)`` and ``P`` points ``(P, 2)``.
    """
    sources = np.asarray(sources_xy, np.float64).reshape(-1, 2)
    points = np.asarray(points_xy, np.float64).reshape(-1, 2)
    if len(points) == 0:
        return np.zeros((len(sources), 0))
    factor = max(1, int(round(cell / grid.resolution)))
    pooled = pool_blocks(grid.to_msg_data(), factor)
    res = grid.resolution * factor
    if pooled is None:
        occupied, known = np.zeros((1, 1), bool), np.zeros((1, 1), bool)
    else:
        occupied, known = pooled[0], ~pooled[1]
    reach = int(clearance // res)
    # (The margin keeps every cell outside the box farther than clearance from the
    # occupied cells inside: free, as the octile join needs.)
    occupied, origin = _window(occupied, known, grid.origin, res, points, margin=reach + 2)
    ny, nx = occupied.shape
    # Blocked: within clearance of an occupied block's centre (a dilation by that disk,
    # the same cells as a distance transform's test at a tenth of its cost).
    dy, dx = np.mgrid[-reach:reach + 1, -reach:reach + 1]
    disk = np.hypot(dx, dy) * res <= clearance
    passable = ~binary_dilation(occupied, disk)
    source_x, source_y = _cell(sources, origin, res)
    inside = (source_x >= 0) & (source_x < nx) & (source_y >= 0) & (source_y < ny)
    if not inside.all():  # the passable edge cells, for the sources off the grid
        edge = np.zeros_like(passable)
        edge[[0, -1], :] = edge[:, [0, -1]] = True
        ey, ex = np.nonzero(edge & passable)
    # where the paths start, blocked or not (by a wall)
    passable[source_y[inside], source_x[inside]] = True
    nodes, joins = [], ([], [], [])
    for sx, sy, on_grid in zip(source_x, source_y, inside):
        if on_grid:
            nodes.append(sy * nx + sx)
        else:  # a node of its own, joined to the edge cells by the octile distance
            run_x, run_y = np.abs(ex - sx), np.abs(ey - sy)
            node = nx * ny + len(nodes)
            nodes.append(node)
            joins[0].append(np.full(len(ey), node))
            joins[1].append(ey * nx + ex)
            joins[2].append(res * (np.abs(run_x - run_y)
                                   + np.sqrt(2.0) * np.minimum(run_x, run_y)))
    extra = tuple(np.concatenate(j) for j in joins) if joins[0] else None
    lengths = dijkstra(grid_graph(passable, res, extra_edges=extra), directed=False,
                       indices=nodes).reshape(len(nodes), -1)
    ix, iy = _cell(points, origin, res)
    own = lengths[:, iy * nx + ix]
    best = np.full(own.shape, np.inf)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            jx, jy = np.clip(ix + dx, 0, nx - 1), np.clip(iy + dy, 0, ny - 1)
            best = np.minimum(best, lengths[:, jy * nx + jx])
    return np.where(np.isfinite(own), own, best)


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
