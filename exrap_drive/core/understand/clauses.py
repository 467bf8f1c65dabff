"""Stage 2, clauses: a sentence's units split into clauses, each cut into condition and action.

A sentence splits at ";", "." and at "and" before a new condition ("..., and when the red
building calls, ..."). In each clause a condition marker ("if", "when", "whenever", "once", "in
case", "each time", "as soon as", "should" at the start, "unless", ...) separates the condition
from the action, whichever comes first. A clause without a marker is a standing order ("never
leave the oven on"); "it is good if X" states X as one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from exrap_drive.core import lexicon as lx
from exrap_drive.core.understand.refusals import Refuse
from exrap_drive.core.understand.words import Unit, World, has_content, starts_action, strip_lead


@dataclass
class Clause:
    """One clause, cut: the action's units and, unless it is a standing order, the condition's."""

    action: list[Unit]
    condition: list[Unit] | None = None  # None: a standing order
    negating: bool = False  # the marker negates the condition ("unless")
    flip: bool = False  # a standing order stated as bad ("it is annoying if the TV is on")
    units: list[Unit] = field(default_factory=list)  # the whole clause, as split


class Clauses:
    """Clause splitting and condition markers for one world."""

    def __init__(self, world: World):
        self.world = world

    def cut(self, units: list[Unit]) -> Clause | None:
        """The clause's condition and action; None for a clause with nothing in it."""
        for x in units:
            if x.kind == "modified":
                raise Refuse("object", f"'{x.text}' is not the {x.ent}, and this world has no such thing")
            if x.kind == "noplace":
                raise Refuse("object", f"there is no {x.text}; the {lx.norm(x.text.split()[-1])}s are "
                                       f"{', '.join(sorted(self.world.places))}")
        words = [x.w for x in units if x.kind != "punct"]
        polite = len(words) > 1 and words[0] in ("could", "can", "would", "will") and words[1] == "you"
        u = strip_lead(units)
        if not u:
            return None
        bad = [x.w for x in u if x.kind == "w" and (x.w in lx.DANGER_IN_CONDITION or any(ch.isdigit() for ch in x.w))]
        if bad:
            raise Refuse("instruction", f"the word {bad[0]!r} asks for something a task cannot say")
        if not polite and (units[-1].w == "?" or u[0].w in _QUESTION_STARTS):
            raise Refuse("instruction", "it is a question, not an instruction")
        marks = [(i, m) for i in range(len(u)) if (m := self.marker_at(u, i, i == 0))]
        if not marks:
            return Clause(u, units=units)
        i, m = marks[0]
        negating = m in lx.NEGATING_MARKERS
        if i == 0:
            b, skip = self._boundary(u, len(m))
            cond_u, act_u = u[len(m):b], strip_lead(u[b + skip:])
            later = [(j, mm) for j, mm in marks if j >= b + skip]
            if later:
                raise Refuse("condition", "it states two conditions for one action")
            if not act_u:
                raise Refuse("action", "there is a condition but no action")
        else:
            act_u, cond_u = u[:i], u[i + len(m):]
            later = [(j, mm) for j, mm in marks if j > i]
            if later:
                raise Refuse("condition", "it states two conditions for one action")
            while cond_u and cond_u[-1].kind == "punct":
                cond_u = cond_u[:-1]
            lead = evaluative(act_u)
            if lead is not None:  # "It is good for maintenance if the microwave is always open."
                return Clause(cond_u, flip=lead is False, units=units)
        return Clause(act_u, cond_u, negating, units=units)

    def marker_at(self, units: list[Unit], i: int, clause_start: bool) -> tuple[str, ...] | None:
        for m in lx.COND_MARKERS:
            k = len(m)
            if i + k <= len(units) and all(units[i + j].kind == "w" and units[i + j].w == m[j] for j in range(k)):
                if m in lx.START_ONLY_MARKERS and not clause_start:
                    continue
                if m == ("once",) and i and units[i - 1].w == "at":
                    continue
                return m
        # "on a call from the green building", "with every request from red"
        if clause_start and units[i].w in ("on", "with", "at", "for") and i + 2 < len(units) and \
                units[i + 1].w in ("a", "any", "every", "each") and units[i + 2].n in self.world.call_values:
            return (units[i].w,)
        return None

    def split(self, units: list[Unit]) -> list[list[Unit]]:
        out, cur = [], []
        i = 0
        while i < len(units):
            u = units[i]
            if u.w in lx.CLAUSE_END:
                if u.w == "?":
                    cur.append(u)
                out.append(cur)
                cur = []
                i += 1
                continue
            comma_and = u.w == "," and i + 1 < len(units) and units[i + 1].w in ("and", "also")
            if u.w in ("and", "also", "plus") or comma_and:
                j = i + 1
                while j < len(units) and units[j].w in ("and", "also", ",", "then", "plus"):
                    j += 1
                if cur and j < len(units) and self.marker_at(units, j, True) and self.has_marker(cur):
                    out.append(cur)
                    cur = []
                    i = j
                    continue
                rest = []
                for y in units[j:]:
                    if y.w in lx.CLAUSE_END:
                        break
                    rest.append(y)
                if cur and rest and starts_action(rest) and self.has_marker(rest) and \
                        self.marker_at(cur, 0, True) is None and self.has_marker(cur):
                    out.append(cur)  # "close the fridge when it is open and open the closet when ..."
                    cur = []
                    i = j
                    continue
            cur.append(u)
            i += 1
        out.append(cur)
        return [c for c in out if any(u.kind != "punct" for u in c)]

    def has_marker(self, units: list[Unit]) -> bool:
        return any(self.marker_at(units, i, i == 0) for i in range(len(units)))

    def _boundary(self, u: list[Unit], start: int) -> tuple[int, int]:
        """Where the condition that opens a clause ends: (index, units to skip)."""
        cands = [i for i in range(start, len(u)) if u[i].w in (",", ":") or u[i].w == "then"]
        for i in cands:
            rest = strip_lead(u[i + 1:])
            if rest and starts_action(rest):
                return i, 1
        for i in cands:
            rest = strip_lead(u[i + 1:])
            if rest and has_content(u[start:i]):
                return i, 1
        for i in range(start + 1, len(u)):
            x = u[i]
            if x.kind == "w" and x.w in lx.ACTION_VERBS and has_content(u[start:i]):
                prev = u[i - 1]
                if prev.w in lx.COPULAS or prev.w in ("to", "not", "and", "or", "it") or prev.kind == "pron" \
                        or prev.w in lx.NEGATORS:
                    continue
                if x.w in ("open", "close", "shut", "have", "let", "see", "keep", "leave", "call", "stop"):
                    continue  # too often part of the condition itself
                return i, 0
        return len(u), 0


def evaluative(units: list[Unit]) -> bool | None:
    """True for 'it is good ...', False for 'it is bad ...', None when it is an action."""
    ws = [x.w for x in units if x.kind == "w"]
    if not ws or any(x.is_ent for x in units) or (ws[0] in lx.ACTION_VERBS and ws[0] not in ("like", "want")):
        return None
    if any(w in lx.BAD_WORDS for w in ws):
        return False
    if any(w in lx.GOOD_WORDS for w in ws):
        return True
    return None


_QUESTION_STARTS = {"is", "are", "was", "were", "does", "did", "has", "have", "why", "what", "where",
                    "who", "which", "how"}
