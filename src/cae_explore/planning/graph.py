"""Shortest paths on occupancy rasters: the graph of free cells and path tracing."""
import math

import numpy as np
from scipy.sparse import coo_matrix


def grid_graph(free, res, cell_cost=None, extra_edges=None):
    """8-connected graph (CSR, Euclidean step costs in m) over the True cells of ``free``
    ``(NY, NX)``; node ``iy * NX + ix``. ``cell_cost`` ``(NY, NX)``: each step's length is
    multiplied by the mean of its two cells' costs (None: 1 everywhere). ``extra_edges``:
    ``(rows, cols, lengths)`` more edges, whose nodes may lie beyond the raster's (the
    graph then has ``max node + 1`` of them)."""
    ny, nx = free.shape
    flat = free.ravel()
    weight = None if cell_cost is None else cell_cost.ravel()
    idx = np.arange(nx * ny).reshape(ny, nx)
    rows, cols, costs = [], [], []
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        # Every cell a with its neighbour b = a + (dy, dx); dy >= 0, so each edge once.
        a = idx[0:ny - dy, max(0, -dx):nx - max(0, dx)].ravel()
        b = idx[dy:ny, max(0, dx):nx - max(0, -dx)].ravel()
        ok = flat[a] & flat[b]
        rows.append(a[ok])
        cols.append(b[ok])
        step = np.full(ok.sum(), res * math.hypot(dx, dy))
        if weight is not None:
            step = step * 0.5 * (weight[a[ok]] + weight[b[ok]])
        costs.append(step)
    nodes = nx * ny
    if extra_edges is not None:
        rows.append(np.asarray(extra_edges[0], np.int64))
        cols.append(np.asarray(extra_edges[1], np.int64))
        costs.append(np.asarray(extra_edges[2], np.float64))
        nodes = max(nodes, int(max(rows[-1].max(initial=-1), cols[-1].max(initial=-1))) + 1)
    rows, cols, costs = np.concatenate(rows), np.concatenate(cols), np.concatenate(costs)
    return coo_matrix((costs, (rows, cols)), shape=(nodes, nodes)).tocsr()


def clearance_cost(clearance, edge, preferred, weight):
    """``(NY, NX)`` cell costs for :func:`grid_graph` from each cell's ``clearance`` (m to
    the nearest obstacle, same shape): 1 at ``preferred`` m and beyond, rising linearly to
    ``1 + weight`` at the ``edge`` of the traversable cells (m); None (every cell 1) when
    ``weight`` is 0 or ``preferred`` is not beyond ``edge``. A path then keeps to the
    middle of a passage and swings wide round a wall's tip where there is room."""
    if weight <= 0 or preferred <= edge:
        return None
    short = np.clip((preferred - clearance) / (preferred - edge), 0.0, 1.0)
    return 1.0 + weight * short


def trace_path(pred, source, target):
    """Node indices from ``source`` to ``target`` through Dijkstra's predecessors."""
    path = [target]
    while path[-1] != source:
        path.append(pred[path[-1]])
    return np.array(path[::-1])


def pool_blocks(data, factor):
    """``(occupied, unknown, factor)`` bool rasters of the OccupancyGrid-style ``data`` ``(H, W)``
    (-1 unknown, >= 50 occupied) in blocks of factor^2 cells: a block is occupied if any of its
    cells is, unknown if all are; None for an empty raster."""
    h, w = data.shape
    if h == 0 or w == 0:
        return None
    ph, pw = -h % factor, -w % factor
    padded = np.pad(data, ((0, ph), (0, pw)), constant_values=-1)
    occupied_cells, unknown_cells = padded >= 50, padded < 0
    # A block's cells are the factor^2 strided views' elements at its index: or-ing (and-
    # ing) the views is a reduction over the blocks that numpy does fast, unlike a
    # reduction over two axes of a 4-D view.
    occupied = occupied_cells[::factor, ::factor].copy()
    unknown = unknown_cells[::factor, ::factor].copy()
    for i in range(factor):
        for j in range(factor):
            if i or j:
                occupied |= occupied_cells[i::factor, j::factor]
                unknown &= unknown_cells[i::factor, j::factor]
    return occupied, unknown, factor


def cell_centres(origin, res, ny, nx):
    """``(ny * nx, 2)`` centres (m) of the cells of a raster with lower-left corner ``origin``
    and cell size ``res``, in node order ``iy * nx + ix``."""
    gx, gy = np.meshgrid(origin[0] + (np.arange(nx) + 0.5) * res,
                         origin[1] + (np.arange(ny) + 0.5) * res)
    return np.stack([gx.ravel(), gy.ravel()], axis=1)
