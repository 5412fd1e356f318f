"""The goal becomes the waypoint only when the scan shows the robot's whole width free
on the straight way to it."""
from pathlib import Path

import numpy as np
import pytest

from cae_explore.perception import check_scan
from cae_explore.planning import Explorer
from cae_explore.sim import Simulator
from cae_explore.sim.world import build_world


def first_waypoint(boxes):
    """The explorer's first waypoint in a 12 x 8 m room, the goal 3.5 m ahead."""
    doc = {"name": "room", "start": [0.0, 0.0, 0.0], "goal": [3.5, 0.0],
           "walls": [[[-4, -4], [8, -4], [8, 4], [-4, 4], [-4, -4]]], "boxes": boxes,
           "robot": {"odometry": "exact"}}
    world = build_world(doc, Path("room.yaml"), Path("."))
    sim = Simulator(world)
    result = sim.reset(seed=0)
    s, lp = result.scan, sim.laser
    beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                       s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))
    explorer = Explorer(np.array([3.5, 0.0]))
    decision = explorer.update(0.0, (0.0, 0.0, 0.0), beams)
    if explorer.state == "select":  # the first scan went into the map: the next selects
        decision = explorer.update(0.1, (0.0, 0.0, 0.0), beams)
    return decision.waypoint


def test_an_open_way_makes_the_goal_the_waypoint():
    assert first_waypoint([]) == pytest.approx([3.5, 0.0])


def test_a_pillar_beside_the_way_keeps_the_goal_out_of_sight():
    # A 0.2 m pillar whose edge is 0.1 m off the straight way, 1 m ahead: the beams toward
    # the goal pass it, the robot's body would not.
    waypoint = first_waypoint([{"center": [1.0, 0.2], "size": [0.2, 0.2]}])
    assert waypoint is not None and waypoint != pytest.approx([3.5, 0.0])


def test_where_driving_at_the_goal_froze_the_goal_is_no_longer_taken_as_in_sight():
    """A robot that stands frozen while the goal is its waypoint escapes; round that place
    the goal is not the waypoint again (else each escape is undone at once)."""
    doc = {"name": "room", "start": [0.0, 0.0, 0.0], "goal": [3.5, 0.0],
           "walls": [[[-4, -4], [8, -4], [8, 4], [-4, 4], [-4, -4]]],
           "robot": {"odometry": "exact"}}
    sim = Simulator(build_world(doc, Path("room.yaml"), Path(".")))
    s, lp = sim.reset(seed=0).scan, sim.laser
    beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                       s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))
    explorer = Explorer(np.array([3.5, 0.0]))
    goal_waypoint = []
    for k in range(300):  # 30 s standing still (something the scan misses holds it)
        decision = explorer.update(0.1 * k, (0.0, 0.0, 0.0), beams)
        goal_waypoint.append(decision.waypoint is not None
                             and decision.waypoint == pytest.approx([3.5, 0.0]))
    assert goal_waypoint[5]  # at first the goal is the waypoint
    assert len(explorer.blacklist) >= 1  # frozen: escaped
    escaped_at = next(k for k in range(300) if k > 5 and not goal_waypoint[k])
    assert not any(goal_waypoint[escaped_at:])
    assert not explorer._goal_in_sight(np.zeros(2), beams, (0.0, 0.0, 0.0))
