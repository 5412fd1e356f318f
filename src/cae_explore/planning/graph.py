"""Shortest paths on occupancy rasters: the graph of free cells and path tracing."""
import math

import numpy as np
from scipy.sparse import coo_matrix


def grid_graph(free, res):
    """8-connected graph (CSR, Euclidean step costs in m) over the True cells of ``free``
    ``(NY, NX)``; node ``iy * NX + ix``."""
    ny, nx = free.shape
    flat = free.ravel()
    idx = np.arange(nx * ny).reshape(ny, nx)
    rows, cols, costs = [], [], []
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        # Every cell a with its neighbour b = a + (dy, dx); dy >= 0, so each edge once.
        a = idx[0:ny - dy, max(0, -dx):nx - max(0, dx)].ravel()
        b = idx[dy:ny, max(0, dx):nx - max(0, -dx)].ravel()
        ok = flat[a] & flat[b]
        rows.append(a[ok])
        cols.append(b[ok])
        costs.append(np.full(ok.sum(), res * math.hypot(dx, dy)))
    rows, cols, costs = np.concatenate(rows), np.concatenate(cols), np.concatenate(costs)
    return coo_matrix((costs, (rows, cols)), shape=(nx * ny, nx * ny)).tocsr()


def trace_path(pred, source, target):
    """Node indices from ``source`` to ``target`` through Dijkstra's predecessors."""
    path = [target]
    while path[-1] != source:
        path.append(pred[path[-1]])
    return np.array(path[::-1])
