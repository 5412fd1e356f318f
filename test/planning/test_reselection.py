"""While driving, the explorer switches to a clearly cheaper candidate, and only then.

In the corridor at its start the explorer picks a waypoint among the scan's candidates; a
candidate further along the corridor is then added. Its cost is below the waypoint's by a
known ratio (computed with the real costs); the explorer must switch when ``switch_ratio``
lies above that ratio and keep its waypoint when it lies below (the hysteresis).
"""
import numpy as np
import pytest

from cae_explore.perception import check_scan
from cae_explore.planning import Explorer, ExplorerParams, SelectionParams
from cae_explore.sim import Simulator, load_world

from repo_paths import WORLDS


def explorer_with_a_cheaper_candidate(switch_ratio):
    world = load_world(WORLDS / "corridor.yaml")
    sim = Simulator(world)
    result = sim.reset(seed=0)
    lp, s, o = sim.laser, result.scan, result.odom
    beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                       s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))
    pose = (o.x, o.y, o.yaw)
    params = ExplorerParams(selection=SelectionParams(switch_ratio=switch_ratio))
    explorer = Explorer(np.array(world.goal), params)
    explorer.update(0.0, pose, beams)  # mapped: the selection waits for the next scan
    assert explorer.state == "select"
    first = explorer.update(0.1, pose, beams)
    assert first.state == "drive" and explorer.waypoint_id is not None
    explorer.store.add([[4.5, -0.3]], 0, 0.5)  # free corridor, nearer the goal
    new_id = explorer.store.ids[-1]
    idx, costs = explorer.open_costs(np.array(pose[:2]))
    mine = costs[idx == explorer.store.index_of(explorer.waypoint_id)][0]
    ratio = costs[idx == explorer.store.index_of(new_id)][0] / mine
    assert costs.min() == costs[idx == explorer.store.index_of(new_id)][0] and ratio < 1.0
    return explorer, pose, beams, new_id, ratio


def test_a_clearly_cheaper_candidate_replaces_the_waypoint():
    _, _, _, _, ratio = explorer_with_a_cheaper_candidate(1.0)
    explorer, pose, beams, new_id, _ = explorer_with_a_cheaper_candidate(min(1.0, ratio + 0.01))
    decision = explorer.update(2.5, pose, beams)
    assert explorer.waypoint_id == new_id and decision.waypoint == pytest.approx([4.5, -0.3])


def test_a_slightly_cheaper_candidate_does_not_make_the_explorer_switch():
    _, _, _, _, ratio = explorer_with_a_cheaper_candidate(1.0)
    explorer, pose, beams, new_id, _ = explorer_with_a_cheaper_candidate(ratio - 0.01)
    old = explorer.waypoint_id
    explorer.update(2.5, pose, beams)
    assert explorer.waypoint_id == old != new_id
