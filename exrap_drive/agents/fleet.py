"""Agents for a fleet of N vehicles (`fleet = N`; core/fleet.py has the shared ExRAP).

- exrap: one memory, one evaluation, coordinated planning (core.fleet.SharedExrap);
- exrap-shared: one memory and evaluation, each vehicle plans as if alone;
- exrap-independent: one ExRAP per vehicle, sharing nothing;
- oracle: the true state, open tasks assigned greedily to the nearest free vehicle, idle
  vehicles spread over the buildings;
- every other agent of the registry: one instance per vehicle, sharing nothing.

At fleet 1 every name is its single agent (exrap-shared and exrap-independent are exrap).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from exrap_drive.agents import REGISTRY, AgentContext, make_agent, register
from exrap_drive.core.agent import Decision, EpisodeInfo, ExrapAgent, StepInput
from exrap_drive.core.fleet import IndependentFleet, SharedExrap

FLEET_AGENTS = ("exrap", "exrap-shared", "exrap-independent")


@register("exrap-shared", "fleet: one memory and one query evaluation for the fleet, each vehicle "
                          "plans as if alone (at fleet 1: exrap)")
def _shared(ctx: AgentContext) -> ExrapAgent:
    return ExrapAgent(ctx.reasoner, ctx.encoder, ctx.demos, ctx.config, name="exrap-shared")


@register("exrap-independent", "fleet: one ExRAP per vehicle, sharing nothing (at fleet 1: exrap)")
def _independent(ctx: AgentContext) -> ExrapAgent:
    return ExrapAgent(ctx.reasoner, ctx.encoder, ctx.demos, ctx.config, name="exrap-independent")


class OracleFleet:
    """The fleet's reference: knows the true state. Open tasks go to the nearest free vehicle
    (least cost-to-go in its true state, greedily, nearest pair first); each vehicle with a
    task takes the skill that lowers its cost most; a vehicle with none spreads: the skill
    that leaves the condition subjects (where the next calls start) nearest to some vehicle,
    summed (the vehicles decided before it counted where they go, the rest where they are),
    then the single oracle's closeness to every goal as a tie-break."""

    name = "oracle"
    needs_truth = True

    def reset(self, episode: EpisodeInfo, size: int) -> None:
        self.world = episode.world

    def act(self, steps: Sequence[StepInput]) -> list[Decision]:
        w = self.world
        states = [s.truth["state"] for s in steps]
        open_goals = list(steps[0].truth["open_goals"])
        all_goals = steps[0].truth["all_goals"]
        subjects = sorted({f.subject for f in steps[0].truth.get("conditions", ())})
        near = getattr(w, "observation_cost", None)
        pairs = sorted((w.cost_to_go(st, g), i, j) for i, st in enumerate(states) for j, g in enumerate(open_goals))
        goal_of: dict[int, int] = {}
        taken: set[int] = set()
        for cost, i, j in pairs:
            if i in goal_of or j in taken or cost >= 1e8:
                continue
            goal_of[i] = j
            taken.add(j)
        where = list(states)
        out: list[Decision | None] = [None] * len(steps)
        for i, step in enumerate(steps):
            skills = step.admissible
            if i in goal_of:
                goal = open_goals[goal_of[i]]
                costs = [w.cost_to_go(w.predict(states[i], z), goal) for z in skills]
            else:
                costs = []
                for z in skills:
                    after = w.predict(states[i], z)
                    c = 1e-3 * sum(w.cost_to_go(after, f) for f in all_goals)
                    if near is not None:
                        for subj in subjects:
                            seen = [near(s, subj) for m, s in enumerate(where) if m != i] + [near(after, subj)]
                            seen = [x for x in seen if x is not None]
                            c += min(seen) if seen else 0.0
                    costs.append(c)
            k = int(np.argmin(costs)) if skills else 0
            where[i] = w.predict(states[i], skills[k])
            out[i] = Decision(skill=skills[k])
        return out  # type: ignore[return-value]


def make_fleet(name: str, ctx: AgentContext, size: int, new_reasoner: Callable[[], object] | None = None):
    """The fleet agent of registry name `name` for `size` vehicles (see the module docstring).
    `new_reasoner` gives each independent vehicle a reasoner of its own."""
    if name not in REGISTRY:
        make_agent(name, ctx)  # the registry's own error
    if name == "oracle":
        return OracleFleet()
    if name in ("exrap", "exrap-shared"):
        return SharedExrap(ctx.reasoner, ctx.encoder, ctx.demos, ctx.config, name=name,
                           coordinate=name == "exrap")

    def one():
        c = ctx if new_reasoner is None else replace(ctx, reasoner=new_reasoner())
        return make_agent("exrap" if name == "exrap-independent" else name, c)

    return IndependentFleet(name, one)
