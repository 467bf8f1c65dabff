"""Household benchmarks (issue: ExRAP core and the household world). Prints figures.

    python benchmarks/bench_home.py quality   # SR of exrap, oracle, random: medium, scale 5, 10 seeds
    python benchmarks/bench_home.py latency   # decision time at scale 7, steps 1-50 vs 951-1000
"""

from __future__ import annotations

import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "home-virtualhome.toml"


def quality(seeds: int = 10) -> None:
    sc = load_scenario(SCENARIO)
    means = {}
    for agent in ("oracle", "exrap", "random"):
        rc = prepare(sc, agent, "medium")
        t0 = time.perf_counter()
        srs = [run_episode(rc, agent, "medium", s, None)["sr"] for s in range(seeds)]
        means[agent] = statistics.mean(srs)
        print(f"{agent:>7}: SR {means[agent]:.3f}  per seed {[round(x, 2) for x in srs]}"
              f"  [{time.perf_counter() - t0:.1f} s]")
    print(f"exrap / oracle = {means['exrap'] / means['oracle']:.3f}; random / oracle = "
          f"{means['random'] / means['oracle']:.3f}")


def latency(steps: int = 1000) -> None:
    sc = replace(load_scenario(SCENARIO), scale=7)
    rc = prepare(sc, "exrap", "medium")
    times: list[float] = []

    def record(step_in, decision, tasks, truths):
        times.append(sum(decision.timing_ms.values()))

    run_episode(rc, "exrap", "medium", 0, None, steps=steps, on_step=record)
    first, last = times[:50], times[-50:]
    print(f"exrap, scale 7, {steps} steps: median decision {statistics.median(times):.1f} ms "
          f"(p90 {sorted(times)[int(0.9 * len(times))]:.1f} ms)")
    print(f"steps 1-50: median {statistics.median(first):.1f} ms; steps {steps - 49}-{steps}: "
          f"median {statistics.median(last):.1f} ms")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "quality"
    {"quality": quality, "latency": latency}[what]()
