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
