import pytest

from exrap_drive.core.planner import MemoryGraph, exploration_term, mean_distance
from exrap_drive.core.types import Quad, Triple as T


def _graph(vocab):
    return MemoryGraph([
        T("kitchen", "adjacent", "livingroom"), T("livingroom", "adjacent", "bedroom"),
        T("tv", "in", "livingroom"), T("stove", "in", "kitchen"), T("tv", "is", "off"),
        T("stove", "is", "off"), T("agent", "in", "kitchen"),
    ], vocab)


def test_distances_ignore_state_values(vocab):
    g = _graph(vocab)
    d = g.distances(g.agent_neighbours)
    # agent -> kitchen (1) -> livingroom (2) -> tv (3); "off" is no shortcut from stove to tv
    assert d["kitchen"] == 1 and d["livingroom"] == 2 and d["tv"] == 3 and d["stove"] == 2
    assert "off" not in d


def test_mean_distance_by_hand(vocab):
    g = _graph(vocab)
    d = g.distances(g.agent_neighbours)
    quads = [Quad("tv", "is", "off", 5), Quad("tv", "in", "livingroom", 0), Quad("stove", "is", "off", 2)]
    # tv is off -> d(tv)=3; tv in livingroom -> min(3, 2)=2; stove is off -> 2: mean 7/3
    assert mean_distance(quads, d, vocab) == pytest.approx(7 / 3)
    assert mean_distance(quads, d, vocab, [1.0, 1.0, 2.0]) == pytest.approx((3 + 2 + 4) / 4)


def test_exploration_value_eq11_by_hand(vocab):
    g = _graph(vocab)
    now = g.distances(g.agent_neighbours)
    moved = g.distances({"livingroom"})  # G^z: the agent walked into the living room
    quads = [Quad("tv", "is", "off", 5), Quad("tv", "in", "livingroom", 0)]
    d0, d1 = mean_distance(quads, now, vocab), mean_distance(quads, moved, vocab)
    assert (d0, d1) == (2.5, 1.5)
    # H = 1 bit: 1 * (1 - 1.5 / 2.5) = 0.4
    assert exploration_term(1.0, d0, d1) == pytest.approx(0.4)
    assert exploration_term(0.5, d1, d0, clip=False) == pytest.approx(0.5 * (1 - 2.5 / 1.5))
    assert exploration_term(0.5, d1, d0) == 0.0  # clipped (documented departure)
    assert exploration_term(1.0, None, 1.0) == 0.0
