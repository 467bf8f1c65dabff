"""The interfaces the core depends on: reasoners and world models."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from exrap_drive.core.types import Execution, Fact, Interpretation, Quad, Query, Triple


@dataclass(frozen=True)
class ResponseRequest:
    """One call of Phi_LLM inside the query evaluator: P(yes) for a query.

    Attributes:
        query: the condition asked about.
        t: the timestep the answer is for.
        retrieved: the retrieved quadruples (best first).
        previous: the previous estimate fed back into the prompt (P(q|G_t-1) or R).
        decay: whether the answer may account for time elapsed since an observation.
    """

    query: Query
    t: int
    retrieved: tuple[Quad, ...]
    previous: float
    decay: bool = True


@dataclass(frozen=True)
class Demonstration:
    """One step of an expert trajectory: what the oracle saw and did."""

    observation: frozenset[Triple]
    executions: tuple[str, ...]
    skill: str


@dataclass(frozen=True)
class SkillRequest:
    """One call of the exploitation planner v_T (eq. 9) over the admissible skills."""

    t: int
    executions: tuple[Execution, ...]
    retrieved: tuple[Quad, ...]
    demonstrations: tuple[Demonstration, ...]
    skills: tuple[str, ...]
    belief: Any  # the world model's state as read off G_t
    world: WorldModel
    others: tuple[Execution, ...] = ()  # executions not in E_t (a skill must not undo them)
    aggregate: str = "nearest"  # "nearest": serve the nearest task; "sum": all of E_t equally
    # P(q | G_t) of each execution's query, in the order of `executions` (Phi_M's belief that
    # its condition holds); empty: every condition is taken as certain.
    confidence: tuple[float, ...] = ()


class WorldModel(Protocol):
    """What an environment tells the core about its skills (dynamics, never the true state)."""

    def belief(self, triples: Mapping[Triple, int]) -> Any:
        """A state built from G_t: remembered triples -> the step each was last observed
        (unknowns stay unknown). A world model with `belief_reads_static = False` says its
        belief reads no static fact, and is handed G_t without them (TEKG.observed)."""

    def predict(self, state: Any, skill: str) -> Any:
        """The state after `skill`, assuming it succeeds."""

    def cost_to_go(self, state: Any, fact: Fact) -> float:
        """Skill steps to make `fact` true from `state` (a large constant when unknown)."""

    def agent_triples(self, state: Any) -> list[Triple]:
        """The agent's own triples in `state` (used to build G^z_t, eq. 11)."""


class Reasoner(Protocol):
    """Answers the three "LLM" calls of ExRAP. The agent never knows which one it has."""

    name: str

    def respond(self, requests: Sequence[ResponseRequest]) -> list[float]:
        """P(yes) for each request (batched)."""

    def skill_values(self, request: SkillRequest) -> list[float]:
        """v_T for each skill in request.skills."""

    def interpret(self, instructions: Sequence[str]) -> Interpretation:
        """Phi_I: instructions -> queries, executions, C."""

    def observe(self, changes: int, exposure: int) -> None:
        """Evidence for a time-aware reasoner: changes seen over entity-steps of exposure."""

    def describe(self) -> dict[str, Any]:
        """Name and settings, for metadata."""
