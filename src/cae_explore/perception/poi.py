"""GDAE's points of interest (Cimurs et al., RA-L 2022), the baseline CAE is compared with.

Three extractors on the frontal 180 deg of the scan, with the thresholds of GDAE's
published code, stated in metres and degrees so that they apply to any scan
geometry instead of GDAE's hard-wired 1440-beam indexing:

1. gap: consecutive hits differ by more than ``gap_jump`` (both nearer than ``gap_max``)
   -> a point at their mean range and mean angle;
2. free space: a run wider than ``free_run_deg`` of hits with ``free_min < r < free_max``
   -> a point at ``free_distance`` in the middle of the run;
3. open: a run wider than ``open_run_deg`` of readings at or beyond ``open_min`` (or with
   no return) -> a point at the nearer edge range (``open_min`` if both edges are open),
   mid-angle.

Ranges are capped at the sensor's range_max.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_number
from .clusters import Candidates, _runs


@dataclass(frozen=True)
class PoiParams:
    """GDAE's POI thresholds (values from GDAE's published code)."""

    fov_deg: float = 180.0
    gap_jump: float = 1.5
    gap_max: float = 8.5
    free_run_deg: float = 8.75
    free_min: float = 4.5
    free_max: float = 9.9
    free_distance: float = 4.0
    open_run_deg: float = 12.5
    open_min: float = 6.9

    def __post_init__(self):
        for name in ("gap_jump", "gap_max", "free_min", "free_max", "free_distance", "open_min"):
            check_number(f"poi.{name}", getattr(self, name), 0, 1000, "m", low_open=True)
        for name in ("fov_deg", "free_run_deg", "open_run_deg"):
            check_number(f"poi.{name}", getattr(self, name), 0, 360, "deg", low_open=True)


def gdae_points(beams, params=PoiParams()):
    """GDAE's POIs for one :class:`~cae_explore.perception.scan.Beams`, robot frame."""
    half = math.radians(params.fov_deg) / 2
    front = np.abs(beams.angle) <= half
    a, r = beams.angle[front], beams.range[front]
    hit, open_ = beams.hit[front], beams.open[front]
    cap = beams.range_max
    pts = []
    # 1. gaps between consecutive hits
    both = hit[:-1] & hit[1:]
    with np.errstate(invalid="ignore"):  # inf - inf between open beams
        step = np.abs(np.diff(r))
    jump = both & (step > params.gap_jump) & (r[:-1] < params.gap_max) & (
        r[1:] < params.gap_max)
    for i in np.nonzero(jump)[0]:
        pts.append(_polar(0.5 * (r[i] + r[i + 1]), 0.5 * (a[i] + a[i + 1])))
    # 2. free space runs
    free = hit & (r > params.free_min) & (r < params.free_max)
    for first, last in _runs(free):
        if a[last] - a[first] > math.radians(params.free_run_deg):
            pts.append(_polar(min(params.free_distance, cap), 0.5 * (a[first] + a[last])))
    # 3. open runs
    far = open_ | (hit & (r >= params.open_min))
    for first, last in _runs(far):
        if a[last] - a[first] > math.radians(params.open_run_deg):
            edges = [r[k] for k in (first - 1, last + 1) if 0 <= k < len(r) and hit[k]]
            dist = min(edges) if edges else params.open_min
            pts.append(_polar(min(dist, cap), 0.5 * (a[first] + a[last])))
    if not pts:
        return Candidates(np.zeros((0, 2)), np.zeros(0, np.int64), 0)
    xy = beams.origin + np.array(pts)
    return Candidates(xy, np.full(len(xy), 2), len(xy))


def _polar(r, a):
    return np.array([r * math.cos(a), r * math.sin(a)])
