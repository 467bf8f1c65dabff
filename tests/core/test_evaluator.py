import numpy as np
import pytest

from exrap_drive.core.entropy import entropy, project_to_entropy
from exrap_drive.core.evaluator import QueryEvaluator, active_executions
from exrap_drive.core.retrieval import Retriever
from exrap_drive.core.types import Fact, Quad, Query


class Script:
    """A reasoner that answers from a list and records what it was asked."""

    name = "script"

    def __init__(self, answers):
        self.answers = list(answers)
        self.calls = []

    def respond(self, reqs):
        self.calls.append(list(reqs))
        return [self.answers.pop(0) for _ in reqs]


class Flat:
    name = "flat"

    def encode(self, texts):
        return np.ones((len(texts), 2), dtype=np.float32) / np.sqrt(2)


QUERY = Query(0, Fact("tv", "is", "off"), "tv is off")
HIST = [Quad("tv", "is", "off", 3), Quad("tv", "in", "livingroom", 0)]


def _evaluator(answers, prev):
    r = Retriever(Flat(), [QUERY.text], k=3)
    ev = QueryEvaluator([QUERY], r, Script(answers), samples=10)
    ev.previous = [prev]
    return ev


def test_prior_keeps_only_samples_more_uncertain_eq6_eq7():
    # previous P = 0.8, H = 0.7219 bits; a sample is kept when its entropy is higher,
    # i.e. when it lies strictly between 0.2 and 0.8.
    answers = [0.75, 0.9, 0.7, 0.85, 0.6, 0.95, 0.78, 0.99, 0.72, 0.81]
    ev = _evaluator(answers, prev=0.8)
    (res,) = ev.evaluate(5, HIST, HIST)  # nothing new: the retrieval is the same (eq. 5)
    assert res.kept == 5
    assert res.prior == pytest.approx((0.75 + 0.7 + 0.6 + 0.78 + 0.72) / 5)  # 0.71
    assert not res.refined and res.p == pytest.approx(0.71)
    assert all(r.previous == 0.8 and r.t == 5 for r in ev.reasoner.calls[0])


def test_fallback_projection_when_no_sample_qualifies():
    ev = _evaluator([0.95] * 10, prev=0.9)
    (res,) = ev.evaluate(5, HIST, HIST)
    assert res.kept == 0 and res.projected
    assert res.prior == pytest.approx(project_to_entropy(0.9, entropy(0.9) + 1e-3))
    assert entropy(res.p) > entropy(0.9)


def test_new_observation_refines_with_the_prior_eq5():
    now = HIST + [Quad("tv", "is", "on", 6)]
    ev = _evaluator([0.7] * 10 + [0.02], prev=0.8)
    (res,) = ev.evaluate(6, HIST, now)
    assert res.refined
    second = ev.reasoner.calls[1][0]
    assert second.previous == pytest.approx(0.7)  # R fed back as the previous estimate
    assert Quad("tv", "is", "on", 6) in second.retrieved
    assert res.p == 0.02 and ev.previous == [0.02]


def test_without_temporal_consistency_one_retrieval_no_decay():
    r = Retriever(Flat(), [QUERY.text], k=2)
    ev = QueryEvaluator([QUERY], r, Script([0.9]), temporal_consistency=False)
    (res,) = ev.evaluate(3, HIST, HIST)
    (call,) = ev.reasoner.calls[0]
    assert not call.decay and res.p == 0.9 and len(ev.reasoner.calls) == 1


def test_active_executions_threshold_is_strict_eq8():
    class E:
        def __init__(self, q, p):
            self.query, self.p = q, p

    assert active_executions([E(0, 0.5), E(1, 0.51), E(2, 0.9)], 0.5) == [1, 2]


def test_a_stateless_evaluator_starts_every_step_from_the_prior():
    """LLM-Planner sees the current observation only: no estimate carries to the next step."""
    r = Retriever(Flat(), [QUERY.text], k=3)
    reasoner = Script([0.99, 0.5])
    ev = QueryEvaluator([QUERY], r, reasoner, temporal_consistency=False, carry=False)
    (a,) = ev.evaluate(1, [], HIST)
    (b,) = ev.evaluate(2, [], [])
    assert a.p == 0.99 and b.p == 0.5
    assert [req.previous for call in reasoner.calls for req in call] == [0.5, 0.5]
    carried = QueryEvaluator([QUERY], r, Script([0.99, 0.5]), temporal_consistency=False)
    carried.evaluate(1, [], HIST)
    carried.evaluate(2, [], [])
    assert carried.reasoner.calls[1][0].previous == 0.99  # the default carries P(q|G_t-1)
