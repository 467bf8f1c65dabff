"""ExRAP in the registry."""

from __future__ import annotations

from exrap_drive.agents import AgentContext, register
from exrap_drive.core.agent import ExrapAgent


@register("exrap", "ExRAP: memory-augmented query evaluation + exploration-integrated planning")
def _exrap(ctx: AgentContext) -> ExrapAgent:
    return ExrapAgent(ctx.reasoner, ctx.encoder, ctx.demos, ctx.config, name="exrap")
