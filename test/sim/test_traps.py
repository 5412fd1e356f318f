"""Trap worlds: every kind loads for many seeds, a seed gives one layout and another seed
another, and only the sealed room's goal is cut off."""
import math

import pytest
import yaml

from cae_explore.planning.dijkstra import shortest_path
from cae_explore.sim import load_world
from cae_explore.sim.traps import KINDS, trap_world


def built(tmp_path, kind, seed):
    path = tmp_path / f"{kind}_{seed}.yaml"
    path.write_text(yaml.safe_dump(trap_world(kind, seed)))
    return load_world(path)  # the loader's checks: start clear of walls, keys known


@pytest.mark.parametrize("kind", KINDS)
def test_every_kind_gives_a_world_whose_goal_is_cut_off_only_when_sealed(tmp_path, kind):
    lengths = set()
    for seed in range(6):
        world = built(tmp_path, kind, seed)
        _, length = shortest_path(world, world.start[:2], world.goal)
        assert math.isfinite(length) == (kind != "sealed_room"), (kind, seed)
        lengths.add(round(length, 3) if math.isfinite(length) else None)
        # the goal is not next to the start: each kind is a way to go wrong over metres
        assert math.dist(world.goal, world.start[:2]) > 3.0
    if kind != "sealed_room":
        assert len(lengths) == 6  # a new layout for every seed


def test_a_seed_gives_one_layout():
    assert trap_world("maze", 3) == trap_world("maze", 3)
    assert trap_world("maze", 3) != trap_world("maze", 4)
    with pytest.raises(ValueError, match="not one of"):
        trap_world("spiral", 0)
