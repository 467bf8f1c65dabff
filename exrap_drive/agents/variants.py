"""ExRAP's ablations, the step-wise baselines and the analysis heuristics.

All of them use the same reasoner, skills and observations as exrap; each docstring (the
registry description) says how it differs from exrap.
"""

from __future__ import annotations

from dataclasses import replace

from exrap_drive.agents import AgentContext, register
from exrap_drive.core.agent import ExrapAgent


def _variant(ctx: AgentContext, name: str, demos=True, **kw) -> ExrapAgent:
    cfg_keys = {k: kw.pop(k) for k in ("temporal_consistency", "exploration", "memory", "explore_form")
                if k in kw}
    cfg = replace(ctx.config, **cfg_keys)
    return ExrapAgent(ctx.reasoner, ctx.encoder, ctx.demos if demos else None, cfg, name=name, **kw)


# -- ablations (paper section 4.3) --------------------------------------------------------------
@register("exrap-tc", "ablation: no temporal-consistency refinement (one retrieval, no entropy "
                      "constraint, no decay)")
def _tc(ctx):
    return _variant(ctx, "exrap-tc", temporal_consistency=False)


@register("exrap-exp", "ablation: no exploration value; with E_t empty it heads for the subject "
                       "of the most uncertain query ('find {query}')")
def _exp(ctx):
    return _variant(ctx, "exrap-exp", explore="find")


@register("exrap-eq11", "variant: the paper's literal one-step eq. 11 (mean TEKG hop distance to "
                        "the quadruples retrieved per query) instead of the observability-anchored, "
                        "discounted lookahead of exrap")
def _eq11(ctx):
    return _variant(ctx, "exrap-eq11", explore_form="eq11")


@register("exrap-llm", "ablation: exploration by 'explore' instead of v_R, answered by the agent "
                       "itself whatever the reasoner (go where memory is stalest); no reasoner is "
                       "asked")
def _llm(ctx):
    return _variant(ctx, "exrap-llm", explore="prompt")


@register("exrap-ma-estimate", "ablation: no TEKG memory (rebuilt every step from the current "
                               "observation and the static facts), but the query evaluator still "
                               "carries one estimate per query, P(q|G_t-1), decayed while nothing "
                               "bears on it; the change rate stays at the reasoner's prior (called "
                               "exrap-ma before)")
def _ma_estimate(ctx):
    return _variant(ctx, "exrap-ma-estimate", memory=False)


@register("exrap-ma-strict", "ablation: no memory of any kind: the current observation and the "
                             "static facts only; no estimate carries from step to step (every "
                             "query starts from 1/2 each step)")
def _ma_strict(ctx):
    return _variant(ctx, "exrap-ma-strict", memory=False, carry_estimate=False)


# -- step-wise baselines ------------------------------------------------------------------------
@register("saycan", "SayCan: per step, the reasoner's value of each skill for the believed-due "
                    "tasks times an optimal affordance (the admissibility mask), with retrieved "
                    "memory; no exploration value, no temporal-consistency refinement")
def _saycan(ctx):
    return _variant(ctx, "saycan", temporal_consistency=False, explore="none")


@register("llm-planner", "LLM-Planner (step-wise variant, as in the paper): current observation "
                         "only, kNN demonstrations, replans around a failed skill; no exploration "
                         "value, no refinement")
def _llm_planner(ctx):
    return _variant(ctx, "llm-planner", temporal_consistency=False, memory=False, explore="none",
                    avoid_failed=True, stateless=True)


# -- analysis heuristics ------------------------------------------------------------------------
@register("greedy", "heuristic: serve the nearest believed-due task; with none, no exploration "
                    "value (ties broken at random)")
def _greedy(ctx):
    return _variant(ctx, "greedy", explore="none", demos=False)


@register("multi-instruction-first", "heuristic: prefer skills that progress the most believed-due "
                                     "tasks at once (unweighted sum over E_t: no evidence weights), "
                                     "with exrap's exploration")
def _multi(ctx):
    return _variant(ctx, "multi-instruction-first", aggregate="sum", demos=False)


@register("max-staleness-first", "heuristic: serve believed-due tasks; with none, head for the "
                                 "query subject observed the longest ago")
def _stale(ctx):
    return _variant(ctx, "max-staleness-first", explore="staleness", demos=False)
