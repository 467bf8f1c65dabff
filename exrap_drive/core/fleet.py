"""ExRAP for a fleet: several vehicles (robots) sharing one memory and splitting the work.

World-agnostic like the rest of the core. Each step every vehicle's observation goes into one
TEKG (eq. 3 unchanged; a vehicle's own triples, where it is and what it carries, are kept per
vehicle), the queries are evaluated once for the fleet (eq. 5-8), and every vehicle scores its
own skills with eq. 10-12 against a belief made of the shared memory and its own triples.

Coordination (this project's, not the paper's: the paper plans for one agent):

1. Tasks are assigned. For each execution k of E_t and vehicle i, the expected discounted
   completion u_ik = w_k gamma_T^c_ik, with w_k = clip(2 P(q_k|G_t) - 1, 0, 1) (the evidence that
   k is due, as the embedded reasoner weighs it) and c_ik the world model's cost-to-go of k's
   goal from vehicle i's belief; a one-to-one assignment maximising the sum of u
   (`scipy.optimize.linear_sum_assignment`; pairs with u = 0 are not assignments). Vehicle i
   plans for E_t without the tasks assigned to the others: a task one vehicle serves is not
   chased by another.
2. Exploration is spread, in value order. Each vehicle's v_R is first scored alone; the vehicle
   with the highest integrated value chooses first, then the next, and so on. Once vehicle m
   has chosen z_m, each uncertain query's entropy H_q counts for the vehicles after it only as
   far as m will not see it: H_q <- H_q (1 - gamma_R^c(s_m', q)), with s_m' the world model's
   prediction of m after z_m and c the skills until q's subject is in view. A query another
   vehicle is about to see is worth little exploration, so the fleet spreads out.

`coordinate=False` (agent exrap-shared) shares the memory and the evaluation but plans each
vehicle as if it were alone.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Protocol

import numpy as np

from exrap_drive.core.agent import Decision, EpisodeInfo, ExrapAgent, StepInput
from exrap_drive.core.evaluator import QueryEvaluation, active_executions
from exrap_drive.core.planner import choose, reach_exploration
from exrap_drive.core.protocols import SkillRequest
from exrap_drive.core.types import Quad, Triple


class Fleet(Protocol):
    """A fleet's agent: one decision per vehicle per step."""

    name: str
    needs_truth: bool

    def reset(self, episode: EpisodeInfo, size: int) -> None: ...

    def act(self, steps: Sequence[StepInput]) -> list[Decision]: ...


def assign(utility: np.ndarray) -> dict[int, int]:
    """Task k -> vehicle i, one-to-one, maximising the summed utility u[i, k]; pairs of zero
    utility are left out (a vehicle that cannot progress a task is not given it)."""
    from scipy.optimize import linear_sum_assignment

    if utility.size == 0:
        return {}
    rows, cols = linear_sum_assignment(-utility)
    return {int(k): int(i) for i, k in zip(rows, cols) if utility[i, k] > 1e-12}


def spread(targets: Mapping[str, float], cost: Callable[[str], float | None], gamma: float) -> dict[str, float]:
    """The entropies left to explore once a vehicle goes where `cost` measures from:
    H_q (1 - gamma^c) per subject (a subject it cannot locate keeps its entropy)."""
    out = {}
    for subj, h in targets.items():
        c = cost(subj)
        out[subj] = h if c is None else h * (1.0 - gamma ** c)
    return out


def own_triples(observation: Sequence[Triple], agent: str) -> list[Triple]:
    return [tr for tr in observation if tr.source == agent or tr.target == agent]


class IndependentFleet:
    """One agent per vehicle, sharing nothing (exrap-independent, and the baselines)."""

    def __init__(self, name: str, make: Callable[[], Any]):
        self.name = name
        self._make = make
        self.agents: list[Any] = []
        self.needs_truth = bool(getattr(make(), "needs_truth", False))

    def reset(self, episode: EpisodeInfo, size: int) -> None:
        self.agents = [self._make() for _ in range(size)]
        for a in self.agents:
            a.reset(episode)

    def act(self, steps: Sequence[StepInput]) -> list[Decision]:
        return [a.act(s) for a, s in zip(self.agents, steps)]


class SharedExrap(ExrapAgent):
    """ExRAP with one memory and one evaluator for the fleet (see the module docstring)."""

    def __init__(self, *args, coordinate: bool = True, **kw):
        super().__init__(*args, **kw)
        self.coordinate = coordinate
        if self.explore != "value":
            raise ValueError("a fleet's shared ExRAP explores by v_R (explore='value')")

    def reset(self, episode: EpisodeInfo, size: int) -> None:  # type: ignore[override]
        super().reset(episode)
        self.size = size
        self.last_args: list[set[str]] = [set() for _ in range(size)]
        self.own: list[list[Triple]] = [[] for _ in range(size)]

    def act(self, steps: Sequence[StepInput]) -> list[Decision]:  # type: ignore[override]
        cfg = self.config
        t = steps[0].t
        t0 = time.perf_counter()
        agent = self.vocab.agent
        hist_prev = self.memory.history_quads()
        changes = exposure = 0
        dropped = 0
        affected = set().union(*self.last_args)
        for k, step in enumerate(steps):
            own = own_triples(step.observation, agent)
            self.own[k] = own
            own_set = set(own)
            shared = [tr for tr in step.observation if tr not in own_set]
            report = self.memory.update(shared, t, step.covers)
            changes += len((report.changes & self.subjects) - affected)
            exposure += sum(v for e, v in report.exposure.items() if e in self.subjects)
            dropped += len(report.dropped)
        self.reasoner.observe(changes, exposure)
        hist_now = self.memory.history_quads()
        t1 = time.perf_counter()
        evals = self.evaluator.evaluate(t, hist_prev, hist_now)
        active = active_executions(evals, cfg.theta)
        t2 = time.perf_counter()

        g_t = self.memory.current if self._belief_reads_static else self.memory.observed
        beliefs = [self.world.belief(list(g_t) + own) for own in self.own]
        mine = self._split(active, evals, beliefs) if self.coordinate else [list(active)] * len(steps)
        current = self.memory.quads()
        v_t = [self._exploit(t, step, beliefs[k], mine[k], current, k, evals) for k, step in enumerate(steps)]
        t3 = time.perf_counter()

        targets = self.targets(evals)
        v_r = [self._explore(beliefs[k], step.admissible, targets) for k, step in enumerate(steps)]
        order = sorted(range(len(steps)), key=lambda k: (-max(self._totals(v_t[k], v_r[k]), default=0.0), k))
        chosen: dict[int, int] = {}
        for pos, k in enumerate(order):
            if self.coordinate and pos:
                v_r[k] = self._explore(beliefs[k], steps[k].admissible, targets)
            idx = choose(self._totals(v_t[k], v_r[k]), self.rng)
            chosen[k] = idx
            if self.coordinate:
                after = self.world.predict(beliefs[k], steps[k].admissible[idx])
                targets = spread(targets, lambda subj, s=after: self.world.observation_cost(s, subj),
                                 cfg.explore_gamma)
        t4 = time.perf_counter()
        per = {"memory": (t1 - t0) * 1e3 / len(steps), "evaluate": (t2 - t1) * 1e3 / len(steps),
               "exploit": (t3 - t2) * 1e3 / len(steps), "explore": (t4 - t3) * 1e3 / len(steps)}
        out = []
        for k, step in enumerate(steps):
            skills = step.admissible
            skill = skills[chosen[k]]
            world_affected = getattr(self.world, "affected", None)
            self.last_args[k] = set(world_affected(beliefs[k], skill)) if world_affected else set(skill.split()[1:])
            totals = self._totals(v_t[k], v_r[k])
            out.append(Decision(
                skill=skill, queries=evals, active=mine[k],
                believed=[self.interpretation.queries[i].fact for i in active],
                values={z: (v_t[k][i], v_r[k][i], totals[i]) for i, z in enumerate(skills)},
                timing_ms=per,
                memory={"current": len(self.memory.current), "history": len(self.memory.history),
                        "dropped": dropped, "changes": changes}))
        return out

    # -- parts -----------------------------------------------------------------------------
    def _totals(self, v_t: Sequence[float], v_r: Sequence[float]) -> list[float]:
        return [self.w_t * a + self.config.w_r * b for a, b in zip(v_t, v_r)]

    def utility(self, active: Sequence[int], evals: Sequence[QueryEvaluation], beliefs: Sequence[Any]) -> np.ndarray:
        """u[i, k] = w_k gamma_T^c_ik for vehicle i and the k-th execution of `active`."""
        gamma = self.config.fleet_gamma
        u = np.zeros((len(beliefs), len(active)))
        for col, q in enumerate(active):
            w = min(max(2.0 * evals[q].p - 1.0, 0.0), 1.0)
            goal = self.interpretation.executions[q].goal
            for i, b in enumerate(beliefs):
                u[i, col] = w * gamma ** sum(self.world.cost_to_go(b, f) for f in goal)
        return u

    def _split(self, active: Sequence[int], evals, beliefs) -> list[list[int]]:
        """E_t per vehicle: without the tasks assigned to the other vehicles."""
        served = {active[col]: i for col, i in assign(self.utility(active, evals, beliefs)).items()}
        return [[q for q in active if served.get(q, i) == i] for i in range(len(beliefs))]

    def targets(self, evals: Sequence[QueryEvaluation]) -> dict[str, float]:
        """Each uncertain query's entropy, summed per subject (as ExrapAgent._reach)."""
        out: dict[str, float] = {}
        for e in evals:
            if e.entropy > 1e-6:
                subj = self.interpretation.queries[e.query].fact.subject
                out[subj] = out.get(subj, 0.0) + e.entropy
        return out

    def _explore(self, belief: Any, skills: Sequence[str], targets: Mapping[str, float]) -> list[float]:
        cfg = self.config
        if not cfg.exploration:
            return [0.0] * len(skills)
        return reach_exploration(self.world, belief, skills, targets, cfg.explore_gamma, cfg.explore_depth,
                                 self.episode.skills)

    def _exploit(self, t: int, step: StepInput, belief: Any, mine: list[int], current: list[Quad],
                 k: int, evals: Sequence[QueryEvaluation]) -> list[float]:
        cfg = self.config
        n_q = len(self.interpretation.queries)
        executions = tuple(self.interpretation.executions[i] for i in mine)
        retrieved: tuple[Quad, ...] = ()
        if executions:
            own = [Quad(*tr, t) for tr in self.own[k]]
            self.retriever.prepare(self.own[k])
            retrieved = self.retriever.sample(current + own, [n_q + i for i in mine],
                                              (self.episode.seed, t, 3_000_000 + k))
        demos = self.demos.retrieve(step.observation, cfg.demonstrations) if self.demos else ()
        others = tuple(e for e in self.interpretation.executions if e.index not in set(mine))
        conf = tuple(evals[i].p for i in mine)
        return self.reasoner.skill_values(SkillRequest(t, executions, retrieved, demos, step.admissible, belief,
                                                       self.world, others, self.aggregate, conf))
