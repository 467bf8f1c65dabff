"""Growth curves of the drive episode's cost (issue: cost at city scale). Prints tables.

    python benchmarks/bench_scale.py networks   # agent vs SUMO ms per skill by network size
    python benchmarks/bench_scale.py scales     # ... by instruction scale 3 / 5 / 7 (grid5x5)
    python benchmarks/bench_scale.py length     # ... by episode length 150 / 1000 / 5000 (grid5x5)
    python benchmarks/bench_scale.py traffic    # ... by background vehicles (grid10x10)
    python benchmarks/bench_scale.py all

Each row is one warm exrap episode (embedded reasoner, MiniLM retriever, no recording) at the
medium schedule; "agent" is the time in Agent.act, "SUMO" the time in the skill (libsumo
stepping), both medians per skill. The 10x10 and 20x20 grids (16 buildings) are generated
once into ~/.cache/exrap-drive/bench-networks with the project's netgen helpers.
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
NAMES16 = ("green", "red", "blue", "yellow", "white", "black", "orange", "purple", "pink", "brown",
           "grey", "cyan", "olive", "navy", "teal", "gold")


def _grid(n: int) -> Path:
    """An n x n grid with 16 buildings spread over all of it (no district: max 1000 skills)."""
    import shutil
    import tempfile

    from exrap_drive.envs.sumo.netgen import make_folder, netgenerate

    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "exrap-drive" / "bench-networks"
    folder = base / f"grid{n}x{n}"
    if not (folder / "buildings.add.xml").is_file():
        shutil.rmtree(folder, ignore_errors=True)
        with tempfile.TemporaryDirectory() as tmp:
            net = Path(tmp) / f"grid{n}x{n}.net.xml"
            netgenerate(net, ["--grid", "--grid.number", str(n), "--grid.length", "200", "-L", "1", "-S", "13.89",
                              "-j", "priority", "--tls.guess", "true", "--no-turnarounds", "--seed", "1"])
            make_folder(net, folder, buildings=16, names=list(NAMES16), max_skills=1000)
    return folder


def _episode(network: Path, steps: int = 150, scale: int = 5, period: float = 1.5, seeds=(0, 1)) -> dict:
    sc = load_scenario(ROOT / "scenarios" / "drive.toml")
    sc = replace(sc, network=network.resolve(), scale=scale, steps=steps,
                 traffic={**sc.traffic, "period": period})
    if sc.instruction_set == "drive":
        from exrap_drive.experiments.scenario import _network_instructions

        sc = replace(sc, instructions=_network_instructions(network))
    rc = prepare(sc, "exrap", "medium")
    run_episode(rc, "exrap", "medium", seeds[0], None, steps=5)  # warm: encoder, routes, tables
    rows = []
    for seed in seeds:
        marks: dict[str, list[float]] = {"agent": [], "env": []}
        last = [time.perf_counter()]

        def on_step(*_a):
            now = time.perf_counter()
            marks["agent"].append(now - last[0])
            last[0] = now

        def progress(t, n):
            now = time.perf_counter()
            marks["env"].append(now - last[0])
            last[0] = now

        r = run_episode(rc, "exrap", "medium", seed, None, on_step=on_step, progress=progress)
        rows.append((r, marks))
    vehicles = rc.env.snapshot().get("vehicles") if rc.env._sumo is not None else None
    rc.env.close()
    agent = [1e3 * x for _, m in rows for x in m["agent"]]
    env = [1e3 * x for _, m in rows for x in m["env"]]
    return {"agent_ms": statistics.median(agent), "sumo_ms": statistics.median(env),
            "edges": len(rc.env.net.edges), "vehicles": vehicles, "marks": rows}


def _row(label: str, r: dict) -> str:
    return (f"| {label} | {r['edges']} | {r['vehicles']} | {r['agent_ms']:.1f} | {r['sumo_ms']:.1f} | "
            f"{r['agent_ms'] / r['sumo_ms']:.2f} |")


HEAD = "| {} | edges | vehicles at end | agent ms/skill | SUMO ms/skill | agent / SUMO |\n|---|---|---|---|---|---|"


def networks() -> None:
    print(HEAD.format("network"))
    for name, folder in (("grid4x4", ROOT / "networks" / "grid4x4"), ("grid5x5", ROOT / "networks" / "grid5x5"),
                         ("irregular", ROOT / "networks" / "irregular"), ("grid10x10", _grid(10)),
                         ("grid20x20", _grid(20))):
        print(_row(name, _episode(folder)), flush=True)


def scales() -> None:
    print(HEAD.format("scale"))
    for scale in (3, 5, 7):
        print(_row(str(scale), _episode(ROOT / "networks" / "grid5x5", scale=scale)), flush=True)


def length() -> None:
    print("| skills | agent ms/skill | SUMO ms/skill | agent ms, first 50 | agent ms, last 50 | last / first |\n"
          "|---|---|---|---|---|---|")
    for steps in (150, 1000, 5000):
        r = _episode(ROOT / "networks" / "grid5x5", steps=steps, seeds=(0,))
        a = [1e3 * x for x in r["marks"][0][1]["agent"]]
        first, last = statistics.median(a[:50]), statistics.median(a[-50:])
        print(f"| {steps} | {r['agent_ms']:.1f} | {r['sumo_ms']:.1f} | {first:.1f} | {last:.1f} | "
              f"{last / first:.2f} |", flush=True)


def traffic() -> None:
    print(HEAD.format("randomTrips -p"))
    for period in (4.0, 1.0, 0.25):
        print(_row(f"{period:g} s", _episode(_grid(10), period=period)), flush=True)


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    for name in (("networks", "scales", "length", "traffic") if what == "all" else (what,)):
        print(f"\n## {name}\n")
        {"networks": networks, "scales": scales, "length": length, "traffic": traffic}[name]()
