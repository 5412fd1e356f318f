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


def _beam_pairs(phi_lo, span, increment, n_beams):
    """Every (primitive, beam) pair whose beam lies in the primitive's angular interval.

    Args:
        phi_lo: ``(K,)`` start of each interval measured from beam 0, in [0, 2 pi).
        span: ``(K,)`` interval width, rad, in [0, pi].
        increment: beam spacing, rad, > 0.
    Returns:
        ``(owner, beam)`` flat int arrays. An interval running past 2 pi wraps onto the
        first beams. One spare beam is kept at each end; the intersection tests that follow
        are exact, so spares cost only time.
    """
    lo = phi_lo / increment
    hi = lo + span / increment
    start = lo.astype(np.int64)  # floor: lo >= 0
    stop = np.minimum(hi.astype(np.int64) + 2, n_beams)
    owner = np.arange(len(lo))
    wrapped = hi >= TWO_PI / increment - 1.0
    if wrapped.any():
        wrap_stop = np.minimum((hi[wrapped] - TWO_PI / increment).astype(np.int64) + 2, n_beams)
        owner = np.concatenate([owner, owner[wrapped]])
        start = np.concatenate([start, np.zeros(len(wrap_stop), np.int64)])
        stop = np.concatenate([stop, wrap_stop])
    counts = np.maximum(stop - start, 0)
    ends = np.cumsum(counts)
    pair_owner = np.repeat(owner, counts)
    beam = np.arange(ends[-1] if len(ends) else 0) + np.repeat(start - (ends - counts), counts)
    return pair_owner, beam


def cast_segments(ox, oy, first_angle, increment, cos_b, sin_b, segments, one_sided=None):
    """Distance along each beam to the nearest segment; ``inf`` where none is hit.

    Args:
        ox, oy: beam origin in the world frame, m.
        first_angle: world angle of beam 0, rad; beam i points at first_angle + i * increment.
        increment: beam spacing, rad, > 0.
        cos_b, sin_b: ``(N,)`` world-frame beam directions (precomputed by the caller).
        segments: ``(S, 4)`` segments.
        one_sided: optional ``(S,)`` bool: edges of solid counter-clockwise polygons, which
            can only be hit from their outer (right-hand) side; the others are skipped.
    Returns:
        ``(N,)`` float64 distances, m.
    """
    ranges = np.full(len(cos_b), np.inf)
    if one_sided is not None:
        # Back faces of solids are never the first surface a beam meets from outside.
        facing = (segments[:, 2] - segments[:, 0]) * (oy - segments[:, 1]) - (
            segments[:, 3] - segments[:, 1]) * (ox - segments[:, 0]) < 0
        segments = segments[facing | ~one_sided]
    if len(segments) == 0:
        return ranges
    x1 = segments[:, 0] - ox
    y1 = segments[:, 1] - oy
    x2 = segments[:, 2] - ox
    y2 = segments[:, 3] - oy
    phi1 = np.arctan2(y1, x1) - first_angle
    span = np.arctan2(y2, x2) - first_angle - phi1
    # A segment subtends the shorter arc between its end points (exactly pi when the origin
    # lies on it, a contact: the test below is still right for every beam).
    span = (span + math.pi) % TWO_PI - math.pi
    phi_lo = np.where(span < 0, phi1 + span, phi1) % TWO_PI
    seg, beam = _beam_pairs(phi_lo, np.abs(span), increment, len(cos_b))
    if len(beam) == 0:
        return ranges
    # Ray o + t d against segment p1 + u e, solved with 2D cross products.
    px, py = x1[seg], y1[seg]
    ex, ey = x2[seg] - px, y2[seg] - py
    dx, dy = cos_b[beam], sin_b[beam]
    denom = dx * ey - dy * ex
    parallel = denom == 0
    inv = 1.0 / (denom + parallel)  # parallel beams never hit: masked out below
    t = (px * ey - py * ex) * inv
    u = (px * dy - py * dx) * inv
    ok = ~parallel & (t >= 0) & (u >= 0) & (u <= 1)
    np.minimum.at(ranges, beam[ok], t[ok])
    return ranges


def cast_circles(ox, oy, first_angle, increment, cos_b, sin_b, circles):
    """Distance along each beam to the nearest circle; ``inf`` where none is hit.

    Arguments as :func:`cast_segments`, with ``circles`` an ``(C, 3)`` array. A beam origin
    inside a circle reads 0 on every beam (a contact, not a measurement).
    """
    ranges = np.full(len(cos_b), np.inf)
    if len(circles) == 0:
        return ranges
    cx = circles[:, 0] - ox
    cy = circles[:, 1] - oy
    r = circles[:, 2]
    dist2 = cx * cx + cy * cy
    if np.any(dist2 <= r * r):
        ranges[:] = 0.0
        return ranges
    half = np.arcsin(r / np.sqrt(dist2))
    phi_lo = (np.arctan2(cy, cx) - half - first_angle) % TWO_PI
    circ, beam = _beam_pairs(phi_lo, 2 * half, increment, len(cos_b))
    b = cos_b[beam] * cx[circ] + sin_b[beam] * cy[circ]
    disc = b * b - (dist2[circ] - r[circ] ** 2)
    ok = (disc >= 0) & (b > 0)
    np.minimum.at(ranges, beam[ok], b[ok] - np.sqrt(disc[ok]))
    return ranges


def point_segment_distance(px, py, segments):
    """Distance from point(s) to each segment.

    ``px, py`` are scalars (result ``(S,)``) or ``(P, 1)`` columns (result ``(P, S)``).
    """
    x1, y1 = segments[:, 0], segments[:, 1]
    ex, ey = segments[:, 2] - x1, segments[:, 3] - y1
    inv_length2 = 1.0 / np.maximum(ex * ex + ey * ey, 1e-300)
    u = np.clip(((px - x1) * ex + (py - y1) * ey) * inv_length2, 0.0, 1.0)
    return np.hypot(px - (x1 + u * ex), py - (y1 + u * ey))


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
    u = np.clip(((px - x1) * ex + (py - y1) * ey) * inv_length2, 0.0, 1.0)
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
