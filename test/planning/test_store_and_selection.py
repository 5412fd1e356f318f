"""Candidate store rules (merge, prune, visit, blacklist, bound) and selection costs."""
import numpy as np
import pytest

from cae_explore.planning import CandidateStore, SelectionParams, StoreParams, candidate_costs
from cae_explore.planning.store import DELETED, FAILED, OPEN, VISITED, near_any


def test_merge_within_radius_and_refuse_near_deleted():
    store = CandidateStore(StoreParams(merge_radius=1.0, deleted_radius=0.75))
    assert store.add([[0, 0], [0.9, 0], [1.1, 0]], 0, 0.0) == 2  # 0.9 m merges into (0, 0)
    assert store.generated == 3
    store.state[1] = DELETED
    assert store.add([[1.5, 0.0]], 0, 1.0) == 0   # 0.4 m from a deleted one
    assert store.add([[1.95, 0.0]], 0, 1.0) == 1  # 0.85 m from the deleted one, fine
    assert (store.generated, store.stored) == (5, 3)  # offered, and kept as distinct


def test_prune_deletes_open_candidates_next_to_a_hit():
    store = CandidateStore(StoreParams(prune_radius=0.3))
    store.add([[0, 0], [5, 5]], 0, 0.0)
    assert store.prune([[0.29, 0.0]]) == 1
    assert store.state.tolist() == [DELETED, OPEN]
    assert store.prune([[5.31, 5.0]]) == 0


def test_near_any_equals_brute_force():
    rng = np.random.default_rng(7)
    for points_n, hits_n in ((0, 50), (1, 1081), (12, 1081), (300, 1081), (40, 3)):
        points = rng.uniform(-6, 6, (points_n, 2))
        hits = rng.uniform(-6, 6, (hits_n, 2))
        hits[:5, 0] = np.round(hits[:5, 0], 1)  # ties in x, on strip edges too
        d = np.hypot(points[:, None, 0] - hits[None, :, 0], points[:, None, 1] - hits[None, :, 1])
        expected = (d < 0.4).any(axis=1) if hits_n else np.zeros(points_n, bool)
        assert near_any(points, hits, 0.4).tolist() == expected.tolist()


def test_one_batch_merges_into_itself_as_offers_one_at_a_time_would():
    store = CandidateStore(StoreParams(merge_radius=1.0))
    assert store.add([[0, 0], [0.5, 0], [2, 0], [2.6, 0], [4, 0]], [0, 1, 1, 0, 1], 3.0) == 3
    assert store.xy.tolist() == [[0, 0], [2, 0], [4, 0]]
    assert store.kind.tolist() == [0, 1, 1] and store.ids.tolist() == [0, 1, 2]
    assert store.born.tolist() == [3.0] * 3 and store.state.tolist() == [OPEN] * 3


def test_visit_and_blacklist():
    store = CandidateStore(StoreParams(visit_radius=0.75))
    store.add([[0, 0], [3, 0], [3.5, 1.0], [9, 9]], 0, 0.0)
    assert store.visit(np.array([0.5, 0.0])) == 1
    assert store.fail_area(np.array([3.2, 0.5]), 1.0) == 2
    assert store.state.tolist() == [VISITED, FAILED, FAILED, OPEN]
    assert store.open_indices().tolist() == [3]


def test_store_is_bounded_and_keeps_open_candidates():
    store = CandidateStore(StoreParams(merge_radius=0.0, deleted_radius=0.0, max_size=50))
    store.add(np.column_stack([np.arange(40.0), np.zeros(40)]), 0, 0.0)
    store.state[:30] = VISITED
    store.add(np.column_stack([np.arange(30.0), np.ones(30)]), 0, 1.0)
    assert len(store) == 50
    assert (store.state == OPEN).sum() == 40  # every open candidate survived


def test_cae_cost_prefers_toward_the_goal_and_away_from_failures():
    store = CandidateStore()
    store.add([[2, 0], [-2, 0], [2, 3]], 0, 0.0)
    idx = store.open_indices()
    params = SelectionParams()
    costs = candidate_costs(params, store, idx, np.zeros(2), np.array([10.0, 0.0]), None)
    assert np.argmin(costs) == 0
    store.add([[3.1, 0.5]], 0, 0.0)  # 1.2 m away: not merged
    store.state[3] = FAILED  # a failure next to the best one
    costs2 = candidate_costs(params, store, idx, np.zeros(2), np.array([10.0, 0.0]), None)
    assert costs2[0] > costs[0] + 10


def test_gdae_cost_is_the_published_formula():
    store = CandidateStore()
    store.add([[3, 4]], 0, 0.0)
    params = SelectionParams(heuristic="gdae")
    cost = candidate_costs(params, store, store.open_indices(), np.zeros(2), np.array([3.0, 8.0]),
                           None)[0]
    l1, l2, d_rc, d_cg = 5.0, 10.0, 5.0, 4.0
    expected = np.tanh(np.exp((d_rc / l1) ** 2) / np.exp((l2 / l1) ** 2)) * l2 + d_cg + 1.0
    assert cost == pytest.approx(expected)  # no map: mean value 0, exp(0) = 1


def test_costs_of_no_candidates_are_an_empty_array():
    from cae_explore.planning import Explorer
    explorer = Explorer(np.array([5.0, 0.0]))  # before its first scan: an empty map and store
    idx, costs = explorer.open_costs(np.array([0.0, 0.0]))
    assert idx.shape == (0,) and costs.shape == (0,)
