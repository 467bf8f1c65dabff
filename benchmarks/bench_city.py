"""What a drive world costs from a grid to a city: one table (issue: real cities).

    python benchmarks/bench_city.py                 # grid5x5, Bologna, Cologne; prints the table
    python benchmarks/bench_city.py trips           # randomTrips on Cologne: first run, second run

Each network runs in a fresh process (so peak memory is its own): `exrap-drive run`'s path,
exrap on the embedded reasoner and MiniLM, medium schedule, seed 0, two 150-skill episodes
recorded to MCAP. Columns: edges the ego drives / edges in the network; the most vehicles in
the simulation at the end of a skill; load = reading and checking the folder (sumolib, the
skill graph, the distance columns, SUMO's own load check); first episode = SUMO's start and
warm-up, the embedding of the world's triple vocabulary, and 150 skills; second episode =
the same seed again in the same process (what every later episode of a sweep worker costs);
agent and SUMO ms = medians per skill over both episodes; peak RSS of the process.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASES = {"grid5x5": ROOT / "scenarios" / "drive.toml", "bologna": ROOT / "scenarios" / "drive-bologna.toml",
         "cologne": ROOT / "scenarios" / "drive-cologne.toml"}


def one(name: str) -> dict:
    from exrap_drive.envs.sumo.network import load_network
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(CASES[name])
    t0 = time.perf_counter()
    net = load_network(sc.network)
    load_s = time.perf_counter() - t0
    rc = prepare(sc, "exrap", "medium")
    vehicles = [0]

    def on_step(*_a):
        vehicles[0] = max(vehicles[0], rc.env._sumo.vehicle.getIDCount())

    out = Path(tempfile.mkdtemp())
    walls, agent, env, off = [], [], [], 0
    for k in range(2):
        t = time.perf_counter()
        r = run_episode(rc, "exrap", "medium", 0, out / f"e{k}.mcap", on_step=on_step)
        walls.append(time.perf_counter() - t)
        agent.append(r["agent_ms_median"])
        env.append(r["env_ms_median"])
        off += r["skills_off_table"]
    rc.env.close()
    return {"network": name, "edges": len(net.edges), "edges_all": len(net.length_m), "vehicles": vehicles[0],
            "load_s": load_s, "first_s": walls[0], "second_s": walls[1], "agent_ms": sum(agent) / 2,
            "sumo_ms": sum(env) / 2, "off_table": off,
            "rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}


def trips() -> None:
    """randomTrips on Cologne's network for one seed, into an empty cache, then again."""
    from exrap_drive.envs.sumo.network import background_routes, load_network

    net = load_network(ROOT / "networks" / "cologne-port")
    with tempfile.TemporaryDirectory() as cache:
        os.environ["XDG_CACHE_HOME"] = cache
        t = time.perf_counter()
        path = background_routes(net, 1000, 7200, 2.0)
        first = time.perf_counter() - t
        t = time.perf_counter()
        background_routes(net, 1000, 7200, 2.0)
        second = time.perf_counter() - t
        n = path.read_text().count("<vehicle ")
    print(f"randomTrips on cologne-port (7,366 edges), seed 1000, -p 2 over 7200 s: {n} vehicles; "
          f"first run {first:.1f} s, second run {1e3 * second:.1f} ms (read from the cache)")


def main() -> None:
    rows = []
    for name in CASES:
        r = subprocess.run([sys.executable, __file__, "one", name], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{name}: failed: {r.stderr.strip().splitlines()[-1:]}", flush=True)
            continue
        rows.append(json.loads(r.stdout.strip().splitlines()[-1]))
    print("| network | edges driven / all | vehicles | load s | first episode s | second episode s | "
          "agent ms/skill | SUMO ms/skill | off-table | peak RSS MiB |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['network']} | {r['edges']} / {r['edges_all']} | {r['vehicles']} | {r['load_s']:.1f} | "
              f"{r['first_s']:.1f} | {r['second_s']:.1f} | {r['agent_ms']:.1f} | {r['sumo_ms']:.1f} | "
              f"{r['off_table']} | {r['rss_mib']:.0f} |")


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "one":
        print(json.dumps(one(sys.argv[2])))
    elif len(sys.argv) > 1 and sys.argv[1] == "trips":
        trips()
    else:
        main()
