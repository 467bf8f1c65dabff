"""The instruction interpreter Phi_I (eq. 4): instructions -> queries, executions, C.

The grammar interpreter reads the three instruction types of the paper's table 3:
sentence-wise ("If the radio is off, turn it on."), summarized (several instructions in one
sentence, joined by "and if", ";" or a list of objects: "If the TV or the radio is off, turn
it on.") and object ambiguation ("something to read" grounds to the entity whose description
is most similar, by the retriever's encoder).

A clause yields a goal (facts to make true) and, when it states one, a condition. A clause
without an explicit condition ("Always leave the stove open.") gets the negated goal as its
query: the task is due whenever its goal does not hold. An instruction that cannot be
grounded raises GroundingError naming it and the part that failed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from exrap_drive.core.retrieval import TextEncoder, tokens
from exrap_drive.core.types import Execution, Fact, Interpretation, Query, Vocabulary
from exrap_drive.errors import GroundingError

_SPLIT = re.compile(r"\s*(?:;|\.\s+|,?\s+and\s+(?=(?:if|when|whenever)\b)|,\s*then\s+also\s+)\s*",
                    re.IGNORECASE)
_COND = re.compile(r"^(?P<lead>.*?)\b(?P<kw>if|when|whenever)\b(?P<cond>[^,]*),\s*(?P<act>.+)$",
                   re.IGNORECASE)
_VAGUE = re.compile(r"\b(?:something|anything|an? object|things?)\s+(?:to|for|you|that)\b[\w\s]*",
                    re.IGNORECASE)
_NEGATIONS = {"not", "isn", "isnt", "no", "never", "doesn", "doesnt", "aren", "arent", "don"}
_PRONOUNS = {"it", "them", "they", "one"}


@dataclass(frozen=True)
class _Mention:
    entity: str
    start: int  # token position


class GrammarInterpreter:
    """Grammar plus embedding grounding; no language model.

    Args:
        vocab: the environment's vocabulary.
        encoder: used only for vague mentions ("something to read"); may be None, in which
            case such mentions are grounding errors.
        min_similarity: the least similarity a vague mention needs to ground.
    """

    def __init__(self, vocab: Vocabulary, encoder: TextEncoder | None = None,
                 min_similarity: float = 0.2):
        self.vocab = vocab
        self.encoder = encoder
        self.min_similarity = min_similarity
        aliases: dict[tuple[str, ...], str] = {}
        for ent in vocab.entities:
            aliases[tuple(tokens(ent))] = ent
        for word, ent in vocab.object_types.items():
            aliases[tuple(tokens(word))] = ent
        self._aliases = aliases
        self._max_alias = max((len(a) for a in aliases), default=1)
        self._state_words = {tokens(w)[0]: v for w, v in vocab.state_words.items() if tokens(w)}
        for group in vocab.exclusive_groups:
            for v in group:
                self._state_words.setdefault(tokens(v)[0], v)

    # -- public ----------------------------------------------------------------------------
    def interpret(self, instructions: Sequence[str]) -> Interpretation:
        queries: list[Query] = []
        executions: list[Execution] = []
        for instruction in instructions:
            for cond, goal in self.parse(instruction):
                i = len(queries)
                queries.append(Query(i, cond, cond.text()))
                executions.append(Execution(i, goal, " and ".join(g.text() for g in goal)))
        return Interpretation(tuple(instructions), tuple(queries), tuple(executions))

    def parse(self, instruction: str) -> list[tuple[Fact, tuple[Fact, ...]]]:
        """(condition, goal) pairs of one instruction (several when it is summarized)."""
        text = instruction.strip().rstrip(".!")
        if not text:
            raise GroundingError(instruction, "instruction", "it is empty")
        out: list[tuple[Fact, tuple[Fact, ...]]] = []
        for clause in (c for c in _SPLIT.split(text) if c and c.strip()):
            out.extend(self._clause(instruction, clause.strip()))
        if not out:
            raise GroundingError(instruction, "instruction", "no task found in it")
        return out

    # -- clauses ---------------------------------------------------------------------------
    def _clause(self, instruction: str, clause: str) -> list[tuple[Fact, tuple[Fact, ...]]]:
        m = _COND.match(clause)
        cond_text, act_text = (m.group("cond"), m.group("act")) if m else ("", clause)
        if m and m.group("lead").strip():  # "It is good ... if the microwave is open"
            cond_text, act_text = "", clause
        cond_mentions = self._mentions(instruction, cond_text)
        try:
            goals = self._goals(instruction, act_text, cond_mentions)
        except GroundingError:
            if not cond_text:
                raise
            # No action after the condition: read the whole clause as a standing goal.
            goals = self._goals(instruction, clause, [])
            cond_text, cond_mentions = "", []
        out = []
        for goal in goals:
            cond = self._condition(instruction, cond_text, cond_mentions, goal)
            out.append((cond, (goal,)))
        return out

    def _condition(self, instruction: str, text: str, mentions: list[_Mention], goal: Fact) -> Fact:
        if text:
            toks = tokens(text)
            subject = goal.subject
            named = [m.entity for m in mentions]
            if named and goal.subject not in named:
                subject = named[0]
            for i, tok in enumerate(toks):
                value = self._state_words.get(tok)
                if value is None:
                    continue
                negated = any(t in _NEGATIONS for t in toks[max(0, i - 3):i])
                fact = self._positive(Fact(subject, self.vocab.state_relation, value, negated))
                if fact != goal:  # "if the microwave is always open" restates the goal
                    return fact
        return self._positive(goal.negate())

    def _positive(self, fact: Fact) -> Fact:
        """'tv is not on' -> 'tv is off' when the state group has exactly two values."""
        if fact.negated and fact.relation == self.vocab.state_relation:
            group = self.vocab.group_of(fact.value)
            if group is not None and len(group) == 2:
                (other,) = group - {fact.value}
                return Fact(fact.subject, fact.relation, other)
        return fact

    def _goals(self, instruction: str, text: str, cond_mentions: list[_Mention]) -> list[Fact]:
        toks = tokens(text)
        mentions = self._mentions(instruction, text)
        places = [m for m in mentions if m.entity in self.vocab.place_relation]
        things = [m for m in mentions if m.entity not in self.vocab.place_relation]
        pronoun = any(t in _PRONOUNS for t in toks)
        subjects = [m.entity for m in things]
        if not subjects and cond_mentions and (pronoun or not places):
            subjects = [m.entity for m in cond_mentions]
        # Delivery: "load the goods from the green building to the red building".
        if "from" in toks and len(places) >= 2 and not things:
            src = next((m for m in places if m.start > toks.index("from")), None)
            dst = places[-1]
            if src is None or src.entity == dst.entity or src.entity not in self.vocab.cargo_of:
                raise GroundingError(instruction, f"delivery {text!r}",
                                     "needs 'from <place> to <another place>'")
            cargo = self.vocab.cargo_of[src.entity]
            return [Fact(cargo, self.vocab.place_relation[dst.entity], dst.entity)]
        # A location goal names a place other than the thing moved.
        if subjects:
            dest = [m for m in places if m.entity not in subjects]
            if "back" in toks and not dest:
                goals = []
                for s in subjects:
                    home = self.vocab.home_of.get(s)
                    if home is None:
                        raise GroundingError(instruction, f"'put {s} back'",
                                             f"{s} has no home place in this world")
                    goals.append(Fact(s, home[0], home[1]))
                return goals
            if dest:
                d = dest[-1].entity
                return [Fact(s, self.vocab.place_relation[d], d) for s in subjects]
        # A state goal: a state word in the action ("turn it on", "close it", "be open").
        value = None
        for tok in toks:
            if tok in self._state_words:
                value = self._state_words[tok]
        if value is not None:
            targets = subjects or [m.entity for m in places]
            if not targets:
                raise GroundingError(instruction, f"action {text!r}", "names no object to change")
            return [Fact(s, self.vocab.state_relation, value) for s in targets]
        if not mentions and not subjects:
            raise GroundingError(instruction, f"action {text!r}",
                                 "names no known object or place")
        raise GroundingError(instruction, f"action {text!r}",
                             "says neither where to put it nor which state to set")

    # -- grounding -------------------------------------------------------------------------
    def _mentions(self, instruction: str, text: str) -> list[_Mention]:
        if not text:
            return []
        toks = tokens(text)
        out: list[_Mention] = []
        i = 0
        while i < len(toks):
            for n in range(min(self._max_alias, len(toks) - i), 0, -1):
                ent = self._aliases.get(tuple(toks[i:i + n]))
                if ent is not None:
                    if not out or out[-1].entity != ent:
                        out.append(_Mention(ent, i))
                    i += n
                    break
            else:
                i += 1
        for m in _VAGUE.finditer(text):
            phrase = m.group(0)
            start = len(tokens(text[:m.start()]))
            out.append(_Mention(self._ground_vague(instruction, phrase), start))
        out.sort(key=lambda m: m.start)
        return out

    def _ground_vague(self, instruction: str, phrase: str) -> str:
        descs = {e: d for e, d in self.vocab.descriptions.items() if e not in self.vocab.place_relation}
        if self.encoder is None or not descs:
            raise GroundingError(instruction, f"object {phrase!r}",
                                 "a vague mention needs an encoder and entity descriptions")
        names = sorted(descs)
        vecs = self.encoder.encode([phrase] + [f"{n}: {descs[n]}" for n in names])
        sims = vecs[1:] @ vecs[0]
        best = int(np.argmax(sims))
        if sims[best] < self.min_similarity:
            raise GroundingError(instruction, f"object {phrase!r}",
                                 f"nothing in this world resembles it (best: {names[best]},"
                                 f" similarity {sims[best]:.2f})")
        return names[best]
