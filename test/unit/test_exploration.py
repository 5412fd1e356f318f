"""Headless exploration with the simple controller: traps, the corridor, a sealed goal."""
from pathlib import Path

import pytest

from cae_explore.runner import run_trial

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("method", ["cae", "gdae"])
def test_u_trap_is_escaped(method):
    result, explorer, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method=method,
                                    seed=0, time_limit=300)
    assert result.outcome == "reached", result
    assert result.collisions == 0


def test_corridor_goal_is_reached():
    result, explorer, _ = run_trial(REPO / "worlds" / "corridor.yaml", method="cae", seed=0,
                                    time_limit=400)
    assert result.outcome == "reached", result
    # The way round the block by the bypass is about 56 m; allow the detours of exploring.
    assert 50 < result.distance_m < 90


def test_sealed_goal_ends_unreachable_in_bounded_time():
    result, _, _ = run_trial(REPO / "test" / "data" / "sealed_room.yaml", method="cae", seed=0,
                             time_limit=300)
    assert result.outcome == "unreachable", result
    assert result.time_s < 300


def test_the_td3_policy_drives_the_explorer_out_of_the_u_trap():
    """The shipped numpy actor as the local controller, as the policy node runs it."""
    result, _, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="cae", seed=0,
                             time_limit=300, policy=REPO / "models" / "pretrained.npz")
    assert result.outcome == "reached", result
    assert result.collisions == 0
