"""Scenario files (TOML): what to run. Loaded into a frozen, checked dataclass."""

from __future__ import annotations

import re
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from exrap_drive.core.config import ExrapConfig
from exrap_drive.envs.schedules import Schedule, builtin_schedules
from exrap_drive.errors import InputError, ScenarioError
from exrap_drive.experiments import schema

ENVS = ("home", "drive")
PROFILES = ("virtualhome", "alfred")
RETRIEVERS = ("minilm", "lexical")


@dataclass(frozen=True)
class Scenario:
    """A resolved scenario.

    Attributes:
        path: the file it came from (paths inside resolve relative to it).
        instructions: the instruction pool (sentences); `instruction_set` names a built-in
            set when the file gave one.
        scale: active instructions per episode, drawn from the pool by seed.
        fleet: vehicles in one drive world, sharing the work (core/fleet.py); 1 is one ego.
        steps: skill steps per episode.
        network: drive only, the network folder.
        traffic: drive only, background-traffic options.
    """

    path: Path | None
    env: str
    profile: str = "virtualhome"
    instructions: tuple[str, ...] = ()
    instruction_set: str | None = None
    scale: int = 5
    fleet: int = 1
    steps: int = 150
    seeds: int = 10
    agent: str = "exrap"
    schedule: str = "medium"
    retriever: str = "minilm"
    schedules: dict[str, Schedule] = field(default_factory=builtin_schedules)
    agent_config: ExrapConfig = field(default_factory=ExrapConfig)
    network: Path | None = None
    traffic: dict[str, Any] = field(default_factory=dict)
    name: str = ""

    def resolved(self) -> dict[str, Any]:
        """The scenario as plain data (recorded with every episode)."""
        return {
            "path": str(self.path) if self.path else None, "env": self.env, "profile": self.profile,
            "instructions": list(self.instructions), "instruction_set": self.instruction_set,
            "scale": self.scale, "steps": self.steps, "seeds": self.seeds, "agent": self.agent,
            "schedule": self.schedule, "retriever": self.retriever,
            "schedules": {k: v.describe() for k, v in sorted(self.schedules.items())},
            "agent_config": asdict(self.agent_config),
            "network": str(self.network) if self.network else None,
            "traffic": dict(self.traffic), "name": self.name,
        } | ({"fleet": self.fleet} if self.fleet != 1 else {})  # a single ego's logs read as ever


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario file. Raises ScenarioError naming the file and field."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError(f"scenario file {path} not found")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: malformed TOML: {exc}") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: unreadable: {exc}") from exc
    except RecursionError:
        raise ScenarioError(f"{path}: malformed TOML: nested too deeply") from None
    return scenario_from_mapping(data, path)


def scenario_from_mapping(data: dict[str, Any], path: Path | None = None) -> Scenario:
    """Check `data` against the schema (experiments/schema.py) and resolve it."""
    where = str(path) if path else "scenario"
    try:
        spec, config = schema.validate(data)
    except schema.SchemaError as exc:
        raise ScenarioError(f"{where}: {exc}") from None
    env = spec.env
    given = spec.model_fields_set
    if env == "home":  # a key the chosen world does not read is a mistake, as an unknown key is
        for key in ("network", "traffic", "fleet"):
            if key in given and (key != "fleet" or spec.fleet != 1):
                raise ScenarioError(f"{where}: field {key!r} is for drive scenarios (env = \"drive\"); this one is"
                                    " env = \"home\"")
    kw: dict[str, Any] = {"path": path, "env": env}
    for key in ("profile", "scale", "fleet", "steps", "seeds", "agent", "schedule", "retriever", "name"):
        if key in given:
            kw[key] = getattr(spec, key)
    instr = spec.instructions if spec.instructions is not None else (
        env if env == "drive" else kw.get("profile", "virtualhome"))
    if isinstance(instr, str):
        kw["instruction_set"] = instr
        kw["instructions"] = _builtin_instructions(instr, env, where)
    else:
        kw["instructions"] = tuple(instr)
    schedules = builtin_schedules()
    for name, sp in spec.schedules.items():
        try:
            schedules[name] = Schedule(name, sp.period, sp.rate)
        except InputError as exc:
            raise ScenarioError(f"{where}: {exc}") from exc
    kw["schedules"] = schedules
    if config:
        try:
            kw["agent_config"] = ExrapConfig(**config)
        except InputError as exc:
            raise ScenarioError(f"{where}: [agent_config]: {exc}") from exc
    if spec.network is not None:
        net = Path(spec.network)
        kw["network"] = net if net.is_absolute() or path is None else (path.parent / net).resolve()
    if env == "drive" and kw.get("instruction_set") == "drive" and "network" in kw:
        kw["instructions"] = _network_instructions(kw["network"]) or kw["instructions"]
    if spec.traffic is not None:
        kw["traffic"] = dict(data["traffic"])  # as given: the resolved scenario records it so
    return Scenario(**kw)


def _network_instructions(folder: Path) -> tuple[str, ...]:
    """The built-in delivery set written for a network's own buildings (in file order), so
    "drive" means "each building sends to two others" on any network folder. Empty when the
    buildings file cannot be read (the network loader then says what is wrong)."""
    import xml.etree.ElementTree as ET

    from exrap_drive.envs.sumo.delivery import delivery_instructions

    try:
        root = ET.parse(Path(folder) / "buildings.add.xml").getroot()
    except (OSError, ET.ParseError):
        return ()
    names = tuple(pa.get("id") for pa in root.iter("parkingArea") if pa.get("id"))
    return tuple(delivery_instructions(names)) if len(names) >= 2 else ()


def _builtin_instructions(name: str, env: str, where: str) -> tuple[str, ...]:
    if env == "home":
        from home_sim.catalog import INSTRUCTION_SETS

        sets = INSTRUCTION_SETS
    else:
        from exrap_drive.envs.sumo.delivery import DRIVE_INSTRUCTION_SETS as sets
    if name not in sets:
        raise ScenarioError(f"{where}: field 'instructions': unknown built-in set {name!r};"
                            f" accepted: {sorted(sets)} or a list of sentences")
    return tuple(sets[name])


MAX_SEED = schema.MAX_SEED  # the setting, 1000 + seed, is SUMO's --seed: a signed 32-bit integer
_DIGITS = re.compile(r"[0-9]{1,12}")  # ASCII digits only: str.isdigit() takes "²", which int() refuses


def parse_seeds(text: str | int, where: str = "--seeds") -> list[int]:
    """Seeds from a count ("20": 0..19), an inclusive range ("20-39"), a list ("3,5,8") or a
    mix ("1,4-6"); duplicates are dropped, the order kept."""
    if isinstance(text, int) and not isinstance(text, bool):
        text = str(text)
    if not isinstance(text, str) or not text.strip():
        raise InputError(f"{where}: give a count (20), a range (20-39) or a list (3,5,8), got {text!r}")
    parts = [x.strip() for x in text.split(",")]
    if len(parts) == 1 and _DIGITS.fullmatch(parts[0]):
        n = int(parts[0])
        if not 1 <= n <= 10_000:
            raise InputError(f"{where}: a count of seeds must be in 1..10000, got {n}")
        return list(range(n))
    seeds: list[int] = []
    for part in parts:
        lo, sep, hi = part.partition("-")
        if not _DIGITS.fullmatch(lo) or (sep and not _DIGITS.fullmatch(hi)):
            raise InputError(f"{where}: {part!r} is not a seed or a range A-B of non-negative integers"
                             f" (in {text!r})")
        a, b = int(lo), int(hi) if sep else int(lo)
        if b < a or b > MAX_SEED:
            raise InputError(f"{where}: range {part!r} must run upwards and stay <= {MAX_SEED}")
        if b - a >= 10_000:
            raise InputError(f"{where}: range {part!r} holds more than 10000 seeds")
        seeds.extend(range(a, b + 1))
    return list(dict.fromkeys(seeds))

