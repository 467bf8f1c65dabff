"""Stage 3, frames: a clause's condition and action read into `Cond`s and `Goal`s.

The condition is read into (subjects, predicate): a state value named by the world's state
words or their synonyms ("rings", "requests a pickup" -> calling; "isn't on" -> off), a place
("is on the bed"), or nothing the world can observe ("if you see towels"). The action is read
into goals: a state to set ("switch it off"), a place to put a thing ("put them in the sink",
"put it back"), or in a delivery world a source and a destination for goods ("pick up its
goods and drop them at yellow"). Negators flip a two-valued state ("don't ever turn the TV on").
Subjects stay unresolved here (REF for a pronoun, NONE for none named): constraints resolve
them against the other half of the clause.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import pairwise, takewhile

from exrap_drive.core import lexicon as lx
from exrap_drive.core.types import Fact
from exrap_drive.core.understand.forms import base_verb
from exrap_drive.core.understand.refusals import Refuse
from exrap_drive.core.understand.words import (
    NONE,
    REF,
    Unit,
    World,
    cut_reason,
    doubting_remark,
    listing,
    place_after,
    starts_action,
    stems,
    strip_lead,
)

# A condition that ends on one of these stops before it says anything ("if the fridge is...")
# After "you" in a condition: what the robot is, not what it does ("once you have ...")
_YOU_AUX = {"have", "had", "are", "were", "will", "would", "do", "did", "just", "already", "can", "first"}
# Verbs of the robot's own doing that are not a look at the world ("when you see", "when you get a call")
_NOT_STEPS = lx.PERCEPTION | {"see", "check", "get", "find", "watch", "have", "do", "try", "remember", "wait",
                              "please", "always", "never", "stay", "remain", "let", "allow", "make", "ensure",
                              "answer", "respond", "attend", "handle", "call", "come", "pass", "use", "bear",
                              "visit", "go", "head", "drive", "travel", "proceed", "navigate", "run", "hurry",
                              "rush", "swing"}


def _own_step(said: list[Unit]) -> str | None:
    """A condition that is the robot's own doing ("after turning off the tv", "once you have shut
    the fridge", "when you put the mug away"): the words that say it, or None."""
    k = 0
    if said and said[0].w in ("you", "u"):
        k = 1
        while k < len(said) and said[k].w in _YOU_AUX:
            k += 1
    elif not (said and said[0].kind == "w" and said[0].w.endswith("ing")):
        return None
    if k >= len(said) or said[k].kind != "w":
        return None
    verb = base_verb(said[k].w) or said[k].w
    if verb not in lx.ACTION_VERBS or verb in _NOT_STEPS or said[k].w in _NOT_STEPS:
        return None
    shown = []
    for x in said[:k + 4]:
        shown.append(x.text or x.w or x.n)
        if x.is_ent:
            break
    return " ".join(shown)


_BARE_COPULAS = {"is", "are", "was", "were", "be", "been", "being", "'s", "stays", "remains", "gets"}


@dataclass
class Cond:
    """A condition as read: subjects (entities, REF, NONE) and what is said of them."""

    subjects: list[str]
    kind: str  # state | loc | none
    values: frozenset[str] = frozenset()
    place: str | None = None
    negated: bool = False
    words: str = ""
    unknown: list[str] = field(default_factory=list)  # words no list knows ("dirty"): unobservable
    joint: bool = False  # several subjects joined by "and": all at once ("if the TV and the radio are both on")
    sound: bool = False  # said by a sound ("when it beeps"), which only an alarm clock's state makes


@dataclass
class Goal:
    """An action as read: subjects, and the state, place or delivery it asks for."""

    kind: str  # state | loc | home | there | delivery
    subjects: list[str]  # for a delivery: the source places
    values: frozenset[str] = frozenset()
    place: str | None = None
    negated: bool = False
    words: str = ""
    alternatives: bool = False  # subjects joined by "or": which one, unless a condition picks
    pronoun: str = ""  # the pronoun that stands for the subject ("it", "them"), if one does
    facts: list[tuple[str, Fact]] = field(default_factory=list)  # (owner, fact), once resolved



OTHER = "<other>"  # "to the other one": the other of the two buildings the condition names


class Frames:
    """Reads conditions and actions for one world; vague mentions go to the encoder."""

    def __init__(self, world: World, similarity):
        self.world, self.sim = world, similarity

    def speaks_of_goods(self, units: list[Unit]) -> bool:
        """Whether a condition speaks of goods ("when red has a delivery"): 'take them' means them."""
        return any(x.kind == "cargo" or x.n in _GOODS_TALK for x in units)

    def condition(self, units: list[Unit], negating: bool) -> list[Cond]:
        bad = [x.w for x in units if x.kind == "w" and x.w in lx.DANGER_IN_CONDITION]
        if bad:
            raise Refuse("condition", f"the word {lx.SAID.get(bad[0], bad[0])!r} asks for something a task cannot say")
        odd = self.unknown_thing(units) or self.unknown_noun(units)
        if odd:
            raise Refuse("condition", f"it names '{odd}', which is not in this world")
        stray = self.stray(units)
        if stray:  # "if it's raining when red calls", "after dark": never dropped
            raise Refuse("condition", f"'{stray}' is nothing this world observes (it observes "
                                      f"{self.world.observes()})")
        said = [x for x in units if x.kind != "punct"]
        if len(said) > 1 and said[-1].kind == "w" and said[-1].w in _BARE_COPULAS and said[-2].is_ent:
            raise Refuse("condition", "it stops before it says what the condition is")  # "if the fridge is..."
        if len(said) > 2 and said[-1].w in ("not", "n't") and said[-2].w in _BARE_COPULAS | {"does", "did", "has"} \
                and said[-3].is_ent:  # "if red is calling and blue is not": not what?
            raise Refuse("condition", f"'{said[-3].text or said[-3].ent} {said[-2].w} not' does not say what it is not")
        if not self.world.delivery:
            unseen = next((x.w for x in units if x.kind == "w" and (x.w in _UNSEEN_HOME or x.w in _RINGS and any(
                y.kind == "ent" and y.ent not in lx.ENTITY_STATE_WORDS for y in units))), None)
            if unseen:  # "if it's annoying", "when it's not in use", "when the microwave beeps": never dropped
                raise Refuse("condition", f"'{unseen}' is nothing this world observes (it observes "
                                          f"{self.world.observes()})")
            nowhere = self._no_place(units)
            if nowhere:  # "if it's on the table": which table? never dropped
                raise Refuse("condition", f"'{nowhere}' is no place of this world (places: "
                                          f"{listing(self.world.places)})")
        if said and said[0].w in ("you", "u") and all(
                x.w in _YOU_AUX for x in takewhile(lambda x: x.w != "then", said[1:])):
            # "turn off the tv once you can, then ...": what the robot can do, nothing to wait for
            raise Refuse("condition", f"'{' '.join(x.w for x in takewhile(lambda x: x.w != 'then', said))}' says "
                                      "nothing this world observes")
        step = _own_step(said)
        if step:  # "after turning off the tv, close the fridge": a sequence, not a state to wait for
            raise Refuse("condition", f"'{step}' is a step of your own before the order, not something to "
                                      "wait for; give the steps as orders, one after the other")
        items: list[Cond] = []
        pending: list[str] = []
        seg = 0
        consumed: set[int] = set()
        locs = self.prep_places(units, condition=True)
        for i, (_prep, j) in locs.items():
            consumed.add(j)
        values = self.value_spots(units)
        i = 0
        while i < len(units):
            x = units[i]
            if i in consumed:
                i += 1
                continue
            pred = None
            if x.is_ent or x.kind == "pron":
                subj = self.subject_of(x)
                if subj is not None:
                    pending.append(subj)
                # "has goods waiting" is a call
                if x.kind == "cargo" and self.world.call_values and any(
                        u.w in lx.WAITING for u in units[i + 1:i + 4]):
                    pred = ("state", self.world.call_values)
                    if x.owner not in (None, REF):
                        pending[-1:] = [x.owner]  # the goods' owner is the one calling
                    elif x.owner == REF and pending and pending[-1] == REF:
                        pending.pop()  # "black has its goods waiting": black
                else:
                    i += 1
                    continue
            elif i in values:
                pred = ("state", values[i])
            elif i in locs:
                pred = ("loc", units[locs[i][1]].ent)
            elif self.world.call_values and x.w in lx.SERVICE_VERBS and any(
                    u.n in lx.SERVICE_NOUNS or u.w in lx.SERVICE_NOUNS for u in units[i + 1:i + 7]):
                pred = ("state", self.world.call_values)
            if pred is None:
                i += 1
                continue
            neg = parity(units, seg, i)
            subs = list(pending)
            if not subs:
                # "if someone turns off the TV", "whenever there is a call from red"
                for k in range(i + 1, len(units)):
                    y = units[k]
                    if k in values or k in locs:
                        break
                    if (y.is_ent or y.kind == "pron") and k not in consumed:
                        s = self.subject_of(y)
                        if s is not None:
                            subs.append(s)
                            consumed.add(k)
            if not subs and items:
                last = items[-1]
                if not (pred[0] == last.kind == "state" and pred[1] & last.values):
                    raise Refuse("condition", "a task has one condition; this one tests two things at once")
                i += 1
                continue
            if not subs:
                subs = [REF]
            joint = len(subs) > 1 and any(y.w in ("and", "both") for y in units[seg:i]) and \
                not any(y.w in ("or", "either", "any", "whichever", "nor") for y in units[seg:i])
            if pred[0] == "state":
                items.append(Cond(subs, "state", values=pred[1], negated=neg != negating, joint=joint))
            else:
                items.append(Cond(subs, "loc", place=pred[1], negated=neg != negating, joint=joint))
            pending = []
            seg = i + 1
            i += 1
        if not self.world.delivery and any(x.kind == "w" and x.w in _RINGS for x in units):
            for c in items:
                c.sound = True  # ("when it beeps": of what, the combine knows)
        topics = [s for s in pending if s is not None]
        if not items:
            words = " ".join(x.w if x.kind in ("w",) else "it" for x in units
                             if x.kind not in ("punct",) and x.w not in lx.PEOPLE)
            odd = [x.w for x in units if x.kind == "w" and x.w.isalpha() and not self.world.is_known(x.w)]
            return [Cond(topics, "none", words=words, negated=negating, unknown=odd)]
        if topics:  # subjects after the last predicate with no predicate of their own
            items.append(Cond(topics, "none", negated=negating))
        return items

    def stray(self, units: list[Unit]) -> str | None:
        """A word of a condition that no list knows, and not an adjective before a thing ('the
        alram clock'): something the world does not observe, which must not be dropped."""
        for k, x in enumerate(units):
            if x.kind == "w" and x.w.isalpha() and x.w not in _BENIGN_IN_CONDITION and not x.w.endswith("ly") \
                    and not self.world.is_known(x.w) and not (k + 1 < len(units) and units[k + 1].is_ent) \
                    and not (x.w.endswith("ing") and k >= 2 and units[k - 1].w == "and"
                             and units[k - 2].n in self.world.value_words):
                return x.w  # (the paper's "if your microwave is on and spinning": what 'on' looks like)
        return None

    def subject_of(self, x: Unit) -> str | None:
        if x.kind == "pron":
            return REF
        if x.kind == "cargo":
            if x.owner == REF:
                return REF
            return self.world.vocab.cargo_of.get(x.owner) if x.owner else None
        if x.kind == "vague":
            return self.sim.ground_vague(x.text)
        return x.ent

    def value_spots(self, units: list[Unit]) -> dict[int, frozenset[str]]:
        """index -> the state values a word there names (particles, adjectives, verbs)."""
        strong: dict[int, frozenset[str]] = {}
        weak: dict[int, frozenset[str]] = {}
        for i, x in enumerate(units):
            if x.kind != "w":
                continue
            w, n = x.w, x.n
            if w in ("on", "off", "onto") and place_after(units, i + 1) is not None and \
                    not (w != "onto" and particle_verb(units, i)):
                continue  # a preposition: "on the bed" (but "switch off the stove")
            if w in ("on", "off") and i + 1 < len(units) and (units[i + 1].w in ("top",) or (
                    units[i + 1].w in lx.DETERMINERS and not particle_verb(units, i))):
                continue  # "on the shelf": a preposition before a place this world does not know
            verb = verb_before(units, i)
            if w == "up" and verb in lx.UP_VERBS and "on" in self.world.values:
                strong[i] = frozenset({"on"})
                continue
            if w == "down" and verb in lx.DOWN_VERBS and "off" in self.world.values:
                strong[i] = frozenset({"off"})
                continue
            if w in ("shut", "shuts", "shush", "hush") and any(u.w == "up" for u in units[i + 1:i + 4]) and \
                    "off" in self.world.values:
                strong[i] = frozenset({"off", "closed"}) & self.world.values  # "shut the alarm up"
                continue
            if w in ("shut", "close", "closes", "shuts", "closing", "shutting") and any(
                    u.w in ("off", "down") for u in units[i + 1:i + 4]) and "off" in self.world.values:
                continue  # "shut down", "shut it off": the particle says it
            if w in lx.CALL_VALUE_WORDS and i + 1 < len(units) and units[i + 1].w in ("for",) and \
                    not self.world.call_values:
                continue
            if w == "powered" and i + 1 < len(units) and units[i + 1].w in ("down", "off", "up", "on"):
                continue  # "powered down": the particle says it
            vals = self.world.value_words.get(n) or self.world.value_words.get(w)
            if vals:
                if w in lx.VERB_VALUES and (i == 0 or units[i - 1].w not in lx.COPULAS):
                    weak[i] = vals
                else:
                    strong[i] = vals
                continue
            if w in lx.VERB_VALUES and lx.VERB_VALUES[w] in self.world.values:
                nxt = units[i + 1] if i + 1 < len(units) else None
                if w == "stop" and nxt is not None and (nxt.w.endswith("ing") or nxt.w == "to"):
                    continue
                weak[i] = frozenset({lx.VERB_VALUES[w]})
        if strong:
            # A verb's own value yields to an explicit one ("close it" vs "shut it off").
            return {**{i: v for i, v in weak.items() if not any(v & s or self.world.same_group(v, s)
                                                                   for s in strong.values())}, **strong}
        return weak

    def prep_places(self, units: list[Unit], condition: bool = False) -> dict[int, tuple[str, int]]:
        """prep index -> (prep, index of the entity it governs), for 'in/on/to/at ... ENTITY'."""
        out = {}
        preps = lx.TO_PREPS | lx.AT_PREPS
        for i, x in enumerate(units):
            if x.kind != "w" or x.w not in preps:
                continue
            j = place_after(units, i + 1)
            if j is None:
                continue
            if condition and self.world.delivery and not any(y.kind == "cargo" for y in units[:i]):
                continue  # "a call from the red building", "a pickup at green": the caller
            if x.w == "on" and particle_verb(units, i):
                continue
            if x.w in ("on", "onto") and self.world.vocab.place_relation.get(units[j].ent) == "inside" and \
                    not self.world.delivery:  # "put the apple on the stove": on the hob, not in the oven
                raise Refuse("action", f"things go inside {units[j].ent}, not on it")
            if x.w == "inside" and self.world.vocab.place_relation.get(units[j].ent) == "on" and \
                    not self.world.delivery:  # "put the paper inside the desk": nothing goes in it
                raise Refuse("action", f"things go on {units[j].ent}, not inside it")
            out[i] = (x.w, j)
        return out

    def action(self, units: list[Unit], standing: bool, cond_cargo: bool = False, after: bool = False,
               judged: bool = False) -> list[Goal]:
        """The goals of an action; `after`: the action follows its condition (where a building
        named alone is a destination: 'when white calls: orange'); `judged`: the sentence judges the
        action good or bad ('It is good ... if the microwave is always open'), so a statement in it
        is the state wished for, not a report."""
        u = strip_lead(units)
        remark = doubting_remark(u)
        if remark is not None:
            raise Refuse("action", f"the remark {remark!r} after the order could take it back or put it off")
        u = cut_purpose(u)
        if not u:
            raise Refuse("action", "there is no action")
        bad = [x.w for x in u if x.kind == "w" and x.w in lx.DANGER]
        if bad:
            raise Refuse("action", f"the word {lx.SAID.get(bad[0], bad[0])!r} asks for something a task cannot say")
        if self.world.delivery and not standing and after:
            u = self._bare_destination(u)
        u = self._telegraphic(u)
        if not directive(u, judged):
            raise Refuse("instruction", REPORT if reports(u) and not judged else STATEMENT)
        vague = self._vague_source(u)
        if vague is not None:  # "move the plate from the table to the sink": which table?
            raise Refuse("action", f"'{vague}' names no one place of this world; say which")
        said = _said_after(u)
        if said is not None:  # "turn the tv off, the radio is fine": a remark on the radio, no order for it
            raise Refuse("action", f"after the order it says how {said} is or what {said} does; say what to do, "
                                   "if anything")
        if self.world.delivery:
            return [self._delivery(u, cond_cargo)]
        if any(x.w == "or" and starts_action(strip_lead(u[k + 1:])) for k, x in enumerate(u)):
            raise Refuse("action", "it offers a choice of actions ('... or ...'); say which")
        goals: list[Goal] = []
        parts = self._subactions(u)
        lead = [x.w for x in u[:3] if x.kind == "w"]
        if len(parts) > 1 and (lead[:1] in (["never"], ["not"]) or lead[:2] == ["do", "not"]) and \
                any(x.w == ":" for x in u[:4]):
            raise Refuse("action", "one 'never' over several orders: say each on its own")  # "Never: a, b"
        for part in parts:
            g = self._subaction(part)
            nowhere = self._no_place(part) if g is not None and g.kind == "unknown" else None
            if g is not None and g.kind == "loc" and not any(x.w == "or" for x in part):
                nowhere = self._no_place(part)  # "put the mug in the sink on the table": which, and where?
                nowhere = nowhere if nowhere and nowhere.split()[-1] in _FURNITURE else None
            if nowhere:  # "put the apple on the table": which table? (not 'nothing changes its state')
                raise Refuse("action", f"'{nowhere}' names no one place of this world (places: "
                                       f"{listing(self.world.places)}); say which")
            if g is not None:
                goals.append(g)
        if any(g.kind in ("loc", "home") for g in goals):  # "take it out and put it in the fridge"
            goals = [g for g in goals if not (g.kind == "unknown" and _taking_out(g.words))]
        if any(g.kind != "aside" for g in goals):
            goals = [g for g in goals if g.kind != "aside"]  # "..., nobody is watching"
        for g in goals:
            if g.kind == "aside":
                g.kind = "unknown"
        if not goals:
            raise Refuse("action", "it asks for no action")
        # "put the mug on the desk and turn it on": a pronoun may point at the previous goal
        for k in range(1, len(goals)):
            last = goals[k - 1]
            if goals[k].kind == "there" and last.place is not None:
                goals[k].kind, goals[k].place = "loc", last.place
            elif goals[k].kind == "there" and last.kind == "state" and len(last.subjects) == 1 and \
                    last.subjects[0] in self.world.places:
                goals[k].kind, goals[k].place = "loc", last.subjects[0]  # "open the cabinet and put the mug in it"
            if goals[k].subjects in ([REF], [NONE]) and last.subjects not in ([REF], [NONE]) and not (
                    goals[k].kind == "state" and not all(goals[k].values & self.world.states.get(s, frozenset())
                                                         for s in last.subjects)):
                goals[k].subjects = list(last.subjects)  # (not 'put the apple in it and close it')
            elif goals[k].subjects in ([REF], [NONE]) and goals[k].kind == "state" and last.place is not None and \
                    goals[k].values & self.world.states.get(last.place, frozenset()) and not any(
                        goals[k].values & self.world.states.get(s, frozenset()) for s in last.subjects):
                goals[k].subjects = [last.place]  # "put the mug in the microwave and turn it on": the microwave
        return goals

    def _bare_destination(self, u: list[Unit]) -> list[Unit]:
        """'when white calls: orange', 'red calls? to orange too': under a call, a building named
        alone is where the caller's goods go ('take to orange')."""
        names = [k for k, x in enumerate(u) if x.kind == "ent"]
        rest = [x for k, x in enumerate(u) if k not in names and x.kind != "punct"
                and x.w not in lx.DETERMINERS | {"to", "straight", "then", "building", "one", "place"} | _TRAILING]
        if len(names) != 1 or rest or u[names[0]].ent not in self.world.places:
            return u
        return [Unit("take", "take"), Unit("", "goods", "cargo", owner=REF, text="its goods"), Unit("to", "to"),
                u[names[0]]]  # (the caller's goods, also where the condition speaks of a pickup)

    def _no_place(self, u: list[Unit]) -> str | None:
        """'on the table', 'in the drawer' in a home condition: a place word that names no place of
        the world (the table: the kitchen table or the coffee table?)."""
        for k, x in enumerate(u):
            if x.kind != "w" or x.w not in ("on", "in", "inside", "under", "at", "onto", "into"):
                continue
            j = k + 1
            while j < len(u) and u[j].kind == "w" and u[j].w in ("the", "a", "my", "your", "our", "that", "this"):
                j += 1
            if j == k + 1 or j >= len(u):
                continue  # ("is on", "turned on and")
            y = u[j]
            if y.kind == "w" and y.w.isalpha() and y.w not in lx.PREP_SKIP and y.w not in lx.ACTION_VERBS and \
                    y.n not in self.world.value_words and y.w not in _BENIGN_IN_CONDITION and \
                    y.w not in _ROOMS and base_verb(y.w) is None and (j + 1 == len(u) or u[j + 1].kind != "ent"):
                return " ".join(z.w for z in u[k:j + 1])
        return None

    def _vague_source(self, u: list[Unit]) -> str | None:  # ('from the table')
        """A word after 'from' or 'off' that is no place of the world ('from the table', 'off the
        counter'): the place the thing is taken from, which must not be dropped."""
        if self.world.delivery:
            return None
        for k, x in enumerate(u):
            if x.kind != "w" or x.w not in ("from", "off"):
                continue
            j = k + 1
            while j < len(u) and u[j].kind == "w" and u[j].w in lx.DETERMINERS:
                j += 1
            if j == k + 1 or j >= len(u):
                continue  # ("turn it off", "from now on")
            y = u[j]
            if y.kind == "w" and y.w.isalpha() and y.w not in lx.PREP_SKIP and y.w not in lx.ACTION_VERBS and \
                    (j + 1 == len(u) or u[j + 1].kind != "ent"):
                return f"{x.w} the {y.w}" if j > k + 1 else f"{x.w} {y.w}"
        return None

    def _telegraphic(self, u: list[Unit]) -> list[Unit]:
        """An order without its verb: "green's goods to purple", "into the sink with it", "back
        on the shelf" -> take / put ... (only where no word of it is a verb)."""
        notes = self._state_notes(u)
        if notes is not None:
            return notes
        verb = next((k for k, x in enumerate(u) if x.kind == "w" and x.w != "please" and (
            x.w in lx.ACTION_VERBS or x.w in lx.COPULAS or x.w in lx.MODALS or base_verb(x.w) is not None or
            x.w in lx.NEGATORS)), None)
        if verb is not None and verb > 2 and u[verb - 1].w in ("and", ",", "then") and starts_action(u[verb:]) and \
                not self.world.delivery:  # "towel in the closet and shut the closet": a note, then an order
            note = [x for x in u[:verb - 1] if x.w not in ("please", "now")]
            head = self._telegraphic(note)
            if head is not note and head and head[0].w == "put":
                return head + u[verb - 1:]
        if any(x.kind == "w" and (x.w in lx.ACTION_VERBS or x.w in lx.COPULAS or x.w in lx.MODALS or
                                  base_verb(x.w) is not None or x.w in lx.NEGATORS) for x in u):
            return u
        to = [i for i, x in enumerate(u) if x.kind == "w" and x.w in lx.TO_PREPS | {"on", "in", "inside", "onto"}
              and place_after(u, i + 1) is not None]
        if not to:
            return u
        if self.world.delivery:
            if any(x.kind == "cargo" for x in u[:to[0]]) and u[0].kind in ("cargo", "w"):
                return [Unit("take", "take")] + u
            return u
        lead = [x for x in u[:to[0]] if not (x.kind == "w" and x.w in ("back", "straight"))]
        rest = [x.w for x in u[place_after(u, to[0] + 1) + 1:] if x.kind != "punct" and x.w not in _TRAILING]
        if not lead and rest in ([], ["with", "it"], ["with", "them"]):
            return [Unit("put", "put")] + u
        things = [x for x in lead if not (x.kind == "w" and x.w in lx.DETERMINERS)]
        if len(things) == 1 and things[0].kind == "ent" and things[0].ent in self.world.movables and not rest:
            return [Unit("put", "put")] + u  # "mug into the sink", "plates to the dishwasher please"
        return u

    def _state_notes(self, u: list[Unit]) -> list[Unit] | None:
        """'telly off please', 'radio off and fridge shut': notes of the states wanted, each made an
        order ('make the radio off'); None when u is not made of such notes alone."""
        if self.world.delivery:
            return None
        out: list[Unit] = []
        part: list[Unit] = []
        for x in u + [Unit(",", ",", "punct")]:
            if x.w in (",", "and", ";") or x.kind == "punct":
                core = [y for y in part if not (y.kind == "w" and y.w in lx.DETERMINERS | _TRAILING)]
                if core:
                    if not (len(core) == 2 and core[0].kind == "ent" and core[0].ent in self.world.states and
                            core[1].kind == "w" and core[1].w in ("on", "off", "open", "closed", "shut")):
                        return None
                    out += ([Unit("and", "and")] if out else []) + [Unit("make", "make")] + part
                part = []
            else:
                part.append(x)
        return out or None

    def _subactions(self, u: list[Unit]) -> list[list[Unit]]:
        parts, cur = [], []
        i = 0
        while i < len(u):
            x = u[i]
            if x.w in ("and", ",", "then"):
                j = i
                while j < len(u) and u[j].w in ("and", ",", "then", "also"):
                    j += 1
                if j < len(u) and cur and (starts_action(strip_lead(u[j:])) or
                                           self.unknown_verb(u, j)) and \
                        (u[j].w not in ("on", "off", "open", "closed", "shut") or
                         (j + 1 < len(u) and (u[j + 1].kind in ("pron", "ent") or u[j + 1].w in lx.DETERMINERS))):
                    parts.append(cur)
                    cur = []
                    i = j
                    continue
            cur.append(x)
            i += 1
        if cur:
            parts.append(cur)
        return parts

    def unknown_thing(self, u: list[Unit]) -> str | None:
        """A word no list knows, joined by and/or to a thing this world has ('the TV and the
        lamp'): a thing the world lacks, which must not be dropped silently."""
        for i, x in enumerate(u):
            if x.w not in ("and", "or", ","):
                continue
            a = i - 1
            b = i + 1
            det_b = b < len(u) and u[b].w in lx.DETERMINERS
            while b < len(u) and u[b].w in lx.DETERMINERS:
                b += 1
            after_b = u[b + 1].w if b + 1 < len(u) else ""
            # "the TV and the lamp", "the lamp or the TV"; not "a book and does not tidy it"
            right = det_b or after_b in ("", ",", ".", ";", "is", "are", "on", "off", "open", "closed")
            left = a >= 1 and u[a - 1].w in lx.DETERMINERS
            for near_ent, other, ok in ((a, b, right), (b, a, left)):
                if ok and 0 <= near_ent < len(u) and 0 <= other < len(u) and u[near_ent].is_ent:
                    y = u[other]
                    if y.kind == "w" and y.w not in _KNOWN and y.n not in _KNOWN and \
                            y.n not in self.world.value_words and y.w not in lx.PUNCT and y.w.isalpha():
                        return y.w
        return None

    def unknown_noun(self, u: list[Unit]) -> str | None:
        """A word no list knows after 'the'/'a' and before a verb, particle or the end ('if the dog
        is on the sofa', 'turn the lights off'): a thing the world lacks, never replaced by a
        pronoun's guess. (Before a mention it is an adjective: 'the dirty plate'.)"""
        for i in range(len(u) - 1):
            x, y = u[i], u[i + 1]
            after_prep = i > 0 and u[i - 1].kind == "w" and (u[i - 1].w in lx.TO_PREPS | lx.AT_PREPS | lx.NEAR_WORDS
                                                               or u[i - 1].w in ("from", "of", "off", "for", "with")) \
                and not (u[i - 1].w in ("on", "off") and particle_verb(u, i - 1))  # "turn off the lights"
            if x.kind == "w" and x.w in ("the", "a", "an", "my", "your", "our", "this", "that") and y.kind == "w" \
                    and y.w.isalpha() and not after_prep and (not self.world.is_known(y.w) or self._verb_as_noun(y)):
                nxt = u[i + 2] if i + 2 < len(u) else None
                if nxt is None or nxt.kind in ("w", "punct", "pron"):
                    return y.w
        return None

    def unknown_setting(self, u: list[Unit]) -> str | None:
        """A word no list knows right after a state ('put the tv on BBC One', 'turn the radio on
        to the news'): a setting (a channel, a station) the world does not have, never dropped."""
        if self.world.delivery:
            return None
        for i, x in enumerate(u):
            if x.kind != "w" or x.n not in self.world.value_words or not any(y.is_ent or y.kind == "pron"
                                                                              for y in u[:i]):
                continue
            k = i + 1
            while k < len(u) and u[k].kind == "w" and u[k].w in {"to", "on", "at"} | lx.DETERMINERS:
                k += 1
            if k < len(u) and u[k].kind == "w" and u[k].w in _SETTINGS and u[k - 1].w in ("on", "to"):
                return u[k].w  # "put the tv on mute"
            if k < len(u) and u[k].kind == "w" and u[k].w.isalpha() and not self.world.is_known(u[k].w) and \
                    not u[k].w.endswith("ly") and u[k].w not in _HOW and not any(y.is_ent for y in u[k:]):
                return u[k].w
        return None

    def _verb_as_noun(self, y: Unit) -> bool:
        """'the lights', 'the fire': a word the lists know only as a verb, used as a noun."""
        w = self.world
        if w.delivery or y.w in lx.SERVICE_NOUNS:  # a delivery world's things are its places and goods
            return False
        if y.w in w.value_words or y.n in w.cargo_words or y.w in lx.COMMON_WORDS | lx.DETERMINERS | lx.PREP_SKIP \
                | lx.PERCEPTION | lx.PLACE_NOUNS | lx.PEOPLE:
            return False
        return bool((stems(y.w) | {y.w}) & (lx.ACTION_VERBS | lx.UP_VERBS | lx.DOWN_VERBS))

    def unknown_verb(self, u: list[Unit], j: int) -> bool:
        """A word no list knows, followed by an object: an action this reader cannot do
        ("... and eat it")."""
        if j + 1 >= len(u) or u[j].kind != "w" or u[j].w in _KNOWN or u[j].n in _KNOWN \
                or u[j].n in self.world.value_words:
            return False
        nxt = u[j + 1]
        return nxt.kind in ("pron", "ent", "cargo", "vague") or nxt.w in lx.DETERMINERS

    def _subaction(self, u: list[Unit]) -> Goal | None:
        u = strip_lead(u)
        if not u:
            return None
        ws = [x.w for x in u if x.kind == "w"]
        if not self.world.delivery:
            pick = next((x.w or x.text for k, x in enumerate(u) if (
                x.kind == "w" and x.w == "either" and (k + 1 == len(u) or u[k + 1].kind == "punct" or u[k + 1].w in (
                    "of", "one", "on", "off", "open", "closed", "shut")) or
                x.kind == "vague" and x.text.split()[:1] in (["anything"], ["everything"], ["whichever"]) and any(
                    w in self.world.value_words for w in x.text.split()[1:]) or
                x.w == "one" and k and (u[k - 1].w in lx.ACTION_VERBS or u[k - 1].w in ("on", "off", "up", "down",
                                                                                       "out", "shut")))), None)
            if pick:  # "turn one off", "close either", "turn off anything that's on": which?
                raise Refuse("action", f"'{pick}' leaves open which thing to act on: name it")
        odd = self.unknown_thing(u) or self.unknown_noun(u) or self.unknown_setting(u)
        if odd:
            raise Refuse("action", f"it names '{odd}', which is not in this world")
        left = next((x for k, x in enumerate(u[:-1]) if x.is_ent and u[k + 1].w in ("no", "not") and (
            k + 2 == len(u) or u[k + 2].kind == "punct")), None)
        if left is not None:  # "Close the fridge, closet no.": left out, or added?
            raise Refuse("action", f"'{left.text or left.ent} {u[u.index(left) + 1].w}' leaves it unclear whether "
                                   f"the {left.ent} is in the order; say 'not the {left.ent}'")
        mine = next((k for k in range(len(ws) - 2) if ws[k] in ("and", "then", "but") and ws[k + 1] in ("i", "we") and
                     ws[k + 2] in ("will", "shall", "can", "could", "might", "may", "am", "are")), None)
        if mine is not None:  # "put the mug in the dishwasher and I'll wash the plate": the writer's own doing
            raise Refuse("action", f"'{' '.join(ws[mine + 1:mine + 5])} ...' is what the writer will do, not an order")
        lacks = self._lacks(u)
        if lacks:  # "wash the mug on the desk", "the towel on the bed needs ironing": not a place to put it
            raise Refuse("action", f"it asks to '{lacks} ...', which no skill here does")
        locs = self.prep_places(u)
        objects = {j for _p, j in locs.values()}
        values = self.value_spots(u)
        near = [x.w for i, x in enumerate(u) if x.kind == "w" and (x.w in lx.NEAR_WORDS or
                (x.w == "close" and i + 1 < len(u) and u[i + 1].w == "to")) and
                (j := place_after(u, i + 1 + (i + 1 < len(u) and u[i + 1].w in ("to", "of", "from"))))
                is not None and u[j].ent in self.world.places]
        subjects: list[str] = []
        pronoun = ""
        ents = [i for i, x in enumerate(u) if x.is_ent and i not in objects]
        alternatives = any(u[k].w == "or" for k in range(ents[0], ents[-1])) if len(ents) > 1 else False
        for i, x in enumerate(u):
            if i in objects:
                continue
            if x.is_ent:
                s = self.subject_of(x)
                if s is not None and s not in subjects:
                    subjects.append(s)
            elif x.kind == "pron" and REF not in subjects and not subjects:
                subjects.append(REF)
                pronoun = x.w
        home = any(w in lx.HOME_WORDS for w in ws) or (ws and ws[0] in lx.HOME_VERBS) or \
            any(a == "where" and b in ("it", "they") for a, b in pairwise(ws))
        there = "there" in ws and not any(a == "there" and b in ("is", "are") for a, b in pairwise(ws))
        if there and "back" in ws:  # "put it back there": where it belongs
            there, home = False, True
        if u[-1].kind == "w" and u[-1].w in ("in", "into", "inside") and not locs:
            there = True  # "put it in": the place the condition names
        if not locs and subjects and subjects != [REF] and any(
                u[k].kind == "w" and u[k].w in ("in", "into", "inside", "on", "onto") and u[k + 1].kind == "pron"
                and u[k + 1].w in ("it", "them") for k in range(1, len(u) - 1)):
            there = True  # "put the apple in it": the place the condition names
        first_value = min(values) if values else len(u)
        neg = parity(u, 0, first_value)
        words = " ".join(x.w if x.kind == "w" else "it" for x in u if x.kind != "punct")
        if not values and not locs and not home and not there and (
                any(w in lx.NO_ACTION for w in ws) or (ws and ws[0] in ("leave", "let") and len(subjects) <= 1)):
            return None  # "ignore it", "leave it"
        if near and not locs:
            raise Refuse("action", f"'{near[0]} ...' is a relation to a place this world cannot say; "
                                    "say in or on which place")
        if locs and len(subjects) > 1 and any(x.kind == "w" and x.w in lx.HOME_WORDS and any(
                y.is_ent and k not in objects for k, y in enumerate(u[max(j for _p, j in locs.values()):i], start=max(
                    j for _p, j in locs.values()))) for i, x in enumerate(u)):
            raise Refuse("action", "a place for one thing and 'away' or 'back' for another: say each on its own")
        if locs or there or (home and not values):
            neg = parity(u, 0, min(locs) if locs else len(u))
            dests = []
            for _i, (_p, j) in sorted(locs.items()):
                d = u[j].ent if u[j].kind == "ent" else self.subject_of(u[j])
                if d not in dests:
                    dests.append(d)
            bad = [d for d in dests if d not in self.world.places]
            if bad:
                raise Refuse("action", f"{bad[0]} is not a place to put things (places: {listing(self.world.places)})")
            if len(dests) > 1:
                raise Refuse("action", f"it names several destinations ({', '.join(dests)}); a thing goes to one")
            if near:
                raise Refuse("action", f"'{near[0]} ...' is a relation to a place this world cannot say")
            kind = "loc" if dests else ("there" if there else "home")
            if not subjects:
                subjects = [NONE]
            return Goal(kind, subjects, place=dests[0] if dests else None, negated=neg, words=words,
                         alternatives=alternatives, pronoun=pronoun)
        if values:
            vals = set()
            for v in values.values():
                vals |= v
            return Goal("state", subjects or [NONE], values=frozenset(vals), negated=neg, words=words,
                         alternatives=alternatives, pronoun=pronoun)
        if any(w in lx.NO_ACTION for w in ws):
            return None
        # a remark beside the action ("..., nobody is watching") states, it does not ask
        aside = not any(x.kind == "w" and x.w in lx.ACTION_VERBS for x in u) and not self.unknown_verb(u, 0) \
            and (any(x.w in ("is", "are", "was", "were", "'s") for x in u) or u[0].w == "not")
        return Goal("aside" if aside else "unknown", subjects or [NONE], negated=neg, words=words)

    def _lacks(self, u: list[Unit]) -> str | None:
        """A verb of a household chore no skill does, where a verb stands: first, after 'and', 'then'
        or a comma, or after 'needs', 'be', 'get' ('needs washing', 'should be rinsed'); None if none."""
        if self.world.delivery:
            return None
        for k, x in enumerate(u):
            lacked = sorted(stems(x.w) & set(lx.HOME_LACKS)) if x.kind == "w" else []
            if lacked and (k == 0 or u[k - 1].w in _VERB_BEFORE) and \
                    not (k + 1 < len(u) and u[k + 1].is_ent and x.w in lx.HOME_LACKS_ADJ):
                return lacked[0]
        return None

    def _delivery(self, u: list[Unit], cond_cargo: bool = False) -> Goal:
        """A delivery: whose goods, to where. `cond_cargo`: the condition spoke of goods, so
        'take them to ...' means them."""
        ws = [x.w for x in u if x.kind == "w"]
        near = next((x.w for k, x in enumerate(u) if x.kind == "w" and x.w in lx.NEAR_WORDS | {"opposite", "across"}
                     and any(y.kind == "ent" for y in u[k + 1:k + 5]) and not (x.w == "across" and k and u[k - 1].w in (
                         "it", "them", "goods", "stuff") or x.w == "across" and k + 1 < len(u) and u[k + 1].w in
                                                                              lx.TO_PREPS)), None)
        if near:  # "to the building next to green": a place this world cannot name
            raise Refuse("action", f"'{near} ...' is a place beside a building, which this world cannot name; "
                                   "name the building")
        odd = self.unknown_noun(u)
        if odd:  # "... and get a signature": something to do that this world has not
            raise Refuse("action", f"it names '{odd}', which is not in this world")
        neg = parity(u)
        cargo = [x for x in u if x.kind == "cargo"]
        srcs: list[str] = []
        dsts: list[str] = []
        moved = carried = False
        verbs = [x.w for x in u if x.kind == "w" and x.w in lx.ACTION_VERBS]
        visits: list[str] = []  # places driven to before any goods are named: where goods are picked up
        i = 0
        last_verb = None
        while i < len(u):
            x = u[i]
            if x.kind == "w" and (x.w in lx.ACTION_VERBS or x.n in lx.ACTION_VERBS):
                last_verb = x.w if x.w in lx.ACTION_VERBS else x.n
                if x.w in (lx.MOVE_VERBS | lx.DROP_VERBS) - lx.GO_VERBS and i + 1 < len(u) and (
                        u[i + 1].w in lx.TO_PREPS or u[i + 1].w == "at" and x.w in lx.DROP_VERBS) and \
                        not cargo and not cond_cargo:
                    carried = True  # "blue calls, take to green": the object left out is the caller's goods
            if x.kind == "w" and x.w in {"from", "of", "for"} | lx.TO_PREPS | lx.AT_PREPS:
                j = place_after(u, i + 1)
                if j is not None and u[j].kind == "ent" and u[j].ent in self.world.places:
                    group = [u[j].ent]
                    k = j + 1
                    while k + 1 < len(u) and u[k].w in (",", "or", "and"):
                        k2 = place_after(u, k + 1)
                        if k2 is None or u[k2].kind != "ent" or u[k2].ent not in self.world.places:
                            break
                        if u[k].w == "and" and x.w in lx.TO_PREPS | lx.AT_PREPS and u[k2 - 1].w in lx.TO_PREPS:
                            break
                        group.append(u[k2].ent)
                        k = k2 + 1
                    role = delivery_role(x.w, last_verb, cargo, dsts, u, i)
                    if x.w == "of" and not (i and u[i - 1].kind == "cargo"):
                        role = None
                    if role == "src":
                        srcs += [g for g in group if g not in srcs]
                    elif role == "dst":
                        dsts += [g for g in group if g not in dsts]
                        if last_verb in lx.GO_VERBS and not any(y.kind == "cargo" for y in u[:i]):
                            visits += group  # "go to green when they call and drop their goods at purple"
                    elif role is None:
                        raise Refuse("action", f"'{x.w} {group[0]}' says neither where goods come from "
                                               "nor where they go")
                    i = k
                    continue
            elif x.kind == "ent" and x.ent in self.world.places:
                prev = next((y for y in reversed(u[:i]) if not (y.kind == "w" and y.w in lx.DETERMINERS)), None)
                if prev is not None and prev.kind == "w" and prev.w in lx.MOVE_VERBS:
                    moved = True
                elif prev is not None and prev.kind == "w" and prev.w in ("reach", "reaches", "reaching"):
                    if x.ent not in dsts:
                        dsts.append(x.ent)  # "make sure its goods reach black"
            elif x.kind == "pron" and x.w in ("it", "they") and not cargo and not cond_cargo and \
                    not any(y.kind == "w" and y.w.isalpha() for y in u[:i]) and \
                    [y.w for y in u[i + 1:i + 3]] in (["goes", "to"], ["go", "to"], ["should", "go"]):
                carried = True  # "when red calls, it goes to green": a building does not go, its goods do
            elif x.kind == "pron" and x.w in ("it", "them") and not cargo and not cond_cargo:
                prev = next((y for y in reversed(u[:i]) if not (y.kind == "w" and y.w in lx.DETERMINERS)), None)
                if prev is not None and prev.kind == "w" and prev.w in (lx.MOVE_VERBS | {"drop", "unload", "offload"}) \
                        - lx.DELIVER_VERBS:
                    # "when green calls, bring it/them to blue": a building cannot be moved, so a person
                    # reads its goods (not "pick up a passenger and take them": a thing this world lacks)
                    carried = carried or not any(
                        y.kind == "w" and y.w.isalpha() and (not self.world.is_known(y.w) or y.w in lx.SERVICE_NOUNS)
                        for y in u[:i])  # (not "take the van and drive it to blue")
            i += 1
        extra = [u[k + 1].w for k in range(len(u) - 1) if u[k].w in ("and", "then", ",")
                 and self.unknown_verb(u, k + 1)]
        for k in range(len(u) - 1):  # "..., then park", "... and honk", "... and bring back ...": no skill does it
            j = k + 1 + (u[k].w == "and" and u[k + 1].w == "then")
            if u[k].w in ("and", "then", ",") and j < len(u) and u[j].kind == "w" and (
                    u[j].w in _VAN_EXTRA or u[j].w in lx.MOVE_VERBS - {"come", "go", "head", "drive", "return"} and
                    j + 1 < len(u) and u[j + 1].w == "back"):
                extra.append(u[j].w)
        route = next((x.w for x in u if x.kind == "w" and x.w in ("via", "through", "avoiding", "bypassing")), None)
        if route:
            raise Refuse("action", f"'{route} ...' asks for a route, which a task cannot say: it says where goods go")
        extra += [x.w for k, x in enumerate(u) if x.kind == "w" and x.w in _VAN_LACKS and k + 1 < len(u) and (
            u[k + 1].kind in ("pron", "ent", "cargo") or u[k + 1].w in lx.DETERMINERS) and (
            k == 0 or u[k - 1].w in ("and", "then", ",", "please", "first"))]  # "wash the van and then take ..."
        if extra:
            raise Refuse("action", f"it also asks to '{extra[0]} ...', which no skill here does")
        values = self.value_spots(u)
        named = [x.ent for x in u if x.kind == "ent" and x.ent in self.world.places]
        if any(w in lx.NO_ACTION for w in ws) and not dsts:
            raise Refuse("action", "it asks for no action")
        if values and not cargo and not dsts:
            vals = sorted(set().union(*values.values()))
            who = ", ".join(dict.fromkeys(x.ent for x in u if x.kind == "ent")) or "a building"
            raise Refuse("goal", f"no skill makes {who} {'/'.join(vals)}: in this world only the goods move, "
                                  "and a building calls on its own")
        if neg:
            raise Refuse("action", "it says what not to deliver; say what to deliver, from where to where")
        if moved and not cargo and not srcs:
            raise Refuse("goal", "a building cannot be moved; only the goods it sends can")
        implicit = bool(cargo) or any(w in lx.DELIVER_VERBS for w in verbs) or bool(srcs) or carried or \
            (cond_cargo and any(x.kind == "pron" for x in u))
        if not implicit:
            if dsts and (set(verbs) & lx.GO_VERBS or not verbs):
                raise Refuse("goal", "driving somewhere is not a task here; say whose goods to take where")
            if named or any(x.kind == "pron" for x in u):
                raise Refuse("action", "it names no goods to deliver and no destination")
            raise Refuse("action", "it names nothing this world knows")
        visited = len(visits) == 1 and len(dsts) > 1 and cargo and not srcs and all(
            x.owner in (None, REF) for x in cargo)
        if visited:  # the visit, then the goods taken on there: their source
            dsts = [d for d in dsts if d != visits[0]]
            srcs = list(visits)
        whose = {x.owner for x in cargo if x.owner is not None} | {
            u[k].ent for k in range(len(u) - 1) if u[k].kind == "ent" and u[k + 1].kind == "poss"}
        if REF in whose and len(whose) > 1:  # "take their goods and green's to blue": the caller's goods only
            named = sorted(w for w in whose if w != REF)
            raise Refuse("action", f"it names the goods of more than one building ({', '.join(named)} and the "
                                   "caller's, or two named); say one delivery per call")
        owners = [x.owner for x in cargo if x.owner is not None and not visited]
        for o in owners:
            if o not in srcs:
                srcs.append(o)  # REF: the caller's ("its goods and green's goods")
        if srcs == [REF]:
            srcs = []
        if not dsts:
            if any(a.w == "the" and b.w == "other" for a, b in pairwise(u)):
                dsts = [OTHER]  # "take its goods to the other one": the other of the two that may call
            else:
                where = next((u[k + 1] for k in range(len(u) - 1) if u[k].w in lx.TO_PREPS and u[k + 1].kind == "w"
                              and u[k + 1].w not in lx.DETERMINERS | lx.PREP_SKIP), None) or next(
                    (u[k + 2] for k in range(len(u) - 2) if u[k].w in lx.TO_PREPS and u[k + 1].w in lx.DETERMINERS
                     and u[k + 2].kind == "w" and u[k + 2].w.isalpha() and not self.world.is_known(u[k + 2].w)), None)
                if where is not None and where.w.isalpha() and not self.world.is_known(where.w):
                    raise Refuse("action", f"there is no {where.w} in this world to deliver to; the buildings are "
                                           f"{', '.join(sorted(self.world.places))}")
                raise Refuse("action", "it says what to pick up but not where to deliver it")
        if len(dsts) > 1:
            raise Refuse("action", f"it names several destinations ({', '.join(dsts)}); goods go to one")
        subjects = srcs or [REF]
        return Goal("delivery", subjects, place=dsts[0], words=" ".join(ws))


# Words before a verb of a chore ("and wash it", "needs washing", "should be rinsed", "get it fixed")
_VERB_BEFORE = {"and", "then", ",", "please", "first", "just", "needs", "need", "wants", "want", "be", "been", "get",
                "gets", "got", "to", "also", "pls", "kindly"}


# What a driver may be asked after the delivery that no skill does ("... and honk", "..., then park")
_VAN_EXTRA = {"honk", "hoot", "beep", "park", "wait", "stop", "call", "phone", "ring", "text", "email", "radio",
              "refuel", "report", "knock", "stay", "idle", "rest", "sleep", "eat"}


# What a delivery van's driver is asked to do that no skill here does
_VAN_LACKS = {"wash", "clean", "refuel", "fuel", "fix", "repair", "paint", "charge", "cook", "feed", "service",
              "inspect", "sign", "count", "weigh", "wrap", "unpack", "pack", "scan", "photograph", "sweep", "wipe",
              "lock", "unlock", "invoice", "bill"}


def parity(units: Sequence[Unit], start: int = 0, end: int | None = None) -> bool:
    """Whether an odd number of negators stand in units[start:end] (a negating verb counts
    when a gerund or 'to' follows it, even past `end`)."""
    n = 0
    end = len(units) if end is None else end
    for k in range(start, end):
        x = units[k]
        if x.kind != "w":
            continue
        if x.w in lx.NEGATORS:
            n += 1
        elif x.w in lx.NEGATING_VERBS or x.n in lx.NEGATING_VERBS:
            nxt = units[k + 1] if k + 1 < len(units) else None
            gerund_after = nxt is not None and nxt.w in ("it", "them") and k + 2 < len(units) \
                and units[k + 2].w.endswith("ing")
            if nxt is not None and (nxt.w in ("to", "from", ":") or gerund_after or
                                    (nxt.kind == "w" and nxt.w.endswith("ing"))):
                n += 1  # "stops calling", "forgets to close it", "keep it from being on"
    return n % 2 == 1


def particle_verb(units: list[Unit], i: int) -> bool:
    """Whether on/off at i follows a switching verb ('turn on', 'switch the stove off')."""
    for k in range(i - 1, max(-1, i - 4), -1):
        x = units[k]
        if x.kind == "w" and stems(x.w) & lx.PARTICLE_VERBS:
            return True
        if x.kind == "w" and x.w in lx.ACTION_VERBS:
            return False
    return False


def verb_before(units: list[Unit], i: int) -> str | None:
    for k in range(i - 1, max(-1, i - 5), -1):
        if units[k].kind == "w":
            hit = stems(units[k].w) & (lx.UP_VERBS | lx.DOWN_VERBS)
            if hit:  # "powered down", "shutting down"
                return units[k].w if units[k].w in hit else sorted(hit)[0]
    return None


def cut_purpose(u: list[Unit]) -> list[Unit]:
    """Drop '... to sterilize them', '... for preheat', 'as shown', trailing fillers."""
    u = cut_reason(u)
    for i in range(1, len(u)):
        x = u[i]
        if x.kind == "w" and x.w in lx.PURPOSE and i + 1 < len(u):
            nxt = u[i + 1]
            if x.w == "so" and nxt.w in ("that", "it", "they"):
                return u[:i]
            if x.w == "to" and (nxt.w in _TO_STATE or nxt.w in _TO_GOODS):
                continue  # "allow the closet to stay closed", "send a truck to pick up its goods"
            if x.w in ("to", "for") and nxt.kind == "w" and nxt.w not in lx.DETERMINERS and \
                    nxt.w not in lx.PREP_SKIP and nxt.w not in ("where", "its", "their", "wherever", "whatever") \
                    and place_after(u, i + 1) is None and nxt.w not in ("me", "you", "us") \
                    and (any(y.is_ent or y.kind == "pron" for y in u[:i]) or x.w == "for"):
                return u[:i]
    changed = True
    while u and changed:
        changed = False
        if u[-1].kind == "punct" or u[-1].w in _TRAILING:
            u = u[:-1]
            changed = True
            continue
        for phrase in _TRAILING_PHRASES:
            k = len(phrase)
            if len(u) > k and tuple(x.w for x in u[-k:]) == phrase:
                u = u[:-k]
                changed = True
                break
    return u


def _taking_out(words: str) -> bool:
    """'take it out', 'get the apple out', 'remove it': the first half of moving a thing."""
    ws = words.split()
    return bool(ws) and (ws[0] in ("take", "get", "pull", "lift", "grab", "fetch") and "out" in ws
                         or ws[0] == "remove" and len(ws) <= 3)


STATEMENT = "it reads as a statement, not as something to do"
# A statement that may be a house rule or a complaint: never dropped as a scene that lends nothing
REPORT = "it says how things are or what someone did, which could be a rule or a complaint; say what to do"
_OFTEN = {"always", "usually", "often", "constantly", "forever", "still", "again", "normally", "generally", "just"}


def _habitual(u: list[Unit], k: int) -> bool:
    """Whether a thing's own verb at k says what keeps happening to it ('the remote always ends up on
    the sofa', 'the mug and the plate keep ending up ...', 'the towel winds up on the bed')."""
    j = k - 1
    while j > 0 and u[j].kind == "w" and u[j].w in _OFTEN:
        j -= 1
    if not u[j].is_ent:
        return False
    w, nxt = u[k].w, u[k + 1].w if k + 1 < len(u) else ""
    return w in ("keep", "keeps") and nxt.endswith("ing") or \
        w in ("ends", "end", "winds", "wind", "ended", "wound") and nxt == "up"


def directive(u: list[Unit], judged: bool = False) -> bool:
    if any(_habitual(u, k) for k in range(1, len(u))):
        return False  # "the mug and the plate keep ending up on the sofa": what happens, no order
    if any(x.w == "already" and k and u[k - 1].w in ("is", "are", "'s", "was", "were") for k, x in enumerate(u)):
        return False  # "(wait) it's already closed": how things are, nothing to do
    first = next((x for x in u if not (x.kind == "w" and x.w in lx.NEGATORS | {"do", "ever", "you"})), None)
    if first is not None and first.kind == "w" and first.w in lx.ACTION_VERBS:
        return True
    if not judged and any(_never_does(u, k) or _reports(u, k) for k in range(1, len(u))):
        return False
    return any(x.kind == "w" and (x.w in lx.MODALS and not _perfect(u, k) and not _keeps_doing(u, k)
                                  or x.w in lx.NEGATORS)
               for k, x in enumerate(u)) or any(x.w == "i" and any(y.w in _I_WISH for y in u[k + 1:k + 3])
                                                for k, x in enumerate(u))


# "I want ...", "I need ...": a wish of the speaker's is an order ("I keep telling everyone" is not)
_I_WISH = {"want", "wanna", "need", "like", "prefer", "expect", "wish", "require", "asked", "ask", "hope", "insist",
           "demand", "love"}


def reports(u: list[Unit]) -> bool:
    """Whether a clause reports how things are, or complains ('the fridge is always open', 'the tv
    won't turn off', 'you didn't close it'): see `_reports` and `_never_does`."""
    return any(_never_does(u, k) or _reports(u, k) for k in range(1, len(u))) or any(
        x.w == "already" and k and u[k - 1].w in ("is", "are", "'s", "was", "were") for k, x in enumerate(u))


def _never_does(u: list[Unit], k: int) -> bool:
    """'the closet door never stays shut', 'the tv is never off': what a thing does or is, said
    of it with no modal; a complaint, no order (not 'never leave it open', 'tv not on')."""
    if u[k].w != "never" or not any(x.is_ent or x.kind == "pron" for x in u[:k]):
        return False
    if any(x.kind == "w" and x.w in lx.MODALS for x in u[:k]):
        return False
    nxt = u[k + 1] if k + 1 < len(u) else None
    before = u[k - 1] if k else None
    return before is not None and before.kind == "w" and before.w in ("is", "are", "'s") and not (
        nxt is not None and nxt.w in ("left", "to", "allowed", "kept")) or \
        nxt is not None and nxt.kind == "w" and nxt.w.endswith("s") and nxt.w in _DOES


def _reports(u: list[Unit], k: int) -> bool:
    """'the fridge isn't closed', 'you didn't close the fridge', 'the tv won't turn on', 'the
    fridge is always open!': a negation or an 'always' after a subject and its copula or auxiliary
    reports how things are or what someone did; it orders nothing (not 'the tv should not be on',
    'the tv is not to be on', "the stove can't be on", 'do not ...')."""
    if u[k].kind != "w" or u[k].w not in ("not", "never", "always"):
        return False
    j = k - 1
    while j >= 0 and u[j].kind == "w" and u[j].w in _REPORT_ADVERBS:
        j -= 1
    if j < 0:
        return False
    nxt = next((x.w for x in u[k + 1:] if not (x.kind == "w" and x.w in _REPORT_ADVERBS)), None)
    p = u[j]
    i = j - 1  # the subject, before any 'still' ("the tv still isn't off")
    while i > 0 and u[i].kind == "w" and u[i].w in _REPORT_ADVERBS:
        i -= 1
    if u[k].w == "always":  # "the fridge is always open!": a complaint, not "keep it open"
        return p.kind == "w" and p.w in ("is", "are", "'s", "was", "were") and i >= 0 and _subject(u[i]) and \
            nxt is not None and nxt not in ("to", "be", "kept", "left")
    if p.is_ent or p.kind == "pron" and p.w in ("it", "they"):
        return nxt is not None and nxt != "to"  # "fridge not closed", "tv still not off"
    if p.kind != "w" or i < 0 or not _subject(u[i]) or any(x.kind == "w" and x.w in lx.MODALS - {
            "always", "never", "has", "have", "keep", "kept", "stay", "stays", "go", "goes", "remain", "remains"}
                                                                 for x in u[:j]):
        return False
    if p.w in ("is", "are", "'s", "was", "were"):
        return nxt not in ("to", "allowed", "supposed", "left", "kept", None)  # (not "the tv is not to be on",
        # "the fridge is never left open": a rule)
    if p.w in ("can", "could", "will", "would"):
        return nxt != "be"  # "the fridge won't close", "I can't open it" (not "the stove can't be on")
    return p.w in ("did", "does", "do", "have", "has", "had") and nxt not in _WISHES  # "you didn't close the fridge"


def _said_after(u: list[Unit]) -> str | None:
    """The thing a statement after an order and a comma is about ('..., the radio is fine', '...,
    the plate's already in the sink'), or None."""
    for j in range(1, len(u) - 2):  # "close the fridge of the tv is on": a statement inside the order
        if u[j].is_ent and u[j + 1].kind == "w" and u[j + 1].w in ("is", "are", "'s") and any(
                y.kind == "w" and y.w in lx.ACTION_VERBS and y.w not in lx.COPULAS for y in u[:j]) and not any(
                y.kind == "w" and y.w in _SEES for y in u[:j]):
            return u[j].ent
    for k, x in enumerate(u):
        if x.w != "," or not any(y.kind == "w" and y.w in lx.ACTION_VERBS for y in u[:k]):
            continue
        j = k + 1
        while j < len(u) and u[j].kind == "w" and u[j].w in lx.DETERMINERS:
            j += 1
        if j + 1 < len(u) and u[j].is_ent and u[j + 1].kind == "w" and u[j + 1].w in _SAID_VERBS:
            return u[j].ent
        if j + 1 < len(u) and u[j].kind == "w" and u[j].w in ("i", "we", "they", "he", "she", "someone", "somebody") \
                and any(y.w in _IN_USE or y.w in lx.ACTION_VERBS and y.w not in _NOT_DOING and not (
                    u[i - 1].w in lx.DETERMINERS or u[i - 2].w in lx.DETERMINERS)  # ("I have an early start")
                        for i, y in enumerate(u[j + 1:], j + 1)) \
                and not any(y.w in ("leave", "keep") for y in u[:k]):
            return u[j].w  # ", I'm still using it": what someone does, which the order must not pass over
    return None


# What someone does with a thing that an order on it would cut short ("..., I'm still using it")
_IN_USE = {"still", "using", "use", "reading", "cooking", "leaving", "need", "needs",
           "done", "finished", "working", "started", "starting", "running", "recording", "downloading", "eating"}
# Verbs of a person's clause after an order that do not do anything to the world ("i keep forgetting")
_NOT_DOING = {"keep", "keeps", "go", "going", "be", "want", "wanna", "need", "like", "have", "has", "had", "see",
              "sleep", "forget", "forgetting", "is", "am", "are", "was"}
# Words before a statement in an order that make it the order's object ("make sure the tv is off")
_SEES = {"sure", "ensure", "make", "check", "that", "if", "when", "whenever", "whether", "see", "want", "need", "keep",
         "until", "till", "while", "once", "so", "confirm", "verify"}
# What a statement about a thing says of it ("the radio is fine", "the closet stays open")
_SAID_VERBS = {"is", "are", "was", "were", "'s", "seems", "looks", "belongs", "stays", "remains", "does", "has",
               "can", "could", "might", "may", "maystay", "will", "works", "sits", "lives"}


def _subject(x: Unit) -> bool:
    """A thing, 'it'/'they', or a person (who did or did not do something)."""
    return x.is_ent or x.kind == "pron" and x.w in ("it", "they") or x.kind == "w" and x.w in (
        "i", "you", "we", "he", "she", "someone", "somebody", "nobody", "everyone", "everybody", "anyone", "kids",
        "door")


_WISHES = {"want", "wanna", "like", "wish", "fancy", "expect"}  # "I don't want the computer left on": an order
_REPORT_ADVERBS = {"still", "yet", "really", "even", "just", "ever", "already", "properly", "quite", "fully",
                   "completely", "totally"}
# What a thing does, said of it ("never stays shut", "never gets closed")
_DOES = {"stays", "gets", "keeps", "remains", "closes", "shuts", "opens", "works", "seems", "looks", "goes", "turns",
         "switches", "ends", "calls", "rings", "phones"}


def _keeps_doing(u: list[Unit], k: int) -> bool:
    """'I keep telling everyone', 'they keep leaving it': what someone does again and again."""
    return u[k].w in ("keep", "keeps") and k + 1 < len(u) and u[k + 1].kind == "w" and u[k + 1].w.endswith("ing") \
        and len(u[k + 1].w) > 4


def _perfect(u: list[Unit], k: int) -> bool:
    """'it has been open all day': 'has' of a tense, no 'has to'."""
    return u[k].w in ("has", "have") and k + 1 < len(u) and u[k + 1].w not in ("to", "got")


def delivery_role(prep: str, verb: str | None, cargo, dsts, u, i) -> str | None:
    if prep in ("from", "of"):
        return "src"
    if prep in lx.TO_PREPS:
        return "dst"
    if prep == "for":
        return "dst" if verb in lx.DELIVER_VERBS else None
    if verb in lx.PICK_VERBS:
        return "src"
    if verb in lx.DROP_VERBS:
        return "dst"
    # "take the goods at green to red": an 'at' before a 'to' names the source
    later_to = any(y.kind == "w" and y.w in lx.TO_PREPS for y in u[i + 1:])
    return "src" if later_to else "dst"


def negated(g: Goal) -> Goal:
    return Goal(g.kind, g.subjects, g.values, g.place, not g.negated, g.words)


_TRAILING = {"please", "now", "immediately", "too", "again", "quickly", "asap", "first", "then",
             "also", "promptly", "instantly", "straightaway", "pronto"}
_TRAILING_PHRASES = (("right", "away"), ("as", "well"), ("as", "shown"), ("at", "once"), ("at", "all", "times"),
                     ("all", "the", "time"), ("for", "good"), ("right", "now"), ("straight", "away"),
                     ("as", "quickly", "as", "possible"), ("as", "soon", "as", "possible"), ("if", "possible"),
                     ("all", "day"), ("every", "day"))
_KNOWN = (lx.ACTION_VERBS | lx.MODALS | lx.DETERMINERS | lx.PEOPLE | lx.NEGATORS | lx.COPULAS | lx.PRONOUNS
          | lx.TO_PREPS | lx.AT_PREPS | lx.PREP_SKIP | lx.NEAR_WORDS | lx.HOME_WORDS | lx.NO_ACTION
          | lx.CARGO_NOUNS | lx.PLACE_NOUNS | lx.WAITING | lx.SERVICE_VERBS | lx.GOOD_WORDS | lx.BAD_WORDS
          | lx.NEGATING_VERBS | lx.PICK_VERBS | lx.DROP_VERBS | lx.GO_VERBS | lx.DELIVER_VERBS | lx.MOVE_VERBS
          | {w for m in lx.COND_MARKERS for w in m} | {w for f in lx.LEAD_FILLERS for w in f}
          | {"from", "of", "for", "with", "there", "where", "here", "too", "also", "again", "then", "so",
             "and", "or", "as", "well", "ever", "up", "down", "over", "out", "off", "on", "is", "are", "be",
             "does", "did", "has", "had", "was", "can", "could", "would", "will", "may", "might", "am"})
_GOODS_TALK = {"delivery", "order", "pickup", "collection", "shipment"}
_TO_GOODS = lx.MOVE_VERBS | lx.PICK_VERBS | lx.DROP_VERBS | lx.DELIVER_VERBS
_TO_STATE = {"be", "stay", "remain", "get", "become", "keep", "go", "sit", "lie", "end"}

# Words of a condition that no list knows but that say nothing to observe ("when that happens").
# Rooms, which say where a thing of the house is without naming a place to put it on or in
_ROOMS = {"living", "room", "lounge", "kitchen", "bedroom", "bathroom", "hall", "hallway", "study", "office", "house",
          "flat", "home", "den", "dining", "corner", "background"}
# Words of a home condition for what no sensor of this world sees: use, feelings, how long, what is done
_UNSEEN_HOME = {"use", "idle", "annoying", "annoys", "annoy", "bother", "bothers", "bothering", "long", "longer",
                "muted", "nothing", "loud", "noisy", "busy", "finished", "done", "ready", "empty", "full", "hot",
                "cold", "warm", "boring", "broken", "working", "needed"}
# Sounds that say an alarm clock is on, and say nothing of the state of anything else ("when the microwave beeps")
_RINGS = {"ring", "rings", "rang", "ringing", "beep", "beeps", "beeping", "beeped", "buzz", "buzzing", "buzzes",
          "sounding", "sounds", "ding", "dings", "pings", "chimes"}
# Furniture that names no one place of a household (which table?), said after the place an order names
_FURNITURE = {"table", "tables", "counter", "worktop", "chair", "cupboards", "shelves"}
_BENIGN_IN_CONDITION = {"happens", "happen", "happened", "happening", "something", "anything", "whatever",
                        "receiving", "receive", "receives", "received", "gone", "wide", "ever", "anyway"}


# Settings a device may be put on that this world does not have ("put the tv on mute")
_SETTINGS = {"mute", "silent", "standby", "pause", "repeat", "shuffle", "loud", "low", "high", "max", "full", "timer",
             "channel", "station", "volume"}
# Words of how, not of what, after a state ("switch the tv on quick", "leave the fridge open wide")
_HOW = {"quick", "wide", "fast", "straight", "properly", "fully", "completely", "right", "again", "too", "also",
        "wall", "plug", "socket", "mains"}
