import math

import pytest

from exrap_drive.core.protocols import ResponseRequest
from exrap_drive.core.types import Fact, Quad, Query
from exrap_drive.reasoners.embedded import EmbeddedReasoner


def _req(fact, t, quads, prev=0.5, decay=True):
    return ResponseRequest(Query(0, fact, fact.text()), t, tuple(quads), prev, decay)


def test_fresh_observation_is_confident(vocab):
    r = EmbeddedReasoner(vocab)
    assert r.respond_one(_req(Fact("tv", "is", "off"), 9, [Quad("tv", "is", "off", 9)])) == pytest.approx(0.99)
    assert r.respond_one(_req(Fact("tv", "is", "off"), 9, [Quad("tv", "is", "on", 9)])) == pytest.approx(0.01)


def test_decay_toward_one_half_by_hand(vocab):
    r = EmbeddedReasoner(vocab)
    assert r.rate == pytest.approx(1 / 40)  # prior pseudo-counts (1 change, 40 entity-steps)
    p = r.respond_one(_req(Fact("tv", "is", "off"), 17, [Quad("tv", "is", "off", 7)]))
    # 0.5 + 0.49 exp(-2 * 0.025 * 10) = 0.5 + 0.49 * 0.606531 = 0.797200
    assert p == pytest.approx(0.797200, abs=1e-6)
    r.observe(changes=3, exposure=60)  # lambda = 4 / 100
    p = r.respond_one(_req(Fact("tv", "is", "off"), 17, [Quad("tv", "is", "off", 7)]))
    assert p == pytest.approx(0.5 + 0.49 * math.exp(-0.8), abs=1e-9)


def test_latest_bearing_observation_wins(vocab):
    r = EmbeddedReasoner(vocab)
    quads = [Quad("tv", "is", "on", 9), Quad("tv", "is", "off", 27), Quad("radio", "is", "on", 28)]
    assert r.respond_one(_req(Fact("tv", "is", "off"), 27, quads)) == pytest.approx(0.99)


def test_location_queries_and_absence(vocab):
    r = EmbeddedReasoner(vocab)
    q = Fact("apple", "on", "desk", negated=True)  # "apple not on desk"
    assert r.respond_one(_req(q, 5, [Quad("apple", "on", "desk", 5)])) == pytest.approx(0.01)
    assert r.respond_one(_req(q, 5, [Quad("apple", "on", "sofa", 5)])) == pytest.approx(0.99)
    assert r.respond_one(_req(q, 5, [Quad("agent", "holds", "apple", 5)])) == pytest.approx(0.99)
    assert r.respond_one(_req(q, 5, [Quad("apple", "on", "desk", 2),
                                     Quad("apple", "not on", "desk", 5)])) == pytest.approx(0.99)


def test_nothing_bearing_decays_previous_one_step(vocab):
    r = EmbeddedReasoner(vocab)
    p = r.respond_one(_req(Fact("tv", "is", "off"), 5, [Quad("radio", "is", "on", 5)], prev=0.9))
    assert p == pytest.approx(0.5 + 0.4 * math.exp(-0.05))
    assert r.respond_one(_req(Fact("tv", "is", "off"), 5, [], prev=0.9, decay=False)) == 0.9


class _Line:
    """A world on a line: the state is a position, `left`/`right` move one, a goal fact's
    value is the position it wants (cost-to-go = distance)."""

    def predict(self, pos, skill):
        return pos + {"left": -1, "right": 1}.get(skill, 0)

    def cost_to_go(self, pos, fact):
        return float(abs(int(fact.value) - pos))


def _skill_request(confidence, goals=("2", "-6")):
    from exrap_drive.core.protocols import SkillRequest
    from exrap_drive.core.types import Execution

    executions = tuple(Execution(i, (Fact("box", "at", g),), f"task {g}") for i, g in enumerate(goals))
    return SkillRequest(1, executions, (), (), ("left", "right", "wait"), 0, _Line(),
                        confidence=confidence)


def test_exploitation_weighs_each_task_by_the_evidence_that_its_condition_holds(vocab):
    """By hand, gamma_T = 0.85, agent at 0, task A at +2, task B at -6.
    Certain conditions (no confidence): target A (0.85^2 = 0.72 > 0.85^6 = 0.38);
    right = 1 + 0.1 (1 - 1) = 1.0, left = -1 + 0.1 (-1 + 1) = -1.0, wait 0.
    P(A) = 0.6 (remembered, decayed), P(B) = 0.99 (just seen): w = 0.2 and 0.98;
    0.2 * 0.7225 = 0.1445 < 0.98 * 0.3771 = 0.3696, so the target is B;
    left = 0.98 * 1 + 0.1 (0.2 * -1 + 0.98 * 1) = 1.058, right = -0.98 + 0.1 (0.2 - 0.98) = -1.058.
    P(A) = 0.5: w = 0, A counts for nothing."""
    r = EmbeddedReasoner(vocab)
    assert r.EXPLOIT_GAMMA == 0.85
    assert r.skill_values(_skill_request(())) == pytest.approx([-1.0, 1.0, 0.0])
    assert r.skill_values(_skill_request((0.6, 0.99))) == pytest.approx([1.058, -1.058, 0.0])
    left, right, _ = r.skill_values(_skill_request((0.5, 0.99)))
    assert left == pytest.approx(0.98 + 0.1 * 0.98) and right == pytest.approx(-left)
    assert r.skill_values(_skill_request((0.5, 0.5))) == pytest.approx([0.0, 0.0, 0.0])
