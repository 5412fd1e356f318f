"""A laser that sees nothing is blind, not in open space (REP 117).

REP 117 gives a LaserScan reading three meanings besides a hit within ``[range_min,
range_max]``: NaN (an erroneous reading), below ``range_min`` or ``-inf`` (too close to
measure, or an error), and ``+inf`` or beyond ``range_max`` (no return: nothing within
range). :func:`~cae_explore.perception.check_scan` keeps these apart in
:class:`~cae_explore.perception.Beams` (``hit``, ``open``, neither). A scan with neither a
hit nor a no-return reading is blind at once: a laser in NaN, -1 or 0 on every beam
(unplugged, dazzled, a driver fault). A scan of nothing but no-returns is possible in a
hall larger than the laser's range, but not for long on a robot that moves among walls,
and it leaves the safety layer nothing to stop for, so it counts as blind once it has lasted
``max_no_return_time``.
"""
from dataclasses import dataclass

from ..params import check_number


@dataclass(frozen=True)
class ScanHealthParams:
    """Attributes:
        max_no_return_time: s a run of scans with no hit at all (every beam +inf or
            beyond range_max) may last before the laser counts as blind. Our choice
            (the paper is silent): 0.5 s, five scans of a 10 Hz laser, under 0.25 m at
            0.5 m/s.
    """

    max_no_return_time: float = 0.5

    def __post_init__(self):
        check_number("scan_health.max_no_return_time", self.max_no_return_time, 0, 60, "s")


class ScanHealth:
    """Whether each scan can be driven on; ``check`` returns None or the reason."""

    def __init__(self, params=ScanHealthParams()):
        self.params = params
        self.no_return_since = None  # s: the first of the current run of hitless scans

    def check(self, beams, now):
        """None when ``beams`` (checked :class:`~cae_explore.perception.Beams`) may be
        used at ``now`` (s, any clock that does not jump: the nodes use the wall clock),
        else why the laser is blind."""
        if beams.hit.any():
            self.no_return_since = None
            return None
        if not beams.open.any():
            self.no_return_since = None
            return ("laser blind: no usable reading in %d beams (NaN, or below range_min)"
                    % len(beams.hit))
        if self.no_return_since is None:
            self.no_return_since = now
        if now - self.no_return_since >= self.params.max_no_return_time:
            return ("laser blind: no return on any of %d beams (+inf or beyond range_max) "
                    "for %g s" % (len(beams.hit), self.params.max_no_return_time))
        return None

    def reset(self):
        self.no_return_since = None
