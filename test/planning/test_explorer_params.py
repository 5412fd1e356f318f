"""Exploration parameters from a nested mapping: bad keys and values are named."""
import pytest

from cae_explore.errors import ParameterError
from cae_explore.planning.config import explorer_params_from_dict

def test_gdae_method_brings_its_heuristic():
    assert explorer_params_from_dict({"method": "gdae"}).selection.heuristic == "gdae"


def test_the_frontier_method_is_a_method_of_its_own():
    params = explorer_params_from_dict({"method": "frontier"})
    assert params.method == "frontier" and params.selection.heuristic == "cae"


@pytest.mark.parametrize("values, match", [
    ({"metod": "cae"}, r"explorer\.metod: unknown"),
    ({"clusters": {"eps": -1.0}}, r"clusters\.eps"),
    ({"store": {"radius": 1}}, r"explorer\.store\.radius: unknown"),
    ({"method": "rrt"}, r"explorer\.method.*frontier"),  # (the choices are named)
    ({"grid": {"resolution": 0.0}}, "map.resolution"),
])
def test_bad_parameters_are_named(values, match):
    with pytest.raises(ParameterError, match=match):
        explorer_params_from_dict(values)
