"""The privileged teacher and the teacher-student transfer (DAgger) on real worlds."""
import csv
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from cae_explore.errors import ParameterError
from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.imitation import ImitationConfig, imitate
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams
from cae_explore.policy.config import TD3Config
from cae_explore.policy.td3 import TD3
from cae_explore.policy.config import TrainConfig
from cae_explore.policy.train import train
from cae_explore.sim.robot import integrate_arc

REPO = Path(__file__).resolve().parents[2]
ENV1 = REPO / "worlds" / "env1.yaml"


def _teacher(env, **kw):
    return HorizonTeacher(env.obs_params, TeacherParams(**kw), env.dt)


# (That the teacher's arcs are the simulator's: test/learning/test_privileged.py.)


def _clearance_of(env, teacher, v, w):
    """Least predicted clearance (m) of holding (v, w): the check written out plainly."""
    gt = env.result.ground_truth
    worst = math.inf
    for t in teacher.times:
        rx, ry, _ = integrate_arc(gt.x, gt.y, gt.yaw, v, w, t)
        wall = float(env.sim.world.clearance([[rx, ry]], reach=1.0)[0])
        worst = min(worst, wall - env.sim.robot.radius)
        for px, py, vx, vy, r in env.result.pedestrians:
            gap = math.hypot(px + vx * t - rx, py + vy * t - ry) - r - env.sim.robot.radius
            worst = min(worst, gap)
    return worst


def test_teacher_drives_straight_when_clear_and_keeps_its_margin_head_on():
    env = NavigationEnv(ENV1)
    env.reset(seed=5)
    teacher = _teacher(env, margin=0.3)
    # The walker starts 8 m ahead: holding full speed for 3 s stays clear, and is the most
    # progress toward the goal straight ahead.
    assert teacher.command(env) == (env.obs_params.v_max, 0.0)
    # Drive straight on until holding full speed would come within the margin of the
    # walker; some turn still keeps it, and the teacher's choice does.
    v_max = env.obs_params.v_max
    while _clearance_of(env, teacher, v_max, 0.0) >= 0.3:
        env.step(np.array([1.0, 0.0], np.float32))
    assert max(_clearance_of(env, teacher, v, w) for v, w in zip(teacher.v, teacher.w)) >= 0.3
    v, w = teacher.command(env)
    assert w != 0.0
    assert _clearance_of(env, teacher, v, w) >= 0.3
    np.testing.assert_allclose(teacher(env), [2 * v / env.obs_params.v_max - 1,
                                              w / env.obs_params.w_max], atol=1e-6)


def test_teacher_params_are_checked():
    with pytest.raises(ParameterError, match="teacher.horizon"):
        TeacherParams(horizon=0.0)
    with pytest.raises(ParameterError, match="teacher.turns"):
        TeacherParams(turns=0)


def _pretrained(tmp_path):
    """A tiny TD3 checkpoint (a few hundred steps) to be the student."""
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=100, buffer_size=2000)
    cfg = TrainConfig(world=str(REPO / "worlds" / "train_static.yaml"),
                      out=str(tmp_path / "pre"), steps=300, checkpoint_every=300, td3=small)
    train(cfg, progress=False)
    return tmp_path / "pre" / "checkpoint.pt"


def test_imitation_fits_the_teacher_resumes_and_hands_over_to_td3(tmp_path):
    init = _pretrained(tmp_path)
    world = str(REPO / "worlds" / "train_avoid.yaml")
    cfg = ImitationConfig(world=world, out=str(tmp_path / "im"), init=str(init),
                          iterations=2, episodes=3, epochs=3, batch_size=64)
    imitate(cfg, progress=False)
    out = tmp_path / "im"
    with np.load(out / "data.npz") as data:
        obs, labels = data["obs"], data["action"]
    rows = list(csv.DictReader(open(out / "iterations.csv")))
    assert [int(r["iteration"]) for r in rows] == [1, 2]
    assert int(rows[-1]["samples"]) == len(obs) == int(rows[-1]["steps"])
    assert float(rows[0]["beta"]) == 1.0 and float(rows[1]["beta"]) == 0.5
    assert np.all(np.abs(labels) <= 1.0)
    # The student is nearer the teacher's labels than the model it started from.
    before = torch.load(init, weights_only=False)["agent"]["actor"]
    start = TD3(len(obs[0]), TD3Config(hidden1=32, hidden2=32))
    start.actor.load_state_dict(before)
    clipped = np.clip(labels, -0.98, 0.98)
    student = NumpyActor.load(out / "actor.npz")
    err_student = np.mean([(student(o) - a) ** 2 for o, a in zip(obs, clipped)])
    err_start = np.mean((start.actor(torch.as_tensor(obs)).detach().numpy() - clipped) ** 2)
    assert err_student < err_start
    assert len(list((out / "snapshots").glob("actor_*.npz"))) == 2
    # Resume: a third iteration goes on from the second's labels.
    imitate(ImitationConfig(world=world, out=str(out), init=str(init), iterations=3,
                            episodes=3, epochs=3, batch_size=64), progress=False)
    rows = list(csv.DictReader(open(out / "iterations.csv")))
    assert [int(r["iteration"]) for r in rows] == [1, 2, 3]
    with np.load(out / "data.npz") as data:
        assert len(data["obs"]) > len(obs)
        np.testing.assert_array_equal(data["obs"][:len(obs)], obs)
    # The TD3 trainer takes the student's checkpoint as a transfer's start.
    small = TD3Config(hidden1=32, hidden2=32, learning_starts=50, buffer_size=2000)
    train(TrainConfig(world=world, out=str(tmp_path / "td3"), reward="transfer", steps=100,
                      init=str(out / "checkpoint.pt"), td3=small), progress=False)
    assert (tmp_path / "td3" / "actor.npz").exists()


def test_imitation_config_is_checked():
    with pytest.raises(ParameterError, match="imitation.init"):
        ImitationConfig(world="w", out="o", init="")
    with pytest.raises(ParameterError, match="imitation.beta_decay"):
        ImitationConfig(world="w", out="o", init="c", beta_decay=1.5)


def test_teacher_smoothness_holds_the_command_and_keep_right_picks_the_right_side():
    env = NavigationEnv(ENV1)
    env.reset(seed=5)
    # Standing still is safe at the start; a large enough change cost keeps it.
    assert _teacher(env, smoothness=100.0).command(env) == (0.0, 0.0)
    teacher = _teacher(env, margin=0.3, keep_right=1.0)
    v_max = env.obs_params.v_max
    while _clearance_of(env, teacher, v_max, 0.0) >= 0.3:
        env.step(np.array([1.0, 0.0], np.float32))
    v, w = teacher.command(env)
    assert w < 0.0 and _clearance_of(env, teacher, v, w) >= 0.3
