"""DBSCAN for the few hundred points of one binned scan, without per-call overhead.

scikit-learn's ``DBSCAN(...).fit`` spends most of its time on 100-400 points validating
parameters and input. This is the same algorithm (Ester et al., 1996) with the same
labels as scikit-learn's, on a dense distance matrix:

- a point is *core* when at least ``min_samples`` points (itself included) lie within
  ``eps`` of it; core points within ``eps`` of each other share a cluster;
- clusters are numbered in the order of their lowest-index core point (scikit-learn
  grows them in that order);
- a non-core point within ``eps`` of core points takes the lowest of their cluster numbers
  (scikit-learn's first cluster to reach it); the rest are noise, -1.
"""
import numpy as np


def dbscan_labels(points, eps, min_samples):
    """Cluster labels ``(N,)`` int64 of ``points`` ``(N, 2)`` (m); -1 marks noise."""
    points = np.asarray(points, np.float64).reshape(-1, 2)
    n = len(points)
    labels = np.full(n, -1, np.int64)
    if n == 0:
        return labels
    dx = points[:, 0, None] - points[None, :, 0]
    dy = points[:, 1, None] - points[None, :, 1]
    near = dx * dx + dy * dy <= eps * eps
    # (ufunc reductions: numpy's Python-level wrappers cost more than the work here)
    core = np.add.reduce(near, axis=1) >= min_samples
    core_index = core.nonzero()[0]
    k = len(core_index)
    if k == 0:
        return labels
    links = near[core_index][:, core_index]
    root = _components(links)
    # Number the clusters by their lowest core point: roots are those points' positions,
    # the nodes that are their own root (in increasing order, as np.unique(root) gives).
    roots = (root == np.arange(k)).nonzero()[0]
    number = np.empty(k, np.int64)
    number[roots] = np.arange(len(roots))
    labels[core_index] = number[root]
    border = (~core & np.logical_or.reduce(near[:, core], axis=1)).nonzero()[0]
    if len(border):
        touching = near[border][:, core_index]
        labels[border] = np.minimum.reduce(np.where(touching, labels[core_index][None, :], n),
                                           axis=1)
    return labels


def _components(links):
    """For a symmetric ``(K, K)`` bool adjacency with a true diagonal, each node's
    component as the lowest node index in it (min-label propagation with pointer jumping:
    a few passes even for long chains)."""
    k = len(links)
    label = np.arange(k)
    while True:
        new = np.minimum.reduce(np.where(links, label[None, :], k), axis=1)
        while True:
            jumped = new[new]
            if (jumped == new).all():  # (np.array_equal's checks cost more than this)
                break
            new = jumped
        if (new == label).all():
            return label
        label = new
