"""Exact 2D geometry for the simulator: ray casts and distances against segments and circles.

Conventions: metres and radians (REP 103), angles counter-clockwise from +x.
Segments are an ``(S, 4)`` float array of ``x1, y1, x2, y2``; circles ``(C, 3)`` of ``x, y, r``.

Ray casting culls by angle: each primitive is tested only against the beams inside the
angular interval it subtends, so a scan costs about beams x depth-complexity pair tests
instead of beams x primitives. Ranges past the laser's range_max are cut by the caller.
"""
import math

import numpy as np

TWO_PI = 2.0 * math.pi


def _beam_pairs(phi, span, increment, n_beams, n_first):
    """Every (primitive, beam) pair whose beam lies in the primitive's angular interval.

    Angles are measured from the seam: the middle of the laser's blind sector (beam 0 for a
    full circle), so that only intervals reaching behind the laser need to wrap.

    Args:
        phi: ``(K,)`` start of each interval, rad from the seam, in [0, 2 pi).
        span: ``(K,)`` interval width, rad, at most pi; negative for no beams at all.
        increment: beam spacing, rad, > 0.
        n_beams: number of beams N, spread over (N - 1) increments centred opposite the seam.
        n_first: the primitives ``0 .. n_first - 1`` form the first group (the segments).
    Returns:
        ``(owner, beam, split)``: flat int arrays of the pairs, those of the first group's
        primitives first, and the number of those. The bounds are widened by a millionth of
        a beam so that a beam grazing an end is kept; the intersection tests that follow
        decide exactly.
    """
    seam = max(TWO_PI - (n_beams - 1) * increment, 0.0) / 2  # beam 0 is this far from it
    per_rad = 1.0 / increment
    lo = phi * per_rad - (seam * per_rad + 1e-6)
    hi = lo + (span * per_rad + 2e-6)
    start = np.maximum(np.ceil(lo), 0.0).astype(np.int64)
    stop = np.minimum(np.floor(hi), n_beams - 1).astype(np.int64) + 1
    owner = np.arange(len(lo))
    first_pieces = n_first
    # Past the seam an interval covers the first beams again, if it reaches beam 0 there;
    # that second piece joins its own group, so the groups stay apart.
    full_turn = TWO_PI * per_rad
    wrapped = (hi >= full_turn).nonzero()[0]
    if len(wrapped):
        wrap_stop = np.minimum(np.floor(hi[wrapped] - full_turn), n_beams - 1).astype(np.int64) + 1
        cut = int(wrapped.searchsorted(n_first))
        zeros = np.zeros(len(wrapped), np.int64)
        owner = np.concatenate([owner[:n_first], wrapped[:cut], owner[n_first:], wrapped[cut:]])
        start = np.concatenate([start[:n_first], zeros[:cut], start[n_first:], zeros[cut:]])
        stop = np.concatenate([stop[:n_first], wrap_stop[:cut], stop[n_first:], wrap_stop[cut:]])
        first_pieces += cut
    counts = np.maximum(stop - start, 0)
    ends = counts.cumsum()
    pair_owner = owner.repeat(counts)
    beam = (start - ends + counts).repeat(counts)
    beam += np.arange(len(beam))
    split = int(ends[first_pieces - 1]) if first_pieces else 0
    return pair_owner, beam, split


class CastScene:
    """Everything a laser can hit, laid out once for fast casts.

    Args:
        segments: ``(S, 4)`` segments.
        circles: ``(C, 3)`` solid discs; move some later with :meth:`move_circles`.
        one_sided: optional ``(S,)`` bool: edges of solid counter-clockwise polygons, which
            can only be hit from their outer (right-hand) side.

    The end points and circle centres sit in one ``(2S + C,)`` row per axis, so a cast
    moves them to the laser's origin and takes all their bearings in three numpy calls.
    """

    def __init__(self, segments, circles, one_sided=None):
        segments = np.asarray(segments, float).reshape(-1, 4)
        circles = np.asarray(circles, float).reshape(-1, 3)
        self.n_segments = len(segments)
        self.xs = np.concatenate([segments[:, 0], segments[:, 2], circles[:, 0]])
        self.ys = np.concatenate([segments[:, 1], segments[:, 3], circles[:, 1]])
        self.radius2 = circles[:, 2] ** 2
        self.one_sided = (np.zeros(self.n_segments, bool) if one_sided is None
                          else np.asarray(one_sided, bool))

    def move_circles(self, first, xy):
        """Put circles ``first, first + 1, ...`` at the ``(K, 2)`` centres ``xy``, m."""
        at = 2 * self.n_segments + first
        self.xs[at:at + len(xy)] = xy[:, 0]
        self.ys[at:at + len(xy)] = xy[:, 1]


def cast(scene, ox, oy, first_angle, increment, cos_b, sin_b):
    """Distance along each beam to the nearest segment or circle; ``inf`` where none is hit.

    Args:
        scene: :class:`CastScene`.
        ox, oy: beam origin in the world frame, m.
        first_angle: world angle of beam 0, rad; beam i points at first_angle + i * increment.
        increment: beam spacing, rad, > 0.
        cos_b, sin_b: ``(N,)`` world-frame beam directions (precomputed by the caller).
    Returns:
        ``(N,)`` float64 distances, m. An origin inside a circle reads 0 on every beam (a
        contact, not a measurement).

    A beam inside a primitive's angular interval meets it, so no pair needs an in-segment
    or in-front test: the ray meets a segment's line at ``cross(p, q) / cross(d, q - p)``
    (p, q its ends relative to the origin) and a disc at the nearer root. This keeps the
    numpy calls per scan few, which is what a scan costs at these sizes.
    """
    n, n_seg = len(cos_b), scene.n_segments
    x, y = scene.xs - ox, scene.ys - oy  # relative to the origin: p's, then q's, then centres
    bearing = np.arctan2(y, x)
    px, py, qx, qy = x[:n_seg], y[:n_seg], x[n_seg:2 * n_seg], y[n_seg:2 * n_seg]
    cx, cy = x[2 * n_seg:], y[2 * n_seg:]
    # cross(p - o, q - o) < 0 when the origin o is right of p -> q: outside a
    # counter-clockwise solid, facing that edge.
    p_cross_q = px * qy - py * qx
    dist2 = cx * cx + cy * cy
    reach2 = dist2 - scene.radius2  # squared tangent length; <= 0 inside the disc
    if len(reach2) and np.minimum.reduce(reach2) <= 0:
        return np.zeros(n)
    # Angular interval of each primitive, from the seam behind the laser. A segment
    # subtends the shorter arc between its end points (exactly pi when the origin lies on
    # its line between them: a contact, every beam of that half reads 0).
    seam_angle = first_angle - max(TWO_PI - (n - 1) * increment, 0.0) / 2
    span = (bearing[n_seg:2 * n_seg] - bearing[:n_seg] + math.pi) % TWO_PI - math.pi
    half = np.arcsin(np.sqrt(scene.radius2 / dist2))
    width = np.concatenate([np.abs(span), 2 * half])
    # Back faces of solids are never the first surface a beam meets from outside: no beams.
    width[:n_seg][(p_cross_q >= 0) & scene.one_sided] = -1.0
    phi_lo = np.concatenate([bearing[:n_seg] + np.minimum(span, 0.0), bearing[2 * n_seg:] - half])
    owner, beam, split = _beam_pairs((phi_lo - seam_angle) % TWO_PI, width, increment, n, n_seg)
    dx, dy = cos_b.take(beam), sin_b.take(beam)
    s_own = owner[:split]
    denom = dx[:split] * (qy - py).take(s_own) - dy[:split] * (qx - px).take(s_own)
    # A beam parallel to its segment (seen exactly edge-on) or meeting it behind the
    # origin (rounding at an interval's end) is no hit.
    t = np.empty(len(beam))  # distance along the beam of every pair: segments, then circles
    t_seg = t[:split]
    with np.errstate(divide="ignore", invalid="ignore"):
        np.divide(p_cross_q.take(s_own), denom, out=t_seg)
    t_seg[~(t_seg >= 0)] = np.inf  # also NaN (0 / 0)
    circ = owner[split:] - n_seg
    b = dx[split:] * cx.take(circ) + dy[split:] * cy.take(circ)
    # b^2 - reach2 >= 0 inside the interval; clamped for the rounding at its ends.
    np.subtract(b, np.sqrt(np.maximum(b * b - reach2.take(circ), 0.0)), out=t[split:])
    ranges = np.empty(n)
    ranges.fill(np.inf)
    np.minimum.at(ranges, beam, t)
    return ranges


def nearest_on_segments(points, segments):
    """For each point, the distance to the nearest segment and the unit vector away from it.

    Args:
        points: ``(P, 2)``.
        segments: ``(S, 4)``, S >= 1.
    Returns:
        ``(distance (P,), normal (P, 2), index (P,))``; the normal points from the segment
        toward the point (``(1, 0)`` if the point lies on the segment).
    """
    px, py = points[:, :1], points[:, 1:2]
    x1, y1 = segments[:, 0], segments[:, 1]
    ex, ey = segments[:, 2] - x1, segments[:, 3] - y1
    inv_length2 = 1.0 / np.maximum(ex * ex + ey * ey, 1e-300)
    u = np.minimum(np.maximum(((px - x1) * ex + (py - y1) * ey) * inv_length2, 0.0), 1.0)
    vx = px - (x1 + u * ex)
    vy = py - (y1 + u * ey)
    dist2 = vx * vx + vy * vy
    idx = np.argmin(dist2, axis=1)
    rows = np.arange(len(points))
    d = np.sqrt(dist2[rows, idx])
    on = d <= 1e-12
    scale = 1.0 / np.where(on, 1.0, d)
    normal = np.stack([np.where(on, 1.0, vx[rows, idx] * scale),
                       np.where(on, 0.0, vy[rows, idx] * scale)], axis=1)
    return d, normal, idx


def nearest_segment(x, y, segments, candidates):
    """The segment nearest to one point among a few candidates, in plain floats.

    Args:
        x, y: the point, m.
        segments: a list of ``(x1, y1, x2, y2)`` tuples (``(S, 4)`` array ``.tolist()``).
        candidates: indices into ``segments`` to consider, in increasing order.
    Returns:
        ``(distance m, index)``, the first of equals; ``(inf, -1)`` for no candidates.
        The arithmetic is :func:`nearest_on_segments`' step for step, so both give the
        same distance; for one point and a handful of segments a loop is faster than
        numpy's per-call cost.
    """
    best, best_i = math.inf, -1
    for i in candidates:
        x1, y1, x2, y2 = segments[i]
        ex, ey = x2 - x1, y2 - y1
        inv_length2 = 1.0 / max(ex * ex + ey * ey, 1e-300)
        u = min(max(((x - x1) * ex + (y - y1) * ey) * inv_length2, 0.0), 1.0)
        vx, vy = x - (x1 + u * ex), y - (y1 + u * ey)
        dist2 = vx * vx + vy * vy
        if dist2 < best:
            best, best_i = dist2, i
    return math.sqrt(best), best_i


def points_in_polygons(points, edges, edge_owner, n_polygons):
    """Which polygon (if any) holds each point, by the even-odd crossing rule.

    Args:
        points: ``(P, 2)``.
        edges: ``(E, 4)`` polygon edges; ``edge_owner`` ``(E,)`` the polygon of each edge.
    Returns:
        ``(P,)`` bool: inside at least one polygon.
    """
    if n_polygons == 0 or len(points) == 0:
        return np.zeros(len(points), bool)
    px, py = points[:, :1], points[:, 1:2]
    x1, y1, x2, y2 = edges[:, 0], edges[:, 1], edges[:, 2], edges[:, 3]
    straddle = (y1 > py) != (y2 > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x1 + (py - y1) * (x2 - x1) / (y2 - y1)
    crossing = straddle & (px < x_cross)
    # Crossings counted per polygon: (P, E) @ (E, n_polygons) one-hot of edge owners.
    per_polygon = crossing.astype(np.int64) @ np.eye(n_polygons, dtype=np.int64)[edge_owner]
    return np.any(per_polygon % 2 == 1, axis=1)
