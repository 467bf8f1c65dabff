import math

import pytest

from exrap_drive.envs.tasks import TaskTracker, metrics_from_events
from exrap_drive.experiments.stats import mean_ci95, t975


def test_ci95_by_hand():
    m, ci = mean_ci95([1.0, 2.0, 3.0])
    assert m == 2.0
    assert ci == pytest.approx(4.303 * 1.0 / math.sqrt(3))
    assert mean_ci95([None, 0.5]) == (0.5, None)
    assert t975(40) == pytest.approx(2.021, abs=2e-3)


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
