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
from exrap_drive.core.planner import (
    MemoryGraph,
    agent_neighbours,
    choose,
    exploration_term,
    mean_distance,
    reach_exploration,
)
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

    EXPLORE_MODES = ("value", "find", "staleness", "prompt", "none")

    def __init__(self, reasoner: Reasoner, encoder: TextEncoder, demos: DemoIndex | None,
                 config: ExrapConfig | None = None, name: str = "exrap", explore: str = "value",
                 aggregate: str = "nearest", avoid_failed: bool = False, stateless: bool = False,
                 carry_estimate: bool = True):
        """Args beyond the paper's hyperparameters select the variants of the registry:
        explore: "value" (v_R, eq. 11), "find" (with E_t empty, head for the subject of the
            most uncertain query), "staleness" (with E_t empty, for the subject observed the
            longest ago), "prompt" (the reasoner's answer to "explore": head where memory is
            stalest), "none".
        aggregate: how v_T combines E_t ("nearest" task or "sum" over all).
        avoid_failed: after a failed skill, do not choose it again at once (LLM-Planner).
        stateless: no estimate carries from one step to the next, and the tasks of the plan
            under way count as certain (LLM-Planner sees the current observation only).
        carry_estimate: False: the query evaluator's P(q|G_t-1) does not carry from one step
            to the next (every step starts from the prior 1/2); exrap-ma-strict.
        """
        if explore not in self.EXPLORE_MODES:
            raise ValueError(f"explore must be one of {self.EXPLORE_MODES}")
        self.name = name
        self.explore = explore
        self.aggregate = aggregate
        self.avoid_failed = avoid_failed
        self.stateless = stateless
        self.carry_estimate = carry_estimate and not stateless
        self._last_skill: str | None = None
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
                                        cfg.temporal_consistency, cfg.entropy_margin, episode.seed,
                                        carry=self.carry_estimate)
        self.memory = TEKG(self.vocab, episode.static)
        self.retriever.prepare(list(self.memory.current))
        self.retriever.fix_prefix(self.memory.static_quads())
        # A world whose belief reads no static fact gets G_t without them (see WorldModel).
        self._belief_reads_static = getattr(self.world, "belief_reads_static", True)
        # A finite triple vocabulary (roads): its vectors are cached now, once per process;
        # triple ids are still given out as triples appear, so the draws are those of a
        # lazy start, bit for bit.
        vocabulary = getattr(self.world, "triple_vocabulary", None)
        warm = getattr(self.encoder, "warm", None)
        if vocabulary is not None and warm is not None:
            warm([tr.text() for tr in vocabulary()])
        self.subjects = {q.fact.subject for q in queries}
        self.rng = np.random.default_rng([episode.seed, 7])
        self.last_skill_args: set[str] = set()
        self._plan: set[int] = set()  # the tasks a stateless planner has started

    def act(self, step: StepInput) -> Decision:
        cfg = self.config
        t = step.t
        t0 = time.perf_counter()
        if not cfg.memory:  # exrap-ma-*: the current observation and the static facts only
            # A memory rebuilt every step has seen nothing before this step, so it reports no
            # change and no exposure: the reasoner's change rate stays at its prior (embedded:
            # 0.025 per step; exrap estimates 0.021-0.027 on roads). Deliberate: counting
            # changes needs what was seen before, which is the memory this ablation removes.
            self.memory = TEKG(self.vocab, self.episode.static)
        hist_prev = self.memory.history_quads()
        report = self.memory.update(step.observation, t, step.covers)
        changes = len((report.changes & self.subjects) - self.last_skill_args)
        exposure = sum(v for e, v in report.exposure.items() if e in self.subjects)
        self.reasoner.observe(changes, exposure)
        hist_now = self.memory.history_quads()
        t1 = time.perf_counter()

        evals = self.evaluator.evaluate(t, hist_prev, hist_now)
        active = active_executions(evals, cfg.theta)
        t2 = time.perf_counter()

        skills = step.admissible
        current = self.memory.quads()
        g_t = self.memory.current if self._belief_reads_static else self.memory.observed
        belief = self.world.belief(g_t)
        if self.stateless:
            active = self._keep_plan(active, evals, belief)
        n_q = len(self.interpretation.queries)
        executions = tuple(self.interpretation.executions[i] for i in active)
        retrieved: tuple[Quad, ...] = ()
        if executions:
            retrieved = self.retriever.sample(current, [n_q + i for i in active], (self.episode.seed, t, EXPLOIT_KEY))
        demos = self.demos.retrieve(step.observation, cfg.demonstrations) if self.demos else ()
        others = tuple(e for e in self.interpretation.executions if e.index not in set(active))
        v_t = self.reasoner.skill_values(SkillRequest(t, executions, retrieved, demos, skills,
                                                      belief, self.world, others, self.aggregate,
                                                      self._confidence(evals, active)))
        t3 = time.perf_counter()

        if self.explore == "value" and cfg.exploration:
            if cfg.explore_form == "reach" and hasattr(self.world, "observation_cost"):
                v_r = self._reach(evals, belief, skills)
            else:
                v_r = self._exploration(t, evals, current, belief, skills)
        elif self.explore in ("find", "staleness") and not active:
            v_r = self._find(t, evals, current, belief, skills)
        elif self.explore == "prompt":
            v_r = self._stalest_place(t, current, belief, skills)
        else:
            v_r = [0.0] * len(skills)
        t4 = time.perf_counter()

        totals = [self.w_t * a + cfg.w_r * b for a, b in zip(v_t, v_r)]
        if self.avoid_failed and not step.last_success and self._last_skill in skills and len(skills) > 1:
            totals[skills.index(self._last_skill)] = float("-inf")  # replan around the failure
        idx = choose(totals, self.rng)
        skill = skills[idx]
        self._last_skill = skill
        # What the agent's own skill changes is no evidence of a changing world (a delivery
        # serves a call far away; a switch flips a TV): the world model names it.
        affected = getattr(self.world, "affected", None)
        self.last_skill_args = set(affected(belief, skill)) if affected else set(skill.split()[1:])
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
            nbrs = agent_neighbours(moved, vocab)
            dist_z = graph.distances(nbrs)
            value = 0.0
            for e in uncertain:
                draw = self.retriever.sample(g_z, [e.query], keys[e.query])
                d_z = mean_distance(draw, dist_z, vocab, self._weights(draw, e.query))
                value += exploration_term(e.entropy, base[e.query], d_z, self.config.explore_clip)
            out.append(value)
        return out

    def _confidence(self, evals: Sequence[QueryEvaluation], active: list[int]) -> tuple[float, ...]:
        """P(q|G_t) of each execution of E_t, for v_T. A stateless planner's plan is its memory:
        the tasks it keeps count as certain (it sees only the current observation, so a task
        it started out of view would otherwise weigh nothing)."""
        if self.stateless:
            return ()
        return tuple(evals[i].p for i in active)

    def _keep_plan(self, active: list[int], evals: Sequence[QueryEvaluation], belief: Any) -> list[int]:
        """A step-wise planner that sees only the current observation still keeps the plan it
        started (LLM-Planner replans on failure, not at every step): a task joins the plan when
        its condition is seen to hold and leaves it when its goal is done or the condition is
        seen not to hold."""
        theta = self.config.theta
        for i in list(self._plan):
            goal = self.interpretation.executions[i].goal
            done = all(self.world.cost_to_go(belief, f) == 0.0 for f in goal)
            if done or evals[i].p < 1.0 - theta - 0.25:  # seen false: P well below 1/2
                self._plan.discard(i)
        self._plan.update(active)
        return sorted(self._plan)

    def _reach(self, evals: Sequence[QueryEvaluation], belief: Any, skills: Sequence[str]) -> list[float]:
        """v_R in its default form (planner.reach_exploration): each uncertain query's entropy,
        discounted by the skills until its subject comes into view.

        Departure from the paper: d is measured from the agent to where the query's subject
        can be observed (the world model's observation_cost: on roads, the edges a building's
        call is seen from; in the household, the room believed to hold the subject), one query
        at a time, instead of the mean TEKG hop distance to quadruples retrieved for it. The
        literal form gave credit for approaching quadruples of other buildings that the
        retriever surfaced and none for the move that brings a call into view; it stays as
        explore_form = "eq11" (agent exrap-eq11).
        """
        cfg = self.config
        targets: dict[str, float] = {}
        for e in evals:
            if e.entropy > 1e-6:
                subj = self.interpretation.queries[e.query].fact.subject
                targets[subj] = targets.get(subj, 0.0) + e.entropy
        return reach_exploration(self.world, belief, skills, targets, cfg.explore_gamma,
                                 cfg.explore_depth, self.episode.skills)

    def _weights(self, draw: Sequence[Quad], query: int) -> list[float]:
        scores = self.retriever.scores(draw, [query]) / self.retriever.temperature
        return list(np.exp(scores - scores.max())) if len(draw) else []

    # -- exploration variants (ablations and heuristics) ------------------------------------
    def _moves(self, current: list[Quad], belief: Any, skills: Sequence[str]):
        """The memory graph, the agent's distances now, and after each skill (G^z_t)."""
        vocab = self.vocab
        graph = MemoryGraph((q.triple for q in current), vocab)
        now = graph.distances(graph.agent_neighbours)
        after = []
        for z in skills:
            moved = self.world.agent_triples(self.world.predict(belief, z))
            nbrs = agent_neighbours(moved, vocab)
            after.append((nbrs, graph.distances(nbrs)))
        return graph, now, after

    def _find(self, t: int, evals: Sequence[QueryEvaluation], current: list[Quad], belief: Any,
              skills: Sequence[str]) -> list[float]:
        """Hop progress toward one query's subject: the most uncertain ("find {query}",
        exrap-exp) or the one observed the longest ago (max-staleness-first)."""
        queries = self.interpretation.queries
        if self.explore == "find":
            target = max(evals, key=lambda e: (e.entropy, -e.query)).query
        else:
            seen = self._last_seen(current)
            target = min(range(len(queries)), key=lambda i: (seen.get(queries[i].fact.subject, 0), i))
        subject = queries[target].fact.subject
        _, now, after = self._moves(current, belief, skills)
        if subject not in now:
            return [0.0] * len(skills)
        return [float(now[subject] - d.get(subject, now[subject])) for _, d in after]

    def _stalest_place(self, t: int, current: list[Quad], belief: Any, skills: Sequence[str]) -> list[float]:
        """exrap-llm's "explore", answered here by the agent whatever its reasoner (no reasoner
        is asked: an hf or openai reasoner explores exactly as the embedded one): go where the
        memory is stalest, the share of the episode since the agent was last at the place a
        skill leads to (1 for a place never visited)."""
        visited = self._visits()
        graph, _, after = self._moves(current, belief, skills)
        out = []
        for nbrs, _d in after:
            fresh = nbrs - graph.agent_neighbours
            out.append(sum((t - visited.get(n, 0)) / max(t, 1) for n in fresh) / len(fresh) if fresh else 0.0)
        return out

    def _visits(self) -> dict[str, int]:
        """Place -> the last step the agent was there (from the history: its own quadruples)."""
        agent, seen = self.vocab.agent, {}
        for tr, when in self.memory.history.items():
            if tr.source == agent and tr.relation in self.vocab.graph_relations and when > seen.get(tr.target, -1):
                seen[tr.target] = when
        return seen

    def _last_seen(self, current: list[Quad]) -> dict[str, int]:
        seen: dict[str, int] = {}
        agent = self.vocab.agent
        for q in current:
            if q.source == agent or q.target == agent:
                continue
            for e in (q.source, q.target):
                if q.t > seen.get(e, -1):
                    seen[e] = q.t
        return seen
