"""The two figures of benchmarks/bench_latency.py that the README's roads argument rests on:
the shortest patrol and the oracle told of calls late (its handicaps included)."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest

from exrap_drive.agents.bounds import OracleAgent
from exrap_drive.core.agent import StepInput
from exrap_drive.core.types import Fact
from exrap_drive.envs.sumo.delivery import DriveState

_PATH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_latency.py"
_spec = importlib.util.spec_from_file_location("bench_latency", _PATH)
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)


def _net(turns: dict[str, list[str]], views: dict[str, set[str]]):
    """A road network as shortest_patrol reads it: edges, their index, the turns out of each,
    and per building the edges from which it is in view (0 skills away)."""
    edges = sorted(turns)
    index = {e: i for i, e in enumerate(edges)}
    return SimpleNamespace(edges=edges, index=index,
                           turns={e: {f"to_{n}": n for n in nxt} for e, nxt in turns.items()},
                           visibility_skills={b: [0 if e in seen else 5 for e in edges] for b, seen in views.items()})


def test_shortest_patrol_finds_the_short_loop_not_the_ring():
    # A ring a -> b -> c -> d -> a (4 skills) and a spur loop b -> x -> b (2 skills). Red is
    # in view from b, blue from d and from x: b -> x -> b sees both in 2 skills.
    net = _net({"a": ["b"], "b": ["c", "x"], "c": ["d"], "d": ["a"], "x": ["b"]},
               {"red": {"b"}, "blue": {"d", "x"}})
    assert bench.shortest_patrol(net, ["red", "blue"]) == 2
    # Without the spur's view of blue, only the whole ring sees both: 4 skills.
    net = _net({"a": ["b"], "b": ["c", "x"], "c": ["d"], "d": ["a"], "x": ["b"]},
               {"red": {"b"}, "blue": {"d"}})
    assert bench.shortest_patrol(net, ["red", "blue"]) == 4
    # A building in view from no edge: no patrol sees it.
    net = _net({"a": ["b"], "b": ["a"]}, {"red": {"a"}, "grey": set()})
    assert bench.shortest_patrol(net, ["red", "grey"]) is None


@pytest.fixture
def late(monkeypatch):
    """A LateOracle(3) whose oracle part only records the truth it is handed."""
    handed = []
    monkeypatch.setattr(OracleAgent, "reset", lambda self, episode: None)
    monkeypatch.setattr(OracleAgent, "act", lambda self, step: handed.append(step.truth))
    agent = bench.LateOracle(3)
    agent.reset(None)
    return agent, handed


RED = Fact("goods_red", "at", "blue")


def _step(agent, t, open_goals, calls, goods_at, in_view=()):
    state = DriveState("e0", calls=dict(calls), goods_at=dict(goods_at))
    agent.act(StepInput(t, (), tuple(in_view), (), True, {"state": state, "open_goals": list(open_goals)}))


def test_the_late_oracle_learns_of_a_call_d_skills_late(late):
    agent, handed = late
    for t in (1, 2, 3):  # red calls from step 1, out of view: hidden, goods included
        _step(agent, t, [RED], {"red": "calling"}, {"goods_red": "red"})
        assert handed[-1]["open_goals"] == [] and "red" not in handed[-1]["state"].calls
        assert "goods_red" not in handed[-1]["state"].goods_at
    _step(agent, 4, [RED], {"red": "calling"}, {"goods_red": "red"})  # 3 skills after: told
    assert handed[-1]["open_goals"] == [RED] and handed[-1]["state"].calls["red"] == "calling"


def test_a_call_in_view_is_known_at_once(late):
    agent, handed = late
    _step(agent, 1, [RED], {"red": "calling"}, {"goods_red": "red"}, in_view=["red"])
    assert handed[-1]["open_goals"] == [RED]


def test_its_handicaps_an_ended_call_is_believed_for_d_skills_near_or_far(late):
    """It believes an ended call open for d skills (and may drive there for nothing), with the
    same delay however near or far the building is: only being in view tells it sooner."""
    agent, handed = late
    _step(agent, 1, [RED], {"red": "calling"}, {"goods_red": "red"}, in_view=["red"])
    for t in (2, 3, 4):  # the call ended at step 2 (lapsed, goods never picked up)
        _step(agent, t, [], {"red": "idle"}, {})
        assert handed[-1]["open_goals"] == [RED]
        assert handed[-1]["state"].calls["red"] == "calling" and handed[-1]["state"].goods_at["goods_red"] == "red"
    _step(agent, 5, [], {"red": "idle"}, {})  # 3 skills after it ended: told
    assert handed[-1]["open_goals"] == [] and "red" not in handed[-1]["state"].calls
    # Told sooner only by seeing the building.
    _step(agent, 6, [RED], {"red": "calling"}, {"goods_red": "red"}, in_view=["red"])
    _step(agent, 7, [], {"red": "idle"}, {}, in_view=["red"])
    assert handed[-1]["open_goals"] == []
