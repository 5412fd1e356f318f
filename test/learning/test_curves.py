"""Training-log curves: moving average and the plot from a real (short) training run."""

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.policy.curves import moving_average, plot_curves, read_episodes
from cae_explore.policy.config import TrainConfig
from cae_explore.policy.train import train
from cae_explore.policy.config import TD3Config
from cae_explore.sim.image_io import read_image

from repo_paths import REPO


def test_moving_average():
    np.testing.assert_allclose(moving_average([1, 2, 3, 4], 2), [1, 1.5, 2.5, 3.5])


def test_short_training_run_logs_checkpoints_resumes_and_plots(tmp_path):
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000)
    cfg = TrainConfig(world=str(REPO / "worlds" / "train_static.yaml"), out=str(tmp_path / "run"),
                      steps=700, checkpoint_every=350, td3=small)
    actor = train(cfg, progress=False)
    assert actor.exists() and (tmp_path / "run" / "checkpoint.pt").exists()
    steps, returns, events = read_episodes(tmp_path / "run")
    assert len(steps) >= 2 and set(events) <= {"goal", "collision", "timeout"}
    # Resume: a longer job in the same directory continues from step 700.
    cfg2 = TrainConfig(world=cfg.world, out=cfg.out, steps=1000, checkpoint_every=350, td3=small)
    train(cfg2, progress=False)
    steps2, _, _ = read_episodes(tmp_path / "run")
    assert steps2[-1] > steps[-1] and np.all(np.diff(steps2) > 0)
    # A transfer must keep the observation its initial model was trained on.
    with pytest.raises(ParameterError, match="motion-cue"):
        train(TrainConfig(world=cfg.world, out=str(tmp_path / "t"), steps=400, td3=small,
                          init=str(tmp_path / "run" / "checkpoint.pt"), motion_cue=True),
              progress=False)
    plot_curves({"short": tmp_path / "run"}, tmp_path / "c.png", window=3)
    assert read_image(tmp_path / "c.png").shape[0] > 100


def test_transfer_speedup_from_two_logs(tmp_path):
    from cae_explore.policy.curves import transfer_speedup
    header = "episode,steps,return,length,event,wall_s\n"
    # Scratch climbs from -100 to 50 over 20 episodes of 1000 steps; transfer starts at 40.
    scratch = "".join(f"{k},{1000 * (k + 1)},{-100 + 150 * k / 19:.3f},1000,goal,0\n"
                      for k in range(20))
    transfer = "".join(f"{k},{1000 * (k + 1)},{40 + k:.3f},1000,goal,0\n" for k in range(20))
    for name, body in (("a", scratch), ("c", transfer)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "episodes.csv").write_text(header + body)
    final, n_scratch, n_transfer = transfer_speedup(tmp_path / "a", tmp_path / "c", window=3)
    # Final level of scratch: the mean of its last 3 returns, reached at its last episode.
    assert final == pytest.approx((50 + (50 - 150 / 19) + (50 - 300 / 19)) / 3, abs=1e-3)
    assert n_scratch == 20000
    # Transfer's 3-episode mean passes 42.1 at its 5th episode: (42 + 43 + 44) / 3 = 43.
    assert n_transfer == 5000


def test_training_stops_at_its_wall_time_budget_with_a_checkpoint(tmp_path):
    import torch
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000)
    cfg = TrainConfig(world=str(REPO / "worlds" / "train_static.yaml"), out=str(tmp_path / "b"),
                      steps=100_000, checkpoint_every=50_000, td3=small, max_minutes=0.02)
    actor = train(cfg, progress=False)
    state = torch.load(tmp_path / "b" / "checkpoint.pt", weights_only=False)
    assert actor.exists() and 0 < state["steps"] < 100_000
    assert state["wall_s"] >= 1.2  # not before its 0.02 min (1.2 s) budget


def test_snapshots_every_n_steps_are_loadable_numpy_actors(tmp_path):
    from cae_explore.policy.actor import NumpyActor
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000)
    cfg = TrainConfig(world=str(REPO / "worlds" / "train_static.yaml"), out=str(tmp_path / "s"),
                      steps=600, checkpoint_every=600, snapshot_every=250, td3=small)
    train(cfg, progress=False)
    snaps = sorted(p.name for p in (tmp_path / "s" / "snapshots").iterdir())
    assert snaps == ["actor_0000250.npz", "actor_0000500.npz"]
    actor = NumpyActor.load(tmp_path / "s" / "snapshots" / "actor_0000500.npz")
    action = actor(np.zeros(actor.observation.size, np.float32))
    assert action.shape == (2,) and np.all(np.abs(action) <= 1.0)
    with pytest.raises(ParameterError, match="snapshot_every"):
        TrainConfig(world=cfg.world, out=cfg.out, snapshot_every=-1)


def test_a_transfer_may_change_the_motion_lag_but_a_resumed_run_may_not(tmp_path, capsys):
    from cae_explore.policy.actor import NumpyActor
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000)
    world = str(REPO / "worlds" / "train_static.yaml")
    train(TrainConfig(world=world, out=str(tmp_path / "p"), steps=300, checkpoint_every=300,
                      motion_cue=True, td3=small), progress=False)
    init = str(tmp_path / "p" / "checkpoint.pt")
    actor = train(TrainConfig(world=world, out=str(tmp_path / "t"), steps=300, init=init,
                              checkpoint_every=300, motion_cue=True, motion_lag=0.5, td3=small),
                  progress=False)
    assert "motion lag of 0.1 s, this run uses 0.5 s" in capsys.readouterr().out
    loaded = NumpyActor.load(actor)
    assert loaded.observation.motion_lag == 0.5
    assert "the same bins 0.5 s before" in loaded.meta["layout"]
    with pytest.raises(ParameterError, match="motion-lag"):
        train(TrainConfig(world=world, out=str(tmp_path / "t"), steps=600, checkpoint_every=300,
                          motion_cue=True, motion_lag=0.3, td3=small), progress=False)
    with pytest.raises(ParameterError, match="motion_lag"):
        TrainConfig(world=world, out=str(tmp_path / "x"), motion_lag=0.0)


def test_reward_costs_from_the_command_line_reach_the_training_config(tmp_path):
    import json
    from cae_explore.cli import main
    out = tmp_path / "ttc"
    main(["train", "pretrain", "--world", str(REPO / "worlds" / "train_dynamic.yaml"),
          "--reward", "transfer", "--out", str(out), "--steps", "30", "--no-progress",
          "--ttc-costs", "0.3", "0.1", "--k-att", "10", "--batch-size", "64"])
    config = json.loads((out / "config.json").read_text())
    assert (config["c_danger"], config["c_warning"], config["k_att"]) == (0.3, 0.1, 10.0)
    assert config["td3"]["batch_size"] == 64
    with pytest.raises(ParameterError, match="train.k_att"):
        TrainConfig(world="w", out="o", k_att=-2.0)
    with pytest.raises(ParameterError, match="train.c_warning"):
        TrainConfig(world="w", out="o", c_warning=-1.0)


def test_bad_training_logs_are_named(tmp_path):
    from cae_explore.policy.curves import TrainingLogError
    with pytest.raises(TrainingLogError, match="cannot read the training log"):
        read_episodes(tmp_path / "nowhere")
    (tmp_path / "episodes.csv").write_text("steps,return,event\n")
    with pytest.raises(TrainingLogError, match="no episodes logged yet"):
        read_episodes(tmp_path)
    (tmp_path / "episodes.csv").write_text("a,b\n1,2\n")
    with pytest.raises(TrainingLogError, match="not a training log"):
        read_episodes(tmp_path)


def test_a_missing_or_broken_initial_checkpoint_is_named(tmp_path):
    from cae_explore.policy.actor import PolicyModelError
    world = str(REPO / "worlds" / "train_static.yaml")
    with pytest.raises(ParameterError, match="no such checkpoint file"):
        TrainConfig(world=world, out=str(tmp_path / "a"), init=str(tmp_path / "nope.pt"))
    broken = tmp_path / "broken.pt"
    broken.write_bytes(b"not a checkpoint")
    with pytest.raises(PolicyModelError, match="broken.pt: not a readable checkpoint"):
        train(TrainConfig(world=world, out=str(tmp_path / "b"), steps=10, init=str(broken)),
              progress=False)


def test_a_transfer_into_an_observation_with_people_starts_from_the_same_actor(tmp_path):
    """A model that saw no people starts one that does with zero weights on them: before
    any update the widened actor acts as the old one; a resumed run keeps the people."""
    from cae_explore.policy.actor import NumpyActor
    from cae_explore.policy.env import NavigationEnv
    from cae_explore.policy.observation import ObservationParams
    from cae_explore.policy.train import load_checkpoint, widen_agent
    from cae_explore.policy.td3 import TD3
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000)
    world = str(REPO / "worlds" / "train_dynamic.yaml")
    train(TrainConfig(world=world, out=str(tmp_path / "p"), steps=300, checkpoint_every=300,
                      td3=small), progress=False)
    init = tmp_path / "p" / "checkpoint.pt"
    seeing = ObservationParams(people=4)
    agent = TD3(seeing.size, small)
    agent.load_state_dict(widen_agent(load_checkpoint(init)["agent"], seeing),
                          networks_only=True)
    before = NumpyActor.load(tmp_path / "p" / "actor.npz")
    env = NavigationEnv(world, reward="shaped", observation=seeing)
    assert env.tracker is not None  # the observation's people come from the laser tracker
    obs, _ = env.reset(seed=3)
    for _ in range(30):
        assert agent.act(obs) == pytest.approx(before(obs[:before.observation.size]), abs=1e-5)
        obs, _, terminated, truncated, _ = env.step(agent.act(obs))
        if terminated or truncated:
            break
    actor = train(TrainConfig(world=world, out=str(tmp_path / "t"), steps=300, init=str(init),
                              checkpoint_every=300, people=4, reward="shaped", td3=small),
                  progress=False)
    assert NumpyActor.load(actor).observation.people == 4
    with pytest.raises(ParameterError, match="people"):
        train(TrainConfig(world=world, out=str(tmp_path / "t"), steps=600, checkpoint_every=300,
                          people=2, td3=small), progress=False)


def test_demonstrations_fill_their_own_buffer_and_a_falling_share_of_the_batches(tmp_path):
    from cae_explore.policy.env import NavigationEnv
    from cae_explore.policy.td3 import ReplayBuffer
    from cae_explore.policy.train import _batch, demonstrations
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=200, buffer_size=5000,
                      batch_size=40)
    world = str(REPO / "worlds" / "env2.yaml")
    config = TrainConfig(world=world, out=str(tmp_path / "d"), reward="shaped",
                         demo_episodes=2, demo_fraction=0.5, demo_steps=1000, td3=small)
    env = NavigationEnv(world, reward="shaped", max_steps=300)
    demos = demonstrations(env, config, env.observation_space.shape[0])
    assert 0 < demos.count <= 600
    assert np.all(demos.done[:demos.count].sum() <= 2)  # at most one terminal per episode
    # the planner's actions are within the action space, and they drive
    assert np.all(np.abs(demos.action[:demos.count]) <= 1.0)
    assert demos.action[:demos.count, 0].max() > 0.0
    main = ReplayBuffer(env.observation_space.shape[0], 100, 0)
    main.obs[:] = -7.0  # tell the two apart
    main.count = 100
    for steps, expected in ((0, 20), (500, 10), (1000, 0), (5000, 0)):
        obs = _batch(main, demos, steps, config)[0]
        assert obs.shape[0] == 40
        assert int((obs[:, 0] != -7.0).sum()) == expected


def test_a_training_run_with_demonstrations_and_other_network_sizes(tmp_path, capsys):
    from cae_explore.policy.actor import NumpyActor
    world = str(REPO / "worlds" / "train_dynamic.yaml")
    small = TD3Config(hidden1=24, hidden2=16, learning_starts=100, buffer_size=5000)
    actor = train(TrainConfig(world=world, out=str(tmp_path / "p"), steps=300,
                              checkpoint_every=300, reward="shaped", demo_episodes=1,
                              demo_steps=200, td3=small), progress=False)
    assert "demonstrations: 1 episodes of the constant-velocity planner" in capsys.readouterr().out
    assert [w.shape for w, _ in NumpyActor.load(actor).layers][:2] == [(24, 25), (16, 24)]
    with pytest.raises(ParameterError, match="hidden layers of 24 and 16 units"):
        train(TrainConfig(world=world, out=str(tmp_path / "t"), steps=300,
                          init=str(tmp_path / "p" / "checkpoint.pt"), td3=TD3Config()),
              progress=False)
    with pytest.raises(ParameterError, match="train.demo_fraction"):
        TrainConfig(world=world, out=str(tmp_path / "x"), demo_fraction=1.5)


def test_shielded_training_keeps_the_actions_the_robot_was_sent(tmp_path, monkeypatch):
    """``train --shield``: each action passes the tracker, the shield and the safety layer;
    the replay holds the action sent, which differs from the actor's where a layer
    changed it, and is always within [-1, 1]."""
    import json

    from cae_explore.cli import main
    from cae_explore.policy import shielded
    from cae_explore.policy.td3 import ReplayBuffer
    stored, sent = [], []
    add = ReplayBuffer.add

    def keep(self, obs, action, *rest):
        stored.append(np.array(action))
        return add(self, obs, action, *rest)
    step = shielded.ShieldedDrive.step

    def note(self, action):
        out = step(self, action)
        sent.append((np.array(action), out[0]))
        return out
    monkeypatch.setattr(ReplayBuffer, "add", keep)
    monkeypatch.setattr(shielded.ShieldedDrive, "step", note)
    out = tmp_path / "shielded"
    main(["train", "pretrain", "--world", str(REPO / "worlds" / "train_dynamic.yaml"),
          "--out", str(out), "--steps", "300", "--no-progress", "--shield",
          "--batch-size", "64"])
    assert json.loads((out / "config.json").read_text())["shield"] is True
    assert len(sent) == 300 and len(stored) == 300
    assert all(np.array_equal(s, kept) for (_, s), kept in zip(sent, stored))
    assert all(np.all(np.abs(s) <= 1.0) for _, s in sent)
    assert any(not np.allclose(a, s, atol=1e-3) for a, s in sent)  # the layers acted
