"""The environment protocol: what every world gives the core and the runner."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from exrap_drive.core.protocols import WorldModel
from exrap_drive.core.types import Triple, Vocabulary
from exrap_drive.envs.tasks import Task


@dataclass(frozen=True)
class Observation:
    triples: tuple[Triple, ...]
    covers: tuple[str, ...]
    admissible: tuple[str, ...]


@dataclass(frozen=True)
class StepOutcome:
    success: bool
    duration_s: float  # simulated seconds the skill took
    capped: bool = False  # the skill hit its time cap
    # Why the skill did not end where the world model's skill table says (SUMO forced another
    # edge: a teleport, a refused route), or None; the observation then says where it ended.
    off_table: str | None = None
    teleports: int = 0  # SUMO teleported the agent this many times during the skill


class Environment(Protocol):
    """One world. Reset per episode; never changes its vocabulary or skill table mid-run."""

    name: str
    vocab: Vocabulary
    skills: tuple[str, ...]

    def reset(self, seed: int, setting: int) -> None: ...

    def set_tasks(self, tasks: list[Task]) -> None: ...

    def static(self) -> tuple[Triple, ...]: ...

    def observe(self) -> Observation: ...

    def step(self, skill: str) -> StepOutcome: ...

    def world_model(self) -> WorldModel: ...

    def truth(self) -> Any: ...

    def holds(self, fact: tuple[str, str, str, bool]) -> bool: ...

    def set_condition(self, task: Task, truth: bool, rng: np.random.Generator) -> bool: ...

    def snapshot(self) -> dict: ...

    def close(self) -> None: ...
