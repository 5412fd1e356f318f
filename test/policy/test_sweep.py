"""cae-explore sweep: a recipe x 3 seeds trained and scored end to end on Ray, resumed
without training again, and bad recipes named."""
import csv

import pytest

pytest.importorskip("ray")
pytest.importorskip("torch")

from cae_explore import cli  # noqa: E402
from cae_explore.errors import ParameterError  # noqa: E402
from cae_explore.sweep import load_recipe  # noqa: E402


@pytest.fixture
def in_repo(repo, monkeypatch):
    monkeypatch.chdir(repo)  # recipe paths are relative to where the sweep runs
    return repo


def test_a_small_recipe_runs_end_to_end_and_resumes(in_repo, tmp_path):
    argv = ["sweep", str(in_repo / "test" / "data" / "tiny_recipe.yaml"), "--out",
            str(tmp_path), "--workers", "2"]
    assert cli.main(argv) == 0
    with open(tmp_path / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["point"], r["seed"]) for r in rows] == [
        ("exploration_noise=0.2", str(s)) for s in range(3)]
    for r in rows:
        assert (tmp_path / r["model"]).exists()
        assert int(r["steps"]) in (150, 300)  # the best of the snapshots and the last actor
        assert 0.0 <= float(r["env2_success"]) <= 1.0
    table = (tmp_path / "table.md").read_text()
    assert "| exploration_noise=0.2 | 2 |" in table
    assert "mean ± sd (3 seeds)" in table
    trained = {p: p.stat().st_mtime_ns for p in tmp_path.glob("runs/*/checkpoint.pt")}
    assert len(trained) == 3
    assert cli.main(argv) == 0  # everything is done: nothing trains again
    assert {p: p.stat().st_mtime_ns for p in tmp_path.glob("runs/*/checkpoint.pt")} == trained


def write(tmp_path, text):
    path = tmp_path / "recipe.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("text, message", [
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml, stepz: 10}\nseeds: [0]\n",
     "unrecognized arguments: --stepz 10"),
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml}\n", "seeds must be a list"),
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml}\ngrid: {k_att: 2}\n"
     "seeds: [0]\n", "grid.k_att must be a non-empty list"),
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml, seed: 3}\nseeds: [0]\n",
     "give the seeds as seeds"),
    ("stage: sideways\ntrain: {world: worlds/train_static.yaml}\nseeds: [0]\n",
     "invalid choice: 'sideways'"),
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml, steps: -5}\nseeds: [0]\n",
     "train.steps: -5 is out of range"),
    ("stage: pretrain\ntrain: {world: worlds/train_static.yaml}\nseeds: [0]\n"
     "evaluate: {episodez: 3}\n", "evaluate: unknown keys ['episodez']"),
])
def test_a_bad_recipe_is_named(in_repo, tmp_path, text, message):
    with pytest.raises(ParameterError, match=message.replace("[", r"\[").replace("]", r"\]")):
        load_recipe(write(tmp_path, text))


def test_the_shipped_recipes_load(in_repo):
    recipes = sorted((in_repo / "recipes").glob("*.yaml"))
    assert len(recipes) >= 4
    for recipe in recipes:
        assert len(load_recipe(recipe)["seeds"]) >= 3  # every recipe runs with three seeds
