"""The policy's observation and actor on the robot side (numpy only)."""
import math

import numpy as np
import pytest

from cae_explore.perception import check_scan
from cae_explore.policy import NumpyActor, ObservationParams, PolicyModelError, observe, scale_action
from cae_explore.policy.observation import laser_bins
from cae_explore.policy.rewards import (RewardParams, repulsive_potential, static_step_reward,
                                        time_to_collision, ttc_penalty)
from cae_explore.sim import LaserParams, Simulator, build_world
from cae_explore.errors import ParameterError

ROOM = {"walls": [[[-3, -2], [6, -2], [6, 2], [-3, 2], [-3, -2]]],
        "boxes": [{"center": [2.0, 0.5], "size": [0.6, 0.6]}], "start": [0, 0, 0]}


def beams_for(fov_deg, n, reverse=False):
    half = math.radians(fov_deg) / 2
    lo, hi = (half, -half) if reverse else (-half, half)
    laser = LaserParams(beams=n, angle_min=lo, angle_max=hi, range_max=5.6)
    sim = Simulator(build_world(ROOM, "r.yaml", "."), laser=laser)
    s = sim.reset(seed=0).scan
    return check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                      s.angle_max)


def test_bins_are_the_same_for_any_scan_geometry():
    ref = laser_bins(beams_for(180, 721), ObservationParams())
    for fov, n, rev in ((240, 961, True), (270, 1081, False), (360, 1440, True)):
        np.testing.assert_allclose(laser_bins(beams_for(fov, n, rev), ObservationParams()), ref,
                                   atol=0.01)
    assert ref.shape == (20,) and ref.min() < 0.4 and ref.max() <= 1.0


def test_bearing_has_no_jump_at_pi():
    params = ObservationParams()
    beams = beams_for(180, 181)
    just_left = observe(beams, (-3.0, 1e-9), (0, 0), params)
    just_right = observe(beams, (-3.0, -1e-9), (0, 0), params)
    np.testing.assert_allclose(just_left, just_right, atol=1e-6)
    assert just_left[21] == pytest.approx(-1.0)  # cos of the bearing


def test_action_scaling():
    p = ObservationParams(v_max=0.5, w_max=1.0)
    assert scale_action([-1, -1], p) == (0.0, -1.0)
    assert scale_action([1, 1], p) == (0.5, 1.0)
    assert scale_action([5, 0], p) == (0.5, 0.0)


def test_ttc_closed_form_matches_numerical_integration():
    rng = np.random.default_rng(1)
    for _ in range(200):
        p, v, r = rng.uniform(-5, 5, 2), rng.uniform(-2, 2, 2), rng.uniform(0.2, 1.0)
        t = float(time_to_collision(p, v, r))
        ts = np.arange(0, 20, 1e-3)
        gaps = np.hypot(p[0] + v[0] * ts, p[1] + v[1] * ts) - r
        touching = np.nonzero(gaps <= 0)[0]
        if len(touching) == 0:
            assert t == math.inf or t > 19.99
        else:
            assert t == pytest.approx(ts[touching[0]], abs=2e-3)


def test_reward_region_boundaries():
    p = RewardParams(t_danger=1.0, t_warning=2.5, c_danger=3.0, c_warning=1.0)
    robot, vel, radius = np.zeros(2), np.array([0.5, 0.0]), 0.2
    # Head-on person at 1 m/s: closing at 1.5 m/s.
    def at(x):
        return ttc_penalty(robot, vel, radius, np.array([[x, 0.0, -1.0, 0.0, 0.25]]), p)
    # Danger zone radius 0.2 + 0.5 * 1.0 = 0.7 m of gap; warning 0.2 + 0.5 * 2.5 = 1.45 m.
    def gap_to_x(gap):
        return gap + 0.25
    assert at(gap_to_x(1.46)) == 0.0
    ttc = (gap_to_x(1.40) - 0.45) / 1.5
    assert at(gap_to_x(1.40)) == pytest.approx(1.0 * (1 - ttc / 2.5))
    ttc = (gap_to_x(0.69) - 0.45) / 1.5
    assert at(gap_to_x(0.69)) == pytest.approx(3.0 * (1 - ttc / 1.0))
    # Moving apart: no time to collision, no penalty even when near.
    assert ttc_penalty(robot, vel, radius, np.array([[0.8, 0.0, 2.0, 0.0, 0.25]]), p) == 0.0
    # A person walking at 1 m/s into a robot that stands still, 0.8 m apart edge to edge
    # (ttc 0.8 s): the robot-speed zones have shrunk to its footprint, the relative-speed
    # ones (1 m/s: danger 1.2 m, warning 2.7 m from the robot's centre) see the danger.
    still, person = np.zeros(2), np.array([[1.25, 0.0, -1.0, 0.0, 0.25]])
    assert ttc_penalty(robot, still, radius, person, p) == 0.0
    rel = RewardParams(t_danger=1.0, t_warning=2.5, c_danger=3.0, c_warning=1.0,
                       ttc_zone_speed="relative")
    assert ttc_penalty(robot, still, radius, person, rel) == pytest.approx(3.0 * (1 - 0.8 / 1.0))
    far = np.array([[2.25, 0.0, -1.0, 0.0, 0.25]])  # ttc 1.8 s: the warning zone
    assert ttc_penalty(robot, still, radius, far, rel) == pytest.approx(1.0 * (1 - 1.8 / 2.5))
    # For a static obstacle the relative speed is the robot's: both give the same.
    wall_post = np.array([[1.0, 0.0, 0.0, 0.0, 0.25]])
    assert ttc_penalty(robot, vel, radius, wall_post, rel) == ttc_penalty(robot, vel, radius,
                                                                          wall_post, p) > 0
    with pytest.raises(ParameterError, match="ttc_zone_speed"):
        RewardParams(ttc_zone_speed="pedestrian")
    assert repulsive_potential(p.rho0) == 0.0 and repulsive_potential(0.3) > 0.0
    assert repulsive_potential(0.0) == repulsive_potential(p.rho_min) <= p.u_max
    assert static_step_reward(0.5, 0.0, 2.0) == pytest.approx(0.25)
    assert static_step_reward(0.5, 0.0, 0.4) == pytest.approx(0.25 - 0.3)


def test_numpy_actor_file_checks(tmp_path):
    rng = np.random.default_rng(0)
    layers = [(rng.normal(size=(8, 25)), rng.normal(size=8)), (rng.normal(size=(2, 8)),
                                                                 rng.normal(size=2))]
    actor = NumpyActor(layers, ObservationParams())
    actor.save(tmp_path / "a.npz")
    back = NumpyActor.load(tmp_path / "a.npz")
    obs = rng.normal(size=25)
    np.testing.assert_allclose(back(obs), actor(obs), rtol=1e-6)
    with pytest.raises(PolicyModelError, match="not found"):
        NumpyActor.load(tmp_path / "none.npz")
    (tmp_path / "cut.npz").write_bytes((tmp_path / "a.npz").read_bytes()[:200])
    with pytest.raises(PolicyModelError, match="cut.npz"):
        NumpyActor.load(tmp_path / "cut.npz")
    with pytest.raises(PolicyModelError, match="inputs"):
        NumpyActor([(np.zeros((8, 24)), np.zeros(8)), (np.zeros((2, 8)), np.zeros(2))],
                   ObservationParams())


def test_motion_cue_gives_the_bins_of_the_scan_a_lag_before():
    from cae_explore.policy.observation import MotionCue, observation_layout
    params = ObservationParams(motion_cue=True)
    assert params.size == 45 and "0.1 s before" in observation_layout(params)
    assert observation_layout(ObservationParams()).startswith("20 frontal")
    cue = MotionCue(params)
    first = np.full(20, 0.5)
    assert cue.earlier(10.0, first) is first  # nothing older yet: no motion
    for k in range(1, 9):  # 40 Hz scans: the one 4 scans (0.1 s) back
        got = cue.earlier(10.0 + 0.025 * k, np.full(20, float(k)))
        assert got[0] == (k - 4 if k > 4 else 0.5)  # scan 0 was `first`
    assert cue.earlier(0.0, first) is first  # a clock reset starts over
    beams = beams_for(270, 1081)
    obs = observe(beams, (3.0, 0.0), (0.0, 0.0), params, MotionCue(params), 1.0)
    assert obs.shape == (45,) and np.array_equal(obs[:20], obs[20:40])
    with pytest.raises(Exception, match="MotionCue"):
        observe(beams, (3.0, 0.0), (0.0, 0.0), params)


def test_motion_cue_model_round_trip_and_layout_check(tmp_path):
    import json
    params = ObservationParams(motion_cue=True)
    rng = np.random.default_rng(0)
    layers = [(rng.normal(size=(8, 45)), np.zeros(8)), (rng.normal(size=(2, 8)), np.zeros(2))]
    NumpyActor(layers, params).save(tmp_path / "m.npz")
    back = NumpyActor.load(tmp_path / "m.npz")
    assert back.observation == params
    # A file whose layout string disagrees with its observation parameters is refused.
    with np.load(tmp_path / "m.npz") as data:
        arrays = {k: data[k] for k in data.files}
    meta = json.loads(str(arrays.pop("meta")))
    meta["observation"]["motion_cue"] = False
    np.savez(tmp_path / "bad.npz", meta=json.dumps(meta), **arrays)
    with pytest.raises(PolicyModelError, match="bad.npz"):
        NumpyActor.load(tmp_path / "bad.npz")
    with pytest.raises(Exception, match="motion_cue"):
        ObservationParams(motion_cue=1)


def _layers(rng, inputs=25):
    return [(rng.normal(size=(8, inputs)), rng.normal(size=8)),
            (rng.normal(size=(2, 8)), rng.normal(size=2))]


def test_a_diverged_or_garbage_model_is_refused_naming_the_file(tmp_path):
    import pickle
    rng = np.random.default_rng(1)
    for bad, match in ((np.nan, "layer 0 has NaN or infinite weights"),
                       (np.inf, "layer 0 has NaN or infinite weights"),
                       (1e30, r"layer 0 has a weight of 1e\+30, more than 10000")):
        layers = _layers(rng)
        layers[0][0][3, 4] = bad
        NumpyActor(layers, ObservationParams()).save(tmp_path / "diverged.npz")
        with pytest.raises(PolicyModelError, match=r"diverged\.npz: " + match):
            NumpyActor.load(tmp_path / "diverged.npz")
    (tmp_path / "garbage.npz").write_bytes(pickle.dumps({"w0": [1, 2, 3]}))
    with pytest.raises(PolicyModelError, match=r"garbage\.npz: not a cae_explore model"):
        NumpyActor.load(tmp_path / "garbage.npz")


def test_a_model_of_the_wrong_shape_is_refused_naming_the_file(tmp_path):
    import json
    rng = np.random.default_rng(2)
    NumpyActor(_layers(rng), ObservationParams()).save(tmp_path / "a.npz")
    with np.load(tmp_path / "a.npz") as data:
        arrays = {k: data[k] for k in data.files}
    arrays["w0"], meta = arrays["w0"][:, :24], json.loads(str(arrays.pop("meta")))
    np.savez(tmp_path / "narrow.npz", meta=json.dumps(meta), **arrays)
    with pytest.raises(PolicyModelError, match=r"narrow\.npz: first layer takes 24 inputs"):
        NumpyActor.load(tmp_path / "narrow.npz")
