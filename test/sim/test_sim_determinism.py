"""The same seed gives the same run; another seed gives another."""

import numpy as np

from cae_explore.sim import LaserParams, RobotParams, Simulator, load_world

from repo_paths import REPO


def run(seed, world="train_dynamic.yaml"):
    world = load_world(REPO / "worlds" / world)
    laser = LaserParams(beams=181, noise_std=0.02, dropout=0.05)
    sim = Simulator(world, laser=laser, robot=RobotParams(odom_noise_v=0.05, odom_noise_w=0.05))
    trace = [sim.reset(seed=seed)]
    for k in range(60):
        trace.append(sim.step(0.3, 0.4 * np.sin(k / 10), 0.1))
    return trace


def flatten(trace):
    parts = []
    for r in trace:
        parts += [r.scan.ranges.astype(np.float64), r.pedestrians.ravel(),
                  [r.odom.x, r.odom.y, r.odom.yaw, r.ground_truth.x, r.ground_truth.y]]
    return np.concatenate([np.nan_to_num(np.asarray(p, np.float64), nan=-7, posinf=-9)
                           for p in parts])


def test_same_seed_same_run():
    a, b = flatten(run(11)), flatten(run(11))
    assert a.shape == b.shape and np.array_equal(a, b)


def test_other_seed_other_run():
    a, b = run(11), run(12)
    assert a[0].goal != b[0].goal  # training worlds draw a new layout per seed
    assert not np.array_equal(flatten(a)[:500], flatten(b)[:500])


def test_generated_layouts_are_valid():
    world = load_world(REPO / "worlds" / "train_static.yaml")
    sim = Simulator(world)
    for seed in range(10):
        result = sim.reset(seed=seed)
        start, goal = sim.world.start, sim.world.goal
        assert 2.0 <= np.hypot(goal[0] - start[0], goal[1] - start[1]) <= 8.0
        assert sim.contact_at(*start[:2]) is None
        assert 3 <= sim.world.n_polygons <= 6
        assert result.collision is None
