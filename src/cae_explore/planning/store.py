"""The candidate store: every candidate local goal seen so far, in the odom frame.

Candidates are ``open`` (may still be chosen), ``visited`` (the robot went there),
``failed`` (chosen but given up on, or inside a blacklisted area) or ``deleted`` (an
obstacle appeared next to it). New candidates close to a stored one are merged into it.
The rules and radii follow GDAE's published bookkeeping; the merge radius default is
our choice (GDAE: 2.5 m, which hides the side openings of a narrow corridor).
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_int, check_number

OPEN, VISITED, FAILED, DELETED = 0, 1, 2, 3
STATE_NAMES = {OPEN: "open", VISITED: "visited", FAILED: "failed", DELETED: "deleted"}


@dataclass(frozen=True)
class StoreParams:
    """Attributes (m unless said):
        merge_radius: a new candidate this near a stored open/visited/failed one is merged.
        deleted_radius: a new candidate this near a deleted one is refused (GDAE 0.75).
        prune_radius: an open candidate with a laser hit this near is deleted (GDAE 0.3).
        visit_radius: an open candidate this near the robot becomes visited (GDAE 0.75).
        max_size: most candidates kept; the oldest deleted, then visited, go first.
    """

    merge_radius: float = 1.0
    deleted_radius: float = 0.75
    prune_radius: float = 0.3
    visit_radius: float = 0.75
    max_size: int = 2000

    def __post_init__(self):
        for name in ("merge_radius", "deleted_radius", "prune_radius", "visit_radius"):
            check_number(f"store.{name}", getattr(self, name), 0, 100, "m")
        check_int("store.max_size", self.max_size, 10, 10 ** 6)


class CandidateStore:
    """Arrays ``xy`` (M, 2) in the odom frame, ``state`` (M,), ``kind`` (M,), ``born`` (M,) s,
    and ``ids`` (M,): a candidate's id never changes, its index may (when the store shrinks)."""

    def __init__(self, params=StoreParams()):
        self.params = params
        self.xy = np.zeros((0, 2))
        self.state = np.zeros(0, np.int8)
        self.kind = np.zeros(0, np.int8)
        self.born = np.zeros(0)
        self.ids = np.zeros(0, np.int64)
        self._next_id = 0
        self.generated = 0  # candidates offered, merged or not (the paper's Av.p counts these)

    def __len__(self):
        return len(self.xy)

    @property
    def stored(self):
        """How many distinct candidates were ever stored (offers not merged into another)."""
        return self._next_id

    def open_indices(self):
        return np.nonzero(self.state == OPEN)[0]

    def index_of(self, candidate_id):
        """Current index of a candidate id, or None if it was dropped."""
        hit = np.nonzero(self.ids == candidate_id)[0]
        return int(hit[0]) if len(hit) else None

    def add(self, xy, kind, time):
        """Offer new candidates ``(K, 2)`` (odom frame); returns how many were stored."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        kind = np.asarray(kind, np.int8).reshape(-1)
        if len(kind) == 1:  # one kind for every offer (np.broadcast_to costs more)
            kind = kind.repeat(len(xy))
        elif len(kind) != len(xy):
            raise ValueError(f"{len(kind)} kinds for {len(xy)} candidates")
        self.generated += len(xy)
        p = self.params
        live = self.state != DELETED
        accepted = []  # indices in xy of the offers kept; later offers merge into them too
        for i, point in enumerate(xy):
            if len(self.xy):
                d = np.hypot(self.xy[:, 0] - point[0], self.xy[:, 1] - point[1])
                if np.any(live & (d < p.merge_radius)):
                    continue
                if np.any(~live & (d < p.deleted_radius)):
                    continue
            if any(math.hypot(*(xy[j] - point)) < p.merge_radius for j in accepted):
                continue  # an offer of this same batch is already stored there
            accepted.append(i)
        if accepted:  # one append per array, not one per candidate
            n = len(accepted)
            self.xy = np.vstack([self.xy, xy[accepted]])
            self.state = np.append(self.state, np.full(n, OPEN, np.int8))
            self.kind = np.append(self.kind, kind[accepted])
            self.born = np.append(self.born, np.full(n, float(time)))
            self.ids = np.append(self.ids, self._next_id + np.arange(n))
            self._next_id += n
        if len(self.xy) > p.max_size:
            self._shrink()
        return len(accepted)

    def prune(self, hits_xy):
        """Delete open candidates with a laser hit (odom frame ``(H, 2)``) within prune_radius."""
        idx = self.open_indices()
        hits = np.asarray(hits_xy, np.float64).reshape(-1, 2)
        if len(idx) == 0 or len(hits) == 0:
            return 0
        gone = idx[near_any(self.xy[idx], hits, self.params.prune_radius)]
        self.state[gone] = DELETED
        return len(gone)

    def visit(self, robot_xy):
        """Mark open candidates within visit_radius of the robot visited."""
        idx = self.open_indices()
        d = self.xy[idx] - robot_xy
        near = idx[np.hypot(d[:, 0], d[:, 1]) < self.params.visit_radius]
        self.state[near] = VISITED
        return len(near)

    def fail_area(self, centre, radius):
        """Blacklist: open candidates within radius of centre become failed."""
        idx = self.open_indices()
        near = idx[np.hypot(*(self.xy[idx] - centre).T) < radius]
        self.state[near] = FAILED
        return len(near)

    def _shrink(self):
        """Drop the oldest deleted, then visited, then failed (then open) candidates."""
        rank = np.select([self.state == DELETED, self.state == VISITED, self.state == FAILED],
                         [0, 1, 2], 3)
        drop = np.lexsort((self.born, rank))[:len(self.xy) - self.params.max_size]
        keep = np.setdiff1d(np.arange(len(self.xy)), drop)
        self.xy, self.state = self.xy[keep], self.state[keep]
        self.kind, self.born, self.ids = self.kind[keep], self.born[keep], self.ids[keep]


def near_any(points, hits, radius):
    """``(P,)`` bool: whether any of ``hits`` ``(H, 2)`` lies closer than ``radius`` (m) to
    each of ``points`` ``(P, 2)``.

    Points sorted by x; each hit tests only the points in its strip ``|dx| <= radius``
    (found by binary search), so the cost stays near linear in the hits of a scan and
    the sort is over the few points (a k-d tree's build alone costs more).
    """
    order = np.argsort(points[:, 0], kind="stable")
    px, py = points[order, 0], points[order, 1]
    lo = px.searchsorted(hits[:, 0] - radius, "left")
    counts = px.searchsorted(hits[:, 0] + radius, "right") - lo
    hit = np.arange(len(hits)).repeat(counts)
    j = (lo - counts.cumsum() + counts).repeat(counts)
    j += np.arange(len(j))  # the sorted point of each (hit, point) pair
    dx, dy = hits[hit, 0] - px[j], hits[hit, 1] - py[j]
    close = order[j[dx * dx + dy * dy < radius * radius]]
    return np.bincount(close, minlength=len(points)) > 0
