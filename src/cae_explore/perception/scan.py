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

import numpy as np

from ..errors import CaeError

TWO_PI = 2.0 * math.pi


class ScanError(CaeError, ValueError):
    """A scan cannot be used at all (bad geometry fields, empty, inconsistent lengths)."""


@dataclass(frozen=True)
class Beams:
    """A checked scan in the robot frame, beams sorted by angle (counter-clockwise).

    Attributes:
        angle: ``(N,)`` beam angle in the robot frame, rad, in [-pi, pi).
        range: ``(N,)`` float64 range, m (``inf`` where open, NaN where invalid).
        hit, open: ``(N,)`` bool masks (see the module docstring).
        origin: ``(2,)`` laser position in the robot frame, m.
        range_max: m.
    """

    angle: np.ndarray
    range: np.ndarray
    hit: np.ndarray
    open: np.ndarray
    origin: np.ndarray
    range_max: float

    def points(self):
        """``(H, 2)`` robot-frame points of the hit beams, m (computed once, read-only)."""
        cached = self.__dict__.get("_points")
        if cached is None:
            r = self.range[self.hit]
            a = self.angle[self.hit]
            cached = self.origin + np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
            cached.flags.writeable = False
            self.__dict__["_points"] = cached  # the explorer asks several times per scan
        return cached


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
    angle = angle_min + angle_increment * np.arange(n)
    if upside_down:
        angle = -angle
    angle = angle + myaw
    angle = (angle + math.pi) % TWO_PI - math.pi
    if n > 1 and not np.all(angle[1:] > angle[:-1]):  # most scans need no sorting
        order = np.argsort(angle, kind="stable")
        angle, ranges = angle[order], ranges[order]
    with np.errstate(invalid="ignore"):
        hit = (np.isfinite(ranges) & (ranges >= range_min) & (ranges <= range_max)
               & (ranges > 0))
        open_ = (ranges == np.inf) | (np.isfinite(ranges) & (ranges > range_max))
    rng = np.where(hit, ranges, np.where(open_, np.inf, np.nan))
    return Beams(angle=angle, range=rng, hit=hit, open=open_, origin=np.array([mx, my]),
                 range_max=float(range_max))


def bin_scan(beams, bin_width, fov):
    """A canonical view of the scan: the nearest hit in each fixed angular bin.

    Bins are ``bin_width`` rad wide, edges at whole multiples of it from straight ahead,
    and cover the frontal ``fov`` rad. Scans of one scene at any beam count and angle order
    give the same bins up to where the beams fell inside them.

    Returns:
        ``(centre (B,), range (B,), state (B,))``: bin centre angles in the robot frame
        (rad), nearest hit range (m, ``inf`` where none), and state ``1`` hit, ``0`` open
        (only open beams), ``-1`` unseen (no beam, or only invalid ones).
    """
    half = int(round(fov / 2 / bin_width))
    edges = np.arange(-half, half + 1) * bin_width
    centre = 0.5 * (edges[:-1] + edges[1:])
    index = np.floor(beams.angle / bin_width).astype(np.int64) + half
    inside = (index >= 0) & (index < len(centre))
    nearest = np.full(len(centre), np.inf)
    hit = inside & beams.hit
    np.minimum.at(nearest, index[hit], beams.range[hit])
    has_open = np.zeros(len(centre), bool)
    has_open[index[inside & beams.open]] = True
    state = np.where(np.isfinite(nearest), 1, np.where(has_open, 0, -1))
    # Bins that no beam fell into, inside the scan's coverage: a sensor coarser than the
    # bins. They take the nearest beam's reading (nearest-neighbour resampling).
    empty = np.ones(len(centre), bool)
    empty[index[inside]] = False
    if len(beams.angle) > 1 and empty.any():
        spacing = np.median(np.diff(beams.angle))
        j = np.minimum(np.maximum(np.searchsorted(beams.angle, centre), 1), len(beams.angle) - 1)
        j -= (centre - beams.angle[j - 1]) < (beams.angle[j] - centre)
        covered = empty & (np.abs(beams.angle[j] - centre) <= spacing)
        nearest[covered] = np.where(beams.hit[j[covered]], beams.range[j[covered]], np.inf)
        state[covered] = np.where(beams.hit[j[covered]], 1,
                                  np.where(beams.open[j[covered]], 0, -1))
    return centre, nearest, state
