"""An occupancy image as simulator geometry: map_server's thresholds, ray casting, clearance.

Cells follow map_server: ``p = (255 - pixel) / 255`` (or ``pixel / 255`` with ``negate``),
occupied when ``p > occupied_thresh``, free when ``p < free_thresh``, unknown otherwise.
Our choice: unknown cells do not stop the laser or the robot (a SLAM map's unknown cells lie
outside its walls), unless the world sets ``unknown_is_occupied``.

Ray casting marches each beam through a Euclidean distance transform (sphere tracing) and
finishes with exact cell-boundary (DDA) steps next to walls, so a hit lands exactly on the
boundary of the first occupied cell along the beam.
"""
import math

import numpy as np
from scipy.ndimage import distance_transform_edt

SQRT2 = math.sqrt(2.0)


class OccupancyImage:
    """Occupied cells of a map image, indexed ``[iy, ix]`` with row 0 at the map origin.

    Args:
        image: ``(H, W)`` uint8 grey image as stored (row 0 at the top).
        resolution: cell size, m.
        origin: ``(x, y, yaw)`` of the lower-left pixel's corner in the world, m and rad.
        negate, occupied_thresh, free_thresh: map_server's meaning.
        unknown_is_occupied: treat unknown cells as walls.
    """

    def __init__(self, image, resolution, origin, negate=False, occupied_thresh=0.65,
                 free_thresh=0.196, unknown_is_occupied=False):
        grey = np.flipud(np.asarray(image, np.float64))
        p = grey / 255.0 if negate else (255.0 - grey) / 255.0
        self.occupied = p > occupied_thresh
        self.unknown = ~self.occupied & (p >= free_thresh)
        if unknown_is_occupied:
            self.occupied |= self.unknown
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]), float(origin[2]))
        self.height, self.width = self.occupied.shape
        self._cos0, self._sin0 = math.cos(self.origin[2]), math.sin(self.origin[2])
        # Distance (cells) from each cell centre to the nearest occupied cell centre.
        if self.occupied.any():
            edt = distance_transform_edt(~self.occupied)
        else:
            edt = np.full(self.occupied.shape, float(self.width + self.height))
        # A step of (edt - sqrt2) cells from anywhere in a cell cannot reach an occupied cell.
        self._safe_step = np.maximum(edt - SQRT2, 0.0).ravel()
        self._occupied_flat = self.occupied.ravel()
        gy, gx = np.gradient(edt) if min(edt.shape) > 1 else (np.zeros_like(edt),) * 2
        self._edt = edt
        self._grad = (gx, gy)

    @property
    def extent(self):
        """``(xmin, ymin, xmax, ymax)`` of the image in the world, m (axis-aligned hull)."""
        w, h = self.width * self.resolution, self.height * self.resolution
        corners = np.array([[0, 0], [w, 0], [0, h], [w, h]])
        xs = self.origin[0] + corners[:, 0] * self._cos0 - corners[:, 1] * self._sin0
        ys = self.origin[1] + corners[:, 0] * self._sin0 + corners[:, 1] * self._cos0
        return xs.min(), ys.min(), xs.max(), ys.max()

    def to_cells(self, x, y):
        """World coordinates (m) to continuous cell coordinates (cells)."""
        dx, dy = np.asarray(x) - self.origin[0], np.asarray(y) - self.origin[1]
        return ((dx * self._cos0 + dy * self._sin0) / self.resolution,
                (-dx * self._sin0 + dy * self._cos0) / self.resolution)

    def cast(self, ox, oy, cos_b, sin_b, max_range):
        """Distance along each beam to the first occupied cell, m; ``inf`` if none in range.

        Args:
            ox, oy: beam origin in the world, m.
            cos_b, sin_b: ``(N,)`` world-frame beam directions.
            max_range: beams stop here, m.
        """
        n = len(cos_b)
        out = np.full(n, np.inf)
        px, py = self.to_cells(ox, oy)
        dx = cos_b * self._cos0 + sin_b * self._sin0
        dy = -cos_b * self._sin0 + sin_b * self._cos0
        t_enter, t_exit = self._clip_to_grid(px, py, dx, dy)
        t_end = np.minimum(t_exit, max_range / self.resolution)
        live = t_enter <= t_end
        beam = np.nonzero(live)[0]
        t, dx, dy, t_end = t_enter[live], dx[live], dy[live], t_end[live]
        with np.errstate(divide="ignore"):
            inv_dx, inv_dy = 1.0 / dx, 1.0 / dy
        step_x, step_y = (dx > 0).astype(np.float64), (dy > 0).astype(np.float64)
        width = self.width
        while len(beam):
            x = px + t * dx
            y = py + t * dy
            ix = np.clip(np.floor(x).astype(np.int64), 0, width - 1)
            iy = np.clip(np.floor(y).astype(np.int64), 0, self.height - 1)
            cell = iy * width + ix
            hit = self._occupied_flat[cell]
            out[beam[hit]] = t[hit] * self.resolution
            # Far from walls jump by the distance transform; near them, to the next cell edge.
            with np.errstate(invalid="ignore"):
                to_x = np.abs((ix + step_x - x) * inv_dx)
                to_y = np.abs((iy + step_y - y) * inv_dy)
            to_edge = np.fmin(to_x, to_y) + 1e-7
            t = t + np.maximum(self._safe_step[cell], to_edge)
            keep = ~hit & (t <= t_end)
            beam, t, dx, dy, t_end = beam[keep], t[keep], dx[keep], dy[keep], t_end[keep]
            inv_dx, inv_dy = inv_dx[keep], inv_dy[keep]
            step_x, step_y = step_x[keep], step_y[keep]
        return out

    def _clip_to_grid(self, px, py, dx, dy):
        """Slab clipping of the rays to the grid box; returns entry and exit t (cells)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            tx1, tx2 = (0.0 - px) / dx, (self.width - px) / dx
            ty1, ty2 = (0.0 - py) / dy, (self.height - py) / dy
        inside_x = (px >= 0) & (px < self.width)
        inside_y = (py >= 0) & (py < self.height)
        tx_lo = np.where(dx == 0, np.where(inside_x, -np.inf, np.inf), np.minimum(tx1, tx2))
        tx_hi = np.where(dx == 0, np.where(inside_x, np.inf, -np.inf), np.maximum(tx1, tx2))
        ty_lo = np.where(dy == 0, np.where(inside_y, -np.inf, np.inf), np.minimum(ty1, ty2))
        ty_hi = np.where(dy == 0, np.where(inside_y, np.inf, -np.inf), np.maximum(ty1, ty2))
        t_enter = np.maximum(np.maximum(tx_lo, ty_lo), 0.0)
        t_exit = np.minimum(tx_hi, ty_hi) - 1e-9
        return t_enter, t_exit

    def clearance(self, points, reach):
        """Exact distance from each point to the nearest occupied cell square, m.

        Only cells within ``reach`` m are examined; ``inf`` when none is that near.
        ``points`` is ``(P, 2)``; returns ``(P,)``, 0 for a point inside an occupied cell.
        """
        points = np.asarray(points, np.float64).reshape(-1, 2)
        cx, cy = self.to_cells(points[:, 0], points[:, 1])
        k = int(math.ceil(reach / self.resolution)) + 1
        offs = np.arange(-k, k + 1)
        ix = np.floor(cx).astype(np.int64)[:, None, None] + offs[None, None, :]
        iy = np.floor(cy).astype(np.int64)[:, None, None] + offs[None, :, None]
        ix, iy = np.broadcast_arrays(ix, iy)
        inside = (ix >= 0) & (ix < self.width) & (iy >= 0) & (iy < self.height)
        occ = np.zeros(ix.shape, bool)
        occ[inside] = self.occupied[iy[inside], ix[inside]]
        gap_x = np.maximum(np.abs(cx[:, None, None] - (ix + 0.5)) - 0.5, 0.0)
        gap_y = np.maximum(np.abs(cy[:, None, None] - (iy + 0.5)) - 0.5, 0.0)
        dist = np.where(occ, np.hypot(gap_x, gap_y), np.inf).reshape(len(points), -1)
        return dist.min(axis=1) * self.resolution

    def repulsion(self, points):
        """Approximate distance to the nearest wall (m) and the unit direction away from it.

        From the distance transform and its gradient: cheap, within one cell, used only for
        the pedestrians' wall forces. Returns ``(distance (P,), normal (P, 2))``.
        """
        cx, cy = self.to_cells(points[:, 0], points[:, 1])
        ix = np.clip(np.floor(cx).astype(np.int64), 0, self.width - 1)
        iy = np.clip(np.floor(cy).astype(np.int64), 0, self.height - 1)
        dist = np.maximum(self._edt[iy, ix] - 0.5, 0.0) * self.resolution
        gx, gy = self._grad[0][iy, ix], self._grad[1][iy, ix]
        norm = np.hypot(gx, gy)
        norm = np.where(norm > 1e-9, norm, 1.0)
        nx, ny = gx / norm, gy / norm
        # Back to the world frame.
        wx = nx * self._cos0 - ny * self._sin0
        wy = nx * self._sin0 + ny * self._cos0
        return dist, np.stack([wx, wy], axis=1)
