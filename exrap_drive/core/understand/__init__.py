"""The embedded instruction interpreter: a user's own words -> (condition, goal) tasks, or a refusal.

No language model; offline; about a millisecond a sentence. One sentence goes through six
stages, one module each, which meet at small dataclasses:

1. `words`: the world's word tables (`World`) and the sentence's `Unit`s (words and entity
   mentions found from the vocabulary alone).
2. `clauses`: units -> `Clause`s (split at ";", "." and "and when ..."; each cut at its
   condition marker into condition and action).
3. `frames`: a clause's halves -> `Cond`s and `Goal`s (states, places, deliveries, negation,
   "or" lists), subjects still unresolved.
4. `constraints`: frames -> (condition, goal) `Task`s, pronouns resolved, every goal reachable
   with the world's skills and every condition observable.
5. `similarity`: the sentence encoder, only for words no list knows ("silence the radio") and
   vague mentions ("something to read"), with a floor and a margin over the runner-up.
6. `refusals`: a `Refusal` names the part that failed and shows the closest readings.

Anything that cannot be read is refused, never guessed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from itertools import pairwise

from exrap_drive.core import lexicon as lx
from exrap_drive.core.types import Execution, Fact, Interpretation, Query, Vocabulary
from exrap_drive.core.understand.clauses import (
    FOUND_BEFORE,
    FOUND_BETWEEN,
    WHERE,
    Clause,
    Clauses,
    Fragment,
    only_on,
    past_verb,
    points_back,
)
from exrap_drive.core.understand.constraints import Constraints, Task, contradictions, fight
from exrap_drive.core.understand.frames import STATEMENT, Cond, Frames, Goal, negated
from exrap_drive.core.understand.notes import unnote
from exrap_drive.core.understand.refusals import Refusal, Refuse, Suggestions
from exrap_drive.core.understand.similarity import (
    _VECTORS,
    ACTION_PROTOTYPES,
    COND_PROTOTYPES,
    Similarity,
    shared_minilm,
)
from exrap_drive.core.understand.spelling import english
from exrap_drive.core.understand.words import NONE, REF, Unit, World, starts_action, strip_lead
from exrap_drive.errors import GroundingError

__all__ = ["ACTION_PROTOTYPES", "COND_PROTOTYPES", "NONE", "REF", "Clause", "Cond", "Goal", "InstructionInterpreter",
           "Refusal", "Task", "Unit", "World", "_VECTORS", "shared_minilm"]


class InstructionInterpreter:
    """Phi_I for the embedded reasoner: robust to wording, refuses what it cannot read.

    Args:
        vocab: the world's vocabulary.
        encoder: a sentence encoder for unknown words, vague mentions ("something to read")
            and the ranking of suggestions; None: the shared MiniLM, loaded on first use (if
            the package is installed). A non-semantic encoder (lexical) is not used.
        margin, floor: the encoder fallback accepts its best reading only with at least this
            lead over the runner-up and at least this similarity.
        min_similarity: the least similarity a vague mention needs to ground.
    """

    def __init__(self, vocab: Vocabulary, encoder=None, margin: float | None = None,
                 floor: float | None = None, min_similarity: float | None = None):
        self.vocab = vocab
        self.encoder = encoder
        self.world = World(vocab)
        self.similarity = Similarity(self.world, encoder, margin, floor, min_similarity)
        self.clauses = Clauses(self.world)
        self.frames = Frames(self.world, self.similarity)
        self.constraints = Constraints(self.world, self.similarity)
        self.suggestions = Suggestions(self.world, self.similarity, self.constraints)

    # -- public ----------------------------------------------------------------------------
    def interpret(self, instructions: Sequence[str]) -> Interpretation:
        """Phi_I: queries, executions and C(q_j) = e_j (same index); raises Refusal."""
        queries: list[Query] = []
        executions: list[Execution] = []
        sources: list[int] = []
        for k, instruction in enumerate(instructions):
            for cond, goal in self.parse(instruction):
                i = len(queries)
                queries.append(Query(i, cond, cond.text()))
                executions.append(Execution(i, goal, " and ".join(g.text() for g in goal)))
                sources.append(k)
        return Interpretation(tuple(instructions), tuple(queries), tuple(executions), tuple(sources))

    def read(self, instruction: str) -> dict:
        """One instruction as `exrap-drive interpret --json` writes it: its tasks, or an error."""
        try:
            pairs = self.parse(instruction)
        except GroundingError as exc:
            return {"instruction": instruction, "error": str(exc)}
        return {"instruction": instruction,
                "tasks": [{"condition": c.text(), "goal": " and ".join(g.text() for g in goal)}
                          for c, goal in pairs]}

    def read_all(self, instructions: Sequence[str]) -> list[dict]:
        """Instructions given together (the `--instruction`s of `interpret`, a scenario whose
        instructions are all active at once), as `read` writes each; two that contradict each
        other (tasks due at once whose goals cannot both hold) are both refused, each naming
        the other."""
        results, readings = [], []
        for text in instructions:
            try:
                readings.append(self.parse(text))
                results.append(None)
            except GroundingError as exc:
                readings.append([])
                results.append({"instruction": text, "error": str(exc)})
        clashes = contradictions(readings, self.vocab)
        out = []
        for k, text in enumerate(instructions):
            if results[k] is not None:
                out.append(results[k])
            elif k in clashes:
                j, why = clashes[k][0]
                err = Refusal(text, "instruction", f"it contradicts {instructions[j]!r}: {why}")
                out.append({"instruction": text, "error": str(err)})
            else:
                out.append({"instruction": text, "tasks": [
                    {"condition": c.text(), "goal": " and ".join(g.text() for g in goal)} for c, goal in readings[k]]})
        return out

    def check(self, instruction: str, cond: Fact, goal: tuple[Fact, ...]) -> None:
        """Raise Refusal unless the task is one this world can pursue: the condition a state
        or place its subject can have, every goal reachable by the skills, and not already
        implied by the condition. (For readings from elsewhere, e.g. a language model.)"""
        try:
            self.constraints.check_task(cond, goal)
        except Refuse as r:
            raise Refusal(instruction, r.part, r.detail) from None

    def parse(self, instruction: str) -> list[Task]:
        """(condition, goal) pairs of one instruction; raises Refusal when it cannot read it."""
        if not instruction.strip():
            raise Refusal(instruction, "instruction", "it is empty")
        units = self.world.mentions(unnote(instruction, self.world))
        marks = _report_marks(instruction)
        try:
            out = self._read(units, marks)
            if not out:
                raise Refuse("instruction", "it asks for no action")
        except Refuse as r:
            out = self._second_reading(units, marks)
            if out is None:
                raise Refusal(instruction, r.part, r.detail, self.suggestions.suggest(instruction, units)) from None
        out = list(dict.fromkeys(out))
        counted = _counted_orders(re.findall(r"[a-z0-9']+|:", instruction.lower()))
        listed = instruction.partition(":")[2]  # ("close the fridge, fridge shut, and the radio off": three said)
        items = 0 if re.search(r"\b(?:when|whenever|if|once|unless)\b", listed, re.I) else len(
            [p for p in re.split(r"[,;.!?\n]|\band\b|\bthen\b", listed) if p.strip()])
        if counted is not None and counted[1] not in (items, len(out)):  # "Two jobs today: put the book on the desk.
            raise Refusal(instruction, "instruction", f"'{counted[0]}' counts {counted[1]} orders, and {len(out)} "
                                                      "follow: say each of them, or the count that is meant",
                          self.suggestions.suggest(instruction, units))
        return out

    def _second_reading(self, units: list[Unit], marks: frozenset[str]) -> list[Task] | None:
        """A refused sentence read again with a reference resolved from the whole message ('when the
        other one calls'); None when that changes nothing or is refused too."""
        again = _other_caller(units, self.world)
        if again == units:
            return None
        try:
            return self._read(again, marks) or None
        except Refuse:
            return None

    def suggest(self, instruction: str, k: int = 3) -> list[Task]:
        """The readings the vocabulary allows for what the sentence mentions, closest first."""
        return self.suggestions.suggest(instruction, None, k)

    def say(self, cond: Fact, goal: tuple[Fact, ...]) -> str:
        """A canonical English sentence for a task."""
        return self.suggestions.say(cond, goal)

    def _read(self, units: list[Unit], marks: frozenset[str] = frozenset()) -> list[Task]:
        """The clauses of one instruction in order: an elliptical clause repeats the previous one
        for other things ("..., and the radio too"); a statement that only sets the scene ("The
        radio sometimes gets switched off.") lends its subject and its predicate to the next
        clause ("When it does, turn it back on.")."""
        out: list[Task] = []
        standing: list[Task] = []  # the tasks of orders with no condition of their own
        prev: Clause | None = None
        prev_tasks: list[Task] = []  # the previous clause's own tasks (not its fragments')
        scene: list[Unit] | None = None
        asked: list[Unit] | None = None
        unread: Refuse | None = None  # why the part taken for the scene could not be read as an order
        found: tuple[list[str], str, list[Unit]] | None = None  # the things a scene found at one place, for
        # the fragments after the order on them
        units = _other_of_two(_former(units), self.world)
        if self.world.delivery:
            _goods_kinds(units)
        else:
            _unseen_kinds(units)
        opened = {id(units[k + 1]) for k in range(len(units) - 1) if units[k].w in lx.CLAUSE_END}  # sentence starts
        parts = _split_reverse(self.clauses.split(_they_call(_anyone(_pair(_gapped_call(units, self.world),
                                                                            self.world), self.world), self.world)))
        starts: list[int] = []  # where each part's tasks begin in out
        reported = None if POLITE in marks else next((p for p in parts if _reported_note(p, self.world, marks)), None)
        if reported is not None:  # "fridge open again", "Emergency: stove on.", "Close it. Btw tv on."
            raise Refuse("instruction", f"'{_said(reported)}' reads as a report of how things are, not as an "
                                        "order: say what to change")
        parts = _later_condition(_before_anyway(parts, self.world), self.clauses, self.world)
        parts = _place_after_scene(_topic_first(parts, self.world), self.world)
        parts = _comma_statement(_placed_after([_jotted(_aside_tail(_story_head(_headed(p, self.world), self.world),
                                                                    self.world), self.world) for p in parts],
                                               self.world))
        said = [_remark(p, self.world, after=n > 0) or _chitchat(p, self.world) or
                all(x.kind == "punct" or x.w in _ANYWAY for x in p) or  # "... Anyway. When purple calls, ..."
                not n and _exclaimed(p, self.world) or
                n and n + 1 < len(parts) and _told(p) and not any(x.is_ent for x in p) or  # "... Someone keeps
                n and n == len(parts) - 1 and _again(p, self.world)  # moving it. Put it back ..."
                or n and _aftertalk(p) or _about_me(p, self.world)
                or n and (_aside(p, self.world) or _writer_remark(p, self.world) or _left_be(p, parts[:n]) or
                          _writer_plan(p)) and
                _orders(parts[n - 1])
                or not n and len(parts) > 1 and _roster(p, self.world) and
                _callers(parts[1:]) <= {x.ent for x in p if x.kind == "ent"}
                for n, p in enumerate(parts)]  # (an aside after an order; a roster of every building that calls)
        if len(parts) > 1 and said[0] and self.world.delivery and _roster(parts[0], self.world):
            parts = parts[:1] + [_roster_other(p, parts[0]) for p in parts[1:]]  # "... the other one": of the two
        if len(parts) > 1 and not all(said):
            parts = [p for p, r in zip(parts, said) if not r]  # "Work was insane today. Close the ..."
        parts = _abandoned(parts, self.clauses)
        for n, part in enumerate(parts):
            restated = _restated(part) if out and self.world.delivery else None
            if restated is not None:  # "... Actually, when red calls, take them to green.": red's order anew
                part = restated
            after = _called_off(part) if n else None
            if after is not None and prev_tasks:  # "Put the mug in the sink. Never mind, put the book ...": the
                if len(prev_tasks) > 1:  # order before goes, and what follows is said in its place
                    raise Refuse("instruction", f"'{_said(part[:len(part) - len(after)])}' after several orders: "
                                                "say which of them to drop")
                starts = _shifted(starts, out, prev_tasks)[:-1]
                out = [t for t in out if t not in prev_tasks]
                standing = [t for t in standing if t not in prev_tasks]
                prev, prev_tasks, scene, unread = None, [], None, None
                part = after
                if not part:
                    continue
            taken = _taken_back(part)
            kept = _without(taken[0], out, standing, prev_tasks, starts) if taken is not None else None
            if kept is not None:  # "... Actually forget the fridge, open the cabinet.": its orders out
                out, standing, prev_tasks, starts = kept
                part = taken[1]
                if not part:
                    continue
            starts.append(len(out))
            if any(x.w == "viceversa" for x in part):  # "..., and vice versa": the previous part reversed
                tasks = _reversed(part, out[starts[-2]:] if len(starts) > 1 else [], self.world)
                out.extend(tasks)
                if prev is not None and prev.condition is None:
                    standing.extend(tasks)
                prev_tasks = tasks
                continue
            if asked is None and n + 1 < len(parts) and _asks_whether(part):
                asked = [x for x in part if x.kind != "punct"]  # "Fruit on the sofa? Put it ..."
                asked = asked[1:] if asked[0].w in _QUESTION_VERBS else asked
                continue
            same = self.clauses.fragment(asked + [Unit(",", ",", "punct")] + part) if asked is not None and \
                prev is not None and prev_tasks else None
            if same is not None and not same.subjects and same.dest is None and not same.unknown:
                part, asked = asked + [Unit(",", ",", "punct")] + part, None  # "Cabinet open? Same."
            frag = self.clauses.fragment(part) if prev is not None and asked is None else None
            if frag is not None and n and _bare_names(part) and id(part[0]) in opened and {
                    x.ent for x in part if x.kind == "ent"} <= {f.value for _c, goal in prev_tasks for f in goal}:
                continue  # "..., no wait, on the kitchen table. Kitchen table.": the place said again
            if frag is not None and n and _bare_names(part) and id(part[0]) in opened:
                raise Refuse("instruction", f"'{_said(part)}' alone "
                                            "after the order: say whether it replaces a name or adds one")
            if frag is not None and not set(frag.values) <= {x.w for x in prev.action}:
                frag = None  # "turn the tv off and the radio on": a state of its own, no repeat of "off"
            if frag is not None:
                if frag.other:  # "..., and the other one as well": the instruction's one thing left
                    named = {x.ent for x in prev.units if x.kind == "ent"}
                    pool = found[0] if found else [x.ent for x in units if x.kind == "ent" and (
                        x.ent in self.world.states or x.ent in self.world.movables)]  # (of the things found)
                    left = [e for e in dict.fromkeys(pool) if e not in named]
                    if len(left) != 1 or frag.subjects:
                        raise Refuse("action", "'the other one' points at no one thing: name it")
                    frag.subjects = left
                try:
                    more = self._ellipsis(frag, prev, prev_tasks)
                except Refuse:
                    if not (frag.dest or frag.condition is not None) or not self._alone(part) or \
                            _place_unclear(frag, prev):
                        raise
                    more = None  # "closet shut. cup to sink.": no gap of "shut", a note of its own
                if more is not None:
                    if found:  # "There's a mug and a plate in the sink. Put the mug ... and the plate ..."
                        more = _found_at(more, *found, self.world)
                    if prev.condition is None:
                        standing.extend(more)
                    elif out and frag.condition is None and all(c == out[-1][0] for c, _g in more) and \
                            not any(x.text == WHERE for x in prev.condition):
                        # "When the tv is on, close the fridge; same with the cabinet.": one condition, its goals
                        out[-1] = (out[-1][0], tuple(dict.fromkeys(out[-1][1] + tuple(f for _c, g in more
                                                                                        for f in g))))
                        continue
                    out.extend(more)
                    continue
            clause = None
            if _joint(part):  # "The computer and the TV shouldn't both be on."
                if n + 1 < len(parts) and prev is None and scene is None:
                    scene = part  # sets the scene for "If the computer is on, switch off the other one."
                    continue
                raise Refuse("instruction", "it says two things must not both hold; say what to change"
                                            " when one does")
            try:
                clause = self.clauses.cut(_topic(part))
                if clause is None:
                    continue
                if clause.condition is not None and n and not self.clauses.has_marker(clause.condition) and \
                        next((x.w for x in clause.action if x.kind != "punct"), None) == "then" and \
                        not any(x.kind == "w" and x.w in lx.COPULAS for x in clause.condition):
                    # "put the mug on the desk and the plate in the sink, then put it in ...": an order, then
                    raise Refuse("instruction", f"'{_said(clause.condition)}' before 'then' reads as an order "
                                                "without its verb: say it in full")
                if scene is not None and clause.condition is None and any(x.w in lx.COPULAS for x in scene) and \
                        self.clauses.gap_at(clause.action, 0):
                    raise Refuse("instruction", STATEMENT)  # "the plate is in the sink, the book on the shelf": said
                if asked is not None:
                    if clause.condition is not None:
                        raise Refuse("condition", "it states two conditions for one action")
                    clause = Clause(clause.action, asked, False, clause.flip, asked + clause.units)
                    asked = None
                if scene is not None:
                    clause = _them_in_scene(clause, scene, self.world)
                several = _several_at(clause, scene, self.world) if scene is not None else None
                before, found = found, None
                if scene is not None:
                    lent = _in_scene(_calling_now(_stated(clause, scene, self.world), scene, self.world), scene,
                                     self.world)
                    if unread is not None and (lent is clause or self.clauses.has_marker(scene) and (
                            lent.condition is None or lent.condition is clause.condition)):
                        raise unread  # the refused part lends nothing, or not its condition: it was an order
                    if unread is not None and any(x.kind == "w" and x.w in lx.DANGER and x.w not in _SCENE_DROP and
                                                  k and scene[k - 1].w in ("by", "at", "before", "after", "from",
                                                                           "until", "till", "on")
                                                  for k, x in enumerate(scene)):
                        raise unread  # "White's goods are usually ready by noon. When they're ready, ...": a time
                    if lent is clause and _note(scene, self.world):
                        raise Refuse("instruction", STATEMENT)  # "Stuff for Sam: telly off. ...": unread
                    clause = _there_said(lent, scene, self.world)
                clause = _the_other(clause, units, self.world)
                clause = _there(clause, [x for p in parts[:n] for x in p], self.world)
                if n:
                    clause = _in_it(clause, parts[n - 1], self.world)
                tasks = self._tasks(clause)
                if several is not None:
                    tasks = _found_at(tasks, *several, scene, self.world)
                    found = (*several, scene)
                elif before is not None and clause.condition is None:  # "... and the other one back in the ..."
                    tasks = _found_at(tasks, *before, self.world)
                    found = before
            except Refuse as refusal:
                if prev is not None and refusal.detail == STATEMENT and _told(part):
                    continue  # "... Someone left it on the bed again.": a remark after the order, no order
                ordered = clause is not None and clause.condition is not None and any(
                    x.kind == "w" and x.w in lx.ACTION_VERBS for x in clause.action)
                if n + 1 < len(parts) and prev is None and scene is None and not ordered and _sets_scene(part):
                    scene = part  # (a refused part with a condition must lend the next clause something)
                    unread = refusal if self.clauses.has_marker(part) or (
                        refusal.detail != STATEMENT and not _watches(part)) else None
                    continue
                more = _scene_goes_on(part, scene) if n + 1 < len(parts) and prev is None and unread is None and \
                    not ordered and refusal.detail == STATEMENT and not self.clauses.has_marker(part) else None
                if more is not None:
                    scene = more  # "The green building is new. It calls a lot. When it does, ...": 'it' the same
                    continue
                if prev is None or clause is None or not any(x.kind in ("ent", "cargo") for x in prev.units or ()):
                    raise
                # "The book belongs on the shelf. Put it back whenever ...": 'it' is the last subject
                again = _in_scene(clause, prev.units, self.world)
                if again is clause:
                    raise
                tasks = self._tasks(again)
            if not tasks and n + 1 < len(parts) and prev is None and _sets_scene(part):
                scene = part  # "Keep an eye on the fridge." asks for nothing by itself
                continue
            if n + 1 < len(parts) and prev is None and scene is None and _belongs(part):
                scene = part  # "The towel belongs in the closet; when it's ..., put it back there."
                continue
            if restated is not None:
                callers = {c.subject for c, _g in tasks}
                gone = [t for t in out if t[0].subject in callers]
                if not tasks or not gone:
                    raise Refuse("instruction", f"'{_said(part)}' corrects no order said before it: say what it "
                                                "replaces")
                at = out.index(gone[0])  # the new order in the place of the one it replaces
                starts = _shifted(starts, out, gone)
                out = [t for t in out[:at] if t not in gone] + tasks + [t for t in out[at:] if t not in gone]
                prev, prev_tasks, scene, unread = clause, tasks, None, None
                continue
            out.extend(tasks)
            if clause.condition is None:
                standing.extend(tasks)
            prev, prev_tasks, scene, unread = clause, tasks, None, None
        for k, (_c, a) in enumerate(standing):  # "open the wardrobe and keep it shut"
            for _d, b in standing[k + 1:]:
                clash = next(((f, g) for f in a for g in b if fight(f, g, self.vocab)), None)
                if clash:
                    raise Refuse("instruction", f"it asks for both {clash[0].text()} and {clash[1].text()}")
        clashes = contradictions([[t] for t in dict.fromkeys(out)], self.vocab)  # "when red calls ... to blue,
        if clashes:  # and when it calls ... to green"
            raise Refuse("instruction", f"it contradicts itself: {next(iter(clashes.values()))[0][1]}")
        return out

    def _alone(self, part: list[Unit]) -> bool:
        """Whether a part reads as a clause of its own (it says no 'too', 'the same', ...)."""
        if any(x.w in ("too", "same", "likewise", "similarly", "ditto", "also") for x in part):
            return False
        try:
            clause = self.clauses.cut(part)
            return clause is not None and bool(self._tasks(clause))
        except Refuse:
            return False

    def _ellipsis(self, frag: Fragment, prev: Clause, done: list[Task]) -> list[Task]:
        """The previous clause again, for the fragment's things (and its destination)."""
        if frag.unknown:
            raise Refuse("object", f"it names '{frag.unknown[0]}', which is not in this world")
        if not done:
            raise Refuse("instruction", "'the same' points at no task before it")
        topic = done[-1][1][0].subject  # what the previous clause acted on ("turn the radio on, and the TV too")
        topic = self.world.owner_of.get(topic, topic)
        news = list(frag.subjects)
        own = frag.condition is not None and not points_back(frag.condition, named_ok=True)
        if not news and frag.condition is not None:
            news = [x.ent for x in frag.condition if x.kind == "ent"][:1]
        if not news:
            raise Refuse("instruction", "the elliptical clause names nothing to do it for")
        if _place_unclear(frag, prev):
            raise Refuse("instruction", "after an order that says where a thing is, the place of the next thing "
                                        "could be where it is or where it goes: say each order in full")
        out: list[Task] = []
        for new in news:
            action = _substitute(prev.action, topic, new, frag.dest, self.world)
            said = prev.condition is not None and not any(x.text == WHERE for x in prev.condition)
            if own:
                cond = frag.condition
            elif prev.condition is not None and said:
                cond = _substitute(prev.condition, topic, new, None, self.world)
            else:
                cond = None
            out.extend(self._tasks(Clause(action, cond, prev.negating, prev.flip)))
        return out

    def _tasks(self, clause: Clause) -> list[Task]:
        """Frames, then constraints, for one cut clause."""
        said = [x.w for x in clause.action if x.kind != "punct"]
        if clause.condition is not None and said and (said[-1] in ("anyway", "anyways", "regardless", "anyhow") or
                                                      said[-2:] in (["either", "way"], ["the", "same"]) or
                                                      said[-3:] == ["no", "matter", "what"]) and (
                clause.negating or any(x.kind == "w" and x.w in lx.NEGATORS for x in clause.condition)):
            raise Refuse("condition", "'anyway' after a condition that says what does not hold sets the "
                                      "condition aside; say the order without it")  # "If black doesn't call, ..."
        if clause.condition is not None and "and" in said and any(
                said[k:k + len(p)] == list(p) for p in _APART for k in range(said.index("and"), len(said))):
            # "If the radio is on, close the fridge, and turn off the stove either way.": which part is apart?
            raise Refuse("condition", "'either way' sets part of the order apart from its condition: say that part "
                                      "in a sentence of its own")
        if clause.condition is not None and len({x.ent for x in clause.action if x.kind == "ent" and
                                                 x.ent in self.world.movables}) > 1 and any(
                x.kind == "pron" and x.w in ("it", "its") for x in clause.condition) and not any(
                x.kind == "ent" and x.ent in self.world.movables for x in clause.condition):
            # "Put the mug in the sink if it's on the desk, and put the plate in the cabinet.": whose place?
            raise Refuse("condition", "'it' in the condition could be any of the things the order moves: name it")
        judged = any(x.kind == "w" and (x.w in lx.GOOD_WORDS or x.w in lx.BAD_WORDS) for x in clause.units or ())
        if clause.condition is None:  # ("It is good for maintenance if the microwave is always open.": a wish)
            goals = self.frames.action(clause.action, standing=True, judged=judged)
            if clause.flip:
                goals = [negated(g) for g in goals]
            return self.constraints.standing(goals)
        conds = self.frames.condition(clause.condition, clause.negating)
        if not self.world.delivery and _follows(clause):
            clause = Clause(_bare_value(clause.action, clause.condition, self.world), clause.condition,
                            clause.negating, clause.flip, clause.units)
        calling = all(c.kind == "state" and c.values <= self.world.call_values and not c.negated for c in conds)
        goals = self.frames.action(clause.action, standing=False, judged=judged,
                                   cond_cargo=self.frames.speaks_of_goods(clause.condition),
                                   after=_follows(clause) and calling)
        where = next((x.ent for x in clause.condition if x.kind == "ent"), None) \
            if any(x.text == WHERE for x in clause.condition) else None
        others = [g for g in goals if where is not None and where not in g.subjects]
        if others and len(others) < len(goals):  # "open the microwave, take the mug out of it and put it on
            own = self.constraints.standing(others)  # the table": where the mug is, no condition of the microwave's
            moved = self.constraints.combine(conds, [g for g in goals if g not in others])
            return own + moved if goals[0] in others else moved + own  # in the order they were said
        return self.constraints.combine(conds, goals)


def _place_unclear(frag: Fragment, prev: Clause) -> bool:
    """'put the mug on the desk away and the book on the bed': after an order that says where its
    thing is, a place said with 'on' or 'in' for the next thing could be where it is or where it goes."""
    return frag.dest is not None and not frag.toward and prev.condition is not None and \
        any(x.text == WHERE for x in prev.condition)


# Words that set an order apart from the condition before it ("..., and close the fridge either way")
_APART = (("either", "way"), ("regardless",), ("in", "any", "case"), ("no", "matter", "what"), ("anyway",),
          ("anyways",), ("whatever", "happens"), ("in", "either", "case"), ("all", "the", "same"))


_SCENE_OPENERS = {"anyway", "anyways", "anyhow", "oh", "well", "ok", "okay", "also", "btw", "fyi", "right", "plus",
                  "look", "listen", "hey", "um", "uh", "erm", "hmm", "ah", "alright", "besides"}
_SCENE_DROP = {"sometimes", "often", "occasionally", "regularly", "usually", "lately", "frequently", "a", "lot",
               "now", "and", "then", "every", "so", "again", "old", "busy", "there", "is", "are", "that", "keeps",
               "keep", "tends", "to", "seems", "meant", "supposed", "ending", "getting", "wandering", "living",
               "room", "today", "later", "all", "morning", "day", "week", "afternoon", "been", "has", "have",
               "probably", "likely", "lunchtime", "midday", "teatime", "around"}


def _there(clause: Clause, before: list[Unit], world: World) -> Clause:
    """'The remote keeps wandering onto the desk. When you spot it there, ...': a 'there' in the
    condition that names no place of its own is the last place named before; with none it is
    refused, never dropped. ('there is/are' is no place: 'if there is a mug on the sofa'; 'when
    it's not there' is the goal's place, read by the frames.)"""
    cond = clause.condition
    if world.delivery:
        return _there_too(clause, before, world)
    if not cond:
        return clause
    k = next((i for i, x in enumerate(cond) if x.kind == "w" and x.w == "there" and not (
        i + 1 < len(cond) and cond[i + 1].w in ("is", "are", "was", "were", "'s")) and not (
        i and (cond[i - 1].w in lx.COPULAS or cond[i - 1].w == "not"))), None)  # "it's (not) there": the goal's place
    if k is None or any(x.kind == "ent" and x.ent in world.places for x in cond):
        return clause
    places = [x.ent for x in before if x.kind == "ent" and x.ent in world.places]
    if not places:
        raise Refuse("condition", "'there' points at no place: name it")
    at = [Unit("at", "at"), Unit("", places[-1], "ent", places[-1], text=places[-1])]
    return Clause(clause.action, cond[:k] + at + cond[k + 1:], clause.negating, clause.flip, clause.units)


def _in_it(clause: Clause, before: list[Unit], world: World) -> Clause:
    """'Open the dishwasher. Put the mug and the plate in it.': 'in it' in an order that names no
    place is the one place the order before names (and only where it names one)."""
    act = clause.action
    k = next((i for i, x in enumerate(act) if x.kind == "pron" and x.w in ("it", "them") and i and
              act[i - 1].w in ("in", "into", "inside", "on", "onto")), None)
    if k is None or world.delivery or any(x.kind == "ent" and x.ent in world.places for x in act) or \
            clause.condition is not None and any(x.kind == "ent" and x.ent in world.places for x in clause.condition):
        return clause
    places = {x.ent for x in before if x.kind == "ent" and x.ent in world.places}
    if len(places) != 1 or any(x.kind == "ent" and x.ent in world.movables for x in before) or not _orders(before) or \
            any(x.kind == "w" and x.w in lx.COPULAS for x in before):
        # (after a scene, "The fridge is open. Put the apple in it and close it.", the scene may be the
        # condition of both goals or of the one on its thing: refused)
        return clause
    place = next(iter(places))
    return Clause(act[:k] + [Unit("", place, "ent", place, text=place)] + act[k + 1:], clause.condition,
                  clause.negating, clause.flip, clause.units)


def _there_too(clause: Clause, before: list[Unit], world: World) -> Clause:
    """'When red calls, take its goods to blue. When white calls, take them there too.': a 'there'
    in an action that names no building is the last building goods went to before it."""
    act = clause.action
    k = next((i for i, x in enumerate(act) if x.kind == "w" and x.w == "there" and not (
        i + 1 < len(act) and act[i + 1].w in ("is", "are", "was", "were", "'s"))), None)
    if k is None or any(x.kind == "ent" and x.ent in world.places for x in act):
        return clause
    dests = [x for j, x in enumerate(before) if x.kind == "ent" and x.ent in world.places and _after_prep(before, j)]
    if not dests:
        return clause
    to = [Unit("to", "to"), Unit("", dests[-1].ent, "ent", dests[-1].ent, text=dests[-1].text)]
    return Clause(act[:k] + to + act[k + 1:], clause.condition, clause.negating, clause.flip, clause.units)


def _scene_goes_on(part: list[Unit], scene: list[Unit] | None) -> list[Unit] | None:
    """A second statement of the scene, about its one thing by a pronoun ('It calls a lot.'), as
    the scene, the pronoun its thing; None for anything else."""
    if scene is None:
        return None
    named = list(dict.fromkeys(x.ent for x in scene if x.kind == "ent"))
    prons = [k for k, x in enumerate(part) if x.kind == "pron" and x.w == "it"]
    if len(named) != 1 or len(prons) != 1 or any(x.is_ent for x in part):
        return None
    ent = next(x for x in scene if x.kind == "ent")
    k = prons[0]
    return part[:k] + [ent] + part[k + 1:]


def _former(units: list[Unit]) -> list[Unit]:
    """'There's a plate and a mug lying about. Put the former in the cupboard and the latter in the
    sink.': 'the former' and 'the latter' are the first and second of the two things named before."""
    at = [k for k in range(1, len(units)) if units[k].w in ("former", "latter") and units[k - 1].w == "the"]
    if not at:
        return units
    named = list(dict.fromkeys(x.ent for k, x in enumerate(units[:at[0]]) if x.kind == "ent" and not any(
        y.w in lx.TO_PREPS | lx.AT_PREPS for y in units[max(0, k - 2):k])))  # (not "on the bed": where they are)
    if len(named) != 2:
        raise Refuse("object", f"'the {units[at[0]].w}' points at no one of two things named before it")
    first = {e: next(x for x in units if x.kind == "ent" and x.ent == e) for e in named}
    out, k = [], 0
    while k < len(units):
        if k + 1 in at:
            out.append(first[named[0] if units[k + 1].w == "former" else named[1]])
            k += 2
            continue
        out.append(units[k])
        k += 1
    return out


def _split_reverse(parts: list[list[Unit]]) -> list[list[Unit]]:
    """'..., and vice versa' as a part of its own (from the comma or 'and' before it)."""
    out = []
    for part in parts:
        k = next((k for k, x in enumerate(part) if x.w == "viceversa"), None)
        if k is None:
            out.append(part)
            continue
        j = k
        while j > 0 and part[j - 1].w in (",", "and", "also", "then", "just", "do", "the", "same"):
            j -= 1
        out += [p for p in (part[:j], part[j:]) if any(x.kind != "punct" for x in p)]
    return out


def _reversed(part: list[Unit], done: list[Task], world: World) -> list[Task]:
    """'If yellow calls, take its goods to black, and vice versa': black's goods to yellow when
    black calls; 'if the book is on the desk, move it to the bed, and vice versa': from the bed
    to the desk; 'if the tv is on, switch the radio off, and vice versa': the radio's state
    for the tv's. 'The reverse for red' must name the one the reversal calls."""
    said = [x for x in part if x.kind != "punct" and x.w not in ("and", "also", "then", "just", "do", "the", "same",
                                                                    "viceversa", "please", "too")]
    named = [x for x in said if x.kind == "ent"]
    if len(said) != len(named) or len(named) > 1 or len(done) != 1 or len(done[0][1]) != 1:
        raise Refuse("instruction", "'vice versa' must follow one task with one goal, and say nothing more")
    (c, (g,)) = done[0]
    if world.delivery and (c.value not in world.call_values or c.negated):
        raise Refuse("instruction", f"'vice versa' of '{c.text()} -> {g.text()}' names no call")
    if world.delivery:
        src, dst = c.subject, g.value
        new = (Fact(dst, "is", c.value), (Fact(world.vocab.cargo_of[dst], "at", src),))
    elif c.relation in ("on", "inside") and not c.negated and g.relation in ("on", "inside") and \
            g.subject == c.subject:
        rel = world.vocab.place_relation
        new = (Fact(c.subject, rel[g.value], g.value), (Fact(c.subject, rel[c.value], c.value),))
    elif c.relation == g.relation == "is" and c.subject != g.subject and not c.negated and \
            c.value in world.states.get(g.subject, ()) and g.value in world.states.get(c.subject, ()):
        new = (Fact(g.subject, "is", c.value), (Fact(c.subject, "is", g.value),))
    else:
        raise Refuse("instruction", f"'vice versa' of '{c.text()} -> {g.text()}' says no one task")
    if named and named[0].ent != new[0].subject:
        raise Refuse("instruction", f"the reverse is for {new[0].subject}, not {named[0].ent}")
    return [new]


def _bare_value(action: list[Unit], cond: list[Unit], world: World) -> list[Unit]:
    """'tv on? off.', 'if the radio is on: off please': a state named alone after a condition on one
    device is that device's new state ('make the tv off')."""
    said = [x for x in action if x.kind != "punct" and x.w not in ("please", "too", "then", "now", "again")]
    if len(said) != 1 or said[0].kind != "w" or not world.value_words.get(said[0].w):
        return action
    ents = list(dict.fromkeys(x.ent for x in cond if x.kind == "ent"))
    if len(ents) != 1 or ents[0] not in world.states:
        return action
    return [Unit("make", "make"), next(x for x in cond if x.kind == "ent"), said[0]]


def _follows(clause: Clause) -> bool:
    """Whether the clause's action comes after its condition ('when white calls: orange'), not
    before it ('orange, when white calls')."""
    where = {id(x): k for k, x in enumerate(clause.units)}
    acts = [where[id(x)] for x in clause.action if id(x) in where]
    conds = [where[id(x)] for x in clause.condition or () if id(x) in where]
    return bool(acts) and bool(conds) and min(acts) > max(conds)


_QUESTION_VERBS = {"is", "are", "has", "have", "did", "does"}


def _asks_whether(part: list[Unit]) -> bool:
    """'Fruit on the sofa?', 'Is the TV on?', 'Red called?': a question whether something holds,
    which is the condition of the order after it (not a request: 'could you ...?')."""
    words = [x for x in part if x.kind != "punct"]
    if not words or part[-1].w != "?" or not any(x.is_ent or x.kind == "pron" for x in words):
        return False
    if any(x.w in ("could", "can", "would", "will") and y.w in ("you", "u") for x, y in pairwise(words)):
        return False  # "The remote's on the table again, could you put it back?": a request after its scene
    first = words[0]
    return first.kind != "w" or first.w in _QUESTION_VERBS or first.w in lx.DETERMINERS or \
        [x.w for x in words[:2]] in (["there", "is"], ["there", "are"])  # "there's a mug in the microwave?"


def _pair(units: list[Unit], world: World) -> list[Unit]:
    """'Red and purple trade goods: whenever one of them calls, carry its goods to the other.':
    a first sentence (or label) that names two buildings, then 'one of them' / 'whichever of the
    two' in a condition, is 'either red or purple' (whose 'the other' the frames know)."""
    if not world.delivery:
        return units
    cut = next((k for k, x in enumerate(units) if x.w in (":", ".", ";")), None)
    if cut is None:
        return units
    head = [x for x in units[:cut] if x.kind == "ent" and x.ent in world.places]
    if len(head) != 2 or head[0].ent == head[1].ent or any(
            x.kind == "w" and x.w in lx.ACTION_VERBS and x.w not in ("trade", "swap", "exchange") for x in units[:cut]):
        return units
    rest = units[cut + 1:]
    for k, x in enumerate(rest):
        lead = x.w == "whichever"  # "whichever of the two calls": a marker of its own
        if x.w not in ("one", "whichever", "either") or not lead and (k == 0 or rest[k - 1].w not in
                                                                       lx.COND_MARKERS_FLAT):
            continue
        end = k + 1
        if end < len(rest) and rest[end].w == "of":
            end += 1
            while end < len(rest) and rest[end].w in ("the", "them", "two", "both", "those"):
                end += 1
        a, b = head
        if x.w == "either" and end < len(rest) and rest[end].w == "one":
            end += 1  # "either one"
        if end < len(rest) and rest[end].w in ("do", "does"):
            rest = rest[:end] + [Unit("calls", "call")] + rest[end + 1:]  # "when either one does": calls
        return rest[:k] + [Unit("whenever", "whenever")] * lead + [Unit("either", "either"), a, Unit("or", "or"), b] \
            + rest[end:]
    return units


def _topic(part: list[Unit]) -> list[Unit]:
    """'The fridge, please close it.', 'The television, make it on please', 'As for orange: when it
    calls, ...', 'Handle orange like this: when it calls, ...': a thing named first, then an order
    or a condition on 'it', is the order on that thing."""
    words = [x.w for x in part]
    lead_in = next((len(t) for t in _TOPIC_LEADS if tuple(words[:len(t)]) == t), 0)
    k = lead_in
    while k < len(part) and part[k].kind == "w" and part[k].w in lx.DETERMINERS:
        k += 1
    thing = k
    if lead_in and words[0] in ("handle", "treat", "do") and k + 2 < len(part):
        k += 2 if tuple(words[k + 1:k + 3]) in (("like", "this"), ("as", "follows"), ("this", "way")) else 0
        if k == thing or part[k + 1].w != ":":
            return part  # ("handle orange like this:", not "handle orange:")
    if k + 2 >= len(part) or part[thing].kind != "ent" or part[k + 1].w not in (",", ":"):
        return part
    rest = part[k + 2:]
    lead = strip_lead(rest)
    p = next((j for j, x in enumerate(rest) if x.kind == "pron"), None)
    asks = bool(lead) and (starts_action(lead) or lead_in and lead[0].w in lx.COND_MARKERS_FLAT)
    if not asks or p is None or rest[p].w not in ("it", "them", "they") or \
            any(x.kind in ("ent", "cargo") for x in rest[:p]):
        return part
    return rest[:p] + [part[thing]] + rest[p + 1:]


# Words that name the topic of what follows ("As for orange: ...")
_TOPIC_LEADS = tuple(sorted((tuple(p.split()) for p in (
    "as for", "for", "regarding", "about", "concerning", "re", "with", "as regards", "when it comes to",
    "handle", "treat", "do")), key=len, reverse=True))


def _gapped_call(units: list[Unit], world: World) -> list[Unit]:
    """'When orange calls take its goods to blue, and when purple, to green.': a marker and a
    building alone before a comma, in a message that says 'calls' before it, is that building's
    call."""
    if not world.delivery:
        return units
    out = list(units)
    k = 0
    while k < len(out) - 2:
        j = k + 1
        it = [x.w for x in out[j:j + 2]] in (["it", "is"], ["that", "is"])  # "if it's orange, ..."
        j += 2 * it
        j += j < len(out) and out[j].w == "the"
        if not (out[k].w in lx.COND_MARKERS_FLAT - {"after"} and j + 1 < len(out) and out[j].kind == "ent" and
                out[j].ent in world.places and out[j + 1].w == ",") or k and out[k - 1].w == "then":
            k += 1
            continue
        said = [x for x in out[:k] if x.w in lx.CALL_VALUE_WORDS]
        if said and not any(x.n in world.value_words for x in out[k + 1:j]):
            out[j + 1:j + 1] = [Unit(said[-1].w, said[-1].n)]
            if it:
                del out[k + 1:k + 3]
        k += 1
    return out


def _other_caller(units: list[Unit], world: World) -> list[Unit]:
    """'Blue and orange both have pickups. When blue calls ..., and when the other one calls, to
    green.': a caller named 'the other (one)' is the one building left of the pair the message
    opens with (or of the buildings named before it) once the clause's own buildings, and then
    the one named last, are set aside; refused elsewhere unless exactly one is left."""
    if not world.delivery:
        return units
    out = list(units)
    for k in range(len(out) - 2):
        if not (out[k].w in lx.COND_MARKERS_FLAT and out[k + 1].w == "the" and out[k + 2].w == "other"):
            continue
        end = k + 3
        while end < len(out) and out[end].w in ("one", "building", "place"):
            end += 1
        if end >= len(out) or out[end].w not in lx.CALL_VALUE_WORDS | {"do", "does"}:
            continue
        stop = next((j for j in range(end, len(out)) if out[j].w in lx.CLAUSE_END), len(out))
        own = {x.ent for x in out[end:stop] if x.kind == "ent" and x.ent in world.places}
        first = next((j for j, x in enumerate(out) if x.w in lx.CLAUSE_END | {":"}), len(out))
        pair = list(dict.fromkeys(x.ent for x in out[:first] if x.kind == "ent" and x.ent in world.places))
        before = [x.ent for x in out[:k] if x.kind == "ent" and x.ent in world.places]
        pool = pair if len(pair) == 2 and first < k else list(dict.fromkeys(before))
        left = [e for e in pool if e not in own]
        if len(left) == 2:  # the one of the two named alone (not in "red and blue") before is not the other
            alone = [e for e in dict.fromkeys(x.ent for j, x in enumerate(out[:k]) if x.kind == "ent" and not (
                j + 1 < k and out[j + 1].w in ("and", "or", ",") or j and out[j - 1].w in ("and", "or"))) if e in left]
            left = [e for e in left if e not in alone] if len(alone) == 1 else []
        callers = {x.ent for j, x in enumerate(out[:k]) if x.kind == "ent" and j + 1 < k and
                   out[j + 1].w in lx.CALL_VALUE_WORDS}
        if len(left) != 1 or left[0] in callers:
            continue  # ("... when the other one calls, to black too": red again, not another)
        name = next(x for x in out[:k] if x.kind == "ent" and x.ent == left[0])
        out[k + 1:end] = [name]
        return _other_caller(out, world)
    return out


_THEY = {"they", "them"}
_GROUP_JOIN = {",", "and", "or", "&", "the", "building", "buildings"}


def _they_call(units: list[Unit], world: World) -> list[Unit]:
    """'red and purple both go to white when they call', 'Green, black and white: whenever any of
    them calls, ...', 'whatever red and black have, each time they call': a call by 'they' is a
    call by either of the buildings named as the ones whose goods move, and their goods are the
    caller's ('their goods ... whenever either red or purple calls')."""
    if not world.delivery:
        return units
    at = _plural_call(units)
    if at is None:
        return units
    start, end = at
    group_at = [k for k, x in enumerate(units) if x.kind == "ent" and x.ent in world.places and not (start <= k < end)
                and not _after_prep(units, k)]
    spans = _spans(units, group_at)
    if len(spans) != 1:
        return units  # no list of buildings, or two: 'they' points at no one group
    a, b = spans[0]
    group = [units[k] for k in group_at if a <= k < b]
    names = list(dict.fromkeys(x.ent for x in group))
    if len(names) < 2:
        return units  # "Green is our main customer. Whenever they call, ...": the scene's one building
    either: list[Unit] = [Unit("either", "either")]
    for k, name in enumerate(names):
        either += [Unit("or", "or")] * bool(k) + [next(x for x in group if x.ent == name)]
    goods = [Unit("", "goods", "cargo", owner=REF, text="their goods")]
    after = units[b:]
    if after[:1] and after[0].w in ("both", "all", "each"):
        after = after[1:]
    if a and units[a - 1].w == "whatever" and after[:1] and after[0].w in ("have", "has", "send", "sends"):
        a, after = a - 1, after[1:]  # "whatever red and black have"
        lead = goods
    elif after[:1] and after[0].w in (",", ":"):
        lead = []  # "Blue and orange, when they call: both to white": a label
        after = after[1:]
    else:
        lead = goods  # "red and purple both go to white"
    out = units[:a] + lead + after
    shift = len(out) - len(units)
    s, e = (start + shift, end + shift) if start >= b else (start, end)
    out = out[:s] + either + [Unit("calls", "call")] + out[e:]
    return [goods[0] if x.kind == "w" and x.w == "both" and k + 1 < len(out) and out[k + 1].w in (
        "to", "go", "goes", "should") else x for k, x in enumerate(out)]  # "..., both to white"


# A caller named as any building at all ("whoever calls", "when any building other than red calls")
_ANYONE = tuple(sorted(((w,) if isinstance(w, str) else w for w in (
    "whoever", "anyone", "anybody", ("whichever", "building"), ("any", "building"), ("any", "of", "the", "buildings"),
    ("every", "building"), ("each", "building"), ("any", "caller"), ("any", "customer"))), key=len, reverse=True))
# "everyone's goods ... when they call": the goods of any building
_EVERYONES = {"everyone", "everybody", "anyone", "anybody"}
_EXCEPT = (("except", "for"), ("except",), ("excluding",), ("other", "than"), ("but", "not"), ("not", "counting"))


def _anyone(units: list[Unit], world: World) -> list[Unit]:
    """'Whoever calls, take their goods to green, except green itself', 'Take everyone's goods to
    red when they call, except purple', 'When any building other than red calls, ...': a call by
    any building of the world but the ones excepted and the one the goods go to, read as 'either
    A or B or ... calls' (refused elsewhere unless one destination is named)."""
    if not world.delivery:
        return units
    given = units
    units, excepted = _excepted(units, world)
    calls = [k for k, x in enumerate(units) if x.kind == "w" and x.w in lx.CALL_VALUE_WORDS]
    span = next(((k, k + len(p)) for k in range(len(units)) for p in _ANYONE
                 if tuple(x.w for x in units[k:k + len(p)]) == p and k + len(p) in calls), None)
    owned = None
    if span is None and len(units) > 2 and units[0].w in _EVERYONES | {"everything"} and units[1].w in (":", ","):
        units = units[2:]  # "Everyone except black and white: when they call, ..."
        calls = [k for k, x in enumerate(units) if x.kind == "w" and x.w in lx.CALL_VALUE_WORDS]
        they = next((k for k in range(len(units) - 1) if units[k].w in _THEY and k + 1 in calls and k and
                     units[k - 1].w in lx.COND_MARKERS_FLAT), None)
        if they is None:
            raise Refuse("instruction", "'everyone' names no call: say 'when they call'")
        span = (they, they + 1)
    if span is None:
        owned = next((k for k in range(len(units) - 2) if units[k].w in _EVERYONES and units[k + 1].w in ("is", "'s")
                      and units[k + 2].kind == "cargo"), None)
        they = next((k for k in range(len(units) - 1) if units[k].w in _THEY and k + 1 in calls and k and
                     units[k - 1].w in lx.COND_MARKERS_FLAT), None)
        if owned is None or they is None:
            return given
        span = (they, they + 1)
    dests = {units[j].ent for j in range(len(units)) if units[j].kind == "ent" and units[j].ent in world.places
             and _after_prep(units, j)}
    named = {x.ent for k, x in enumerate(units) if x.kind == "ent" and not _after_prep(units, k)}
    if len(dests) != 1 or named:
        return given  # (left to be refused as written)
    dest = next(iter(dests))
    if excepted is None or dest not in excepted:
        raise Refuse("condition", f"a call by any building includes {dest} itself, whose goods cannot go to "
                                  f"{dest}; say 'any building other than {dest}'")
    names = [e for e in sorted(world.places) if e not in excepted]
    if len(names) < 2:
        return given
    either: list[Unit] = [Unit("either", "either")]
    for k, name in enumerate(names):
        either += [Unit("or", "or")] * bool(k) + [Unit("", name, "ent", name, text=name)]
    a, b = span
    if owned is None and (a == 0 or units[a - 1].w in lx.PUNCT):
        either = [Unit("whenever", "whenever")] + either  # "Whoever calls, ...": a condition of its own
    out = units[:a] + either + units[b:]
    if owned is not None:
        shift = len(either) - (b - a) if owned > a else 0
        o = owned + shift
        out = out[:o] + [Unit("", "goods", "cargo", owner=REF, text="their goods")] + out[o + 3:]
    return out


def _excepted(units: list[Unit], world: World) -> tuple[list[Unit], set[str] | None]:
    """The buildings an 'except X and Y' / 'other than X' leaves out, and the units without it."""
    for k in range(len(units)):
        hit = next((p for p in _EXCEPT if tuple(x.w for x in units[k:k + len(p)]) == p), None)
        if hit is None:
            continue
        j = k + len(hit)
        names: set[str] = set()
        while j < len(units) and (units[j].kind == "ent" and units[j].ent in world.places or
                                  units[j].w in ("and", "or", ",", "the", "building", "buildings") and names):
            if units[j].kind == "ent":
                names.add(units[j].ent)
            j += 1
        while names and j < len(units) and (units[j].w in ("itself", "obviously", "though", "of", "course")
                                            or units[j].kind == "pron" and units[j].w in ("itself", "themselves")):
            j += 1
        if not names or j < len(units) and units[j].w not in lx.PUNCT | {"calls", "call"}:
            continue
        a = k - 1 if k and units[k - 1].w == "," else k
        if j < len(units) and units[j].w == "," and a == k:
            j += 1
        return units[:a] + units[j:], names
    return units, None


def _plural_call(units: list[Unit]) -> tuple[int, int] | None:
    """Where 'they call' / 'any of them calls' / 'they do' stands after a condition marker: the
    span from the pronoun to the end of the call word."""
    for k, x in enumerate(units):
        if not k or units[k - 1].w not in lx.COND_MARKERS_FLAT:
            continue
        j = k
        if x.w in ("any", "either", "each", "one") and k + 2 < len(units) and units[k + 1].w == "of" and \
                units[k + 2].w in _THEY | {"those", "these"}:
            j = k + 3
        elif x.w in _THEY:
            j = k + 1
        elif x.w in ("either", "each", "any"):  # "when either (one) does"
            j = k + 1 + (k + 1 < len(units) and units[k + 1].w == "one")
        else:
            continue
        if j < len(units) and units[j].w in lx.CALL_VALUE_WORDS | {"do", "does"}:
            return k, j + 1
    return None


def _after_prep(units: list[Unit], k: int) -> bool:
    """Whether the building at k is a destination ('to white', 'at red')."""
    j = k - 1
    while j >= 0 and units[j].w in ("the", ",", "and", "or", "&") or j >= 0 and units[j].kind == "ent":
        j -= 1
    return j >= 0 and units[j].w in lx.TO_PREPS | lx.AT_PREPS | {"for"}


def _spans(units: list[Unit], at: list[int]) -> list[tuple[int, int]]:
    """Runs of the given entity positions joined by commas, 'and', 'or' (start, end)."""
    spans: list[tuple[int, int]] = []
    for k in at:
        if spans and all(units[j].w in _GROUP_JOIN for j in range(spans[-1][1], k)):
            spans[-1] = (spans[-1][0], k + 1)
        else:
            spans.append((k, k + 1))
    return spans


def _stated(clause: Clause, scene: list[Unit], world: World) -> Clause:
    """'The mug is on the desk again... it goes in the dishwasher': an order with no condition of
    its own, after a statement of where its thing is, has that statement as its condition."""
    if clause.condition is not None or world.delivery:
        return clause
    mine = _scene_part(clause, scene, world)
    if mine is not None:  # "There's a book on the desk and a mug on the bed. Put the mug in the sink.": the mug's
        again = _stated(clause, mine, world)
        if again is not clause:
            return again
    kept = words = _scene_words(scene, world)
    said = _state_said(words, world)
    if said is not None and any(x.kind == "ent" and x.ent == said or x.kind == "pron" for x in clause.action) and \
            only_on([x for x in clause.action if not (x.kind == "ent" and x.ent == said)], world):
        return Clause(clause.action, words, False, clause.flip, clause.units)  # "The tv is off. Turn it off.": said
    words, story = _found_words(words, scene)
    if story:
        kept = words
    ents = [k for k, x in enumerate(words) if x.kind == "ent"]
    if _several_at(clause, scene, world):
        return clause  # its tasks get their conditions, thing by thing (_found_at)
    if len(ents) != 2 or ents[0] != next((k for k, x in enumerate(words) if x.kind != "w" or x.w not in lx.DETERMINERS),
                                         None):
        return clause
    thing, place = words[ents[0]].ent, words[ents[1]].ent
    if not any(x.kind == "ent" and x.ent == thing or x.kind == "pron" for x in clause.action):
        return clause  # "the mug is on the sofa. put the book in the sink": no condition of the book's
    between = [x.w for x in words[ents[0] + 1:ents[1]] if x.w not in lx.DETERMINERS]
    if thing not in world.movables or place not in world.places or not set(between) <= FOUND_BETWEEN or \
            not any(w in lx.AT_PREPS for w in between) or ents[1] != len(words) - 1:
        return clause
    if not only_on([x for x in clause.action if not (x.kind == "ent" and x.ent == thing)], world):
        # "... Pop it in the sink and turn off the tv.": the place is the condition of the mug's task
        # alone, as in "put the mug you find on the desk in the sink and turn off the tv"
        where = [Unit("", thing, "ent", thing, text=words[ents[0]].text), Unit("is", "is", text=WHERE),
                 Unit("at", "at"), Unit("", place, "ent", place, text=words[ents[1]].text)]
        act = clause.action
        k = next((i for i, x in enumerate(act) if x.kind == "pron" and x.w == "it"), None)
        if k is not None and not any(x.kind == "ent" for x in act[:k]):  # 'it' before any other thing: the mug
            act = act[:k] + [Unit("", thing, "ent", thing, text=words[ents[0]].text)] + act[k + 1:]
        return Clause(act, where, False, clause.flip, clause.units)
    return Clause(clause.action, kept, False, clause.flip, clause.units)


def _scene_part(clause: Clause, scene: list[Unit], world: World) -> list[Unit] | None:
    """Of a scene that says two things joined by 'and' or a comma ('the tv is on and the mug is on
    the bed'), the one part that names the one thing the order moves (named, not 'it'); None
    otherwise."""
    if any(x.kind == "pron" for x in clause.action):
        return None
    named = {x.ent for x in clause.action if x.kind == "ent" and x.ent in world.movables}
    if len(named) != 1:
        return None
    parts, cur = [], []
    for x in scene:
        if x.w in ("and", ",", ";") or x.kind == "punct":
            if cur:
                parts.append(cur)
            cur = []
        else:
            cur.append(x)
    if cur:
        parts.append(cur)
    mine = [p for p in parts if any(x.kind == "ent" and x.ent in named for x in p)]
    said = [p for p in parts if len([x for x in p if x.kind == "ent"]) >= 2 or any(
        x.kind == "ent" for x in p) and any(x.kind == "w" and x.w in world.value_words for x in p)]
    if len(said) < 2 or len(mine) != 1 or mine[0] not in said or \
            not any(x.kind == "ent" and x.ent in world.places for x in mine[0]):
        return None  # (each part says a thing and where or how it is: not "the mug and the plate are in the sink")
    return mine[0] + [Unit(".", ".", "punct")]


def _other_of_two(units: list[Unit], world: World) -> list[Unit]:
    """'There's a mug and a plate in the sink. Put the mug in the cabinet and the other one in the
    dishwasher.': 'the other one' after a sentence that finds two things at one place, in a
    sentence that names one of them, is the other."""
    ends = [k for k, x in enumerate(units) if x.w in lx.CLAUSE_END]
    if world.delivery or not ends:
        return units
    first = units[:ends[0]]
    ents = [x.ent for x in first if x.kind == "ent"]
    if len(ents) != 3 or ents[2] not in world.places or not all(e in world.movables for e in ents[:2]) or \
            ents[0] == ents[1] or any(x.kind == "w" and x.w in lx.ACTION_VERBS for x in first[:1]) or \
            not all(x.kind == "ent" or x.kind == "punct" or x.w in _LISTED | FOUND_BEFORE | FOUND_BETWEEN
                    for x in first):
        return units
    out = list(units)
    start = ends[0] + 1
    for end in ends[1:] + [len(units)]:
        sent = out[start:end]
        named = [x.ent for x in sent if x.kind == "ent" and x.ent in ents[:2]]
        k = next((i for i, x in enumerate(sent) if x.w == "other" and i and sent[i - 1].w == "the"), None)
        if k is not None and len(set(named)) == 1:
            left = ents[1] if named[0] == ents[0] else ents[0]
            stop = k + 1 + (sent[k + 1:k + 2] != [] and sent[k + 1].w == "one")
            at = start + k - 1
            out[at:start + stop] = [Unit("the", "the"), Unit("", left, "ent", left, text=left)]
            break
        start = end + 1
    return out


def _unseen_kinds(units: list[Unit]) -> None:
    """Refuses a condition on how a thing is that the household does not observe ('if the apple is
    bad', 'if the mug is yours', 'if the towel is white')."""
    for k, x in enumerate(units[:-1]):
        nxt = units[k + 1].w
        if x.w not in ("is", "are", "'s") or nxt not in _UNSEEN:
            continue
        start = max((i for i in range(k) if units[i].w in lx.CLAUSE_END), default=-1)
        if any(y.w in ("if", "when", "whenever", "once", "unless", "while") for y in units[start + 1:k]) and \
                any(y.is_ent or y.kind == "pron" for y in units[start + 1:k]):
            raise Refuse("condition", f"'{nxt}' is nothing this world observes of a thing; it sees only the "
                                      "states and where things are")


_UNSEEN = {"bad", "good", "white", "yours", "mine", "his", "hers", "ours", "theirs", "rotten", "fresh", "old", "new",
           "nice", "heavy", "light", "big", "small", "wet", "dry", "cold", "hot", "warm", "full", "empty", "broken",
           "ready", "done", "finished"}


def _goods_kinds(units: list[Unit]) -> None:
    """Refuses goods told apart by how they are ('the heavy boxes', 'when ... the parcels are
    light'): the world sees only which buildings call, not what their goods are like."""
    for k, x in enumerate(units):
        start = max((i for i in range(k) if units[i].w in lx.CLAUSE_END), default=-1)
        if not any(y.w in _GOODS_ASKED for y in units[start + 1:k]) and units[start + 1:start + 2] and \
                units[start + 1].w not in lx.ACTION_VERBS:
            continue  # ("Purple has a big shipment going out today.": what the writer knows, not what to do)
        if x.kind == "cargo" or x.w in ("ones", "one") and k and units[k - 1].w in _GOODS_KINDS:
            j = k - 1
            while j >= 0 and units[j].w in _GOODS_GRADE:
                j -= 1
            if j >= 0 and units[j].w in _GOODS_KINDS:
                raise Refuse("object", f"'{units[j].w} {x.text or x.w}': this world does not tell goods apart by "
                                       "how they are; it sees only which buildings call")
        if x.kind in ("cargo", "pron") and units[k + 1:k + 2] and units[k + 1].w in ("is", "are", "'re", "'s"):
            j = k + 2
            while j < len(units) and units[j].w in _GOODS_GRADE:
                j += 1
            if j < len(units) and units[j].w in _GOODS_KINDS and any(y.w in _GOODS_ASKED - lx.ACTION_VERBS
                                                                      for y in units[start + 1:k]):
                raise Refuse("condition", f"'{units[j].w}' is nothing this world observes of goods; it sees only "
                                          "which buildings call")


_GOODS_KINDS = {"heavy", "light", "lighter", "heavier", "fragile", "big", "bigger", "bulky", "small", "smaller",
                "large", "larger", "little", "tiny", "huge", "frozen", "chilled", "cold", "hot", "perishable",
                "valuable", "expensive", "cheap", "broken", "damaged", "wet", "leaking", "oversized", "urgent",
                "delicate", "breakable", "flammable", "hazardous", "dangerous", "refrigerated"}
_GOODS_ASKED = {"if", "when", "whenever", "once", "unless", "provided", "as", "long"} | lx.ACTION_VERBS
_GOODS_GRADE = {"very", "really", "quite", "too", "extra", "super", "so", "more", "less"}


def _scene_words(scene: list[Unit], world: World) -> list[Unit]:
    """A scene's words without punctuation, its remark after a comma and its openers; 'to' after
    a moved thing is where it is now ("someone moved the mug to the desk")."""
    scene = [Unit("on", "on") if x.w in ("to", "onto") and k and scene[k - 1].kind == "ent" and
             scene[k - 1].ent in world.movables and any(y.w in ("moved", "took", "brought", "carried", "threw")
                                                        for y in scene[:k]) else x for k, x in enumerate(scene)]
    cut = next((k for k, x in enumerate(scene) if x.w == "," and sum(y.kind == "ent" for y in scene[:k]) == 2 and
                not any(y.kind == "ent" for y in scene[k + 1:])), None)
    if cut is not None:  # "The book's lying on the bed again, it doesn't belong there.": a remark after the place
        scene = scene[:cut]
    kept = [x for x in scene if x.kind != "punct" and not (x.kind == "w" and x.w in _SCENE_DROP - {"is", "are"})]
    while kept and kept[0].kind == "w" and kept[0].w in _SCENE_OPENERS:
        kept = kept[1:]  # "Anyway the remote is on the sofa.", "Oh, the mug's on the desk."
    return kept


def _found_words(words: list[Unit], scene: list[Unit]) -> tuple[list[Unit], bool]:
    """The words from the first thing on: "There's a mug on the couch.", "I saw the book on the bed.";
    and whether a story before it went ("My son left his book on the bed.")."""
    lead = next((k for k, x in enumerate(words) if x.kind != "w" or x.w not in FOUND_BEFORE), len(words))
    if lead and any(x.w in ("there", "see", "saw", "noticed", "left", "forgot", "dropped", "found")
                    for x in scene[:lead + 1]):
        while lead + 1 < len(words) and words[lead].kind == "w" and words[lead].w in _LEFT_WITH - lx.DETERMINERS:
            lead += 1  # "My son left his book on the bed."
        return words[lead:], False
    thing = next((k for k, x in enumerate(words) if x.kind == "ent"), None)
    if thing is not None and sum(x.kind == "ent" for x in words) == 2:  # "So my sister came over and of course
        j = thing - 1  # left her mug on the desk.": what someone did with the thing, the story before it aside
        while j >= 0 and words[j].kind in ("w", "pron", "poss") and words[j].w in _LEFT_WITH:
            j -= 1
        if j >= 0 and words[j].w in _LEFT and not any(x.kind == "ent" for x in words[:j]):
            return [Unit(_MOVED_TO[x.w], _MOVED_TO[x.w]) if x.kind == "w" and x.w in _MOVED_TO else x
                    for x in words[thing:]], True  # ("someone moved my book to the couch": it is on the couch)
    return words, False


_LEFT = {"left", "forgot", "dropped", "put", "threw", "dumped", "abandoned", "placed", "stuck", "shoved", "chucked",
         "tossed", "hid", "stashed", "set", "lost", "moved", "took", "brought", "carried"}
_MOVED_TO = {"to": "on", "into": "in", "onto": "on"}
_LEFT_WITH = {"the", "a", "an", "his", "her", "their", "my", "your", "our", "its", "some", "that", "this"}


def _several_at(clause: Clause, scene: list[Unit], world: World) -> tuple[list[str], str] | None:
    """'There's a mug and a plate in the sink.' before an order on them with no condition of its
    own: the things and their one place, or None."""
    if clause.condition is not None or world.delivery:
        return None
    words = _found_words(_scene_words(scene, world), scene)[0]
    ents = [k for k, x in enumerate(words) if x.kind == "ent"]
    if len(ents) > 2 and words[ents[-1]].ent in world.places and ents[-1] == len(words) - 1 and all(
            words[k].ent in world.movables for k in ents[:-1]) and any(
            x.w in lx.AT_PREPS for x in words[ents[-2] + 1:ents[-1]]) and any(
            x.kind == "ent" and x.ent in {words[k].ent for k in ents[:-1]} or x.kind == "pron" or x.w == "other"
            for x in clause.action):
        if not all(x.kind == "w" and x.w in _LISTED for x in words[ents[0] + 1:ents[-2]] if x.kind != "ent"):
            raise Refuse("condition", f"'{_said(scene)}' says where several things are: say the condition of "
                                      "each order ('if the ... is on the ..., ...')")  # ("next to my phone on ...")
        return list(dict.fromkeys(words[k].ent for k in ents[:-1])), words[ents[-1]].ent
    return None


_LISTED = {"and", ",", "a", "an", "the", "my", "your", "our", "some", "both", "also", "plus"}


def _found_at(tasks: list[Task], things: list[str], place: str, scene: list[Unit], world: World) -> list[Task]:
    """The tasks of an order after 'There's a mug and a plate in the sink.': each thing's task has
    the place as its condition ('the mug in the sink goes in the cabinet')."""
    out = []
    for cond, goal in tasks:
        subjects = {f.subject for f in goal}
        if subjects & set(things) and (len(subjects) > 1 or cond.subject not in subjects or not cond.negated):
            raise Refuse("condition", f"'{_said(scene)}' says where several things are: say the condition of "
                                      "each order ('if the ... is on the ..., ...')")
        if subjects & set(things):
            if any(f.value == place for f in goal):
                raise Refuse("goal", f"nothing to do: '{_said(scene)}' says the goal already holds")
            cond = Fact(cond.subject, world.vocab.place_relation[place], place)
        out.append((cond, goal))
    return out


def _state_said(words: list[Unit], world: World) -> str | None:
    """The thing of a scene that only says its state ('the tv is off', "the fridge's already open"),
    or None."""
    words = [x for x in words if not (x.kind == "w" and x.w in lx.DETERMINERS)]
    if len(words) < 3 or words[0].kind != "ent" or words[0].ent not in world.settable:
        return None
    *mid, last = words[1:]
    if not mid or mid[0].w not in ("is", "are", "'s") or any(x.kind != "w" or x.w not in _STATE_SAID for x in mid[1:]):
        return None
    return words[0].ent if last.kind == "w" and world.vocab.state_words.get(last.w) in world.settable[words[0].ent] \
        else None


_STATE_SAID = {"already", "still", "now", "again", "currently", "just"}


def _there_said(clause: Clause, scene: list[Unit], world: World) -> Clause:
    """'The mug lives in the cabinet. Put it there.': a 'there' of an order with no condition and
    no place of its own is the one place the scene names."""
    act = clause.action
    k = next((i for i, x in enumerate(act) if x.kind == "w" and x.w == "there" and not (
        i + 1 < len(act) and act[i + 1].w in ("is", "are", "'s"))), None)
    places = {x.ent for x in scene if x.kind == "ent" and x.ent in world.places}
    if clause.condition is not None or k is None or len(places) != 1 or world.delivery or any(
            x.kind == "ent" and x.ent in world.places for x in act):
        return clause
    place = next(iter(places))
    at = [Unit("in", "in"), Unit("", place, "ent", place, text=place)]
    return Clause(act[:k] + at + act[k + 1:], None, clause.negating, clause.flip, clause.units)


def _calling_now(clause: Clause, scene: list[Unit], world: World) -> Clause:
    """'Blue is calling! Get their goods over to orange.': in a delivery world, a statement that
    one building calls, before an order with no condition of its own on its goods ('their', 'the
    goods'), has that call as its condition."""
    if clause.condition is not None or not world.delivery:
        return clause
    words = [x for x in scene if x.kind != "punct" and not (x.kind == "w" and x.w in _NOW)]
    if len(words) < 2 or words[0].kind != "ent" or words[0].ent not in world.places or any(
            x.kind != "w" or x.w not in lx.COPULAS and x.w not in lx.VALUE_SYNONYMS["calling"] and x.w not in (
                "'s", "has", "have") for x in words[1:]) or not any(
            x.w in lx.VALUE_SYNONYMS["calling"] for x in words[1:]):
        return clause
    goods = [x for x in clause.action if x.kind == "cargo"]
    if len(goods) != 1 or goods[0].owner not in (None, REF, words[0].ent) or any(
            x.kind in ("ent", "cargo") and x.ent == words[0].ent for x in clause.action):
        return clause  # ("Blue is calling. Take red's goods to ...": not the caller's goods)
    return Clause(clause.action, words, False, clause.flip, clause.units)


_NOW = {"now", "right", "just", "again", "currently", "already"}


def _belongs(part: list[Unit]) -> bool:
    """A statement of where a thing belongs ('The towel belongs in the closet.'): before an order
    about the same thing it sets the scene, it is no order of its own."""
    words = [x for x in part if x.kind != "punct"]
    return bool(words) and not (words[0].kind == "w" and words[0].w in lx.ACTION_VERBS) and \
        any(x.kind == "w" and x.w in ("belongs", "belong", "lives", "live") for x in words) and \
        sum(x.kind == "ent" for x in words) >= 2 and not any(  # (not "..., could you put it back where it belongs?")
            x.kind == "w" and x.w in lx.ACTION_VERBS - lx.COPULAS - {"belongs", "belong", "lives", "live"}
            for x in words)


def _joint(part: list[Unit]) -> bool:
    """A rule about two things together ('X and Y should not both be on', 'never both open')."""
    words = [x.w for x in part]
    return "both" in words and any(w in ("not", "never", "no") for w in words) and \
        sum(x.kind == "ent" for x in part) >= 2


def _sets_scene(part: list[Unit]) -> bool:
    """A statement about a thing, not an order: 'The radio sometimes gets switched off.'"""
    words = [x for x in part if x.kind != "punct"]
    if not any(x.kind in ("ent", "cargo") for x in words):
        return False
    first = words[0]
    if part[-1].w == "?" and first.w not in ("see", "notice"):
        return False  # a question sets no scene: read as a question, or refused
    watch = _watches(part)
    if any(x.w in (":", ",") and k + 1 < len(part) and part[k + 1].kind == "w" and part[k + 1].w in lx.ACTION_VERBS
           and part[k + 1].w not in lx.COPULAS for k, x in enumerate(part)):
        return False  # "Kitchen: close the fridge": an order after its label, no statement
    if any(x.w == "you" and k + 1 < len(words) and words[k + 1].kind == "w" and words[k + 1].w in _ASKED_VERBS
           for k, x in enumerate(words[:3])):
        return False  # "cuold you close the fridge": an order the words before it hide, never a scene
    return watch or not (first.kind == "w" and first.w in lx.ACTION_VERBS)


# Verbs that after a leading "you" ask for something ("... you close the fridge")
_ASKED_VERBS = {"bring", "carry", "close", "deliver", "drop", "fetch", "grab", "move", "open", "pick", "place",
                "pop", "put", "return", "send", "shut", "stick", "switch", "take", "turn", "unload", "load"}


def _remark(part: list[Unit], world: World, after: bool = False) -> bool:
    """'Work was insane today.', 'Also the coffee machine's broken again, fyi.': a sentence that
    names nothing of the world (no thing, place, goods or pronoun), states something (a copula
    or a past verb), and has no word that could ask, limit or take back an order (no condition,
    state, verb of doing, negation, quantity or 'only', 'instead', 'too'): a remark, left out."""
    words = [x for x in part if x.kind != "punct"]
    if tuple(x.w for x in words) in _REMARK_IDIOMS:
        return True  # "... no idea who put it in there"
    if len(words) < 2 or any(x.kind != "w" for x in words):
        return False
    ws = [x.w for x in words]
    for idiom in _REMARK_IDIOMS:
        while (at := next((j for j in range(len(ws)) if tuple(ws[j:j + len(idiom)]) == idiom), None)) is not None:
            del ws[at:at + len(idiom)]
    if len(ws) < len(words) and all(w in ("and", "so", "honestly", "seriously", "just", "really") for w in ws):
        return True  # "don't ask me why": nothing but what is said in passing
    told = any(w in ("i", "me", "my", "we", "us", "our") for w in ws) and any(past_verb(w) for w in ws) and not any(
        w in ("you", "your", "will", "going", "gonna", "tomorrow", "tonight", "next", "until", "till", "by", "before",
              "after", "every", "each") for w in ws)  # the writer's own story: "took me an hour to get in"
    if not ws or any(_could_ask(ws, k, world, after) and not (told and ws[k] in lx.DANGER and not (
            ws[k] in lx.COND_MARKERS_FLAT or ws[k] in _NOT_REMARK)) for k in range(len(ws))):
        return False
    return any(w in lx.COPULAS or w == "'s" or past_verb(w) for w in ws) or any(
        tuple(ws[:len(p)]) == p for p in _WHEREABOUTS)  # "can't talk, in a meeting"


def _topic_first(parts: list[list[Unit]], world: World) -> list[list[Unit]]:
    """'The book. It's on the coffee table. ...', 'Ok so the tv. Turn it off.': a sentence that only
    names one thing, before a sentence that starts with 'it': the thing is that 'it'."""
    out: list[list[Unit]] = []
    for n, part in enumerate(parts):
        words = [x for x in part if x.kind != "punct"]
        k = 0
        while k < len(words) and words[k].kind == "w" and (words[k].w in _JOT_LEADS or words[k].w in lx.DETERMINERS):
            k += 1
        nxt = parts[n + 1] if n + 1 < len(parts) else []
        at = next((j for j, x in enumerate(nxt) if x.kind != "punct"), None)
        if k == len(words) - 1 and words[k].kind == "ent" and (words[k].ent in world.movables or
                                                              words[k].ent in world.states) and \
                at is not None and nxt[at].kind == "pron" and nxt[at].w == "it" and not world.delivery:
            thing = words[k]
            parts[n + 1] = nxt[:at] + [Unit("", thing.ent, "ent", thing.ent, text=thing.text)] + nxt[at + 1:]
            continue
        out.append(part)
    return out


def _place_after_scene(parts: list[list[Unit]], world: World) -> list[list[Unit]]:
    """'The book is on the bed. Shelf please.': a place named alone, after a statement of where one
    thing is (no order before it), is where that thing goes ('put it on the shelf')."""
    out = list(parts)
    for n in range(1, len(out)):
        words = [x for x in out[n] if x.kind != "punct" and not (x.kind == "w" and (
            x.w in _JOT_TAILS or x.w in lx.DETERMINERS or x.w in ("back", "to", "on", "in", "into", "onto")))]
        before = [x for x in out[n - 1] if x.kind != "punct"]
        things = {x.ent for x in before if x.kind == "ent" and x.ent in world.movables}
        if world.delivery or len(words) != 1 or words[0].kind != "ent" or words[0].ent not in world.places or \
                len(things) != 1 or not any(x.w in ("is", "'s", "are") for x in before) or \
                starts_action(strip_lead(out[n - 1]) or out[n - 1]) or n > 1 and not all(
                    not starts_action(strip_lead(p) or p) for p in out[:n - 1]):
            continue
        out[n] = [Unit("put", "put"), Unit("", "it", "pron"), Unit("to", "to"), words[0]]
    return out


def _jotted(part: list[Unit], world: World) -> list[Unit]:
    """'apple on the sofa, fridge please', 'my phone - on the kitchen table pls', 'the mug, sink':
    a note of a thing (where it is, if said), a comma or a dash, and the one place it goes, with no
    verb: the order 'put the apple on the sofa to the fridge', whose first place is where it is."""
    if world.delivery:
        return part
    u = [x for x in part if not (x.kind == "w" and x.w in _JOT_TAILS)]
    while u and u[-1].kind == "punct":
        u = u[:-1]
    k = 0
    while k < len(u) and u[k].kind == "w" and u[k].w in _JOT_LEADS:
        k += 1
    if k >= len(u) or u[k].kind != "ent" or u[k].ent not in world.movables:
        return part
    thing, k = u[k], k + 1
    where: list[Unit] = []
    j = k
    while j < len(u) and u[j].kind == "w" and u[j].w in _JOT_FOUND:
        j += 1
    if j < len(u) and u[j].kind == "w" and u[j].w in ("on", "in", "inside", "at"):
        p = j + 1
        while p < len(u) and u[p].kind == "w" and u[p].w in lx.DETERMINERS:
            p += 1
        if p < len(u) and u[p].kind == "ent" and u[p].ent in world.places:
            where, k = u[k:p + 1], p + 1
            while k < len(u) and u[k].kind == "w" and u[k].w in ("again", "still", "now"):
                k += 1
    if k >= len(u) or u[k].w not in (",", ":", ";") and not where:
        return part
    k += u[k].w in (",", ":", ";")
    while k < len(u) and u[k].kind == "w" and (u[k].w in ("back", "to", "into", "onto", "in", "on", "inside") or
                                                u[k].w in lx.DETERMINERS):
        k += 1
    if k != len(u) - 1 or u[k].kind != "ent" or u[k].ent not in world.places or \
            where and u[k].ent == where[-1].ent:
        return part
    return [Unit("put", "put"), Unit("the", "the"), thing] + where + [Unit("to", "to"), u[k]]


# Words around a note of where a thing goes ("apple on the sofa, fridge please")
_JOT_TAILS = {"please", "pls", "plz", "plse", "thanks", "thx", "ta", "cheers", "ty", "x", "xx", "asap", "now", "!"}
_JOT_LEADS = {"the", "my", "your", "our", "a", "an", "any", "all", "ok", "okay", "so", "and", "also", "oh", "right"}
_JOT_FOUND = {"is", "are", "'s", "lying", "sitting", "left", "you", "spot", "find", "see", "that", "which", "still",
              "again"}


def _writer_plan(part: list[Unit]) -> bool:
    """'... I'll run it tonight.', '... I want to read it later.': after an order, what the writer
    will do with the thing themself, with a verb no order here asks for, and a time of their own."""
    ws = [x.w for x in part if x.kind != "punct"]
    if len(ws) < 3 or ws[0] not in ("i", "we"):
        return False
    for lead in (("will",), ("want", "to"), ("need", "to"), ("am", "going", "to"), ("are", "going", "to"),
                 ("have", "to"), ("would", "like", "to"), ("can",)):
        if tuple(ws[1:1 + len(lead)]) == lead:
            k = 1 + len(lead)
            break
    else:
        return False
    if k >= len(ws) or ws[k] not in _OWN_VERBS:
        return False
    rest = ws[k + 1:]
    if rest[:2] in (["to", "it"], ["to", "them"], ["with", "it"]):
        rest = rest[1:]  # "listen to it"
    if rest[:1] in (["it"], ["them"]):
        rest = rest[1:]
    return all(w in _OWN_TIMES for w in rest)


# What the writer does with a thing themself, which no order here asks for
_OWN_VERBS = {"read", "run", "use", "watch", "wear", "eat", "finish", "play", "need", "charge", "wash", "dry", "iron",
              "cook", "fix", "empty", "load", "check", "listen"}
# ... and when ("later", "tonight", "in the morning", "after dinner", "when I get home")
_OWN_TIMES = {"later", "tonight", "tomorrow", "today", "in", "the", "morning", "evening", "afternoon", "after",
              "dinner", "lunch", "breakfast", "work", "when", "i", "get", "home", "back", "first", "thing", "on",
              "soon", "at", "some", "point", "again", "myself", "then", "properly", "this", "weekend", "before",
              "bed", "sleep", "anyway", "probably", "maybe"}


def _chitchat(part: list[Unit], world: World) -> bool:
    """'Back around six.', 'stuck in traffic, 20 mins', 'We did 14 drops yesterday, a record!',
    'Thanks for yesterday!': a sentence of the writer's day, with a time or a count in it that
    no order is near. It names nothing of the world (no thing, place, goods or pronoun), asks
    nothing (no condition, verb of doing, modal, negation or word that limits), ends in no ':'
    that heads what follows, and is of one of three kinds: where the writer is or will be (it
    starts so: 'back', 'stuck', 'in a meeting', "I'll be"), what happened (a verb in the past and
    no word of what is to come), or thanks for something done. A bare time ('Tonight.', 'In 20
    mins.') is none of them and stays, to be refused."""
    words = [x for x in part if x.kind != "punct"]
    dummy = {k for k, x in enumerate(words) if x.kind == "pron" and x.w == "it" and k + 1 < len(words) and
             words[k + 1].w in ("is", "'s", "was")}  # "It's 7pm and I'm shattered", "it's chaos here"
    if len(words) < 2 or part[-1].w == ":" or any(x.kind != "w" and k not in dummy for k, x in enumerate(words)):
        return False
    ws = [x.w for k, x in enumerate(words) if k not in dummy]
    past = any(w in _CHAT_PAST or past_verb(w) for w in ws) and not any(w in ("will", "going", "gonna") for w in ws)
    timed = [w for w in ws if w in lx.DANGER_IN_CONDITION or any(ch.isdigit() for ch in w) or
             past and w in _CHAT_SINCE]
    if not timed or any(w not in _CHAT_TIMES and not _counted(w) and not (past and w in _CHAT_SINCE) for w in timed):
        return False
    where = next((len(p) for p in _WHEREABOUTS if tuple(ws[:len(p)]) == p), 0)
    rest = [w for w in ws[where:] if w not in timed]  # ("off to the gym", "running late": not an order)
    if any(w in _NOT_REMARK - {"just", "all"} or w in lx.COND_MARKERS_FLAT or w in lx.MODALS - {"have", "has", "had"}
           or w in world.value_words or lx.norm(w) in world.value_words or w in _RETRACTS - {"for"} or
           w in _CHAT_AHEAD and not (past and w in _CHAT_SINCE) for w in rest):
        return False
    verbs = [k for k, w in enumerate(ws) if k >= where and w in lx.ACTION_VERBS and w not in _CHAT_VERBS and not (
        k and ws[k - 1] in _NOUN_BEFORE | {"of", "for"} or ws[k - 1][:1].isdigit() or ws[k - 1] in _COUNT_WORDS)]
    if verbs and (not past or any(_start_of(part, dummy, k) for k in verbs)):
        return False  # ("wait 20 mins", "give it an hour"; in a story only a verb that starts a clause)
    clock = bool(dummy) and min(dummy) == 0 and len(ws) > 1 and _counted(ws[1])  # "It's 7pm"
    thanks = ws[0] == "for" and any(w.endswith("ing") or w in ("yesterday", "earlier", "last") for w in ws[1:])
    return bool(where) or past or thanks or clock


def _start_of(part: list[Unit], dummy: set[int], k: int) -> bool:
    """Whether the k-th word of a would-be chat (punctuation and a dummy 'it' aside) starts a
    clause: its first word, or one after a comma, 'and' or 'then' ('wait', not 'long shift')."""
    words = [x for x in part if x.kind != "punct" or x.w == ","]
    seen, n = -1, 0
    for i, x in enumerate(words):
        if x.kind == "punct" or x.kind == "pron" and n in dummy:
            n += x.kind != "punct"
            continue
        seen += 1
        if seen == k:
            return i == 0 or words[i - 1].w in (",", "and", "then", "please", "just", "so")
        n += 1
    return False


def _counted(w: str) -> bool:
    """'20', '3-0', '14', 'two': a number said in passing."""
    return w in _COUNT_WORDS or any(ch.isdigit() for ch in w) and all(ch.isdigit() or ch in "-:.,/" for ch in w) or \
        w[:-2].isdigit() and w[-2:] in ("am", "pm", "st", "nd", "rd", "th")


# Times and counts of the writer's day that bear on no order when said apart from one
_COUNT_WORDS = {"two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "couple", "few", "several",
                "half"}
_CHAT_TIMES = _COUNT_WORDS | {"today", "yesterday", "tonight", "morning", "evening", "afternoon", "night", "hour",
                              "hours", "minutes", "monday", "tuesday", "wednesday", "thursday", "friday", "saturday",
                              "sunday", "weekend", "noon", "lunch", "dinner", "breakfast", "o'clock", "pm",
                              "lunchtime", "midday"}
# Words of what is to come, or of a time the order could wait for ("back by six, then ...")
_CHAT_AHEAD = {"you", "your", "tomorrow", "next", "by", "before", "after", "every", "each", "then", "when",
               "whenever", "once", "if", "while", "during", "soon", "later", "from", "starting", "since"}
# Verbs of what happened in the writer's day ("we did 14 drops"), and with them the verbs of such a day
# that order nothing ("back around six": 'be')
_CHAT_PAST = {"did", "was", "were", "had", "went", "came", "made", "got", "missed", "ran", "rang", "sat", "took",
              "lost", "won", "saw", "slept", "ate", "spent"}
_CHAT_VERBS = _CHAT_PAST | {"be", "am", "is", "are", "'s", "'m", "'re", "been", "left"}
# Words of a past story that bound its own time, not an order's ("the meeting ran till 6")
_CHAT_SINCE = {"till", "until", "since", "ago", "earlier", "already", "last", "before", "after"}
# Openings of where the writer is or will be ("Back around six.", "In a meeting till ...")
_WHEREABOUTS = tuple(tuple(p.split()) for p in (
    "back", "home", "stuck", "running late", "late", "in a meeting", "in meetings", "at work", "on my way",
    "on the way", "off to", "out", "away", "driving", "busy", "i will be", "i am", "we will be", "we are",
    "i will be back", "be back", "be home", "should be back", "should be home"))


def _could_ask(ws: list[str], k: int, world: World, after: bool) -> bool:
    """Whether the k-th word of a would-be remark could ask, limit or take back an order: a
    condition, a state (a delivery world's call aside: with no building named it is no one's), a
    verb of doing (not as a noun: 'your shift'), a modal, a word of _NOT_REMARK, and after an
    order a word that could take it back."""
    w = ws[k]
    verb = w in lx.ACTION_VERBS - {"have", "has", "had"} and not (k and ws[k - 1] in _NOUN_BEFORE)
    state = not world.delivery and (w in world.value_words or lx.norm(w) in world.value_words)
    return w in _NOT_REMARK or after and w in _RETRACTS or verb or state or w in lx.COND_MARKERS_FLAT or \
        w in lx.MODALS - {"has", "have", "like"} or w in _REVERSALS or \
        w in lx.DANGER and w not in _ANYWAY_TIMES | {"today", "later", "awhile"}


# Words that turn an order round ("Route is reversed this week.")
_REVERSALS = {"reversed", "reverse", "backwards", "swapped", "opposite", "inverted", "flipped"}


def _placed_after(parts: list[list[Unit]], world: World) -> list[list[Unit]]:
    """'Could the apple go back where it belongs? It's been sitting on the desk all week.': a
    sentence after an order on one thing that only says where 'it' is reads as the statement
    before the order ('The apple has been sitting on the desk. ...'), whose place is the condition.
    So does such a sentence after the order's comma ("Put the remote on the coffee table, it's on
    the couch.") and one that leaves 'it' out ("... Is on kitchen table now.")."""
    if world.delivery:
        return parts
    out = list(parts)
    n = 0
    while n < len(out):
        part = out[n]
        k = max((i for i, x in enumerate(part) if x.w == ","), default=None)
        if k is not None and part[k + 1:k + 2] and part[k + 1].kind == "pron" and part[k + 1].w in ("it", "its"):
            tail = ([Unit("it", "it", "pron"), Unit("is", "is")] if part[k + 1].w == "its" else [part[k + 1]]) + \
                part[k + 2:]
            if _where_it_is(tail, world) is not None and _order_on_one(part[:k], world) is not None:
                out[n:n + 1] = [part[:k], tail]
        n += 1
    for n in range(1, len(out)):
        words = _where_it_is(out[n], world)
        thing = _order_on_one(out[n - 1], world) if words is not None else None
        if thing is not None:
            out[n - 1:n + 1] = [[Unit("", thing, "ent", thing, text=thing)] + words[1:], out[n - 1]]
    return out


def _comma_statement(parts: list[list[Unit]]) -> list[list[Unit]]:
    """'close the fridge, it stays open.': after an order and its comma, how 'it' stays is a sentence
    of its own (a statement, never the order's goal)."""
    out: list[list[Unit]] = []
    for part in parts:
        c = next((k for k, x in enumerate(part) if x.w == "," and part[k + 1:k + 2] and part[k + 1].kind == "pron" and
                  part[k + 1].w in ("it", "they") and part[k + 2:k + 3] and part[k + 2].w in _IT_DOES), None)
        if c is not None and starts_action(strip_lead(part[:c]) or part[:c]) and not any(
                x.w in lx.COND_MARKERS_FLAT or x.w in ("case", "time") for x in part[:c]):
            out += [part[:c], part[c + 1:]]
        else:
            out.append(part)
    return out


_IT_DOES = {"stays", "stay", "keeps", "remains", "stayed", "remained"}  # (which an order's 'keep' could take)


def _where_it_is(part: list[Unit], world: World) -> list[Unit] | None:
    """The words of "It's been sitting on the desk all week." (with 'it' put back in "Is on the
    desk now."), or None for a sentence that says more than where 'it' is."""
    words = [x for x in part if x.kind != "punct"]
    if words[:1] and words[0].w == "is":
        words = [Unit("it", "it", "pron")] + words
    if len(words) < 3 or words[0].kind != "pron" or words[0].w != "it":
        return None
    places = [k for k, x in enumerate(words) if x.kind == "ent"]
    if len(places) != 1 or words[places[0]].ent not in world.places or not any(
            x.w in lx.AT_PREPS for x in words[1:places[0]]) or not all(
            x.kind == "w" and (x.w in FOUND_BETWEEN or x.w in lx.COPULAS or x.w in ("been", "has"))
            for x in words[1:places[0]]) or not all(x.kind == "w" and x.w in _SCENE_DROP | _WHERE_TAIL
                                                   for x in words[places[0] + 1:]):
        return None
    return words


_WHERE_TAIL = {"again", "now", "still", "currently", "right", "at", "the", "moment"}  # "... on the bed at the moment"


def _order_on_one(part: list[Unit], world: World) -> str | None:
    """The one movable thing an order acts on, or None."""
    things = {x.ent for x in part if x.kind == "ent" and x.ent in world.movables}
    if len(things) != 1 or not starts_action(strip_lead(part) or part) and not any(
            x.w in ("could", "can", "would", "please") for x in part[:2]):
        return None
    return next(iter(things))


# "forget (about) the X", "scratch X", "scrap the X one", "never mind X": an order before taken back by its
# subject's name
_TAKE_BACK = tuple(tuple(p.split()) for p in lx.TAKE_BACK)
_TAKE_BACK_LEAD = {",", "actually", "oh", "hmm", "ok", "okay", "and", "so", "wait", "no", "um", "uh", "oops", "sorry",
                   "but", "also", "just", "please"}
_TAKE_BACK_TAILS = {"one", "ones", "bit", "part", "job", "order", "delivery", "pickup", "run", "task", "thing",
                    "building", "please", "too", "then", "for", "now", "today"}
# The first words of a reason given after the comma ("..., they cancelled", "..., I'll do it myself")
_REASON_STARTS = {"i", "we", "they", "he", "she", "someone", "somebody", "that", "it", "its", "their", "there",
                  "the", "kids", "my", "our", "mum", "dad", "since", "because", "cause", "as", "myself"}


# Words that open a correction said as a whole order again ("Actually, when red calls, ...")
_RESTATE_LEADS = {"actually", "sorry", "correction", "wait", "no", "oops", "i", "mean", "meant", "rather", ",", ":",
                  "update", "so"}


def _restated(part: list[Unit]) -> list[Unit] | None:
    """'Actually, when red calls, take them to green.', 'Correction: for red, take theirs to
    yellow.': a delivery order said again after a correction's opener, which replaces the orders of
    the same caller before it; the part without its opener ('for red,' as 'when red calls,'), or
    None."""
    k = 0
    while k < len(part) and part[k].kind in ("w", "punct") and part[k].w in _RESTATE_LEADS:
        k += 1
    if not k or not any(x.w in ("actually", "sorry", "correction", "update", "rather", "oops") for x in part[:k]) or \
            k >= len(part):
        return None
    rest = part[k:]
    if rest[0].w in ("when", "whenever", "if", "once"):
        return rest
    if rest[0].w == "for" and len(rest) > 3 and rest[1].kind == "ent" and rest[2].w == ",":
        call = [Unit("when", "when"), rest[1], Unit("calls", "call"), Unit(",", ",", "punct")]
        return call + rest[3:]
    return None


def _called_off(part: list[Unit]) -> list[Unit] | None:
    """'Never mind, put the book on the desk.', 'Oh forget it.': a part that opens by calling off
    what was said before it, with nothing named; what it says after that ([] for nothing), or None."""
    k = 0
    while k < len(part) and part[k].kind in ("w", "punct") and part[k].w in _CALL_OFF_LEADS:
        k += 1
    said = [x.w for x in part[k:k + 3]]
    n = next((len(p) for p in _CALL_OFF if said[:len(p)] == list(p)), 0)
    if not n or k + n < len(part) and part[k + n].w not in (",", ";", ":", ".", "!"):
        return None
    rest = part[k + n:]
    while rest and rest[0].kind == "punct":
        rest = rest[1:]
    return rest


_CALL_OFF = tuple(tuple(p.split()) for p in (
    "never mind that", "never mind it", "never mind", "nevermind", "forget it", "forget that", "cancel that",
    "disregard that", "scratch that"))
_CALL_OFF_LEADS = {",", "actually", "oh", "ok", "okay", "hmm", "um", "uh", "no", "wait", "sorry", "so", "and", "but",
                   "ah", "erm", "just"}


def _abandoned(parts: list[list[Unit]], clauses) -> list[list[Unit]]:
    """'If the tv is... oh never mind. Just close the fridge.': a condition cut off and called off
    in the part after it goes, with the words that call it off."""
    out: list[list[Unit]] = []
    for part in parts:
        after = _called_off(part) if out else None
        if after is not None and clauses.only_condition(out[-1]):
            out.pop()
            if any(x.kind != "punct" for x in after):
                out.append(after)
            continue
        out.append(part)
    return out


def _taken_back(part: list[Unit]) -> tuple[set[str], list[Unit]] | None:
    """('forget the fridge, open the cabinet' ->) the names an order is taken back by, and what
    the part asks after them ([] for nothing, or a reason given for it); None for no such part."""
    k = 0
    while k < len(part) and part[k].kind in ("w", "punct") and part[k].w in _TAKE_BACK_LEAD:
        k += 1
    verb = next((v for v in _TAKE_BACK if [x.w for x in part[k:k + len(v)]] == list(v)
                 and all(x.kind == "w" for x in part[k:k + len(v)])), None)
    if verb is None:
        return None
    j = k + len(verb)
    names: set[str] = set()
    while j < len(part) and part[j].kind != "punct":
        x = part[j]
        if x.kind == "ent" and x.ent is not None:
            names.add(x.ent)
        elif x.kind == "cargo" and x.owner not in (None, REF):
            names.add(x.owner)
        elif not (x.kind == "w" and (x.w in ("the", "about", "that", "those", "this", "and", "'s") or
                                      x.w in _TAKE_BACK_TAILS)):
            return None  # ("forget to close it", "skip the queue": no name of an order)
        j += 1
    if not names:
        return None
    rest = part[j:]
    while rest and rest[0].kind == "punct" and rest[0].w in (",", ";", ":"):
        rest = rest[1:]
    one = not any(x.w in (",", ";", "and", "then", "but", "so") for x in rest)  # (a reason, then an order: both)
    if one and (rest and rest[0].kind in ("w", "pron") and rest[0].w in _REASON_STARTS | {"'s"} and (
            rest[0].w in ("i", "we", "they", "he", "she", "someone", "somebody", "myself") or not any(
                x.w in lx.ACTION_VERBS - lx.COPULAS for x in rest)) or rest and rest[0].kind in ("ent", "pron") and
                len(rest) > 1 and rest[1].w in ("'s", "is", "are", "was", "has", "have", "will") and not any(
                x.w in lx.ACTION_VERBS - lx.COPULAS for x in rest[2:])):
        rest = []  # "..., they cancelled", "..., red's closed today": the reason, which asks nothing
    return names, rest if any(x.kind != "punct" for x in rest) else []


def _without(names: set[str], out: list[Task], standing: list[Task], prev_tasks: list[Task], starts: list[int]):
    """The tasks said so far without those whose subject (a thing, or a caller) `names` takes
    back; None where no task is about them (nothing said before: 'never mind the radio, ...'),
    refused where a name is also a place a task keeps."""
    def subjects(task: Task) -> set[str]:  # a thing, or a caller (whose goods a goal moves)
        return {f.subject.removeprefix("goods_") for f in (task[0], *task[1])}
    said = " and ".join(sorted(names))
    if any(t[0].subject in names and not any(g.subject.removeprefix("goods_") in names for g in t[1]) for t in out):
        raise Refuse("instruction", f"taking back {said} is unclear: {said} is the condition of an order; say "
                                    "whether the order or its condition goes")
    if any(f.value in names for t in out for f in (t[0], *t[1])):
        raise Refuse("instruction", f"taking back {said} is unclear: {said} is also a place an order names; "
                                    "say which order to drop")
    gone = [t for t in out if subjects(t) & names]
    if not gone:
        return None
    keep = [t for t in out if t not in gone]
    return keep, [t for t in standing if t not in gone], [t for t in prev_tasks if t not in gone], \
        _shifted(starts, out, gone)


def _shifted(starts: list[int], out: list[Task], gone: list[Task]) -> list[int]:
    """Where each part's tasks begin in `out` once the tasks `gone` are taken out of it."""
    return [sum(1 for t in out[:s] if t not in gone) for s in starts]


def _said(part: list[Unit]) -> str:
    """A part's words as written, for a message."""
    return " ".join(x.text or x.w for x in part if x.kind != "punct")


def _report_marks(instruction: str) -> frozenset[str]:
    """The words of a message that mark a note as a report and that the forms drop before the
    parts are read ('lol', 'btw', 'Help!'); POLITE for a message of one sentence that says
    'please', whose note is an order ('tv off again please')."""
    said = lx.words(instruction)
    marks = {w for w in said if w in _RAW_REPORT_MARKS}
    if any(a == "help" and b in ("!", ".") for a, b in pairwise(said)):
        marks.add("help")
    if not any(w in lx.CLAUSE_END for w in said[:-1]) and any(w in ("please", "pls", "plz", "kindly") for w in said):
        marks.add(POLITE)
    return frozenset(marks)


POLITE = "<polite>"


def _reported_note(part: list[Unit], world: World, marks: frozenset[str] = frozenset()) -> bool:
    """A note of a thing and its state with a word that marks it as a report ('fridge open
    again', 'tv still on', 'Emergency: stove on.', 'Btw tv on.', 'tv on :('): it tells how things
    are, and reading it as an order would make the state it complains of."""
    said = [x for x in part if x.kind != "punct"]
    if not marks and not any(x.kind == "w" and x.w in _REPORT_MARKS for x in said) or part[-1].w == "?":
        return False  # ("computer still on? turn it off ...": a question, read as one)
    cut = max((k + 1 for k, x in enumerate(part[:6]) if x.w in (":", ",", "!")), default=0)
    body = [x for x in part[cut:] if x.kind != "punct" and not (x.kind == "w" and (
        x.w in _REPORT_MARKS or x.w in lx.DETERMINERS))]
    if not body or body[0].kind != "ent" or len(body) < 2:
        return False
    return all(x.kind == "w" and (x.w in world.value_words or x.n in world.value_words or x.w in lx.AT_PREPS or
                                  x.w in ("as", "like", "over", "there", "here", "now", "and"))
               or x.kind == "ent" and x.ent in world.places for x in body[1:])


# ... and those of them that the forms drop before the parts are read
_RAW_REPORT_MARKS = {"lol", "lmao", "btw", "fyi", "heads", "smh", "ffs", "ugh", "argh", "sigh"}
# Words that mark a note of a state as a report, not an order
_REPORT_MARKS = {"again", "still", "always", "usual", "lol", "btw", "emergency", "warning", "help", "problem",
                 "problems", "issue", "issues", "update", "alert", "heads", "psa", "fyi", "previously", "earlier",
                 "noticed", "yikes", "oops", "whoops", "omg", "frown", "apparently", "currently", "seriously",
                 "status", "report", "observed", "found", "spotted", "saw", "checked"}


def _later_condition(parts: list[list[Unit]], clauses: Clauses, world: World) -> list[list[Unit]]:
    """'Take purple's goods to black. Only when purple calls, though.': a sentence that is only
    'only' and a condition, after an order that has none, is that order's condition (an aside
    after it, 'they're the ones paying', left out)."""
    out = list(parts)
    n = 1
    while n < len(out):
        said = [x for x in out[n] if x.kind != "punct" or x.w == ","]
        c = max((k for k, x in enumerate(said) if x.w == ","), default=None)
        if c is not None and said[:1] and said[0].w in _LATER_LEADS | {"only"} and _aside(said[c + 1:], world):
            said = said[:c]  # ("Only when green calls though, they're the ones paying.")
        led = []
        while said and said[0].w in _LATER_LEADS:
            led.append(said[0].w)
            said = said[1:]
        while said and (said[-1].w in _LATER_TAILS or said[-1].w == ","):
            said = said[:-1]
        if len(led) > 1 and led[-2] in ("that", "this", "it") and led[-1] in ("is", "applies", "holds") and said and \
                clauses.marker_at(said, 0, True):  # ("This applies whenever yellow calls.")
            said = [Unit("only", "only")] + said  # "That's only when red calls.": its "only" went with the words
        prev = out[n - 1]
        if len(said) < 3 or said[0].w != "only" or not clauses.marker_at(said, 1, True) or \
                any(x.w in ("only", "not", "never", "no", "too", "also", "and", "then", ",") or x.w in lx.PEOPLE
                    for x in said[1:]) or not clauses.only_condition(said[1:]) or \
                clauses.has_marker(prev) or not _asks_delivery(prev) \
                or any(x.w == "only" for x in prev):
            n += 1
            continue
        end = len(prev)
        while end and prev[end - 1].kind == "punct":
            end -= 1
        out[n - 1:n + 1] = [prev[:end] + [Unit(",", ",", "punct")] + said[1:] + prev[end:]]
    for n, part in enumerate(out):  # "Only if the fridge is open, close it.": the condition of its own order
        k = next((i for i, x in enumerate(part) if x.kind != "punct"), None)
        if k is not None and k + 1 < len(part) and part[k].w == "only" and clauses.marker_at(part, k + 1, True) and \
                _orders(part[k + 1:]) and not (n and _asks_delivery(out[n - 1]) and not clauses.has_marker(out[n - 1])):
            out[n] = part[:k] + part[k + 1:]  # (after an order with no condition: whose condition is it?)
    return out


def _asks_delivery(part: list[Unit]) -> bool:
    """Whether a part orders something, or says where things go ('Purple's stuff goes to red.',
    "Red's goods to blue.")."""
    return _orders(part) or any(x.w in ("goes", "go", "gets") for x in part) or any(
        x.w in lx.TO_PREPS and y.kind == "ent" for x, y in pairwise(part))


# Said before and after the 'only' of a later condition ("But only when ..., though.")
_LATER_LEADS = {"but", "and", "oh", "ok", "okay", "so", "though", "mind", "you", "-", "that", "this", "it", "is",
                "'s", "obviously", "of", "course", "naturally", "applies", "holds"}
_LATER_TAILS = {"though", "tho", "please", "pls", "mind", "you", "ok", "okay", "thanks", "thx", "obviously", "of",
                "course", "naturally"}


def _before_anyway(parts: list[list[Unit]], world: World) -> list[list[Unit]]:
    """'Long night, the baby was up three times ... Anyway, if you could put the plate back ...':
    the talk before an 'anyway' that starts a later sentence is left out, when it names nothing of
    the world, orders nothing and could limit nothing (no condition, negation, modal, state, time
    of the order, quantity, test or doubt: "Everything off please. Anyway, ..." stays)."""
    at = next((n for n, p in enumerate(parts) if n and next((x.w for x in p if x.kind != "punct"), None) in
               _ANYWAY), None)
    if at is None:
        return parts
    talk = [x for p in parts[:at] for x in p]
    talk = [x for x in talk if x.kind != "punct" or x.w == ","]
    while talk and talk[0].w == ",":
        talk = talk[1:]
    if len(talk) > 2 and talk[0].w in ("it", "this") and talk[1].w == "is":
        comma = next((k for k, x in enumerate(talk) if x.w == ","), 2)
        talk = talk[comma:] if comma <= 6 else talk[2:]  # "Hey, it's Sam from dispatch, ..."
    if any(x.kind in ("ent", "cargo", "pron") or x.kind == "w" and (
            x.w in lx.COND_MARKERS_FLAT or x.w in lx.NEGATORS or x.w in _ANYWAY_BLOCKS or
            x.w in lx.MODALS - {"have", "has", "like"} or x.w in lx.DANGER and x.w not in _ANYWAY_TIMES or
            x.w in world.value_words or x.w in _RETRACTS - {"meant", "for", "change"} or x.w in _ANYWAY_DOUBTS)
            for x in talk) or any(starts_action(strip_lead(p) or p) for p in parts[:at]):
        return parts
    first = parts[at]
    k = next(i for i, x in enumerate(first) if x.kind != "punct")
    while k < len(first) and (first[k].w in _ANYWAY or first[k].kind == "punct"):
        k += 1  # "Anyway, reminder for today: ...": the 'anyway' goes too
    return [first[k:]] + parts[at + 1:]


_ANYWAY = {"anyway", "anyways", "anyhow"}
# Words of the talk before 'anyway' that doubt or take back what follows
_ANYWAY_DOUBTS = {"joke", "joking", "kidding", "sure", "unsure", "maybe", "perhaps", "might", "test", "testing",
                  "confirm", "decide", "thoughts", "mind", "changed", "cancel", "myself", "handle", "wrong", "ignore"}
# Times of the talk before 'anyway' that tell of the writer's day, not of the order
_ANYWAY_TIMES = {"morning", "night", "evening", "afternoon", "today", "yesterday", "minutes", "three", "half",
                 "breakfast", "lunch", "dinner"}
# Words of the talk before 'anyway' that could still bear on the order
_ANYWAY_BLOCKS = {"only", "just", "except", "instead", "unless", "until", "till", "but", "cancel", "ignore", "forget",
                  "wait", "rule", "rules", "order", "orders", "please", "everything", "all", "nothing", "every", "each",
                  "both", "either", "same", "usual", "routine", "test", "testing", "trial", "trialling", "practice",
                  "reverse", "reversed", "backwards", "swap", "says", "said", "disagrees", "wrong", "starting",
                  "schedule", "plan", "exercise", "pretend", "approval", "pending", "scratch", "first", "part",
                  "route", "routes", "deliveries", "pickups", "runs", "devices", "appliances", "doors", "screens",
                  "drill", "simulation", "simulated", "max", "maximum", "minimum", "unconfirmed", "waiting",
                  "confirmation", "hold", "max", "limit", "hypothetical", "example", "demo"}


def _about_me(part: list[Unit], world: World) -> bool:
    """'I can never work these gadgets.', "I'm not very good with these things.", 'My knees are not
    what they were.': what the writer says of themselves, naming nothing of the world and asking
    nothing (no 'you', no verb of doing, no time or condition), even with a negation."""
    ws = [x.w for x in part if x.kind != "punct"]
    if len(ws) < 3 or any(x.kind not in ("w", "punct") and not (x.kind == "pron" and x.w in ("these", "those", "they"))
                          for x in part) or ws[0] not in ("i", "my") or \
            ws[:2] == ["i", "will"]:
        return False
    return not any(w in _ME_ASKS or w in _NOT_REMARK - lx.NEGATORS - {"these", "things"} or
                   w in lx.ACTION_VERBS - _ME_VERBS or
                   w in lx.COND_MARKERS_FLAT or
                   w in lx.DANGER - {"never", "not", "no"} or w in world.value_words for w in ws)


_ME_ASKS = {"request", "order", "orders", "cancelled", "canceled", "changed", "plan", "plans", "mistake", "wrong",
            "joke", "kidding", "you", "your", "u", "ur", "want", "wants", "need", "needs", "prefer", "rather",
            "wish", "would", "'d", "d",  # ("I like some sound in the house.", "I hate a silent room.": of the writer)
            "please", "should", "must", "mind", "later", "tonight", "tomorrow", "soon", "then", "instead", "it", "them",
            "one", "ones", "everything", "all", "nothing", "anything"}
_ME_VERBS = {"work", "do", "go", "get", "have", "make", "use", "try", "keep", "stay"}


def _story_head(part: list[Unit], world: World) -> list[Unit]:
    """'I was reading last night, the book's still on the bed, can you ...': the writer's story
    before the first comma, naming nothing of the world, is left out when the world's things follow."""
    c = next((k for k, x in enumerate(part) if x.w == ","), None)
    if c is None or c < 2 or not any(x.kind == "ent" for x in part[c + 1:]):
        return part
    head = part[:c]
    ws = [x.w for x in head if x.kind == "w"]
    if len(ws) != len(head) or not ws or ws[0] not in ("i", "we", "so", "well", "ok", "okay") or \
            not _remark(head, world, after=False):
        return part
    return part[c + 1:]


def _aside_tail(part: list[Unit], world: World) -> list[Unit]:
    """'... switch the radio on, it's way too quiet in here', 'Open the dishwasher, I'll unload it
    later.': after an order and a comma, what the writer will do or how things are, asking
    nothing, is left out."""
    for c in range(len(part) - 2, 0, -1):
        if part[c].w != ",":
            continue
        head = part[:c]
        tail = tuple(x.w for x in part[c + 1:] if x.kind != "punct")
        if tail in _REMARK_IDIOMS:  # "My mobile is in the fridge, don't ask."
            return head + [x for x in part[c + 1:] if x.kind == "punct" and x.w != ","]
        if not any(x.kind == "ent" for x in head) or not _orders(head):
            return part
        end = len(part)
        while end > c + 1 and part[end - 1].kind == "punct":
            end -= 1
        if _aside(part[c + 1:end], world) or _remark(part[c + 1:end], world, after=True) or \
                _others_doing(part[c + 1:end], world):
            return head + [x for x in part[end:] if x.w != ","]  # (or a remark: "..., the cat keeps getting in")
    return part


def _aside(part: list[Unit], world: World) -> bool:
    """Whether a clause only says what the writer will do ('I'll unload it later', 'I'm going to
    lie down') or how things are ('it's too quiet in here'), naming nothing of the world and with
    no word that could limit or take back an order."""
    words = [x for x in part if x.kind != "punct"]
    said = tuple(x.w or x.text for x in words)
    if any(said[-len(p):] == p and all(w in ("i", "am", "just", "now", "so") for w in said[:-len(p)])
           for p in _OFF_TO_BED):
        return True  # "..., I'm going to bed"
    if len(words) < 3 or any(x.kind in ("ent", "cargo") for x in words):
        return False
    ws = [x.w for x in words]
    writer = next((len(p) for p in _WRITER_DOES if tuple(ws[:len(p)]) == p), 0)
    if writer and not any(w in _WRITER_OWN for w in ws[writer:writer + 3]):
        return False  # (what else the writer will do may take the order back: "I'll do it myself")
    if any(w in _NOT_ASIDE or w in lx.DANGER - {"later", "in", "here", "there"} for w in ws):
        return False  # ("it's a joke", "it's for tomorrow", "it's blue's day off")
    if any((w in _ASIDE_BLOCKS and not (w == "too" and k + 1 < len(ws))) or w in lx.COND_MARKERS_FLAT or
           w in world.value_words and not world.delivery and not writer and not (k and ws[k - 1] in (
               "too", "so", "very", "really")) for k, w in enumerate(ws)):  # ("too quiet": very; the writer's own)
        return False
    if writer:
        return not any(w in ("you", "your", "want", "need", "needs", "like", "prefer", "would", "should", "must",
                             "please", "asked", "told") for w in ws[writer:])
    if world.delivery and any(w in lx.VALUE_SYNONYMS["calling"] for w in ws):
        return False  # ("they are calling again")
    return ws[0] in ("it", "its", "that", "this", "there", "they") and (ws[0] == "its" or ws[1] in lx.COPULAS) and \
        not any(w in lx.ACTION_VERBS and w not in lx.COPULAS for w in ws[1:])


def _others_doing(part: list[Unit], world: World) -> bool:
    """'..., the cricket's about to start', "..., you're letting all the cold out": after an order,
    what something of no world does (a subject no list knows, and its verb) or what the reader is
    doing, naming nothing of the world, with no time, number, condition, negation or ask."""
    words = [x for x in part if x.kind != "punct"]
    ws = [x.w for x in words]
    if len(ws) < 3 or any(x.kind != "w" for x in words) or any(
            w in _NOT_ASIDE or w in _ASIDE_BLOCKS or w in _OTHERS_BLOCK or w in lx.DANGER or w in lx.NEGATORS or
            w in lx.COND_MARKERS_FLAT or w in lx.MODALS or w in world.value_words or w in lx.PEOPLE - {"you"} or
            w in lx.HOUSEHOLD or any(ch.isdigit() for ch in w) for w in ws):
        return False
    if ws[0] == "you" and ws[1] in ("are", "is") and ws[2].endswith("ing") and ws[2] not in lx.ACTION_VERBS:
        return not any(w in lx.ACTION_VERBS and w not in lx.COPULAS for w in ws[3:])  # "you're letting the cold out"
    return ws[0] in ("the", "my", "our", "his", "her", "their") and not world.is_known(ws[1]) and \
        ws[2] in ("is", "are", "was", "has", "have", "keeps", "will", "starts", "begins", "comes", "gets")


# Words after an order that tie what follows to it: a time, a number, a rule
_OTHERS_BLOCK = {"at", "by", "in", "on", "from", "for", "minutes", "minute", "hours", "hour", "o'clock", "oclock", "pm",
                 "am", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
                 "twelve", "half", "quarter", "noon", "midnight", "morning", "evening", "night", "it", "them",
                 "this", "that", "these", "those", "your"}


_OFF_TO_BED = tuple(tuple(p.split()) for p in (
    "going to bed", "off to bed", "heading to bed", "going to lie down on the sofa"))
# What the writer will do, or is off to ("I'll unload it later", "I'm going to lie down").
_WRITER_DOES = tuple(tuple(p.split()) for p in (
    "i am just going to", "i am going to", "we are going to", "i will", "we will", "i am off", "i am heading",
    "i have", "i had", "i was", "i am"))
# What the writer does that leaves the order as it is ("I'll unload it later", "I'm going to lie down")
_WRITER_OWN = {"bed", "sleep", "lie", "nap", "rest", "crash", "collapse", "shower", "bath", "out", "home", "unload",
               "empty", "eat", "cook", "working", "work", "busy", "knackered", "exhausted", "tired", "shattered",
               "beat", "off", "heading", "leaving", "popping", "running"}
# Words that make a would-be aside a limit, a doubt or a retraction
_NOT_ASIDE = {"joke", "joking", "kidding", "wrong", "mistake", "changed", "mind", "cancel", "cancelling", "canceling",
              "undo", "myself", "ourselves", "handle", "confirm", "decide", "sure", "unsure", "thoughts", "test",
              "testing", "needed", "necessary", "fine", "ok", "okay", "done", "closed", "shut", "broken", "day",
              "tomorrow", "tonight", "week", "maybe", "perhaps", "might", "see", "watch", "use", "using", "need",
              "want", "care", "matter", "matters", "point", "pointless", "useless", "empty", "full", "still",
              "watching",
              "reading", "cooking", "optional", "suggestion", "idea", "hypothetical", "drill", "practice", "job",
              "already", "anyway", "choice", "call", "decision", "business", "problem"}
# Words that keep a clause after an order from being an aside: they could limit or take it back.
_ASIDE_BLOCKS = {"not", "no", "never", "nothing", "nobody", "only", "instead", "except", "unless", "until", "till",
                 "before", "after", "but", "or", "else", "otherwise", "too", "also", "either", "both", "same", "then",
                 "and", "actually", "wait", "sorry", "mean", "meant", "cancel", "forget", "ignore", "kidding", "joking",
                 "leave", "back", "again", "first"}


def _left_be(part: list[Unit], before: list[list[Unit]]) -> bool:
    """'... The radio can stay as it is.' (read 'leave the radio as it is'), 'Leave the tv alone.':
    after an order, a sentence that keeps one thing as it is asks for nothing."""
    ws = [x for x in part if x.kind != "punct"]
    if len(ws) < 3 or ws[0].w != "leave":
        return False
    k = 1 + (ws[1].w in lx.DETERMINERS)
    if k >= len(ws) or not ws[k].is_ent or any(x.kind == "ent" and x.ent == ws[k].ent for p in before for x in p):
        return False  # ("Turn the tv off. The tv can stay as it is.": the order taken back)
    return tuple(x.w for x in ws[k + 1:] if x.w not in ("though", "too", "please")) in _LEFT_AS


_LEFT_AS = {("as", "it", "is"), ("as", "is"), ("alone",), ("where", "it", "is"), ("be",), ("how", "it", "is"),
            ("the", "way", "it", "is"), ("like", "that")}


def _writer_remark(part: list[Unit], world: World) -> bool:
    """'... I keep forgetting.', '... I've got a pile of emails to go through later.': after an
    order, a sentence about the writer alone, naming nothing of the world, pointing at nothing
    ('it', 'them'), in one of a few shapes (_WRITER_HAS; "I'm / I'll be" + a word of _WRITER_OWN),
    and with no word that could limit, doubt or take back the order."""
    words = [x for x in part if x.kind != "punct"]
    ws = [x.w for x in words]
    if len(ws) < 2 or ws[0] not in ("i", "we") or any(x.kind in ("ent", "cargo", "pron") for x in words):
        return False
    k = 1
    while k < len(ws) and ws[k] in ("am", "are", "will", "have", "has", "had", "just", "really", "always", "so"):
        k += 1
    said = tuple(ws[k:k + 2])
    if ws[k - 1:k] == ["will"] and len(ws) > k + 1 and all(
            w in _WRITER_LATER or w in lx.DETERMINERS or w in ("the", "rest", "be", "back", "home", "out", "sort",
                                                               "sorting", "deal", "with", "do", "finish", "tidy")
            for w in ws[k:]) and any(w in _WRITER_LATER for w in ws[k:]):
        return True  # "... I'll sort the rest tomorrow.", "I'll be back tonight.": the writer's own plans
    if not (said in _WRITER_HAS or ws[k - 1:k] in (["am"], ["are"], ["will"])
            and said[:1] and said[0] in _WRITER_OWN | {"be"} and (said[0] != "be" or ws[k + 1:k + 2] and ws[k + 1] in
                                                               _WRITER_OWN | {"back", "late", "away"})):
        return False  # ("I misspoke.", "I'm reconsidering.", "I just started a wash.": what else it may mean)
    if said[1:] == ("to",) and ws[k + 2:k + 3] not in (["bed"], ["sleep"], ["work"], ["school"], ["the"]):
        return False  # "I go to sleep now", "I'm off to the shops" (not "I'm going to ...": what?)
    return not any(w in _NOT_ASIDE or w in _RETRACTS or w in _ASIDE_BLOCKS or w in lx.NEGATORS or
                   w in lx.COND_MARKERS_FLAT or w in _ASKS or w in lx.DANGER and w != "later" or
                   not world.delivery and lx.norm(w) in world.value_words or
                   world.delivery and w in lx.VALUE_SYNONYMS["calling"] for w in ws[1:])


# When the writer will do something of their own ("I'll sort the rest tomorrow")
_WRITER_LATER = {"tomorrow", "tonight", "later", "soon", "morning", "evening", "afternoon", "weekend", "week",
                 "this", "next", "in", "at", "on", "after", "lunch", "dinner", "work", "myself"}
# What the writer does again and again, or has to get through, that leaves an order as it is
_WRITER_HAS = {("keep", "forgetting"), ("keep", "losing"), ("keep", "meaning"), ("go", "to"), ("going", "to"),
               ("off", "to"), ("got", "a"), ("got", "loads"), ("got", "so"), ("got", "too"), ("got", "lots"),
               ("got", "tons"),
               ("got", "stuff"), ("got", "work"), ("got", "emails")}
# Words of a would-be remark of the writer's that ask or bid
_ASKS = {"you", "your", "please", "should", "must", "want", "wanted", "need", "needs", "would", "could", "can", "may",
         "let", "shall", "prefer", "rather", "hope", "expect", "ask", "asked", "told", "said", "say", "remind"}


def _aftertalk(part: list[Unit]) -> bool:
    """'... It's been going all morning.', 'It has been on since lunch.': after an order, what the
    thing has been doing, with nothing to do and no limit on the order: a remark."""
    ws = [x.w for x in part if x.kind != "punct"]
    if len(ws) < 3 or ws[0] not in ("it", "they", "that", "this") or tuple(ws[1:3]) not in (
            ("has", "been"), ("have", "been"), ("is", "been"), ("are", "been"), ("is", "driving"), ("is", "doing")):
        return False
    return not any(w in _NOT_REMARK - {"it", "that", "this", "all", "them"} or w in lx.ACTION_VERBS or
                   w in lx.COND_MARKERS_FLAT for w in ws[3:])


def _exclaimed(part: list[Unit], world: World) -> bool:
    """'Long day!', 'Crazy week.': a message's first sentence of three words at most, with no verb
    and nothing of the world, nor a word that could limit an order ('Tomorrow.', 'Not now.')."""
    words = [x for x in part if x.kind != "punct"]
    if len(words) == 2 and words[0].w in _MOODS and words[1].w in ("night", "day", "week", "shift", "morning",
                                                                  "evening", "afternoon", "one"):
        return True  # "Long night."
    return 0 < len(words) <= 3 and all(x.kind == "w" and x.w.isalpha() and x.w not in _NOT_REMARK and
                                       x.w not in lx.DANGER and x.w not in lx.ACTION_VERBS and
                                       x.w not in lx.COND_MARKERS_FLAT and x.w not in lx.MODALS and
                                       x.n not in world.value_words and x.w not in lx.COPULAS and
                                       not past_verb(x.w) and (len(x.w) <= 3 or x.w in english() or
                                                                world.is_known(x.w)) for x in words)


def _again(part: list[Unit], world: World) -> bool:
    """'... kids again', '... the dog again!': a last sentence of who did it again, after an order."""
    words = [x for x in part if x.kind != "punct"]
    if not 2 <= len(words) <= 3 or words[-1].w != "again" or part[-1].w == "?":
        return False
    return all(x.kind == "w" and x.w.isalpha() and x.w in english() and x.w in _WHO_AGAIN for x in words[:-1])


# Who did it again ("kids again", "the dog again")
_WHO_AGAIN = {"kids", "kid", "the", "dog", "dogs", "cat", "cats", "children", "boys", "girls", "teenagers", "flatmates",
              "roommates", "husband", "wife", "son", "daughter", "brother", "sister", "my", "puppy", "kitten"}


_MOODS = {"long", "busy", "crazy", "rough", "hard", "tough", "hectic", "mad", "insane", "quiet", "slow", "late",
          "early", "manic", "mental", "brutal", "exhausting", "nightmare", "another", "what"}


def _roster(part: list[Unit], world: World) -> bool:
    """'Two regulars today, red and yellow.', 'Only two buildings matter today, red and yellow.': a
    first sentence that only lists the buildings the orders are about (read by 'the other one'),
    asking nothing."""
    words = [x for x in part if x.kind != "punct"]
    ents = [x for x in words if x.kind == "ent"]
    if not world.delivery or len(ents) < 2 or any(x.kind == "ent" and x.ent not in world.places or
                                                  x.kind in ("pron", "cargo") for x in words):
        return False
    return all(x.kind == "ent" or x.w in _ROSTER_WORDS for x in words) and len(words) - len(ents) <= 8


def _bare_names(part: list[Unit]) -> bool:
    """'... to blue. white.': a sentence of names alone, which could correct the order or add to it."""
    words = [x for x in part if x.kind != "punct"]
    return bool(words) and all(x.is_ent or x.kind == "w" and x.w in lx.DETERMINERS | {"building", "one"}
                               for x in words)


def _roster_other(part: list[Unit], roster: list[Unit]) -> list[Unit]:
    """'Only two stops matter today, white and orange. Whenever white calls, ferry its goods to the
    other one.': of a roster of two, 'the other one' in a sentence that names one of them is the other."""
    pair = list(dict.fromkeys(x.ent for x in roster if x.kind == "ent"))
    named = {x.ent for x in part if x.kind == "ent"}
    k = next((i for i, x in enumerate(part) if x.w == "other" and not (i + 1 < len(part) and part[i + 1].w == "than")),
             None)
    if len(pair) != 2 or k is None or len(named & set(pair)) != 1 or named - set(pair):
        return part
    if k + 1 < len(part) and not (part[k + 1].w in ("one", "building", "place", "stop") or part[k + 1].kind == "punct"):
        return part  # ("... to the other side of town")
    start = k - 1 if k and part[k - 1].w in ("the", "that") else k
    end = k + 1 + (k + 1 < len(part) and part[k + 1].w in ("one", "building", "place", "stop"))
    left = next(e for e in pair if e not in named)
    return part[:start] + [Unit("", left, "ent", left, text=left)] + part[end:]


def _note(part: list[Unit], world: World) -> bool:
    """Whether a part (after its last colon) is a jotted order: things and what to make of them,
    nothing else ('telly off', 'mug back')."""
    c = max((k for k, x in enumerate(part) if x.w == ":"), default=-1)
    rest = [x for x in part[c + 1:] if x.kind != "punct"]
    return bool(rest) and any(x.kind == "ent" for x in rest) and all(
        x.kind == "ent" or x.kind == "w" and (x.w in lx.DETERMINERS or x.n in world.value_words or x.w in _NOTE_WORDS)
        for x in rest)


_NOTE_WORDS = {"back", "away", "in", "on", "into", "onto", "inside", "to", "and", "please", "now", "out", "up", "down"}


def _orders(part: list[Unit]) -> bool:
    """Whether a part asks for something (a verb of doing, not a copula)."""
    return any(x.kind == "w" and x.w in lx.ACTION_VERBS and x.w not in lx.COPULAS for x in part)


def _callers(parts: list[list[Unit]]) -> set[str]:
    """The buildings said to call ('red calls', 'when the red building rings')."""
    calling = lx.VALUE_SYNONYMS["calling"]
    return {x.ent for q in parts for i, x in enumerate(q) if x.kind == "ent" and any(
        y.kind == "w" and y.w in calling for y in q[i + 1:i + 3])}


_ROSTER_WORDS = {"two", "three", "both", "only", "just", "buildings", "building", "regulars", "regular", "customers",
                 "customer", "clients", "stops", "today", "tonight", "matter", "matters", "are", "is", "there", "the",
                 "and", "we", "have", "got", "on", "route", "run", "shift", "this", "my", "our", "list", "for", "of",
                 "them", "they", "callers", "accounts", "main", "usual", "ones", "books", "board", "rota",
                 "schedule", "sheet", "roster", "patch", "area", "loop"}


def _headed(part: list[Unit], world: World) -> list[Unit]:
    """'New standing order from the office: whenever purple calls, ...': a label before a colon
    that names nothing of the world and could not limit what follows (no condition, time,
    negation or 'only') goes."""
    c = next((k for k, x in enumerate(part[:4]) if x.w == ","), None)
    if c and any(x.w in _CALL_SIGNS for x in part[:c]) and all(
            x.w in _CALL_SIGNS or _number(x.w) or x.w in ("the", "this", "is") for x in part[:c]):
        part = part[c + 1:]  # "Van two, ...", "Unit four, standing instruction: ...": who is called
    c = next((k for k, x in enumerate(part) if x.w == ":"), None)
    if c is None:  # "New rule, when red calls ...": a label of a noun of orders before a comma
        c = next((k for k, x in enumerate(part[:4]) if x.w == ","), None)
        if c is None or not any(x.w in _LABEL_NOUNS for x in part[:c]) or c + 2 >= len(part) or not (
                part[c + 1].w in lx.COND_MARKERS_FLAT or part[c + 1].w in lx.ACTION_VERBS):
            return part
    if c == 0 or c > 8 or c + 2 >= len(part):
        return part
    head = part[:c]
    if part[c].w == ":" and _count_head([w for x in head for w in (x.w or x.n).split()]):
        return part[c + 1:]  # "Only one job today:", "Three pickups to set up:": a count of what follows
    if part[c].w == ":" and any(x.w in _SET_ASIDE for x in head):
        raise Refuse("instruction", f"'{' '.join(x.w or x.text for x in head)}:' sets aside what follows")
    if head[-1].w in _LIST_NOUNS or head[0].w in _LIST_NOUNS:  # "Today's runs:", "Reminder for today:": the day
        # of a list, no limit on its orders
        head = [x for x in head if x.w not in ("today", "tonight", "'s", "is")]
    sign = any(x.w in _CALL_SIGNS for x in head)  # "Van two from base:": a number names the van
    if not all(x.w in _LABEL_WORDS or x.w in _CALL_SIGNS or sign and _number(x.w) for x in head):
        return part  # ("Rules we scrapped last month:", "Wrong thread:", "Note to self:": no label of an order)
    limits = (_NOT_REMARK | _RETRACTS | lx.VOID_LABELS) - _LABEL_WORDS - {"this", "that", "these", "those"}
    if any(x.kind != "w" for x in head) or head[0].w in lx.ACTION_VERBS and not (
            head[0].w in _CALL_SIGNS and len(head) > 1) or any(
            x.w in limits or x.w in lx.DANGER and not (sign and _number(x.w)) or x.w in lx.COND_MARKERS_FLAT
            or x.w in world.value_words and not world.delivery or x.w in lx.DANGER_IN_CONDITION and not (
                sign and _number(x.w)) for x in head):
        return part  # (a delivery world's "order" in a label names no caller: the rest must)
    return part[c + 1:]


def _counted_orders(said: list[str]) -> tuple[str, int] | None:
    """The head and its count where an instruction (its words) opens with a count of its orders
    before a colon ('Two jobs today: ...'); None where it does not, or counts loosely ('a few things')."""
    c = next((k for k, w in enumerate(said[:10]) if w == ":"), None)
    if c is None:
        return None
    ws = [w for w in said[:c] if w not in lx.PUNCT]
    if not _count_head(ws):
        return None
    n = next((w for w in ws if w in _COUNT_VALUES or w.isdigit()), None)
    if n is None:
        return None
    return " ".join(ws), int(n) if n.isdigit() else _COUNT_VALUES[n]


_COUNT_VALUES = {"one": 1, "a": 1, "two": 2, "couple": 2, "three": 3, "four": 4, "five": 5, "six": 6}


def _count_head(ws: list[str]) -> bool:
    """'only one job today', 'three pickups to set up', 'a couple of things for you': a count of
    the orders that follow, with words of whom they are for or of the day (no word that limits)."""
    k = 0
    while k < len(ws) and ws[k] in _COUNT_LEADS:
        k += 1
    if k >= len(ws) or not (ws[k] in _COUNTS or ws[k].isdigit()):
        return False
    k += 1 + (k + 1 < len(ws) and ws[k + 1] == "of")
    return k < len(ws) and ws[k] in _COUNTED and all(w in _COUNT_TAILS for w in ws[k + 1:])


_COUNT_LEADS = {"only", "just", "so", "ok", "okay", "right", "alright", "and", "oh"}
_COUNTS = {"one", "two", "three", "four", "five", "six", "a", "couple", "few", "some", "several"}
_COUNTED = {"job", "jobs", "task", "tasks", "thing", "things", "pickup", "pickups", "run", "runs", "drop", "drops",
            "delivery", "deliveries", "errand", "errands", "chore", "chores", "favour", "favours", "favor", "favors",
            "request", "requests", "order", "orders", "rule", "rules", "instruction", "instructions", "note", "notes"}
_COUNT_TAILS = {"today", "tonight", "for", "you", "to", "do", "set", "up", "sort", "the", "day", "this", "morning",
                "evening", "afternoon", "on", "list", "lined", "please", "from", "me", "us", "now", "mate", "robot",
                "driver", "team", "'s", "todays", "is", "are", "here", "there", "remember", "keep", "in", "mind"}


# The words of a label over an order ("New standing order from the office:", "Quick favour from me:")
_LABEL_WORDS = {"new", "standing", "order", "orders", "rule", "rules", "instruction", "instructions", "from", "the",
                "a", "an", "my", "our", "office", "boss", "manager", "management", "hq", "headquarters", "update",
                "updated", "important", "urgent", "quick", "favour", "favor", "me", "us", "to", "message", "request",
                "job", "jobs", "task", "tasks", "reminder", "notice", "dispatcher", "team", "customer", "service",
                "routing", "route", "delivery", "deliveries", "pickup", "pickups", "note", "notes", "for", "robot",
                "list", "todo", "runs", "run", "routes", "plan", "chores", "things", "stuff", "do", "today", "tonight",
                "todays",
                "daily", "of"}
# Words of a label that set aside what follows it ("Ignore this list:", "Jobs done:", "Old rules:")
_SET_ASIDE = {"unconfirmed", "possible", "retired", "superseded", "denied", "unapproved", "proposed", "tentative",
              "provisional", "status", "issues", "problems", "complaints", "observations", "fyi", "handled", "sorted",
              "fixed",
              "someday", "ideas", "wishlist", "future", "eventually", "peeves", "hate", "current", "state", "report",
              "log", "history", "mistakes", "broken", "noticed",
              "ignore", "ignored", "old", "skip", "skipped", "done", "did", "completed", "finished", "cancelled",
              "canceled", "scrapped", "past", "previous", "draft", "example", "examples", "sample", "test", "obsolete",
              "void", "wrong", "yesterday", "hold", "paused"}
_LABEL_NOUNS = {"rule", "order", "orders", "update", "reminder", "instruction", "instructions", "notice", "request"}
_LIST_NOUNS = {"reminder", "reminders", "runs", "routes", "jobs", "orders", "tasks", "list", "plan", "chores", "rules",
               "notes",
               "stuff", "things",
               "deliveries", "pickups", "instructions", "todo"}
_CALL_SIGNS = {"van", "truck", "lorry", "unit", "car", "vehicle", "driver", "courier", "base", "dispatch", "control"}
_NUMBER_WORDS = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"}


def _number(w: str) -> bool:
    """A number that names a van ("Van two", "Unit 4")."""
    return w in _NUMBER_WORDS or w.isdigit() and len(w) <= 3


# Words after which a verb of doing is a noun ("your shift", "the drive")
_NOUN_BEFORE = {"the", "a", "an", "your", "my", "our", "his", "her", "their"}
# Said in passing, asking nothing ("don't even ask", "don't judge me").
_REMARK_IDIOMS = tuple(tuple(p.split()) for p in (
    "do not even ask", "do not ask me why", "do not ask", "do not judge me", "do not worry", "no idea why",
    "no idea who put it there", "no idea who put it in there", "no idea who left it there", "no idea how",
    "who knows why", "god knows why", "sorry can not talk", "can not talk", "can not talk now",
    "can not talk right now", "cannot talk", "can not chat", "can not chat now", "can not speak", "sorry can not chat",
    "do not mix them up", "do not mix those up", "do not get them mixed up", "do not mix them", "do not mix it up",
    "do not get them confused", "do not confuse them", "that is just how it is", "that is how it is",
    "that is just how it is always been", "that is how it is always been", "that is just the way it is",
    "do not ask me why , that is just how it is always been", "do not ask me why , that is just how it is"))
# Words that keep a sentence from being a remark: they could ask, limit or take back an order.
_NOT_REMARK = {"not", "no", "never", "nobody", "nothing", "none", "nor", "actually", "wait", "forget", "cancel",
               "scratch", "ignore", "stop", "only", "just", "except", "unless", "until", "till", "before", "after",
               "instead", "but", "though", "although", "however", "mind", "sorry", "too", "either", "same",
               "likewise", "everything", "anything", "all", "every", "each", "any", "else", "other", "another",
               "both", "rest", "please", "need", "needs", "want", "wants", "wanted", "should", "must", "shall",
               "ensure", "sure", "make", "let", "rather", "prefer", "or", "it", "them",
               "this", "that", "these", "those", "one", "ones", "thing", "things", "stuff", "goods", "others", "more",
               "first", "then", "later", "yet", "done", "skip"}
# ... and after an order, words that could take it back ("I was kidding.", "My request was cancelled.")
_RETRACTS = {"kidding", "joking", "joke", "wrong", "mistake", "mistaken", "error", "accident", "accidentally",
             "cancelled", "canceled", "withdrawn", "changed", "change", "meant", "test", "testing", "scrapped",
             "message", "request", "instruction", "instructions", "order", "orders", "rule", "rules", "plan", "plans",
             "for", "previous", "above", "sent", "typo", "misread", "misunderstood", "ignored", "obsolete", "void"}


def _told(part: list[Unit]) -> bool:
    """'Someone left it on the bed again', 'I forgot it there': what a person did, in the past."""
    words = [x for x in part if x.kind != "punct"]
    k = 2 if len(words) > 2 and words[1].w in ("has", "have", "had", "'s", "is") else 1  # "someone's left it open"
    kept = words[1:] if len(words) > 3 and words[0].w in ("the", "my", "our") and words[1].w in lx.PEOPLE else words
    if len(kept) > 2 and kept[1].w in ("keeps", "keep", "kept") and kept[2].w.endswith("ing") and \
            kept[2].w != "putting":  # ("The kids keep moving it.")
        return kept[0].kind == "w" and kept[0].w in lx.PEOPLE and not any(  # "Someone keeps moving it.": what a
            x.w in _RETRACTS or x.w in _NOT_ASIDE or x.kind == "ent" for x in kept)  # person does, again and again
    return len(words) > k and words[0].kind == "w" and words[0].w in lx.PEOPLE and words[k].kind == "w" and \
        past_verb(words[k].w) and not any(x.w in _RETRACTS or x.w in _NOT_ASIDE for x in words)


def _watches(part: list[Unit]) -> bool:
    """'Keep an eye on the stove', 'See the dishwasher?': a part that points at things to watch."""
    words = [x for x in part if x.kind != "punct"]
    if not words:
        return False
    first = words[0]
    return [x.w for x in words[:3]] in (["keep", "an", "eye"], ["look", "at"], ["check", "on"]) or \
        [x.w for x in words[:2]] in (["you", "know"], ["look", "out"], ["remember", "the"]) or \
        first.w in ("watch", "monitor", "notice", "check") or \
        first.w == "see" and part[-1].w == "?"  # "See the dishwasher? If it's left open, ..."


def _in_scene(clause: Clause, scene: list[Unit], world: World) -> Clause:
    """The clause after a scene-setting statement: 'when it does' is the statement's predicate,
    and 'it' its subject (the statement's words no list knows, 'plates pile up on the sofa',
    left out)."""
    ent = next(x for x in scene if x.kind in ("ent", "cargo"))
    if clause.condition is not None and points_back(clause.condition):
        named = {x.ent for j, x in enumerate(scene) if x.kind == "ent" and not any(
            y.w in lx.TO_PREPS | lx.AT_PREPS for y in scene[max(0, j - 2):j])}
        if len(named) > 1 and any(x.kind == "pron" and x.w == "it" for x in clause.condition):
            raise Refuse("condition", f"'it' could be {' or '.join(sorted(named))}: name the one meant")
        if any(x.kind == "w" and (x.w in lx.NEGATORS or x.w in lx.NEGATING_VERBS or x.n in lx.NEGATING_VERBS)
               for x in scene):
            raise Refuse("condition", "'it does' follows a statement of what does not happen: say the condition")
        cond = [x for x in scene if x.kind != "punct" and not (x.kind == "w" and (
            x.w in _SCENE_DROP or x.w.isalpha() and not world.is_known(x.w)))]
        return Clause(clause.action, cond, clause.negating, clause.flip, clause.units)
    half = clause.condition if clause.condition is not None else clause.action
    k = next((i for i, x in enumerate(half) if x.kind == "pron" and x.w in ("it", "they", "them")), None)
    named = {x.ent if x.kind == "ent" else x.owner for x in scene
             if x.kind == "ent" or x.kind == "cargo" and x.owner not in (None, REF)}
    if k is not None and half[k].w in _THEY and len(named) > 1:
        return clause  # "red calls a lot and so does blue; when they call ...": not the first of them
    if k is not None and half[k].w == "it" and world.delivery and len(named) > 1:
        raise Refuse("condition", f"'it' could be {' or '.join(sorted(named))}: name the one meant")
    things = {x.ent for j, x in enumerate(scene) if x.kind == "ent" and not world.delivery and not any(
        y.w in lx.TO_PREPS | lx.AT_PREPS for y in scene[max(0, j - 2):j])}
    if k is not None and half[k].w == "it" and len(things) > 1:
        return clause  # "the book is on the bed and the mug is on the desk, so put it ...": which one?
    if k is None or clause.condition is not None and _names_subject(clause.action) and _first(clause.action, clause):
        return clause  # "Close the microwave when it's open": the clause's own thing, named before
    if any(x.kind == "ent" or x.kind == "cargo" and x.owner not in (None, REF) for x in half[:k]):
        return clause  # the clause names its own subject before the pronoun (after it: a place, "if it's on the sofa")
    half = half[:k] + [Unit("", ent.ent or ent.n, ent.kind, ent.ent, ent.owner, ent.text)] + half[k + 1:]
    if clause.condition is not None:
        return Clause(clause.action, half, clause.negating, clause.flip, clause.units)
    return Clause(half, None, clause.negating, clause.flip, clause.units)


def _them_in_scene(clause: Clause, scene: list[Unit], world: World) -> Clause:
    """'The washer and the dishwasher are both open. Close them.', '... Switch each of them off.':
    'them' (or 'both of them', 'each of them', 'all of them', 'them both') in an order that names
    no thing of its own is the things the scene names (two or more, none of them a place it names
    after a preposition)."""
    act = clause.action
    if clause.condition is not None or world.delivery or any(
            x.kind == "ent" and (x.ent in world.movables or x.ent in world.states) and not any(
                y.w in lx.TO_PREPS | lx.AT_PREPS for y in act[max(0, j - 2):j]) for j, x in enumerate(act)):
        return clause  # (a place it names is no thing of its own: "put them in the dishwasher")
    k = next((i for i, x in enumerate(act) if x.kind == "pron" and x.w in ("them", "they")), None)
    if k is None or any(x.kind == "pron" and x.w in ("it", "its") for x in act):
        return clause
    things = list(dict.fromkeys(x.ent for j, x in enumerate(scene) if x.kind == "ent" and not any(
        y.w in lx.TO_PREPS | lx.AT_PREPS | {"from", "out", "of"} for y in scene[max(0, j - 2):j])))
    if len(things) < 2 or any(x.kind == "cargo" for x in scene):
        return clause
    start, end = k, k + 1
    if start >= 2 and act[start - 1].w == "of" and act[start - 2].w in ("both", "each", "all"):
        start -= 2  # "each of them"
    if end < len(act) and act[end].w in ("both", "all"):
        end += 1  # "them both"
    listed: list[Unit] = []
    for e in things:
        if listed:
            listed.append(Unit("and", "and"))
        listed.append(Unit("", e, "ent", e, text=e))
    return Clause(act[:start] + listed + act[end:], None, clause.negating, clause.flip, clause.units)


def _first(half: list[Unit], clause: Clause) -> bool:
    """Whether this half of the clause comes before the other in the sentence."""
    other = clause.condition if half is clause.action else clause.action
    at = {id(x): i for i, x in enumerate(clause.units or [])}
    a = min((at[id(x)] for x in half if id(x) in at), default=None)
    b = min((at[id(x)] for x in other or [] if id(x) in at), default=None)
    return a is not None and b is not None and a < b


def _names_subject(action: list[Unit]) -> bool:
    """Whether an action names the thing it acts on (not only a destination: 'hang it in the
    closet', 'take its goods to white')."""
    for i, x in enumerate(action):
        if x.kind == "ent" or x.kind == "cargo" and x.owner not in (None, REF):
            k = i - 1
            while k >= 0 and action[k].kind == "w" and action[k].w in lx.DETERMINERS:
                k -= 1
            if not (k >= 0 and action[k].kind == "w" and action[k].w in _PLACE_PREPS):
                return True
    return False


_PLACE_PREPS = lx.TO_PREPS | lx.AT_PREPS | {"in", "into", "on", "onto", "inside", "from", "off", "of", "for", "near"}


def _the_other(clause: Clause, units: list[Unit], world: World) -> Clause:
    """'If the computer is on, switch off the other one': of the two things the instruction
    names, the one the condition does not (refused unless exactly one is left). In a delivery
    world 'the other one' is the frames' (the other of two buildings)."""
    act = clause.action
    k = next((i for i, x in enumerate(act) if x.kind == "w" and x.w == "other" and not (
        i + 1 < len(act) and act[i + 1].w == "than")), None)  # "anywhere other than ...": no thing
    if k is None or world.delivery:
        return clause
    named = [x.ent for x in (clause.condition or []) + act[:k] if x.kind == "ent"]
    pool = [x.ent for x in units if x.kind == "ent" and (x.ent in world.states or x.ent in world.movables)]
    left = [e for e in dict.fromkeys(pool) if e not in named]
    if not named or len(left) != 1:
        raise Refuse("action", "'the other one' points at no one thing: name it")
    end = k + 1 + (k + 1 < len(act) and act[k + 1].kind == "pron" and act[k + 1].w == "one")
    return Clause(act[:k] + [Unit("", left[0], "ent", left[0], text=left[0])] + act[end:], clause.condition,
                  clause.negating, clause.flip, clause.units)


def _substitute(units: list[Unit], topic: str, new: str | None, dest: str | None, world: World) -> list[Unit]:
    """Units with the topic's mentions (and its goods) made the new thing's, and the destination
    after a preposition made `dest`."""
    out = []
    for i, x in enumerate(units):
        if new and x.kind == "ent" and x.ent == topic:
            x = Unit("", new, "ent", new, text=new)
        elif new and x.kind == "cargo" and x.owner == topic:
            x = Unit(x.w, x.n, "cargo", None, new, x.text)
        elif dest and x.kind == "ent" and x.ent in world.places and x.ent != topic and i and \
                any(y.kind == "w" and y.w in lx.TO_PREPS | lx.AT_PREPS for y in units[max(0, i - 3):i]):
            x = Unit("", dest, "ent", dest, text=dest)
        out.append(x)
    return out
