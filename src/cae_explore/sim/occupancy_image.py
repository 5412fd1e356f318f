"""An occupancy image as simulator geometry: map_server's thresholds, ray casting, clearance.

Cells follow map_server: ``p = (255 - pixel) / 255`` (or ``pixel / 255`` with ``negate``),
occupied when ``p > occupied_thresh``, free when ``p < free_thresh``, unknown otherwise.
Our choice: unknown cells do not stop the laser or the robot (a SLAM map's unknown cells lie
outside its walls), unless the world sets ``unknown_is_occupied``.

For ray casting the image is turned once into line segments: the boundaries between
occupied and free cells, merged along rows and columns. The segment caster then finds, for
every beam, exactly the boundary of the first occupied cell it meets.
"""
import math

import numpy as np


class OccupancyImage:
    """Occupied cells of a map image, indexed ``[iy, ix]`` with row 0 at the map origin.

    Args:
        image: ``(H, W)`` uint8 grey image as stored (row 0 at the top).
        resolution: cell size, m.
        origin: ``(x, y, yaw)`` of the lower-left pixel's corner in the world, m and rad.
        negate, occupied_thresh, free_thresh: map_server's meaning.
        unknown_is_occupied: treat unknown cells as walls.
    Attributes:
        occupied, unknown: ``(H, W)`` bool.
        segments: ``(S, 4)`` occupied-cell boundaries in the world, m (for the laser).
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
        self.segments = self._to_world(boundary_segments(self.occupied))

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

    def _to_world(self, cell_segments):
        """``(S, 4)`` segments in cell units -> world coordinates, m."""
        s = cell_segments * self.resolution
        out = np.empty_like(s)
        for k in (0, 2):
            out[:, k] = self.origin[0] + s[:, k] * self._cos0 - s[:, k + 1] * self._sin0
            out[:, k + 1] = self.origin[1] + s[:, k] * self._sin0 + s[:, k + 1] * self._cos0
        return out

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


def boundary_segments(occupied):
    """The edges between occupied and free cells, merged into maximal straight runs.

    Args:
        occupied: ``(H, W)`` bool, ``[iy, ix]``; cell (ix, iy) spans [ix, ix+1] x [iy, iy+1].
    Returns:
        ``(S, 4)`` float segments ``x1, y1, x2, y2`` in cell units. Cells outside the image
        count as free, so occupied cells on its rim get their outer edge too.
    """
    pad = np.pad(occupied, 1)
    # Horizontal edges at y = r (r = 0..H) over x in [c, c+1]: the cells below and above differ.
    horizontal = pad[1:, 1:-1] != pad[:-1, 1:-1]          # (H+1, W)
    vertical = (pad[1:-1, 1:] != pad[1:-1, :-1]).T         # (W+1, H): x = c, over y
    out = []
    for edges, transpose in ((horizontal, False), (vertical, True)):
        step = np.diff(np.pad(edges, ((0, 0), (1, 1))).astype(np.int8), axis=1)
        line, first = np.nonzero(step == 1)                # run starts, row-major order
        _, stop = np.nonzero(step == -1)                   # the matching run ends
        if transpose:
            out.append(np.stack([line, first, line, stop], axis=1))
        else:
            out.append(np.stack([first, line, stop, line], axis=1))
    return np.vstack(out).astype(np.float64)
