"""The policy's observation, built from any LaserScan, and its action scaling.

Layout (``OBSERVATION_LAYOUT``, written into every model card), 25 float32 values:

* ``bins`` (20) minimum ranges over equal angular bins of the frontal 180 deg, left to
  right is counter-clockwise from -90 deg to +90 deg, capped at ``range_cap`` and divided
  by it (no return reads 1, as does a bin with no valid reading);
* goal distance, capped at ``goal_cap`` and divided by it;
* cos and sin of the goal bearing (no jump at +-pi, where DRL-robot-navigation's single
  angle input makes robots oscillate);
* the previous action, v / v_max and w / w_max.

Built from the scan's own angle metadata (through
:func:`~cae_explore.perception.check_scan`), so 180, 240, 270 and 360 deg scans of one scene
give the same bins.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_int, check_number

OBSERVATION_LAYOUT = "20 frontal min-range bins / range_cap, goal distance / goal_cap, " \
                     "cos(goal bearing), sin(goal bearing), v / v_max, w / w_max"


@dataclass(frozen=True)
class ObservationParams:
    """Attributes:
        bins: number of laser bins over the frontal field (DRL-robot-navigation: 20).
        fov_deg: the frontal field, deg.
        range_cap: ranges are capped here, m (our choice; the URG-04LX reaches 5.6 m).
        goal_cap: goal distances are capped here, m (our choice).
        v_max: forward speed of action +1, m/s; w_max: turn rate of action +-1, rad/s
            (our choice, inside the TurtleBot2 limits: 0.7 m/s, pi rad/s).
    """

    bins: int = 20
    fov_deg: float = 180.0
    range_cap: float = 5.0
    goal_cap: float = 10.0
    v_max: float = 0.5
    w_max: float = 1.0

    def __post_init__(self):
        check_int("observation.bins", self.bins, 1, 1000)
        check_number("observation.fov_deg", self.fov_deg, 1, 360, "deg")
        check_number("observation.range_cap", self.range_cap, 0, 100, "m", low_open=True)
        check_number("observation.goal_cap", self.goal_cap, 0, 1000, "m", low_open=True)
        check_number("observation.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("observation.w_max", self.w_max, 0, 20, "rad/s", low_open=True)

    @property
    def size(self):
        return self.bins + 5


def laser_bins(beams, params):
    """``(bins,)`` capped, normalised minimum ranges of the frontal field (see module doc)."""
    half = math.radians(params.fov_deg) / 2
    width = 2 * half / params.bins
    index = np.floor((beams.angle + half) / width).astype(np.int64)
    hit_index = index[beams.hit]
    pts = beams.points()  # hits, from the robot centre (the laser may sit off it)
    dist = np.hypot(pts[:, 0], pts[:, 1])
    inside = (hit_index >= 0) & (hit_index < params.bins)
    out = np.full(params.bins, params.range_cap)
    np.minimum.at(out, hit_index[inside], dist[inside])
    return np.minimum(out, params.range_cap) / params.range_cap


def observe(beams, goal_xy, previous_action, params=ObservationParams()):
    """The observation vector.

    Args:
        beams: :class:`~cae_explore.perception.Beams`.
        goal_xy: goal in the robot frame ``(x, y)``, m.
        previous_action: ``(v, w)`` last commanded, m/s and rad/s.
    Returns:
        ``(params.size,)`` float32.
    """
    gx, gy = float(goal_xy[0]), float(goal_xy[1])
    d = math.hypot(gx, gy)
    bearing = math.atan2(gy, gx)
    v, w = previous_action
    tail = [min(d, params.goal_cap) / params.goal_cap, math.cos(bearing), math.sin(bearing),
            v / params.v_max, w / params.w_max]
    return np.concatenate([laser_bins(beams, params), tail]).astype(np.float32)


def scale_action(action, params=ObservationParams()):
    """Network output in [-1, 1]^2 -> ``(v, w)``: v in [0, v_max], w in [-w_max, w_max]."""
    a0 = min(max(float(action[0]), -1.0), 1.0)
    a1 = min(max(float(action[1]), -1.0), 1.0)
    return (a0 + 1.0) / 2.0 * params.v_max, a1 * params.w_max
