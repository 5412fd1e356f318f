"""``cae-explore run --out``: the run's files, its picture readable whatever the world's size."""
import json

import pytest

from cae_explore import cli
from cae_explore.sim.picture import picture_scale

from repo_paths import REPO


def test_a_small_worlds_run_picture_is_drawn_large_enough(tmp_path):
    pytest.importorskip("rosbags")  # run --out writes a bag (the runtime lacks rosbags)
    out = tmp_path / "run"
    assert cli.main(["run", str(REPO / "test" / "data" / "u_trap.yaml"), "--time-limit", "60",
                     "--out", str(out)]) in (0, None)
    assert {"map.pgm", "map.yaml", "trajectory.png", "summary.json"} <= {
        p.name for p in out.iterdir()}
    assert json.loads((out / "summary.json").read_text())["world"] == "u_trap"
    png = (out / "trajectory.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert max(width, height) >= 600  # (12 px per m had drawn it 120-170 px across)


@pytest.mark.parametrize("bounds, scale", [((0, 0, 10, 5), 80.0), ((0, 0, 40, 20), 20.0),
                                           ((-10, -10, 100, 30), 12.0)])
def test_the_picture_scale_aims_at_800_px_within_its_bounds(bounds, scale):
    assert picture_scale(bounds) == pytest.approx(scale)
