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

from collections.abc import Sequence

from exrap_drive.core.types import Execution, Fact, Interpretation, Query, Vocabulary
from exrap_drive.core.understand.clauses import Clause, Clauses
from exrap_drive.core.understand.constraints import Constraints, Task
from exrap_drive.core.understand.frames import Cond, Frames, Goal, negated
from exrap_drive.core.understand.refusals import Refusal, Refuse, Suggestions
from exrap_drive.core.understand.similarity import (
    _VECTORS,
    ACTION_PROTOTYPES,
    COND_PROTOTYPES,
    Similarity,
    shared_minilm,
)
from exrap_drive.core.understand.words import NONE, REF, Unit, World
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
        units = self.world.mentions(instruction)
        try:
            out: list[Task] = []
            for part in self.clauses.split(units):
                clause = self.clauses.cut(part)
                if clause is not None:
                    out.extend(self._tasks(clause))
            if not out:
                raise Refuse("instruction", "it asks for no action")
        except Refuse as r:
            raise Refusal(instruction, r.part, r.detail, self.suggestions.suggest(instruction, units)) from None
        return list(dict.fromkeys(out))

    def suggest(self, instruction: str, k: int = 3) -> list[Task]:
        """The readings the vocabulary allows for what the sentence mentions, closest first."""
        return self.suggestions.suggest(instruction, None, k)

    def say(self, cond: Fact, goal: tuple[Fact, ...]) -> str:
        """A canonical English sentence for a task."""
        return self.suggestions.say(cond, goal)

    def _tasks(self, clause: Clause) -> list[Task]:
        """Frames, then constraints, for one cut clause."""
        if clause.condition is None:
            goals = self.frames.action(clause.action, standing=True)
            if clause.flip:
                goals = [negated(g) for g in goals]
            return self.constraints.standing(goals)
        conds = self.frames.condition(clause.condition, clause.negating)
        goals = self.frames.action(clause.action, standing=False,
                                   cond_cargo=self.frames.speaks_of_goods(clause.condition))
        return self.constraints.combine(conds, goals)
