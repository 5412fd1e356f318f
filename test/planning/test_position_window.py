"""PositionWindow: the running-sum spread equals numpy's over the same window."""
import numpy as np

from cae_explore.planning.position_window import PositionWindow


def test_spread_matches_numpy_over_a_sliding_window_far_from_the_origin():
    rng = np.random.default_rng(0)
    window = PositionWindow(2.5)
    xy = np.array([1000.0, -500.0]) + np.cumsum(rng.normal(0, 0.05, (3000, 2)), axis=0)
    for i, (x, y) in enumerate(xy):
        window.add(i / 32, x, y)  # 32 Hz: times exact in binary
        held = xy[max(0, i - 80):i + 1]  # 2.5 s: the newest 81 positions
        assert len(window) == len(held)
        assert window.span() == (len(held) - 1) / 32
        sx, sy = window.std()
        assert abs(sx - held[:, 0].std()) < 1e-9 and abs(sy - held[:, 1].std()) < 1e-9


def test_clear_empties_and_a_frozen_robot_has_no_spread():
    window = PositionWindow(5.0)
    for i in range(10):
        window.add(0.1 * i, 3.0 + i, 4.0)
    window.clear()
    assert len(window) == 0 and window.span() == 0.0 and window.std() == (0.0, 0.0)
    for i in range(50):
        window.add(1.0 + 0.1 * i, 7.25, -2.5)
    assert window.std() == (0.0, 0.0) and abs(window.span() - 4.9) < 1e-9
