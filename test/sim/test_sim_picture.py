"""The world picture: a PNG of the right size showing the world, robot and scan."""

import numpy as np

from cae_explore.sim import Simulator, load_world
from cae_explore.sim.image_io import read_image
from cae_explore.sim.picture import COLOURS, save_picture

from repo_paths import REPO


def test_picture_of_the_cafeteria(tmp_path):
    sim = Simulator(load_world(REPO / "worlds" / "cafeteria.yaml"))
    sim.reset(seed=0)
    path = [sim.pose[:2]]
    for _ in range(20):
        sim.step(0.5, 0.1, 0.1)
        path.append(sim.pose[:2])
    canvas = save_picture(tmp_path / "c.png", sim, path, scale=10)
    grey = read_image(tmp_path / "c.png")
    assert grey.shape == (canvas.height, canvas.width) == (170, 310)
    rgb = canvas.rgb.reshape(-1, 3)
    for name in ("wall", "robot", "scan", "pedestrian", "path", "goal"):
        assert np.any(np.all(rgb == COLOURS[name], axis=1)), f"no {name} pixels drawn"
