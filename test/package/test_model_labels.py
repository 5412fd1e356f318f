"""eval and eval-avoid tell models with one file name apart (their files would be one)."""
import pytest

from cae_explore.cli import model_labels
from cae_explore.errors import CaeError


def test_labels_are_stems_unless_two_share_one():
    assert model_labels(["models/pretrained.npz", "models/c_katt10_80k.npz"]) == \
        ["pretrained", "c_katt10_80k"]
    assert model_labels(["runs/a/snapshots/actor_0060000.npz",
                         "runs/b/snapshots/actor_0060000.npz",
                         "runs/b/snapshots/actor_0020000.npz"]) == \
        ["a_snapshots_actor_0060000", "b_snapshots_actor_0060000",
         "b_snapshots_actor_0020000"]


def test_the_same_model_twice_is_refused_by_name():
    with pytest.raises(CaeError, match="the same model is given twice: m/x.npz"):
        model_labels(["m/x.npz", "m/y.npz", "m/x.npz"])
