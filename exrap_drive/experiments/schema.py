"""The scenario file's schema: strict types, bounds and names, declared once (pydantic v2).

Every field is checked when the file loads, before anything runs or is written; an error
names the file and the field (`[traffic] period`, `[agent_config] k`) and what is accepted.
`[agent_config]` is checked against ExrapConfig's own fields: the type comes from each field's
annotation and the bounds from its `Annotated[...]` metadata, so a field added there is
validated here with no code of its own.

The documented maxima (README, "Scenario files") are the constants below.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache
from typing import Annotated, Any, Literal, get_type_hints

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StringConstraints,
    ValidationError,
    create_model,
    field_validator,
    model_validator,
)

from exrap_drive.core.config import ExrapConfig
from exrap_drive.envs.limits import (  # noqa: F401 (re-exported)
    MAX_FLEET,
    MAX_HORIZON_S,
    MAX_SCALE,
    MAX_SEED,
    MAX_SEEDS,
    MAX_STEPS,
    MAX_TRAFFIC_PERIOD_S,
    MAX_VEHICLES,
    MIN_TRAFFIC_PERIOD_S,
    TrafficSpec,
)

NAME_PATTERN = r"^[A-Za-z0-9_.-]+$"  # names that become parts of file names

Name = Annotated[str, StringConstraints(pattern=NAME_PATTERN, min_length=1, max_length=64)]
STRICT = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)


class ScheduleSpec(BaseModel):
    """`[schedules.NAME]`: every `period` steps a toggle, or a toggle each step with `rate`."""

    model_config = STRICT
    period: Annotated[int, Field(ge=1, le=MAX_STEPS)] | None = None
    rate: Annotated[float, Field(gt=0.0, le=1.0)] | None = None

    @model_validator(mode="after")
    def _one(self) -> ScheduleSpec:
        if (self.period is None) == (self.rate is None):
            raise ValueError("give exactly one of 'period' or 'rate'")
        return self


class ScenarioSpec(BaseModel):
    model_config = STRICT
    env: Literal["home", "drive"]
    profile: Literal["virtualhome", "alfred"] = "virtualhome"
    instructions: Any = None
    scale: Annotated[int, Field(ge=1, le=MAX_SCALE)] = 5
    fleet: Annotated[int, Field(ge=1, le=MAX_FLEET)] = 1
    steps: Annotated[int, Field(ge=1, le=MAX_STEPS)] = 150
    seeds: Annotated[int, Field(ge=1, le=MAX_SEEDS)] = 10
    agent: Name = "exrap"
    schedule: Name = "medium"
    retriever: Literal["minilm", "lexical"] = "minilm"
    schedules: dict[Name, ScheduleSpec] = {}
    agent_config: dict[str, Any] = {}
    network: Annotated[str, StringConstraints(min_length=1, max_length=4096)] | None = None
    traffic: TrafficSpec | None = None
    name: Annotated[str, StringConstraints(max_length=200)] = ""
    description: Annotated[str, StringConstraints(max_length=10_000)] = ""

    @field_validator("instructions", mode="plain")
    @classmethod
    def _instructions(cls, v: Any) -> Any:
        if v is None or isinstance(v, str) and v.strip():
            return v
        if isinstance(v, list) and v and all(isinstance(s, str) and s.strip() for s in v):
            if len(v) > 1000 or any(len(s) > 1000 for s in v):
                raise ValueError("at most 1000 sentences of at most 1000 characters")
            return v
        raise ValueError("must be a built-in set's name or a non-empty list of sentences")


@cache
def config_model() -> type[BaseModel]:
    """A strict model of ExrapConfig's fields: types from the annotations, bounds from their
    Annotated metadata (annotated_types), defaults from the dataclass."""
    hints = get_type_hints(ExrapConfig, include_extras=True)
    defs = {f.name: (hints[f.name], f.default) for f in dataclasses.fields(ExrapConfig)}
    return create_model("agent_config", __config__=STRICT, **defs)


def _where(loc: tuple) -> str:
    """`[traffic] period`, `[schedules.fast] rate`, `field 'scale'`."""
    parts = [str(p) for p in loc if p != "[key]"]
    if not parts:
        return "the file"
    if parts[0] in ("traffic", "agent_config") and len(parts) > 1:
        return f"[{parts[0]}] {'.'.join(parts[1:])}"
    if parts[0] == "schedules" and len(parts) > 1:
        rest = f" {'.'.join(parts[2:])}" if len(parts) > 2 else ""
        return f"[schedules.{parts[1]}]{rest}"
    if parts[0] in ("traffic", "agent_config", "schedules"):
        return f"[{parts[0]}]"
    return f"field '{'.'.join(parts)}'"


def _accepted(loc: tuple) -> list[str]:
    model: Any = ScenarioSpec
    if loc[:1] == ("traffic",):
        model = TrafficSpec
    elif loc[:1] == ("agent_config",):
        model = config_model()
    elif loc[:1] == ("schedules",):
        model = ScheduleSpec
    return sorted(model.model_fields)


def describe(exc: ValidationError, prefix: tuple = ()) -> str:
    """One line for the first problem: where, what is wrong, and what was given."""
    err = exc.errors(include_url=False)[0]
    loc = prefix + tuple(err.get("loc", ()))
    if err["type"] == "extra_forbidden":
        return f"{_where(loc[:-1]) if len(loc) > 1 else 'the file'}: unknown field {loc[-1]!r};" \
               f" accepted: {', '.join(_accepted(loc[:-1]))}"
    if err["type"] == "missing":
        return f"{_where(loc)} is required"
    msg = err["msg"]
    if err["type"] in ("model_type", "dict_type"):
        msg = "must be a table"
    if err["type"] == "string_pattern_mismatch":
        msg = "may hold only letters, digits, '_', '.' and '-' (it becomes part of file names)"
    for pre in ("Value error, ", "Assertion failed, "):
        if msg.startswith(pre):
            msg = msg[len(pre):]
    msg = msg[0].lower() + msg[1:] if msg else msg
    if "[key]" in loc:
        i = loc.index("[key]")
        return f"{_where(loc[:i - 1])}: name {_show(loc[i - 1])} {msg}"
    given = err.get("input")
    shown = "" if isinstance(given, dict) else f", got {_show(given)}"
    return f"{_where(loc)}: {msg}{shown}"


def _show(v: Any) -> str:
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    s = repr(v)
    return s if len(s) <= 80 else s[:77] + "..."


class SchemaError(ValueError):
    """A scenario that breaks the schema; str() is one line naming the field."""


def validate(data: dict[str, Any]) -> tuple[ScenarioSpec, dict[str, Any]]:
    """The checked scenario and the checked `[agent_config]` entries (only those given)."""
    try:
        spec = ScenarioSpec.model_validate(data)
    except ValidationError as exc:
        raise SchemaError(describe(exc)) from None
    try:
        cfg = config_model().model_validate(spec.agent_config)
    except ValidationError as exc:
        raise SchemaError(describe(exc, ("agent_config",))) from None
    return spec, cfg.model_dump(exclude_unset=True)


class SummaryFile(BaseModel):
    """What `report DIR` reads of a compare folder's summary.json (a file that may come from
    anyone: folders are shared): the fields it uses, typed and bounded, so a hostile file is a
    one-line error, never a crash or a billion-element list. Other fields pass through."""

    model_config = ConfigDict(strict=True, extra="allow", allow_inf_nan=False)
    agents: Annotated[list[Annotated[str, StringConstraints(min_length=1, max_length=200)]],
                      Field(min_length=1, max_length=500)]
    schedules: Annotated[list[Name], Field(min_length=1, max_length=100)]
    scales: Annotated[list[Annotated[int, Field(ge=1, le=MAX_SCALE)]], Field(min_length=1, max_length=MAX_SCALE)]
    seeds: Annotated[int, Field(ge=0, le=MAX_SEEDS)] | Annotated[
        list[Annotated[int, Field(ge=0, le=MAX_SEED)]], Field(max_length=MAX_SEEDS)] | None = None
    scenario: Annotated[str, StringConstraints(max_length=4096)] | None = None


def check_summary_file(data: Any, where: str) -> dict[str, Any]:
    """summary.json as read by `report`: SchemaError (one line naming the file and field)."""
    if not isinstance(data, dict):
        kind = {type(None): "null", str: "a string", list: "a list", bool: "a boolean"}.get(type(data), "a number")
        raise SchemaError(f"{where}: must be a JSON object (a compare folder's summary), got {kind}")
    try:
        SummaryFile.model_validate(data)
    except ValidationError as exc:
        err = exc.errors(include_url=False)[0]
        parts = list(err.get("loc", ()))  # pydantic puts union branch names in the path: leave them out
        loc = ".".join(str(x) for i, x in enumerate(parts) if i == 0 or isinstance(x, int))
        raise SchemaError(f"{where}: field {loc!r}: {err['msg'][0].lower() + err['msg'][1:]}") from None
    return data
