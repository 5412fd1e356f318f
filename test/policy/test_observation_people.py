"""The observation's tracked people, and models that see them (numpy only)."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.perception import check_scan
from cae_explore.policy import NumpyActor, ObservationParams, observe
from cae_explore.policy.driver import PolicyDriver
from cae_explore.policy.observation import (PERSON_SIZE, observation_layout, people_features,
                                            widen_first_layer)
from cae_explore.sim import Simulator, build_world

ROOM = {"walls": [[[-3, -2], [6, -2], [6, 2], [-3, 2], [-3, -2]]], "start": [0, 0, 0]}


def person(x, y, vx=0.0, vy=0.0):
    return SimpleNamespace(position=np.array([x, y]), velocity=np.array([vx, vy]))


def test_people_are_in_the_robot_frame_nearest_first_and_padded():
    params = ObservationParams(people=3, people_range=5.0, people_speed=2.0)
    pose = (1.0, 2.0, math.pi / 2)  # facing +y
    # facing +y: the robot's forward is the world's +y, its left the world's -x
    people = [person(1.0, 6.0, 0.0, -1.0),   # 4 m ahead, walking at the robot at 1 m/s
              person(0.0, 2.0, 4.0, 0.0),    # 1 m to its left, 4 m/s toward its right
              person(1.0, 9.0)]              # 7 m: out of range
    f = people_features(people, pose, params).reshape(3, PERSON_SIZE)
    assert f[0] == pytest.approx([0.0, 1.0 / 5.0, 0.0, -1.0, 1.0])  # 4 m/s clipped to -1
    assert f[1] == pytest.approx([4.0 / 5.0, 0.0, -0.5, 0.0, 1.0])
    assert f[2] == pytest.approx([0.0] * PERSON_SIZE)  # beyond people_range: an empty slot


def test_an_observation_with_people_extends_the_one_without():
    sim = Simulator(build_world(ROOM, "r.yaml", "."))
    s = sim.reset(seed=0).scan
    beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                       s.angle_max)
    plain = ObservationParams()
    seeing = ObservationParams(people=2)
    a = observe(beams, (3.0, 1.0), (0.2, 0.1), plain)
    b = observe(beams, (3.0, 1.0), (0.2, 0.1), seeing, people=[person(2.0, 0.0, -1.0, 0.0)],
                pose=(0.0, 0.0, 0.0))
    assert b.shape == (seeing.size,) == (plain.size + 2 * PERSON_SIZE,)
    assert np.array_equal(b[:plain.size], a)
    assert b[plain.size:plain.size + PERSON_SIZE] == pytest.approx([0.4, 0.0, -0.5, 0.0, 1.0])
    low, high = seeing.bounds()
    assert np.all(b >= low) and np.all(b <= high)
    with pytest.raises(ParameterError, match="needs the tracker's people"):
        observe(beams, (3.0, 1.0), (0.2, 0.1), seeing)
    assert "2 nearest tracked people within 5 m" in observation_layout(seeing)
    assert observation_layout(plain) == observation_layout(ObservationParams(people=0))


def test_people_parameters_are_checked():
    with pytest.raises(ParameterError, match="observation.people"):
        ObservationParams(people=-1)
    with pytest.raises(ParameterError, match="observation.people_range"):
        ObservationParams(people=2, people_range=0.0)
    with pytest.raises(ParameterError, match="observation.people_speed"):
        ObservationParams(people=2, people_speed=-1.0)


def test_a_widened_model_acts_as_the_one_it_was_made_from(tmp_path):
    rng = np.random.default_rng(0)
    plain, seeing = ObservationParams(), ObservationParams(people=4)
    layers = [(rng.normal(size=(16, plain.size)), rng.normal(size=16)),
              (rng.normal(size=(2, 16)), rng.normal(size=2))]
    small = NumpyActor(layers, plain)
    wide = NumpyActor([(widen_first_layer(layers[0][0], seeing), layers[0][1]), layers[1]],
                      seeing)
    wide.save(tmp_path / "wide.npz")
    wide = NumpyActor.load(tmp_path / "wide.npz")  # the layout round-trips the card
    assert wide.observation == seeing
    obs = rng.uniform(0.0, 1.0, plain.size).astype(np.float32)
    with_people = np.concatenate([obs, rng.uniform(-1, 1, seeing.size - plain.size)])
    assert wide(with_people) == pytest.approx(small(obs), abs=1e-6)
    with pytest.raises(ParameterError, match="without its people"):
        widen_first_layer(np.zeros((16, 7)), seeing)


def test_the_driver_gives_a_people_seeing_actor_its_people():
    seeing = ObservationParams(people=1)
    w0 = np.zeros((2, seeing.size))
    w0[1, -PERSON_SIZE + 1] = 5.0  # turn with the person's lateral offset
    actor = NumpyActor([(w0, np.zeros(2))], seeing)
    sim = Simulator(build_world(ROOM, "r.yaml", "."))
    s = sim.reset(seed=0).scan
    beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                       s.angle_max)
    left = PolicyDriver(actor).command(0.0, beams, 0.0, (0.0, 0.0, 0.0), 0.0, (3.0, 0.0),
                                       [person(1.0, 1.0)])
    right = PolicyDriver(actor).command(0.0, beams, 0.0, (0.0, 0.0, 0.0), 0.0, (3.0, 0.0),
                                        [person(1.0, -1.0)])
    nobody = PolicyDriver(actor).command(0.0, beams, 0.0, (0.0, 0.0, 0.0), 0.0, (3.0, 0.0), [])
    assert left[1] > 0.0 > right[1]
    assert nobody[1] == 0.0
    with pytest.raises(ParameterError, match="needs the tracker's people"):
        PolicyDriver(actor).command(0.0, beams, 0.0, (0.0, 0.0, 0.0), 0.0, (3.0, 0.0))
