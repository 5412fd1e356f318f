"""Map images: decoding, map_server thresholds, exact ray casting to cell boundaries."""
import math

import numpy as np
import pytest

from cae_explore.errors import MapImageError
from cae_explore.sim import LaserParams, Simulator, build_world
from cae_explore.sim.image_io import read_image, write_pgm, write_png
from cae_explore.sim.occupancy_image import OccupancyImage

from repo_paths import REPO


def test_png_and_pgm_round_trip(tmp_path):
    image = (np.arange(37 * 23) % 256).astype(np.uint8).reshape(23, 37)
    write_png(tmp_path / "a.png", image)
    write_pgm(tmp_path / "a.pgm", image)
    assert np.array_equal(read_image(tmp_path / "a.png"), image)
    assert np.array_equal(read_image(tmp_path / "a.pgm"), image)
    rgb = np.stack([image, image, image], axis=2)
    write_png(tmp_path / "rgb.png", rgb)
    assert np.array_equal(read_image(tmp_path / "rgb.png"), image)


def test_shared_maps_decode():
    cave = read_image(REPO / "test" / "data" / "stage_cave.png")  # written by another encoder
    assert cave.shape == (500, 500) and set(np.unique(cave).tolist()) == {0, 255}
    assert 0.01 < (cave == 0).mean() < 0.1 and cave[0, 0] == 0 and cave[-1, -1] == 0
    tb3 = read_image(REPO / "test" / "data" / "turtlebot3_world.pgm")
    assert tb3.shape == (384, 384) and {0, 205, 254} <= set(np.unique(tb3))


def test_bad_images_are_named(tmp_path):
    (tmp_path / "x.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\x00\x00")
    with pytest.raises(MapImageError, match="x.png"):
        read_image(tmp_path / "x.png")
    (tmp_path / "y.bmp").write_bytes(b"BM....")
    with pytest.raises(MapImageError, match="not a PGM"):
        read_image(tmp_path / "y.bmp")
    with pytest.raises(MapImageError, match="cannot read"):
        read_image(tmp_path / "missing.pgm")


def test_map_server_thresholds_and_negate():
    pixels = np.array([[0, 60, 205, 254]], np.uint8)  # p = 1, 0.76, 0.196, 0.004
    grid = OccupancyImage(pixels, 0.05, (0, 0, 0))
    assert grid.occupied.tolist() == [[True, True, False, False]]
    assert grid.unknown.tolist() == [[False, False, True, False]]
    negated = OccupancyImage(pixels, 0.05, (0, 0, 0), negate=True)
    assert negated.occupied.tolist() == [[False, False, True, True]]


def test_ray_cast_hits_the_cell_boundary_exactly(tmp_path):
    # 0.05 m cells; occupied column at px 60 -> wall face at x = 3.0 m.
    image = np.full((200, 200), 254, np.uint8)
    image[:, 60] = 0
    write_png(tmp_path / "m.png", image)
    doc = {"start": [1.0, 5.0, 0.0],
           "map": {"image": "m.png", "resolution": 0.05, "origin": [0.0, 0.0, 0.0]}}
    laser = LaserParams(beams=121, angle_min=-math.radians(60), angle_max=math.radians(60),
                        range_max=9.0)
    sim = Simulator(build_world(doc, "m.yaml", tmp_path), laser=laser)
    scan = sim.reset(seed=0).scan
    angles = scan.angle_min + scan.angle_increment * np.arange(121)
    np.testing.assert_allclose(scan.ranges, 2.0 / np.cos(angles), rtol=1e-5)


def test_rotated_map_origin(tmp_path):
    image = np.full((100, 100), 254, np.uint8)
    image[:, 60] = 0  # face at u = 3.0 m in the map's own frame
    write_png(tmp_path / "m.png", image)
    doc = {"start": [0.0, 1.0, math.pi / 2],
           "map": {"image": "m.png", "resolution": 0.05, "origin": [0.0, 0.0, math.pi / 2]}}
    laser = LaserParams(beams=3, angle_min=-0.1, angle_max=0.1, range_max=9.0)
    sim = Simulator(build_world(doc, "m.yaml", tmp_path), laser=laser)
    # Map u axis is world +y: the face is at world y = 3.0, 2 m ahead of the robot.
    assert sim.reset(seed=0).scan.ranges[1] == pytest.approx(2.0, abs=1e-5)
