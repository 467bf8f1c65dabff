"""One registry of agents, one name each."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from exrap_drive.core.agent import Agent
from exrap_drive.core.config import ExrapConfig
from exrap_drive.core.demos import DemoIndex
from exrap_drive.core.protocols import Reasoner
from exrap_drive.core.retrieval import TextEncoder
from exrap_drive.errors import InputError


@dataclass(frozen=True)
class AgentContext:
    """What a factory may use: the same reasoner, encoder and demonstrations for every agent."""

    reasoner: Reasoner
    encoder: TextEncoder
    demos: DemoIndex | None
    config: ExrapConfig


Factory = Callable[[AgentContext], Agent]
REGISTRY: dict[str, tuple[Factory, str]] = {}


def register(name: str, description: str) -> Callable[[Factory], Factory]:
    def deco(factory: Factory) -> Factory:
        REGISTRY[name] = (factory, description)
        return factory

    return deco


# Names given up, and what took their place: refused with a pointer, not kept as aliases (an old
# results.csv keeps its labels; `report DIR` never asks the registry).
RENAMED = {"exrap-ma": "exrap-ma-estimate (the same agent: no TEKG memory, one carried estimate per "
                       "query) or exrap-ma-strict (no estimate carried either)"}


def unknown_agent(name: str, where: str = "") -> InputError:
    """The refusal of an agent name the registry does not hold (naming a renamed one's heir)."""
    if name in RENAMED:
        return InputError(f"agent {name!r}{where} was renamed: use {RENAMED[name]}")
    return InputError(f"unknown agent {name!r}{where}; accepted: {', '.join(sorted(REGISTRY))}")


def make_agent(name: str, ctx: AgentContext) -> Agent:
    if name not in REGISTRY:
        raise unknown_agent(name)
    return REGISTRY[name][0](ctx)


def agent_names() -> list[str]:
    return sorted(REGISTRY)


from exrap_drive.agents import bounds, exrap, fleet, planners, variants  # noqa: E402,F401  (registration)
