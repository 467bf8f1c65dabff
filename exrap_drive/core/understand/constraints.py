"""Stage 4, constraints: frames resolved into facts the world's skills can pursue.

Pronouns are resolved against the other half of the clause, then every goal must be
reachable with the world's skills (no skill makes a building call or moves a building; a TV
has no door), a condition must be a state or place its subject can have, and a task must ask
for something (not "ignore it", not "if it is on, leave it on"). A clause with no condition
gets the negated goal as its condition: the task is due whenever its goal does not hold.
"""

from __future__ import annotations

from exrap_drive.core import lexicon as lx
from exrap_drive.core.types import Fact
from exrap_drive.core.understand.frames import OTHER, Cond, Goal
from exrap_drive.core.understand.refusals import Refuse
from exrap_drive.core.understand.similarity import ACTION_PROTOTYPES, COND_PROTOTYPES
from exrap_drive.core.understand.words import NONE, REF, World, listing

Task = tuple[Fact, tuple[Fact, ...]]  # (condition, goal facts)



# States of a thing that this world does not observe: a condition in them ("put the mug in the
# cupboard if it's clean") is refused, never read as the goal's own condition. (What the paper's
# instructions say of people, "if someone reads a book and doesn't tidy it up", is that condition.)
_UNSEEN_STATES = {
    "clean", "dirty", "dry", "wet", "damp", "empty", "full", "broken", "torn", "cold", "hot", "warm", "fresh",
    "rotten", "ripe", "old", "new", "ready", "done", "finished", "charged", "dead", "flat", "loud", "quiet",
    "noisy", "sticky", "smelly", "mouldy", "moldy", "stale", "washed", "unwashed", "messy", "cooked", "raw",
    "frozen", "melted", "burnt", "burned", "spilled", "spilt", "expired", "bright", "dusty", "greasy", "soggy",
    "cracked", "chipped", "stained", "filthy", "soiled", "mucky", "grubby", "wrinkled", "folded", "unfolded",
    "read", "unread", "lost", "missing", "stolen", "needed", "hungry", "tired", "asleep", "awake", "busy"}

class Constraints:
    """Resolution and the checks against the skills for one world."""

    def __init__(self, world: World, similarity):
        self.world, self.sim = world, similarity

    def check_task(self, cond: Fact, goal: tuple[Fact, ...]) -> None:
        """Raise Refuse unless the task is one this world can pursue: the condition a state
        or place its subject can have, every goal reachable by the skills, and not already
        implied by the condition."""
        self.check_condition(cond)
        for g in goal:
            self.check_goal(g)
        if cond in goal:
            raise Refuse("goal", f"nothing to do: when {cond.text()}, the goal already holds")

    def check_condition(self, f: Fact) -> None:
        v = self.world.vocab
        if f.relation == v.state_relation:
            if f.value not in self.world.states.get(f.subject, frozenset()):
                raise Refuse("condition", f"{f.subject} is never {f.value}")
        elif f.subject not in self.world.movables or f.value not in self.world.places or \
                f.relation != v.place_relation.get(f.value):
            raise Refuse("condition", f"{f.text()!r} is not a place of a thing that moves")

    def check_goal(self, f: Fact) -> None:
        v = self.world.vocab
        if f.negated:
            raise Refuse("goal", f"{f.text()!r} says what must not hold; say what should")
        if f.relation == v.state_relation:
            if f.value not in self.world.settable.get(f.subject, frozenset()):
                raise Refuse("goal", f"no skill makes {f.subject} {f.value}")
        elif f.subject not in self.world.movables or f.value not in self.world.places or \
                f.relation != v.place_relation.get(f.value):
            raise Refuse("goal", f"no skill puts {f.subject} {f.relation} {f.value}")

    def resolve_goal(self, g: Goal, refs: list[str]) -> list[tuple[str, Fact]]:
        # a pronoun points at what the goal can act on ("... other than the desk, bring it to
        # the desk": the apple, not the desk)
        fit = [r for r in refs if r != g.place and self._can_act(g, r)]
        refs = fit or refs
        subjects = []
        for s in g.subjects:
            if s in (REF, NONE):
                subjects += [r for r in refs if r not in subjects]
            elif s not in subjects:
                subjects.append(s)
        if not subjects:
            if NONE in g.subjects:
                raise Refuse("action", "it names nothing this world knows (things here: "
                                        f"{listing(self.world.movables | set(self.world.states) | self.world.places)})")
            raise Refuse("action", "it does not say which thing to act on ('it' points at nothing)")
        v = self.world.vocab
        out = []
        if g.kind == "delivery":
            for src in subjects:
                if src not in v.cargo_of:
                    if src in self.world.owner_of:
                        src = self.world.owner_of[src]
                    else:
                        raise Refuse("action", f"{src} sends no goods in this world")
                place = g.place
                if place == OTHER:
                    others = [r for r in dict.fromkeys(refs) if r != src and r in self.world.places]
                    if len(others) != 1:
                        raise Refuse("action", "'the other' needs exactly two buildings in the condition")
                    (place,) = others
                if src == place:
                    raise Refuse("goal", f"the goods of {src} would be delivered to {src} itself")
                out.append((src, Fact(v.cargo_of[src], v.place_relation[place], place)))
            return out
        if g.kind in ("loc", "home", "there"):
            if g.negated:
                raise Refuse("goal", "it says where a thing must not be; say where it should be")
            for s in subjects:
                if s not in self.world.movables:
                    what = "a place" if s in self.world.places else "fixed"
                    raise Refuse("goal", f"{s} cannot be carried ({what}); "
                                         f"things that move: {listing(self.world.movables)}")
                if g.kind == "home":
                    home = v.home_of.get(s)
                    if home is None:
                        raise Refuse("goal", f"{s} has no place it belongs to in this world")
                    out.append((s, Fact(s, home[0], home[1])))
                    continue
                if g.place is None:
                    raise Refuse("action", "'there' points at no place")
                if g.place == s:
                    raise Refuse("goal", f"{s} cannot go in or on itself")
                out.append((s, Fact(s, v.place_relation[g.place], g.place)))
            return out
        for s in subjects:
            if s in self.world.owner_of and g.kind == "state":
                s = self.world.owner_of[s]
            if g.kind == "unknown":
                allowed = self.world.settable.get(s, frozenset())
                value = self.sim.fallback(s, g.words, ACTION_PROTOTYPES, allowed, "action")
                vals = frozenset({value})
                negated = g.negated
            else:
                vals, negated = g.values, g.negated
            can = self.world.settable.get(s, frozenset())
            pick = vals & can
            if not pick and len(vals) == 1 and vals <= set(_SWITCHED) and _SWITCHED[next(iter(vals))] in can and \
                    not can & set(_SWITCHED):  # "close the TV" (a learner's words): off
                vals = frozenset({_SWITCHED[next(iter(vals))]})
                pick = vals & can
            if not pick:
                if s in self.world.states and vals & self.world.states[s]:
                    raise Refuse("goal", f"no skill makes {s} {'/'.join(sorted(vals & self.world.states[s]))}: "
                                          "that state changes on its own")
                raise Refuse("goal", f"{s} cannot be {'/'.join(sorted(vals))}"
                                      + (f" (it can be: {', '.join(sorted(can))})" if can
                                         else " (no skill changes it)"))
            if len(pick) > 1:
                groups = {self.world.vocab.group_of(x) for x in pick}
                if len(groups) == 1:
                    raise Refuse("goal", f"it asks for {s} to be {' and '.join(sorted(pick))} at once")
                by_group = {self.world.vocab.group_of(x): x for x in pick}
                if len(by_group) == len(pick):  # "the microwave should be switched off and shut": one of each
                    said = g.words.split()
                    at = {x: next((k for k, w in enumerate(said) if x in self.world.value_words.get(w, ())), len(said))
                          for x in pick}
                    for value in sorted(pick, key=lambda x: (at[x], x)):  # in the order they are said
                        fact = Fact(s, v.state_relation, value)
                        out.append((s, self.flip(fact, "goal") if negated else fact))
                    continue
                raise Refuse("goal", f"it is unclear which state of {s} to set ({', '.join(sorted(pick))})")
            (value,) = pick
            fact = Fact(s, v.state_relation, value)
            if negated:
                fact = self.flip(fact, "goal")
            out.append((s, fact))
        return out

    def _can_act(self, g: Goal, e: str) -> bool:
        if g.kind == "delivery":
            return e in self.world.vocab.cargo_of or e in self.world.owner_of
        if g.kind in ("loc", "home", "there"):
            return e in self.world.movables
        return e in self.world.settable or e in self.world.states

    def flip(self, fact: Fact, part: str) -> Fact:
        group = self.world.vocab.group_of(fact.value)
        if group is None or len(group) != 2:
            raise Refuse(part, f"'not {fact.value}' leaves several states of {fact.subject} possible")
        (other,) = group - {fact.value}
        return Fact(fact.subject, fact.relation, other)

    def standing(self, goals: list[Goal]) -> list[tuple[Fact, tuple[Fact, ...]]]:
        if self.world.delivery:
            raise Refuse("condition", "a delivery needs a condition: goods wait only while their building "
                                       "calls (say 'when the ... building calls')")
        facts = []
        for g in goals:
            if g.alternatives and not g.negated:  # "never leave the oven or the microwave on": both
                raise Refuse("action", "it joins things with 'or' but says no condition that picks one")
            facts += self.resolve_goal(g, [])
        return [(self.default_condition(f), (f,)) for _o, f in facts]

    def default_condition(self, goal: Fact) -> Fact:
        return self._positive(goal.negate())

    def _positive(self, fact: Fact) -> Fact:
        if fact.negated and fact.relation == self.world.vocab.state_relation:
            group = self.world.vocab.group_of(fact.value)
            if group is not None and len(group) == 2:
                (other,) = group - {fact.value}
                return Fact(fact.subject, fact.relation, other)
        return fact

    def combine(self, conds: list[Cond], goals: list[Goal]) -> list[tuple[Fact, tuple[Fact, ...]]]:
        v = self.world.vocab
        topics = [s for c in conds for s in c.subjects if s != REF]
        # "put it there": the place the condition names
        for g in goals:
            if g.kind == "there":
                said = f" {g.words} "
                if any(f" {p} it " in said for p in ("on", "onto", "in", "into", "inside")) and any(
                        c.kind == "loc" and set(c.subjects) & self.world.movables - set(g.subjects) for c in conds):
                    raise Refuse("action", "'it' could be the thing the condition names or its place: name the place")
                where = [c.place for c in conds if c.kind == "loc"]
                if not where:  # "if the dishwasher is open, put the plates in": the place it speaks of
                    where = [s for c in conds for s in c.subjects if s in self.world.places]
                if len(set(where)) == 1:
                    g.kind, g.place = "loc", where[0]
        # the action's pronouns point at the condition's subjects; one 'it' at one of them, which one
        both = len({s for c in conds for s in c.subjects if s != REF}) > 1 and (  # (not 'the tv or the radio')
            len([c for c in conds if c.kind != "none"]) > 1 or any(c.joint for c in conds))
        for g in goals:  # "if the fridge is open, put the apple in the microwave and close it": which one?
            if g.kind == "state" and g.pronoun == "it" and topics:
                near = [o.place for o in goals[:goals.index(g)] if o.kind == "loc" and o.place not in topics and
                        (o.place in g.subjects or REF in g.subjects) and
                        g.values & self.world.settable.get(o.place, frozenset())]
                other = [t for t in topics if t not in near and g.values & self.world.settable.get(t, frozenset())]
                if near and other:
                    raise Refuse("action", f"'it' could be the {other[0]} or the {near[0]}: name the one to act on")
        for g in goals:
            if both and g.pronoun == "it" and REF in g.subjects and g.kind != "delivery":
                fit = list(dict.fromkeys(r for r in topics if r != g.place and self._can_act(g, r)))
                if len(fit) > 1:
                    raise Refuse("action", f"'it' could be the {fit[0]} or the {fit[1]}: name the one to act on")
            refs = topics
            if g.kind == "delivery":
                refs = [self.world.owner_of.get(t, t) for t in topics]
            g.facts = self.resolve_goal(g, refs)
            if "both" in g.words.split() and len({f.subject for _o, f in g.facts}) < 2:
                raise Refuse("action", "'both' points at one thing only: name the two")  # "if the closet is open,
                # close both"
        owners = list(dict.fromkeys(o for g in goals for o, _f in g.facts))
        gfacts = [(o, f) for g in goals for o, f in g.facts]
        goal_subjects = {f.subject for _o, f in gfacts} | set(owners) | \
            {f.value for _o, f in gfacts if f.relation != self.world.vocab.state_relation}
        # the condition's pronouns point at the action's subjects
        for c in conds:
            if REF in c.subjects:
                c.subjects = [s for s in c.subjects if s != REF] + [o for o in owners if o not in c.subjects]
        heard = next((s for c in conds if c.sound for s in c.subjects if s not in lx.ENTITY_STATE_WORDS), None)
        if heard is not None:  # "open the microwave when it beeps": done, or on? nothing this world observes
            raise Refuse("condition", f"a sound says nothing of the state of the {heard}")
        if all(c.kind == "none" and not c.subjects for c in conds):
            words = conds[0].words if conds else ""
            raise Refuse("condition", f"'{words}' is nothing this world observes")
        real = [c for c in conds if c.kind != "none"]
        odd = [w for c in conds if c.kind == "none" for w in c.unknown]
        if odd and not real:  # "once they are dirty": never dropped, refused
            raise Refuse("condition", f"'{odd[0]}' is nothing this world observes (it observes "
                                      f"{self.world.observes()})")
        for c in conds:
            if c.kind == "none" and any(s not in goal_subjects for s in c.subjects):
                if real:
                    raise Refuse("condition", f"it says something about {c.subjects[0]} that is not a state "
                                               "this world observes")
                # a condition about another thing, in words no list knows: ask the encoder
                others = [s for s in c.subjects if s not in goal_subjects]
                if len(others) != 1 or others[0] not in self.world.states:
                    raise Refuse("condition", f"it names {others[0]} without a state this world observes")
                value = self.sim.fallback(others[0], c.words, COND_PROTOTYPES, self.world.states[others[0]],
                                          "condition")
                c.kind, c.values, c.subjects = "state", frozenset({value}), others
                real = [c]
        if not real:
            if self.world.delivery:
                raise Refuse("condition", "a delivery needs a call condition: say 'when the ... building calls'")
            if any(c.negated for c in conds):
                raise Refuse("condition", "'unless' with no state to test")
            said = [w for c in conds for w in c.words.split() if w in _UNSEEN_STATES]
            if said:  # "put the mug in the cupboard if it's clean": a state this world does not observe
                raise Refuse("condition", f"'{said[0]}' is nothing this world observes (it observes "
                                          f"{self.world.observes()})")
            return [(self.default_condition(f), (f,)) for _o, f in gfacts]
        cfacts: list[tuple[str, Fact]] = []
        for c in real:
            for s in c.subjects:
                cfacts.append((s, self._cond_fact(c, s)))
        if len(cfacts) == 1:
            tasks = [(cfacts[0][1], tuple(f for _o, f in gfacts))]
        else:
            per = []
            covered = set()
            for s, c in cfacts:
                mine = tuple(f for o, f in gfacts if o == s or f.subject == s)
                per.append((c, mine))
                covered |= set(mine)
            if all(m for _c, m in per) and covered == {f for _o, f in gfacts}:
                tasks = per
            elif len(real) == 1 and real[0].joint:
                raise Refuse("condition", "a task has one condition; this one needs "
                                          f"{' and '.join(cf.text() for _s, cf in cfacts)} at once")
            elif len(real) == 1 and len({s for s, _c in cfacts}) == len(cfacts):
                # "if the TV or the radio is on, close the fridge": each may trigger it
                tasks = [(c, tuple(f for _o, f in gfacts)) for _s, c in cfacts]
            else:
                raise Refuse("condition", "a task has one condition; this one needs several at once")
        tasks = [(c, tuple(dict.fromkeys(goal))) for c, goal in tasks]  # "put it there ... on the desk"
        for c, goal in tasks:
            for g in goal:  # "when red calls, take blue's goods to white"
                owner = self.world.owner_of.get(g.subject)
                if owner is not None and owner != c.subject and (
                        c.value in self.world.call_values and not c.negated or c.subject in self.world.places):
                    raise Refuse("goal", f"{owner}'s goods wait only while {owner} calls, and the condition is "
                                         f"{c.text()}")
                if owner is not None and owner == c.subject and (c.negated or c.value not in self.world.call_values):
                    raise Refuse("goal", f"{owner}'s goods wait only while {owner} calls, and the condition is "
                                         f"{c.text()}")  # "when green isn't calling, ship its goods to red"
            if c in goal:
                raise Refuse("goal", f"nothing to do: when {c.text()}, the goal already holds")
            if not goal:
                raise Refuse("action", "it asks for no action")
            for a in goal:  # "switch the radio on, and make sure the radio is off"
                for b in goal:
                    if fight(a, b, v):
                        raise Refuse("goal", f"it asks for both {a.text()} and {b.text()}")
        return tasks

    def _cond_fact(self, c: Cond, s: str) -> Fact:
        v = self.world.vocab
        if c.kind == "loc":
            if s not in self.world.movables:
                raise Refuse("condition", f"{s} is not something that moves")
            if c.place not in self.world.places:
                raise Refuse("condition", f"{c.place} is not a place things are put")
            return Fact(s, v.place_relation[c.place], c.place, c.negated)
        if s in self.world.owner_of and not (c.values & self.world.states.get(s, frozenset())):
            s = self.world.owner_of[s]
        can = self.world.states.get(s, frozenset())
        pick = c.values & can
        if not pick:
            raise Refuse("condition", f"{s} is never {'/'.join(sorted(c.values))}"
                                       + (f" (it can be: {', '.join(sorted(can))})" if can else ""))
        if len(pick) > 1:
            raise Refuse("condition", f"it is unclear which state of {s} it means")
        (value,) = pick
        fact = Fact(s, v.state_relation, value)
        return self.flip(fact, "condition") if c.negated else fact


# A door's states for a switch's, where a thing is only switched ("open the radio": on)
_SWITCHED = {"closed": "off"}  # ("open the TV" stays refused: it could be its back)


def fight(a: Fact, b: Fact, vocab) -> bool:
    """Whether two goal facts cannot both hold: one thing in two places, or two values of one
    exclusive group."""
    if a.subject != b.subject or a == b:
        return False
    place_a, place_b = a.relation in vocab.place_relation.values(), b.relation in vocab.place_relation.values()
    if place_a and place_b:
        return a.value != b.value
    if place_a or place_b:
        return False
    group = vocab.group_of(a.value)
    return group is not None and b.value in group and a.value != b.value


def exclusive(a: Fact, b: Fact, vocab) -> bool:
    """Whether two conditions can never hold at once (so their tasks are never due together)."""
    if a.subject != b.subject:
        return False
    if a.negated or b.negated:
        return a.negate() == b or b.negate() == a
    return fight(a, b, vocab)


def contradictions(readings: list[list[Task]], vocab) -> dict[int, list[tuple[int, str]]]:
    """For instructions given together: index -> [(other index, why)] for each pair whose tasks
    can be due at once and ask for goals that cannot both hold."""
    out: dict[int, list[tuple[int, str]]] = {}
    for i, tasks_i in enumerate(readings):
        for j in range(i + 1, len(readings)):
            why = None
            for ci, gi in tasks_i:
                for cj, gj in readings[j]:
                    if exclusive(ci, cj, vocab):
                        continue
                    clash = next(((a, b) for a in gi for b in gj if fight(a, b, vocab)), None)
                    if clash is not None:
                        when = ci.text() if ci == cj else f"{ci.text()} and {cj.text()}"
                        why = f"when {when}, one asks {clash[0].text()} and the other {clash[1].text()}"
                        break
                if why:
                    break
            if why:
                out.setdefault(i, []).append((j, why))
                out.setdefault(j, []).append((i, why))
    return out
