"""World files: every shipped world and the real maps load; bad files are refused clearly."""

import numpy as np
import pytest

from cae_explore.errors import WorldError
from cae_explore.sim import Simulator, load_world

from repo_paths import REPO
SHIPPED = sorted((REPO / "worlds").glob("*.yaml"))
MAPS = [REPO / "test" / "data" / "stage_cave.yaml", REPO / "test" / "data" / "turtlebot3_world.yaml"]


def test_all_paper_worlds_are_shipped():
    names = {p.stem for p in SHIPPED}
    assert {"corridor", "cafeteria", "car_park", "train_static", "train_dynamic", "env1",
            "env2"} <= names


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_world_loads_and_steps(path):
    start = (2.0, 10.0, 0.0) if path.stem == "office_map" else None
    world = load_world(path, start=start)
    sim = Simulator(world)
    result = sim.reset(seed=1)
    assert result.scan.ranges.shape == (sim.laser.beams,)
    for _ in range(5):
        result = sim.step(0.2, 0.1, 0.1)
    assert np.isfinite(result.ground_truth.x)


def test_paper_sites_have_their_real_scale():
    corridor = load_world(REPO / "worlds" / "corridor.yaml")
    cafeteria = load_world(REPO / "worlds" / "cafeteria.yaml")
    car_park = load_world(REPO / "worlds" / "car_park.yaml")
    def dist(w):
        return np.hypot(w.goal[0] - w.start[0], w.goal[1] - w.start[1])
    assert 43 <= dist(corridor) <= 48
    assert 25 <= dist(cafeteria) <= 30
    assert len(cafeteria.pedestrians) >= 8 and len(car_park.pedestrians) >= 10
    # The car park's goal is out of sight: a wall cuts the straight line from the start.
    sim = Simulator(car_park)
    sim.reset(seed=0)
    gx, gy = car_park.goal
    sx, sy = car_park.start[:2]
    # utm30lx: beam 540 of 1081 points straight ahead; aim it at the goal.
    ranges = sim.true_ranges(sx, sy, np.arctan2(gy - sy, gx - sx))
    assert ranges[540] < np.hypot(gx - sx, gy - sy)


@pytest.mark.parametrize("path", MAPS, ids=lambda p: p.stem)
def test_real_maps_load_as_worlds(path):
    # TurtleBot3's usual spawn pose; the cave map is given no start.
    world = load_world(path, start=(-2.0, -0.5, 0.0) if "cave" not in path.stem else None)
    assert world.image is not None and world.image.occupied.any()
    if "turtlebot3" in path.stem:
        assert world.image.occupied.shape == (384, 384) and world.image.unknown.any()
        sim = Simulator(world)
        scan = sim.reset(seed=0).scan
        assert np.isfinite(scan.ranges).sum() > 0.9 * len(scan.ranges)  # inside its walls
    else:
        assert world.image.occupied.shape == (500, 500)
        with pytest.raises(WorldError, match="start"):
            Simulator(world).reset(seed=0)


@pytest.mark.parametrize("path", SHIPPED + MAPS[1:], ids=lambda p: p.stem)
def test_clearance_at_equals_clearance_exactly(path):
    """The one-point clearance the runner's minimum uses is clearance()'s value bit for
    bit: near surfaces, inside solids, in the open, and off the distance field's grid."""
    world = load_world(path, start=(-2.0, -0.5, 0.0) if "turtlebot3" in path.stem else None)
    x0, y0, x1, y1 = world.bounds
    rng = np.random.default_rng(3)
    points = np.column_stack([rng.uniform(x0 - 3, x1 + 3, 300), rng.uniform(y0 - 3, y1 + 3, 300)])
    if len(world.segments):  # and points right on and beside surfaces
        ends = world.segments[rng.integers(0, len(world.segments), 100)]
        u = rng.uniform(0, 1, (100, 1))
        points = np.vstack([points, ends[:, :2] + u * (ends[:, 2:] - ends[:, :2])
                            + rng.normal(0, 0.2, (100, 2))])
    for reach in (1.0, 2.0):
        expected = world.clearance(points, reach)
        got = [world.clearance_at(x, y, reach) for x, y in points]
        assert got == expected.tolist()
    free = [world.is_free_at(x, y, 0.3) for x, y in points]
    assert free == world.is_free(points, 0.3).tolist()


def write(tmp_path, text, name="w.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_unknown_key_is_named(tmp_path):
    path = write(tmp_path, "start: [0, 0, 0]\nwals: []\n")
    with pytest.raises(WorldError, match=r"w\.yaml: wals: unknown key"):
        load_world(path)


def test_nested_unknown_key_is_named(tmp_path):
    path = write(tmp_path, "start: [0, 0, 0]\ncircles:\n- {center: [3, 0], radius: 1, colour: red}\n")
    with pytest.raises(WorldError, match=r"circles\[0\]\.colour: unknown key"):
        load_world(path)


def test_negative_radius_is_refused(tmp_path):
    path = write(tmp_path, "start: [0, 0, 0]\ncircles:\n- {center: [3, 0], radius: -0.5}\n")
    with pytest.raises(WorldError, match=r"w\.yaml: circles\[0\]\.radius: must be > 0"):
        load_world(path)


def test_missing_image_is_refused(tmp_path):
    path = write(tmp_path, "image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(WorldError, match=r"map\.image: image file .*nowhere\.pgm does not exist"):
        load_world(path)


def test_corrupt_image_is_refused(tmp_path):
    (tmp_path / "bad.pgm").write_bytes(b"P5\n10 10\n255\n" + bytes(20))
    path = write(tmp_path, "image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(WorldError, match="corrupt or truncated"):
        load_world(path)


def test_start_inside_a_wall_is_refused(tmp_path):
    path = write(tmp_path, "start: [1.0, 0.05, 0]\nwalls:\n- [[0, 0], [2, 0]]\n")
    with pytest.raises(WorldError, match=r"w\.yaml: start: the robot .* overlaps"):
        load_world(path)
    path = write(tmp_path, "start: [3, 0, 0]\nboxes:\n- {center: [3, 0], size: [2, 2]}\n")
    with pytest.raises(WorldError, match="start"):
        load_world(path)


def test_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(WorldError, match="cannot read"):
        load_world(tmp_path / "absent.yaml")
    with pytest.raises(WorldError, match="not valid YAML"):
        load_world(write(tmp_path, "walls: [[[0, 0], [1, 1]]\n"))
    with pytest.raises(WorldError, match=r"walls\[0\]\[1\]"):
        load_world(write(tmp_path, "walls:\n- [[0, 0], [1]]\n"))


def test_pedestrian_speed_out_of_range(tmp_path):
    path = write(tmp_path, "start: [0, 0, 0]\npedestrians:\n- {waypoints: [[3, 3]], speed: 2.5}\n")
    with pytest.raises(WorldError, match=r"pedestrians\[0\]\.speed: 2.5 is out of range"):
        load_world(path)


def test_pedestrian_jitter_is_checked(tmp_path):
    path = write(tmp_path, "start: [0, 0, 0]\npedestrian_jitter: {speed: 1.5}\n")
    with pytest.raises(WorldError, match=r"pedestrian_jitter\.speed: 1\.5 is out of range"):
        load_world(path)
    path = write(tmp_path, "start: [0, 0, 0]\npedestrian_jitter: {phase: 1}\n")
    with pytest.raises(WorldError, match=r"pedestrian_jitter\.phase: unknown key"):
        load_world(path)


def test_a_generated_arena_may_be_wider_than_high(tmp_path):
    path = write(tmp_path, "generator: {size: [14.0, 8.0], boxes: [1, 2]}\n")
    sim = Simulator(load_world(path))
    result = sim.reset(seed=3)
    xs = [x for seg in sim.world.segments for x in (seg[0], seg[2])]
    assert max(xs) - min(xs) == pytest.approx(14.0) and np.isfinite(result.ground_truth.x)
    path = write(tmp_path, "generator: {size: [14.0]}\n")
    with pytest.raises(WorldError, match=r"generator\.size: expected \[width, height\]"):
        load_world(path)
