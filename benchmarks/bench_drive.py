"""Drive benchmarks. Prints figures.

    python benchmarks/bench_drive.py quality [SEEDS] [SCENARIO]  # SR and edge coverage at medium
    python benchmarks/bench_drive.py speed                       # a 150-step episode, split

quality runs exrap, exrap-eq11 (the paper's literal eq. 11), oracle and random on seeds
0..SEEDS-1 of a drive scenario (default scenarios/drive.toml; scenarios/drive-irregular.toml
and drive-grid4x4.toml are the other shipped networks) and prints SR and the distinct edges
the ego drove per episode (an agent circling a short loop while calls go unseen shows here).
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


def quality(seeds: int = 5, scenario: str = str(SCENARIO)) -> None:
    sc = load_scenario(scenario)
    means = {}
    print(f"{scenario}: medium, scale {sc.scale}, {sc.steps} skills, seeds 0..{seeds - 1}")
    for agent in ("oracle", "exrap", "exrap-eq11", "random"):
        rc = prepare(sc, agent, "medium")
        eps = [run_episode(rc, agent, "medium", s, None) for s in range(seeds)]
        rc.env.close()
        srs = [e["sr"] for e in eps]
        edges = [e["places_visited"] for e in eps]
        means[agent] = statistics.mean(srs)
        print(f"{agent:>10}: SR {means[agent]:.3f}  edges visited {statistics.mean(edges):.1f} of "
              f"{eps[0]['places_total']} (min {min(edges)})  per seed {[round(x, 2) for x in srs]}")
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
    arg = [int(a) for a in sys.argv[2:3]] + sys.argv[3:4]
    {"quality": quality, "speed": speed}[what](*arg)
