"""Our DBSCAN gives scikit-learn's labels exactly, on scan-like and random point sets."""
import numpy as np
import pytest
from sklearn.cluster import DBSCAN

from cae_explore.perception.dbscan import dbscan_labels


def _scene(rng, kind, n):
    if kind == "uniform":
        return rng.uniform(-5, 5, (n, 2))
    if kind == "chain":  # long thin clusters, like walls
        return np.cumsum(rng.normal(0, 0.15, (n, 2)), axis=0)
    a = np.linspace(-np.pi / 2, np.pi / 2, n)  # a binned scan with flat stretches
    r = rng.uniform(0.5, 5, n)
    r = np.where(rng.uniform(size=n) < 0.5, np.round(r), r)
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


@pytest.mark.parametrize("kind", ["uniform", "chain", "scan"])
def test_labels_equal_scikit_learns(kind):
    rng = np.random.default_rng(7)
    for _ in range(60):
        n = int(rng.integers(1, 360))
        points = _scene(rng, kind, n)
        eps, min_samples = float(rng.uniform(0.1, 0.8)), int(rng.integers(1, 6))
        expected = DBSCAN(eps=eps, min_samples=min_samples, algorithm="brute").fit(points)
        assert np.array_equal(dbscan_labels(points, eps, min_samples), expected.labels_)


def test_known_layout():
    # Two groups of three 0.1 m apart, one lone point; a border point joins group 0.
    points = [[0, 0], [0.1, 0], [0.2, 0], [5, 5], [5.1, 5], [5.2, 5], [9, 9], [0.55, 0]]
    labels = dbscan_labels(points, eps=0.36, min_samples=3)
    assert labels.tolist() == [0, 0, 0, 1, 1, 1, -1, 0]
    assert dbscan_labels(np.zeros((0, 2)), 0.5, 3).tolist() == []
