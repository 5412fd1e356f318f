"""params/explorer.yaml documents the real defaults; bad keys and values are named."""
from pathlib import Path

import pytest
import yaml

from cae_explore.errors import ParameterError
from cae_explore.planning import ExplorerParams
from cae_explore.planning.config import explorer_params_from_dict

REPO = Path(__file__).resolve().parents[2]
NODE_KEYS = {"controller", "odom_frame", "status_rate", "candidates_rate", "map_rate",
             "time_limit", "max_odom_jump", "scan_odom_tolerance", "shutdown_on_done",
             "laser_mount", "laser_x", "laser_y", "laser_yaw", "laser_upside_down", "goal",
             "world", "seed"}


def test_yaml_holds_the_defaults():
    values = yaml.safe_load((REPO / "params" / "explorer.yaml").read_text())
    exploration = {k: v for k, v in values.items() if k not in NODE_KEYS}
    assert explorer_params_from_dict(exploration) == ExplorerParams()


def test_gdae_method_brings_its_heuristic():
    assert explorer_params_from_dict({"method": "gdae"}).selection.heuristic == "gdae"


@pytest.mark.parametrize("values, match", [
    ({"metod": "cae"}, r"explorer\.metod: unknown"),
    ({"clusters": {"eps": -1.0}}, r"clusters\.eps"),
    ({"store": {"radius": 1}}, r"explorer\.store\.radius: unknown"),
    ({"method": "rrt"}, "explorer.method"),
    ({"grid": {"resolution": 0.0}}, "map.resolution"),
])
def test_bad_parameters_are_named(values, match):
    with pytest.raises(ParameterError, match=match):
        explorer_params_from_dict(values)
