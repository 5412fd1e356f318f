#!/usr/bin/env python3
"""Writes the shipped worlds (worlds/*.yaml and the office map image) from one place.

The worlds are data; this script is how they were drawn, so a change to a layout is a
change here followed by ``python tools/build_worlds.py``. Units: m and rad.
"""
import sys
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))
from cae_explore.sim.image_io import write_png  # noqa: E402

WORLDS = REPO / "worlds"


def write(name, header, doc):
    text = yaml.safe_dump(doc, default_flow_style=None, sort_keys=False, width=100)
    comment = "".join(f"# {line}\n" for line in header.strip().splitlines())
    (WORLDS / f"{name}.yaml").write_text(comment + text)
    print(f"wrote worlds/{name}.yaml")


def rect(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def corridor():
    walls = [
        [[-1, -1], [-1, 1]],
        # north side of the main corridor, with three openings
        [[-1, 1], [7, 1]], [[9, 1], [23, 1]], [[25, 1], [35, 1]],
        [[7, 1], [7, 5], [9, 5], [9, 1]],                                   # dead end N1
        [[23, 1], [23, 2], [21, 2], [21, 6], [27, 6], [27, 2], [25, 2], [25, 1]],  # room
        # the bypass: up at x 35-37, east along y 4-6, down at x 43-45
        [[35, 1], [35, 6], [45, 6], [45, 1], [47, 1], [47, -1], [40, -1]],
        [[37, 1], [37, 4], [43, 4], [43, 1], [37, 1]],
        # south side, with two dead ends
        [[-1, -1], [14, -1]], [[16, -1], [30, -1]], [[32, -1], [40, -1]],
        [[14, -1], [14, -7], [16, -7], [16, -1]],                           # dead end S1
        [[30, -1], [30, -4], [32, -4], [32, -1]],                           # dead end S2
        [[40, -1], [40, 1]],                                                # the block
    ]
    doc = {
        "name": "corridor",
        "description": "Long narrow corridor with side branches and dead ends; the straight way "
                       "is blocked at x = 40 m and the goal is reached by a bypass to the north.",
        "laser": "urg04lx",
        "start": [0.0, 0.0, 0.0],
        "goal": [46.0, 0.0],
        "walls": walls,
        "boxes": [{"center": [12.0, 0.75], "size": [0.6, 0.4], "yaw": 0.0},     # bench
                  {"center": [27.5, -0.7], "size": [0.5, 0.5], "yaw": 0.0}],    # bin
        "circles": [{"center": [19.0, -0.75], "radius": 0.2}],                 # plant pot
        "pedestrians": [
            {"waypoints": [[4.0, 0.4], [33.0, 0.4]], "mode": "pingpong", "speed": 0.9},
            {"waypoints": [[36.0, 5.0], [44.0, 5.0]], "mode": "pingpong", "speed": 0.7},
        ],
    }
    write("corridor", """
The paper's first site (Fig. 10): a narrow indoor corridor, goal about 45 m away.
Main corridor 2 m wide along y = 0 from x = -1 to 40 m, blocked at x = 40; side branches
N1 (x 7-9), S1 (x 14-16) and S2 (x 30-32) are dead ends, a room opens at x 23-25, and the
bypass (x 35-37 north, y 4-6 east, x 43-45 south) leads to the goal at (46, 0).
Built by tools/build_worlds.py.""", doc)


def cafeteria():
    boxes, circles = [], []
    for i in range(8):
        for j in range(4):
            x, y = 5.0 + 3.0 * i, 3.5 + 3.0 * j
            boxes.append({"center": [x, y], "size": [1.4, 0.8], "yaw": 0.0})
            for dx in (-0.35, 0.35):
                for dy in (-0.65, 0.65):
                    circles.append({"center": [round(x + dx, 2), round(y + dy, 2)],
                                    "radius": 0.2})
    boxes.append({"center": [15.0, 15.3], "size": [14.0, 0.8], "yaw": 0.0})   # serving counter
    circles += [{"center": [9.5, 8.0], "radius": 0.3}, {"center": [20.5, 8.0], "radius": 0.3}]
    walls = [rect(0, 0, 30, 16), [[18.5, 0], [18.5, 2.0]]]
    peds = [
        {"waypoints": [[1.5, 5.0], [28.5, 5.0]], "mode": "pingpong", "speed": 1.0},
        {"waypoints": [[28.5, 11.0], [1.5, 11.0]], "mode": "pingpong", "speed": 1.2},
        {"waypoints": [[6.5, 1.0], [6.5, 14.0]], "mode": "pingpong", "speed": 0.8},
        {"waypoints": [[15.5, 14.0], [15.5, 1.0]], "mode": "pingpong", "speed": 1.1},
        {"waypoints": [[24.5, 1.0], [24.5, 14.0]], "mode": "pingpong", "speed": 0.9},
        {"waypoints": [[2.0, 14.0], [28.0, 14.0], [28.0, 8.0], [2.0, 8.0]], "mode": "loop",
         "speed": 1.0},
        {"area": [1.0, 1.0, 29.0, 14.0], "count": 4, "speed": 0.7},
    ]
    doc = {
        "name": "cafeteria",
        "description": "Cafeteria hall 30 m x 16 m with 4 rows of 8 tables and their chairs, a "
                       "serving counter and ten walking people; goal about 27 m away.",
        "laser": "utm30lx",
        "start": [1.5, 1.5, 0.0],
        "goal": [27.5, 13.5],
        "walls": walls,
        "boxes": boxes,
        "circles": circles,
        "pedestrians": peds,
    }
    write("cafeteria", """
The paper's second site (Fig. 11): a cafeteria with rows of tables and chairs and walking
people. Hall 30 m x 16 m; tables 1.4 m x 0.8 m on a 3 m grid, four chairs each (r 0.2 m);
aisles about 1.3 m (between chair rows) and 1.6 m (between tables). Goal 27.9 m from the start.
Built by tools/build_worlds.py.""", doc)


def car_park():
    boxes, circles = [], []
    for i in range(7):
        for j in range(4):
            circles.append({"center": [4.0 + 7.0 * i, 4.0 + 8.0 * j], "radius": 0.35})
    rng = np.random.default_rng(7)
    for i in range(6):
        for j in range(4):
            for k in range(2):  # two bays between pillars, some empty
                if rng.random() < 0.3:
                    continue
                x = 5.75 + 7.0 * i + 3.5 * k
                y = 4.0 + 8.0 * j
                boxes.append({"center": [round(x, 2), round(y + (2.6 if j % 2 else -2.6), 2)],
                              "size": [1.9, 4.5], "yaw": 0.0})
    # The plant room x 40-46, y 24-30 has its one door (1.2 m) in its north wall, facing
    # away from the start: the goal inside is out of sight behind walls until the robot has
    # gone round the room.
    walls = [rect(0, 0, 48, 32),
             [[42.4, 30], [40, 30], [40, 24], [46, 24], [46, 30], [43.6, 30]]]
    doc = {
        "name": "car_park",
        "description": "Underground car park hall 48 m x 32 m with a pillar grid, parked cars and "
                       "a crowd; the goal lies inside a plant room whose only door faces away "
                       "from the start: out of sight behind walls.",
        "laser": "utm30lx",
        "start": [2.0, 2.0, 0.0],
        "goal": [43.0, 27.0],
        "walls": walls,
        "boxes": boxes,
        "circles": circles,
        "pedestrians": [{"area": [1.0, 1.0, 39.0, 31.0], "count": 12, "speed": 1.0},
                        {"waypoints": [[2.0, 8.0], [38.0, 8.0]], "mode": "pingpong",
                         "speed": 1.3},
                        {"waypoints": [[2.0, 16.0], [38.0, 16.0]], "mode": "pingpong",
                         "speed": 1.2}],
    }
    write("car_park", """
The paper's third site (Fig. 12): a densely populated underground car park with few static
obstacles, goal out of sight behind walls. Hall 48 m x 32 m, pillars (r 0.35 m) on a
7 m x 8 m grid, cars 1.9 m x 4.5 m in some bays (fixed seed 7), 14 people. The goal
(43, 27) is inside the room x 40-46, y 24-30, whose only door (x 42.4-43.6) is in its north
wall. Built by tools/build_worlds.py.""", doc)


def training():
    base = {"size": [10.0, 10.0], "boxes": [3, 6], "box_size": [0.3, 1.5], "walls": [0, 2],
            "wall_length": [1.0, 4.0], "circles": [0, 3], "circle_radius": [0.15, 0.5],
            "goal_distance": [2.0, 8.0], "clearance": 0.3}
    write("train_static", """
Pretraining worlds: a 10 m x 10 m arena with random boxes, walls and pillars; every
reset(seed) draws a new layout, start and goal from the seed. Built by tools/build_worlds.py.""",
          {"name": "train_static", "laser": "urg04lx", "generator": dict(base, pedestrians=[0, 0])})
    write("train_dynamic", """
Transfer-learning worlds: the pretraining arena plus 2-4 wandering pedestrians that react
to the robot (0.5-1.5 m/s) and 0-2 that ignore it and walk across or head-on along its way
(0.5-1.2 m/s). Built by tools/build_worlds.py.""",
          {"name": "train_dynamic", "laser": "urg04lx",
           "generator": dict(base, pedestrians=[2, 4], crossers=[0, 2])})
    write("train_avoid", """
Avoidance-focused transfer worlds: the arena with fewer obstacles (0-3 boxes, 0-1 walls,
0-2 pillars), goals 4-8 m away, 1-3 people who ignore the robot and cross its way or come
at it head-on (half of them), 0-2 who react to it. Built by tools/build_worlds.py.""",
          {"name": "train_avoid", "laser": "urg04lx",
           "generator": dict(base, boxes=[0, 3], walls=[0, 1], circles=[0, 2],
                             goal_distance=[4.0, 8.0], pedestrians=[0, 2], crossers=[1, 3],
                             head_on_probability=0.5)})


def avoidance_scenes():
    walls = [rect(0, 0, 10, 6)]
    write("env1", """
The paper's Fig. 8 env1: one pedestrian walks head-on at the robot down a 6 m wide hall.
It ignores the robot, so the robot must avoid it. Each seed varies its speed by up to 20%
and its start by up to 1 m. Built by tools/build_worlds.py.""",
          {"name": "env1", "laser": "urg04lx", "start": [1.0, 3.0, 0.0], "goal": [9.0, 3.0],
           "walls": walls, "pedestrian_jitter": {"speed": 0.2, "start": 1.0},
           "pedestrians": [{"start": [9.0, 3.0], "waypoints": [[1.0, 3.0], [9.0, 3.0]],
                            "mode": "pingpong", "speed": 1.0, "reacts_to_robot": False}]})
    write("env2", """
The paper's Fig. 8 env2: several pedestrians cross the robot's way from both sides,
ignoring it. Each seed varies their speeds by up to 20% and starts by up to 1 m. Built by
tools/build_worlds.py.""",
          {"name": "env2", "laser": "urg04lx", "start": [1.0, 3.0, 0.0], "goal": [9.0, 3.0],
           "walls": walls, "pedestrian_jitter": {"speed": 0.2, "start": 1.0},
           "pedestrians": [
               {"start": [3.5, 0.5], "waypoints": [[3.5, 5.5], [3.5, 0.5]], "mode": "pingpong",
                "speed": 0.8, "reacts_to_robot": False},
               {"start": [5.5, 5.5], "waypoints": [[5.5, 0.5], [5.5, 5.5]], "mode": "pingpong",
                "speed": 1.0, "reacts_to_robot": False},
               {"start": [7.5, 0.5], "waypoints": [[7.5, 5.5], [7.5, 0.5]], "mode": "pingpong",
                "speed": 1.2, "reacts_to_robot": False}]})


def office_map():
    """A 40 m x 20 m office floor drawn as an occupancy image at 0.04 m/px."""
    res, w, h = 0.04, 40.0, 20.0
    cols, rows = int(w / res), int(h / res)
    free = np.full((rows, cols), 254, np.uint8)
    yy, xx = np.mgrid[0:rows, 0:cols]
    x, y = (xx + 0.5) * res, (h - (yy + 0.5) * res)  # image row 0 is the top

    def wall(x0, y0, x1, y1, t=0.15):
        free[(x >= x0 - t / 2) & (x <= x1 + t / 2) & (y >= y0 - t / 2) & (y <= y1 + t / 2)] = 0

    for x0, y0, x1, y1 in ((0.2, 0.2, 39.8, 0.2), (0.2, 19.8, 39.8, 19.8),
                           (0.2, 0.2, 0.2, 19.8), (39.8, 0.2, 39.8, 19.8)):
        wall(x0, y0, x1, y1)
    for y_c in (8.5, 11.5):  # central corridor walls with doors every room
        for k in range(8):
            x0 = 0.2 + 5.0 * k
            wall(x0, y_c, x0 + 3.8, y_c)
    for k in range(1, 8):  # room partitions
        wall(0.2 + 5.0 * k, 0.2, 0.2 + 5.0 * k, 8.5)
        wall(0.2 + 5.0 * k, 11.5, 0.2 + 5.0 * k, 19.8)
    rng = np.random.default_rng(3)
    for _ in range(40):  # furniture
        cx, cy = rng.uniform(1, 39), rng.choice([rng.uniform(1, 7.5), rng.uniform(12.5, 19)])
        wall(cx - 0.4, cy - 0.3, cx + 0.4, cy + 0.3, t=0.0)
    write_png(WORLDS / "office_map.png", free)
    (WORLDS / "office_map.yaml").write_text(
        "# A 40 m x 20 m office floor (8 rooms each side of a 3 m corridor, furniture) drawn\n"
        "# as a map_server map at 0.04 m/px by tools/build_worlds.py. A bare map: give the\n"
        "# start and goal as arguments, e.g. start (2, 10, 0).\n"
        "image: office_map.png\nresolution: 0.04\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    print("wrote worlds/office_map.yaml and office_map.png")


if __name__ == "__main__":
    corridor()
    cafeteria()
    car_park()
    training()
    avoidance_scenes()
    office_map()
