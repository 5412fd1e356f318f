"""People from the laser: person-sized segments of each scan, tracked with constant velocity.

**Detection** (:func:`detect_people`). The hits of a checked scan, in angle order, are cut
into segments wherever two neighbouring hits lie more than ``segment_gap`` apart (plus the
spacing of the beams at that range) or a beam without a hit lies between them. A segment
of at least ``min_points`` hits whose end-to-end width lies in ``[min_width, max_width]``
(a leg, a body or a pair of legs) and whose mean range is within ``max_range`` is a
candidate person. The laser sees the near side of a body: its centre is put behind the
points' mean, along the ray, by pi/4 of its radius (the mean depth of a disc's near half
seen at an even lateral spacing), and its radius is half the width. With the explorer's
map, a segment mostly on cells hit scan after scan (``static_logodds``) is marked
``static``; one mostly on cells the map holds free is marked ``dynamic`` (something came
where there was nothing). A segment that ends at the edge of the laser's field of view, or
beside a nearer hit that hides part of it, is ``partial``: its centre slides as the person
walks out of view or behind something.

**Tracking** (:class:`PeopleTracker`). One constant-velocity Kalman filter per track in
the odom frame (state ``x, y, vx, vy``; white-noise acceleration ``accel_std``),
detections assigned to tracks by an optimal assignment (scipy's ``linear_sum_assignment``)
on the distance to each track's prediction, gated at ``gate``. A partial detection moves
its track as a measurement of noise ``partial_std``, not ``measurement_std``: its centre
slides, and taken at face value it made a person leaving the field of view seem to veer
along its edge. A detection left over starts a tentative track; a track is reported once
it has ``confirm_hits`` detections and is a person: it is dynamic (one of its detections
lay on free cells), or it has moved (``min_travel`` from where it was first seen, faster
than ``moving_speed``) while most of its recent detections were not static; once a person,
it stays one while it lives (people stop to let others pass, and turn round). So a wall
corner or a table edge whose segment slides as the robot moves (an occlusion boundary) is
not a person, and a person standing still on cells the map has come to hold occupied is
found again as soon as it walks. A track without a detection for ``max_coast`` s dies
(``max_coast_unseen`` out of the laser's view).

**People out of view** (:meth:`PeopleTracker.unseen`). A person whose track dies out of the
laser's view (behind the robot, say) is not gone: people walk back the way they came, and a
robot that cannot see behind it was walked into from behind by a person who had turned
round. So for ``remember_unseen`` s the tracker keeps hypotheses of that person having
turned back at each of a set of times (every ``unseen_step`` s since they were last seen),
walking back at their speed. Only a person who walked off is remembered (not one standing,
nor, with a map, a track never seen on free cells: the edge of a wall slides as the robot
drives past). A hypothesis whose position comes into the laser's view with no detection
near it (other than a static one: furniture) is dropped (the person is not there), and so is
one ahead of the robot beyond the laser's range (the person would be seen walking in); all
of a person's are dropped when a track is near one. The shield keeps clear of these as of
people; they are not tracks, and nothing else uses them.

The filter is our own (twenty lines of numpy) rather than filterpy's: the nodes run on the
distribution's Python with its packages only, and filterpy is not among them. The values
are our choice (the paper has no tracker); they follow the leg trackers of the ROS world
(leg widths 0.1-0.3 m, people up to 0.8 m across, gates of about 0.5-1 m at 10-40 Hz).
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..frames import to_local, to_parent
from ..params import check_bool, check_int, check_number


@dataclass(frozen=True)
class PeopleParams:
    """Attributes:
        segment_gap: m between neighbouring hits of one segment, beyond the beam spacing.
        min_points: hits in the smallest segment kept.
        min_width, max_width: m, end-to-end width of a person-sized segment.
        max_range: m; farther segments are too sparse to tell a person.
        gate: m from a track's predicted position within which a detection can be it.
        accel_std: m/s^2, the filter's white-noise acceleration (people start, turn, stop).
        measurement_std: m, the detections' position noise.
        partial_std: m, the position noise of a partial detection (cut by the edge of the
            field of view or by a nearer hit): about a person's radius.
        initial_speed_std: m/s, a new track's velocity uncertainty.
        confirm_hits: detections before a track is reported.
        max_coast: s a track lives on without a detection where the laser looks.
        max_coast_unseen: s a person's track lives on without a detection once its
            prediction lies out of the laser's view (behind the robot, beyond its range):
            a person who walked round the robot is still there, and the shield must still
            see them.
        remember_unseen: s a person lost out of view is still thought to be about (0: not).
        unseen_step: s between the times at which such a person may have turned back.
        remember_min_speed: m/s; a person lost slower than this is not remembered (standing,
            they are where the laser last saw them; the hypotheses of chairs the tracker had
            taken for people only made furniture wider).
        remember_dynamic_only: with a map, remember only a track seen on free cells
            ``dynamic_hits`` times.
        forget_beyond_range: drop a hypothesis that lies in the laser's field of view beyond
            its range: if the person is there, the laser sees them walk in long before they
            are near (kept, such hypotheses of a person who walked out of range ahead sat at
            the range's edge, and the shield slowed the robot to keep them there). Our
            choice, experiments/shield_contacts.
        unseen_spread: m/s by which such a hypothesis's radius grows with the time since the
            person was last seen (their heading was known to a few degrees, and they need
            not walk straight).
        moving_speed, min_travel: m/s and m; a track this fast that has gone this far from
            where it was first seen is a person (segments of walls and furniture jitter,
            but stay).
        static_logodds: with the map, a segment whose cells mostly hold at least this
            log-odds (hit scan after scan: a wall, a table) is static; a track of mostly
            static detections is structure unless it is dynamic.
        dynamic_hits: detections on free cells that make a track dynamic (one can be a
            cell a grazing ray cleared beside a wall).
        static_window, max_static_share: s and share; a track whose recent detections
            (an exponential average over this window) were more often static than this
            is structure, and is not reported whatever else it shows (a person standing
            long is then structure until they walk off).
    """

    segment_gap: float = 0.15
    min_points: int = 3
    min_width: float = 0.08
    max_width: float = 0.9
    max_range: float = 8.0
    gate: float = 0.8
    accel_std: float = 2.0
    measurement_std: float = 0.08
    partial_std: float = 0.25
    initial_speed_std: float = 1.0
    confirm_hits: int = 3
    max_coast: float = 0.6
    max_coast_unseen: float = 2.0
    remember_unseen: float = 12.0
    unseen_step: float = 0.5
    unseen_spread: float = 0.03
    remember_min_speed: float = 0.25
    remember_dynamic_only: bool = True
    forget_beyond_range: bool = True
    moving_speed: float = 0.25
    min_travel: float = 0.3
    static_logodds: float = 3.0
    dynamic_hits: int = 3
    static_window: float = 2.0
    max_static_share: float = 0.8

    def __post_init__(self):
        check_number("people.segment_gap", self.segment_gap, 0, 2, "m", low_open=True)
        check_int("people.min_points", self.min_points, 1, 1000)
        check_number("people.min_width", self.min_width, 0, 5, "m")
        check_number("people.max_width", self.max_width, self.min_width, 5, "m", low_open=True)
        check_number("people.max_range", self.max_range, 0, 100, "m", low_open=True)
        check_number("people.gate", self.gate, 0, 10, "m", low_open=True)
        check_number("people.accel_std", self.accel_std, 0, 50, "m/s^2", low_open=True)
        check_number("people.measurement_std", self.measurement_std, 0, 2, "m", low_open=True)
        check_number("people.partial_std", self.partial_std, 0, 2, "m", low_open=True)
        check_number("people.initial_speed_std", self.initial_speed_std, 0, 10, "m/s",
                     low_open=True)
        check_int("people.confirm_hits", self.confirm_hits, 1, 100)
        check_number("people.max_coast", self.max_coast, 0, 10, "s", low_open=True)
        check_number("people.max_coast_unseen", self.max_coast_unseen, self.max_coast, 30, "s")
        check_number("people.remember_unseen", self.remember_unseen, 0, 120, "s")
        check_number("people.unseen_step", self.unseen_step, 0.05, 10, "s")
        check_number("people.unseen_spread", self.unseen_spread, 0, 1, "m/s")
        check_number("people.remember_min_speed", self.remember_min_speed, 0, 10, "m/s")
        check_bool("people.remember_dynamic_only", self.remember_dynamic_only)
        check_bool("people.forget_beyond_range", self.forget_beyond_range)
        check_number("people.moving_speed", self.moving_speed, 0, 10, "m/s")
        check_number("people.min_travel", self.min_travel, 0, 10, "m")
        check_number("people.static_logodds", self.static_logodds, 0, 100)
        check_int("people.dynamic_hits", self.dynamic_hits, 1, 1000)
        check_number("people.static_window", self.static_window, 0, 60, "s", low_open=True)
        check_number("people.max_static_share", self.max_static_share, 0, 1)


@dataclass
class Detections:
    """People seen in one scan, odom frame: ``xy`` ``(K, 2)`` m, ``radius`` ``(K,)`` m,
    ``dynamic`` ``(K,)`` bool (seen where the map was free), ``static`` ``(K,)`` bool (seen
    on cells the map has hit scan after scan); ``beams`` and ``pose``: the scan and the
    robot's odom pose they came from (None: everywhere is in view); ``person_hits``:
    ``(H,)`` bool over ``beams.points()``, the hits of person-sized segments that are not
    static (None: not worked out), which scan matching leaves out; ``partial`` ``(K,)`` bool,
    cut by the field of view's edge or hidden in part by a nearer hit (None: none);
    ``mapped``: whether a map judged ``dynamic`` and ``static``."""

    xy: np.ndarray
    radius: np.ndarray
    dynamic: np.ndarray
    static: np.ndarray
    beams: object = None
    pose: tuple = None
    person_hits: np.ndarray = None
    partial: np.ndarray = None
    mapped: bool = False

    def in_view(self, xy):
        """``(N,)`` bool: whether the laser could have seen the odom-frame points ``xy``
        ``(N, 2)``: within its range and between its beams (True without a scan)."""
        if self.beams is None:
            return np.ones(len(np.reshape(xy, (-1, 2))), bool)
        distance, between = self._distance_and_between_beams(xy)
        return (distance <= self.beams.range_max) & between

    def beyond_range(self, xy):
        """``(N,)`` bool: whether the odom-frame points ``xy`` ``(N, 2)`` lie between the
        laser's beams but beyond its range (False without a scan): what walks in from there
        is seen on the way."""
        if self.beams is None:
            return np.zeros(len(np.reshape(xy, (-1, 2))), bool)
        distance, between = self._distance_and_between_beams(xy)
        return (distance > self.beams.range_max) & between

    def _distance_and_between_beams(self, xy):
        """``(N,)`` m from the laser to each odom-frame point ``xy`` ``(N, 2)``, and ``(N,)``
        bool, whether its bearing lies within the field of view (by two beam steps)."""
        distance, off, _ = self._nearest_beam(np.asarray(xy, np.float64).reshape(-1, 2))
        angle = self.beams.angle
        step = abs(angle[1] - angle[0]) if len(angle) > 1 else 0.1
        return distance, off <= 2 * step

    def visible(self, xy, radius=0.0):
        """``(N,)`` bool: whether the laser saw the odom-frame points ``xy`` ``(N, 2)``: in
        view, and the beam nearest their bearing reached within ``radius`` m of them or went
        on past (nothing nearer hid them). Invalid beams see nothing."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        view = self.in_view(xy)
        if self.beams is None or not view.any():
            return view
        distance, _, k = self._nearest_beam(xy)
        reach = np.where(self.beams.open[k], np.inf, self.beams.range[k])  # NaN: invalid
        return view & (reach >= distance - radius)

    def _nearest_beam(self, xy):
        """For odom-frame points ``xy`` ``(N, 2)``: their distance from the laser (m), the
        angle to the nearest beam (rad) and that beam's index, each ``(N,)``. (The beams
        are sorted by angle: a search, not a comparison with every beam.)"""
        rel = to_local(self.pose, xy) - self.beams.origin
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        angle = self.beams.angle
        above = np.searchsorted(angle, bearing) % len(angle)
        below = (above - 1) % len(angle)  # (either side, round the circle)

        def apart(k):
            return np.abs((angle[k] - bearing + math.pi) % (2 * math.pi) - math.pi)
        nearer = apart(below) < apart(above)
        k = np.where(nearer, below, above)
        return np.hypot(rel[:, 0], rel[:, 1]), np.minimum(apart(below), apart(above)), k


def detect_people(beams, pose, params=PeopleParams(), grid=None):
    """Person-sized segments of ``beams`` (checked :class:`~.scan.Beams`) seen from
    ``pose`` ``(x, y, yaw)`` (odom frame), as :class:`Detections`; ``grid``: the
    explorer's :class:`~cae_explore.mapping.OccupancyGrid` (None: nothing is dynamic)."""
    points = beams.points()
    empty = Detections(np.zeros((0, 2)), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                       beams, pose)
    empty.person_hits = np.zeros(len(points), bool)
    if len(points) < params.min_points:
        return empty
    index = np.flatnonzero(beams.hit)
    rel = points - beams.origin
    ranges = np.hypot(rel[:, 0], rel[:, 1])
    step = np.abs(np.diff(beams.angle[index]))  # rad between neighbouring hits
    gap = np.hypot(*np.diff(points, axis=0).T)
    # A break: far apart beyond what the beam spacing makes at that range, or not adjacent.
    spacing = np.minimum(ranges[:-1], ranges[1:]) * step
    cut = (gap > params.segment_gap + spacing) | (np.diff(index) > 1)
    starts = np.concatenate([[0], np.flatnonzero(cut) + 1])
    ends = np.concatenate([starts[1:], [len(points)]])  # exclusive
    count = ends - starts
    width = np.hypot(*(points[ends - 1] - points[starts]).T)
    sums = np.add.reduceat(rel, starts, axis=0)
    mean = sums / count[:, None]
    mean_range = np.hypot(mean[:, 0], mean[:, 1])
    keep = ((count >= params.min_points) & (width >= params.min_width)
            & (width <= params.max_width) & (mean_range <= params.max_range))
    if not keep.any():
        return empty
    radius = 0.5 * width[keep]
    along = mean[keep] / np.maximum(mean_range[keep], 1e-9)[:, None]
    centre = mean[keep] + (math.pi / 4) * radius[:, None] * along + beams.origin
    xy = to_parent(pose, centre)
    partial = _partial_segments(beams, index, starts[keep], ends[keep] - 1, params)
    dynamic = static = np.zeros(len(xy), bool)
    seg_of = np.repeat(np.arange(len(starts)), count)  # each hit's segment
    person_segment = keep.copy()
    if grid is not None:
        world = to_parent(pose, points)
        logodds = grid.logodds_at(world)

        def share(flags):
            return np.bincount(seg_of, weights=flags, minlength=len(starts)) / count

        static_segment = share(logodds >= params.static_logodds) >= 0.5
        static = static_segment[keep]
        # (this scan's hit is in the map already: free now means seen free several times;
        # the map's was_free is not used, as grazing rays clear the edges of small obstacles)
        dynamic = share(logodds <= grid.params.free_threshold_logodds)[keep] >= 0.5
        person_segment &= ~static_segment
    return Detections(xy, radius, dynamic, static, beams, pose, person_segment[seg_of],
                      partial, grid is not None)


def _partial_segments(beams, index, first, last, params):
    """``(S,)`` bool: whether each segment, its first and last hits ``first``, ``last``
    (positions in ``index``, the hit beams' indices), ends at the edge of the field of view
    (a scan short of the full circle) or beside a beam whose hit is nearer by more than
    ``segment_gap`` (something in front hides part of it)."""
    n = len(beams.angle)
    step = np.abs(np.diff(beams.angle[:2]))[0] if n > 1 else 0.0
    full_circle = n > 1 and (2 * math.pi - (beams.angle[-1] - beams.angle[0])) <= 2 * step
    begin, end = index[first], index[last]

    def hidden(beam, neighbour):
        inside = (neighbour >= 0) & (neighbour < n)
        if full_circle:
            neighbour, inside = neighbour % n, np.ones(len(beam), bool)
        other = np.where(inside, neighbour, 0)
        nearer = beams.hit[other] & (beams.range[other] < beams.range[beam] - params.segment_gap)
        return ~inside | (inside & nearer)

    return hidden(begin, begin - 1) | hidden(end, end + 1)

class Track:
    """One person: ``id``; ``state`` ``(4,)`` ``x, y, vx, vy`` (m, m/s, odom frame);
    ``covariance`` ``(4, 4)``; ``radius`` m; ``hits`` and ``dynamic_hits`` (detections, and
    those on free cells); ``static_share``; ``born`` and ``seen_at`` s; ``reported``."""

    def __init__(self, track_id, xy, radius, time, dynamic, static, params):
        self.id = track_id
        self.state = np.array([xy[0], xy[1], 0.0, 0.0])
        r2, v2 = params.measurement_std ** 2, params.initial_speed_std ** 2
        self.covariance = np.diag([r2, r2, v2, v2])
        self.radius = float(radius)
        self.hits, self.seen_at, self.time = 1, time, time
        self.dynamic_hits = int(dynamic)
        self.static_share = float(static)  # recent share of static detections
        self.reported = False  # found to be a person once
        self.born_at = np.array(xy, np.float64)  # where it was first seen, m
        self.born = time  # s
        self.whole = (self.state.copy(), time)  # state and time of the last whole detection
        self.mapped = False  # seen with a map (dynamic_hits then means something)

    @property
    def position(self):
        return self.state[:2]

    @property
    def velocity(self):
        return self.state[2:]

    @property
    def travelled(self):
        """m from where it was first seen."""
        return float(np.hypot(*(self.state[:2] - self.born_at)))

    def observed(self, radius, dynamic, static, params, dt):
        """Book one more detection (after the filter took its position), ``dt`` s after
        the last update."""
        self.radius = 0.8 * self.radius + 0.2 * float(radius)  # steadier than one scan's
        self.hits += 1
        self.seen_at = self.time
        weight = 1.0 - math.exp(-dt / params.static_window)
        self.static_share += weight * (float(static) - self.static_share)
        self.dynamic_hits += int(dynamic)


def predict(states, covariances, dt, accel_std):
    """Constant-velocity prediction of ``states`` ``(N, 4)`` and ``covariances``
    ``(N, 4, 4)`` by ``dt`` ``(N,)`` s, with white-noise acceleration ``accel_std`` m/s^2
    (per axis ``G = [dt^2/2, dt]``, ``Q = accel_std^2 G G^T``); returns both, batched
    because a scan has tens of tracks."""
    n = len(states)
    f = np.tile(np.eye(4), (n, 1, 1))
    f[:, 0, 2] = f[:, 1, 3] = dt
    g0, g1, q = 0.5 * dt * dt, dt, accel_std ** 2
    noise = np.zeros((n, 4, 4))
    noise[:, 0, 0] = noise[:, 1, 1] = q * g0 * g0
    noise[:, 0, 2] = noise[:, 2, 0] = noise[:, 1, 3] = noise[:, 3, 1] = q * g0 * g1
    noise[:, 2, 2] = noise[:, 3, 3] = q * g1 * g1
    states = np.einsum("nij,nj->ni", f, states)
    covariances = f @ covariances @ f.transpose(0, 2, 1) + noise
    return states, covariances


def correct(states, covariances, xy, measurement_std):
    """Kalman update of ``states`` ``(M, 4)`` and ``covariances`` ``(M, 4, 4)`` with
    position measurements ``xy`` ``(M, 2)`` m of noise ``measurement_std`` m, one for all or
    ``(M,)`` (``H = [I 0]``)."""
    r2 = np.broadcast_to(np.asarray(measurement_std, np.float64) ** 2, (len(states),))
    s = covariances[:, :2, :2] + r2[:, None, None] * np.eye(2)  # H P H^T + R
    gain = covariances[:, :, :2] @ np.linalg.inv(s)  # (M, 4, 2)
    states = states + np.einsum("nij,nj->ni", gain, xy - states[:, :2])
    covariances = covariances - gain @ covariances[:, :2, :]
    return states, covariances


class PeopleTracker:
    """Tracks people over scans; :meth:`update` once per scan, :meth:`people` the reported."""

    def __init__(self, params=PeopleParams()):
        self.params = params
        self.tracks = []
        self.next_id = 0
        self.lost = []  # LostPerson, people whose tracks died out of view

    def update(self, time, detections):
        """Take one scan's :class:`Detections` at ``time`` (s); returns :meth:`people`."""
        p = self.params
        steps = np.array([max(time - t.time, 0.0) for t in self.tracks])
        if self.tracks:
            states, covs = predict(np.array([t.state for t in self.tracks]),
                                   np.array([t.covariance for t in self.tracks]), steps,
                                   p.accel_std)
            for t, state, cov in zip(self.tracks, states, covs):
                t.state, t.covariance, t.time = state, cov, time
        used = np.zeros(len(detections.xy), bool)
        if self.tracks and len(detections.xy):
            cost = np.hypot(states[:, None, 0] - detections.xy[None, :, 0],
                            states[:, None, 1] - detections.xy[None, :, 1])
            rows, cols = linear_sum_assignment(np.where(cost <= p.gate, cost, 1e6))
            ok = cost[rows, cols] <= p.gate
            rows, cols = rows[ok], cols[ok]
            partial = (np.zeros(len(detections.xy), bool) if detections.partial is None
                       else detections.partial)
            if len(rows):
                noise = np.where(partial[cols], p.partial_std, p.measurement_std)
                new_states, new_covs = correct(states[rows], covs[rows], detections.xy[cols],
                                               noise)
                for r, c, state, cov in zip(rows, cols, new_states, new_covs):
                    track = self.tracks[r]
                    track.state, track.covariance = state, cov
                    # a partial segment's width is not the person's
                    radius = track.radius if partial[c] else detections.radius[c]
                    if not partial[c]:
                        track.whole = (state.copy(), time)
                    track.observed(radius, detections.dynamic[c], detections.static[c], p,
                                   steps[r])
                    track.mapped |= detections.mapped
            used[cols] = True
        for k in np.flatnonzero(~used):  # a detection left over starts a track
            self.tracks.append(Track(self.next_id, detections.xy[k], detections.radius[k], time,
                                     detections.dynamic[k], detections.static[k], p))
            self.tracks[-1].mapped = detections.mapped
            self.next_id += 1
        # Past max_coast only a person out of the laser's view lives on (to max_coast_unseen).
        overdue = [t for t in self.tracks if t.reported
                   and p.max_coast < time - t.seen_at <= p.max_coast_unseen]
        keep = {id(t) for t, hidden in zip(
            overdue, ~detections.in_view([t.position for t in overdue])) if hidden}
        dropped = [t for t in self.tracks if time - t.seen_at > p.max_coast and id(t) not in keep]
        hidden = ~detections.in_view([t.position for t in dropped])
        if p.remember_unseen > 0.0:
            self.lost += [LostPerson(t, p) for t, out in zip(dropped, hidden)
                          if out and t.reported and self._may_come_back(t)]
        self.tracks = [t for t in self.tracks
                       if time - t.seen_at <= p.max_coast or id(t) in keep]
        people = self.people()
        self._forget_lost(time, detections, people)
        return people

    def _may_come_back(self, track):
        """Whether a person whose ``track`` died out of view is remembered: they walked
        (``remember_min_speed``), and, seen with a map, on free cells (``dynamic_hits``;
        the edge of a wall that hides a side corridor slides as the robot drives past, and
        it never stands on free cells)."""
        p = self.params
        if math.hypot(*track.whole[0][2:]) < p.remember_min_speed:
            return False
        return not (p.remember_dynamic_only and track.mapped
                    and track.dynamic_hits < p.dynamic_hits)

    def _forget_lost(self, time, detections, people):
        """Drop the hypotheses of lost people that the scan shows are not there (all of
        them at once: a cafeteria's chairs leave tens of lost tracks)."""
        p = self.params
        self.lost = [lost for lost in self.lost if time - lost.seen_at <= p.remember_unseen]
        if not self.lost:
            return
        found = np.array([t.position for t in people]).reshape(-1, 2)
        # (a static detection, a chair or a table leg in the map, is no sign of the person)
        seen = np.asarray(detections.xy, np.float64).reshape(-1, 2)[~detections.static]
        xy = np.concatenate([lost.positions(time) for lost in self.lost])  # (L K, 2)
        owner = np.repeat(np.arange(len(self.lost)), [len(lost.turns) for lost in self.lost])
        radius = np.array([lost.radius for lost in self.lost])[owner]

        def near(points):
            if len(points) == 0:
                return np.zeros(len(xy), bool)
            return (np.hypot(*(xy[:, None] - points[None]).T) <= p.gate).any(axis=0)
        tracked = np.zeros(len(self.lost), bool)
        np.logical_or.at(tracked, owner, near(found))  # a person tracked again
        gone = detections.visible(xy, radius) & ~near(seen)
        if p.forget_beyond_range:
            gone |= detections.beyond_range(xy)
        kept, start = [], 0
        for i, lost in enumerate(self.lost):
            stop = start + len(lost.turns)
            lost.alive &= ~gone[start:stop]
            if not tracked[i] and lost.alive.any():
                kept.append(lost)
            start = stop
        self.lost = kept

    def hazards(self, time):
        """What a shield keeps clear of at ``time`` (s): :meth:`people` and :meth:`unseen`."""
        return self.people() + self.unseen(time)

    def unseen(self, time):
        """The lost people's live hypotheses at ``time`` (s), as :class:`UnseenPerson`: each
        at the position and velocity it would have now, having turned back."""
        out = []
        for lost in self.lost:
            xy, velocity = lost.positions(time), -lost.velocity
            radius = lost.radius + self.params.unseen_spread * (time - lost.seen_at)
            for k in np.flatnonzero(lost.alive & (lost.turns <= time - lost.seen_at)):
                out.append(UnseenPerson(lost.id, xy[k], velocity, radius, time, lost.seen_at))
        return out

    def people(self):
        """The confirmed tracks that are people, oldest first: not recently static, and
        dynamic or moving, or reported before (a person who stops is still a person)."""
        p = self.params
        for t in self.tracks:
            if t.reported or t.hits < p.confirm_hits or t.static_share > p.max_static_share:
                continue
            t.reported = (t.dynamic_hits >= p.dynamic_hits
                          or (t.travelled >= p.min_travel
                              and math.hypot(*t.velocity) > p.moving_speed))
        return [t for t in self.tracks if t.reported and t.static_share <= p.max_static_share]

    def reset(self):
        self.tracks = []
        self.lost = []


class LostPerson:
    """A person whose track died out of view: where and how fast they were last seen
    (``position``, ``velocity``, odom frame, at ``seen_at`` s), ``radius``, and the times
    ``turns`` ``(K,)`` (s after ``seen_at``) at which they may have turned back, with
    ``alive`` ``(K,)`` the hypotheses not yet ruled out."""

    def __init__(self, track, params):
        # from its last whole detection: partial ones, at the edge of the view, slide
        state, self.seen_at = track.whole
        self.id = track.id
        self.position, self.velocity = state[:2].copy(), state[2:].copy()
        self.radius = track.radius
        self.turns = np.arange(0.0, params.remember_unseen + 1e-9, params.unseen_step)
        self.alive = np.ones(len(self.turns), bool)

    def positions(self, time):
        """``(K, 2)`` where each hypothesis puts the person at ``time`` s: on at
        ``velocity`` to its turn, then back (not yet turned: still on)."""
        since = time - self.seen_at
        out = np.minimum(self.turns, since)
        back = since - out
        return self.position[None] + (out - back)[:, None] * self.velocity[None]


@dataclass
class UnseenPerson:
    """One hypothesis of a person out of view (``id`` their lost track's), with a track's
    fields: ``position`` m, ``velocity`` m/s (odom frame), ``radius`` m, ``time`` s (of the
    state), ``born`` s (when the person was last seen); ``covariance`` ``(4, 4)`` is zero,
    as the hypotheses stand for the spread instead."""

    id: int
    position: np.ndarray
    velocity: np.ndarray
    radius: float
    time: float
    born: float

    @property
    def covariance(self):
        return np.zeros((4, 4))
