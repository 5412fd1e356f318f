"""ScanHealth and ClockWatch: a blind laser and a clock that moves back are faults."""
import math

import pytest

from cae_explore.errors import CaeError
from cae_explore.perception import check_scan
from cae_explore.perception.scan_health import ScanHealth, ScanHealthParams
from cae_explore.perception.stamps import ClockWatch


def beams(ranges, range_min=0.1, range_max=10.0):
    n = len(ranges)
    return check_scan(-math.pi / 2, math.pi / (n - 1), range_min, range_max, ranges)


@pytest.mark.parametrize("value", [math.nan, -1.0, 0.0, 0.05, -math.inf])
def test_a_scan_with_no_usable_reading_is_blind_at_once(value):
    reason = ScanHealth().check(beams([value] * 181), now=0.0)
    assert reason.startswith("laser blind: no usable reading in 181 beams")


@pytest.mark.parametrize("value", [math.inf, 1e30, 10.5])
def test_nothing_but_no_returns_is_blind_after_the_documented_time(value):
    health = ScanHealth(ScanHealthParams(max_no_return_time=0.5))
    scan = beams([value] * 181)
    assert [health.check(scan, t) for t in (0.0, 0.2, 0.49)] == [None, None, None]
    assert "no return on any of 181 beams" in health.check(scan, 0.5)
    assert health.check(beams([value] * 90 + [3.0] + [value] * 90), 0.7) is None  # a wall
    assert health.check(scan, 0.8) is None  # a new run of no-returns starts the time again


def test_one_real_reading_among_errors_is_usable():
    ranges = [math.nan] * 181
    ranges[40] = 2.0
    assert ScanHealth().check(beams(ranges), 0.0) is None


def test_the_no_return_time_is_checked():
    with pytest.raises(CaeError, match="max_no_return_time"):
        ScanHealthParams(max_no_return_time=-1.0)


def test_the_clock_watch_reports_each_jump_back_once():
    watch = ClockWatch()
    assert [watch.moved_back(t) for t in (1.0, 2.0, 2.0, 3.0)] == [False] * 4
    assert watch.moved_back(0.5) and watch.jump == 2.5
    assert not watch.moved_back(0.6) and watch.jump == 0.0
