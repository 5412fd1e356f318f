"""A precomputed distance field of a world's static geometry, for cheap proximity queries.

Every static surface (wall segments, solid polygons, circles, occupied image cells) is
rasterised onto an axis-aligned grid and a Euclidean distance transform taken. A lookup then
costs a few array reads instead of a pass over every segment. The field is approximate, to
within two cells (the bounds each way are in :class:`DistanceField`); callers use it to
skip the exact test when a point is plainly far from everything, to bound an exact search,
and for the pedestrians' wall forces.
"""
import math

import numpy as np
from scipy.ndimage import distance_transform_edt

from .geometry import points_in_polygons


class DistanceField:
    """Distance (m) from any point to the nearest static surface, and the way out.

    A lookup is at most ``error`` (= resolution x sqrt 2) above the true distance and at
    most ``error_below`` (= 2 x resolution) below it: surfaces are sampled every half cell
    (or at five points per image cell) and marked in the cells holding the samples, a
    lookup measures from the point's cell centre to the nearest marked cell's centre (each
    up to half a cell diagonal off), less half a cell for the marked cell's extent.
    (Measured on the shipped worlds: up to 0.87 cells above, 1.84 below.)

    Args:
        world: a :class:`~cae_explore.sim.world.World`.
        resolution: cell size, m (our choice: 0.05 m; a map image's own when there is one,
            so that its cells are sampled densely enough for the bound above).
        margin: free border around the world's bounds, m.
    """

    def __init__(self, world, resolution=0.05, margin=1.0):
        if world.image is not None:
            resolution = world.image.resolution
        self.resolution = res = float(resolution)
        x0, y0, x1, y1 = world.bounds
        self.x0, self.y0 = x0 - margin, y0 - margin
        self.width = int(math.ceil((x1 - x0 + 2 * margin) / res)) + 1
        self.height = int(math.ceil((y1 - y0 + 2 * margin) / res)) + 1
        surface = np.zeros((self.height, self.width), bool)
        self._mark(surface, _segment_samples(world.segments, res / 2))
        for cx, cy, r in world.circles:
            self._mark(surface, _disc_samples(cx, cy, r, res / 2))
        for k in range(world.n_polygons):  # solids are solid inside too
            self._mark(surface, _polygon_samples(world.polygon_edges[world.polygon_owner == k],
                                                 res / 2))
        if world.image is not None:
            self._mark(surface, _image_samples(world.image))
        if surface.any():
            edt = distance_transform_edt(~surface)
        else:
            edt = np.full(surface.shape, float(self.width + self.height))
        # Cell-centre distance to the nearest marked cell, less half a cell for its extent.
        self.distance = np.maximum(edt - 0.5, 0.0) * res
        gy, gx = np.gradient(edt)
        norm = np.hypot(gx, gy)
        norm[norm < 1e-9] = 1.0
        self._normal_flat = np.stack([gx / norm, gy / norm], axis=-1).reshape(-1, 2)
        self._flat = self.distance.ravel()
        self._origin = np.array([self.x0, self.y0])
        self._inv_res = 1.0 / res
        self.error = res * math.sqrt(2.0)  # m: a lookup is never more above the truth
        self.error_below = 2.0 * res  # m: nor more below it

    def _cells(self, x, y):
        # (np.clip is slow on small arrays; minimum/maximum do the same.)
        ix = np.minimum(np.maximum(((x - self.x0) / self.resolution).astype(np.int64), 0),
                        self.width - 1)
        iy = np.minimum(np.maximum(((y - self.y0) / self.resolution).astype(np.int64), 0),
                        self.height - 1)
        return ix, iy

    def _mark(self, surface, points):
        if len(points):
            ix, iy = self._cells(points[:, 0], points[:, 1])
            surface[iy, ix] = True

    def lookup(self, points):
        """``(distance (P,), normal (P, 2))`` for ``(P, 2)`` points: approximate distance to
        the nearest surface (m) and the unit vector pointing away from it."""
        idx = ((points - self._origin) * self._inv_res).astype(np.int64)
        # Row-major cell numbers; a point off the grid takes its nearest edge cell.
        cell = np.ravel_multi_index((idx[:, 1], idx[:, 0]), self.distance.shape, mode="clip")
        return self._flat[cell], self._normal_flat[cell]

    def covers(self, x, y):
        """Whether the point (x, y) lies on the field's grid (where its bounds hold)."""
        return (self.x0 <= x < self.x0 + self.width * self.resolution
                and self.y0 <= y < self.y0 + self.height * self.resolution)

    def distance_at(self, x, y):
        """Approximate distance (m) from one point to the nearest surface (scalar, fast)."""
        ix = min(max(int((x - self.x0) / self.resolution), 0), self.width - 1)
        iy = min(max(int((y - self.y0) / self.resolution), 0), self.height - 1)
        return self._flat[iy * self.width + ix]


def _segment_samples(segments, spacing):
    """Points along every segment, at most ``spacing`` m apart, ``(K, 2)``."""
    if len(segments) == 0:
        return np.zeros((0, 2))
    length = np.hypot(segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1])
    counts = np.ceil(length / spacing).astype(np.int64) + 1
    owner = np.repeat(np.arange(len(segments)), counts)
    step = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    u = step / np.maximum(counts[owner] - 1, 1)
    s = segments[owner]
    return np.stack([s[:, 0] + u * (s[:, 2] - s[:, 0]), s[:, 1] + u * (s[:, 3] - s[:, 1])], axis=1)


def _disc_samples(cx, cy, r, spacing):
    """Points covering a solid disc (its rim and a grid inside), ``(K, 2)``."""
    n_rim = max(8, int(math.ceil(2 * math.pi * r / spacing)))
    a = np.linspace(0, 2 * math.pi, n_rim, endpoint=False)
    rim = np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1)
    g = np.arange(-r, r + spacing, spacing)
    gx, gy = np.meshgrid(g, g)
    keep = gx ** 2 + gy ** 2 <= r * r
    return np.vstack([rim, np.stack([cx + gx[keep], cy + gy[keep]], axis=1)])


def _polygon_samples(edges, spacing):
    """Grid points inside one polygon given by its edges, ``(K, 2)``."""
    x0, x1 = edges[:, [0, 2]].min(), edges[:, [0, 2]].max()
    y0, y1 = edges[:, [1, 3]].min(), edges[:, [1, 3]].max()
    gx, gy = np.meshgrid(np.arange(x0, x1 + spacing, spacing), np.arange(y0, y1 + spacing, spacing))
    points = np.stack([gx.ravel(), gy.ravel()], axis=1)
    inside = points_in_polygons(points, edges, np.zeros(len(edges), np.int64), 1)
    return points[inside]


def _image_samples(image):
    """World points at the centre and corners-inset of every occupied image cell."""
    iy, ix = np.nonzero(image.occupied)
    pts = []
    for ox, oy in ((0.5, 0.5), (0.2, 0.2), (0.8, 0.2), (0.2, 0.8), (0.8, 0.8)):
        u, v = (ix + ox) * image.resolution, (iy + oy) * image.resolution
        c, s = math.cos(image.origin[2]), math.sin(image.origin[2])
        pts.append(np.stack([image.origin[0] + u * c - v * s, image.origin[1] + u * s + v * c],
                            axis=1))
    return np.vstack(pts)
