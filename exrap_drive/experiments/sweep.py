"""`exrap-drive compare`: agents x schedules x scales x seeds, one episode per task.

The steps in order: plan the jobs (`plan`), run them (`executors`: a local process pool, or
Dask distributed for clusters), take in the rows as episodes finish (`results`: appended to
`results.csv`, so `--resume` skips what is done and an interrupted sweep loses nothing that
finished), then write the tables, the plots and report.html (`tables`, `plots`, `report`).
"""

from __future__ import annotations

import contextlib
import json
import sys
import time
from pathlib import Path
from typing import Any

from exrap_drive.experiments.executors import _progress, execute
from exrap_drive.experiments.plan import plan_jobs
from exrap_drive.experiments.plots import plots
from exrap_drive.experiments.results import RowSink, provenance, read_results, summarize, write_rows
from exrap_drive.experiments.tables import render_fleet_table, render_table
from exrap_drive.reasoners import redact_lm
from exrap_drive.safeio import atomic_write_text, real_folder


def compare(scenario: str, agents: list[str], schedules: list[str], scales: list[int], seeds: int | list[int],
            out: Path, n_jobs: int = 1, executor: str = "local", scheduler: str | None = None,
            resume: bool = False, quiet: bool = False, lms: list[str] | None = None,
            use_cache: bool = True, steps: int | None = None, command: str | None = None,
            gifs: bool = True, fleets: list[int] | None = None) -> dict[str, Any]:
    """Run the sweep into `out`: results.csv, summary.json, table.md, the PNGs and report.html."""
    from exrap_drive.experiments.scenario import load_scenario

    lms = lms or ["embedded"]
    seeds = list(range(seeds)) if isinstance(seeds, int) else list(seeds)
    started = time.time()
    sc_obj = load_scenario(scenario)
    out.mkdir(parents=True, exist_ok=True)
    real_folder(out / "logs")  # a link planted there is refused, not written through
    results = out / "results.csv"
    rows = read_results(results) if resume else []
    done = {(r["agent"], r["schedule"], int(r["scale"]), int(r["seed"])) for r in rows if r["status"] == "ok"}
    rows = [r for r in rows if r["status"] == "ok"]  # failed and interrupted ones are run again
    jobs = plan_jobs(scenario, agents, schedules, scales, seeds, out, lms, use_cache, steps, fleets)
    labels = list(dict.fromkeys(j.label for j in jobs))
    todo = [j for j in jobs if j.key not in done]
    write_rows(results, rows)  # rewrite the finished rows, then append
    progress = _progress(len(jobs), len(jobs) - len(todo), quiet)
    sink = RowSink(results, rows, progress)

    t0 = time.perf_counter()
    try:
        finished = execute(todo, n_jobs, executor, scheduler, sink)
    finally:
        with contextlib.suppress(OSError):
            sink.close()
        progress.close()
    summary = summarize(rows, labels, schedules, scales)
    summary.update(scenario=str(scenario), seeds=seeds, executor=executor, jobs=n_jobs,
                   failed=sum(r["status"] == "failed" for r in rows),
                   interrupted=not finished, wall_s=round(time.perf_counter() - t0, 1),
                   steps=steps or sc_obj.steps, lms=[redact_lm(x) for x in lms],
                   scenario_info={"name": sc_obj.name or Path(scenario).stem, "env": sc_obj.env,
                                  "profile": sc_obj.profile if sc_obj.env == "home" else None,
                                  "network": str(sc_obj.network) if sc_obj.network else None,
                                  "retriever": sc_obj.retriever, "steps": sc_obj.steps},
                   schedule_specs={s: sc_obj.schedules[s].describe() for s in schedules},
                   fleets=fleets,
                   provenance=provenance(command, started))
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, sort_keys=True) + "\n")
    tables = [render_table(summary, sc) for sc in scales]
    if fleets:
        tables += [render_fleet_table(summary, sc) for sc in scales]
    atomic_write_text(out / "table.md", "\n\n".join(tables) + "\n")
    if not finished:
        print("interrupted: plots and report.html skipped (--resume finishes the sweep and makes them)",
              file=sys.stderr)
        return summary
    try:
        plots(summary, rows, out, scenario)
    except ImportError:
        print("matplotlib is not installed: no PNGs (pip install matplotlib)", file=sys.stderr)
    from exrap_drive.experiments.report import write_report

    write_report(out, summary, rows, gifs=gifs and finished, quiet=quiet)  # interrupted: no films, be quick
    return summary
