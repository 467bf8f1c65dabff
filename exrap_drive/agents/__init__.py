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


def make_agent(name: str, ctx: AgentContext) -> Agent:
    if name not in REGISTRY:
        raise InputError(f"unknown agent {name!r}; accepted: {', '.join(sorted(REGISTRY))}")
    return REGISTRY[name][0](ctx)


def agent_names() -> list[str]:
    return sorted(REGISTRY)


from exrap_drive.agents import bounds, exrap, fleet, planners, variants  # noqa: E402,F401  (registration)
