"""The plan-based baselines: ZSP (open-loop plans) and ProgPrompt (assert/else programs)."""

from __future__ import annotations

import numpy as np

from exrap_drive.agents import AgentContext, register
from exrap_drive.core.agent import Decision, EpisodeInfo, StepInput
from exrap_drive.core.memory import TEKG
from exrap_drive.core.planner import MemoryGraph, agent_neighbours
from exrap_drive.core.protocols import ResponseRequest, SkillRequest
from exrap_drive.core.types import Quad

UNKNOWN = 30.0  # a cost-to-go this large means the world model does not know where to go


class _Planner:
    needs_truth = False

    def __init__(self, ctx: AgentContext):
        self.reasoner = ctx.reasoner
        self.demos = ctx.demos

    def reset(self, episode: EpisodeInfo) -> None:
        self.episode = episode
        self.world = episode.world
        self.vocab = episode.vocab
        self.skills = episode.skills
        self.interpretation = self.reasoner.interpret(episode.instructions)
        self.rng = np.random.default_rng([episode.seed, 41])

    def _now(self, step: StepInput) -> TEKG:
        """Static facts plus the current observation: these baselines keep no memory."""
        g = TEKG(self.vocab, self.episode.static)
        g.update(step.observation, step.t, step.covers)
        return g

    def _random(self, step: StepInput) -> str:
        return step.admissible[int(self.rng.integers(len(step.admissible)))]


class ZSPAgent(_Planner):
    """ZSP (zero-shot planner): plans the skills for every instruction's task from the
    instructions, the current observation and demonstrations, and runs the plan open loop
    (no condition checks, no memory); replans when the plan is exhausted. Skills of the plan
    that are not admissible when their turn comes are skipped. Differs from exrap: no query
    evaluation, no memory, no exploration value, no feedback within a plan.
    """

    name = "zsp"
    PLAN_LEN = 12

    def reset(self, episode: EpisodeInfo) -> None:
        super().reset(episode)
        self.plan: list[str] = []

    def _make_plan(self, step: StepInput) -> list[str]:
        state = self.world.belief(self._now(step).current)
        plan: list[str] = []
        for e in self.interpretation.executions:
            for goal in e.goal:
                cost = self.world.cost_to_go(state, goal)
                while 0 < cost < UNKNOWN and len(plan) < self.PLAN_LEN:
                    options = [(self.world.cost_to_go(self.world.predict(state, z), goal), i, z)
                               for i, z in enumerate(self.skills)]
                    best, _, z = min(options)
                    if best >= cost:
                        break
                    plan.append(z)
                    state, cost = self.world.predict(state, z), best
        return plan

    def act(self, step: StepInput) -> Decision:
        for _ in range(2):  # the plan, then one fresh plan
            if not self.plan:
                self.plan = self._make_plan(step)
            while self.plan:
                z = self.plan.pop(0)
                if z in step.admissible:
                    return Decision(skill=z)
        return Decision(skill=self._random(step))


class ProgPromptAgent(_Planner):
    """ProgPrompt: one program of `assert(condition) else: skip` blocks, one per instruction,
    run in order and repeated. A block first brings the agent to where its condition can be
    checked, asserts it on the current observation, and if it holds runs the task to the end
    before the next block. Differs from exrap: a fixed order instead of values, no memory, no
    exploration value, one task at a time.
    """

    name = "progprompt"
    CHECK_STEPS, DO_STEPS = 12, 20

    def reset(self, episode: EpisodeInfo) -> None:
        super().reset(episode)
        self.block, self.phase, self.spent = 0, "check", 0

    def _next_block(self) -> None:
        self.block = (self.block + 1) % len(self.interpretation.queries)
        self.phase, self.spent = "check", 0

    def act(self, step: StepInput) -> Decision:
        now = self._now(step)
        for _ in range(2 * len(self.interpretation.queries)):
            q = self.interpretation.queries[self.block]
            e = self.interpretation.executions[self.block]
            quads = [Quad(*tr, step.t) for tr in step.observation]
            if self.phase == "check":
                p = self.reasoner.respond([ResponseRequest(q, step.t, tuple(quads), 0.5, False)])[0]
                if p != 0.5:  # the observation bears on the condition: assert it
                    if p > 0.5:
                        self.phase, self.spent = "do", 0
                    else:
                        self._next_block()
                        continue
                elif self.spent >= self.CHECK_STEPS:
                    self._next_block()
                    continue
                else:
                    self.spent += 1
                    return Decision(skill=self._towards(step, now, q.fact.subject))
            belief = self.world.belief(now.current)
            if self.phase == "do":
                costs = [self.world.cost_to_go(belief, g) for g in e.goal]
                if max(costs) == 0 or max(costs) >= UNKNOWN or self.spent >= self.DO_STEPS:
                    self._next_block()
                    continue
                self.spent += 1
                values = self.reasoner.skill_values(SkillRequest(step.t, (e,), (), (), step.admissible,
                                                                 belief, self.world))
                best = max(values)
                if best <= 0:
                    self._next_block()
                    continue
                return Decision(skill=step.admissible[values.index(best)])
        return Decision(skill=self._random(step))

    def _towards(self, step: StepInput, now: TEKG, subject: str) -> str:
        """A skill that brings the agent closer (in hops over what it knows) to `subject`."""
        graph = MemoryGraph(now.current, self.vocab)
        d0 = graph.distances(graph.agent_neighbours).get(subject)
        belief = self.world.belief(now.current)
        best, choice = 0, None
        for z in step.admissible:
            moved = self.world.agent_triples(self.world.predict(belief, z))
            nbrs = agent_neighbours(moved, self.vocab)
            d1 = graph.distances(nbrs).get(subject)
            if d0 is not None and d1 is not None and d0 - d1 > best:
                best, choice = d0 - d1, z
        return choice or self._random(step)


@register("zsp", "ZSP: zero-shot open-loop plans for every instruction, replanned when exhausted")
def _zsp(ctx: AgentContext) -> ZSPAgent:
    return ZSPAgent(ctx)


@register("progprompt", "ProgPrompt: a program of assert/else blocks per instruction, run in order")
def _progprompt(ctx: AgentContext) -> ProgPromptAgent:
    return ProgPromptAgent(ctx)
