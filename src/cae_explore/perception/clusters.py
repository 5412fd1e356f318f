"""CAE's candidate local goals from one scan (the paper's Algorithm 1, reconstructed).

1. Normalise the ranges by range_max and keep the hits inside a range window.
2. Cluster their points (DBSCAN: :mod:`.dbscan`, scikit-learn's labels without its
   per-call overhead); each cluster gives a candidate in the
   direction of its centroid, pulled toward the robot by a scale ratio, so it lies in the
   free space in front of that structure.
3. Every run of open bins (``inf`` / over range) wider than a threshold gives a candidate
   in the middle of the run (the paper's handling of readings beyond range).
4. Candidates without clearance for the robot, or without line of sight in this scan, are
   dropped.

The paper's equations and thresholds are lost; every number below is our choice unless
its docstring says where it comes from. The scan is first reduced to canonical angular
bins (:func:`~cae_explore.perception.scan.bin_scan`) so that the result does not depend
on the sensor's beam count or angle order.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_int, check_number
from ..robot import TURTLEBOT2
from .dbscan import dbscan_labels
from .scan import bin_centres, bin_scan


@dataclass(frozen=True)
class ClusterParams:
    """Parameters of CAE's candidate generation (all our choice; the paper gives none).

    Attributes:
        fov_deg: frontal field used for candidates, deg (180, as GDAE's POIs).
        bin_deg: canonical bin width, deg.
        window_min, window_max: normalised range window r / range_max for clustering.
        eps: DBSCAN neighbourhood radius, m.
        min_samples: DBSCAN core size, bins.
        scale: candidate = scale x centroid (the paper's "pre-defined proportion"), (0, 1).
        open_run_deg: narrowest run of open bins that makes a candidate, deg.
        open_distance: distance of an open-run candidate from the laser, m (capped at
            scale x range_max).
        robot_radius: m. clearance_margin: extra free space round a candidate, m.
        sight_margin: extra free space along the way to a candidate, m.
    """

    fov_deg: float = 180.0
    bin_deg: float = 1.0
    window_min: float = 0.3
    window_max: float = 0.95
    eps: float = 0.5
    min_samples: int = 3
    scale: float = 0.6
    open_run_deg: float = 10.0
    open_distance: float = 3.0
    robot_radius: float = TURTLEBOT2.radius
    clearance_margin: float = 0.15
    sight_margin: float = 0.03

    def __post_init__(self):
        check_number("clusters.fov_deg", self.fov_deg, 10, 360, "deg")
        check_number("clusters.bin_deg", self.bin_deg, 0.05, 10, "deg")
        check_number("clusters.window_min", self.window_min, 0, 1)
        check_number("clusters.window_max", self.window_max, self.window_min, 1, low_open=True)
        check_number("clusters.eps", self.eps, 0, 10, "m", low_open=True)
        check_int("clusters.min_samples", self.min_samples, 1, 1000)
        check_number("clusters.scale", self.scale, 0, 1, low_open=True, high_open=True)
        check_number("clusters.open_run_deg", self.open_run_deg, 0, 360, "deg", low_open=True)
        check_number("clusters.open_distance", self.open_distance, 0, 100, "m", low_open=True)
        check_number("clusters.robot_radius", self.robot_radius, 0, 5, "m", low_open=True)
        check_number("clusters.clearance_margin", self.clearance_margin, 0, 5, "m")
        check_number("clusters.sight_margin", self.sight_margin, 0, 5, "m")


@dataclass(frozen=True)
class Candidates:
    """Candidates from one scan, robot frame. ``kind``: 0 cluster, 1 open run.

    ``generated`` counts the candidates before the clearance and sight filters.
    """

    xy: np.ndarray
    kind: np.ndarray
    generated: int


def cluster_candidates(beams, params=ClusterParams()):
    """CAE candidates for one :class:`~cae_explore.perception.scan.Beams`."""
    width, fov = math.radians(params.bin_deg), math.radians(params.fov_deg)
    centre, rng, state = bin_scan(beams, width, fov)
    origin = beams.origin
    out, kinds = [], []

    # 2. clusters of hits inside the normalised range window
    norm = rng / beams.range_max
    keep = (state == 1) & (norm >= params.window_min) & (norm <= params.window_max)
    if np.count_nonzero(keep) >= params.min_samples:
        _, cos, sin = bin_centres(width, fov)
        pts = np.stack([rng[keep] * cos[keep], rng[keep] * sin[keep]], 1)
        labels = dbscan_labels(pts, params.eps, params.min_samples)
        for label in range(labels.max() + 1):
            members = pts[labels == label]  # (mean(axis=0)'s own sum and divide, less its overhead)
            out.append(params.scale * (np.add.reduce(members, axis=0) / len(members)))
            kinds.append(0)

    # 3. runs of open bins
    run_bins = int(math.ceil(params.open_run_deg / params.bin_deg))
    reach = min(params.open_distance, params.scale * beams.range_max)
    for first, last in _runs(state == 0):
        if last - first + 1 >= run_bins:
            a = 0.5 * (centre[first] + centre[last])
            out.append(np.array([reach * math.cos(a), reach * math.sin(a)]))
            kinds.append(1)

    if not out:
        return Candidates(np.zeros((0, 2)), np.zeros(0, np.int64), 0)
    xy = origin + np.array(out)
    kinds = np.array(kinds)
    ok = _clear_and_visible(xy, origin, beams.points(), params)
    ok &= _seen_along(xy - origin, centre, rng, state, width, params)
    return Candidates(xy[ok], kinds[ok], len(xy))


def _runs(mask):
    """``(first, last)`` index pairs of the runs of True in a 1-D bool array."""
    padded = np.concatenate([[False], mask, [False]])
    edges = (padded[1:] != padded[:-1]).nonzero()[0]  # a run's first index, then one past it
    return list(zip(edges[::2], edges[1::2] - 1))


def _clear_and_visible(xy, origin, points, params):
    """Candidates with clearance round them and a free corridor from the laser to them.

    ``xy`` ``(C, 2)`` candidates and ``points`` ``(H, 2)`` hits, robot frame, m. Distances
    are compared squared, on ``(H, C)`` arrays per axis, over the hits near enough to the
    laser to matter (farther than every candidate plus the margins, none can).
    """
    if len(points) == 0:
        return np.ones(len(xy), bool)
    r = params.robot_radius
    e = xy - origin
    length2 = np.maximum(e[:, 0] ** 2 + e[:, 1] ** 2, 1e-12)
    rel_x, rel_y = points[:, 0] - origin[0], points[:, 1] - origin[1]
    limit = math.sqrt(length2.max()) + r + max(params.clearance_margin, params.sight_margin)
    near = rel_x * rel_x + rel_y * rel_y <= limit * limit
    if not near.any():
        return np.ones(len(xy), bool)
    rx, ry = rel_x[near][:, None], rel_y[near][:, None]
    dx, dy = rx - e[:, 0], ry - e[:, 1]
    clear = np.minimum.reduce(dx * dx + dy * dy, axis=0) >= (r + params.clearance_margin) ** 2
    # Distance from every hit to every segment laser -> candidate.
    u = np.minimum(np.maximum((rx * e[:, 0] + ry * e[:, 1]) / length2, 0.0), 1.0)
    dx, dy = rx - u * e[:, 0], ry - u * e[:, 1]
    visible = np.minimum.reduce(dx * dx + dy * dy, axis=0) >= (r + params.sight_margin) ** 2
    return clear & visible


def _seen_along(rel, centre, rng, state, width, params):
    """The bin a candidate lies in was observed (not unseen) and reaches past it."""
    d = np.hypot(rel[:, 0], rel[:, 1])
    a = np.arctan2(rel[:, 1], rel[:, 0])
    index = np.minimum(np.maximum(np.rint((a - centre[0]) / width).astype(np.int64), 0),
                       len(centre) - 1)
    return (state[index] != -1) & (rng[index] > d + params.robot_radius)
