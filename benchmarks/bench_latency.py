"""What finding calls costs on roads: the oracle told of each call d skills late. Prints tables.

    python benchmarks/bench_latency.py [SCENARIO] [SCHEDULES] [SEEDS] [DELAYS]
    # defaults: scenarios/drive.toml  high  0-19  0,3,6,9,12

A drive agent learns of a call only from near the building (its edge and the edges out of the
junction before it). Two figures say what that costs any such agent, whatever its method:

- **The oracle told late.** `oracle`, told of each call's start and end only d skills after
  it happens or once its building is in view (see LateOracle). SR against d: what a latency of
  d skills costs an agent that serves as well as the oracle does.
- **The shortest patrol.** Per seed, the fewest skills of a closed drive that brings every one
  of the episode's calling buildings into view (a BFS over edge x buildings-seen). An agent
  that only patrols sees a building once per lap, so half a lap, less the skills it stays in
  view, is about the latency it cannot beat while it also serves.

Each row runs the episodes in two worker processes (seeded; the same figures every run).
"""

from __future__ import annotations

import os
import statistics
import sys
from collections import deque
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from exrap_drive.agents import register
from exrap_drive.agents.bounds import OracleAgent
from exrap_drive.core.agent import StepInput

ROOT = Path(__file__).resolve().parents[1]


class LateOracle(OracleAgent):
    """The oracle, told of each call's start and of its end `delay` skills after it happens,
    or as soon as the building is in view; its own deliveries it knows at once.

    Until it is told, it believes what it last knew: a call that ended still looks open, with
    the goods waiting at the caller (so it may drive there for nothing), and one that began
    is hidden, goods included (goods waiting at a caller would betray the call).
    """

    def __init__(self, delay: int):
        self.delay = delay
        self.name = f"oracle-late{delay}"

    def reset(self, episode) -> None:
        super().reset(episode)
        self.since: dict = {}  # truly open goal -> the step it opened
        self.ended: dict = {}  # believed goal whose call truly ended -> the step it ended
        self.believed: set = set()

    def act(self, step: StepInput):
        truth = dict(step.truth)
        state, t = truth["state"], step.t
        opened = set(truth["open_goals"])
        in_view = set(step.covers)

        def source(goal) -> str:
            return goal.subject[len("goods_"):]

        for g in list(self.since):
            if g not in opened:  # its call ended (lapsed, or served by this agent)
                del self.since[g]
                if g in self.believed:
                    self.ended.setdefault(g, t)
        for g in opened:
            self.since.setdefault(g, t)
            self.ended.pop(g, None)  # open again
            if t - self.since[g] >= self.delay or source(g) in in_view:
                self.believed.add(g)
        for g, t_end in list(self.ended.items()):
            delivered = state.goods_at.get(g.subject) == g.value
            if delivered or t - t_end >= self.delay or source(g) in in_view:
                self.believed.discard(g)
                del self.ended[g]
        believed = sorted(self.believed, key=lambda g: g.text())
        told = {source(g) for g in believed} | in_view
        hidden = state.copy()
        for goods, at in list(hidden.goods_at.items()):
            if at == goods[len("goods_"):] and at not in told:
                del hidden.goods_at[goods]
        hidden.calls = {b: c for b, c in hidden.calls.items() if b in told}
        for g in self.ended:  # believed still open: as last known
            if g.subject not in hidden.cargo:
                hidden.goods_at[g.subject] = source(g)
            hidden.calls[source(g)] = "calling"
        truth["open_goals"] = believed
        truth["state"] = hidden
        return super().act(StepInput(step.t, step.observation, step.covers, step.admissible,
                                     step.last_success, truth))


def _register(delays: list[int]) -> None:
    for d in delays:
        register(f"oracle-late{d}", f"analysis: the oracle told of each call {d} skills late")(
            lambda ctx, d=d: LateOracle(d))


def shortest_patrol(net, buildings: list[str]) -> int | None:
    """Fewest skills of a closed drive from which every building is in view at some step."""
    sees = [{e for e in net.edges if net.visibility_skills[b][net.index[e]] == 0} for b in buildings]
    full = (1 << len(buildings)) - 1

    def seen(e: str) -> int:
        return sum(1 << i for i, s in enumerate(sees) if e in s)

    best = None
    for start in net.edges:
        first = (start, seen(start))
        dist = {first: 0}
        queue = deque([first])
        while queue:
            e, m = queue.popleft()
            if best is not None and dist[(e, m)] + 1 >= best:
                break
            for nxt in net.turns.get(e, {}).values():
                if nxt not in net.index:
                    continue
                s = (nxt, m | seen(nxt))
                if s == (start, full):
                    best = dist[(e, m)] + 1
                    queue.clear()
                    break
                if s not in dist:
                    dist[s] = dist[(e, m)] + 1
                    queue.append(s)
    return best


_RC: dict = {}


def _episode(args) -> tuple[str, str, float]:
    scenario, agent, schedule, seed, delays = args
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario

    if not _RC:
        _register(delays)
    key = (agent, schedule)
    if key not in _RC:
        _RC[key] = prepare(load_scenario(scenario), agent, schedule)
    return agent, schedule, run_episode(_RC[key], agent, schedule, seed, None)["sr"]


def _seeds(text: str) -> list[int]:
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(s) for s in text.split(",")]


def main(argv: list[str]) -> None:
    scenario = Path(argv[0]) if argv else ROOT / "scenarios" / "drive.toml"
    schedules = (argv[1] if len(argv) > 1 else "high").split(",")
    seeds = _seeds(argv[2] if len(argv) > 2 else "0-19")
    delays = [int(d) for d in (argv[3] if len(argv) > 3 else "0,3,6,9,12").split(",")]
    _register(delays)

    from exrap_drive.envs.episode import draw_tasks
    from exrap_drive.experiments.runner import prepare
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(scenario)
    rc = prepare(sc, "oracle", schedules[0])
    laps = []
    for seed in seeds:
        tasks = draw_tasks(rc.pool, sc.scale, seed, rc.env.vocab)
        callers = sorted({t.condition[0] for t in tasks if t.condition[0] in rc.env.net.buildings})
        laps.append(shortest_patrol(rc.env.net, callers))
    rc.env.close()
    found = [x for x in laps if x is not None]
    print(f"## {scenario.name}: seeds {seeds[0]}-{seeds[-1]}, scale {sc.scale}\n")
    print("Shortest closed patrol that brings every calling building of the episode into view "
          f"(skills): median {statistics.median(found)}, min {min(found)}, max {max(found)}"
          + (f"; {len(laps) - len(found)} seed(s) with no such patrol" if len(found) < len(laps) else "")
          + "\n")
    jobs = [(str(scenario), f"oracle-late{d}", s, seed, delays) for s in schedules for d in delays for seed in seeds]
    sr: dict = {}
    with ProcessPoolExecutor(2) as pool:
        for agent, schedule, value in pool.map(_episode, jobs):
            sr.setdefault((agent, schedule), []).append(value)
    print("| told of a call | " + " | ".join(f"{s} SR" for s in schedules) + " |")
    print("|---|" + "---|" * len(schedules))
    for d in delays:
        cells = [f"{100 * statistics.mean(sr[(f'oracle-late{d}', s)]):.1f}%" for s in schedules]
        print(f"| {'at once (the oracle)' if d == 0 else f'{d} skills late'} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
