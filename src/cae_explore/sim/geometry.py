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


def _beam_pairs(phi, span, increment, n_beams):
    """Every (primitive, beam) pair whose beam lies in the primitive's angular interval.

    Angles are measured from the seam: the middle of the laser's blind sector (beam 0 for a
    full circle), so that only intervals reaching behind the laser need to wrap.

    Args:
        phi: ``(K,)`` start of each interval, rad from the seam, in [0, 2 pi).
        span: ``(K,)`` interval width, rad, in [0, pi].
        increment: beam spacing, rad, > 0.
        n_beams: number of beams N, spread over (N - 1) increments centred opposite the seam.
    Returns:
        ``(owner, beam)`` flat int arrays, sorted by owner. The bounds are widened by a
        millionth of a beam so that a beam grazing an end is kept; the intersection tests
        that follow decide exactly.
    """
    seam = max(TWO_PI - (n_beams - 1) * increment, 0.0) / 2  # beam 0 is this far from it
    per_rad = 1.0 / increment
    lo = phi * per_rad - (seam * per_rad + 1e-6)
    hi = lo + (span * per_rad + 2e-6)
    start = np.maximum(np.ceil(lo), 0.0).astype(np.int64)
    stop = np.minimum(np.floor(hi), n_beams - 1).astype(np.int64) + 1
    owner = np.arange(len(lo))
    # Past the seam an interval covers the first beams again, if it reaches beam 0 there.
    full_turn = TWO_PI * per_rad
    wrapped = hi >= full_turn
    if wrapped.any():
        wrap_stop = np.minimum(np.floor(hi[wrapped] - full_turn), n_beams - 1).astype(np.int64) + 1
        owner = np.concatenate([owner, owner[wrapped]])
        start = np.concatenate([start, np.zeros(len(wrap_stop), np.int64)])
        stop = np.concatenate([stop, wrap_stop])
        order = np.argsort(owner, kind="stable")  # keep the pairs grouped by owner
        owner, start, stop = owner[order], start[order], stop[order]
    counts = np.maximum(stop - start, 0)
    ends = np.cumsum(counts)
    pair_owner = np.repeat(owner, counts)
    beam = np.arange(len(pair_owner)) + np.repeat(start - ends + counts, counts)
    return pair_owner, beam


def cast(ox, oy, first_angle, increment, cos_b, sin_b, segments, circles, one_sided=None):
    """Distance along each beam to the nearest segment or circle; ``inf`` where none is hit.

    Args:
        ox, oy: beam origin in the world frame, m.
        first_angle: world angle of beam 0, rad; beam i points at first_angle + i * increment.
        increment: beam spacing, rad, > 0.
        cos_b, sin_b: ``(N,)`` world-frame beam directions (precomputed by the caller).
        segments: ``(S, 4)`` segments.
        circles: ``(C, 3)`` solid discs.
        one_sided: optional ``(S,)`` bool: edges of solid counter-clockwise polygons, which
            can only be hit from their outer (right-hand) side; the others are skipped.
    Returns:
        ``(N,)`` float64 distances, m. An origin inside a circle reads 0 on every beam (a
        contact, not a measurement).

    A beam inside a primitive's angular interval meets it, so no pair needs an in-segment
    or in-front test: the ray meets a segment's line at ``cross(p, q) / cross(d, q - p)``
    (p, q its ends relative to the origin) and a disc at the nearer root. This keeps the
    numpy calls per scan few, which is what a scan costs at these sizes.
    """
    n = len(cos_b)
    # Rows relative to the origin, (4, S) and (3, C): contiguous rows gather fast.
    seg = np.subtract(segments.T, np.array([[ox], [oy], [ox], [oy]]), order="C")
    # cross(p - o, q - o) < 0 when the origin o is right of p -> q: outside a
    # counter-clockwise solid, facing that edge.
    p_cross_q = seg[0] * seg[3] - seg[1] * seg[2]
    if one_sided is not None:
        # Back faces of solids are never the first surface a beam meets from outside.
        keep = (p_cross_q < 0) | ~one_sided
        seg, p_cross_q = seg[:, keep], p_cross_q[keep]
    cx, cy, r = np.subtract(circles.T, np.array([[ox], [oy], [0.0]]), order="C")
    dist2 = cx * cx + cy * cy
    reach2 = dist2 - r * r  # squared tangent length; <= 0 inside the disc
    if len(reach2) and reach2.min() <= 0:
        return np.zeros(n)
    # Angular interval of each primitive, from the seam behind the laser. A segment
    # subtends the shorter arc between its end points (exactly pi when the origin lies on
    # its line between them: a contact, every beam of that half reads 0).
    seam_angle = first_angle - max(TWO_PI - (n - 1) * increment, 0.0) / 2
    phi1 = np.arctan2(seg[1], seg[0])
    span = (np.arctan2(seg[3], seg[2]) - phi1 + math.pi) % TWO_PI - math.pi
    half = np.arcsin(np.sqrt(r * r / dist2))
    phi_lo = np.concatenate([phi1 + np.minimum(span, 0.0), np.arctan2(cy, cx) - half])
    owner, beam = _beam_pairs((phi_lo - seam_angle) % TWO_PI,
                              np.concatenate([np.abs(span), 2 * half]), increment, n)
    n_seg = seg.shape[1]
    split = np.searchsorted(owner, n_seg)  # pairs come sorted by owner: segments first
    dx, dy = np.take(cos_b, beam), np.take(sin_b, beam)
    s_own = owner[:split]
    ex, ey = np.take(seg[2] - seg[0], s_own), np.take(seg[3] - seg[1], s_own)
    denom = dx[:split] * ey - dy[:split] * ex
    # A beam parallel to its segment (seen exactly edge-on) or meeting it behind the
    # origin (rounding at an interval's end) is no hit.
    with np.errstate(divide="ignore", invalid="ignore"):
        t_seg = np.take(p_cross_q, s_own) / denom
    t_seg[~(t_seg >= 0)] = np.inf  # also NaN (0 / 0)
    circ = owner[split:] - n_seg
    b = dx[split:] * np.take(cx, circ) + dy[split:] * np.take(cy, circ)
    # b^2 - reach2 >= 0 inside the interval; clamped for the rounding at its ends.
    t_circ = b - np.sqrt(np.maximum(b * b - np.take(reach2, circ), 0.0))
    ranges = np.full(n, np.inf)
    np.minimum.at(ranges, beam, np.concatenate([t_seg, t_circ]))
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
