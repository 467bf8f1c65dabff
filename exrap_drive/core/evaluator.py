"""The memory-augmented query evaluator Phi_M with temporal consistency (eq. 5-8)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from exrap_drive.core.entropy import entropy, project_to_entropy
from exrap_drive.core.protocols import Reasoner, ResponseRequest
from exrap_drive.core.retrieval import Candidates, Retriever
from exrap_drive.core.types import Quad, Query


@dataclass(frozen=True)
class QueryEvaluation:
    """What Phi_M found for one query at one step (recorded per step)."""

    query: int
    text: str
    p: float  # P(q | G_t)
    entropy: float  # H(P(q | G_t)) [bits]
    prior: float  # R(q | G_t-1), eq. 7
    kept: int  # samples that met eq. 6
    samples: int
    projected: bool  # no sample met eq. 6: R is the projected previous estimate
    refined: bool  # the retrieval from G_1:t differed, so Phi_LLM answered again (eq. 5)
    retrieved: tuple[Quad, ...]


class QueryEvaluator:
    """Evaluates every query once per step, keeping P(q|G_t-1) between steps.

    Args:
        retriever: Phi_R; directive i is query i's text.
        reasoner: answers Phi_LLM.
        samples: retrievals drawn from G_1:t-1 for the prior R (table 10: 10).
        temporal_consistency: False gives exrap-tc: one retrieval from G_1:t, no entropy
            constraint and no decay.
        entropy_margin: bits by which the fallback projection raises H above H(P(q|G_t-1)).
        seed: the episode seed; retrieval keys are (seed, t, query, sample).
        carry: keep P(q|G_t-1) from step to step (False: every step starts from `prior`, for
            agents that see the current observation only, such as LLM-Planner).
    """

    def __init__(self, queries: Sequence[Query], retriever: Retriever, reasoner: Reasoner,
                 samples: int = 10, temporal_consistency: bool = True,
                 entropy_margin: float = 1e-3, seed: int = 0, prior: float = 0.5,
                 carry: bool = True):
        self.queries = list(queries)
        self.retriever = retriever
        self.reasoner = reasoner
        self.samples = samples
        self.temporal_consistency = temporal_consistency
        self.entropy_margin = entropy_margin
        self.seed = seed
        self.prior = prior
        self.carry = carry
        self.previous = [prior] * len(self.queries)

    def evaluate(self, t: int, history_prev: Sequence[Quad],
                 history_now: Sequence[Quad]) -> list[QueryEvaluation]:
        """P(q|G_t) for every query, given G_1:t-1 and G_1:t as quadruples."""
        if not self.carry:
            self.previous = [self.prior] * len(self.queries)
        history_now = self.retriever.candidates(history_now)
        if not self.temporal_consistency:
            return self._evaluate_plain(t, history_now)
        last, self._last = getattr(self, "_last", None), history_now
        if last is not None and not isinstance(history_prev, Candidates) and last.quads == list(history_prev):
            history_prev = last  # G_1:t-1 is the G_1:t of the previous step: reuse its scores
        else:
            history_prev = self.retriever.candidates(history_prev)
        reqs: list[ResponseRequest] = []
        draws: list[list[tuple[Quad, ...]]] = []
        for q in self.queries:
            prev = self.previous[q.index]
            ds = [self.retriever.sample(history_prev, [q.index], (self.seed, t, q.index, s))
                  for s in range(self.samples)]
            draws.append(ds)
            reqs.extend(ResponseRequest(q, t, d, prev) for d in ds)
        answers = self.reasoner.respond(reqs)
        priors: list[tuple[float, int, bool]] = []
        second: list[ResponseRequest] = []
        now_draws: list[tuple[Quad, ...]] = []
        for qi, q in enumerate(self.queries):
            prev = self.previous[q.index]
            h_prev = entropy(prev)
            rs = answers[qi * self.samples:(qi + 1) * self.samples]
            kept = [r for r in rs if entropy(r) > h_prev]  # eq. 6
            if kept:
                prior, projected = sum(kept) / len(kept), False  # eq. 7
            else:
                prior, projected = project_to_entropy(prev, h_prev + self.entropy_margin), True
            priors.append((prior, len(kept), projected))
            now = self.retriever.sample(history_now, [q.index], (self.seed, t, q.index, 0))
            now_draws.append(now)
            if set(now) != set(draws[qi][0]):
                second.append(ResponseRequest(q, t, now, prior))
        refined_answers = iter(self.reasoner.respond(second)) if second else iter(())
        out = []
        for qi, q in enumerate(self.queries):
            prior, kept, projected = priors[qi]
            refined = set(now_draws[qi]) != set(draws[qi][0])
            p = next(refined_answers) if refined else prior  # eq. 5
            self.previous[q.index] = p
            out.append(QueryEvaluation(q.index, q.text, p, entropy(p), prior, kept, self.samples,
                                       projected, refined, now_draws[qi]))
        return out

    def _evaluate_plain(self, t: int, history_now: Sequence[Quad]) -> list[QueryEvaluation]:
        reqs = []
        draws = []
        for q in self.queries:
            d = self.retriever.sample(history_now, [q.index], (self.seed, t, q.index, 0))
            draws.append(d)
            reqs.append(ResponseRequest(q, t, d, self.previous[q.index], decay=False))
        answers = self.reasoner.respond(reqs)
        out = []
        for q, d, p in zip(self.queries, draws, answers):
            self.previous[q.index] = p
            out.append(QueryEvaluation(q.index, q.text, p, entropy(p), p, 1, 1, False, True, d))
        return out


def active_executions(evals: Sequence[QueryEvaluation], theta: float) -> list[int]:
    """E_t (eq. 8): the indices of executions whose query has P > theta."""
    return [e.query for e in evals if e.p > theta]
