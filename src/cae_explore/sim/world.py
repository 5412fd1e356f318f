"""Worlds: static geometry, start, goal and pedestrians, loaded from YAML and checked.

The format is documented in ``worlds/README.md``. A map_server YAML (``image``,
``resolution``, ``origin``, ...) is a world too; its start and goal come from the caller.
Every problem is reported as a :class:`~cae_explore.errors.WorldError` naming the file,
the key and what is wrong.
"""
import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import yaml

from ..errors import CaeError, WorldError
from .distance_field import DistanceField
from .geometry import nearest_on_segments, nearest_segment, points_in_polygons
from .laser import laser_from_spec
from .occupancy_image import OccupancyImage
from .image_io import read_image

WORLD_KEYS = {"name", "description", "laser", "robot", "start", "goal", "walls", "polygons",
              "boxes", "circles", "map", "pedestrians", "pedestrian_defaults", "pedestrian_jitter",
              "generator"}
MAP_KEYS = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode",
            "unknown_is_occupied"}
PEDESTRIAN_KEYS = {"start", "waypoints", "mode", "wander", "speed", "radius", "reacts_to_robot",
                   "count", "area"}
PEDESTRIAN_DEFAULTS = {"speed": 1.0, "radius": 0.25, "reacts_to_robot": True, "mode": "loop"}
GENERATOR_KEYS = {"size", "boxes", "box_size", "walls", "wall_length", "circles",
                  "circle_radius", "pedestrians", "crossers", "head_on_probability",
                  "goal_distance", "clearance"}
JITTER_KEYS = {"speed", "start"}


@dataclass
class PedestrianSpec:
    """One pedestrian as the world describes it.

    ``waypoints`` (K, 2) are walked in order (``mode`` loop or pingpong); with ``wander``
    set to ``(cx, cy, radius)`` the pedestrian picks random free targets in that disc.
    ``start`` None means a random free place in ``area`` (or the wander disc) at reset.
    """

    start: object
    waypoints: np.ndarray
    mode: str
    wander: object
    area: object
    speed: float
    radius: float
    reacts_to_robot: bool


@dataclass
class World:
    """Static geometry plus what a run needs. Distances in m, angles in rad.

    Attributes:
        segments: ``(S, 4)`` every straight surface: walls and polygon/box edges.
        polygon_edges, polygon_owner, n_polygons: solid polygons (boxes included), edges in
            counter-clockwise order; they are also the last rows of ``segments``.
        circles: ``(C, 3)`` solid discs ``x, y, r``.
        image: :class:`OccupancyImage` or None.
        start: ``(x, y, yaw)`` or None; goal: ``(x, y)`` or None.
        laser: :class:`LaserParams` the world asks for.
        pedestrians: list of :class:`PedestrianSpec`.
        generator: dict of random-layout settings (training worlds) or None.
        pedestrian_jitter: ``{"speed": s, "start": d}``: each reset scales every
            pedestrian's speed by a factor drawn from ``[1 - s, 1 + s]`` and moves a
            waypoint walker's start up to ``d`` m along its first leg, so seeded runs of a
            fixed scene differ (our choice, for the avoidance scenes). None: no jitter.
    """

    name: str
    path: str
    segments: np.ndarray
    polygon_edges: np.ndarray
    polygon_owner: np.ndarray
    n_polygons: int
    circles: np.ndarray
    image: object = None
    start: object = None
    goal: object = None
    laser: object = None
    robot: dict = field(default_factory=dict)
    pedestrians: list = field(default_factory=list)
    generator: object = None
    pedestrian_jitter: object = None
    description: str = ""

    @cached_property
    def field(self):
        """:class:`DistanceField` of the static geometry (built on first use)."""
        return DistanceField(self)

    @property
    def bounds(self):
        """``(xmin, ymin, xmax, ymax)`` of all geometry, m."""
        xs, ys = [], []
        if len(self.segments):
            xs += [self.segments[:, 0], self.segments[:, 2]]
            ys += [self.segments[:, 1], self.segments[:, 3]]
        if len(self.circles):
            r = self.circles[:, 2]
            xs += [self.circles[:, 0] - r, self.circles[:, 0] + r]
            ys += [self.circles[:, 1] - r, self.circles[:, 1] + r]
        if self.image is not None:
            x0, y0, x1, y1 = self.image.extent
            xs += [np.array([x0, x1])]
            ys += [np.array([y0, y1])]
        if not xs:
            return (-1.0, -1.0, 1.0, 1.0)
        xs, ys = np.concatenate(xs), np.concatenate(ys)
        return float(xs.min()), float(ys.min()), float(xs.max()), float(ys.max())

    def clearance(self, points, reach=2.0):
        """Distance from each point to the nearest static surface, m; 0 inside a solid.

        ``points`` ``(P, 2)``. Distances beyond ``reach`` may be reported as ``reach``
        or more (the image part looks only that far).
        """
        points = np.asarray(points, np.float64).reshape(-1, 2)
        best = np.full(len(points), np.inf)
        if len(self.segments):
            best = np.minimum(best, nearest_on_segments(points, self.segments)[0])
        if len(self.circles):
            d = np.hypot(points[:, :1] - self.circles[:, 0], points[:, 1:] - self.circles[:, 1])
            best = np.minimum(best, np.maximum(d - self.circles[:, 2], 0.0).min(axis=1))
        if self.image is not None:
            best = np.minimum(best, self.image.clearance(points, reach))
        inside = points_in_polygons(points, self.polygon_edges, self.polygon_owner,
                                    self.n_polygons)
        best[inside] = 0.0
        return best

    def clearance_at(self, x, y, reach=2.0):
        """:meth:`clearance` of the one point (x, y), m: the same value, bit for bit, faster.

        The distance field bounds the answer from above (its lookup plus ``error_below``),
        so only the segments that near need the exact test; a point inside a solid (true
        distance 0) looks up at most ``error``, so only those need the inside test. Off the
        field's grid (where it bounds nothing) this is :meth:`clearance`.
        """
        f = self.field
        if not f.covers(x, y):
            return float(self.clearance([[x, y]], reach)[0])
        approx = f.distance_at(x, y)
        best, _ = nearest_segment(x, y, self.segment_list,
                                  self.segments_near(x, y, approx + f.error_below + 1e-9))
        if len(self.circles):
            c = self.circles
            best = min(best, float(np.maximum(np.hypot(x - c[:, 0], y - c[:, 1]) - c[:, 2],
                                              0.0).min()))
        if self.image is not None:
            best = min(best, float(self.image.clearance(np.array([[x, y]]), reach)[0]))
        if self.n_polygons and approx <= f.error and points_in_polygons(
                np.array([[x, y]]), self.polygon_edges, self.polygon_owner, self.n_polygons)[0]:
            return 0.0
        return best

    @cached_property
    def segment_list(self):
        """``segments`` as a list of ``(x1, y1, x2, y2)`` float tuples (for scalar loops)."""
        return self.segments.reshape(-1, 4).tolist()

    @cached_property
    def _segment_boxes(self):
        seg = self.segments.reshape(-1, 4)
        return (np.minimum(seg[:, 0], seg[:, 2]), np.minimum(seg[:, 1], seg[:, 3]),
                np.maximum(seg[:, 0], seg[:, 2]), np.maximum(seg[:, 1], seg[:, 3]))

    def segments_near(self, x, y, distance):
        """Indices (a list, increasing) of the segments whose bounding box, grown by
        ``distance`` m, holds (x, y): every segment within that distance is among them."""
        x_lo, y_lo, x_hi, y_hi = self._segment_boxes
        return ((x_lo <= x + distance) & (x_hi >= x - distance) & (y_lo <= y + distance)
                & (y_hi >= y - distance)).nonzero()[0].tolist()

    def is_free(self, points, radius):
        """Whether a disc of ``radius`` m at each point touches no static surface."""
        return self.clearance(points, reach=radius + 0.1) > radius

    def is_free_at(self, x, y, radius):
        """:meth:`is_free` of the one point (x, y), by :meth:`clearance_at` (the same answer;
        it builds the distance field on first use)."""
        return self.clearance_at(x, y, reach=radius + 0.1) > radius


# ---------------------------------------------------------------------------- loading


def yaml_problem(exc):
    """A YAML error in one line: what is wrong and where (line and column, 1-based)."""
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return problem if mark is None else f"{problem} (line {mark.line + 1}, column {mark.column + 1})"


def load_world(path, start=None, goal=None):
    """Load and check a world YAML (or a bare map_server YAML).

    Args:
        path: the YAML file.
        start: ``(x, y, yaw)`` overriding the file's start (required for a bare map).
        goal: ``(x, y)`` overriding the file's goal.
    Raises:
        WorldError: naming the file, the key and the problem.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise WorldError(path, None, f"cannot read the world file ({exc.strerror})") from None
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise WorldError(path, None, f"not valid YAML: {yaml_problem(exc)}") from None
    if not isinstance(doc, dict):
        raise WorldError(path, None, "expected a mapping of world keys at the top level")
    if "image" in doc and "resolution" in doc:  # a bare map_server map
        doc = {"name": path.stem, "map": doc}
    return build_world(doc, path, path.parent, start=start, goal=goal)


def build_world(doc, path, base_dir, start=None, goal=None):
    """Build a :class:`World` from an already parsed mapping (see :func:`load_world`)."""
    chk = _Checker(path)
    chk.keys(doc, WORLD_KEYS, None)
    segments, poly_edges, poly_owner = [], [], []
    for i, line in enumerate(chk.list(doc, "walls")):
        pts = chk.points(line, f"walls[{i}]", min_count=2)
        segments.append(np.hstack([pts[:-1], pts[1:]]))
    polygons = [chk.points(p, f"polygons[{i}]", min_count=3)
                for i, p in enumerate(chk.list(doc, "polygons"))]
    for i, box in enumerate(chk.list(doc, "boxes")):
        polygons.append(chk.box(box, f"boxes[{i}]"))
    for owner, poly in enumerate(polygons):
        # Counter-clockwise order: the inside lies left of every edge (used for culling).
        x, y = poly[:, 0], poly[:, 1]
        if np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y) < 0:
            poly = poly[::-1]
        edges = np.hstack([poly, np.roll(poly, -1, axis=0)])
        poly_edges.append(edges)
        poly_owner.append(np.full(len(edges), owner))
    circles = [chk.circle(c, f"circles[{i}]") for i, c in enumerate(chk.list(doc, "circles"))]

    image = chk.map(doc.get("map"), base_dir) if "map" in doc else None
    poly_edges = np.vstack(poly_edges) if poly_edges else np.zeros((0, 4))
    all_segments = np.vstack(segments + [poly_edges]) if segments or len(poly_edges) else np.zeros((0, 4))
    try:
        laser = laser_from_spec(doc.get("laser"))
    except CaeError as exc:
        raise WorldError(path, "laser", str(exc)) from None
    robot = chk.robot(doc.get("robot", {}))
    world = World(
        name=str(doc.get("name", Path(path).stem)), path=str(path),
        segments=all_segments.astype(np.float64), polygon_edges=poly_edges,
        polygon_owner=np.concatenate(poly_owner) if poly_owner else np.zeros(0, np.int64),
        n_polygons=len(polygons),
        circles=np.array(circles, np.float64).reshape(-1, 3), image=image,
        start=chk.pose(start if start is not None else doc.get("start"), "start"),
        goal=chk.point(goal if goal is not None else doc.get("goal"), "goal", optional=True),
        laser=laser, robot=robot, description=str(doc.get("description", "")),
        generator=chk.generator(doc.get("generator")),
        pedestrian_jitter=chk.jitter(doc.get("pedestrian_jitter")),
    )
    defaults = dict(PEDESTRIAN_DEFAULTS)
    if "pedestrian_defaults" in doc:
        chk.keys(doc["pedestrian_defaults"], PEDESTRIAN_KEYS, "pedestrian_defaults")
        defaults.update(doc["pedestrian_defaults"])
    for i, ped in enumerate(chk.list(doc, "pedestrians")):
        world.pedestrians += chk.pedestrian(ped, f"pedestrians[{i}]", defaults)
    from .robot import RobotParams
    radius = RobotParams(**robot).radius
    if world.start is not None and world.generator is None:
        if not world.is_free(np.array([world.start[:2]]), radius)[0]:
            raise WorldError(path, "start", f"the robot (radius {radius:g} m) at "
                             f"({world.start[0]:g}, {world.start[1]:g}) overlaps a wall or obstacle")
    for i, ped in enumerate(world.pedestrians):
        if ped.start is not None and not world.is_free(np.array([ped.start]), ped.radius)[0]:
            raise WorldError(path, f"pedestrians[{i}].start",
                             f"({ped.start[0]:g}, {ped.start[1]:g}) overlaps a wall or obstacle")
    return world


class _Checker:
    """Typed readers for world keys that raise :class:`WorldError` with the key's path."""

    def __init__(self, path):
        self.path = path

    def fail(self, key, problem):
        raise WorldError(self.path, key, problem)

    def keys(self, mapping, allowed, where):
        if not isinstance(mapping, dict):
            self.fail(where, f"expected a mapping, got {type(mapping).__name__}")
        for key in mapping:
            if key not in allowed:
                name = f"{where}.{key}" if where else str(key)
                self.fail(name, f"unknown key; expected one of {sorted(allowed)}")

    def list(self, doc, key):
        value = doc.get(key, [])
        if value is None:
            return []
        if not isinstance(value, list):
            self.fail(key, f"expected a list, got {type(value).__name__}")
        return value

    def number(self, value, key, low=-math.inf, high=math.inf, positive=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value):
            self.fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            self.fail(key, f"must be > 0, got {value}")
        if not low <= value <= high:
            self.fail(key, f"{value} is out of range [{low}, {high}]")
        return float(value)

    def point(self, value, key, optional=False):
        if value is None and optional:
            return None
        if not isinstance(value, (list, tuple)) or len(value) != 2:
            self.fail(key, f"expected [x, y] in m, got {value!r}")
        return tuple(self.number(v, key, -1e6, 1e6) for v in value)

    def pose(self, value, key):
        if value is None:
            return None
        if not isinstance(value, (list, tuple)) or len(value) not in (2, 3):
            self.fail(key, f"expected [x, y, yaw] in m, m, rad, got {value!r}")
        vals = [self.number(v, key, -1e6, 1e6) for v in value]
        return (vals[0], vals[1], vals[2] if len(vals) == 3 else 0.0)

    def points(self, value, key, min_count):
        if not isinstance(value, list) or len(value) < min_count:
            self.fail(key, f"expected a list of at least {min_count} [x, y] points")
        return np.array([self.point(p, f"{key}[{j}]") for j, p in enumerate(value)])

    def box(self, value, key):
        self.keys(value, {"center", "size", "yaw"}, key)
        cx, cy = self.point(value.get("center"), f"{key}.center")
        size = value.get("size")
        if not isinstance(size, (list, tuple)) or len(size) != 2:
            self.fail(f"{key}.size", f"expected [width, height] in m, got {size!r}")
        w, h = (self.number(s, f"{key}.size", positive=True) for s in size)
        yaw = self.number(value.get("yaw", 0.0), f"{key}.yaw")
        c, s = math.cos(yaw), math.sin(yaw)
        local = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) / 2
        return np.stack([cx + local[:, 0] * c - local[:, 1] * s,
                         cy + local[:, 0] * s + local[:, 1] * c], axis=1)

    def circle(self, value, key):
        self.keys(value, {"center", "radius"}, key)
        cx, cy = self.point(value.get("center"), f"{key}.center")
        return cx, cy, self.number(value.get("radius"), f"{key}.radius", positive=True)

    def map(self, value, base_dir):
        if isinstance(value, str):
            map_yaml = (Path(base_dir) / value)
            try:
                value = yaml.safe_load(map_yaml.read_text())
            except OSError as exc:
                self.fail("map", f"cannot read map file {map_yaml} ({exc.strerror})")
            except yaml.YAMLError as exc:
                self.fail("map", f"{map_yaml} is not valid YAML: {yaml_problem(exc)}")
            base_dir = map_yaml.parent
        self.keys(value, MAP_KEYS, "map")
        if "image" not in value:
            self.fail("map.image", "missing: the occupancy image file")
        if value.get("mode", "trinary") not in ("trinary", "scale", "raw"):
            self.fail("map.mode", f"unknown mode {value['mode']!r}")
        image_path = Path(base_dir) / str(value["image"])
        if not image_path.is_file():
            self.fail("map.image", f"image file {image_path} does not exist")
        res = self.number(value.get("resolution"), "map.resolution", positive=True)
        origin = value.get("origin", [0.0, 0.0, 0.0])
        if not isinstance(origin, list) or len(origin) != 3:
            self.fail("map.origin", f"expected [x, y, yaw], got {origin!r}")
        origin = [self.number(v, "map.origin") for v in origin]
        occ = self.number(value.get("occupied_thresh", 0.65), "map.occupied_thresh", 0, 1)
        free = self.number(value.get("free_thresh", 0.196), "map.free_thresh", 0, 1)
        if free > occ:
            self.fail("map.free_thresh", f"{free} is above occupied_thresh {occ}")
        try:
            pixels = read_image(image_path)
        except CaeError as exc:
            self.fail("map.image", str(exc))
        return OccupancyImage(pixels, res, origin, negate=bool(value.get("negate", 0)),
                              occupied_thresh=occ, free_thresh=free,
                              unknown_is_occupied=bool(value.get("unknown_is_occupied", False)))

    def robot(self, value):
        from .robot import RobotParams
        if value is None:
            return {}
        self.keys(value, set(RobotParams.__dataclass_fields__), "robot")
        try:
            RobotParams(**value)
        except CaeError as exc:
            self.fail("robot", str(exc))
        return dict(value)

    def pedestrian(self, value, key, defaults):
        self.keys(value, PEDESTRIAN_KEYS, key)
        spec = dict(defaults)
        spec.update(value)
        speed = self.number(spec["speed"], f"{key}.speed", 0.5, 1.5)
        radius = self.number(spec["radius"], f"{key}.radius", positive=True)
        if radius > 1.0:
            self.fail(f"{key}.radius", f"{radius} m is not a person (at most 1 m)")
        mode = spec["mode"]
        if mode not in ("loop", "pingpong"):
            self.fail(f"{key}.mode", f"expected loop or pingpong, got {mode!r}")
        reacts = spec["reacts_to_robot"]
        if not isinstance(reacts, bool):
            self.fail(f"{key}.reacts_to_robot", f"expected true or false, got {reacts!r}")
        wander = None
        if "wander" in value:
            self.keys(value["wander"], {"center", "radius"}, f"{key}.wander")
            c = self.point(value["wander"].get("center"), f"{key}.wander.center")
            wander = (c[0], c[1], self.number(value["wander"].get("radius"),
                                              f"{key}.wander.radius", positive=True))
        area = None
        if "area" in value:
            a = value["area"]
            if not isinstance(a, list) or len(a) != 4:
                self.fail(f"{key}.area", f"expected [xmin, ymin, xmax, ymax], got {a!r}")
            area = tuple(self.number(v, f"{key}.area") for v in a)
            if area[2] <= area[0] or area[3] <= area[1]:
                self.fail(f"{key}.area", "xmax/ymax must exceed xmin/ymin")
            if wander is None:
                wander = ((area[0] + area[2]) / 2, (area[1] + area[3]) / 2,
                          math.hypot(area[2] - area[0], area[3] - area[1]) / 2)
        waypoints = np.zeros((0, 2))
        if "waypoints" in value:
            waypoints = self.points(value["waypoints"], f"{key}.waypoints", 1)
        if wander is None and len(waypoints) == 0:
            self.fail(key, "needs waypoints, wander or area to know where to walk")
        start = self.point(value.get("start"), f"{key}.start", optional=True)
        if start is None and wander is None:
            start = tuple(waypoints[0])
        count = value.get("count", 1)
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            self.fail(f"{key}.count", f"expected a whole number >= 1, got {count!r}")
        if count > 1 and start is not None:
            self.fail(f"{key}.count", "several pedestrians cannot share one start; drop start")
        return [PedestrianSpec(start, waypoints, mode, wander, area, speed, radius, reacts)
                for _ in range(count)]

    def jitter(self, value):
        if value is None:
            return None
        self.keys(value, JITTER_KEYS, "pedestrian_jitter")
        return {"speed": self.number(value.get("speed", 0.0), "pedestrian_jitter.speed", 0, 0.9),
                "start": self.number(value.get("start", 0.0), "pedestrian_jitter.start", 0, 100)}

    def generator(self, value):
        if value is None:
            return None
        self.keys(value, GENERATOR_KEYS, "generator")
        out = dict(size=[10.0, 10.0], boxes=[3, 6], box_size=[0.3, 1.5], walls=[0, 2],
                   wall_length=[1.0, 4.0], circles=[0, 3], circle_radius=[0.15, 0.5],
                   pedestrians=[0, 0], crossers=[0, 0], head_on_probability=0.35,
                   goal_distance=[2.0, 8.0], clearance=0.3)
        for k, v in value.items():
            if k == "clearance":
                out[k] = self.number(v, f"generator.{k}", 0, 10)
                continue
            if k == "head_on_probability":
                out[k] = self.number(v, f"generator.{k}", 0, 1)
                continue
            if k == "size":  # the arena's width and height, not a range
                if not isinstance(v, list) or len(v) != 2:
                    self.fail("generator.size", f"expected [width, height], got {v!r}")
                out[k] = [self.number(x, "generator.size", 1, 1e4) for x in v]
                continue
            if not isinstance(v, list) or len(v) != 2:
                self.fail(f"generator.{k}", f"expected [low, high], got {v!r}")
            lo, hi = (self.number(x, f"generator.{k}", 0, 1e4) for x in v)
            if hi < lo:
                self.fail(f"generator.{k}", f"high {hi} is below low {lo}")
            out[k] = [lo, hi]
        return out
