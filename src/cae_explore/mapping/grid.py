"""A log-odds occupancy grid built from scans and odometry, growing as the robot explores.

Each scan marks the cell of every hit as more likely occupied and every cell its beam
crossed before the hit as more likely free; a beam with no return clears cells up to
``max_clear_range`` without marking anything. Hits farther than ``max_clear_range`` are
not marked: what a scan may mark, a later scan from the same place must be able to clear
(costmap_2d's obstacle_range <= raytrace_range), or a person seen far away once stays an
obstacle for good. A cell is counted once per scan however many
beams cross it. Exported as ``nav_msgs/OccupancyGrid`` values (-1 unknown, 0 free, 100
occupied) and saved / loaded in map_server's PGM + YAML format. The log-odds constants are
our choice (the paper does not give them), in the usual range of laser mapping.
"""
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from ..frames import to_parent
from ..errors import CaeError
from ..params import check_int, check_number
from ..sim.image_io import read_image, write_pgm


class MapFileError(CaeError, ValueError):
    """A map file pair (YAML + image) cannot be read."""


class MapBoundsError(CaeError):
    """The map would grow beyond ``GridParams.max_size``."""


@dataclass(frozen=True)
class GridParams:
    """Occupancy-grid constants.

    Attributes:
        resolution: cell size, m.
        hit_logodds, free_logodds: added per scan for a hit / a crossed cell.
        clamp: log-odds are kept within +-clamp (so the map can change its mind).
        occupied_logodds, free_threshold_logodds: export thresholds for 100 / 0.
        max_clear_range: beams clear cells at most this far, and hits farther away are
            not marked, m (bounds the cost of long lasers).
        grow_margin: extra room added when the grid grows, m.
        max_size: the grid's largest side, m; growing beyond raises MapBoundsError. Our
            choice: 400 m (16 M cells, about 100 MB at 0.1 m), a large building's floor;
            it bounds the memory a drifting or runaway odometry can take.
        wall_hits: where a cell's wall lies (for scan matching) is the mean of the
            first this many hits in it; later hits leave it. The scans that first saw a
            wall set it, and the later ones are matched to it: hits placed at matched
            poses otherwise moved the wall with the pose's error, the map followed the
            pose, and along a corridor the heading drifted away with both (ATE up to
            0.11 m against at most 0.085 m over the corridor's validation seeds 100-119;
            ``experiments/scan_matching/``). Our choice.
    """

    resolution: float = 0.1
    hit_logodds: float = 0.9
    free_logodds: float = -0.4
    clamp: float = 5.0
    occupied_logodds: float = 0.6
    free_threshold_logodds: float = -0.6
    max_clear_range: float = 8.0
    grow_margin: float = 10.0
    max_size: float = 400.0
    wall_hits: int = 20

    def __post_init__(self):
        check_number("map.resolution", self.resolution, 0.005, 5.0, "m")
        check_number("map.hit_logodds", self.hit_logodds, 0, 10, low_open=True)
        check_number("map.free_logodds", self.free_logodds, -10, 0, high_open=True)
        check_number("map.clamp", self.clamp, 0.1, 100)
        check_number("map.occupied_logodds", self.occupied_logodds, 0, self.clamp, low_open=True)
        check_number("map.free_threshold_logodds", self.free_threshold_logodds, -self.clamp, 0,
                     high_open=True)
        check_number("map.max_clear_range", self.max_clear_range, 0, 1000, "m", low_open=True)
        check_number("map.grow_margin", self.grow_margin, 0, 1000, "m")
        check_number("map.max_size", self.max_size, 1, 10000, "m")
        check_int("map.wall_hits", self.wall_hits, 1, 1000000)


class OccupancyGrid:
    """Log-odds grid ``[iy, ix]``; cell (ix, iy) covers origin + [ix, ix+1) x [iy, iy+1) cells.

    Attributes:
        logodds: ``(H, W)`` float32; ``observed``: ``(H, W)`` bool (seen at least once);
            ``was_free``: ``(H, W)`` bool (free at some scan: where a cell now occupied was
            free before, something moved in, most often a person); ``hit_sum``:
            ``(H, W, 2)`` float32, the sum of the map-frame hit positions that fell in each
            cell, m, and ``hit_count``: ``(H, W)`` float32, how many (their mean places a
            wall within its cell, for scan matching; up to ``wall_hits`` of them).
        origin: ``(x, y)`` of the lower-left corner, m.
    """

    def __init__(self, params=GridParams(), origin=(-10.0, -10.0), size=(20.0, 20.0)):
        self.params = params
        res = params.resolution
        self.origin = np.array(origin, np.float64)
        w, h = int(math.ceil(size[0] / res)), int(math.ceil(size[1] / res))
        self.logodds = np.zeros((h, w), np.float32)
        self.observed = np.zeros((h, w), bool)
        self.was_free = np.zeros((h, w), bool)
        self.hit_sum = np.zeros((h, w, 2), np.float32)
        self.hit_count = np.zeros((h, w), np.float32)
        self._data = None  # to_msg_data() of the current contents, built on demand
        self._known_cells = None  # its count of known cells, counted on demand
        self._mark = None  # per-cell scratch of update(), all zero between calls

    @property
    def resolution(self):
        return self.params.resolution

    def update(self, pose, points, open_angles, laser_xy=None, open_range=None):
        """Add one scan.

        Args:
            pose: robot pose ``(x, y, yaw)`` in the map frame, m and rad.
            points: ``(H, 2)`` hit points in the robot frame, m.
            open_angles: ``(K,)`` robot-frame angles of beams with no return, rad.
            laser_xy: laser position in the robot frame, m (default: the robot centre).
            open_range: m a beam with no return shows free: the laser's ``range_max``
                (None: ``max_clear_range``). Beyond it a wall may stand unseen: clearing
                farther had opened the map through walls 5.6-8 m from a URG-04LX.
        """
        x, y, yaw = pose
        ox, oy = to_parent(pose, (0.0, 0.0) if laser_xy is None else laser_xy)
        hits = to_parent(pose, np.asarray(points, np.float64).reshape(-1, 2))
        hx, hy = hits[:, 0], hits[:, 1]  # hits in the map frame, m
        reach = self.params.max_clear_range
        # Far hits only clear (to reach) on their way, as open beams do; see the module doc.
        bearing = np.arctan2(hy - oy, hx - ox)
        far = np.hypot(hx - ox, hy - oy) > reach
        open_a = np.asarray(open_angles, np.float64) + yaw
        open_reach = reach if open_range is None else min(reach, float(open_range))
        if far.any():
            near = ~far
            a = np.concatenate([open_a, bearing[far]])
            length = np.concatenate([np.full(len(open_a), open_reach), np.full(far.sum(), reach)])
            hx, hy, bearing = hx[near], hy[near], bearing[near]
        else:
            a, length = open_a, np.full(len(open_a), open_reach)
        ex, ey = ox + length * np.cos(a), oy + length * np.sin(a)  # where open beams stop
        # Every point lies within reach of the laser: when that square fits, so do they.
        h, w = self.logodds.shape
        box = reach + self.resolution
        x0, y0 = self.origin
        inside = (ox - box >= x0 and oy - box >= y0 and ox + box < x0 + w * self.resolution
                  and oy + box < y0 + h * self.resolution)
        if not inside:
            self._grow(np.concatenate([hx, ex, [ox]]), np.concatenate([hy, ey, [oy]]))
        # Free cells: samples along each beam from the laser to just short of its hit,
        # and the whole way along each open beam.
        # One mark per cell and scan: the log-odds step of a crossing, or of a hit (a hit
        # wins over a crossing). Rays for clearing are thinned (see _thin); every hit is
        # marked.
        if self._mark is None or self._mark.size != self.logodds.size:
            self._mark = np.zeros(self.logodds.size, np.float32)
        mark = self._mark
        k_hit, k_open = self._thin(bearing), self._thin(np.arctan2(ey - oy, ex - ox))
        ray_x, ray_y = hx[::k_hit], hy[::k_hit]  # the hit rays first: they stop short
        # (Cell indices need no clipping when the square round the laser is inside.)
        crossed = self._ray_cells(ox, oy, np.concatenate([ray_x, ex[::k_open]]),
                                  np.concatenate([ray_y, ey[::k_open]]), len(ray_x),
                                  clip=not inside)
        hit_cells = self._flat_index(hx, hy, clip=not inside)
        mark[crossed] = self.params.free_logodds
        mark[hit_cells] = self.params.hit_logodds
        # Each touched cell once in effect: with repeated indices every copy is assigned
        # the same value (computed before the assignment), so no np.unique is needed.
        touched = np.concatenate([crossed, hit_cells])
        flat_lo, flat_seen = self.logodds.reshape(-1), self.observed.reshape(-1)
        value = flat_lo.take(touched) + mark.take(touched)
        # (Clamped in place: the free test below then reads the clamped value, which is
        # on the same side of free_threshold_logodds, a value in [-clamp, 0).)
        np.minimum(np.maximum(value, -self.params.clamp, out=value), self.params.clamp, out=value)
        flat_lo[touched] = value
        flat_seen[touched] = True
        self.was_free.reshape(-1)[touched[value <= self.params.free_threshold_logodds]] = True
        mark[touched] = 0  # the buffer is reused by the next scan
        first = self.hit_count.reshape(-1)[hit_cells] < self.params.wall_hits
        np.add.at(self.hit_sum.reshape(-1, 2), hit_cells[first],
                  np.column_stack([hx[first], hy[first]]))
        np.add.at(self.hit_count.reshape(-1), hit_cells[first], 1.0)
        self._data = None

    def wall_points(self, iy, ix):
        """``(N, 2)`` mean hit positions of the cells ``(iy, ix)`` ``(N,)`` each, m: where
        in each cell the scans saw the surface (the cell's centre if none did)."""
        iy, ix = np.asarray(iy, np.int64), np.asarray(ix, np.int64)
        return self.wall_points_of(iy * self.logodds.shape[1] + ix)

    def wall_points_of(self, cells):
        """:meth:`wall_points` of the cells of flat indices ``cells`` ``(N,)`` (row-major
        into ``(H, W)``): flat takes, as a match asks for thousands."""
        cells = np.asarray(cells, np.int64)
        count = self.hit_count.reshape(-1).take(cells)
        out = self.hit_sum.reshape(-1, 2).take(cells, axis=0) / np.maximum(count, 1.0)[:, None]
        none = count == 0
        if none.any():
            iy, ix = np.divmod(cells[none], self.logodds.shape[1])
            out[none] = self.origin + (np.column_stack([ix, iy]) + 0.5) * self.resolution
        return out

    def logodds_at(self, xy):
        """``(N,)`` log-odds of the cells of the points ``xy`` ``(N, 2)`` (m); 0 (unknown)
        off the grid."""
        iy, ix, inside = self._cells(xy)
        if self.logodds.size == 0:
            return np.zeros(len(inside))
        # (Flat takes, every point at once: people detection asks for a whole scan.)
        cells = np.where(inside, iy * self.logodds.shape[1] + ix, 0)
        return np.where(inside, self.logodds.reshape(-1).take(cells), 0.0).astype(np.float64)

    def observed_at(self, xy):
        """``(N,)`` bool: whether the cell of each point ``xy`` ``(N, 2)`` (m) has been seen
        (hit or crossed by a beam); False off the grid."""
        iy, ix, inside = self._cells(xy)
        out = np.zeros(len(inside), bool)
        out[inside] = self.observed[iy[inside], ix[inside]]
        return out

    def free_at(self, xy):
        """``(N,)`` bool: whether the cell of each point ``xy`` ``(N, 2)`` (m) is free in the
        map (log-odds at or below ``free_threshold_logodds``); False off the grid."""
        return self.logodds_at(xy) <= self.params.free_threshold_logodds

    def _flat_index(self, x, y, clip=True):
        """Flat indices of the cells holding points ``x``, ``y`` ``(N,)`` m, clipped to the grid.

        Truncation equals floor for the points on the grid, and both clip to 0 below it.
        ``clip=False`` is for points known to lie on the grid, a cell or more from its edge."""
        return self._cell_index((x - self.origin[0]) / self.resolution,
                                (y - self.origin[1]) / self.resolution, clip)

    def _cell_index(self, col, row, clip=True):
        """:meth:`_flat_index` of points already in cell units from the origin, ``(N,)``
        each (the column and row as floats)."""
        h, w = self.logodds.shape
        ix, iy = col.astype(np.int64), row.astype(np.int64)
        if clip:
            np.minimum(np.maximum(ix, 0, out=ix), w - 1, out=ix)
            np.minimum(np.maximum(iy, 0, out=iy), h - 1, out=iy)
        iy *= w
        iy += ix
        return iy

    def _thin(self, bearing):
        """The step k for keeping every k-th of rays with these ``(K,)`` bearings (rad, in
        scan order), so rays stay at most 1.5 cells apart at max_clear_range (the cells a
        scan skips far away are filled by the next scans, from other poses)."""
        if len(bearing) < 3:
            return 1
        # Angle steps between neighbouring rays, wrapped to [-pi, pi) (np.unwrap's result,
        # without its cost), and their median (the middle of a partition: np.median's cost
        # is mostly its overhead at these sizes).
        step = bearing[1:] - bearing[:-1]
        step = np.abs(np.remainder(step + math.pi, 2.0 * math.pi) - math.pi)
        half = len(step) // 2
        if len(step) % 2:
            spacing = np.partition(step, half)[half]
        else:
            lower = np.partition(step, [half - 1, half])
            spacing = 0.5 * (lower[half - 1] + lower[half])
        return int(max(1, (1.5 * self.resolution / self.params.max_clear_range)
                       // max(spacing, 1e-9)))

    def _ray_cells(self, ox, oy, end_x, end_y, n_short, clip=True):
        """Flat indices of the cells along the rays from (ox, oy) to ``end_x, end_y`` ``(K,)``.

        Samples every cell length along each ray and at its far end; the first ``n_short``
        rays stop half a cell before the end (the hit cell is left to the hit update). Rays
        longer than max_clear_range are sampled only that far. ``clip``: see _flat_index.
        """
        dx, dy = end_x - ox, end_y - oy
        length = np.hypot(dx, dy)
        res = self.resolution
        reach = length.copy()
        reach[:n_short] -= 0.5 * res
        np.minimum(reach, self.params.max_clear_range, out=reach)
        keep = reach > 0
        if not keep.all():
            dx, dy, length, reach = dx[keep], dy[keep], length[keep], reach[keep]
        # In cell units from here (the samples are the most numerous arrays of an update:
        # every scale and shift done per ray, not per sample).
        reach = reach / res
        n = np.floor(reach).astype(np.int64) + 2  # k cells for k <= reach, and reach
        owner = np.arange(len(n)).repeat(n)
        k = np.arange(len(owner), dtype=np.float64)
        k -= (n.cumsum() - n).repeat(n)
        along = np.minimum(k, reach.take(owner), out=k)
        length = np.maximum(length, 1e-12)
        col = along * (dx / length).take(owner)
        col += (ox - self.origin[0]) / res
        row = along * (dy / length).take(owner)
        row += (oy - self.origin[1]) / res
        return self._cell_index(col, row, clip)

    def _grow(self, x, y):
        """Enlarge the grid (keeping its contents) so that every point ``x, y`` (m) fits."""
        res, margin = self.resolution, self.params.grow_margin
        h, w = self.logodds.shape
        lo = np.array([x.min(), y.min()])
        hi = np.array([x.max(), y.max()])
        top = self.origin + np.array([w, h]) * res
        if np.all(lo >= self.origin) and np.all(hi < top):
            return
        add_lo = np.where(lo < self.origin, np.ceil((self.origin - lo + margin) / res), 0)
        add_hi = np.where(hi >= top, np.ceil((hi - top + margin) / res), 0)
        add_lo, add_hi = add_lo.astype(np.int64), add_hi.astype(np.int64)
        new_shape = (h + add_lo[1] + add_hi[1], w + add_lo[0] + add_hi[0])
        if max(new_shape) * res > self.params.max_size:
            raise MapBoundsError(
                f"the map would grow to {new_shape[1] * res:.0f} x {new_shape[0] * res:.0f} m "
                f"(map.max_size {self.params.max_size:g} m) to take a scan at "
                f"({x[-1]:.1f}, {y[-1]:.1f}) m")
        for name in ("logodds", "observed", "was_free", "hit_sum", "hit_count"):
            old = getattr(self, name)
            new = np.zeros(new_shape + old.shape[2:], old.dtype)
            new[add_lo[1]:add_lo[1] + h, add_lo[0]:add_lo[0] + w] = old
            setattr(self, name, new)
        self.origin = self.origin - add_lo * res
        self._data = None

    def to_msg_data(self):
        """``(H, W)`` int8 in nav_msgs/OccupancyGrid terms: -1 unknown, 0 free, 100 occupied.

        Cells seen but not yet decided (between the thresholds) stay -1. Computed once per
        map change (selection, status and export all read it); treat it as read-only.
        """
        if self._data is None or self._data.shape != self.logodds.shape:
            out = np.full(self.logodds.shape, -1, np.int8)
            out[self.observed & (self.logodds <= self.params.free_threshold_logodds)] = 0
            out[self.observed & (self.logodds >= self.params.occupied_logodds)] = 100
            self._data, self._known_cells = out, None
        return self._data

    def known_area(self, current_only=False):
        """Known area in m^2: (free + occupied cells) x resolution^2, as the paper counts.
        ``current_only``: None unless the export (:meth:`to_msg_data`) is current, when
        the area costs nothing (else it costs building the export)."""
        if current_only and (self._data is None or self._data.shape != self.logodds.shape):
            return None
        data = self.to_msg_data()
        if self._known_cells is None:
            self._known_cells = int(np.count_nonzero(data != -1))
        return float(self._known_cells) * self.resolution ** 2

    def value_at(self, xy):
        """OccupancyGrid values (-1, 0, 100) at world points ``(P, 2)``; -1 off the grid."""
        iy, ix, inside = self._cells(xy)
        out = np.full(len(inside), -1, np.int8)
        out[inside] = self.to_msg_data()[iy[inside], ix[inside]]
        return out

    def _cells(self, xy):
        """``(row, column, inside)`` of the cells of the points ``xy`` ``(N, 2)`` (m):
        ``(N,)`` each; ``inside`` False for points off the grid."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        idx = np.floor((xy - self.origin) / self.resolution).astype(np.int64)
        h, w = self.logodds.shape
        inside = (idx[:, 0] >= 0) & (idx[:, 0] < w) & (idx[:, 1] >= 0) & (idx[:, 1] < h)
        return idx[:, 1], idx[:, 0], inside

    def save(self, yaml_path):
        """Write map_server's pair ``NAME.pgm`` + ``NAME.yaml`` (see :func:`save_map_files`)."""
        save_map_files(yaml_path, self.to_msg_data(), self.resolution, self.origin)

    @classmethod
    def load(cls, yaml_path, params=None):
        """Read a map_server pair back (cells: free -> free threshold, occupied -> hit)."""
        yaml_path = Path(yaml_path)
        try:
            meta = yaml.safe_load(yaml_path.read_text())
        except (OSError, yaml.YAMLError) as exc:
            raise MapFileError(f"{yaml_path}: cannot read the map YAML ({exc})") from None
        if not isinstance(meta, dict) or "image" not in meta or "resolution" not in meta:
            raise MapFileError(f"{yaml_path}: needs at least 'image' and 'resolution'")
        try:
            image = np.flipud(read_image(yaml_path.parent / str(meta["image"])))
        except CaeError as exc:
            raise MapFileError(f"{yaml_path}: {exc}") from None
        params = params or GridParams(resolution=float(meta["resolution"]))
        p = image / 255.0 if meta.get("negate", 0) else (255.0 - image) / 255.0
        return cls.from_cells(p < meta.get("free_thresh", 0.196),
                              p > meta.get("occupied_thresh", 0.65),
                              tuple(meta.get("origin", [0, 0, 0])[:2]), params)

    @classmethod
    def from_values(cls, values, origin, params):
        """A grid holding a map of OccupancyGrid values ``(H, W)`` (-1 unknown, 0..100; row 0
        at the bottom), such as a SLAM node's ``/map``: below 20 free, 65 and above occupied
        (map_server's thresholds); ``origin`` ``(x, y)`` m, ``params.resolution`` its cell."""
        values = np.asarray(values)
        return cls.from_cells((values >= 0) & (values < 20), values >= 65, origin, params)

    @classmethod
    def from_cells(cls, free, occupied, origin, params):
        """A grid of known cells: ``free`` and ``occupied`` ``(H, W)`` bool, row 0 at the
        bottom (free cells at the free threshold, occupied at the occupied one)."""
        grid = cls(params, origin=tuple(float(v) for v in origin), size=(0, 0))
        grid.logodds = np.zeros(free.shape, np.float32)
        grid.logodds[free] = params.free_threshold_logodds
        grid.logodds[occupied] = params.occupied_logodds
        grid.observed = free | occupied
        grid.was_free = free.copy()
        grid.hit_sum = np.zeros(free.shape + (2,), np.float32)
        grid.hit_count = np.zeros(free.shape, np.float32)
        grid._data = grid._known_cells = None
        return grid


def save_map_files(yaml_path, data, resolution, origin):
    """Write map_server's pair: ``NAME.pgm`` (254 free, 0 occupied, 205 unknown) and
    ``NAME.yaml`` (image, resolution, origin, negate, thresholds).

    Args:
        data: ``(H, W)`` OccupancyGrid values (-1, 0..100), row 0 at the map's bottom.
        resolution: m per cell; origin: ``(x, y)`` of the bottom-left cell corner, m.
    """
    yaml_path = Path(yaml_path)
    data = np.asarray(data)
    image = np.full(data.shape, 205, np.uint8)
    image[(data >= 0) & (data < 50)] = 254
    image[data >= 50] = 0
    pgm = yaml_path.with_suffix(".pgm")
    write_pgm(pgm, np.flipud(image))  # image row 0 is the top of the map
    meta = {"image": pgm.name, "resolution": float(resolution),
            "origin": [float(origin[0]), float(origin[1]), 0.0],
            "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}
    yaml_path.write_text(yaml.safe_dump(meta, default_flow_style=None, sort_keys=False))
