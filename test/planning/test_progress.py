"""The stall watch: progress is the map distance to the goal, the known area or the best
candidate's cost improving, whatever the robot does; a stall takes the next step of the
recovery ladder, and each step and its outcome is reported."""
import math

import numpy as np
import pytest

from cae_explore.errors import CaeError
from cae_explore.perception import check_scan
from cae_explore.planning import Explorer, ExplorerParams
from cae_explore.planning.explorer import RECOVERY_STEPS
from cae_explore.planning.frontier import FrontierParams
from cae_explore.planning.progress import ProgressMonitor, ProgressParams


def test_any_measure_beating_its_best_by_its_step_is_progress():
    monitor = ProgressMonitor(ProgressParams(window=10.0), time=0.0)
    assert not monitor.observe(1.0, goal_distance=20.0, known_area=5.0, best_cost=30.0)
    assert not monitor.observe(2.0, goal_distance=19.8, known_area=6.0)  # within the steps
    assert monitor.observe(3.0, known_area=7.5)  # 2.5 m^2 more than the best
    assert monitor.last_progress == 3.0
    assert not monitor.observe(4.0, goal_distance=math.inf, best_cost=None)  # not measured
    assert monitor.observe(5.0, goal_distance=19.4)
    assert not monitor.stalled(15.0) and monitor.stalled(15.5)
    # To and fro: the measures come back to values already beaten.
    for t in range(6, 40):
        assert not monitor.observe(float(t), goal_distance=19.4 + 0.4 * (t % 2),
                                   known_area=7.5, best_cost=29.8)
    assert monitor.stalled(40.0)
    assert monitor.longest_gap == pytest.approx(34.0)
    assert not monitor.stalled(45.0, since=40.0)  # a recovery step at 40 s: its own window
    assert monitor.stalled(50.5, since=40.0)
    assert monitor.observe(51.0, goal_distance=18.8)


@pytest.mark.parametrize("field, value", [("window", 0.0), ("distance_step", 0.0),
                                          ("area_step", -1.0), ("cost_step", math.nan)])
def test_bad_progress_parameters_are_refused_by_name(field, value):
    with pytest.raises(CaeError, match=f"progress.{field}"):
        ProgressParams(**{field: value})


def corridor_scan():
    """A 2 m wide corridor along x seen from its middle: walls at y = +-1 m, open ahead
    and behind beyond the laser's 5.6 m."""
    angles = np.linspace(-math.pi, math.pi, 361, endpoint=False)
    with np.errstate(divide="ignore"):
        ranges = np.abs(1.0 / np.sin(angles))
    ranges[ranges > 5.6] = np.inf
    return check_scan(-math.pi, 2 * math.pi / 361, 0.05, 5.6, ranges)


def run(explorer, poses, dt=0.1):
    beams = corridor_scan()
    for k, pose in enumerate(poses):
        explorer.update(k * dt, pose, beams)
    return len(poses) * dt


def test_driving_to_and_fro_is_a_stall_and_climbs_the_ladder():
    """The robot drives back and forth over 0.8 m of corridor for 300 s (what no frozen-
    robot check sees): the watch answers each window without progress with the next step
    of the ladder, and reports each step's outcome."""
    # (Never unreachable here: the scan, the same at every pose, leaves no frontier the
    # explorer could reach once it has given up on the two ends of the corridor.)
    params = ExplorerParams(progress=ProgressParams(window=30.0),
                            frontier=FrontierParams(give_up_after=100.0))
    explorer = Explorer((40.0, 0.0), params)
    # 0.4 m/s, turning round every 2 s (the explorer's waypoints do not steer it here).
    poses = [(0.4 * (k % 20 if (k // 20) % 2 == 0 else 20 - k % 20) * 0.1, 0.0, 0.0)
             for k in range(3000)]
    end = run(explorer, poses)
    steps = [step for _, step, _ in explorer.recoveries]
    assert len(steps) >= 4 and set(steps) == set(RECOVERY_STEPS)
    # One rung up per stall in a row, and back to the first after progress.
    for (_, step, outcome), (_, after, _) in zip(explorer.recoveries, explorer.recoveries[1:]):
        climbed = RECOVERY_STEPS[(RECOVERY_STEPS.index(step) + 1) % len(RECOVERY_STEPS)]
        assert after == (climbed if outcome == "stalled" else RECOVERY_STEPS[0])
    times = [t for t, _, _ in explorer.recoveries]
    assert all(later - earlier >= 30.0 for earlier, later in zip(times, times[1:]))
    since, longest, stalls, recovery, outcome = explorer.stall_report(end)
    assert stalls == len(steps) and recovery == steps[-1] and outcome in ("running", "stalled")
    assert longest > 4 * 30.0  # the steps do not restart the record of no progress


def test_driving_down_the_corridor_is_progress():
    explorer = Explorer((40.0, 0.0), ExplorerParams(progress=ProgressParams(window=30.0)))
    end = run(explorer, [(0.04 * k, 0.0, 0.0) for k in range(900)])  # 0.4 m/s for 90 s
    assert explorer.recoveries == []
    assert explorer.stall_report(end)[1] < 30.0


def test_the_path_left_to_a_frontier_is_progress_once_per_frontier():
    monitor = ProgressMonitor(ProgressParams(window=10.0), time=0.0)
    assert not monitor.observe(0.0, frontier=("a", 30.0))
    assert monitor.observe(1.0, frontier=("a", 29.0))  # along the way to a
    assert not monitor.observe(2.0, frontier=("b", 10.0))  # a new frontier: its first value
    assert monitor.observe(3.0, frontier=("b", 9.0))
    # Back to a and on to b again, no nearer than before: no progress.
    assert not monitor.observe(4.0, frontier=("a", 29.0))
    assert not monitor.observe(5.0, frontier=("b", 9.2))


def test_a_back_off_drives_back_along_the_track():
    explorer = Explorer((40.0, 0.0), ExplorerParams(progress=ProgressParams(window=30.0),
                                                    back_off_distance=2.0))
    run(explorer, [(0.04 * k, 0.0, 0.0) for k in range(200)])  # to x = 8 m
    explorer.recoveries = [[0.0, "frontier", None]]  # the last step before: an escape
    robot = np.array(explorer.pose[:2])
    explorer._recover(20.0, robot)
    assert explorer.recoveries[-1][1:] == ["back_off", None]
    assert explorer.recoveries[0][2] == "stalled"
    assert explorer.state == "drive"
    assert explorer.waypoint == pytest.approx([robot[0] - 2.0, 0.0], abs=0.05)
