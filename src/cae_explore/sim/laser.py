"""Simulated 2D laser: geometry, noise, dropout and the profiles of two Hokuyo scanners."""
import math
from dataclasses import dataclass, fields, replace

import numpy as np

from ..errors import ParameterError
from ..params import check_choice, check_int, check_number


@dataclass(frozen=True)
class LaserParams:
    """A planar laser scanner, in the terms of ``sensor_msgs/LaserScan``.

    Attributes:
        beams: number of readings per scan (>= 2).
        angle_min, angle_max: first and last beam angle in the laser frame, rad,
            counter-clockwise; ``angle_max < angle_min`` gives a negative increment.
        range_min, range_max: valid measurement range, m.
        noise_std: standard deviation of Gaussian range noise, m (0 = exact).
        dropout: probability that a beam returns nothing (reported as NaN, REP 117), [0, 1].
        rate_hz: scans per second, Hz (what the ROS node publishes at).
        over_range: what a beam with no return within range_max reads: ``"inf"`` (as the
            Hokuyo drivers report, REP 117) or ``"range_max"`` (as some simulators do).
        mount_x, mount_y, mount_yaw: laser pose on the robot's base_link, m and rad.
    """

    beams: int = 683
    angle_min: float = -math.radians(120.0)
    angle_max: float = math.radians(120.0)
    range_min: float = 0.02
    range_max: float = 5.6
    noise_std: float = 0.0
    dropout: float = 0.0
    rate_hz: float = 10.0
    over_range: str = "inf"
    mount_x: float = 0.0
    mount_y: float = 0.0
    mount_yaw: float = 0.0

    def __post_init__(self):
        check_int("laser.beams", self.beams, 2, 100000)
        check_number("laser.angle_min", self.angle_min, -2 * math.pi, 2 * math.pi, "rad")
        check_number("laser.angle_max", self.angle_max, -2 * math.pi, 2 * math.pi, "rad")
        fov = abs(self.angle_max - self.angle_min)
        if fov == 0 or fov > 2 * math.pi + 1e-9:
            raise ParameterError(
                f"laser: field of view |angle_max - angle_min| = {fov:g} rad must be in (0, 2 pi]")
        check_number("laser.range_min", self.range_min, 0.0, math.inf, "m")
        check_number("laser.range_max", self.range_max, self.range_min, math.inf, "m",
                     low_open=True)
        check_number("laser.noise_std", self.noise_std, 0.0, 1.0, "m")
        check_number("laser.dropout", self.dropout, 0.0, 1.0)
        check_number("laser.rate_hz", self.rate_hz, 0.0, 1000.0, "Hz", low_open=True)
        check_choice("laser.over_range", self.over_range, {"inf", "range_max"})
        check_number("laser.mount_x", self.mount_x, -5.0, 5.0, "m")
        check_number("laser.mount_y", self.mount_y, -5.0, 5.0, "m")
        check_number("laser.mount_yaw", self.mount_yaw, -2 * math.pi, 2 * math.pi, "rad")

    @property
    def angle_increment(self):
        """Signed angle between consecutive beams, rad."""
        return (self.angle_max - self.angle_min) / (self.beams - 1)

    @property
    def beam_angles(self):
        """``(beams,)`` beam angles in the laser frame, rad."""
        return self.angle_min + self.angle_increment * np.arange(self.beams)


# Datasheet values. URG-04LX: 240 deg in 0.352 deg steps, 20 mm to 5.6 m, 10 Hz, +-30 mm.
# UTM-30LX: 270 deg in 0.25 deg steps (1081 beams), 0.1 to 30 m, 40 Hz, +-30 mm to 10 m.
PROFILES = {
    "urg04lx": LaserParams(beams=683, angle_min=-math.radians(120), angle_max=math.radians(120),
                           range_min=0.02, range_max=5.6, noise_std=0.01, rate_hz=10.0),
    "utm30lx": LaserParams(beams=1081, angle_min=-math.radians(135), angle_max=math.radians(135),
                           range_min=0.1, range_max=30.0, noise_std=0.01, rate_hz=40.0),
}


def laser_from_spec(spec):
    """Build :class:`LaserParams` from a profile name or a dict ``{profile: name, key: value}``.

    Angles in a dict may be given in degrees as ``fov_deg`` (centred on the front) instead of
    ``angle_min``/``angle_max``. Raises :class:`ParameterError` for unknown names or keys.
    """
    if spec is None:
        return PROFILES["urg04lx"]
    if isinstance(spec, str):
        if spec not in PROFILES:
            raise ParameterError(f"laser: unknown profile {spec!r}; known: {sorted(PROFILES)}")
        return PROFILES[spec]
    if not isinstance(spec, dict):
        raise ParameterError(f"laser: expected a profile name or a mapping, got {spec!r}")
    spec = dict(spec)
    base = laser_from_spec(spec.pop("profile", "urg04lx"))
    if "fov_deg" in spec:
        half = math.radians(check_number("laser.fov_deg", spec.pop("fov_deg"), 0, 360, "deg",
                                         low_open=True)) / 2
        spec["angle_min"], spec["angle_max"] = -half, half
    known = {f.name for f in fields(LaserParams)}
    unknown = sorted(set(spec) - known)
    if unknown:
        raise ParameterError(f"laser: unknown key(s) {unknown}; known: {sorted(known)} and fov_deg")
    return replace(base, **spec)


def finish_scan(true_ranges, params, rng):
    """Turn exact ranges into what the sensor reports: noise, dropout, range limits.

    Args:
        true_ranges: ``(beams,)`` exact distances to the first surface, m (``inf`` = none).
        params: :class:`LaserParams`.
        rng: ``numpy.random.Generator`` (used only when noise or dropout is on).
    Returns:
        ``(beams,)`` float32 ranges: ``inf`` (or range_max) past range_max, ``-inf`` below
        range_min (REP 117's "too close"), NaN for dropped beams.
    """
    if params.noise_std > 0:
        ranges = (true_ranges + rng.normal(0.0, params.noise_std, len(true_ranges))
                  ).astype(np.float32)
    else:
        ranges = np.array(true_ranges, np.float32)
    too_near = ranges < params.range_min
    ranges[~(ranges <= params.range_max)] = (np.inf if params.over_range == "inf"
                                             else params.range_max)
    ranges[too_near] = -np.inf
    if params.dropout > 0:
        ranges[rng.random(ranges.shape) < params.dropout] = np.nan
    return ranges
