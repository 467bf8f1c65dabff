"""The fleet's coordination (core/fleet.py) and the oracle fleet, on numbers worked out by hand.

The world is a line of cells 0..10: a vehicle at cell x moves left or right one cell per skill;
a goal fact "goods at c" costs |x - c| skills; a subject at cell c is in view from |x - c| <= 1,
so its observation cost is max(|x - c| - 1, 0).
"""

from __future__ import annotations

import numpy as np
import pytest

from exrap_drive.agents.fleet import OracleFleet
from exrap_drive.core.agent import StepInput
from exrap_drive.core.config import ExrapConfig
from exrap_drive.core.fleet import SharedExrap, assign, own_triples, spread
from exrap_drive.core.types import Execution, Fact, Interpretation, Query, Triple


class Line:
    """The line world's model; states are cells."""

    def cost_to_go(self, x, fact):
        return float(abs(x - int(fact.value)))

    def observation_cost(self, x, subject):
        return float(max(abs(x - int(subject[1:])) - 1, 0))

    def predict(self, x, skill):
        return max(0, min(10, x + (1 if skill == "right" else -1)))

    def agent_triples(self, x):
        return [Triple("agent", "at", str(x))]


def test_assign_maximises_the_sum_not_each_vehicle_greedily():
    # Greedy (vehicle 0 first takes its best task, 0.9) would give 0.9 + 0.1 = 1.0;
    # the assignment gives task 0 to vehicle 1 and task 1 to vehicle 0: 0.8 + 0.5 = 1.3.
    u = np.array([[0.9, 0.5], [0.8, 0.1]])
    assert assign(u) == {0: 1, 1: 0}


def test_assign_leaves_out_pairs_of_zero_utility():
    assert assign(np.array([[0.0], [0.0]])) == {}
    # two vehicles, one task: only the one that can progress it gets it
    assert assign(np.array([[0.0], [0.3]])) == {0: 1}
    assert assign(np.zeros((2, 0))) == {}


def test_spread_keeps_what_the_vehicle_will_not_see():
    # H (1 - gamma^c), gamma = 0.5: in view (c = 0) nothing is left; two skills away 1 - 1/4.
    costs = {"a": 0.0, "b": 2.0, "c": None}
    left = spread({"a": 1.0, "b": 0.5, "c": 0.7}, costs.get, 0.5)
    assert left == {"a": 0.0, "b": pytest.approx(0.375), "c": 0.7}


def _shared(coordinate=True) -> SharedExrap:
    """A SharedExrap with only what its planning parts read (no reasoner, no retriever)."""
    agent = SharedExrap.__new__(SharedExrap)
    agent.coordinate = coordinate
    agent.config = ExrapConfig(fleet_gamma=0.5)
    agent.world = Line()
    goals = [Fact("g0", "at", "9"), Fact("g1", "at", "1")]
    agent.interpretation = Interpretation(
        ("i0", "i1"), (Query(0, Fact("c0", "is", "calling"), "q0"), Query(1, Fact("c1", "is", "calling"), "q1")),
        (Execution(0, (goals[0],), "e0"), Execution(1, (goals[1],), "e1")))
    return agent


class _E:
    def __init__(self, query, p, entropy=0.0):
        self.query, self.p, self.entropy = query, p, entropy


def test_utility_is_evidence_times_discounted_cost():
    agent = _shared()
    evals = [_E(0, 0.9), _E(1, 0.6)]  # w = 2P - 1: 0.8 and 0.2
    u = agent.utility([0, 1], evals, [0, 10])  # vehicle 0 at cell 0, vehicle 1 at cell 10
    # vehicle 0: task 0 (goal cell 9) costs 9 -> 0.8 * 0.5^9; task 1 (cell 1) costs 1 -> 0.2 * 0.5
    # vehicle 1: task 0 costs 1 -> 0.8 * 0.5; task 1 costs 9 -> 0.2 * 0.5^9
    assert u == pytest.approx(np.array([[0.8 / 512, 0.1], [0.4, 0.2 / 512]]))


def test_a_task_one_vehicle_serves_is_not_chased_by_another():
    agent = _shared()
    evals = [_E(0, 0.9), _E(1, 0.6)]
    assert agent._split([0, 1], evals, [0, 10]) == [[1], [0]]
    # exrap-shared plans each vehicle as if alone: both keep E_t whole (act() skips _split)
    # one task only, both able: the nearer vehicle serves it, the other has nothing due
    assert agent._split([0], evals, [0, 10]) == [[], [0]]
    # a condition no evidence supports (P = 1/2) is nobody's: both keep it to weigh themselves
    assert agent._split([1], [_E(0, 0.9), _E(1, 0.5)], [0, 10]) == [[1], [1]]


def test_targets_sum_the_entropy_of_each_subject():
    agent = _shared()
    agent.interpretation = Interpretation(
        ("i",), tuple(Query(i, Fact(s, "is", "calling"), f"q{i}") for i, s in enumerate(("s2", "s2", "s8"))),
        tuple(Execution(i, (), f"e{i}") for i in range(3)))
    got = agent.targets([_E(0, 0.5, 1.0), _E(1, 0.7, 0.5), _E(2, 0.99, 0.0)])
    assert got == {"s2": 1.5}  # no entropy, no target


def test_the_oracle_fleet_sends_the_nearest_free_vehicle():
    oracle = OracleFleet()
    oracle.world = Line()
    goals = [Fact("g0", "at", "9"), Fact("g1", "at", "1")]
    truth = {"open_goals": goals, "all_goals": goals, "conditions": []}

    def step(x):
        return StepInput(1, (), (), ("left", "right"), True, {**truth, "state": x})

    # vehicle 0 at 0 is nearest to cell 1 (cost 1), vehicle 1 at 10 to cell 9: each heads for its own
    got = oracle.act([step(0), step(10)])
    assert [d.skill for d in got] == ["right", "left"]
    # both near cell 9: the nearer pair first (vehicle 1 at 8 -> 9), vehicle 0 at 7 takes cell 1
    got = oracle.act([step(7), step(8)])
    assert [d.skill for d in got] == ["left", "right"]


def test_idle_oracle_vehicles_spread_over_the_subjects():
    oracle = OracleFleet()
    oracle.world = Line()
    conds = [Fact("s2", "is", "calling"), Fact("s8", "is", "calling")]
    truth = {"open_goals": [], "all_goals": [], "conditions": conds}
    steps = [StepInput(1, (), (), ("left", "right"), True, {**truth, "state": x}) for x in (5, 5)]
    # vehicle 0 first (vehicle 1 counted at 5, where both subjects cost 2): left (cell 4) gives
    # s2 min(2, 1) + s8 min(2, 3) = 3, right (cell 6) 2 + 1 = 3: a tie, argmin takes "left".
    # Vehicle 1 then, with vehicle 0 going to 4: left (4) gives s2 min(1, 1) + s8 min(3, 3) = 4,
    # right (6) gives s2 min(1, 3) + s8 min(3, 1) = 2: it goes right, the other way.
    assert [d.skill for d in oracle.act(steps)] == ["left", "right"]


def test_own_triples_are_the_vehicles_own():
    obs = (Triple("ego", "on", "e1"), Triple("red", "is", "calling"), Triple("ego", "carries", "goods_red"))
    assert own_triples(obs, "ego") == [obs[0], obs[2]]
