"""Topic names, schema names and JSON Schemas: the one place that defines the log format."""

from __future__ import annotations

import json
from pathlib import Path

SCHEMA_VERSION = 1

TASK_EVENTS = "/task/events"
QUERY_EVALS = "/agent/queries"
SKILL = "/agent/skill"
TIMING = "/agent/timing"  # wall-clock: excluded from determinism comparisons
MEMORY = "/agent/memory"
OBSERVATION = "/world/observation"
TRUTH = "/world/truth"
METRICS = "/task/metrics"
POSES = "/world/poses"
SCENE = "/scene"  # foxglove.SceneUpdate
TF = "/tf"  # foxglove.FrameTransform
LOG = "/log"  # foxglove.Log
RENDER = "/camera/render"  # foxglove.CompressedImage (only with `run --render`)

WALL_CLOCK_TOPICS = frozenset({TIMING})

_num = {"type": "number"}
_int = {"type": "integer"}
_nullable_num = {"type": ["number", "null"]}
_str = {"type": "string"}
_quad = {"type": "array", "prefixItems": [_str, _str, _str, _int], "minItems": 4, "maxItems": 4}
_triple = {"type": "array", "prefixItems": [_str, _str, _str], "minItems": 3, "maxItems": 3}

SCHEMAS: dict[str, tuple[str, dict]] = {
    TASK_EVENTS: ("exrap.TaskEvent", {
        "type": "object",
        "required": ["t", "kind", "task"],
        "properties": {
            "t": _int, "kind": {"enum": ["onset", "detection", "completion", "lapse"]},
            "task": _int, "instruction": _str, "onset": _int, "pending": _int,
            "sim_s": _num, "cause": _str,
        },
    }),
    QUERY_EVALS: ("exrap.QueryEvaluations", {
        "type": "object",
        "required": ["t", "queries", "active"],
        "properties": {
            "t": _int,
            "active": {"type": "array", "items": _int},
            "queries": {"type": "array", "items": {
                "type": "object",
                "required": ["query", "text", "p", "entropy", "kept", "samples"],
                "properties": {
                    "query": _int, "text": _str, "p": _num, "entropy": _num, "prior": _num,
                    "kept": _int, "samples": _int, "projected": {"type": "boolean"},
                    "refined": {"type": "boolean"}, "retrieved": {"type": "array", "items": _quad},
                },
            }},
        },
    }),
    SKILL: ("exrap.SkillChoice", {
        "type": "object",
        "required": ["t", "skill", "success", "duration_s"],
        "properties": {
            "t": _int, "skill": _str, "success": {"type": "boolean"}, "duration_s": _num,
            "capped": {"type": "boolean"}, "admissible": {"type": "array", "items": _str},
            "off_table": _str, "teleports": _int,
            "values": {"type": "object", "additionalProperties": {
                "type": "object", "properties": {"v_t": _num, "v_r": _num, "total": _num}}},
        },
    }),
    TIMING: ("exrap.Timing", {
        "type": "object", "required": ["t"],
        "properties": {"t": _int, "agent_ms": _num, "env_ms": _num,
                       "parts_ms": {"type": "object", "additionalProperties": _num}},
    }),
    MEMORY: ("exrap.MemoryStats", {
        "type": "object", "required": ["t"],
        "properties": {"t": _int, "current": _int, "history": _int, "dropped": _int, "changes": _int},
    }),
    OBSERVATION: ("exrap.Observation", {
        "type": "object", "required": ["t", "triples"],
        "properties": {"t": _int, "triples": {"type": "array", "items": _triple},
                       "covers": {"type": "array", "items": _str}},
    }),
    TRUTH: ("exrap.GroundTruth", {
        "type": "object", "required": ["t", "conditions"],
        "properties": {"t": _int, "conditions": {"type": "array", "items": {"type": "boolean"}},
                       "state": {"type": "object"}},
    }),
    METRICS: ("exrap.Metrics", {
        "type": "object", "required": ["t", "instances", "completed"],
        "properties": {"t": _int, "instances": _int, "completed": _int,
                       "sr": _nullable_num, "ps": _nullable_num, "ps_censored": _nullable_num},
    }),
}

SCHEMAS[POSES] = ("exrap.Poses", {
    "type": "object", "required": ["t"],
    "properties": {"t": _int, "ego": {"type": "array", "items": _num},
                   "vehicles": {"type": "array", "items": {"type": "array"}}},
})

_FOXGLOVE = Path(__file__).parent / "foxglove"
for _topic, _name in ((SCENE, "SceneUpdate"), (TF, "FrameTransform"), (LOG, "Log"),
                      (RENDER, "CompressedImage")):
    SCHEMAS[_topic] = (f"foxglove.{_name}", json.loads((_FOXGLOVE / f"{_name}.json").read_text()))
