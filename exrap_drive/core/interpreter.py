"""The instruction interpreter Phi_I (eq. 4): instructions -> queries, executions, C.

It reads the three instruction types of the paper's table 3 (sentence-wise, summarized,
object ambiguation) and a user's own paraphrases of them; see `exrap_drive.core.understand`
for how. A clause yields a goal (facts to make true) and, when it states one, a condition. A
clause without an explicit condition ("Always leave the stove open.") gets the negated goal
as its query: the task is due whenever its goal does not hold. An instruction that cannot be
read, or that asks for something no skill can do, raises GroundingError (a Refusal) naming it,
the part that failed and the closest readings.
"""

from __future__ import annotations

from exrap_drive.core.understand import InstructionInterpreter, Refusal, shared_minilm

# The name the rest of the code (and older tests) use for the embedded interpreter.
GrammarInterpreter = InstructionInterpreter

__all__ = ["GrammarInterpreter", "InstructionInterpreter", "Refusal", "shared_minilm"]
