"""Any planar laser scan -> checked beams in the robot frame, and a canonical binned view.

Nothing here is tied to one sensor: the beam count, field of view, sign of the angle
increment, range limits and the laser's mount pose all come from the scan and its
parameters. Readings are sorted into three kinds, as REP 117 defines them:

* ``hit``: finite, inside [range_min, range_max] and above 0: a surface was seen;
* ``open``: ``+inf`` or beyond range_max: nothing within range along that beam;
* ``invalid``: NaN, negative, zero, ``-inf`` or below range_min: no information (many
  drivers that predate REP 117 report 0 for "no echo"; it is never a surface at the lens).
"""
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import CaeError

TWO_PI = 2.0 * math.pi


class ScanError(CaeError, ValueError):
    """A scan cannot be used at all (bad geometry fields, empty, inconsistent lengths)."""


class ScanGeometry:
    """What a scan's layout alone fixes, computed once and shared by every scan with it.

    A laser sends scans of one layout (first angle, increment, beam count, mount pose) for
    as long as it runs; their beam angles, sort order, cosines and sines, and which
    angular bin each beam falls in are the same every time.

    Attributes:
        angle: ``(N,)`` sorted robot-frame beam angles, rad, in [-pi, pi) (read-only).
        order: ``(N,)`` indices that sort the scan's readings into that order, or None
            when they come sorted (most lasers).
        cos, sin: ``(N,)`` of ``angle`` (read-only).
    """

    def __init__(self, angle_min, angle_increment, n, mount):
        mx, my, myaw, upside_down = mount
        angle = angle_min + angle_increment * np.arange(n)
        if upside_down:
            angle = -angle
        angle = angle + myaw
        angle = (angle + math.pi) % TWO_PI - math.pi
        self.order = None
        if n > 1 and not np.all(angle[1:] > angle[:-1]):
            self.order = np.argsort(angle, kind="stable")
            angle = angle[self.order]
        self.angle, self.cos, self.sin = angle, np.cos(angle), np.sin(angle)
        for array in (self.angle, self.cos, self.sin):
            array.flags.writeable = False
        self._memo = {}

    def memo(self, key, compute):
        """``compute(angle)`` once per ``key`` (a binning of these beams, say); treat the
        result as read-only, every scan of the layout shares it."""
        value = self._memo.get(key)
        if value is None:
            value = self._memo[key] = compute(self.angle)
        return value


@lru_cache(maxsize=16)
def scan_geometry(angle_min, angle_increment, n, mount):
    """The shared :class:`ScanGeometry` of a layout (``mount`` ``(x, y, yaw, upside_down)``)."""
    return ScanGeometry(angle_min, angle_increment, n, mount)


@dataclass(frozen=True)
class Beams:
    """A checked scan in the robot frame, beams sorted by angle (counter-clockwise).

    Attributes:
        angle: ``(N,)`` beam angle in the robot frame, rad, in [-pi, pi).
        range: ``(N,)`` float64 range, m (``inf`` where open, NaN where invalid).
        hit, open: ``(N,)`` bool masks (see the module docstring).
        origin: ``(2,)`` laser position in the robot frame, m.
        range_max: m.
        geometry: the :class:`ScanGeometry` behind ``angle`` (None: built on demand).
    """

    angle: np.ndarray
    range: np.ndarray
    hit: np.ndarray
    open: np.ndarray
    origin: np.ndarray
    range_max: float
    geometry: ScanGeometry = None

    def points(self):
        """``(H, 2)`` robot-frame points of the hit beams, m (computed once, read-only)."""
        cached = self.__dict__.get("_points")
        if cached is None:
            r = self.range[self.hit]
            if self.geometry is not None:  # the layout's cosines and sines, computed once
                cos, sin = self.geometry.cos[self.hit], self.geometry.sin[self.hit]
            else:
                a = self.angle[self.hit]
                cos, sin = np.cos(a), np.sin(a)
            cached = np.empty((len(r), 2))
            np.multiply(r, cos, out=cached[:, 0])
            np.multiply(r, sin, out=cached[:, 1])
            cached += self.origin
            cached.flags.writeable = False
            self.__dict__["_points"] = cached  # the explorer asks several times per scan
        return cached

    def by_layout(self, key, compute):
        """``compute(angle)``, once per layout and ``key`` when the scan's geometry is known
        (shared, read-only: see :meth:`ScanGeometry.memo`), else for these beams alone."""
        if self.geometry is None:
            return compute(self.angle)
        return self.geometry.memo(key, compute)


def check_scan(angle_min, angle_increment, range_min, range_max, ranges, angle_max=None,
               mount=(0.0, 0.0, 0.0)):
    """Check a LaserScan's fields and return its :class:`Beams` in the robot frame.

    Args:
        angle_min, angle_increment: first beam angle and signed spacing, rad.
        range_min, range_max: valid range, m.
        ranges: ``(N,)`` readings, m.
        angle_max: last beam angle, rad; when given, it must agree with N within one beam.
        mount: laser pose on the robot ``(x, y, yaw)`` or ``(x, y, yaw, upside_down)``, m
            and rad. ``upside_down`` true: the laser is rolled over (about its own x
            axis), so its beam angles are mirrored (left becomes right) before the yaw.
    Raises:
        ScanError: naming the field that makes the scan unusable.
    """
    ranges = np.asarray(ranges, dtype=np.float64).ravel()
    n = len(ranges)
    if n == 0:
        raise ScanError("scan has no ranges")
    for name, value in (("angle_min", angle_min), ("angle_increment", angle_increment),
                        ("range_min", range_min), ("range_max", range_max)):
        if not math.isfinite(value):
            raise ScanError(f"scan {name} is not finite: {value}")
    if angle_increment == 0 and n > 1:
        raise ScanError("scan angle_increment is 0 with more than one beam")
    if abs(angle_increment) * (n - 1) > TWO_PI + abs(angle_increment):
        raise ScanError(f"scan covers {abs(angle_increment) * (n - 1):.3f} rad (> 2 pi): "
                        f"{n} beams at {angle_increment} rad")
    if not 0 <= range_min < range_max:
        raise ScanError(f"scan range limits are wrong: range_min {range_min}, range_max {range_max}")
    if angle_max is not None and n > 1:
        if not math.isfinite(angle_max):
            raise ScanError(f"scan angle_max is not finite: {angle_max}")
        expected = (angle_max - angle_min) / angle_increment + 1
        if abs(expected - n) > 1.01:
            raise ScanError(f"scan has {n} ranges but its angles describe {expected:.1f} beams "
                            f"(angle_min {angle_min}, angle_max {angle_max}, increment "
                            f"{angle_increment})")
    mx, my, myaw = (float(v) for v in mount[:3])
    upside_down = len(mount) > 3 and bool(mount[3])
    geometry = scan_geometry(float(angle_min), float(angle_increment), n,
                             (mx, my, myaw, upside_down))
    if geometry.order is not None:  # most scans need no sorting
        ranges = ranges[geometry.order]
    # (Comparisons with NaN are quietly false: no floating-point warning to silence.)
    finite, within = np.isfinite(ranges), ranges <= range_max
    hit = finite & within & (ranges >= range_min) & (ranges > 0)
    open_ = (ranges == np.inf) | (finite & ~within)
    rng = np.where(hit, ranges, np.where(open_, np.inf, np.nan))
    return Beams(angle=geometry.angle, range=rng, hit=hit, open=open_,
                 origin=np.array([mx, my]), range_max=float(range_max), geometry=geometry)


def bin_scan(beams, bin_width, fov):
    """A canonical view of the scan: the nearest hit in each fixed angular bin.

    Bins are ``bin_width`` rad wide, edges at whole multiples of it from straight ahead,
    and cover the frontal ``fov`` rad. Scans of one scene at any beam count and angle order
    give the same bins up to where the beams fell inside them.

    Returns:
        ``(centre (B,), range (B,), state (B,))``: bin centre angles in the robot frame
        (rad, read-only), nearest hit range (m, ``inf`` where none), and state ``1`` hit,
        ``0`` open (only open beams), ``-1`` unseen (no beam, or only invalid ones).
    """
    centre, index, inside, fill = beams.by_layout(
        ("bin_scan", bin_width, fov), lambda angle: _bin_layout(angle, bin_width, fov))
    nearest = np.empty(len(centre))
    nearest.fill(np.inf)
    hit = inside & beams.hit
    np.minimum.at(nearest, index[hit], beams.range[hit])
    has_open = np.zeros(len(centre), bool)
    has_open[index[inside & beams.open]] = True
    state = np.where(np.isfinite(nearest), 1, np.where(has_open, 0, -1))
    if fill is not None:  # bins no beam fell into take the nearest beam's reading
        covered, j = fill
        nearest[covered] = np.where(beams.hit[j], beams.range[j], np.inf)
        state[covered] = np.where(beams.hit[j], 1, np.where(beams.open[j], 0, -1))
    return centre, nearest, state


def _bin_layout(angle, bin_width, fov):
    """What :func:`bin_scan` needs of the beam angles alone: ``(centre, index, inside,
    fill)``, ``fill`` None or ``(covered (B,) bool, j (C,))``: the bins inside the scan's
    coverage that no beam fell into (a sensor coarser than the bins) and the nearest beam
    of each (nearest-neighbour resampling)."""
    half = int(round(fov / 2 / bin_width))
    centre = bin_centres(bin_width, fov)[0]
    index = np.floor(angle / bin_width).astype(np.int64) + half
    inside = (index >= 0) & (index < len(centre))
    empty = np.ones(len(centre), bool)
    empty[index[inside]] = False
    fill = None
    if len(angle) > 1 and empty.any():
        spacing = np.median(np.diff(angle))
        j = np.minimum(np.maximum(np.searchsorted(angle, centre), 1), len(angle) - 1)
        j -= (centre - angle[j - 1]) < (angle[j] - centre)
        covered = empty & (np.abs(angle[j] - centre) <= spacing)
        fill = (covered, j[covered])
    for array in (index, inside):
        array.flags.writeable = False
    return centre, index, inside, fill


@lru_cache(maxsize=16)
def bin_centres(bin_width, fov):
    """``(centre, cos, sin)`` ``(B,)`` of :func:`bin_scan`'s bins: centre angles (rad) and
    their cosines and sines, which depend on the bins alone (read-only)."""
    half = int(round(fov / 2 / bin_width))
    edges = np.arange(-half, half + 1) * bin_width
    centre = 0.5 * (edges[:-1] + edges[1:])
    out = (centre, np.cos(centre), np.sin(centre))
    for array in out:
        array.flags.writeable = False
    return out
