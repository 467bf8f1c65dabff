"""The agent interface and the ExRAP agent loop (algorithm 1 of the paper)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from exrap_drive.core.config import ExrapConfig
from exrap_drive.core.demos import DemoIndex
from exrap_drive.core.evaluator import QueryEvaluation, QueryEvaluator, active_executions
from exrap_drive.core.memory import TEKG
from exrap_drive.core.planner import MemoryGraph, choose, exploration_term, mean_distance
from exrap_drive.core.protocols import Reasoner, SkillRequest, WorldModel
from exrap_drive.core.retrieval import Retriever, TextEncoder
from exrap_drive.core.types import Fact, Interpretation, Quad, Triple, Vocabulary

# Retrieval keys are (seed, t, query, sample); samples 0..9 serve the query evaluator, these
# tags the planners (seeds must be non-negative integers).
EXPLORE_KEY = 1_000_000
EXPLOIT_KEY = 2_000_000


@dataclass(frozen=True)
class EpisodeInfo:
    """What every agent is told at the start of an episode."""

    seed: int
    instructions: tuple[str, ...]
    vocab: Vocabulary
    static: tuple[Triple, ...]
    skills: tuple[str, ...]
    world: WorldModel


@dataclass(frozen=True)
class StepInput:
    """What an agent sees before choosing skill t.

    `truth` is the world's true state and is given only to agents with needs_truth (oracle).
    """

    t: int
    observation: tuple[Triple, ...]
    covers: tuple[str, ...]
    admissible: tuple[str, ...]
    last_success: bool = True
    truth: Any = None


@dataclass
class Decision:
    skill: str
    queries: list[QueryEvaluation] = field(default_factory=list)
    active: list[int] = field(default_factory=list)
    believed: list[Fact] = field(default_factory=list)  # conditions of E_t
    values: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    timing_ms: dict[str, float] = field(default_factory=dict)
    memory: dict[str, int] = field(default_factory=dict)


class Agent(Protocol):
    name: str
    needs_truth: bool

    def reset(self, episode: EpisodeInfo) -> None: ...

    def act(self, step: StepInput) -> Decision: ...


class ExrapAgent:
    """ExRAP: memory-augmented query evaluation plus exploration-integrated planning.

    Each step: mu updates the TEKG with o_t (eq. 3); Phi_M evaluates every query with
    temporal consistency (eq. 5-7); E_t = executions whose P > theta (eq. 8); the reasoner
    values each admissible skill for E_t (v_T, eq. 9); the exploration value v_R (eq. 11)
    rewards skills that bring the agent closer, in the TEKG, to what uncertain queries
    retrieve; z_t = argmax w_T v_T + w_R v_R (eq. 12).
    """

    needs_truth = False

    def __init__(self, reasoner: Reasoner, encoder: TextEncoder, demos: DemoIndex | None,
                 config: ExrapConfig | None = None, name: str = "exrap"):
        self.name = name
        self.reasoner = reasoner
        self.encoder = encoder
        self.demos = demos
        self.config = config or ExrapConfig()
        w_t = self.config.w_t
        self.w_t = w_t if w_t is not None else getattr(reasoner, "W_T", 0.01)

    def reset(self, episode: EpisodeInfo) -> None:
        cfg = self.config
        self.episode = episode
        self.vocab = episode.vocab
        self.world = episode.world
        self.interpretation: Interpretation = self.reasoner.interpret(episode.instructions)
        queries = self.interpretation.queries
        directives = [q.text for q in queries] + [e.text for e in self.interpretation.executions]
        self.retriever = Retriever(self.encoder, directives, cfg.k, cfg.retrieval_temperature)
        self.evaluator = QueryEvaluator(queries, self.retriever, self.reasoner, cfg.samples,
                                        cfg.temporal_consistency, cfg.entropy_margin, episode.seed)
        self.memory = TEKG(self.vocab, episode.static)
        self.retriever.prepare(list(self.memory.current))
        self.subjects = {q.fact.subject for q in queries}
        self.rng = np.random.default_rng([episode.seed, 7])
        self.last_skill_args: set[str] = set()

    def act(self, step: StepInput) -> Decision:
        cfg = self.config
        t = step.t
        t0 = time.perf_counter()
        if not cfg.memory:  # exrap-ma: the current observation and the static facts only
            self.memory = TEKG(self.vocab, self.episode.static)
            hist_prev = self.memory.history_quads()
        else:
            hist_prev = self.memory.history_quads()
        report = self.memory.update(step.observation, t, step.covers)
        changes = len((report.changes & self.subjects) - self.last_skill_args)
        exposure = sum(v for e, v in report.exposure.items() if e in self.subjects)
        self.reasoner.observe(changes, exposure)
        hist_now = self.memory.history_quads()
        self.retriever.prepare([q.triple for q in hist_now])
        t1 = time.perf_counter()

        evals = self.evaluator.evaluate(t, hist_prev, hist_now)
        active = active_executions(evals, cfg.theta)
        t2 = time.perf_counter()

        skills = step.admissible
        current = self.memory.quads()
        belief = self.world.belief(self.memory.current)
        n_q = len(self.interpretation.queries)
        executions = tuple(self.interpretation.executions[i] for i in active)
        retrieved: tuple[Quad, ...] = ()
        if executions:
            retrieved = self.retriever.sample(current, [n_q + i for i in active], (self.episode.seed, t, EXPLOIT_KEY))
        demos = self.demos.retrieve(step.observation, cfg.demonstrations) if self.demos else ()
        others = tuple(e for e in self.interpretation.executions if e.index not in set(active))
        v_t = self.reasoner.skill_values(SkillRequest(t, executions, retrieved, demos, skills,
                                                      belief, self.world, others))
        t3 = time.perf_counter()

        v_r = self._exploration(t, evals, current, belief, skills) if cfg.exploration else [0.0] * len(skills)
        t4 = time.perf_counter()

        totals = [self.w_t * a + cfg.w_r * b for a, b in zip(v_t, v_r)]
        idx = choose(totals, self.rng)
        skill = skills[idx]
        self.last_skill_args = set(skill.split()[1:])
        return Decision(
            skill=skill, queries=evals, active=active,
            believed=[self.interpretation.queries[i].fact for i in active],
            values={z: (v_t[i], v_r[i], totals[i]) for i, z in enumerate(skills)},
            timing_ms={"memory": (t1 - t0) * 1e3, "evaluate": (t2 - t1) * 1e3,
                       "exploit": (t3 - t2) * 1e3, "explore": (t4 - t3) * 1e3},
            memory={"current": len(self.memory.current), "history": len(self.memory.history),
                    "dropped": len(report.dropped), "changes": changes},
        )

    def _exploration(self, t: int, evals: Sequence[QueryEvaluation], current: list[Quad],
                     belief: Any, skills: Sequence[str]) -> list[float]:
        """v_R for each skill (eq. 11), over G_t and G^z_t with common random numbers.

        Departure from the paper: d is the retrieval-weighted mean distance (each retrieved
        quadruple weighted by its softmax weight exp(score / T)), not the plain mean. With
        k = 12 most draws are weakly related context; their plain mean pins the agent to
        whatever room it stands in (every step away raises the distance of that room's
        quadruples), while the weighted mean follows the quadruples the query is about.
        """
        vocab = self.vocab
        agent_now = set(self.memory.agent_triples())
        rest = [q for q in current if q.triple not in agent_now]
        current_c = self.retriever.candidates(current)
        graph = MemoryGraph((q.triple for q in current), vocab)
        dist_now = graph.distances(graph.agent_neighbours)
        uncertain = [e for e in evals if e.entropy > 1e-6]
        keys = {e.query: (self.episode.seed, t, e.query, EXPLORE_KEY) for e in uncertain}
        base = {}
        for e in uncertain:
            draw = self.retriever.sample(current_c, [e.query], keys[e.query])
            base[e.query] = mean_distance(draw, dist_now, vocab, self._weights(draw, e.query))
        out = []
        for z in skills:
            moved = self.world.agent_triples(self.world.predict(belief, z))
            if set(moved) == agent_now or not uncertain:
                out.append(0.0)
                continue
            self.retriever.prepare(moved)
            g_z = self.retriever.candidates(rest + [Quad(*tr, t + 1) for tr in moved])
            nbrs = {tr.target if tr.source == vocab.agent else tr.source
                    for tr in moved if tr.relation in vocab.graph_relations}
            dist_z = graph.distances(nbrs)
            value = 0.0
            for e in uncertain:
                draw = self.retriever.sample(g_z, [e.query], keys[e.query])
                d_z = mean_distance(draw, dist_z, vocab, self._weights(draw, e.query))
                value += exploration_term(e.entropy, base[e.query], d_z, self.config.explore_clip)
            out.append(value)
        return out

    def _weights(self, draw: Sequence[Quad], query: int) -> list[float]:
        scores = self.retriever.scores(draw, [query]) / self.retriever.temperature
        return list(np.exp(scores - scores.max())) if len(draw) else []
