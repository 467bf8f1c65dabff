"""Stage 2, clauses: a sentence's units split into clauses, each cut into condition and action.

A sentence splits at ";", "." and at "and" before a new condition ("..., and when the red
building calls, ..."). In each clause a condition marker ("if", "when", "whenever", "once", "in
case", "each time", "as soon as", "should" at the start, "unless", ...) separates the condition
from the action, whichever comes first. A clause without a marker is a standing order ("never
leave the oven on"); "it is good if X" states X as one.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from exrap_drive.core import lexicon as lx
from exrap_drive.core.understand.refusals import Refuse
from exrap_drive.core.understand.words import Unit, World, cut_reason, has_content, starts_action, strip_lead


@dataclass
class Clause:
    """One clause, cut: the action's units and, unless it is a standing order, the condition's."""

    action: list[Unit]
    condition: list[Unit] | None = None  # None: a standing order
    negating: bool = False  # the marker negates the condition ("unless")
    flip: bool = False  # a standing order stated as bad ("it is annoying if the TV is on")
    units: list[Unit] = field(default_factory=list)  # the whole clause, as split


@dataclass
class Fragment:
    """An elliptical clause: the things it names instead of the previous clause's, a new
    destination, and its own condition if it states one."""

    subjects: list[str]
    dest: str | None = None
    condition: list[Unit] | None = None
    unknown: list[str] = field(default_factory=list)  # words for things this world lacks
    other: bool = False  # "and the other one as well"
    values: list[str] = field(default_factory=list)  # state words it says itself ("and the radio on")
    toward: bool = False  # its place follows "to", "into", "onto": where it goes, never where it is


class Clauses:
    """Clause splitting and condition markers for one world."""

    def __init__(self, world: World):
        self.world = world

    def cut(self, units: list[Unit]) -> Clause | None:
        """The clause's condition and action; None for a clause with nothing in it."""
        for x in units:
            if x.kind == "modified":
                raise Refuse("object", f"'{x.text}' is not the {x.ent}, and this world has no such thing")
            if x.kind == "picked":
                raise Refuse("object", f"'{x.text}' picks one of several, and this world has one {x.ent}")
            if x.kind == "noplace":
                raise Refuse("object", f"there is no {x.text}; the {lx.norm(x.text.split()[-1])}s are "
                                       f"{', '.join(sorted(self.world.places))}")
        words = [x.w for x in units if x.kind != "punct"]
        polite = len(words) > 1 and words[0] in ("could", "can", "would", "will") and words[1] == "you"
        u = strip_lead(units)
        if not u:
            return None
        bad = [x.w for x in cut_reason(u) if x.kind == "w" and (x.w in lx.DANGER_IN_CONDITION or
                                                                 any(ch.isdigit() for ch in x.w))]
        if bad:
            said = lx.SAID.get(bad[0], bad[0])
            raise Refuse("instruction", f"the word {said!r} asks for something a task cannot say")
        lone = next((k for k, x in enumerate(u) if x.w == "both" and k + 1 < len(u) and u[k + 1].is_ent
                     and not any(y.w in ("and", "or", ",", "&") for y in u[k + 2:k + 5])), None)
        if lone is not None and self.world.movables and (u[lone + 1].ent in self.world.movables or
                                                         u[lone + 1].ent in self.world.states):  # "close both fridges"
            raise Refuse("instruction", f"'both' counts {u[lone + 1].ent}s; this world knows one of each")
        bidding = units[0] is u[0] and u[0].kind == "w" and u[0].w in _BIDDING
        if not polite and (units[-1].w == "?" and not bidding or u[0].w in _QUESTION_STARTS):
            raise Refuse("instruction", "it is a question, not an instruction")
        marks = [(i, m) for i in range(len(u)) if (m := self.marker_at(u, i, i == 0))]
        if not marks:
            c = self._juxtaposed(u)
            if c is not None:  # "green calls, goods to orange", "radio on, switch it off"
                return self._where(Clause(u[c + 1:], _without_since(u[:c]), False, units=units))
            return self._where(Clause(u, units=units))
        i, m = marks[0]
        negating = m in lx.NEGATING_MARKERS
        if i == 0:
            b, skip = self._boundary(u, len(m))
            cond_u, act_u = u[len(m):b], strip_lead(u[b + skip:])
            v = next((k for k in range(2, len(cond_u) - 1) if cond_u[k].kind == "w" and cond_u[k].w in _ORDER_STARTS
                      and (cond_u[k - 1].kind == "w" and cond_u[k - 1].w in self.world.value_words or
                           cond_u[k - 1].kind == "ent" and cond_u[k - 1].ent in self.world.places) and
                      cond_u[k + 1].kind in ("pron", "ent", "w") and cond_u[k + 1].w not in ("and", "or")), None)
            if v is not None and act_u:  # "if the fridge is open close it, and turn off the tv": the order begins
                act_u = cond_u[v:] + [Unit(",", ",", "punct")] + act_u  # at its verb, before the comma
                cond_u = cond_u[:v]
            later = [(j, mm) for j, mm in marks if j >= b + skip]
            if later:
                raise Refuse("condition", "it states two conditions for one action")
            if not act_u:
                raise Refuse("action", NO_ACTION)
            bare = [x for x in cond_u if not (x.kind == "w" and x.w in lx.DETERMINERS) and x.kind != "punct"]
            if len(bare) == 1 and bare[0].kind == "ent" and act_u[0].kind == "w" and act_u[0].w in _OWN_VERBS:
                raise Refuse("condition", f"it is unclear where the condition on {bare[0].ent} ends: say "
                                          f"'if the {bare[0].ent} is ..., ...'")  # "if the cabinet stay open you ..."
        else:
            act_u, cond_u = u[:i], u[i + len(m):]
            # "pick up from orange when it calls and drop off at purple": the order goes on
            k = next((j for j in range(1, len(cond_u) - 1) if cond_u[j].w == "and" and cond_u[j + 1].kind == "w"
                      and cond_u[j + 1].w in lx.ACTION_VERBS and cond_u[j + 1].w not in lx.COPULAS
                      and not (j + 2 < len(cond_u) and cond_u[j + 2].w in ("is", "are", "'s"))), None)
            if k is not None and starts_action(cond_u[k + 1:]):
                act_u, cond_u = act_u + cond_u[k:], cond_u[:k]
            later = [(j, mm) for j, mm in marks if j > i]
            if later:
                raise Refuse("condition", "it states two conditions for one action")
            while cond_u and cond_u[-1].kind == "punct":
                cond_u = cond_u[:-1]
            lead = evaluative(act_u)
            if lead is not None:  # "It is good for maintenance if the microwave is always open."
                return Clause(cond_u, flip=lead is False, units=units)
        return self._where(Clause(act_u, self._has_on_it(cond_u), negating, units=units))

    def _juxtaposed(self, u: list[Unit]) -> int | None:
        """Where a state said bare ('green calls', 'the radio on') ends before the order it sets
        off, with no marker between ('green calls -> goods to orange'); None when it is no such
        clause."""
        c = next((i for i, x in enumerate(u) if x.w in (",", ":")), None)
        if c is None or c < 2 or c + 1 >= len(u) or (u[0].kind == "w" and u[0].w in lx.ACTION_VERBS):
            return None
        head, rest = u[:c], strip_lead(u[c + 1:])
        head = _without_since(head)
        ents = [k for k, x in enumerate(head) if x.kind == "ent"]
        if len(ents) == 2 and rest and starts_action(rest) and any(x.kind == "pron" and x.w in ("it", "them")
                                                                   for x in rest) and \
                head[ents[0]].ent in self.world.movables and head[ents[1]].ent in self.world.places and \
                any(x.w in ("that", "which", "left", "lying", "sitting", "found") for x in head[ents[0]:ents[1]]):
            return c  # "the towels that end up on the bed, chuck them in the washing machine"
        if len(ents) == 2 and rest and starts_action(rest) and any(x.kind == "pron" and x.w in ("it", "them")
                                                                   for x in rest) and \
                head[ents[0]].ent in self.world.movables and head[ents[1]].ent in self.world.places and \
                all(x.kind == "w" and x.w in FOUND_BEFORE for x in head[:ents[0]]) and \
                all(x.kind == "w" and x.w in FOUND_BETWEEN for x in head[ents[0] + 1:ents[1]]) and \
                any(x.w in lx.AT_PREPS for x in head[ents[0] + 1:ents[1]]) and ents[1] == len(head) - 1 and \
                only_on(rest, self.world):
            return c  # "the book's still on the bed, can you put it back", "there's a mug on the couch, pop it ..."
        if len(ents) != 1 or not rest:
            return None
        after = [x for x in head[ents[0] + 1:] if not (x.kind == "w" and (
            x.w in lx.COPULAS or x.w in ("again", "still", "now", "already", "door", "left", "wide")))]
        if len(after) != 1 or after[0].kind != "w" or after[0].n not in self.world.value_words:
            return None
        first = rest[0]
        telegraph = any(x.kind == "cargo" for x in rest) and any(x.w in lx.TO_PREPS for x in rest)
        return c if starts_action(rest) or (self.world.delivery and telegraph and first.kind in ("cargo", "w")) \
            else None

    # -- ellipsis ------------------------------------------------------------------------
    def _marked_tail(self, units: list[Unit], j: int) -> bool:
        """Whether the clause's rest from j says it repeats ('... too', '... as well', 'likewise')."""
        rest = []
        for y in units[j:]:
            if y.w in lx.CLAUSE_END or y.w == ",":
                break
            rest.append(y.w)
        return bool(rest) and (rest[-1] in ("too", "also") or rest[-2:] == ["as", "well"] or rest[0] == "likewise" or
                               rest[:3] == ["do", "the", "same"] and len(rest) > 4 and rest[3] in ("for", "with", "to"))

    def fragment(self, units: list[Unit]) -> Fragment | None:
        """A clause that only names other things ('and the radio too', 'do the same for red',
        "black's to purple when black calls", 'when green calls, to black'); None otherwise."""
        u = [x for x in units if x.kind != "punct"]
        while u and u[0].kind == "w" and u[0].w in _ELLIPSIS_LEAD | {"and", "also", "then"}:
            u = u[1:]
        marks = [i for i in range(len(u)) if self.marker_at(u, i, i == 0)]
        cond: list[Unit] | None = None
        if marks:
            i = marks[0]
            m = self.marker_at(u, i, i == 0)
            if i == 0:  # "when green calls, to black"
                cut = next((k for k, x in enumerate(units) if x.w == ","), None)
                if cut is None:
                    return None
                body = [x for x in units[cut + 1:] if x.kind != "punct"]
                cond = [x for x in units[:cut] if x.kind != "punct"][len(m):]
                while cond and cond[0].w in _ELLIPSIS_LEAD | {"and", "also"} | set(m):
                    cond = cond[1:]
            else:
                body, cond = u[:i], u[i + len(m):]
        else:
            body = u
            cut = next((k for k, x in enumerate(units) if x.w == ","), None)
            head = [x for x in units[:cut] if x.kind != "punct"] if cut else []
            if len(head) >= 2 and head[0].kind == "ent" and all(x.kind == "w" and (
                    x.n in self.world.value_words or x.w in lx.COPULAS) for x in head[1:]):
                cond = head  # "Yellow calls, same.": a condition said bare
                body = [x for x in units[cut + 1:] if x.kind != "punct"]
        same = cond is not None and body and all(x.kind == "w" and (x.w in _ELLIPSIS_WORDS or x.w in lx.DETERMINERS)
                                                 or x.w in ("that", "this") for x in body) and any(
            x.w in _SAME or x.w == "too" and body[0].w in ("that", "this") for x in body)
        if same:  # "When yellow calls, do the same.": the clause before, for the condition's thing
            return Fragment([], None, cond, [], False, [])
        if body and body[-1].w in lx.NEGATORS:
            return None  # "Close the fridge, closet no.": not another for the same
        bare = [x for x in body if x.kind == "ent"]
        if self.world.delivery and cond is not None and bare and not any(x.kind in ("cargo", "poss", "pron") or
                                                                     x.w in lx.TO_PREPS | lx.AT_PREPS for x in body):
            if len(bare) == 1 and len(body) <= 2 and all(x.kind == "ent" or x.w in ("then", "please", "pls", "too")
                                                          for x in body) and units[-1].w != "?" and any(
                    x.n in self.world.call_values or x.w in self.world.call_values for x in cond):
                return Fragment([], bare[0].ent, cond, [], False, [])  # "When green calls, white.": where to
            return None  # ("When green calls, white, I guess.": not said plainly)
        if self.world.delivery and len(bare) > 1 and not any(x.w in lx.TO_PREPS | lx.AT_PREPS | {"and", "or", "&"}
                                                             for x in body):
            return None  # "For green, white.": which is the caller, which the destination?
        values = [x.w for k, x in enumerate(body) if x.kind == "w" and x.w in self.world.value_words
                  and not any(y.kind == "ent" for y in body[k + 1:])]  # "..., and the radio on"
        subjects, dest, prep, unknown, other = [], None, False, [], False
        toward = False
        for x in body:
            if x.w in values:
                continue
            if x.kind == "w" and x.w in lx.TO_PREPS | lx.AT_PREPS:
                prep = True
                toward = toward or x.w in lx.TO_PREPS
            elif x.kind == "w" and x.w == "other" and not self.world.delivery and not prep:
                other = True
            elif x.kind in ("ent", "cargo"):
                e = x.ent if x.kind == "ent" else x.owner
                if e is None:
                    continue
                if prep:
                    if dest is not None and dest != e:
                        return None  # "the mug in the sink and the apple in the fridge": two places, two orders
                    dest = e
                else:
                    subjects.append(e)
            elif x.kind == "poss" or x.kind == "pron" and (x.w in ("its", "their") or x.w == "one" and other):
                continue
            elif x.kind == "w" and x.w in _ELLIPSIS_WORDS and not prep:  # "same deal for blue"
                continue
            elif x.kind == "w" and x.w.isalpha() and not unknown and (not self.world.is_known(x.w) or prep and (
                    x.w not in lx.DETERMINERS and x.w not in lx.PREP_SKIP and x.w not in _ELLIPSIS_WORDS)):
                unknown.append(x.w)  # "and the lamp too", "and the book on the ledge": never dropped
            elif not (x.kind == "w" and (x.w in _ELLIPSIS_WORDS or x.w in lx.DETERMINERS
                                         or x.n in self.world.cargo_words)):
                return None
        if not subjects and dest is None and not unknown and not other:
            return None
        return Fragment(subjects, dest, cond, unknown, other, values, toward)

    # -- where a thing is, said beside the action ----------------------------------------
    def _where(self, clause: Clause) -> Clause:
        """'Put any cups you find on the sofa into the sink', 'move the mug from the desk to the
        sink': a phrase that says where the thing is, before its destination, is the condition
        (it replaces a condition that only points back: 'whenever it's there')."""
        w = self.world
        if w.delivery or not w.movables:
            return clause
        u = clause.action
        for i, x in enumerate(u):
            if x.kind != "ent" or x.ent not in w.movables:
                continue
            j = i + 1
            while j < len(u) and u[j].kind == "w" and (u[j].w in _WHERE_FILLERS or u[j].w in lx.PEOPLE):
                j += 1
            k = j
            if k < len(u) and u[k].w == "out" and k + 1 < len(u) and u[k + 1].w == "of":
                k += 1
            if k >= len(u) or u[k].kind != "w" or u[k].w not in _WHERE_PREPS:
                continue
            p = k + 1
            while p < len(u) and u[p].kind == "w" and u[p].w in lx.PREP_SKIP:
                p += 1
            if p >= len(u) or u[p].kind != "ent" or u[p].ent not in w.places:
                continue
            rest = u[p + 1:]
            if any(y.w == "then" for y in rest[:3]) and all(
                    y.kind == "w" and y.w in lx.DETERMINERS for y in u[:i]):
                continue  # "..., and the plate in the sink, then put it in ...": an order, then the next
            to = next((m for m, y in enumerate(rest) if y.kind == "w" and y.w in lx.TO_PREPS | {"back"}), None)
            # "put away the mug on the desk", "return the book on the bed", "put the mug on the desk back":
            # its own place is where it goes, so the place said beside it is where it is
            tail = list(itertools.takewhile(lambda y: y.w not in ("and", ",", "then", "or"), rest))
            away = u[k].w in ("on", "in", "inside", "from", "off") and (any(
                y.kind == "w" and y.w == "away" for y in u[max((m + 1 for m in range(i) if u[m].w in (
                    "and", ",", "then", "or")), default=0):i] + tail) or next((y.w for y in u if y.kind == "w"), None)
                in lx.HOME_VERBS or any(y.kind == "w" and y.w == "back" for y in tail)) and not any(
                y.is_ent for y in rest)
            strong = away or j > i + 1 or u[k].w in ("from", "off", "of") or (  # "left on", "you find on", "from"
                to is not None and all(y.kind == "w" and y.w in {"over", "across", "back"} for y in rest[:to]) and
                only_on(rest, w) and u[k].w in ("on", "in", "inside") and
                next((y for y in rest[to:] if y.kind == "ent"), u[p]).ent in w.places)  # "the book on the sofa to
            # the shelf": "to" names the destination, so "on the sofa" says where the book is
            subject = all(y.kind == "w" and y.w in lx.DETERMINERS | {"whatever", "whichever"} for y in u[:i])
            head = [y.w for y in rest[:2]]
            source = u[k].w in ("from", "off", "of") and head[:1] == ["and"]  # "off the bed and onto the desk"
            if not (strong or subject) or (head[:1] in (["or"], ["and"], [","]) and not source and (
                    not strong or (len(head) > 1 and head[1] in lx.TO_PREPS | lx.AT_PREPS))):
                continue  # "put the mug in the sink or in the dishwasher": two destinations
            dest = any(y.kind == "w" and y.w in lx.TO_PREPS | lx.AT_PREPS | {"back"} for y in rest) and \
                any(y.kind == "ent" and y.ent in w.places for y in rest)
            home = any(y.kind == "w" and (y.w in lx.HOME_WORDS or y.w in lx.HOME_VERBS) for y in u)
            seen = any(u[m].w in _SEEN for m in range(i + 1, j))  # "left on", "found on", "you find on"
            if not dest and not (seen and home) and not away:  # "books left on the sofa should be shelved": home
                continue
                continue
            action = u[:i + 1] + [y for y in rest if not (y.kind == "w" and y.w == "and" and rest.index(y) == 0)]
            things = [x]  # "the phone and the remote from the sofa": where both are
            b = i - 1
            while b >= 0 and u[b].kind == "w" and u[b].w in lx.DETERMINERS:
                b -= 1
            while j == i + 1 and u[k].w in ("from", "off", "of") and b >= 1 and u[b].w in ("and", ","):
                if u[b].w == "and" and u[b - 1].w == ",":
                    b -= 1
                if b < 1 or u[b - 1].kind != "ent" or u[b - 1].ent not in w.movables:
                    break
                things.insert(0, u[b - 1])
                b -= 2
                while b >= 0 and u[b].kind == "w" and u[b].w in lx.DETERMINERS:
                    b -= 1
            kept = {y.ent for y in things}
            if any(y.kind == "ent" and y.ent in w.movables and y.ent not in kept for y in u):
                raise Refuse("condition", f"it says where the {x.ent} is, not where the other things are: "
                                          "say each on its own")  # "put the book and any mugs on the sofa in ..."
            named: list[Unit] = []
            for y in things:
                named += [Unit("and", "and")] if named else []
                named.append(Unit("", y.ent, "ent", y.ent, text=y.text))
            where = named + [Unit("is", "is", text=WHERE), Unit("at", "at"),
                             Unit("", u[p].ent, "ent", u[p].ent, text=u[p].text)]
            if clause.condition is None or _points_back(clause.condition):
                return Clause(action, where, False, units=clause.units)
            return Clause(action, clause.condition, clause.negating, clause.flip, clause.units)
        return clause

    def _has_on_it(self, u: list[Unit]) -> list[Unit]:
        """'the bookcase has a cup on it' -> 'a cup is at the bookcase'."""
        w = self.world
        ents = [i for i, x in enumerate(u) if x.kind == "ent"]
        if w.delivery or len(ents) != 2:
            return u
        a, b = ents
        if u[a].ent in w.places and u[b].ent in w.movables and any(x.w in ("has", "have", "had") for x in u[a:b]) \
                and any(x.kind == "w" and x.w in ("on", "in", "inside") for x in u[b + 1:b + 3]) \
                and any(x.kind == "pron" for x in u[b + 1:b + 4]):
            return [u[b], Unit("is", "is"), Unit("at", "at"), u[a]]
        return u

    def marker_at(self, units: list[Unit], i: int, clause_start: bool) -> tuple[str, ...] | None:
        if i >= len(units):
            return None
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

    def _said_then(self, cur: list[Unit], rest: list[Unit]) -> bool:
        """Whether a comma stands between a statement about one thing (no order, no condition) and
        an order on 'it' that says no condition either: the statement sets the scene, as after a stop."""
        rest = list(itertools.takewhile(lambda y: y.w not in lx.CLAUSE_END, rest))
        lead, act = strip_lead(cur), strip_lead(rest)
        things = {x.ent for x in cur if x.kind == "ent"}
        if not lead or not act or len(things) != 1 or starts_action(lead) or not starts_action(act) or \
                self.has_marker(cur) or self.has_marker(rest) or any(x.w in (",", ":") for x in cur) or \
                not any(x.kind == "w" and (x.w in lx.COPULAS or x.w in ("'s", "lying", "sitting", "left"))
                        for x in cur) or not any(x.kind == "pron" and x.w in ("it", "them") for x in act):
            return False
        thing = next(iter(things))
        if thing not in self.world.movables and thing not in self.world.states:
            return False
        return self._juxtaposed(cur + [Unit(",", ",", "punct")] + rest) is None

    def _switched(self, cur: list[Unit], rest: list[Unit]) -> bool:
        """Whether 'and' stands between 'turn the X on' and 'the Y off': two things, two states."""
        if any(x.kind == "w" and (x.w in lx.NEGATORS or x.w in lx.NEGATING_VERBS or x.n in lx.NEGATING_VERBS)
               for x in cur):
            return False  # "don't turn the computer on and the tv off": the negation covers both
        if self.world.delivery or len(cur) < 3 or cur[-1].kind != "w" or cur[-2].kind != "ent" or \
                cur[-1].n not in self.world.value_words or not starts_action(strip_lead(cur) or cur):
            return False
        k = 0
        while k < len(rest) and rest[k].kind == "w" and rest[k].w in lx.DETERMINERS:
            k += 1
        if k + 1 >= len(rest) or rest[k].kind != "ent" or rest[k].ent not in self.world.states or \
                rest[k + 1].kind != "w" or rest[k + 1].n not in self.world.value_words or \
                rest[k + 1].w == cur[-1].w:
            return False
        end = next((j for j, x in enumerate(rest) if x.w in lx.CLAUSE_END), len(rest))
        if self.has_marker(cur) or self.has_marker(rest[:end]):
            return False  # (a condition: of both, or of one? refused as before)
        return k + 2 == len(rest) or rest[k + 2].kind == "punct" or rest[k + 2].w == "please"

    def split(self, units: list[Unit]) -> list[list[Unit]]:
        out, cur = [], []
        gapping = False
        i = 0
        while i < len(units):
            u = units[i]
            if u.w in lx.CLAUSE_END:
                gapping = False
                if u.w != "?" and not any(x.kind == "punct" and x.w == "," and x.text == "stop" for x in cur) and \
                        self.only_condition(cur):  # "When purple calls... take the goods to orange."
                    j = i
                    while j < len(units) and units[j].w in lx.CLAUSE_END:
                        j += 1
                    rest = list(itertools.takewhile(lambda y: y.w not in lx.CLAUSE_END, units[j:]))
                    lead = strip_lead(rest)
                    acts = bool(lead) and (starts_action(lead) or lead[0].kind == "cargo")
                    if rest and acts and not self.has_marker(rest) and not any(y.kind == "w" and y.w in _CANCELS
                                                                               for y in rest):
                        cur.append(Unit(",", ",", "punct", text="stop"))  # the action cut off by the stop
                        i = j
                        continue
                if u.w == "?":
                    cur.append(u)
                out.append(cur)
                cur = []
                i += 1
                continue
            # "If the cooker's on, switch it off and the microwave too": the clause again for the microwave
            # (but "if the oven is open shut it and the microwave as well", with no comma at all: one
            # action on both things, under the one condition)
            tail = u.w == "and" and cur and self._marked_tail(units, i + 1) and not (
                self.marker_at(cur, 0, True) and not any(x.w == "," for x in cur))
            if cur and u.w in lx.COND_MARKERS_FLAT and u.w not in ("time", "case", "moment") and \
                    self.marker_at(units, i, True) and self.marker_at(cur, 0, True) and self._complete(cur) and \
                    any(self.marker_at(units, k, True) is None and starts_action(units[k:]) for k in range(i + 2, min(
                        len(units), next((k for k in range(i, len(units)) if units[k].w in lx.CLAUSE_END),
                                         len(units))))):
                out.append(cur)  # "when red calls take it to blue when blue calls take it to red": a run-on
                cur = []
            if u.w in _TELLERS and cur and cur[-1].kind == "ent" and starts_action(strip_lead(cur) or cur) and \
                    i + 1 < len(units) and units[i + 1].kind == "w" and past_verb(units[i + 1].w):
                out.append(cur)  # "put the remote back on the table someone left it on the bed": a remark runs on
                cur = []
            if u.w in (",", "and") and cur and self.gap_at(units, i + 1) and (gapping or self._puts(cur)) and (
                    u.w == "," or any(x.w in _GAP_PREPS and self._placed(cur, k + 1) for k, x in enumerate(cur))):
                out.append(cur)  # "put the book on the shelf and the paper on the desk": one more thing, its place
                cur = []
                gapping = True  # (", the mug in the sink and the apple in the fridge": the list goes on)
                i += 1
                continue
            if u.w == "," and self._said_then(cur, units[i + 1:]):
                out.append(cur)  # "the towel's been lying around all day, put it away": the scene, then the order
                cur = []
                i += 1
                continue
            if u.w == "and" and self._switched(cur, units[i + 1:]):
                out.append(cur)  # "turn the computer on and the tv off": each its own state
                cur = []
                i += 1
                continue
            if (u.w == "," or tail) and cur:  # ", and the radio too", ", and do the same for red": an ellipsis
                j = i + 1
                while j < len(units) and units[j].w in ("and", "also", "then"):
                    j += 1
                rest = []
                for y in units[j:]:
                    if y.w in lx.CLAUSE_END:
                        break
                    rest.append(y)
                if (j > i + 1 or (rest and rest[0].w in _ELLIPSIS_LEAD)) and not self._bare_condition(cur):
                    shared = self.has_marker(rest) and not self.has_marker(cur)  # "..., whenever they call"
                    if rest and not shared and self.fragment(rest) is not None:
                        out.append(cur)
                        cur = []
                        i = j
                        continue
            if u.w == "," and cur and i + 1 < len(units) and self.marker_at(units, i + 1, True) and self._complete(
                    cur[max((k for k in range(len(cur)) if (k == 0 or cur[k - 1].w == ",")
                             and self.marker_at(cur, k, True)), default=0):]):
                # "if green calls X goes to red, if red calls ...": the second condition opens a clause
                out.append(cur)
                cur = []
                i += 1
                continue
            comma_and = u.w == "," and i + 1 < len(units) and units[i + 1].w in ("and", "also")
            if u.w in ("and", "also", "plus") or comma_and:
                j = i + 1
                while j < len(units) and units[j].w in ("and", "also", ",", "then", "plus"):
                    j += 1
                if cur and j < len(units) and self.marker_at(units, j, True) and (self.has_marker(cur) or (
                        starts_action(strip_lead(cur) or cur) and any(starts_action(units[k:]) for k in range(
                            j + 2, next((k for k in range(j, len(units)) if units[k].w in lx.CLAUSE_END),
                                        len(units)))))):
                    # "..., and when red calls, ...", "turn off the TV and if the fridge is open shut it"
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

    def _puts(self, cur: list[Unit]) -> bool:
        """Whether the clause so far is an order to put or take something, with no condition: a gap
        after it repeats its verb ('put the mug in the sink and the apple in the fridge'; not 'the
        mug is in the sink and ...', 'I left ...', 'if ..., put it ... and ...')."""
        start = max((k + 1 for k, x in enumerate(cur) if x.w in lx.CLAUSE_END), default=0)
        u = strip_lead(cur[start:])
        k = next((k for k, x in enumerate(u) if x.kind != "w" or x.w not in lx.DETERMINERS), len(u))
        goes = k + 1 < len(u) and u[k].kind == "ent" and u[k + 1].w in ("goes", "go")  # "the book goes on ..."
        jotted = bool(u) and self.gap_at(u, 0)  # "plate to cabinet, book to shelf": a note with no verb at all
        verb = bool(u) and u[0].kind == "w" and u[0].w in lx.PUT_VERBS | lx.MOVE_VERBS | _PUT_WORDS
        return bool(u) and (goes or jotted or verb) and not self.has_marker(cur[start:])

    def _placed(self, units: list[Unit], k: int) -> bool:
        """Whether a place of this world stands at k, after determiners."""
        while k < len(units) and units[k].w in lx.DETERMINERS:
            k += 1
        return k < len(units) and units[k].kind == "ent" and units[k].ent in self.world.places

    def gap_at(self, units: list[Unit], j: int) -> bool:
        """Whether units from j are a thing and its place with the verb left out ('the mug in the
        sink'), up to the end, a comma or 'and'."""
        if self.world.delivery or not self.world.movables:
            return False
        while j < len(units) and units[j].w in ("and", "also", "then"):
            j += 1
        k = j
        while k < len(units) and units[k].w in lx.DETERMINERS:
            k += 1
        if k >= len(units) or units[k].kind != "ent" or units[k].ent not in self.world.movables:
            return False
        k += 1
        if k < len(units) and units[k].w == "back":
            k += 1
        if k >= len(units) or units[k].w not in _GAP_PREPS:
            return False
        k += 1
        while k < len(units) and units[k].w in lx.DETERMINERS:
            k += 1
        if k >= len(units) or units[k].kind != "ent" or units[k].ent not in self.world.places:
            return False
        k += 1
        while k < len(units) and units[k].w in ("please", "too", "now", "again"):
            k += 1
        return k == len(units) or units[k].w in lx.CLAUSE_END | {",", "and"}

    def only_condition(self, units: list[Unit]) -> bool:
        """Whether units open with a condition marker and hold that condition and nothing else."""
        units = strip_lead(units)
        if not units or not self.marker_at(units, 0, True):
            return False
        try:
            self.cut(units)
        except Refuse as e:
            return e.detail == NO_ACTION
        return False

    def _bare_condition(self, units: list[Unit]) -> bool:
        """Whether units are a condition with no action yet ('whenever orange calls'): what follows
        its comma is the action, not an ellipsis ('..., the goods go to purple')."""
        units = strip_lead(units)
        if not units or not self.marker_at(units, 0, True):
            return False
        try:
            c = self.cut(units)
        except Refuse as e:
            return e.detail == NO_ACTION
        return c is not None and c.condition is not None and not has_content(c.action)

    def _complete(self, units: list[Unit]) -> bool:
        """Whether units make a conditional clause that has its action already."""
        try:
            c = self.cut(units)
        except Refuse:
            return False
        return c is not None and c.condition is not None and has_content(c.action) and \
            any(x.kind == "w" and (x.w in lx.ACTION_VERBS or x.w in ("go", "goes")) for x in c.action)

    def has_marker(self, units: list[Unit]) -> bool:
        return any(self.marker_at(units, i, i == 0) for i in range(len(units)))

    def _boundary(self, u: list[Unit], start: int) -> tuple[int, int]:
        """Where the condition that opens a clause ends: (index, units to skip)."""
        # "then" ends the condition, but not "and then" ("if it is open close it and then ...")
        cands = [i for i in range(start, len(u)) if u[i].w in (",", ":") or u[i].w == "then" and u[i - 1].w != "and"]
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
            if (x.kind == "cargo" or x.kind == "pron" and i + 1 < len(u) and u[i + 1].w in ("goes", "go", "should")) \
                    and u[i - 1].kind == "w" and (u[i - 1].w in lx.CALL_VALUE_WORDS or u[i - 1].w in lx.SERVICE_NOUNS) \
                    and has_content(u[start:i - 1]):
                return i, 0  # "when yellow calls their stuff goes to orange": the goods open the action
            if x.kind == "w" and x.w in lx.ACTION_VERBS and has_content(u[start:i]):
                prev = u[i - 1]
                if prev.w in lx.COPULAS or prev.w in ("to", "not", "and", "or", "it", "a", "an") or \
                        prev.kind == "pron" or prev.w in lx.NEGATORS:
                    continue
                if x.w in ("open", "close", "shut", "have", "let", "see", "keep", "leave", "call", "stop") and not (
                        prev.kind == "w" and prev.w in self.world.value_words and i + 1 < len(u)
                        and u[i + 1].kind == "pron"):  # "if the fridge is open close it": the order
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


def past_verb(w: str) -> bool:
    """'left', 'moved', 'forgot': a verb of what someone did."""
    return (w.endswith("ed") and len(w) > 3 and w not in _WISHED) or \
        w in ("left", "forgot", "put", "kept", "got", "took", "threw", "dropped")


_WISHED = {"wanted", "asked", "needed", "liked", "wished", "requested", "hoped", "preferred", "ordered", "demanded",
           "expected", "required", "suggested", "insisted", "begged", "pleaded", "warned", "reminded"}


NO_ACTION = "there is a condition but no action"
_GAP_PREPS = {"on", "in", "into", "inside", "onto", "to"}
_PUT_WORDS = {"put", "place", "set", "return", "leave", "keep", "hang", "store"}
_TELLERS = {"someone", "somebody", "i", "we", "he", "she", "they", "you", "everyone", "everybody"}
_ELLIPSIS_LEAD = {"likewise", "similarly", "same", "do", "the", "and", "also", "as"}
_SAME = {"same", "ditto", "likewise", "similarly"}
_ELLIPSIS_WORDS = {"too", "as", "well", "also", "likewise", "similarly", "same", "do", "does", "goes", "go", "for",
                   "with", "applies", "apply", "thing", "please", "and", "then", "ditto", "one", "'s", "deal", "story",
                   "rule", "here"}
_WHERE_FILLERS = {"found", "left", "lying", "sitting", "sat", "standing", "that", "which", "is", "are", "you",
                  "find", "see", "spot", "notice", "still", "lie", "sit", "lies", "sits", "currently", "just",
                  "back", "up", "away"}
_SEEN = {"found", "left", "lying", "sitting", "sat", "standing", "find", "see", "spot", "notice"}
_WHERE_PREPS = {"on", "in", "inside", "at", "from", "off", "of", "within"}


def points_back(cond: list[Unit], named_ok: bool = False) -> bool:
    """A condition that says nothing of its own: 'whenever it's there', 'when that happens'
    (with `named_ok`, one that names its subject only: 'whenever red does')."""
    named = {"ent", "cargo", "vague"} - ({"ent", "cargo"} if named_ok else set())
    return not any(x.kind in named for x in cond) and \
        all(x.kind in ("pron", "punct", "ent", "cargo", "poss") or x.w in _BACK_WORDS for x in cond) and \
        any(x.kind == "pron" or x.w in ("does", "do", "happens", "there", "so") for x in cond) \
        if not named_ok else all(x.kind in ("pron", "punct", "ent", "cargo", "poss") or x.w in ("does", "do", "happens",
                                                                                               "so", "too")
                                 for x in cond) and any(x.w in ("does", "do", "happens", "so") for x in cond)


def _points_back(cond: list[Unit]) -> bool:
    """A condition that names nothing of its own: 'whenever it's there', 'when you see it there'."""
    return not any(x.kind in ("ent", "cargo", "vague") for x in cond) and \
        all(x.kind in ("pron", "punct") or x.w in _BACK_WORDS for x in cond)


_BACK_WORDS = {"it", "is", "are", "there", "in", "one", "that", "happens", "you", "see", "find", "them", "they",
               "does", "do", "so", "here", "lying", "sitting", "left"}
_QUESTION_STARTS = {"is", "are", "was", "were", "does", "did", "has", "have", "why", "what", "where",
                    "who", "which", "how"}
# Words around "the mug ... on the couch" in a statement of where a thing is, before an order on it
FOUND_BEFORE = {"there", "is", "are", "a", "an", "the", "my", "your", "our", "some", "oh", "so", "and", "i", "think",
                 "see", "saw", "noticed", "also", "well", "any", "all", "every", "left", "forgot", "dropped", "someone",
                 "found",
                 "somebody", "we", "you", "he", "she", "they"} | lx.HOUSEHOLD
FOUND_BETWEEN = {"is", "are", "'s", "still", "again", "now", "already", "just", "lying", "sitting", "left", "there",
                  "over", "the", "a", "my", "your", "on", "in", "inside", "onto", "into", "at", "under", "up",
                  "somewhere", "probably", "around", "out", "back", "it", "you", "find", "see", "spot", "been",
                  "has", "had", "was", "were", "put", "thrown", "dropped", "placed", "tossed", "dumped", "chucked",
                  "shoved", "stuffed", "stuck", "popped", "got", "somehow", "ended", "wound", "gone"}
# (the passive of a put, "the towel was put in the washer", says where a thing is)
# How long a thing has been where it is, after the place ("on the sofa again", "... all day")
_SINCE = {"again", "now", "still", "already", "today", "all", "day", "week", "morning", "afternoon", "evening",
          "night", "since", "yesterday", "ages", "awhile", "for", "days", "weeks", "month", "months", "hours", "whole"}


def _without_since(head: list[Unit]) -> list[Unit]:
    """A statement of where a thing is without how long it has been there: 'the mug's been on the
    sofa all day' -> 'the mug's been on the sofa'."""
    while len(head) > 2 and head[-1].kind == "w" and head[-1].w in _SINCE:
        head = head[:-1]
    return head
# The mark of a condition read from where a thing is said to be, beside the action ("the mug in the
# sink to the dishwasher"): an ellipsis after it does not repeat it ("... and the plate to the cabinet")
WHERE = "where"
# Verbs whose order may end in "?" and still be a request ("close it?"); not "remember", "keep", "leave", ...
_BIDDING = {"turn", "switch", "close", "shut", "open", "put", "take", "bring", "move", "carry", "deliver", "drop",
            "kill", "pop", "stick", "chuck", "grab", "get", "haul", "run", "ship", "send", "return", "place", "set"}
# Words that call off what a condition would set going ("If the tv is on... no.", "... never mind")
_CANCELS = {"no", "not", "nothing", "never", "ignore", "forget", "whatever", "either", "fine", "ok", "okay", "nope",
            "doesn", "mind", "skip", "cancel", "scratch"}


# Verbs that start an order inside a condition said with no comma ("if the fridge is open close it, ...")
_ORDER_STARTS = {"close", "shut", "open", "turn", "switch", "put", "take", "move", "bring", "pop", "stick", "kill"}
# Verbs that a condition's subject could have ("if the cabinet stay open you close it"): no order's start
_OWN_VERBS = {"stay", "stays", "remain", "remains", "keep", "keeps", "is", "are", "get", "gets", "go", "goes",
              "become", "becomes", "stayed", "remained", "was", "were", "be"}


def only_on(rest: list[Unit], world: World) -> bool:
    """Whether an order names no thing of its own beside its one thing (places and 'it' aside) and
    no second order ('... and turn off the tv'): where a statement's place can be its condition."""
    if any(x.kind == "ent" and x.ent not in world.places for x in rest):
        return False
    return not any(x.w in ("and", "then", ",") and k + 1 < len(rest) and (
        starts_action(strip_lead(rest[k + 1:]) or rest[k + 1:]) or rest[k + 1].kind == "ent" or
        rest[k + 1].w in lx.DETERMINERS) for k, x in enumerate(rest))
