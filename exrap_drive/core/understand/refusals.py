"""Stage 6, refusals and suggestions: what the interpreter says when it will not read a sentence.

A refusal names the part that failed (instruction, condition, action, goal, object) and why,
and shows the closest readings ("did you mean"): the (condition, goal) pairs the vocabulary
allows for the things the sentence mentions, ranked by the encoder against the sentence.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from exrap_drive.core import lexicon as lx
from exrap_drive.core.types import Fact
from exrap_drive.core.understand.words import REF, Unit, World
from exrap_drive.errors import GroundingError


class Refusal(GroundingError):
    """An instruction the interpreter will not turn into a task, with the closest readings."""

    def __init__(self, instruction: str, part: str, detail: str,
                 suggestions: Sequence[tuple[Fact, tuple[Fact, ...]]] = ()):
        self.detail = detail
        self.suggestions = list(suggestions)
        if self.suggestions:
            shown = "; ".join(f"{c.text()} -> {' and '.join(g.text() for g in goal)}"
                              for c, goal in self.suggestions)
            detail = f"{detail}; did you mean: {shown}"
        super().__init__(instruction, part, detail)


class Refuse(Exception):
    """Raised inside the stages: the part that failed and why; the interpreter turns it into a
    Refusal with suggestions."""

    def __init__(self, part: str, detail: str):
        super().__init__(detail)
        self.part, self.detail = part, detail



RANKED = 12  # candidates, by word overlap with the sentence, that the encoder ranks (24 gave the same
#              suggestions for all 334 refusals of the sentence sets; 8 changed 10 of them)


class Suggestions:
    """The closest readings of a refused sentence, and canonical sentences for tasks."""

    def __init__(self, world: World, similarity, constraints):
        self.world, self.sim, self.constraints = world, similarity, constraints

    def suggest(self, instruction: str, units: list[Unit] | None = None, k: int = 3
                ) -> list[tuple[Fact, tuple[Fact, ...]]]:
        """The readings the vocabulary allows for what the sentence mentions, closest first."""
        v = self.world.vocab
        units = self.world.mentions(instruction) if units is None else units
        ents: list[str] = []
        for x in units:
            goods = x.kind == "cargo" and x.owner not in (None, REF)
            e = x.ent if x.kind == "ent" else (v.cargo_of.get(x.owner) if goods else None)
            if e and e not in ents:
                ents.append(e)
        if not ents:
            return []
        places = [e for e in ents if e in self.world.places]
        cands: list[tuple[Fact, tuple[Fact, ...]]] = []
        if self.world.delivery:
            owner_of = self.world.owner_of
            senders = [e for e in ents if e in v.cargo_of] + [owner_of[e] for e in ents if e in owner_of]
            senders = list(dict.fromkeys(senders))
            dests = places if len(places) > 1 else sorted(self.world.places)
            call = next(iter(self.world.call_values), None)
            for s in senders:
                for d in dests:
                    if d == s:
                        continue
                    g = Fact(v.cargo_of[s], v.place_relation[d], d)
                    if call is not None:
                        cands.append((Fact(s, v.state_relation, call), (g,)))
        else:
            goals = []
            for e in ents:
                for val in sorted(self.world.settable.get(e, ())):
                    goals.append(Fact(e, v.state_relation, val))
                if e in self.world.movables:
                    for p in places + ([v.home_of[e][1]] if e in v.home_of else []):
                        if p != e:
                            goals.append(Fact(e, v.place_relation[p], p))
            goals = list(dict.fromkeys(goals))
            for g in goals:
                cands.append((self.constraints.default_condition(g), (g,)))
                for e in ents:
                    for val in sorted(self.world.states.get(e, ())):
                        c = Fact(e, v.state_relation, val)
                        if c != g and c != self.constraints.default_condition(g) and e != g.subject:
                            cands.append((c, (g,)))
        if not cands:
            return []
        cands = list(dict.fromkeys(cands))
        words = {lx.norm(w) for w in lx.words(instruction)}

        def overlap(c):
            cond, goal = c
            return len(words & {lx.norm(w) for w in lx.words(self.say(cond, goal))})

        cands.sort(key=overlap, reverse=True)
        cands = cands[:RANKED]
        vecs = None
        try:
            vecs = self.sim.rank([instruction] + [self.say(c, g) for c, g in cands])
        except Exception:  # noqa: BLE001 (suggestions are a courtesy; never fail a refusal)
            vecs = None
        if vecs is not None:
            sims = vecs[1:] @ vecs[0]
            order = list(np.argsort(-sims, kind="stable"))
            cands = [cands[i] for i in order]
        return cands[:k]

    def say(self, cond: Fact, goal: tuple[Fact, ...]) -> str:
        """A canonical English sentence for a task (for ranking and showing suggestions)."""
        return f"If {self._say(cond, False)}, {' and '.join(self._say(g, True) for g in goal)}."

    def _name(self, e: str) -> str:
        owner = self.world.owner_of.get(e)
        if owner is not None:
            return f"the goods of {self._name(owner)}"
        d = self.world.vocab.descriptions.get(e, "")
        return d if d.startswith("the ") else f"the {e}"

    def _say(self, f: Fact, goal: bool) -> str:
        s = self._name(f.subject)
        if f.relation == self.world.vocab.state_relation:
            if not goal:
                return f"{s} is {'not ' if f.negated else ''}{f.value}"
            verb = {"on": f"turn {s} on", "off": f"turn {s} off", "open": f"open {s}", "closed": f"close {s}"}
            return verb.get(f.value, f"make {s} {f.value}")
        place = self._name(f.value)
        if not goal:
            return f"{s} is {'not ' if f.negated else ''}{f.relation} {place}"
        if f.subject in self.world.owner_of:
            return f"take {s} to {place}"
        return f"put {s} {f.relation} {place}"
