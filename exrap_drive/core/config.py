"""ExRAP hyperparameters: one place, each default naming where it comes from."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from functools import cache
from typing import Annotated, Any, Literal, get_args, get_origin, get_type_hints

from annotated_types import Ge, GroupedMetadata, Gt, Interval

from exrap_drive.errors import InputError

# Bounds are declared on the annotation (annotated_types, as pydantic reads them):
# `gamma: Annotated[float, Interval(gt=0, lt=1)] = 0.9`. Types and bounds of every field are
# checked here and, with error locations naming the field, when a scenario is loaded
# (experiments/schema.py): a new field needs no code of its own.


@dataclass(frozen=True)
class ExrapConfig:
    """Hyperparameters of the ExRAP agent.

    Paper defaults are from table 10 ("Hyperparameter settings for ExRAP"); the rest are this
    project's choices where the paper is silent, documented next to each field.
    """

    k: Annotated[int, Interval(ge=1, le=1000)] = 12  # table 10: quadruples retrieved by Phi_R
    # table 10: iterations of the query evaluator (retrievals for R, eq. 7)
    samples: Annotated[int, Interval(ge=1, le=100)] = 10
    theta: Annotated[float, Interval(ge=0.0, lt=1.0)] = 0.5  # table 10: filtering threshold of eq. 8
    w_r: float = 1.0  # table 10: exploration weight of eq. 12
    # table 10 gives w_T = 0.01 for Llama-3 log-likelihoods. The embedded reasoner's v_T is in
    # skill steps of goal progress (about one per skill), a scale ~100x smaller than summed
    # logits, so it documents its own weight: see EmbeddedReasoner.W_T.
    w_t: float | None = None
    # table 10: number of prompts (demonstrations retrieved)
    demonstrations: Annotated[int, Interval(ge=0, le=100)] = 3
    # table 10: LLM temperature (the language-model reasoners decode greedily; recorded only)
    temperature: Annotated[float, Ge(0.0)] = 0.33
    max_new_tokens: Annotated[int, Interval(ge=1, le=4096)] = 40  # table 10
    # Not in the paper: softmax temperature of the retriever over cosine similarities.
    retrieval_temperature: Annotated[float, Gt(0.0)] = 0.05
    # Not in the paper: the smallest entropy increase [bits] the fallback projection enforces
    # when no sample meets the temporal-consistency constraint (eq. 6).
    entropy_margin: Annotated[float, Interval(ge=0.0, le=1.0)] = 1e-3
    # Not in the paper: clip each query's eq. 11 term at 0 (see planner.exploration_term).
    # Where the agent can stand still (the household), the unclipped ratio traps it in a room
    # between two queries' regions for good; on roads every skill moves the ego and the
    # unclipped form explores better, so scenarios/drive.toml turns the clip off. Measured
    # figures for both worlds are in the README.
    explore_clip: bool = True
    # Not in the paper: the form of v_R. "reach" (default): eq. 10-11 over observability-anchored
    # distances, discounted, with a short lookahead (planner.reach_exploration); "eq11": the
    # paper's literal one-step form over TEKG hop counts (the exrap-eq11 variant).
    explore_form: Literal["reach", "eq11"] = "reach"
    # Not in the paper: the discount per skill of the "reach" form (information sooner is worth
    # more; 0.6 halves a query's worth in about 1.4 skills) and its lookahead depth in skills.
    explore_gamma: Annotated[float, Interval(gt=0.0, lt=1.0)] = 0.6
    explore_depth: Annotated[int, Interval(ge=1, le=6)] = 3
    temporal_consistency: bool = True  # off in the exrap-tc ablation
    # v_R on or off for an agent that explores by value. No registered agent turns it off:
    # exrap-exp keeps it on and explores by "find" instead (ExrapAgent's explore mode), so v_R
    # is never computed for it.
    exploration: bool = True
    memory: bool = True  # off in the exrap-ma-estimate and exrap-ma-strict ablations
    # Not in the paper (core/fleet.py): a fleet's task assignment scores vehicle i for task k by
    # w_k fleet_gamma^cost-to-go (the embedded reasoner's EXPLOIT_GAMMA).
    fleet_gamma: Annotated[float, Interval(gt=0.0, lt=1.0)] = 0.85

    def __post_init__(self) -> None:
        for f in fields(self):
            problem = field_problem(f.name, getattr(self, f.name))
            if problem:
                raise InputError(f"agent config: {f.name} {problem}, got {getattr(self, f.name)!r}")

    @classmethod
    def from_mapping(cls, data: dict[str, Any], where: str = "[agent]") -> ExrapConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise InputError(f"{where}: unknown key(s) {unknown}; accepted: {sorted(known)}")
        return replace(cls(), **data)


@cache
def _hints() -> dict[str, Any]:
    return get_type_hints(ExrapConfig, include_extras=True)


def _bounds(hint: Any) -> list:
    if get_origin(hint) is not Annotated:
        return []
    out = []
    for m in hint.__metadata__:
        out += list(m) if isinstance(m, GroupedMetadata) else [m]
    return out


def field_problem(name: str, value: Any) -> str | None:
    """What is wrong with `value` for field `name` (its annotated type and bounds), or None."""
    hint = _hints()[name]
    base = get_args(hint)[0] if get_origin(hint) is Annotated else hint
    kinds = [a for a in get_args(base)] or [base]
    if value is None:
        return None if type(None) in kinds else "must not be empty"
    if get_origin(base) is Literal:
        return None if value in get_args(base) else f"must be one of {', '.join(map(repr, get_args(base)))}"
    if bool in kinds:
        if not isinstance(value, bool):
            return "must be true or false"
    elif int in kinds and float not in kinds:
        if isinstance(value, bool) or not isinstance(value, int):
            return "must be an integer"
    elif float in kinds:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return "must be a number"
        if not math.isfinite(value):
            return "must be a finite number"
    for b in _bounds(hint):
        for attr, ok, word in (("gt", lambda v, x: v > x, ">"), ("ge", lambda v, x: v >= x, ">="),
                               ("lt", lambda v, x: v < x, "<"), ("le", lambda v, x: v <= x, "<=")):
            x = getattr(b, attr, None)
            if x is not None and not ok(value, x):
                return f"must be {word} {x}"
    return None
