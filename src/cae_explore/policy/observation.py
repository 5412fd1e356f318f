"""The policy's observation, built from any LaserScan, and its action scaling.

Layout (:func:`observation_layout`, written into every model card), 25 float32 values, or
45 with ``motion_cue``, and 5 more per tracked person with ``people``:

* ``bins`` (20) minimum ranges over equal angular bins of the frontal 180 deg, left to
  right is counter-clockwise from -90 deg to +90 deg, capped at ``range_cap`` and divided
  by it (no return reads 1, as does a bin with no valid reading);
* with ``motion_cue`` only: the same bins of the scan ``motion_lag`` s before (the
  difference to the first 20 shows what moves; :class:`MotionCue` keeps them);
* goal distance, capped at ``goal_cap`` and divided by it;
* cos and sin of the goal bearing (no jump at +-pi, where DRL-robot-navigation's single
  angle input makes robots oscillate);
* the previous action, v / v_max and w / w_max;
* with ``people`` = K > 0 only: the K nearest of the laser tracker's people within
  ``people_range`` (nearest first), each as its position ``x / people_range``,
  ``y / people_range`` and its velocity ``vx / people_speed``, ``vy / people_speed``
  (clipped to [-1, 1]) in the robot frame, and 1 (present); an empty slot is five zeros.
  Last, so that a model without them is a model with zero weights on them
  (:func:`widen_first_layer`).

Built from the scan's own angle metadata (through
:func:`~cae_explore.perception.check_scan`), so 180, 240, 270 and 360 deg scans of one scene
give the same bins.
"""
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..frames import to_local
from ..params import check_bool, check_int, check_number

OBSERVATION_LAYOUT = "20 frontal min-range bins / range_cap, goal distance / goal_cap, " \
                     "cos(goal bearing), sin(goal bearing), v / v_max, w / w_max"
MOTION_LAYOUT = "20 frontal min-range bins / range_cap, the same bins {lag:g} s before, " \
                "goal distance / goal_cap, cos(goal bearing), sin(goal bearing), " \
                "v / v_max, w / w_max"
PEOPLE_LAYOUT = ", the {k} nearest tracked people within {range:g} m, each x / {range:g}, " \
                "y / {range:g}, vx / {speed:g}, vy / {speed:g} (robot frame), present"
PERSON_SIZE = 5  # values per tracked person


def observation_layout(params):
    """The layout string of :class:`ObservationParams` ``params`` (model cards, loading)."""
    layout = MOTION_LAYOUT.format(lag=params.motion_lag) if params.motion_cue \
        else OBSERVATION_LAYOUT
    if params.people:
        layout += PEOPLE_LAYOUT.format(k=params.people, range=params.people_range,
                                       speed=params.people_speed)
    return layout


@dataclass(frozen=True)
class ObservationParams:
    """Attributes:
        bins: number of laser bins over the frontal field (DRL-robot-navigation: 20).
        fov_deg: the frontal field, deg.
        range_cap: ranges are capped here, m (our choice; the URG-04LX reaches 5.6 m).
        goal_cap: goal distances are capped here, m (our choice).
        v_max: forward speed of action +1, m/s; w_max: turn rate of action +-1, rad/s
            (our choice, inside the TurtleBot2 limits: 0.7 m/s, pi rad/s).
        motion_cue: also give the bins of an earlier scan (our choice, off in the models
            trained without it); motion_lag: how much earlier, s (0.1: the training step).
        people: how many of the tracker's people the policy sees (0: none, the layout of
            the models trained without them); people_range: m, farther people are left
            out, positions are divided by it; people_speed: m/s, velocities are divided
            by it (our choices: 4, 5 m, 2 m/s, a fast walk and then some, where used).
    """

    bins: int = 20
    fov_deg: float = 180.0
    range_cap: float = 5.0
    goal_cap: float = 10.0
    v_max: float = 0.5
    w_max: float = 1.0
    motion_cue: bool = False
    motion_lag: float = 0.1
    people: int = 0
    people_range: float = 5.0
    people_speed: float = 2.0

    def __post_init__(self):
        check_bool("observation.motion_cue", self.motion_cue)
        check_number("observation.motion_lag", self.motion_lag, 0, 1, "s", low_open=True)
        if self.bins != 20 and self.motion_cue:
            raise ParameterError("observation.motion_cue: the layout has 20 bins; "
                                 f"got bins = {self.bins}")
        check_int("observation.bins", self.bins, 1, 1000)
        check_number("observation.fov_deg", self.fov_deg, 1, 360, "deg")
        check_number("observation.range_cap", self.range_cap, 0, 100, "m", low_open=True)
        check_number("observation.goal_cap", self.goal_cap, 0, 1000, "m", low_open=True)
        check_number("observation.v_max", self.v_max, 0, 10, "m/s", low_open=True)
        check_number("observation.w_max", self.w_max, 0, 20, "rad/s", low_open=True)
        check_int("observation.people", self.people, 0, 64)
        check_number("observation.people_range", self.people_range, 0, 100, "m",
                     low_open=True)
        check_number("observation.people_speed", self.people_speed, 0, 20, "m/s",
                     low_open=True)

    @property
    def size(self):
        return self.bins * (2 if self.motion_cue else 1) + 5 + PERSON_SIZE * self.people

    def bounds(self):
        """``(low, high)`` ``(size,)`` float32: bins and goal distance in [0, 1], cos, sin
        and the previous turn in [-1, 1], the previous speed in [0, 1], people's positions
        and velocities in [-1, 1] and presence in [0, 1]."""
        base = self.size - PERSON_SIZE * self.people
        low = np.concatenate([np.zeros(base - 4), [-1, -1, 0, -1],
                              np.tile([-1, -1, -1, -1, 0], self.people)])
        return low.astype(np.float32), np.ones(self.size, np.float32)


def laser_bins(beams, params):
    """``(bins,)`` capped, normalised minimum ranges of the frontal field (see module doc)."""
    half = math.radians(params.fov_deg) / 2
    width = 2 * half / params.bins
    index = beams.by_layout(("laser_bins", half, width),
                            lambda angle: np.floor((angle + half) / width).astype(np.int64))
    hit_index = index[beams.hit]
    pts = beams.points()  # hits, from the robot centre (the laser may sit off it)
    dist = np.hypot(pts[:, 0], pts[:, 1])
    inside = (hit_index >= 0) & (hit_index < params.bins)
    out = np.full(params.bins, params.range_cap)
    np.minimum.at(out, hit_index[inside], dist[inside])
    return np.minimum(out, params.range_cap) / params.range_cap


class MotionCue:
    """The bins of the scans of the last second, to give the policy those of an earlier
    one. The training environment and the driver both use it, at their own scan rates."""

    def __init__(self, params):
        self.params = params
        self._history = deque()  # (stamp s, bins)

    def reset(self):
        self._history.clear()

    def earlier(self, stamp, bins):
        """Record ``bins`` of the scan at ``stamp`` (s); return those of the newest scan at
        least ``motion_lag`` s older, else of the oldest kept (the first scan: ``bins``)."""
        if self._history and stamp < self._history[-1][0]:
            self._history.clear()  # the clock went back: a new run
        self._history.append((stamp, bins))
        while self._history[0][0] < stamp - 1.0 - self.params.motion_lag:
            self._history.popleft()
        due = stamp - self.params.motion_lag + 1e-6
        for t, old in reversed(self._history):
            if t <= due:
                return old
        return self._history[0][1]


def people_features(people, pose, params):
    """``(PERSON_SIZE * params.people,)``: the nearest ``params.people`` of ``people``
    (objects with ``position`` and ``velocity`` ``(2,)``, m and m/s, in the frame of
    ``pose`` ``(x, y, yaw)``, the robot's) within ``people_range``, nearest first, as the
    module doc lays them out."""
    out = np.zeros((params.people, PERSON_SIZE))
    if not people:
        return out.ravel()
    xy = to_local(pose, np.array([p.position for p in people], np.float64).reshape(-1, 2))
    vel = to_local((0.0, 0.0, pose[2]), np.array([p.velocity for p in people],
                                                  np.float64).reshape(-1, 2))  # a rotation
    dist = np.hypot(xy[:, 0], xy[:, 1])
    order = [i for i in np.argsort(dist, kind="stable") if dist[i] <= params.people_range]
    for slot, i in enumerate(order[:params.people]):
        out[slot, :2] = xy[i] / params.people_range
        out[slot, 2:4] = np.clip(vel[i] / params.people_speed, -1.0, 1.0)
        out[slot, 4] = 1.0
    return out.ravel()


def observe(beams, goal_xy, previous_action, params=ObservationParams(), motion=None,
            stamp=None, people=None, pose=None):
    """The observation vector.

    Args:
        beams: :class:`~cae_explore.perception.Beams`.
        goal_xy: goal in the robot frame ``(x, y)``, m.
        previous_action: ``(v, w)`` last commanded, m/s and rad/s.
        motion, stamp: with ``params.motion_cue``, the caller's :class:`MotionCue` and the
            scan's time, s.
        people, pose: with ``params.people``, the tracker's people (``position``,
            ``velocity``) and the robot's pose ``(x, y, yaw)``, in the tracker's frame.
    Returns:
        ``(params.size,)`` float32.
    """
    gx, gy = float(goal_xy[0]), float(goal_xy[1])
    d = math.hypot(gx, gy)
    bearing = math.atan2(gy, gx)
    v, w = previous_action
    tail = [min(d, params.goal_cap) / params.goal_cap, math.cos(bearing), math.sin(bearing),
            v / params.v_max, w / params.w_max]
    bins = laser_bins(beams, params)
    parts = [bins]
    if params.motion_cue:
        if motion is None or stamp is None:
            raise ParameterError("observe: a motion-cue observation needs the MotionCue and "
                                 "the scan's stamp")
        parts.append(motion.earlier(stamp, bins))
    parts.append(tail)
    if params.people:
        if people is None or pose is None:
            raise ParameterError("observe: an observation with people needs the tracker's "
                                 "people and the robot's pose")
        parts.append(people_features(people, pose, params))
    return np.concatenate(parts).astype(np.float32)


def widen_first_layer(weights, params):
    """The first layer's weights ``(H, n)`` of a model whose observation had ``n``
    inputs, widened to ``params.size`` with zero weights on the new inputs (the people,
    last in the layout): the wider model acts as the narrower one did, and a transfer
    starts from it. Raises :class:`ParameterError` when ``n`` is not the size of
    ``params`` without its people."""
    weights = np.asarray(weights)
    base = params.size - PERSON_SIZE * params.people
    if weights.shape[1] == params.size:
        return weights
    if weights.shape[1] != base:
        raise ParameterError(f"widen_first_layer: the layer takes {weights.shape[1]} inputs; "
                             f"the observation has {params.size}, {base} without its people")
    extra = np.zeros((weights.shape[0], params.size - base), weights.dtype)
    return np.concatenate([weights, extra], axis=1)


def scale_action(action, params=ObservationParams()):
    """Network output in [-1, 1]^2 -> ``(v, w)``: v in [0, v_max], w in [-w_max, w_max]."""
    a0 = min(max(float(action[0]), -1.0), 1.0)
    a1 = min(max(float(action[1]), -1.0), 1.0)
    return (a0 + 1.0) / 2.0 * params.v_max, a1 * params.w_max


def unscale_action(v, w, params=ObservationParams()):
    """``(v, w)`` (m/s, rad/s) -> the network output ``(2,)`` float32 that
    :func:`scale_action` maps to it (for commands within the limits): the privileged
    planners' commands as actions."""
    return np.array([2.0 * v / params.v_max - 1.0, w / params.w_max], np.float32)
