"""Plain data shared by the core and the environments."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple


class Triple(NamedTuple):
    source: str
    relation: str
    target: str

    def text(self) -> str:
        return f"{self.source} {self.relation} {self.target}"


class Quad(NamedTuple):
    """A TEKG quadruple (se, re, te, t): a triple observed at skill step t."""

    source: str
    relation: str
    target: str
    t: int

    @property
    def triple(self) -> Triple:
        return Triple(self.source, self.relation, self.target)

    def text(self) -> str:
        return f"{self.source} {self.relation} {self.target}"


@dataclass(frozen=True)
class Fact:
    """A condition over facts: (subject, relation, value), possibly negated.

    For a state relation ("is") the value is one state of an exclusive group ("on"); for a
    location relation ("on", "inside", "at") the value is the place.
    """

    subject: str
    relation: str
    value: str
    negated: bool = False

    def text(self) -> str:
        if self.negated and self.relation == "is":
            return f"{self.subject} is not {self.value}"
        return f"{self.subject} {'not ' if self.negated else ''}{self.relation} {self.value}"

    def negate(self) -> Fact:
        return Fact(self.subject, self.relation, self.value, not self.negated)


@dataclass(frozen=True)
class Query:
    """A condition of one instruction (the paper's q)."""

    index: int
    fact: Fact
    text: str


@dataclass(frozen=True)
class Execution:
    """The task of one instruction (the paper's e): facts to make true."""

    index: int
    goal: tuple[Fact, ...]
    text: str


@dataclass(frozen=True)
class Interpretation:
    """Phi_I's output (eq. 4): queries, executions and C(q_j) = e_j (same index)."""

    instructions: tuple[str, ...]
    queries: tuple[Query, ...]
    executions: tuple[Execution, ...]
    sources: tuple[int, ...] = ()  # the instruction each query came from (index into instructions)

    def execution_of(self, query: Query) -> Execution:
        return self.executions[query.index]


@dataclass(frozen=True)
class Vocabulary:
    """What the core must know about a world's language, and nothing more.

    Attributes:
        agent: the agent's entity name.
        entities: every entity name (objects, places, buildings, edges...).
        exclusive_groups: sets of mutually exclusive state values (on/off, open/closed).
        state_relation: the relation that carries states ("is").
        location_relations: relation -> which side is the located entity ("source" for
            (apple, on, desk); "target" for (agent, holds, apple)). One entity in two places is
            a contradiction (appendix C).
        graph_relations: relations that are edges of the TEKG graph used for distances
            (location and topology); state quadruples hang off their source entity.
        object_types: grounding aliases: surface word -> entity ("towels" -> "towel").
        home_of: where "put it back" puts an entity, if the world has such a notion.
        state_words: surface words -> state value ("calls" -> "calling").
        descriptions: entity -> a phrase used to ground vague mentions ("something to read").
        place_relation: place entity -> the relation that puts things there ("inside" for a
            cabinet, "on" for a desk, "at" for a building).
        cargo_of: place -> the goods it sends ("green" -> "goods_green"), for delivery worlds.
        directed_relations: graph relations that can only be followed from source to target
            (a road "leads_to" the next; one cannot drive it backwards).
        states_of: entity -> the state values it can be in (a TV: on, off). Empty: every
            entity may be in every state, except in a delivery world (`cargo_of` given),
            where the places are the ones with states.
        settable: entity -> the state values the agent's skills can bring about. Empty: as
            `states_of`, except in a delivery world, where the agent changes no state (a
            building calls on its own).
        movables: the entities the agent can carry to a place. Empty: the goods of a delivery
            world, else the entities with a home (`home_of`).
    """

    agent: str
    entities: tuple[str, ...]
    exclusive_groups: tuple[frozenset[str], ...]
    state_relation: str = "is"
    location_relations: dict[str, str] = field(default_factory=dict)
    graph_relations: frozenset[str] = frozenset()
    object_types: dict[str, str] = field(default_factory=dict)
    home_of: dict[str, tuple[str, str]] = field(default_factory=dict)
    state_words: dict[str, str] = field(default_factory=dict)
    descriptions: dict[str, str] = field(default_factory=dict)
    place_relation: dict[str, str] = field(default_factory=dict)
    cargo_of: dict[str, str] = field(default_factory=dict)
    directed_relations: frozenset[str] = frozenset()
    states_of: dict[str, frozenset[str]] = field(default_factory=dict)
    settable: dict[str, frozenset[str]] = field(default_factory=dict)
    movables: frozenset[str] = frozenset()

    def group_of(self, value: str) -> frozenset[str] | None:
        for group in self.exclusive_groups:
            if value in group:
                return group
        return None

    def located(self, triple: Triple) -> str | None:
        """The entity a location triple places, or None if it is no location triple."""
        side = self.location_relations.get(triple.relation)
        if side == "source":
            return triple.source
        if side == "target":
            return triple.target
        return None
