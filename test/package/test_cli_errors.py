"""The command line names a bad file or value in one line (exit status 1; 2 is kept for
usage errors), never with a traceback, and a benchmark with a bad world fails before any
trial starts."""
import csv
import pickle

import pytest

from cae_explore import cli
from cae_explore.errors import WorldError


def error_of(capsys, *argv):
    assert cli.main(list(argv)) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    return err


def test_usage_errors_exit_2(capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main(["run"])
    assert stop.value.code == 2
    assert "the following arguments are required: world" in capsys.readouterr().err


def test_a_label_without_its_run_is_named(capsys, tmp_path):
    err = error_of(capsys, "plot-training", "pretrained", "--out", str(tmp_path / "c.png"))
    assert "cae-explore plot-training: error: 'pretrained': expected LABEL=RUN_DIR" in err


def test_a_missing_model_is_named(capsys, repo, tmp_path):
    err = error_of(capsys, "run", str(repo / "test" / "data" / "u_trap.yaml"), "--model",
                   str(tmp_path / "none.npz"))
    assert "cae-explore run: error: --model" in err and "none.npz: no such file" in err


def test_a_bad_bag_is_named_with_status_1(capsys, tmp_path):
    pytest.importorskip("rosbags")  # the development environment's (Python >= 3.10)
    bag = tmp_path / "broken.bag"
    bag.write_bytes(b"not a bag")
    err = error_of(capsys, "report", str(bag), "--out", str(tmp_path / "out"))
    assert err.startswith("cae-explore report: error:") and "broken.bag" in err


def test_train_options_take_their_dataclass_defaults():
    from cae_explore.policy.config import TD3Config, TrainConfig
    args = cli.build_parser().parse_args(["train", "pretrain", "--world", "w", "--out", "o"])
    assert (args.steps, args.seed, args.motion_lag, args.k_att) == (
        TrainConfig.steps, TrainConfig.seed, TrainConfig.motion_lag, TrainConfig.k_att)
    assert (args.batch_size, args.exploration_noise) == (TD3Config.batch_size,
                                                         TD3Config.exploration_noise)


def test_a_missing_world_file_is_named(capsys, tmp_path):
    err = error_of(capsys, "run", str(tmp_path / "nope.yaml"))
    assert "cae-explore run: error:" in err and "nope.yaml: cannot read the world file" in err


def test_a_file_that_is_not_yaml_is_named(capsys, repo):
    err = error_of(capsys, "run", str(repo / "README.md"))
    assert "README.md: not valid YAML" in err


def test_a_negative_seed_is_refused(capsys, repo):
    err = error_of(capsys, "run", str(repo / "test" / "data" / "u_trap.yaml"), "--seed", "-1")
    assert "seed: -1 is out of range" in err


def test_bench_refuses_no_trials_and_no_workers(capsys, repo, tmp_path):
    world = str(repo / "test" / "data" / "u_trap.yaml")
    err = error_of(capsys, "bench", world, "--trials", "0", "--out", str(tmp_path))
    assert "bench.trials: 0 is out of range" in err
    err = error_of(capsys, "bench", world, "--workers", "0", "--out", str(tmp_path))
    assert "bench.workers: 0 is out of range" in err


def test_bench_names_a_bad_world_before_starting_trials(capsys, repo, tmp_path):
    # (It used to hang: the worker's error could not be unpickled in the parent.)
    good = str(repo / "test" / "data" / "u_trap.yaml")
    err = error_of(capsys, "bench", good, str(tmp_path / "nope.yaml"), "--trials", "1",
                   "--out", str(tmp_path / "out"))
    assert "nope.yaml: cannot read the world file" in err
    assert not (tmp_path / "out" / "results.csv").exists()


def test_world_errors_survive_the_trip_to_another_process():
    error = pickle.loads(pickle.dumps(WorldError("a.yaml", "walls", "not a list")))
    assert (error.path, error.key, error.problem) == ("a.yaml", "walls", "not a list")
    assert str(error) == "a.yaml: walls: not a list"


def test_bench_writes_a_row_per_trial(repo, tmp_path):
    pytest.importorskip("ray")  # bench runs its trials on Ray
    world = str(repo / "test" / "data" / "u_trap.yaml")
    assert cli.main(["bench", world, "--methods", "cae", "--trials", "1", "--workers", "1",
                     "--controller", "simple", "--out", str(tmp_path)]) == 0
    with open(tmp_path / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert [(r["world"], r["method"], r["seed"], r["outcome"]) for r in rows] == [
        ("u_trap", "cae", "0", "reached")]
    assert "u_trap" in (tmp_path / "table.md").read_text()


def test_without_rosbags_the_bag_commands_say_so(capsys, tmp_path):
    try:
        import rosbags  # noqa: F401
        pytest.skip("rosbags is installed here (the check is for the Python 3.8 runtime)")
    except ImportError:
        pass
    err = error_of(capsys, "report", str(tmp_path / "a.bag"), "--out", str(tmp_path))
    assert "report reads bags with rosbags, and rosbags is not installed here" in err


def test_without_ray_bench_says_so(capsys, repo, tmp_path):
    try:
        import ray  # noqa: F401
        pytest.skip("ray is installed here (the check is for the Python 3.8 runtime)")
    except ImportError:
        pass
    err = error_of(capsys, "bench", str(repo / "test" / "data" / "u_trap.yaml"), "--out",
                   str(tmp_path))
    assert "bench runs its jobs on Ray, and Ray is not installed here" in err


def test_an_out_that_is_a_file_is_named(capsys, repo, tmp_path):
    (tmp_path / "taken").write_text("a file, not a directory")
    world = str(repo / "test" / "data" / "u_trap.yaml")
    for argv in (["bench", world, "--trials", "1", "--out"], ["eval-avoid", "m.npz", "--out"]):
        err = error_of(capsys, *argv, str(tmp_path / "taken" / "sub"))
        assert "taken/sub: cannot make the directory" in err


def test_a_second_run_into_the_same_out_keeps_the_first(capsys, repo, tmp_path):
    pytest.importorskip("rosbags")  # run --out writes a bag
    world = str(repo / "test" / "data" / "u_trap.yaml")
    argv = ["run", world, "--controller", "simple", "--out", str(tmp_path / "run")]
    assert cli.main(argv) == 0
    first = (tmp_path / "run" / "run.bag").read_bytes()
    capsys.readouterr()
    err = error_of(capsys, *argv)
    assert "holds a run already (run.bag)" in err
    assert (tmp_path / "run" / "run.bag").read_bytes() == first


def test_without_gymnasium_eval_says_so(capsys, tmp_path):
    try:
        import gymnasium  # noqa: F401
        pytest.skip("gymnasium is installed here (the check is for the Python 3.8 runtime)")
    except ImportError:
        pass
    err = error_of(capsys, "eval", "m.npz", "--world", "w.yaml")
    assert "eval: its episodes run in the gymnasium environment, and gymnasium is not" in err
