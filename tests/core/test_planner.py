import pytest

from exrap_drive.core.planner import MemoryGraph, exploration_term, mean_distance
from exrap_drive.core.types import Quad
from exrap_drive.core.types import Triple as T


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


class _Line:
    """A toy world model: the agent walks a line of places 0..10; a subject is in view only
    where it stands."""

    def __init__(self, places):
        self.places = places  # subject -> position

    def predict(self, pos, skill):
        return max(0, min(10, pos + {"left": -1, "right": 1}.get(skill, 0)))

    def agent_triples(self, pos):
        return [T("agent", "at", str(pos))]

    def observation_cost(self, pos, subject):
        return float(abs(pos - self.places[subject])) if subject in self.places else None


def test_reach_exploration_one_step_by_hand():
    from exrap_drive.core.planner import reach_exploration

    w = _Line({"A": 0, "B": 5})
    # now (at 2): 1 * .5^2 + .5 * .5^3 = .3125; left (1): .5 + .5 * .5^4 = .53125;
    # right (3): .5^3 + .5 * .5^2 = .25; stay: no change
    v = reach_exploration(w, 2, ["left", "right", "wait"], {"A": 1.0, "B": 0.5}, gamma=0.5, depth=1)
    assert v == pytest.approx([0.21875, -0.0625, 0.0])
    # a subject the world cannot locate is left out; no entropy, no value
    assert reach_exploration(w, 2, ["left"], {"C": 1.0}, 0.5) == [0.0]
    assert reach_exploration(w, 2, ["left"], {"A": 0.0}, 0.5) == [0.0]


def test_reach_exploration_lookahead_by_hand():
    from exrap_drive.core.planner import reach_exploration

    w = _Line({"A": 0, "B": 5})
    # depth 2 from 2: left -> 1, then best of 0 (1 + .5 * .5^5) or 2 (.3125): .5 * 1.015625
    v = reach_exploration(w, 2, ["left", "right"], {"A": 1.0, "B": 0.5}, gamma=0.5, depth=2)
    assert v == pytest.approx([0.5 * 1.015625 - 0.3125, 0.5 * 0.3125 - 0.3125])


def test_reach_exploration_resets_a_subject_once_seen():
    from exrap_drive.core.planner import reach_exploration

    # From 1, A at 0 and B at 3 (1 bit each). Left sees A now (1) and then heads for B:
    # 1 + .5 * (.5 * .5) = 1.125, minus now (.5 + .25): .375. Right: best is 2 -> 3 (sees B,
    # then back toward A: 1 + .5 * .25) discounted once more: .5 * 1.125 - .75 = -.1875.
    # Without the reset, seeing A again on the way back would count it twice.
    w = _Line({"A": 0, "B": 3})
    v = reach_exploration(w, 1, ["left", "right"], {"A": 1.0, "B": 1.0}, gamma=0.5, depth=3)
    assert v == pytest.approx([0.375, -0.1875])


def test_choose_needs_a_skill():
    import numpy as np

    from exrap_drive.core.planner import choose

    with pytest.raises(ValueError, match="no admissible skill"):
        choose([], np.random.default_rng(0))
    assert choose([0.1, 0.3, 0.2], np.random.default_rng(0)) == 1
