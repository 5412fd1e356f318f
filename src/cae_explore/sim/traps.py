"""Seeded trap worlds for exploration: a new layout of each kind for every seed.

Each generator takes a ``numpy.random.Generator`` and returns a world as a mapping in the
world-file format (``worlds/README.md``: ``walls`` polylines, ``boxes``, ``start``,
``goal``), ready for ``yaml.safe_dump``. The kinds are the ways exploration goes wrong:

* ``u_trap``: the goal straight behind the closed end of a U that opens toward the robot;
* ``maze``: a switchback, walls alternately from the floor and the ceiling;
* ``dead_end_rooms``: a corridor with rooms off both sides, the goal in one of the far
  rooms, the straight line to it through the doors of others;
* ``corridor_loop``: a ring corridor round a block, one side of it barred, start and goal
  across the block (the near way round is the long one);
* ``sealed_room``: the goal inside a closed room (unreachable: the explorer must say so).

Whether the goal can be reached is not the generator's word: the suite checks every pair
over the inflated map (:func:`cae_explore.planning.dijkstra.shortest_path`). Sizes are our
choice: corridors and doors 1.0-2.4 m wide, a TurtleBot2 (0.35 m across) fits them all.
"""
import math

import numpy as np

KINDS = ("u_trap", "maze", "dead_end_rooms", "corridor_loop", "sealed_room")


def trap_world(kind, seed):
    """The world of ``kind`` for ``seed`` (a mapping; ``name`` is ``KIND_SEED``)."""
    if kind not in KINDS:
        raise ValueError(f"trap kind {kind!r} is not one of {KINDS}")
    rng = np.random.default_rng([KINDS.index(kind), seed])
    world = globals()[f"_{kind}"](rng)
    world = _turned(world, int(rng.integers(4)))  # any of the four headings
    return {"name": f"{kind}_{seed}", "laser": "urg04lx", **world}


def _room(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def _u(rng, *bounds):
    return round(float(rng.uniform(*bounds)), 2)


def _u_trap(rng):
    w, h = _u(rng, 14, 18), _u(rng, 10, 14)
    mouth, depth = _u(rng, 2.5, 4.0), _u(rng, 2.0, 3.5)
    cx, cy = w * _u(rng, 0.45, 0.55), h / 2 + _u(rng, -1, 1)
    return {"start": [cx - depth - _u(rng, 0.8, 2.0), cy, 0.0],
            "goal": [cx + _u(rng, 2.0, w - cx - 1.0), cy + _u(rng, -1, 1)],
            "walls": [_room(0, 0, w, h),
                      [[cx - depth, cy + mouth / 2], [cx, cy + mouth / 2],
                       [cx, cy - mouth / 2], [cx - depth, cy - mouth / 2]]]}


def _maze(rng):
    n = int(rng.integers(3, 6))
    spacing, h, gap = _u(rng, 2.0, 3.0), _u(rng, 7, 11), _u(rng, 1.0, 1.6)
    w = spacing * (n + 1)
    walls = [_room(0, 0, w, h)]
    for i in range(n):
        x = spacing * (i + 1)
        walls.append([[x, 0], [x, h - gap]] if i % 2 == 0 else [[x, gap], [x, h]])
    return {"start": [spacing / 2, 1.0, math.pi / 2], "goal": [w - spacing / 2, _u(rng, 1, h - 1)],
            "walls": walls}


def _dead_end_rooms(rng):
    rooms, room_w, depth = int(rng.integers(4, 7)), _u(rng, 3.0, 4.0), _u(rng, 2.5, 3.5)
    corridor, door = _u(rng, 1.6, 2.4), _u(rng, 1.0, 1.3)
    length = rooms * room_w + 2.0
    y0, y1 = depth, depth + corridor  # the corridor's sides
    walls = [_room(0, 0, length, y1 + depth)]
    for wall_y, far_y in ((y0, 0.0), (y1, y1 + depth)):
        xs = [1.0 + k * room_w for k in range(rooms + 1)]
        for k in range(rooms):  # the corridor wall of room k, with its door
            a, b = xs[k], xs[k + 1]
            d = _u(rng, a + 0.2, b - door - 0.2)
            walls += [[[a, wall_y], [d, wall_y]], [[d + door, wall_y], [b, wall_y]]]
        for x in xs:  # the walls between rooms
            walls.append([[x, wall_y], [x, far_y]])
    target = int(rng.integers(rooms - 2, rooms))  # one of the two far rooms
    side = int(rng.integers(2))
    gy = depth / 2 if side == 0 else y1 + depth / 2
    return {"start": [0.5, (y0 + y1) / 2, 0.0],
            "goal": [1.0 + (target + 0.5) * room_w, gy], "walls": walls}


def _corridor_loop(rng):
    w, h, c = _u(rng, 12, 18), _u(rng, 8, 12), _u(rng, 1.5, 2.4)
    walls = [_room(0, 0, w, h), _room(c, c, w - c, h - c)]
    barred_x = _u(rng, w * 0.3, w * 0.7)
    # start and goal at the two ends of the block's left and right sides; the top is barred
    walls.append([[barred_x, h - c], [barred_x, h]])
    return {"start": [c / 2, h - c - 0.5, -math.pi / 2], "goal": [w - c / 2, h - c - 0.5],
            "walls": walls}


def _sealed_room(rng):
    w, h = _u(rng, 12, 16), _u(rng, 8, 12)
    side = _u(rng, 1.8, 3.0)
    cx, cy = w * _u(rng, 0.6, 0.75), h * _u(rng, 0.35, 0.65)
    walls = [_room(0, 0, w, h), _room(cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2)]
    boxes = [{"center": [_u(rng, 3, cx - side), _u(rng, 1.5, h - 1.5)],
              "size": [_u(rng, 0.5, 1.5), _u(rng, 0.5, 1.5)], "yaw": 0.0}
             for _ in range(int(rng.integers(1, 4)))]
    return {"start": [1.0, h / 2, 0.0], "goal": [cx, cy], "walls": walls, "boxes": boxes}


def _turned(world, quarter_turns):
    """``world`` turned about the origin by ``quarter_turns`` x 90 deg."""
    c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter_turns % 4]

    def point(p):
        return [round(c * p[0] - s * p[1], 3), round(s * p[0] + c * p[1], 3)]
    out = dict(world)
    out["walls"] = [[point(p) for p in line] for line in world["walls"]]
    out["boxes"] = [dict(b, center=point(b["center"]),
                         size=list(b["size"]) if quarter_turns % 2 == 0 else list(b["size"])[::-1])
                    for b in world.get("boxes", [])]
    if not out["boxes"]:
        del out["boxes"]
    x, y, yaw = world["start"]
    out["start"] = [*point((x, y)), round(math.remainder(yaw + quarter_turns * math.pi / 2,
                                                         2 * math.pi), 4)]
    out["goal"] = point(world["goal"])
    return out
