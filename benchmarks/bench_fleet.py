"""Fleet benchmark: the decision cost per vehicle against SUMO's cost per skill. Prints figures.

    python benchmarks/bench_fleet.py [FLEETS] [SEEDS] [STEPS] [AGENT] [SCENARIO]

Defaults: fleets 1,3,5, seeds 0..1, 150 steps, exrap, scenarios/drive.toml at high. For each
fleet size it runs the episodes and prints, per vehicle and skill, the median of the fleet's
decision time divided by its vehicles (one memory update per vehicle, one query evaluation,
each vehicle's v_T and v_R: the agent side) and the median of the simulation time of a fleet
step divided by its vehicles (SUMO drives all of them at once), each in ms, and their ratio.
The issue's target: decision per vehicle <= SUMO per skill at 5 vehicles.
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


def main(argv: list[str]) -> None:
    fleets = [int(x) for x in (argv[0] if argv else "1,3,5").split(",")]
    seeds = int(argv[1]) if len(argv) > 1 else 2
    steps = int(argv[2]) if len(argv) > 2 else 150
    agent = argv[3] if len(argv) > 3 else "exrap"
    scenario = argv[4] if len(argv) > 4 else str(ROOT / "scenarios" / "drive.toml")
    base = load_scenario(scenario)
    print(f"{scenario}: {agent} at high, {steps} skills per vehicle, seeds 0..{seeds - 1}")
    print(f"{'fleet':>5} {'decide/vehicle ms':>18} {'SUMO/skill ms':>14} {'ratio':>6} {'SR':>6} {'wall s':>7}")
    for n in fleets:
        rc = prepare(replace(base, fleet=n, steps=steps), agent, "high")
        t0 = time.perf_counter()
        eps = [run_episode(rc, agent, "high", s, None) for s in range(seeds)]
        wall = time.perf_counter() - t0
        rc.env.close()
        a = statistics.median(e["agent_ms_median"] for e in eps)
        s = statistics.median(e["env_ms_median"] for e in eps)
        sr = statistics.mean(e["sr"] for e in eps)
        print(f"{n:>5} {a:>18.1f} {s:>14.1f} {a / s:>6.2f} {100 * sr:>5.1f}% {wall:>7.1f}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
