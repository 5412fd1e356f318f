#!/usr/bin/env python3
"""Build the exploration suite: seeded trap worlds and start/goal pairs on real maps, each
pair checked over the inflated map.

Writes into ``--out`` (default ``worlds/suite``) one world file per pair and ``suite.csv``:
``world, kind, source, reachable, shortest_m`` (``reachable``: 1 when Dijkstra on the map
inflated by the robot's radius and 0.1 m finds a way, as the Dijkstra baseline plans;
``shortest_m`` the shortest way's length). Trap worlds (``cae_explore.sim.traps``): ``--layouts`` seeds of
each kind. Real maps (the workplace's shared maps, copied beside the worlds with their
source in each world's header): ``--pairs`` start/goal pairs each, drawn at random from
cells at least 0.4 m from any wall, far apart along the way (``REAL_MAPS``).

Run: tools/env.sh python tools/build_suite.py [--layouts 4] [--pairs 3] [--seed 0]
     [--maps ../shared/maps] [--out worlds/suite]
"""
import argparse
import csv
import math
import shutil
import sys
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.planning.dijkstra import DijkstraParams, shortest_path  # noqa: E402
from cae_explore.errors import WorldError  # noqa: E402
from cae_explore.sim import load_world  # noqa: E402
from cae_explore.sim.world import build_world  # noqa: E402
from cae_explore.sim.traps import KINDS, trap_world  # noqa: E402

# map, the world's name, the shortest way a pair must have (m: the TurtleBot3 world is
# about 4 m across), and where it comes from (the shared maps' README)
REAL_MAPS = [
    ("turtlebot3_world.yaml", "turtlebot3", 3.0,
     "TurtleBot3's standard world as mapped by SLAM (ROBOTIS turtlebot3, map_saver output)"),
    ("stage_cave.yaml", "cave", 8.0, "the Stage simulator's cave floor plan (rtv/Stage)"),
    ("autolab.yaml", "autolab", 8.0,
     "the Stage simulator's Autonomy Lab office floor (rtv/Stage)"),
    ("simple_rooms.yaml", "rooms", 8.0,
     "the Stage simulator's six rooms off a corridor (rtv/Stage)"),
]
CLEARANCE = 0.4  # m from any wall for a drawn start or goal (our choice)
SHORTEST = DijkstraParams(clearance_weight=0.0)  # the shortest way, not the baseline's


def write_world(path, world, header):
    path.write_text("".join(f"# {line}\n" for line in header)
                    + yaml.safe_dump(world, sort_keys=False, default_flow_style=None))


def check_pair(path):
    world = load_world(path)
    _, length = shortest_path(world, world.start[:2], world.goal, SHORTEST)
    return math.isfinite(length), length


def load_map(map_entry, base_dir, rng):
    """The world of a bare map (the loader wants a start clear of walls: one is drawn)."""
    doc = yaml.safe_load(yaml.safe_dump(map_entry))
    for _ in range(500):
        start = (float(rng.uniform(-100, 100)), float(rng.uniform(-100, 100)), 0.0)  # outside
        try:
            world = build_world({"name": "map", "map": doc}, base_dir / "map.yaml", base_dir,
                                start=start)
        except WorldError:
            continue
        return world
    raise SystemExit(f"{map_entry['image']}: no free cell found for a start")


def real_map_pairs(world, pairs, min_path, rng):
    """``pairs`` (start, goal, length) drawn on the map, each reachable."""
    x0, y0, x1, y1 = world.bounds
    points = np.column_stack([rng.uniform(x0, x1, 50000), rng.uniform(y0, y1, 50000)])
    dist, _ = world.field.lookup(points)
    clear = points[dist >= CLEARANCE]
    found = []
    for _ in range(2000):
        if len(found) == pairs or len(clear) < 2:
            break
        a, b = clear[rng.choice(len(clear), 2, replace=False)]
        _, length = shortest_path(world, a, b, SHORTEST)
        if math.isfinite(length) and length >= min_path:
            yaw = float(rng.uniform(-math.pi, math.pi))
            found.append(([round(float(a[0]), 2), round(float(a[1]), 2), round(yaw, 3)],
                          [round(float(v), 2) for v in b], length))
    if len(found) < pairs:
        raise SystemExit(f"no {pairs} pairs {min_path} m apart found on the map")
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=4, help="seeds of each trap kind")
    parser.add_argument("--pairs", type=int, default=3, help="start/goal pairs per real map")
    parser.add_argument("--seed", type=int, default=0, help="first trap seed; draws pairs")
    parser.add_argument("--maps", type=Path, default=REPO.parent / "shared" / "maps")
    parser.add_argument("--out", type=Path, default=REPO / "worlds" / "suite")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for kind in KINDS:
        for seed in range(args.seed, args.seed + args.layouts):
            world = trap_world(kind, seed)
            path = args.out / f"{world['name']}.yaml"
            write_world(path, world, [f"Trap world '{kind}', seed {seed}: made by "
                                      "tools/build_suite.py (cae_explore.sim.traps)."])
            reachable, length = check_pair(path)
            rows.append({"world": world["name"], "kind": kind, "source": "traps",
                         "reachable": int(reachable), "shortest_m": round(length, 2)})
    rng = np.random.default_rng(args.seed)
    for map_file, name, min_path, source in REAL_MAPS:
        doc = yaml.safe_load((args.maps / map_file).read_text())
        image = Path(doc["image"]).name
        shutil.copyfile(args.maps / doc["image"], args.out / image)
        map_entry = {k: doc[k] for k in ("resolution", "origin", "negate", "occupied_thresh",
                                         "free_thresh")}
        map_entry = {"image": image, **map_entry, "unknown_is_occupied": True}
        for k, (start, goal, length) in enumerate(
                real_map_pairs(load_map(map_entry, args.out, rng), args.pairs, min_path, rng)):
            world = {"name": f"{name}_{k}", "laser": "urg04lx", "start": start, "goal": goal,
                     "map": map_entry}
            path = args.out / f"{world['name']}.yaml"
            write_world(path, world, [f"A start/goal pair on {source};",
                                      f"map {map_file} copied from the workplace's shared maps."
                                      " Made by tools/build_suite.py."])
            reachable, length = check_pair(path)
            rows.append({"world": world["name"], "kind": "real_map", "source": map_file,
                         "reachable": int(reachable), "shortest_m": round(length, 2)})
    with open(args.out / "suite.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    for row in rows:
        print(f"{row['world']:22s} {row['kind']:15s} reachable={row['reachable']} "
              f"shortest={row['shortest_m']} m")


if __name__ == "__main__":
    main()
