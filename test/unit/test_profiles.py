"""The real-robot profiles override only parameters the nodes know, with valid values."""
from pathlib import Path

import pytest
import yaml

from cae_explore.planning.config import explorer_params_from_dict
from cae_explore.policy.driver import DriverParams
from cae_explore.safety import SafetyParams
from test_explorer_params import NODE_KEYS

REPO = Path(__file__).resolve().parents[2]
PROFILES = sorted((REPO / "params" / "profiles").iterdir())
NODE_ONLY = NODE_KEYS  # the explorer node's own keys, not the exploration's


def test_both_turtlebot_profiles_ship():
    assert [p.name for p in PROFILES] == ["turtlebot2_urg04lx", "turtlebot2_utm30lx"]


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: p.name)
def test_explorer_overrides_are_known_and_valid(profile):
    defaults = yaml.safe_load((REPO / "params" / "explorer.yaml").read_text())
    values = yaml.safe_load((profile / "explorer.yaml").read_text())
    assert set(values) <= set(defaults), set(values) - set(defaults)
    merged = {**defaults, **values}
    explorer_params_from_dict({k: v for k, v in merged.items() if k not in NODE_ONLY})


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: p.name)
def test_policy_overrides_are_known_and_valid(profile):
    defaults = yaml.safe_load((REPO / "params" / "policy.yaml").read_text())
    values = yaml.safe_load((profile / "policy.yaml").read_text())
    assert set(values) <= set(defaults), set(values) - set(defaults)
    merged = {**defaults, **values}
    DriverParams(**{k: merged[k] for k in DriverParams().__dict__})
    safety = SafetyParams(robot_radius=merged["robot_radius"], margin=merged["safety_margin"],
                          reaction_time=merged["safety_reaction_time"],
                          stale_after=merged["safety_stale_after"],
                          escape_turn=merged["safety_escape_turn"])
    # The stale limit must leave room for at least two scan periods of the profile's laser.
    rate = 40.0 if "utm30lx" in profile.name else 10.0
    assert safety.stale_after >= 2.0 / rate
