"""What a sweep costs and what scales with workers. Prints a table.

    python benchmarks/bench_sweep.py [AGENTS] [SEEDS]   # default exrap,progprompt,oracle and 6

Runs the same small drive sweep (scenarios/drive.toml, medium, scale 5, seeds 0..SEEDS-1, MCAP
recorded) with `compare --jobs 1`, `--jobs 2` and `--executor dask --jobs 2` (a LocalCluster
of 2 worker processes), each in a fresh process so that nothing is warm, and prints per run:
the wall time, the episodes per minute, the median episode's own wall time (from results.csv),
and the peak RSS of the largest worker (the children's ru_maxrss). A separate fresh process
times what every worker does once before its first episode: imports, the MiniLM encoder,
SUMO's start, the network tables, the instruction pool and the drive vocabulary's vectors.
"""

from __future__ import annotations

import csv
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "drive.toml"

_CHILD = r"""
import json, resource, sys, time
from exrap_drive.cli import main
t0 = time.perf_counter()
rc = main(sys.argv[1:])
wall = time.perf_counter() - t0
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # KiB -> MiB (Linux)
print(json.dumps({"rc": rc, "wall_s": wall, "worker_rss_mib": rss}))
"""

_START = r"""
import json, resource, time
t0 = time.perf_counter()
from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario
sc = load_scenario(%r)
rc = prepare(sc, "exrap", "medium")
run_episode(rc, "exrap", "medium", 0, None, steps=1)  # the agent's first reset embeds the vocabulary
t1 = time.perf_counter()
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"startup_s": t1 - t0, "rss_mib": rss}))
"""


def _run(args: list[str]) -> dict:
    out = subprocess.run([sys.executable, "-c", _CHILD, *args], capture_output=True, text=True, cwd=ROOT)
    line = [ln for ln in out.stdout.splitlines() if ln.startswith("{")]
    if out.returncode != 0 or not line:
        raise SystemExit(f"compare failed: {out.stderr[-2000:]}")
    return json.loads(line[-1])


def main(agents: str = "exrap,progprompt,oracle", seeds: int = 6) -> None:
    start = subprocess.run([sys.executable, "-c", _START % str(SCENARIO)], capture_output=True, text=True, cwd=ROOT)
    s = json.loads([ln for ln in start.stdout.splitlines() if ln.startswith("{")][-1])
    n = len(agents.split(",")) * seeds
    print(f"worker start-up (fresh process, to its first decision): {s['startup_s']:.1f} s, "
          f"RSS {s['rss_mib']:.0f} MiB")
    print(f"\nsweep: {agents} x medium x seeds 0-{seeds - 1} = {n} episodes, recorded\n")
    print("| executor | workers | wall s | episodes / min | median episode s | largest worker RSS MiB |")
    print("|---|---|---|---|---|---|")
    for executor, jobs in (("local", 1), ("local", 2), ("dask", 2)):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "sweep"
            t0 = time.perf_counter()
            r = _run(["compare", str(SCENARIO), "--agents", agents, "--schedules", "medium",
                      "--seeds", str(seeds), "--jobs", str(jobs), "--executor", executor,
                      "--quiet", "--no-gifs", "--out", str(out)])
            wall = time.perf_counter() - t0
            rows = list(csv.DictReader(open(out / "results.csv")))
            ep = statistics.median(float(x["wall_s"]) for x in rows)
            print(f"| {executor} | {jobs} | {wall:.1f} | {60 * n / wall:.1f} | {ep:.2f} | "
                  f"{r['worker_rss_mib']:.0f} |", flush=True)


if __name__ == "__main__":
    a = sys.argv[1:]
    main(a[0] if a else "exrap,progprompt,oracle", int(a[1]) if len(a) > 1 else 6)
