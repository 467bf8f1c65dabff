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

    @property
    def label(self) -> str:
        """The row's agent column: `agent`, or `agent@lm` with credentials and query removed."""
        from exrap_drive.reasoners import redact_lm

        return self.agent if self.lm == "embedded" else f"{self.agent}@{redact_lm(self.lm)}"

    @property
    def key(self) -> tuple[str, str, int, int]:
        return (self.label, self.schedule, self.scale, self.seed)


def log_name(job: Job) -> str:
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", job.label)
    return f"{safe}-{job.schedule}-scale{job.scale}-seed{job.seed}.mcap"


def plan_jobs(scenario: str, agents: Iterable[str], schedules: Iterable[str], scales: Iterable[int],
              seeds: Iterable[int], out: Path, lms: Iterable[str], use_cache: bool = True,
              steps: int | None = None) -> list[Job]:
    """Every episode of the sweep, in the order they are run (scale, schedule, reasoner, agent, seed)."""
    return [Job(str(Path(scenario).resolve()), a, sch, sc, s, str(out.resolve()), lm, use_cache, steps)
            for sc in scales for sch in schedules for lm in lms for a in agents for s in seeds]
