"""Exploration value v_R (eq. 11), graph distances in the TEKG, and the choice of eq. 12."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from exrap_drive.core.types import Quad, Triple, Vocabulary


def agent_neighbours(triples: Iterable[Triple], vocab: Vocabulary) -> set[str]:
    """The entities the agent's graph-relation triples link it to (its room, edge, load)."""
    agent = vocab.agent
    return {tr.target if tr.source == agent else tr.source for tr in triples
            if tr.relation in vocab.graph_relations and agent in (tr.source, tr.target)}


class MemoryGraph:
    """The TEKG as a graph over entities, for the distance d of eq. 11.

    Relations are followed both ways, except the vocabulary's directed relations (roads).

    Edges are the quadruples whose relation is a graph relation (location, topology);
    state quadruples ("tv is off") hang off their source entity, so state values do not
    become shortcuts between every object that is "off". The agent's edges are kept apart,
    so G^z_t (the agent moved as skill z would move it) costs one multi-source BFS.
    """

    def __init__(self, triples: Iterable[Triple], vocab: Vocabulary):
        self.vocab = vocab
        self.adj: dict[str, set[str]] = {}
        agent = vocab.agent
        self.agent_neighbours: set[str] = set()
        for tr in triples:
            if tr.relation not in vocab.graph_relations:
                continue
            if tr.source == agent or tr.target == agent:
                other = tr.target if tr.source == agent else tr.source
                self.agent_neighbours.add(other)
                continue
            self.adj.setdefault(tr.source, set()).add(tr.target)
            if tr.relation not in vocab.directed_relations:
                self.adj.setdefault(tr.target, set()).add(tr.source)
        self._cache: dict[frozenset[str], dict[str, int]] = {}

    def distances(self, neighbours: Iterable[str]) -> dict[str, int]:
        """Hop distance from the agent, given the agent's neighbours, to every entity."""
        key = frozenset(neighbours)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        dist = {self.vocab.agent: 0}
        queue = deque()
        for n in sorted(key):
            if n not in dist:
                dist[n] = 1
                queue.append(n)
        while queue:
            u = queue.popleft()
            du = dist[u] + 1
            for v in self.adj.get(u, ()):
                if v not in dist:
                    dist[v] = du
                    queue.append(v)
        self._cache[key] = dist
        return dist


def mean_distance(quads: Sequence[Quad], dist: dict[str, int], vocab: Vocabulary,
                  weights: Sequence[float] | None = None) -> float | None:
    """d of eq. 11: mean distance between the retrieved quadruples and the agent's entity.

    A quadruple's distance is that of the nearer of its entities (its source only, for a state
    quadruple). Quadruples the agent cannot reach in the graph are left out; None if none is
    reachable. With `weights`, the mean is weighted (see ExrapAgent._exploration).
    """
    total, n = 0.0, 0.0
    for i, q in enumerate(quads):
        ends = (q.source,) if q.relation == vocab.state_relation else (q.source, q.target)
        best = min((dist[e] for e in ends if e in dist), default=None)
        if best is not None:
            w = 1.0 if weights is None else float(weights[i])
            total += w * best
            n += w
    return total / n if n > 0 else None


def exploration_term(h: float, d_now: float | None, d_after: float | None,
                     clip: bool = True) -> float:
    """One query's term of eq. 11: H(P(q|G_t)) (1 - d(Phi_R(G^z_t,q)) / d(Phi_R(G_t,q))).

    Departure from the paper (clip=True): a negative term is clipped to 0, so moving away
    from one query's region is not penalised. Unclipped, the ratio punishes a step away
    (1 - 2.5/1.5 = -0.67) more than it rewards a step closer (1 - 0.5/1.5 = +0.33): from a
    room between the regions of two queries every move scores below standing still, and the
    agent stands still for the rest of the episode (seen in the household before this change).
    ExrapConfig.explore_clip chooses; the drive scenario uses the unclipped paper form.
    """
    if d_now is None or d_after is None or d_now <= 0:
        return 0.0
    term = h * (1.0 - d_after / d_now)
    return max(term, 0.0) if clip else term


# The lookahead tries the whole skill table at each level: cheap on roads (three turns), but a
# household has dozens of walk/grab skills per state, so beyond this many skills depth is 1.
MAX_LOOKAHEAD_SKILLS = 8


def reach_exploration(world: Any, belief: Any, skills: Sequence[str], targets: Mapping[str, float],
                      gamma: float, depth: int = 1, table: Sequence[str] | None = None) -> list[float]:
    """v_R over observability (this project's default form of eq. 10-11).

    v_R(z) = V(s_z) - sum_q H_q gamma^c(s, q), with V(s) = sum_q H_q gamma^c(s, q) at depth 1:
    each uncertain query q (H_q = H(P(q|G_t)) [bits], summed per subject in `targets`) is worth
    its entropy, discounted by c(s, q), the skills from state s until q's subject is in view
    (`world.observation_cost`; 0 when it is in view now). So z scores the information it
    brings nearer, weighed by how soon it gets it: eq. 11's "1 - d(G^z_t)/d(G_t)" becomes
    "gamma^d(G^z_t) - gamma^d(G_t)", with d measured to where the query can be observed.

    With depth > 1, V looks further along a short tour: V(s) = sum of the entropies of the
    subjects seen in s, plus gamma times the best V over the next skills, with the seen
    subjects removed (their entropy resets when they come into view); at the horizon the
    remaining subjects count with their discounted reach. Depth 1 is the one-step form.
    Subjects the world cannot locate (cost None) are left out. `skills` are the admissible
    skills now; `table` the whole skill table tried further along (a skill the world model
    cannot apply leaves the state as it is and is passed over).
    """
    table = tuple(skills) if table is None else tuple(table)
    if len(table) > MAX_LOOKAHEAD_SKILLS:
        depth = 1

    def cost(state: Any, subject: str) -> float | None:
        return world.observation_cost(state, subject)

    def potential(state: Any, remaining: Mapping[str, float]) -> float:
        total = 0.0
        for subj, h in remaining.items():
            c = cost(state, subj)
            if c is not None:
                total += h * gamma ** c
        return total

    def value(state: Any, remaining: Mapping[str, float], left: int) -> float:
        if left <= 1 or not remaining:
            return potential(state, remaining)
        seen = {subj for subj in remaining if cost(state, subj) == 0}
        gain = sum(remaining[subj] for subj in seen)
        rest = {subj: h for subj, h in remaining.items() if subj not in seen}
        if not rest:
            return gain
        here = tuple(world.agent_triples(state))
        best = None
        for z in table:
            nxt = world.predict(state, z)
            if tuple(world.agent_triples(nxt)) != here:  # skills that change nothing are passed over
                v = value(nxt, rest, left - 1)
                best = v if best is None else max(best, v)
        return gain + gamma * (potential(state, rest) if best is None else best)

    targets = {s: h for s, h in targets.items() if h > 0 and cost(belief, s) is not None}
    if not targets:
        return [0.0] * len(skills)
    now = potential(belief, targets)
    return [value(world.predict(belief, z), targets, depth) - now for z in skills]


def choose(totals: Sequence[float], rng: np.random.Generator) -> int:
    """eq. 12: argmax of the integrated value, ties broken by the seeded generator."""
    if len(totals) == 0:
        raise ValueError("no admissible skill to choose from (the environment must offer one)")
    arr = np.asarray(totals, dtype=np.float64)
    best = np.flatnonzero(arr >= arr.max() - 1e-9)
    return int(best[0] if len(best) == 1 else rng.choice(best))
