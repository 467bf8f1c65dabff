"""The embedded reasoner: offline and fast, no language model.

Plainly: nothing here is a language model. The three calls the paper gives an LLM are
answered as follows.

- Query response: a time-aware belief read off the retrieved quadruples. The latest retrieved
  observation that bears on the query gives its answer; that answer decays toward 1/2 with the
  steps elapsed since, as for a two-state process that flips at rate lambda:
  P = 1/2 + (a - 1/2) exp(-2 lambda dt), a = 1 - eps or eps. Lambda is estimated online from
  the changes the agent itself observed: (changes + 1) / (entity-steps of exposure + 40).
  With nothing bearing on the query, the previous estimate decays one step.
- Exploitation value: expected goal progress over the believed state. Each execution of E_t
  counts with the evidence that its condition holds, w = 2 P(q|G_t) - 1 (0 for a coin flip,
  1 for a condition just seen); the target is the execution of highest expected discounted
  completion, w * gamma_T^(cost-to-go). v_T is the target's weighted progress (plus a tenth
  of the weighted progress over all of E_t): the drop in the world model's cost-to-go
  (shortest paths to the goal's entities over the
  memory graph, admissible skills only) that the skill brings, minus what the skill would
  undo of other executions believed done (switching off a TV another instruction wants on),
  plus a small bonus for each of the retrieved demonstrations that took the same skill in a
  similar observation while serving one of the same executions.
- Interpreter: the embedded instruction interpreter (exrap_drive.core.understand): word
  frames over the world's vocabulary, hard constraints from the world's skills, and the
  sentence encoder only for words no list knows; it refuses what it cannot read.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from exrap_drive.core.interpreter import InstructionInterpreter
from exrap_drive.core.memory import NOT
from exrap_drive.core.protocols import ResponseRequest, SkillRequest
from exrap_drive.core.retrieval import TextEncoder
from exrap_drive.core.types import Fact, Interpretation, Quad, Vocabulary


class EmbeddedReasoner:
    name = "embedded"
    # eq. 12 weight for this reasoner's v_T, which is in skill steps of goal progress. The
    # paper's w_T = 0.01 (table 10) scales Llama-3 log-likelihoods; see ExrapConfig.w_t.
    W_T = 1.0
    EPS = 0.01  # confidence cap of a fresh observation
    RATE_PRIOR = (1.0, 40.0)  # pseudo-counts (changes, entity-steps): lambda_0 = 0.025/step
    DEMO_BONUS = 0.25  # v_T bonus when every retrieved demonstration took this skill
    SHARED = 0.1  # weight of the summed progress over all of E_t (see skill_values)
    EXPLOIT_GAMMA = 0.85  # gamma_T: discount per skill of cost-to-go when picking the target

    def __init__(self, vocab: Vocabulary, encoder: TextEncoder | None = None):
        self.vocab = vocab
        self.encoder = encoder
        self._interpreter = InstructionInterpreter(vocab, encoder)
        self.changes = 0
        self.exposure = 0

    @property
    def rate(self) -> float:
        a, b = self.RATE_PRIOR
        return (self.changes + a) / (self.exposure + b)

    def observe(self, changes: int, exposure: int) -> None:
        self.changes += changes
        self.exposure += exposure

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "w_t": self.W_T, "eps": self.EPS,
                "rate_prior": list(self.RATE_PRIOR), "demo_bonus": self.DEMO_BONUS,
                "exploit_gamma": self.EXPLOIT_GAMMA}

    def interpret(self, instructions: Sequence[str]) -> Interpretation:
        return self._interpreter.interpret(instructions)

    # -- query response --------------------------------------------------------------------
    def bearing(self, fact: Fact, quad: Quad) -> bool | None:
        """Whether `quad` says the (un-negated) fact holds, or None if it says nothing."""
        v = self.vocab
        if fact.relation == v.state_relation:
            if quad.source != fact.subject or quad.relation != v.state_relation:
                return None
            group = v.group_of(fact.value)
            if group is None or quad.target not in group:
                return quad.target == fact.value if quad.target == fact.value else None
            return quad.target == fact.value
        if quad.relation.startswith(NOT):  # an absence: ("apple", "not on", "desk")
            if quad.source == fact.subject and quad.relation[len(NOT):] == fact.relation \
                    and quad.target == fact.value:
                return False
            return None
        if quad.relation not in v.location_relations:
            return None
        if v.located(quad.triple) != fact.subject:
            return None
        return quad.relation == fact.relation and quad.target == fact.value

    def respond_one(self, req: ResponseRequest) -> float:
        fact = req.query.fact
        best: tuple[int, bool] | None = None
        for quad in req.retrieved:
            truth = self.bearing(fact, quad)
            if truth is None:
                continue
            # The latest observation wins; at equal times a positive sighting beats an absence.
            if best is None or quad.t > best[0] or (quad.t == best[0] and truth):
                best = (quad.t, truth)
        decay = (lambda dt: math.exp(-2.0 * self.rate * dt)) if req.decay else (lambda dt: 1.0)
        if best is None:
            p = 0.5 + (req.previous - 0.5) * decay(1)
            return p
        t_obs, truth = best
        a = 1.0 - self.EPS if truth else self.EPS
        p = 0.5 + (a - 0.5) * decay(max(req.t - t_obs, 0))
        return 1.0 - p if fact.negated else p

    def respond(self, requests: Sequence[ResponseRequest]) -> list[float]:
        return [self.respond_one(r) for r in requests]

    # -- exploitation value ----------------------------------------------------------------
    def skill_values(self, request: SkillRequest) -> list[float]:
        world, belief = request.world, request.belief
        goals = [f for e in request.executions for f in e.goal]
        base = [world.cost_to_go(belief, f) for f in goals]
        weights = evidence_weights(request)
        # The target: the most likely completion, sooner counting more. A remembered call far
        # away (its P decayed toward 1/2) yields to one just seen nearby; v_R drives the check.
        target = max(range(len(base)), key=lambda i: (weights[i] * self.EXPLOIT_GAMMA ** base[i], -i)) \
            if base else 0
        done = [f for e in request.others for f in e.goal if world.cost_to_go(belief, f) == 0.0]
        # Demonstrations inform v_T only for the executions of E_t: a demonstration counts
        # when the expert was serving one of them (with E_t empty there is nothing to exploit).
        wanted = {e.text for e in request.executions}
        relevant = [d for d in request.demonstrations if wanted & set(d.executions)]
        demo_votes: dict[str, int] = {}
        for d in relevant:
            demo_votes[d.skill] = demo_votes.get(d.skill, 0) + 1
        n_demo = max(len(request.demonstrations), 1)
        out = []
        for skill in request.skills:
            value = 0.0
            if goals or done:
                after = world.predict(belief, skill)
                progress = [b - world.cost_to_go(after, f) for b, f in zip(base, goals)]
                if progress:
                    # Weighted progress toward the target, plus a tenth of the weighted
                    # progress over all of E_t so skills that serve several tasks win ties.
                    # A plain sum deadlocks (grabbing one of two objects to deliver fills the
                    # hand the other needs) and a max cycles (put one down, pick it up again).
                    if request.aggregate == "sum":
                        value = sum(progress)
                    else:
                        value = weights[target] * progress[target] \
                            + self.SHARED * sum(w * p for w, p in zip(weights, progress))
                value -= sum(world.cost_to_go(after, f) for f in done)
            value += self.DEMO_BONUS * demo_votes.get(skill, 0) / n_demo
            out.append(value)
        return out


def evidence_weights(request: SkillRequest) -> list[float]:
    """Per goal of E_t: w = 2 P - 1, clipped to [0, 1], with P its execution's P(q | G_t).

    The margin of the belief over a coin flip: a condition just observed weighs 1 - 2 eps, one
    remembered dt steps ago exp(-2 lambda dt) of that, one nothing bears on 0 (there is nothing
    to exploit in it; the exploration value goes and looks). No confidence given: 1.
    """
    conf = request.confidence or (1.0,) * len(request.executions)
    return [min(max(2.0 * p - 1.0, 0.0), 1.0) for e, p in zip(request.executions, conf) for _ in e.goal]
