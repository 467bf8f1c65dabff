"""What each ablation keeps of exrap: pinned by construction and, for memory, by behaviour."""

from __future__ import annotations

import pytest

from exrap_drive import agents
from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario

# name: (TEKG memory across steps, P(q|G_t-1) carried, temporal-consistency refinement,
#        what drives exploration, the form of v_R)
KEEPS = {
    "exrap": (True, True, True, "value", "reach"),
    "exrap-eq11": (True, True, True, "value", "eq11"),
    "exrap-tc": (True, True, False, "value", "reach"),
    "exrap-exp": (True, True, True, "find", "reach"),
    "exrap-llm": (True, True, True, "prompt", "reach"),
    "exrap-ma-estimate": (False, True, True, "value", "reach"),
    "exrap-ma-strict": (False, False, True, "value", "reach"),
}


def _record(monkeypatch, name):
    """Register `probe` as agent `name`, keeping after every step what its memory and its
    query evaluator hold."""
    factory = agents.REGISTRY[name][0]
    seen = []

    def build(ctx):
        agent = factory(ctx)
        act = agent.act

        def probed(step):
            decision = act(step)
            mem = agent.memory
            blind = [e.p for e in decision.queries
                     if not any(agent.reasoner.bearing(agent.interpretation.queries[e.query].fact, q)
                                is not None for q in mem.history_quads())]
            seen.append({"t": step.t, "times": {q.t for q in mem.history_quads() if q.t > 0},
                         "blind": blind, "rate": agent.reasoner.rate})
            return decision

        agent.act = probed
        seen.append(agent)
        return agent

    monkeypatch.setitem(agents.REGISTRY, "probe", (build, "test"))
    return seen


@pytest.mark.parametrize("name", sorted(KEEPS))
def test_each_ablation_keeps_what_its_name_says(name, lexical_scenario, monkeypatch):
    memory, carry, tc, explore, form = KEEPS[name]
    rc = prepare(load_scenario(lexical_scenario), "exrap", "medium")
    seen = _record(monkeypatch, name)
    run_episode(rc, "probe", "medium", 1, None, steps=20)
    agent, steps = seen[0], seen[1:]
    assert (agent.config.memory, agent.carry_estimate, agent.config.temporal_consistency, agent.explore,
            agent.config.explore_form) == KEEPS[name]
    if memory:  # the TEKG holds what earlier steps saw
        assert any(len(s["times"]) > 1 for s in steps)
    else:  # rebuilt every step: what this step saw and the static facts only
        assert all(s["times"] <= {s["t"]} for s in steps)
        # ... so it sees no change and the change rate stays at the prior (0.025 per step)
        assert all(s["rate"] == pytest.approx(1.0 / 40.0) for s in steps)
        blind = [p for s in steps[1:] for p in s["blind"]]  # queries this step's view says nothing of
        assert blind, "the episode must have queries out of view"
        if carry:  # an estimate formed earlier carries (decayed) into steps that see nothing of it
            assert any(abs(p - 0.5) > 1e-6 for p in blind)
        else:  # nothing carries: a query out of view is a coin flip
            assert all(p == pytest.approx(0.5) for p in blind)


def test_the_old_name_is_refused_with_its_heirs():
    from exrap_drive.errors import InputError

    with pytest.raises(InputError, match="exrap-ma-estimate .* or exrap-ma-strict"):
        agents.make_agent("exrap-ma", None)
