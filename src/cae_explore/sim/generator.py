"""Random training layouts: an arena with boxes, walls, pillars and pedestrians from a seed.

A world with a ``generator`` section is a family of worlds: every ``reset(seed)`` builds a
new layout from the seed (DRL-robot-navigation's random boxes, made reproducible). The
ranges are the generator's keys, documented in ``worlds/README.md``.
"""
import math

import numpy as np

from ..errors import WorldError
from .world import PedestrianSpec, build_world


def generate_layout(template, rng, robot_radius):
    """A new :class:`World` drawn from ``template.generator`` with ``rng``.

    The arena is a closed rectangle ``size`` m centred on the origin. Obstacles may overlap
    (as clutter does); the robot's start and the goal are drawn with ``clearance`` m to
    spare around the robot, the goal ``goal_distance`` m from the start.
    """
    g = template.generator
    w, h = g["size"]
    hx, hy = w / 2, h / 2
    doc = {"name": template.name, "walls": [[[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy],
                                             [-hx, -hy]]],
           "boxes": [], "circles": [], "laser": None}

    def count(key):
        lo, hi = g[key]
        return int(rng.integers(int(lo), int(hi) + 1))

    def inside(margin):
        return [float(rng.uniform(-hx + margin, hx - margin)),
                float(rng.uniform(-hy + margin, hy - margin))]

    for _ in range(count("boxes")):
        size = [float(rng.uniform(*g["box_size"])), float(rng.uniform(*g["box_size"]))]
        doc["boxes"].append({"center": inside(0.5), "size": size,
                             "yaw": float(rng.uniform(-math.pi, math.pi))})
    for _ in range(count("walls")):
        a = inside(0.5)
        length, angle = float(rng.uniform(*g["wall_length"])), float(rng.uniform(0, math.pi))
        b = [a[0] + length * math.cos(angle), a[1] + length * math.sin(angle)]
        b = [min(max(b[0], -hx), hx), min(max(b[1], -hy), hy)]
        doc["walls"].append([a, b])
    for _ in range(count("circles")):
        doc["circles"].append({"center": inside(0.5), "radius": float(rng.uniform(*g["circle_radius"]))})
    world = build_world(doc, template.path, template.path)
    world.laser, world.robot = template.laser, template.robot
    world.description = template.description

    margin = robot_radius + g["clearance"]
    start = _sample(world, rng, margin, inside, lambda p: True)
    if start is None:
        raise WorldError(template.path, "generator", "no free start pose in the generated layout")
    lo, hi = g["goal_distance"]
    goal = _sample(world, rng, margin, inside,
                   lambda p: lo <= math.hypot(p[0] - start[0], p[1] - start[1]) <= hi)
    if goal is None:
        raise WorldError(template.path, "generator.goal_distance",
                         f"no free goal {lo:g}-{hi:g} m from the start in the generated layout")
    world.start = (start[0], start[1], float(rng.uniform(-math.pi, math.pi)))
    world.goal = (goal[0], goal[1])
    world.generator = None

    # Pedestrians wander anywhere in the arena, starting away from the robot.
    n_peds = count("pedestrians")
    if n_peds:
        speeds = rng.uniform(0.5, 1.5, n_peds)
        world.pedestrians = [
            PedestrianSpec(None, np.zeros((0, 2)), "loop", (0.0, 0.0, math.hypot(hx, hy)),
                           (-hx + 0.5, -hy + 0.5, hx - 0.5, hy - 0.5), float(s), 0.25, True)
            for s in speeds]
    n_crossers = count("crossers")
    world.pedestrians = list(world.pedestrians) + [
        _crosser(world, rng, hx, hy, g["head_on_probability"])
        for _ in range(n_crossers)]
    return world


def _crosser(world, rng, hx, hy, head_on, radius=0.25):
    """A pedestrian that ignores the robot and walks across (or head-on along) its way.

    The avoidance scenes' situations drawn at random (our choice): with probability
    ``head_on`` it walks from beyond the goal back past the start, head-on; otherwise to and
    fro on a 4-8 m line that crosses the start-goal segment at 30-90 deg, 30-90% of the way
    along; 0.5-1.2 m/s (faster walkers that ignore the robot and come at it head-on leave
    a 0.5 m/s robot no way out, and training then only learns to freeze). It starts at a
    free point of its line at least 1.5 m from the robot (or at the line's end when 50
    draws find none).
    """
    sx, sy = world.start[0], world.start[1]
    gx, gy = world.goal
    length = max(math.hypot(gx - sx, gy - sy), 1e-6)
    ux, uy = (gx - sx) / length, (gy - sy) / length
    lim = (hx - 0.5, hy - 0.5)

    def clamp(p):
        return [min(max(p[0], -lim[0]), lim[0]), min(max(p[1], -lim[1]), lim[1])]

    if rng.uniform() < head_on:
        beyond = float(rng.uniform(0.0, 1.5))
        a = clamp([gx + ux * beyond, gy + uy * beyond])
        b = clamp([sx - ux, sy - uy])
    else:
        along = length * rng.uniform(0.3, 0.9)
        cx, cy = sx + ux * along, sy + uy * along
        angle = math.atan2(uy, ux) + rng.choice([-1, 1]) * rng.uniform(math.pi / 6, math.pi / 2)
        half = float(rng.uniform(2.0, 4.0))
        a = clamp([cx + half * math.cos(angle), cy + half * math.sin(angle)])
        b = clamp([cx - half * math.cos(angle), cy - half * math.sin(angle)])
    a, b = np.array(a), np.array(b)
    for _ in range(50):
        p = a + (b - a) * rng.uniform(0.0, 1.0)
        if math.hypot(p[0] - sx, p[1] - sy) >= 1.5 and world.is_free(p[None], radius)[0]:
            break
    else:
        p = a
    first, second = (b, a) if rng.uniform() < 0.5 else (a, b)
    return PedestrianSpec([float(p[0]), float(p[1])], np.array([first, second]), "pingpong",
                          None, None, float(rng.uniform(0.5, 1.2)), radius, False)


def _sample(world, rng, margin, inside, accept, tries=2000):
    for _ in range(tries):
        p = inside(margin)
        if accept(p) and world.is_free(np.array([p]), margin)[0]:
            return p
    return None
