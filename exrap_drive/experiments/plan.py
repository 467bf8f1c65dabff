"""Planning a sweep: one job per agent, schedule, scale, reasoner and seed, and its log's name.

`exrap-drive compare` is split by concern: this module plans, `executors` runs the jobs (a
local process pool or Dask), `results` takes in the rows (results.csv, the cells and their
intervals), `tables` and `plots` write what a reader sees, and `sweep` puts them in order.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Job:
    scenario: str
    agent: str
    schedule: str
    scale: int
    seed: int
    out: str
    lm: str = "embedded"
    use_cache: bool = True
    steps: int | None = None
    fleet: int | None = None  # vehicles (`--fleet`); None: the scenario's own

    @property
    def label(self) -> str:
        """The row's agent column: `agent`, or `agent@lm` with credentials and query removed,
        and `×N` after it on a fleet axis (`exrap×3`: exrap with 3 vehicles)."""
        from exrap_drive.reasoners import redact_lm

        base = self.agent if self.lm == "embedded" else f"{self.agent}@{redact_lm(self.lm)}"
        return base if self.fleet is None else f"{base}{FLEET_MARK}{self.fleet}"

    @property
    def key(self) -> tuple[str, str, int, int]:
        return (self.label, self.schedule, self.scale, self.seed)


FLEET_MARK = "×"


def fleet_of(label: str) -> tuple[str, int | None]:
    """('exrap', 3) for 'exrap×3'; (label, None) off a fleet axis, and for a count no fleet
    can have (a results table may come from anyone)."""
    from exrap_drive.envs.limits import MAX_FLEET

    base, mark, n = label.rpartition(FLEET_MARK)
    ok = mark and base and n.isascii() and n.isdigit() and len(n) <= 2 and 1 <= int(n) <= MAX_FLEET
    return (base, int(n)) if ok else (label, None)


def log_name(job: Job) -> str:
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", job.label)
    return f"{safe}-{job.schedule}-scale{job.scale}-seed{job.seed}.mcap"


def plan_jobs(scenario: str, agents: Iterable[str], schedules: Iterable[str], scales: Iterable[int],
              seeds: Iterable[int], out: Path, lms: Iterable[str], use_cache: bool = True,
              steps: int | None = None, fleets: Iterable[int] | None = None) -> list[Job]:
    """Every episode of the sweep, in the order they are run (scale, fleet, schedule, reasoner,
    agent, seed)."""
    return [Job(str(Path(scenario).resolve()), a, sch, sc, s, str(out.resolve()), lm, use_cache, steps, fl)
            for sc in scales for fl in (list(fleets) if fleets else [None]) for sch in schedules for lm in lms
            for a in agents for s in seeds]
