"""Drive benchmarks (issue: The SUMO delivery world). Prints figures.

    python benchmarks/bench_drive.py quality [SEEDS]  # SR of exrap, oracle, random at medium
    python benchmarks/bench_drive.py speed             # wall time of a 150-step episode, split
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "drive.toml"


def quality(seeds: int = 5) -> None:
    sc = load_scenario(SCENARIO)
    means = {}
    for agent in ("oracle", "exrap", "random"):
        rc = prepare(sc, agent, "medium")
        srs = [run_episode(rc, agent, "medium", s, None)["sr"] for s in range(seeds)]
        rc.env.close()
        means[agent] = statistics.mean(srs)
        print(f"{agent:>7}: SR {means[agent]:.3f}  per seed {[round(x, 2) for x in srs]}")
    print(f"exrap / oracle = {means['exrap'] / means['oracle']:.3f}; "
          f"random / oracle = {means['random'] / means['oracle']:.3f}")


def speed(seeds: int = 3) -> None:
    sc = load_scenario(SCENARIO)
    rc = prepare(sc, "exrap", "medium")
    run_episode(rc, "exrap", "medium", 0, None, steps=5)  # warm: encoder, route cache
    for seed in range(seeds):
        t0 = time.perf_counter()
        r = run_episode(rc, "exrap", "medium", seed, None)
        wall = time.perf_counter() - t0
        n = r["steps"]
        print(f"seed {seed}: {n} skills in {wall:.2f} s wall ({r['sim_s']:.0f} s simulated); "
              f"per skill: SUMO {1e3 * r['env_s'] / n:.1f} ms, agent {1e3 * r['agent_s'] / n:.1f} ms")
    rc.env.close()


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "quality"
    arg = [int(a) for a in sys.argv[2:3]]
    {"quality": quality, "speed": speed}[what](*arg)
