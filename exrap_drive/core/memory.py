"""The temporal embodied knowledge graph (TEKG) and its update mu (eq. 3, appendix C)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from exrap_drive.core.types import Quad, Triple, Vocabulary

NOT = "not "  # prefix of an absence relation in the history: ("apple", "not on", "desk")


def contradicts(old: Triple, new: Triple, vocab: Vocabulary) -> bool:
    """The paper's c(tau, tau'): 1 when the older quadruple must go (appendix C).

    Rules: agent-related quadruples keep only the latest; opposite states of one object
    (values of one exclusive group) contradict; one object in two places contradicts.
    A repeated observation of the same triple is not a contradiction; `TEKG.update`
    refreshes its timestamp instead.
    """
    if old == new:
        return False
    agent = vocab.agent
    if (old.source == agent or old.target == agent) and (new.source == agent or new.target == agent):
        return True
    if old.relation == vocab.state_relation and new.relation == vocab.state_relation:
        if old.source != new.source:
            return False
        group = vocab.group_of(old.target)
        return group is not None and new.target in group
    located_old = vocab.located(old)
    return located_old is not None and located_old == vocab.located(new)


@dataclass
class UpdateReport:
    """What one update did, for statistics and the agent's change-rate estimate.

    Attributes:
        dropped: quadruples removed from G_t (by contradiction or by a covered place).
        changes: entities whose observed state or place differs from what memory held.
        exposure: for each re-observed entity, the steps since it was last observed.
        absences: (entity, relation, place) triples memory held but the observation shows
            gone; the history keeps them as ("x", "not on", "desk") so the query evaluator
            knows the object left, not only where it was.
    """

    dropped: list[Quad] = field(default_factory=list)
    changes: set[str] = field(default_factory=set)
    exposure: dict[str, int] = field(default_factory=dict)
    absences: list[Triple] = field(default_factory=list)


class TEKG:
    """Memory of quadruples with the current view G_t and the history G_1:t.

    G_t maps each triple to the step it was last observed; it is contradiction-free.
    G_1:t keeps every triple ever observed with the latest step it was observed: the history
    is indexed by distinct triple, so its size is bounded by the vocabulary and a decision
    costs the same at step 1,000 as at step 10 (the query evaluator still sees that the TV was
    on at 9 and off at 27, as two triples with their times).

    Static facts (map topology, fixed furniture) are known a priori, enter at t = 0 and are
    never dropped.
    """

    def __init__(self, vocab: Vocabulary, static: Iterable[Triple] = ()):
        self.vocab = vocab
        ordered = list(dict.fromkeys(static))  # keep the given order: it fixes triple ids
        self.static: frozenset[Triple] = frozenset(ordered)
        self.current: dict[Triple, int] = {tr: 0 for tr in ordered}
        self.history: dict[Triple, int] = dict(self.current)
        # G_t without the static facts (same order, same steps), for world models whose belief
        # reads none of them (roads: a map of thousands of leads_to facts).
        self.observed: dict[Triple, int] = {}
        # G_1:t as quadruples in the history's order, kept up to date as it changes (rebuilding
        # one Quad per remembered triple every step grew with the map's static facts).
        # The static quadruples are one set of objects, at the front of both views: a retriever
        # given them (Retriever.fix_prefix) recognises that prefix (identical objects compare in
        # a pointer each) and skips their id lookups.
        self._static_quads: list[Quad] = [Quad(*tr, 0) for tr in ordered]
        self._history_quads: list[Quad] = list(self._static_quads)
        self._history_pos: dict[Triple, int] = {tr: i for i, tr in enumerate(ordered)}
        # G_t as quadruples, in G_t's order
        self._current_quads: dict[Triple, Quad] = dict(zip(ordered, self._static_quads))
        self._entity_seen: dict[str, int] = {}
        self._by_source: dict[str, set[Triple]] = {}
        self._by_located: dict[str, set[Triple]] = {}
        self._by_place: dict[str, set[Triple]] = {}
        self._agent: set[Triple] = set()
        for tr in self.current:
            self._index(tr)
        self.t = 0

    # -- views -----------------------------------------------------------------------------
    def quads(self) -> list[Quad]:
        """G_t as quadruples."""
        return list(self._current_quads.values())

    def history_quads(self) -> list[Quad]:
        """G_1:t as quadruples (one per distinct triple, its latest observation)."""
        return list(self._history_quads)

    def static_quads(self) -> list[Quad]:
        """The static facts as quadruples (t = 0): the front of both views until one of them
        is observed again."""
        return list(self._static_quads)

    def agent_triples(self) -> list[Triple]:
        return sorted(self._agent)

    def __len__(self) -> int:
        return len(self.current)

    # -- update mu -------------------------------------------------------------------------
    def update(self, observation: Iterable[Triple], t: int, covers: Iterable[str] = ()) -> UpdateReport:
        """mu(G_t, o_t+1) (eq. 3): drop what the observation contradicts, add the observation.

        Args:
            observation: the triples observed at step t.
            t: the skill step of the observation.
            covers: places the observation shows completely (the agent's room, the edges in
                view). A remembered object placed there but absent from the observation has
                left: its quadruple is dropped. The paper's VirtualHome graph gave this for
                free; without it a stale location would never be corrected.
        """
        obs = list(dict.fromkeys(observation))
        report = UpdateReport()
        vocab = self.vocab
        observed_entities: set[str] = set()
        located_now: set[str] = set()
        for new in obs:
            observed_entities.add(new.source)
            loc = vocab.located(new)
            if loc is not None:
                located_now.add(loc)
        # Sets are walked in sorted order: the order of drops and absences reaches the
        # history's order, hence the retriever's triple ids (and so every seeded draw).
        for new in obs:
            for old in sorted(self._candidates(new)):
                if old in self.static or not contradicts(old, new, vocab):
                    continue
                self._drop(old, report)
                if old.source != vocab.agent and old.target != vocab.agent:
                    report.changes.add(vocab.located(old) or old.source)
        covered = sorted(set(covers))
        if covered:
            for place in covered:
                for old in sorted(self._placed_at(place)):
                    loc = vocab.located(old)
                    if old in self.static or loc in located_now or loc == vocab.agent:
                        continue
                    self._drop(old, report)
                    report.changes.add(loc)
                    report.absences.append(Triple(old.source, NOT + old.relation, old.target))
        for entity in observed_entities | report.changes:
            seen = self._entity_seen.get(entity)
            if seen is not None and t > seen:
                report.exposure[entity] = t - seen
            self._entity_seen[entity] = t
        for new in obs:
            if new not in self.current:
                self._index(new)
            self.current[new] = t
            if new not in self.static:
                self.observed[new] = t
            self._current_quads[new] = Quad(*new, t)
            self._remember(new, t)
        for gone in report.absences:
            self._remember(gone, t)
        self.t = t
        return report

    def _remember(self, tr: Triple, t: int) -> None:
        """history[tr] = t, and the same in the quadruple view (a dict keeps a key's place)."""
        self.history[tr] = t
        pos = self._history_pos.get(tr)
        if pos is None:
            self._history_pos[tr] = len(self._history_quads)
            self._history_quads.append(Quad(*tr, t))
        elif self._history_quads[pos].t != t:
            self._history_quads[pos] = Quad(*tr, t)

    def _candidates(self, new: Triple) -> set[Triple]:
        out = set(self._by_source.get(new.source, ()))
        loc = self.vocab.located(new)
        if loc is not None:
            out |= self._by_located.get(loc, set())
        if new.source == self.vocab.agent or new.target == self.vocab.agent:
            out |= self._agent
        return out

    def _placed_at(self, place: str) -> set[Triple]:
        return self._by_place.get(place, set())

    def _place(self, tr: Triple) -> str | None:
        side = self.vocab.location_relations.get(tr.relation)
        if side == "source":
            return tr.target
        if side == "target":
            return tr.source
        return None

    def _index(self, tr: Triple) -> None:
        self._by_source.setdefault(tr.source, set()).add(tr)
        loc = self.vocab.located(tr)
        if loc is not None:
            self._by_located.setdefault(loc, set()).add(tr)
            self._by_place.setdefault(self._place(tr), set()).add(tr)
        if tr.source == self.vocab.agent or tr.target == self.vocab.agent:
            self._agent.add(tr)

    def _drop(self, tr: Triple, report: UpdateReport) -> None:
        t = self.current.pop(tr, None)
        self._current_quads.pop(tr, None)
        self.observed.pop(tr, None)
        if t is None:
            return
        report.dropped.append(Quad(*tr, t))
        self._by_source[tr.source].discard(tr)
        loc = self.vocab.located(tr)
        if loc is not None:
            self._by_located[loc].discard(tr)
            self._by_place[self._place(tr)].discard(tr)
        self._agent.discard(tr)
