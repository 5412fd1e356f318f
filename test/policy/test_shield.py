"""The time-to-collision shield: passes safe commands, keeps off people and walls, never
freezes a robot that can move away, never sends a non-finite command."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.frames import to_local
from cae_explore.safety import Shield, ShieldParams, people_now
from cae_explore.safety.shield import People

DT = 0.1
ROBOT = ShieldParams().robot_radius
PERSON = 0.25


def person(x, y, vx, vy):
    return People(np.array([[x, y]], float), np.array([[vx, vy]], float), np.array([PERSON]))


def drive(pose, v, w, dt=DT):
    x, y, yaw = pose
    return (x + v * math.cos(yaw) * dt, y + v * math.sin(yaw) * dt, yaw + w * dt)


def closed_loop(shield, controller, start, walker, walls=np.zeros((0, 2)), steps=60):
    """The smallest robot-person gap (m, beyond both radii) and robot-wall distance over
    ``steps`` of the shield driving after ``controller(pose)``; ``walker``: ``(x, y, vx,
    vy)`` walking straight; ``walls``: world points."""
    pose, (px, py, vx, vy) = start, walker
    gap, wall = np.inf, np.inf
    for k in range(steps):
        here = np.array([px + vx * k * DT, py + vy * k * DT])
        v, w = shield.command(*controller(pose), pose, to_local(pose, walls),
                              person(*here, vx, vy))
        assert math.isfinite(v) and math.isfinite(w)
        pose = drive(pose, v, w)
        here = here + DT * np.array([vx, vy])
        gap = min(gap, math.hypot(pose[0] - here[0], pose[1] - here[1]) - ROBOT - PERSON)
        if len(walls):
            wall = min(wall, np.hypot(*(walls - pose[:2]).T).min() - ROBOT)
    return gap, wall, pose


def test_a_safe_command_passes_unchanged():
    shield = Shield()
    far = person(6.0, 4.0, 0.0, 0.0)
    assert shield.command(0.4, 0.3, (0.0, 0.0, 0.0), np.zeros((0, 2)), far) == (0.4, 0.3)
    assert shield.last_reason is None


def test_a_standing_robot_moves_away_from_a_person_walking_at_it():
    shield = Shield()
    gap, _, pose = closed_loop(shield, lambda pose: (0.0, 0.0), (0.0, 0.0, 0.0),
                               (3.0, 0.0, -1.0, 0.0))
    assert gap > 0.0  # never touched
    assert math.hypot(pose[0], pose[1]) > 0.2  # it moved, it did not freeze


def test_a_robot_driving_at_a_crossing_person_yields():
    shield = Shield()
    # The person crosses the robot's lane 2 m ahead, arriving as the robot would.
    gap, _, _ = closed_loop(shield, lambda pose: (0.5, 0.0), (0.0, 0.0, 0.0),
                            (2.0, -4.0, 0.0, 1.0))
    assert gap > 0.0


def test_walls_alone_never_change_a_command():
    # Between parked cars, 0.03 m from one: the safety layer's concern, not the shield's.
    wall = np.array([[x, 0.21] for x in np.linspace(-1, 3, 81)])
    shield = Shield()
    assert shield.command(0.5, 0.0, (0.0, 0.0, 0.0), wall, People.none()) == (0.5, 0.0)
    assert shield.command(0.5, 0.8, (0.0, 0.0, 0.0), wall, person(6.0, 6.0, 0.0, 0.0)) \
        == (0.5, 0.8)
    assert shield.last_reason is None


def test_an_evasion_keeps_off_the_walls():
    params = ShieldParams()
    wall = np.array([[x, -0.6] for x in np.linspace(-3, 3, 121)])  # a wall on the right
    shield = Shield(params)
    # A person walking at the standing robot from ahead, a little to its left: the
    # evasion must not be the turn to the right, into the wall.
    gap, clearance, _ = closed_loop(shield, lambda pose: (0.0, 0.0), (0.0, 0.0, 0.0),
                                    (3.0, 0.3, -1.0, 0.0), walls=wall)
    assert gap > 0.0
    assert clearance >= params.static_margin - 0.02
    # Too close already (0.05 m from the wall ahead), a person coming: backing or turning
    # away is allowed, driving on is not.
    ahead = np.array([[2.0, y] for y in np.linspace(-2, 2, 81)])
    tight = to_local((2.0 - ROBOT - 0.05, 0.0, 0.0), ahead)
    coming = person(0.5, 1.5, 0.0, -1.0)  # crossing 0.5 m ahead in 1.5 s
    v, _ = Shield(params).command(0.3, 0.0, (0.0, 0.0, 0.0), tight, coming)
    assert v <= 0.0


def test_a_person_walking_at_a_wall_may_turn_back_into_the_robot():
    # The person walks away from the standing robot, 1 m ahead of it, towards a wall 2 m
    # ahead: straight on they never come near, but they must turn back before the wall.
    wall = np.array([[2.0, y] for y in np.linspace(-2, 2, 81)])
    away = person(1.0, 0.0, 1.0, 0.0)
    assert Shield(ShieldParams(turn_at_walls=False)).command(
        0.0, 0.0, (0.0, 0.0, 0.0), wall, away) == (0.0, 0.0)
    shield = Shield()
    assert shield.command(0.0, 0.0, (0.0, 0.0, 0.0), wall, away) != (0.0, 0.0)
    assert shield.last_reason == "people"
    # A wall they walk beside does not turn them.
    beside = np.array([[x, 0.6] for x in np.linspace(-1, 6, 141)])
    assert shield.command(0.0, 0.0, (0.0, 0.0, 0.0), beside, away) == (0.0, 0.0)
    assert shield.last_reason is None


def test_a_standing_robot_keeps_clear_of_a_person_turning_at_a_wall():
    wall_x, speed = 2.5, 1.0  # m, m/s
    walls = np.array([[wall_x, y] for y in np.linspace(-2, 2, 81)])
    shield, pose, px, vx = Shield(), (0.0, 0.0, 0.0), 1.0, speed
    gap = np.inf
    for _ in range(60):
        v, w = shield.command(0.0, 0.0, pose, to_local(pose, walls), person(px, 0.0, vx, 0.0))
        pose = drive(pose, v, w)
        px += vx * DT
        if px > wall_x - PERSON - 0.3:  # the person turns back 0.3 m before the wall
            vx = -speed
        gap = min(gap, math.hypot(pose[0] - px, pose[1]) - ROBOT - PERSON)
    assert gap > 0.0


def test_a_slow_person_may_speed_up_into_the_robots_way():
    # A person who has just turned, walking at 0.3 m/s toward the line the robot drives
    # along, 2 m from it: at 0.3 m/s they stay clear for the horizon; speeding up to a walk,
    # they cross it 1 m ahead of the robot's start as the robot gets there.
    slow = person(1.0, 2.0, 0.0, -0.3)
    assert Shield(ShieldParams(walking_speed=0.0)).command(
        0.5, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)), slow) == (0.5, 0.0)
    shield = Shield()
    assert shield.command(0.5, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)), slow) != (0.5, 0.0)
    assert shield.last_reason == "people"
    # Walking away from the robot's way, they can speed up as they like.
    leaving = person(1.0, 2.0, 0.0, 0.3)
    assert shield.command(0.5, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)), leaving) == (0.5, 0.0)


def test_a_robot_keeps_off_a_person_out_of_view_who_may_come_back():
    # The tracker's hypotheses of a person lost behind the robot: the robot standing in
    # their way is moved off it, with them walking at it from behind.
    from cae_explore.perception.people import UnseenPerson
    behind = [UnseenPerson(0, np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 0.25, 5.0, 3.0)]
    shield = Shield()
    assert shield.command(0.0, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)),
                          people_now(behind, 5.0)) != (0.0, 0.0)
    assert shield.last_reason == "people"


def test_it_never_sends_a_non_finite_command():
    shield = Shield()
    v, w = shield.command(float("nan"), 0.2, (0.0, 0.0, 0.0), np.zeros((0, 2)), People.none())
    assert (v, w) == (0.0, 0.0) and shield.last_reason == "not finite"
    v, w = shield.command(float("inf"), -float("inf"), (0.0, 0.0, 0.0), np.zeros((0, 2)),
                          People.none())
    assert math.isfinite(v) and math.isfinite(w)


def test_people_now_moves_tracks_on_and_drops_broken_ones():
    tracks = [SimpleNamespace(position=np.array([1.0, 0.0]), velocity=np.array([1.0, 0.0]),
                              radius=0.2, time=9.5),
              SimpleNamespace(position=np.array([np.nan, 0.0]), velocity=np.array([0.0, 0.0]),
                              radius=0.2, time=10.0)]
    now = people_now(tracks, 10.0)
    assert np.allclose(now.xy, [[1.5, 0.0]]) and len(now.radius) == 1


def test_parameters_are_checked():
    with pytest.raises(ParameterError, match="shield.horizon"):
        ShieldParams(horizon=0.0)
    with pytest.raises(ParameterError, match="shield.back_off_speed"):
        ShieldParams(back_off_speed=5.0)
    with pytest.raises(ParameterError, match="shield.walking_speed"):
        ShieldParams(walking_speed=-1.0)
    with pytest.raises(ParameterError, match="shield.person_accel"):
        ShieldParams(person_accel=0.0)


def test_only_a_slow_person_near_the_robot_is_predicted_to_speed_up():
    # 3.3 m off, walking at 0.3 m/s toward the robot's way: speeding up to a walk, they
    # would cross it 1.3 m ahead as the robot gets there; but that far, a walker who
    # speeds up is seen doing it, and the robot drives on.
    far = person(1.3, 3.0, 0.0, -0.3)
    assert Shield().command(0.5, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)), far) == (0.5, 0.0)
    everyone = Shield(ShieldParams(speed_up_reach=100.0))
    assert everyone.command(0.5, 0.0, (0.0, 0.0, 0.0), np.zeros((0, 2)), far) != (0.5, 0.0)
    with pytest.raises(ParameterError, match="shield.speed_up_reach"):
        ShieldParams(speed_up_reach=-1.0)
