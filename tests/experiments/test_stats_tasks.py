import math

import pytest

from exrap_drive.envs.tasks import TaskTracker, metrics_from_events
from exrap_drive.experiments.stats import interval95, mean_ci95, sr_interval95, t975, wilson95


def test_ci95_by_hand():
    m, ci = mean_ci95([1.0, 2.0, 3.0])
    assert m == 2.0
    assert ci == pytest.approx(4.303 * 1.0 / math.sqrt(3), rel=1e-4)
    assert mean_ci95([None, 0.5]) == (0.5, None)
    assert t975(1) == pytest.approx(12.7062, abs=1e-4) and t975(40) == pytest.approx(2.0211, abs=1e-4)


def test_wilson_and_sr_intervals_by_hand():
    lo, hi = wilson95(0, 10)  # the textbook value for 0/10
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)
    lo, hi = wilson95(5, 10)
    assert (lo, hi) == (pytest.approx(0.2366, abs=1e-4), pytest.approx(0.7634, abs=1e-4))
    # Two seeds: the t interval runs far past the scale and is clipped to it.
    m, half, lo, hi = sr_interval95([0.625, 0.0], [5, 0], [8, 7])
    assert m == pytest.approx(0.3125) and half > 1.0 and (lo, hi) == (0.0, 1.0)
    # Seeds that agree: the t interval has no width; the pooled Wilson interval stands in.
    m, half, lo, hi = sr_interval95([0.0, 0.0], [0, 0], [7, 8])
    assert m == 0.0 and half == 0.0 and lo == 0.0 and hi == pytest.approx(wilson95(0, 15)[1])
    # One seed: no t interval, the Wilson interval of its instances.
    assert sr_interval95([0.5], [5], [10])[2:] == pytest.approx(wilson95(5, 10))
    assert sr_interval95([None]) == (None, None, None, None)
    assert interval95([1.0, 30.0], lo=0.0)[2] == 0.0


def test_tracker_and_metrics_by_hand():
    tr = TaskTracker(2)
    ev = tr.start([True, False])  # task 0 true at t=0
    ev += tr.observe(3, [False, False], "agent")  # completed after 3 steps
    ev += tr.observe(4, [False, True], "world")  # task 1 onset at 4
    ev += tr.detect(6, {1})
    ev += tr.observe(9, [False, False], "world")  # task 1 lapsed after 5 steps
    ev += tr.observe(10, [True, False], "world")  # task 0 again, unfinished at end (t=20)
    kinds = [e["kind"] for e in ev]
    assert kinds == ["onset", "completion", "onset", "detection", "lapse", "onset"]
    m = metrics_from_events(ev, end_t=20)
    assert m["instances"] == 3 and m["completed"] == 1
    assert m["sr"] == pytest.approx(1 / 3)
    assert m["ps"] == 3
    assert m["ps_censored"] == pytest.approx((3 + 5 + 10) / 3)


def test_no_instances_gives_undefined_sr():
    assert metrics_from_events([], 10)["sr"] is None
