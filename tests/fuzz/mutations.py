"""Mutations of the shipped scenarios and network files, as a careless or hostile user makes
them. Driven by a `random.Random`, so that hypothesis (tests/fuzz/test_mutations.py) and the
standalone campaign (benchmarks/fuzz_cli.py) share them."""

from __future__ import annotations

import json
import math
import random
import shutil
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))
GRID4 = ROOT / "networks" / "grid4x4"
VICTIM = "elsewhere/victim.xml"  # relative to the sandbox: nothing may ever appear there

TOP_KEYS = ["env", "profile", "instructions", "scale", "steps", "seeds", "agent", "schedule", "retriever",
            "network", "name", "description", "bogus"]
TABLE_KEYS = {"traffic": ["period", "horizon_s", "gui", "bogus"],
              "agent_config": ["k", "samples", "theta", "w_r", "w_t", "demonstrations", "temperature",
                               "max_new_tokens", "retrieval_temperature", "entropy_margin", "explore_clip",
                               "temporal_consistency", "exploration", "memory", "bogus"],
              "schedules": ["medium", "fast", "../../x", "/../../../../elsewhere/victim", "a b", ""]}
STRINGS = ["", " ", "medium", "low", "lexical", "minilm", "home", "drive", "virtualhome", "alfred", "exrap",
           "random", "../../../../elsewhere/victim", "/../../../../elsewhere/victim", "x" * 300, "nan", "1e-9",
           "\u00e9t\u00e9", "a/b", "..", ".", "-", "drive\x00", "true", "If the radio is off, turn it on."]


def value(rng: random.Random, depth: int = 0) -> Any:
    kind = rng.randrange(10 if depth < 2 else 7)
    if kind == 0:
        return rng.choice([0, 1, 2, 3, -1, 7, 150, 2**31, 2**31 - 1, -2**63, 2**63 - 1, 10**12])
    if kind == 1:
        return rng.randint(-1000, 100_000)
    if kind == 2:
        return rng.choice([0.0, -0.0, 1e-9, 0.5, 1.5, 1.0, 0.99, -1.5, 1e300, math.nan, math.inf, -math.inf])
    if kind == 3:
        return rng.uniform(-10, 10)
    if kind == 4:
        return rng.random() < 0.5
    if kind in (5, 6):
        return rng.choice(STRINGS)
    if kind == 7:
        return [value(rng, depth + 1) for _ in range(rng.randrange(4))]
    if kind == 8:
        return {rng.choice(["period", "rate", "x", "k"]): value(rng, depth + 1) for _ in range(rng.randrange(3))}
    return "".join(rng.choice("abc/.-_ 0\u00e9") for _ in range(rng.randrange(12)))


def mutate_data(rng: random.Random, data: dict) -> dict:
    data = json.loads(json.dumps(data))  # a deep copy (TOML values are JSON values here)
    for _ in range(rng.randint(1, 3)):
        op = rng.randrange(5)
        if op in (0, 1):  # a top-level field
            key = rng.choice(TOP_KEYS)
            if op == 0 or key not in data:
                data[key] = value(rng)
            else:
                del data[key]
        elif op in (2, 3):  # a field in a table
            table = rng.choice(list(TABLE_KEYS))
            t = data.get(table)
            if not isinstance(t, dict):
                t = data[table] = {}
            key = rng.choice(TABLE_KEYS[table])
            if table == "schedules":
                t[key] = value(rng) if rng.random() < 0.3 else {rng.choice(["period", "rate"]): value(rng)}
            else:
                t[key] = value(rng)
        else:  # the table itself
            data[rng.choice(list(TABLE_KEYS))] = value(rng)
    return data


def _key(k: str) -> str:
    return json.dumps(k, ensure_ascii=False)


def _val(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(_val(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_val(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def dumps(data: dict) -> str:
    """A small TOML writer (tomllib reads only)."""
    lines = [f"{_key(k)} = {_val(v)}" for k, v in data.items() if not isinstance(v, dict)]
    for k, v in data.items():
        if isinstance(v, dict):
            if k == "schedules" and all(isinstance(x, dict) for x in v.values()):
                for name, spec in v.items():
                    lines.append(f"[schedules.{_key(name)}]")
                    lines += [f"{_key(a)} = {_val(b)}" for a, b in spec.items()]
            else:
                lines.append(f"[{_key(k)}]")
                lines += [f"{_key(a)} = {_val(b)}" for a, b in v.items()]
    return "\n".join(lines) + "\n"


def mutate_scenario(rng: random.Random, network: Path | None = None) -> tuple[str, str]:
    """A mutated shipped scenario (its text) and the name of the one it came from."""
    src = rng.choice(SCENARIOS)
    data = tomllib.loads(src.read_text())
    if "network" in data:
        data["network"] = str(network or (ROOT / "networks" / "grid4x4"))
    if data.get("env") == "drive":
        data["traffic"] = {"period": 3.0, "horizon_s": 3000}
    data["retriever"] = "lexical"
    data = mutate_data(rng, data)
    if rng.random() < 0.05:  # text-level damage
        text = dumps(data)
        cut = rng.randrange(len(text))
        return text[:cut] + rng.choice(["", "[", "= =", "\x00", "x = " + "[" * 5000]), src.name
    return dumps(data), src.name


def _weird_attr(rng: random.Random) -> str:
    return rng.choice(["", "NOWHERE", "zz", "nan", "-1", "1e300", "inf", "0,0", "300,0,0", "A0A1_9", "A0A1",
                       "true", "maybe", "../../../../elsewhere/victim.xml", "&amp;", "\u00e9", "1,2,3,4,5"])


def mutate_network(rng: random.Random, folder: Path, sandbox: Path) -> str:
    """Mutate a copy of grid4x4 in `folder` (made here). Returns what was done."""
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(GRID4, folder)
    victim = sandbox / VICTIM
    target = rng.choice(["grid4x4.net.xml", "buildings.add.xml", "buildings.add.xml", "routes"])
    if target == "routes":
        (folder / "routes").mkdir(exist_ok=True)
        path = folder / "routes" / "seed1000.rou.xml"
        edges = ["A0A1", "A1A2", "NOWHERE", "B1C1", rng.choice(STRINGS)]
        kind = rng.randrange(5)
        body = [f'<route id="r" edges="{" ".join(rng.sample(edges, 2))}"/>',
                f'<trip id="t" depart="0" from="{rng.choice(edges)}" to="{rng.choice(edges)}"/>',
                f'<edgeData id="x" file="{victim}" period="1"/>', '<include href="x.xml"/>',
                '<vehicle id="v" depart="zz" route="nope"/>'][kind]
        path.write_text(f"<routes>{body}</routes>")
        return f"routes: {body}"
    path = folder / target
    if rng.random() < 0.1:
        text = path.read_text()
        cut = rng.randrange(len(text))
        path.write_text(text[:cut])
        return f"{target}: truncated at {cut}"
    tree = ET.parse(path)
    root = tree.getroot()
    els = list(root.iter())
    op = rng.randrange(5)
    if op == 0:  # a foreign element that writes, or includes
        tag = rng.choice(["edgeData", "laneData", "include", "busStop", "vaporizer", "poi", "parkingArea"])
        el = ET.SubElement(root if rng.random() < 0.8 else rng.choice(els), tag)
        for a in rng.sample(["id", "file", "href", "lane", "color", "x", "y"], 3):
            el.set(a, str(victim) if a in ("file", "href") else _weird_attr(rng))
        what = f"added <{tag}>"
    elif op == 1 or op == 2:  # an attribute set to something odd
        el = rng.choice(els)
        attrs = list(el.attrib) or ["id"]
        a = rng.choice(attrs + ["color", "to", "from", "lane", "startPos"])
        el.set(a, _weird_attr(rng))
        what = f"<{el.tag}> {a}={el.get(a)!r}"
    elif op == 3:  # an attribute removed
        el = rng.choice(els)
        if not el.attrib:
            return "no change"
        a = rng.choice(list(el.attrib))
        del el.attrib[a]
        what = f"<{el.tag}> without {a}"
    else:  # an element removed
        parent = rng.choice([e for e in els if len(e)] or [root])
        child = rng.choice(list(parent))
        parent.remove(child)
        what = f"removed <{child.tag}>"
    tree.write(path, encoding="unicode" if False else "utf-8")
    return f"{target}: {what}"


DRIVE = ('env = "drive"\nnetwork = "{net}"\nscale = 1\nsteps = 2\nseeds = 1\nretriever = "lexical"\n'
         'instructions = ["If the green building calls, load the goods from the green building to the red'
         ' building."]\n[traffic]\nperiod = 3.0\nhorizon_s = 3000\n')


def allowed_writes(sandbox: Path, allowed: list[Path]) -> list[Path]:
    """Files under `sandbox` that are under none of `allowed`."""
    out = []
    for p in sandbox.rglob("*"):
        if p.is_dir() and not p.is_symlink():
            continue
        if not any(p == a or a in p.parents for a in allowed):
            out.append(p)
    return out
