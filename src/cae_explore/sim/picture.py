"""A PNG of a world with the robot, its path, the pedestrians and the latest scan.

Drawn with numpy into an RGB array (no plotting library on the robot side), then written
with :func:`~cae_explore.sim.image_io.write_png`. World x is to the right, y up.
"""
import math

import numpy as np

from .image_io import write_png

COLOURS = {
    "background": (255, 255, 255), "unknown": (205, 205, 205), "wall": (40, 40, 40),
    "obstacle": (110, 110, 110), "path": (30, 60, 200), "robot": (220, 40, 40),
    "scan": (250, 160, 30), "pedestrian": (0, 170, 210), "start": (150, 60, 200),
    "goal": (20, 180, 90),
}


class Canvas:
    """An RGB raster over a world rectangle. ``scale`` is pixels per metre."""

    def __init__(self, bounds, scale=20.0, margin=0.5):
        x0, y0, x1, y1 = bounds
        self.x0, self.y1, self.scale = x0 - margin, y1 + margin, float(scale)
        self.width = int(math.ceil((x1 - x0 + 2 * margin) * scale))
        self.height = int(math.ceil((y1 - y0 + 2 * margin) * scale))
        self.rgb = np.empty((self.height, self.width, 3), np.uint8)
        self.rgb[:] = COLOURS["background"]

    def to_pixels(self, xy):
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        col = ((xy[:, 0] - self.x0) * self.scale).astype(np.int64)
        row = ((self.y1 - xy[:, 1]) * self.scale).astype(np.int64)
        return col, row

    def dots(self, xy, colour, size=1):
        col, row = self.to_pixels(xy)
        for dc in range(-(size // 2), size // 2 + 1):
            for dr in range(-(size // 2), size // 2 + 1):
                c, r = col + dc, row + dr
                ok = (c >= 0) & (c < self.width) & (r >= 0) & (r < self.height)
                self.rgb[r[ok], c[ok]] = COLOURS.get(colour, colour)

    def segments(self, segs, colour, size=2):
        segs = np.asarray(segs, np.float64).reshape(-1, 4)
        if len(segs) == 0:
            return
        length = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
        counts = np.maximum((length * self.scale * 2).astype(np.int64), 1) + 1
        owner = np.repeat(np.arange(len(segs)), counts)
        u = (np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)) / (
            counts[owner] - 1).clip(min=1)
        s = segs[owner]
        pts = np.stack([s[:, 0] + u * (s[:, 2] - s[:, 0]), s[:, 1] + u * (s[:, 3] - s[:, 1])], 1)
        self.dots(pts, colour, size)

    def polyline(self, xy, colour, size=2):
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        if len(xy) >= 2:
            self.segments(np.hstack([xy[:-1], xy[1:]]), colour, size)

    def discs(self, centres, radii, colour):
        centres = np.asarray(centres, np.float64).reshape(-1, 2)
        for (cx, cy), r in zip(centres, np.broadcast_to(radii, len(centres))):
            rp = max(r * self.scale, 1.0)
            col, row = self.to_pixels([[cx, cy]])
            c0, r0 = col[0], row[0]
            k = int(math.ceil(rp))
            dc, dr = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
            inside = dc ** 2 + dr ** 2 <= rp ** 2
            c, rr = c0 + dc[inside], r0 + dr[inside]
            ok = (c >= 0) & (c < self.width) & (rr >= 0) & (rr < self.height)
            self.rgb[rr[ok], c[ok]] = COLOURS.get(colour, colour)

    def save(self, path):
        write_png(path, self.rgb)


def picture_scale(bounds, longest=800, least=12.0, most=80.0):
    """px per m for a picture of ``bounds`` ``(x0, y0, x1, y1)`` (m) whose longer side is
    about ``longest`` px, within ``[least, most]``: a fixed 12 px per m had drawn a 10 m
    world 120 px across."""
    x0, y0, x1, y1 = bounds
    side = max(x1 - x0, y1 - y0, 1e-6)
    return float(min(max(longest / side, least), most))


def draw_world(world, scale=20.0):
    """A :class:`Canvas` with the world's static geometry, start and goal."""
    canvas = Canvas(world.bounds, scale)
    if world.image is not None:
        img = world.image
        iy, ix = np.nonzero(img.occupied | img.unknown)
        occ = img.occupied[iy, ix]
        u, v = (ix + 0.5) * img.resolution, (iy + 0.5) * img.resolution
        c, s = math.cos(img.origin[2]), math.sin(img.origin[2])
        pts = np.stack([img.origin[0] + u * c - v * s, img.origin[1] + u * s + v * c], 1)
        size = max(1, int(round(img.resolution * scale)))
        canvas.dots(pts[~occ], "unknown", size)
        canvas.dots(pts[occ], "wall", size)
    n_walls = len(world.segments) - len(world.polygon_edges)
    canvas.segments(world.segments[:n_walls], "wall", 3)
    canvas.segments(world.polygon_edges, "obstacle", 2)
    if len(world.circles):
        canvas.discs(world.circles[:, :2], world.circles[:, 2], "obstacle")
    if world.start is not None:
        canvas.discs([world.start[:2]], 0.25, "start")
    if world.goal is not None:
        canvas.discs([world.goal], 0.25, "goal")
    return canvas


def save_picture(path, sim, path_xy=(), scale=20.0):
    """Write a PNG of ``sim``'s world with the robot, ``path_xy`` (K, 2), pedestrians and scan."""
    canvas = draw_world(sim.world, scale)
    canvas.polyline(path_xy, "path", 2)
    x, y, yaw = sim.pose
    scan = sim.scan()
    angles = yaw + sim.laser.mount_yaw + scan.angle_min + scan.angle_increment * np.arange(
        len(scan.ranges))
    ok = np.isfinite(scan.ranges) & (scan.ranges > 0)
    r = scan.ranges[ok].astype(np.float64)
    canvas.dots(np.stack([x + r * np.cos(angles[ok]), y + r * np.sin(angles[ok])], 1), "scan", 2)
    if len(sim.crowd):
        canvas.discs(sim.crowd.pos, sim.crowd.radius, "pedestrian")
    canvas.discs([[x, y]], sim.robot.radius, "robot")
    nose = 1.6 * sim.robot.radius
    canvas.dots([[x + nose * math.cos(yaw), y + nose * math.sin(yaw)]], "wall", 2)
    canvas.save(path)
    return canvas
