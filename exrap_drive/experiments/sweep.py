"""`exrap-drive compare`: agents x schedules x scales x seeds, one episode per task.

A local process pool by default (libsumo holds one simulation per process); Dask distributed
for clusters (`pip install "exrap-drive[dask]"`), giving the same rows. Rows are appended to
`results.csv` as episodes finish, so `--resume` skips what is done and an interrupted sweep
loses nothing that finished.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import re
import signal
import sys
import threading
import time
from collections.abc import Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from exrap_drive import interrupts
from exrap_drive.errors import InputError, OutputError
from exrap_drive.experiments.stats import (
    FEW_SEEDS,
    SR_INTERVAL,
    interval95,
    separated,
    sr_interval95,
)
from exrap_drive.reasoners import redact_lm
from exrap_drive.safeio import atomic_write_bytes, atomic_write_text, failed, open_append, real_folder

COLUMNS = ["agent", "schedule", "scale", "seed", "sr", "ps", "ps_censored", "ps_sim_s", "instances",
           "completed", "sim_s", "wall_s", "places_visited", "skills_off_table", "teleports", "mcap", "status",
           "error"]
BOUNDS = ("oracle", "random")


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


_CONTEXTS: dict[tuple[str, int], Any] = {}

# Worker state. A worker stops when told (SIGINT or SIGTERM: the running episode is cut, its
# log finished, its row returned as "interrupted") and dies with its parent (PR_SET_PDEATHSIG
# on Linux, and a watchdog thread everywhere): a killed sweep leaves no worker behind.
_PARENT_PID: int | None = None
_BUSY = False
_STOP = False
PR_SET_PDEATHSIG = 1


def _worker_signal(signum, frame):  # noqa: ARG001
    global _STOP
    first = not _STOP
    _STOP = True
    if _PARENT_PID is not None and os.getppid() != _PARENT_PID and not _BUSY:
        os._exit(1)
    if _BUSY and first:
        interrupts.interrupt()  # now, or once the log write under way has ended


def _watch_parent(parent: int) -> None:
    while True:
        time.sleep(0.5)
        if os.getppid() != parent:
            with contextlib.suppress(OSError):
                os.kill(os.getpid(), signal.SIGTERM)  # cut the episode, finish its log
            time.sleep(3.0)
            os._exit(1)


def worker_init(parent: int) -> None:
    """Runs first in every worker process."""
    global _PARENT_PID, _STOP, _BUSY
    _PARENT_PID, _STOP, _BUSY = parent, False, False
    interrupts.reset()
    signal.signal(signal.SIGINT, _worker_signal)
    signal.signal(signal.SIGTERM, _worker_signal)
    if sys.platform.startswith("linux"):
        with contextlib.suppress(Exception):
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the line above
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True, name="exrap-watch-parent").start()


def run_job(job: Job) -> dict[str, Any]:
    """One episode in a worker process; the shared parts are built once per process."""
    global _BUSY
    t0 = time.perf_counter()
    row = {"agent": job.label, "schedule": job.schedule, "scale": job.scale, "seed": job.seed}
    if _STOP:
        row.update(status="interrupted", error="not started: the sweep was interrupted", wall_s=0.0)
        return row
    _BUSY = True
    try:
        _run(job, row)
    except KeyboardInterrupt:
        row.update(status="interrupted", error="interrupted (its log is finished)")
    finally:
        _BUSY = False
    row["wall_s"] = round(time.perf_counter() - t0, 3)
    if _PARENT_PID is not None and os.getppid() != _PARENT_PID:
        os._exit(1)  # the parent is gone: nobody reads the row
    return row


def _run(job: Job, row: dict) -> None:
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario

    try:
        key = (job.scenario, job.scale, job.lm)
        rc = _CONTEXTS.get(key)
        if rc is None:
            sc = replace(load_scenario(job.scenario), scale=job.scale)
            rc = _CONTEXTS[key] = prepare(sc, "exrap", job.schedule, job.lm, job.use_cache)
        mcap = Path(job.out) / "logs" / log_name(job)
        row["mcap"] = str(mcap)
        ep = run_episode(rc, job.agent, job.schedule, job.seed, mcap, steps=job.steps, progress=_check_stop)
        row.update({k: ep.get(k) for k in ("sr", "ps", "ps_censored", "ps_sim_s", "instances", "completed",
                                           "sim_s", "places_visited", "skills_off_table", "teleports", "mcap")},
                   status="ok", error="")
    except Exception as exc:  # noqa: BLE001 (a failed episode is recorded, the sweep goes on)
        from exrap_drive.reasoners import redact_lm

        text = f"{type(exc).__name__}: {exc}"
        if "@" in job.lm:
            text = text.replace(job.lm, redact_lm(job.lm))
        row.update(status="failed", error=text[:500])


def _check_stop(t: int, steps: int) -> None:  # noqa: ARG001
    """After each step: a stop asked for (a signal, or `_ask_stop` from a Dask client) cuts the
    episode here; its log is finished on the way out."""
    if _STOP:
        raise KeyboardInterrupt


def _ask_stop() -> None:
    """Run on every Dask worker at an interrupt (its tasks run in threads signals cannot reach)."""
    global _STOP
    _STOP = True


def log_name(job: Job) -> str:
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", job.label)
    return f"{safe}-{job.schedule}-scale{job.scale}-seed{job.seed}.mcap"


_STATUSES = ("ok", "failed", "interrupted")
_INT = re.compile(r"[0-9]{1,10}")
MAX_ROWS = 200_000  # far more than a sweep writes (15 agents x 3 schedules x 3 scales x 1,000 seeds)
MAX_RESULTS_BYTES = 256 << 20
# Columns read as numbers, and the values a sweep can write into them.
NUMERIC_COLUMNS = {"sr": (0.0, 1.0), "ps": (0.0, 1e9), "ps_censored": (0.0, 1e9), "ps_sim_s": (0.0, 1e12),
                   "instances": (0.0, 1e9), "completed": (0.0, 1e9)}


def read_results(path: Path) -> list[dict]:
    """The rows of an earlier sweep's results.csv, checked (InputError names the file)."""
    if not path.is_file():
        if path.is_symlink() or path.exists():
            raise InputError(f"{path} is not a regular file")
        return []
    if path.stat().st_size > MAX_RESULTS_BYTES:
        raise InputError(f"{path}: {path.stat().st_size >> 20} MiB, larger than a results table grows"
                         f" ({MAX_RESULTS_BYTES >> 20} MiB); move it away or use --force")
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            rows = list(reader)
            header = reader.fieldnames or []
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a results table (not UTF-8 text); move it away or use --force") from None
    except (csv.Error, OSError) as exc:
        raise InputError(f"{path}: unreadable results table: {exc}; move it away or use --force") from None
    need = {"agent", "schedule", "scale", "seed", "status"} | set(NUMERIC_COLUMNS)
    if rows and not need <= set(header):
        raise InputError(f"{path}: not a results table of exrap-drive (columns {sorted(need - set(header))}"
                         " missing); move it away or use --force")
    if len(rows) > MAX_ROWS:
        raise InputError(f"{path}: {len(rows)} rows, more than a sweep writes ({MAX_ROWS}); move it away or use --force")
    for i, r in enumerate(rows, start=2):
        try:
            if not (_INT.fullmatch(r["scale"] or "") and _INT.fullmatch(r["seed"] or "")):
                raise ValueError
            if r["status"] not in _STATUSES or not r["agent"] or not r["schedule"]:
                raise ValueError
        except (TypeError, ValueError):
            raise InputError(f"{path}: line {i} is not a valid row (agent, schedule, integer scale and seed,"
                             f" status one of {', '.join(_STATUSES)}); move it away or use --force") from None
        for col, (lo, hi) in NUMERIC_COLUMNS.items():
            v = r.get(col)
            if v in (None, "", "None"):
                continue
            try:
                x = float(v)
            except ValueError:
                x = math.nan
            if not (math.isfinite(x) and lo <= x <= hi):
                raise InputError(f"{path}: line {i}, column {col!r}: {v[:40]!r} is not a number in [{lo:g}, {hi:g}];"
                                 " move the file away or use --force")
    return rows


def _num(v):
    if v in (None, "", "None"):
        return None
    try:
        return float(v)
    except ValueError:
        return v


class _Lines:
    """stderr for tqdm when it is a log file, not a terminal: one plain line per refresh."""

    last = ""

    def write(self, text: str) -> None:
        text = text.replace("\r", "").strip()
        if text and text != self.last:
            self.last = text
            sys.stderr.write(text + "\n")

    def flush(self) -> None:
        sys.stderr.flush()


STOP_WAIT_S = 2.0  # after Ctrl-C: how long running episodes get to finish their logs


def _interrupted_row(job: Job, why: str) -> dict:
    return {"agent": job.label, "schedule": job.schedule, "scale": job.scale, "seed": job.seed,
            "status": "interrupted", "error": why}


def _progress(total: int, done: int, quiet: bool):
    """tqdm's bar on stderr with elapsed time and ETA (on a log, a line every 10%)."""
    from tqdm import tqdm

    tty = sys.stderr.isatty()
    return tqdm(total=total, initial=done, disable=quiet, unit="episode", file=sys.stderr if tty else _Lines(),
                dynamic_ncols=tty, mininterval=0.5 if tty else 0.0,
                miniters=None if tty else max(1, total // 10), smoothing=0.1,
                bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} episodes [{elapsed} elapsed, eta {remaining}]"
                if tty else "{n_fmt}/{total_fmt} episodes, {elapsed} elapsed, eta {remaining}")


def _execute(jobs: list[Job], n_jobs: int, executor: str, scheduler: str | None, on_row) -> bool:
    """Run the jobs; every finished episode goes to `on_row` as it finishes. Returns False if
    interrupted: queuing stops at once, running episodes are cut (their logs finished) and
    recorded, and it returns within about STOP_WAIT_S."""
    if executor == "dask":
        return _execute_dask(jobs, n_jobs, scheduler, on_row)
    return _execute_local(jobs, n_jobs, on_row)


def _execute_local(jobs: list[Job], n_jobs: int, on_row) -> bool:
    from concurrent.futures.process import BrokenProcessPool

    queue = list(reversed(jobs))
    running: dict = {}
    pool = ProcessPoolExecutor(max_workers=n_jobs, initializer=worker_init, initargs=(os.getpid(),))

    def submit() -> None:
        # Only as many tasks as workers: nothing waits in a queue that an interrupt cannot empty.
        nonlocal pool
        while queue and len(running) < n_jobs:
            job = queue.pop()
            try:
                running[pool.submit(run_job, job)] = job
            except BrokenProcessPool:
                pool = ProcessPoolExecutor(max_workers=n_jobs, initializer=worker_init, initargs=(os.getpid(),))
                running[pool.submit(run_job, job)] = job

    def collect(fut) -> None:
        # Taken off `running` and written down as one step: a Ctrl-C in between would lose the
        # row of an episode whose log is on disk (it waits for the row to be written).
        with interrupts.shielded():
            job = running.pop(fut)
            try:
                on_row(fut.result())
            except BrokenProcessPool as exc:
                on_row({**_interrupted_row(job, ""), "status": "failed",
                        "error": f"the worker process died: {exc}"[:500]})

    def stop_workers() -> None:
        for p in list(getattr(pool, "_processes", {}).values()):
            with contextlib.suppress(Exception):
                p.kill()
        pool.shutdown(wait=False, cancel_futures=True)

    try:
        submit()
        while running:
            done, _ = wait(list(running), return_when=FIRST_COMPLETED)
            for fut in done:
                collect(fut)
            submit()
        pool.shutdown(wait=True)
        return True
    except KeyboardInterrupt:
        queue.clear()
        for fut in running:
            fut.cancel()
        for p in list(getattr(pool, "_processes", {}).values()):
            # a signal sent to this process alone reaches the workers too
            with contextlib.suppress(OSError):
                os.kill(p.pid, signal.SIGINT)
        deadline = time.monotonic() + STOP_WAIT_S
        with contextlib.suppress(KeyboardInterrupt):
            while running and time.monotonic() < deadline:
                done, _ = wait(list(running), timeout=max(0.0, deadline - time.monotonic()),
                               return_when=FIRST_COMPLETED)
                for fut in done:
                    if fut.cancelled():
                        running.pop(fut)
                    else:
                        collect(fut)
        stop_workers()
        return False
    except BaseException:  # a results file that cannot be written: no worker may outlive this
        stop_workers()
        raise


def _execute_dask(jobs: list[Job], n_jobs: int, scheduler: str | None, on_row) -> bool:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as exc:
        raise InputError("--executor dask needs Dask distributed: pip install 'exrap-drive[dask]'") from exc
    cluster = None
    if not scheduler:
        # The cluster's processes ignore Ctrl-C (they inherit the ignored SIGINT): this process
        # stops them in order, so that their episodes' logs are finished and recorded.
        old = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            cluster = LocalCluster(n_workers=n_jobs, threads_per_worker=1, processes=True)
        finally:
            signal.signal(signal.SIGINT, old)
    client = Client(scheduler or cluster)
    futures = client.map(run_job, jobs, pure=False)
    seen: set = set()
    try:
        for fut in as_completed(futures):
            with interrupts.shielded():  # fetched, marked and written down as one step (see collect)
                row = fut.result()
                seen.add(fut.key)
                on_row(row)
        return True
    except KeyboardInterrupt:
        with contextlib.suppress(Exception, KeyboardInterrupt):
            client.run(_ask_stop)  # running episodes stop after their step; queued ones do not start
            left = [f for f in futures if f.key not in seen]
            for fut in as_completed(left, timeout=STOP_WAIT_S / 2):
                seen.add(fut.key)
                with contextlib.suppress(Exception):
                    on_row(fut.result(timeout=0.5))
        with contextlib.suppress(Exception, KeyboardInterrupt):
            client.cancel([f for f in futures if f.key not in seen])
        if cluster is not None:  # what is recorded is recorded: the local workers go at once
            import multiprocessing

            for proc in multiprocessing.active_children():
                with contextlib.suppress(Exception):
                    proc.kill()
        return False
    finally:
        with contextlib.suppress(Exception, KeyboardInterrupt):
            client.close(timeout=2)
        if cluster is not None:
            with contextlib.suppress(Exception, KeyboardInterrupt):
                cluster.close(timeout=2)


def compare(scenario: str, agents: list[str], schedules: list[str], scales: list[int], seeds: int | list[int],
            out: Path, n_jobs: int = 1, executor: str = "local", scheduler: str | None = None,
            resume: bool = False, quiet: bool = False, lms: list[str] | None = None,
            use_cache: bool = True, steps: int | None = None, command: str | None = None,
            gifs: bool = True) -> dict[str, Any]:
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
    jobs = [Job(str(Path(scenario).resolve()), a, sch, sc, s, str(out.resolve()), lm, use_cache, steps)
            for sc in scales for sch in schedules for lm in lms for a in agents for s in seeds]
    labels = list(dict.fromkeys(j.label for j in jobs))
    todo = [j for j in jobs if j.key not in done]
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    w.writeheader()
    for r in rows:  # rewrite the finished rows, then append
        w.writerow({k: r.get(k, "") for k in COLUMNS})
    atomic_write_text(results, buf.getvalue())
    progress = _progress(len(jobs), len(jobs) - len(todo), quiet)
    fh = open_append(results)
    writer = csv.DictWriter(fh, fieldnames=COLUMNS)

    def on_row(row: dict) -> None:
        try:
            writer.writerow({k: row.get(k, "") for k in COLUMNS})
            fh.flush()
        except OSError as exc:
            raise failed(results, exc) from None
        rows.append({k: str(row.get(k, "")) for k in COLUMNS})
        if row["status"] == "failed" and str(row.get("error", "")).startswith("OutputError: "):
            # A log that cannot be written (a full disk): every other episode would fail alike.
            raise OutputError(f"{row['error'][len('OutputError: '):]}; the sweep stopped ({results} holds"
                              " the finished episodes; --resume goes on from there)")
        if row["status"] == "failed":
            progress.write(f"{row['agent']} {row['schedule']} scale {row['scale']} seed {row['seed']} failed: "
                           f"{row['error']}", file=sys.stderr)
        progress.update()

    t0 = time.perf_counter()
    try:
        finished = _execute(todo, n_jobs, executor, scheduler, on_row)
    finally:
        with contextlib.suppress(OSError):
            fh.close()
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
                   provenance=provenance(command, started))
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, sort_keys=True) + "\n")
    tables = [render_table(summary, sc) for sc in scales]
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


def provenance(command: str | None, started: float | None = None) -> dict[str, Any]:
    """Who made the results, where and when: the command, the machine, the date, the version."""
    import datetime
    import os
    import platform

    import exrap_drive

    mem = None
    try:
        with open("/proc/meminfo") as fh:
            kb = int(next(line for line in fh if line.startswith("MemTotal")).split()[1])
            mem = round(kb / 2**20, 1)
    except (OSError, StopIteration, ValueError):
        pass
    commit = None
    try:
        import subprocess

        root = Path(exrap_drive.__file__).resolve().parents[1]
        got = subprocess.run(["git", "-C", str(root), "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, timeout=5)
        commit = got.stdout.strip() or None if got.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        pass
    when = datetime.datetime.fromtimestamp(started or time.time()).astimezone()
    return {"command": command, "date": when.isoformat(timespec="seconds"),
            "version": exrap_drive.__version__, "commit": commit,
            "machine": {"host": platform.node(), "platform": platform.platform(), "cpus": os.cpu_count(),
                        "memory_gib": mem, "python": platform.python_version(),
                        "processor": platform.processor() or platform.machine()}}


def summarize(rows: Iterable[dict], agents, schedules, scales) -> dict[str, Any]:
    """Cells per agent, schedule and scale: means over seeds, 95% intervals (half-width `*_ci95`
    and ends `*_ci95_lo` / `*_ci95_hi`; SR's as fractions in [0, 1], see `stats`), and the
    paired differences against exrap over the seeds both ran (`*_diff_vs_exrap` = agent - exrap)."""
    ok = [r for r in rows if r["status"] == "ok"]
    by: dict[tuple, dict[int, dict]] = {}
    for r in ok:
        by.setdefault((r["agent"], r["schedule"], int(r["scale"])), {})[int(r["seed"])] = r
    cells = []
    for sc in scales:
        for sch in schedules:
            base = by.get(("exrap", sch, sc), {})
            for a in agents:
                eps = by.get((a, sch, sc), {})
                if not eps:
                    continue
                cell = {"agent": a, "schedule": sch, "scale": sc, "n": len(eps), "seeds": sorted(eps)}
                m, half, lo, hi = sr_interval95([_num(e["sr"]) for e in eps.values()],
                                                [_num(e.get("completed")) for e in eps.values()],
                                                [_num(e.get("instances")) for e in eps.values()])
                cell.update(sr_mean=m, sr_ci95=half, sr_ci95_lo=lo, sr_ci95_hi=hi)
                for k in ("ps", "ps_censored", "ps_sim_s"):
                    m, half, lo, hi = interval95([_num(e[k]) for e in eps.values()], lo=0.0)
                    cell.update({f"{k}_mean": m, f"{k}_ci95": half, f"{k}_ci95_lo": lo, f"{k}_ci95_hi": hi})
                m, half, lo, hi = interval95([_num(e.get("places_visited")) for e in eps.values()], lo=0.0)
                cell.update(places_visited_mean=m, places_visited_ci95=half)
                for k in ("skills_off_table", "teleports"):  # drive: summed over the cell's episodes
                    vals = [_num(e.get(k)) for e in eps.values()]
                    if any(v is not None for v in vals):
                        cell[k] = int(sum(v or 0 for v in vals))
                if a != "exrap" and base:
                    common = sorted(set(eps) & set(base))
                    for k, bound in (("sr", 1.0), ("ps_censored", None)):
                        diffs = [(_num(eps[s][k]) or 0.0) - (_num(base[s][k]) or 0.0) for s in common]
                        m, half, lo, hi = interval95(diffs, -bound if bound else None, bound)
                        cell.update({f"{k}_diff_vs_exrap": m, f"{k}_diff_ci95": half,
                                     f"{k}_diff_ci95_lo": lo, f"{k}_diff_ci95_hi": hi,
                                     f"{k}_diff_n": len(common)})
                cells.append(cell)
    return {"cells": cells, "agents": agents, "schedules": schedules, "scales": scales,
            "sr_interval": SR_INTERVAL, "ps_interval": "Student-t over seeds, low end clipped at 0"}


def _fmt(m, lo, hi, pct=False):
    """`mean [lo, hi]`; SR in % (its ends in points of %), PS in skill steps."""
    if m is None:
        return "n/a"
    if pct:
        s = f"{100 * m:.1f}%"
        return s if lo is None else f"{s} [{100 * lo:.1f}, {100 * hi:.1f}]"
    return f"{m:.2f}" if lo is None else f"{m:.2f} [{lo:.2f}, {hi:.2f}]"


def _best(cands: list[dict], key: str, higher: bool) -> dict | None:
    """The cell to bold in a column: the best mean; with fewer than FEW_SEEDS seeds, only if its
    interval separates from every other candidate's (else None)."""
    cands = [c for c in cands if c[f"{key}_mean"] is not None]
    if not cands:
        return None
    best = (max if higher else min)(cands, key=lambda c: c[f"{key}_mean"])
    if min(c["n"] for c in cands) >= FEW_SEEDS:
        return best
    iv = lambda c: (c[f"{key}_ci95_lo"], c[f"{key}_ci95_hi"])  # noqa: E731
    others = [c for c in cands if c is not best]
    return best if others and all(separated(iv(best), iv(c)) for c in others) else None


def table_caption(summary: dict, scale: int) -> list[str]:
    cells = [c for c in summary["cells"] if c["scale"] == scale]
    n = max((c["n"] for c in cells), default=0)
    lines = [f"Scale {scale}: mean [95% interval] over {n} seed{'s' if n != 1 else ''}; SR in % "
             f"({summary.get('sr_interval', SR_INTERVAL)}), PS in skill steps (Student-t over seeds); "
             "best non-bound in bold"]
    if cells and min(c["n"] for c in cells) < FEW_SEEDS:
        lines.append(f"With fewer than {FEW_SEEDS} seeds the intervals are wide: a cell is bold only "
                     "when its interval separates from every other non-bound agent's.")
    return lines


def render_table(summary: dict, scale: int) -> str:
    """Rows: agents; per schedule SR and PS as `mean [lo, hi]`. The best non-bound value of each
    column in bold (with fewer than 5 seeds only where intervals separate)."""
    cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == scale}
    schedules, agents = summary["schedules"], summary["agents"]
    n_max = max((c["n"] for c in cells.values()), default=0)
    best = {}
    for sch in schedules:
        cand = [cells[(a, sch)] for a in agents if (a, sch) in cells and a not in BOUNDS]
        best[sch] = (_best(cand, "sr", True), _best(cand, "ps", False))
    head = "| Agent | " + " | ".join(f"{s} SR (↑) | {s} PS (↓)" for s in schedules) + " |"
    lines = [*table_caption(summary, scale), "", head, "|" + "---|" * (1 + 2 * len(schedules))]
    for a in agents:
        row = [a + (" (bound)" if a in BOUNDS else "")]
        for sch in schedules:
            c = cells.get((a, sch))
            if c is None:
                row += ["", ""]
                continue
            sr = _fmt(c["sr_mean"], c["sr_ci95_lo"], c["sr_ci95_hi"], True)
            ps = _fmt(c["ps_mean"], c["ps_ci95_lo"], c["ps_ci95_hi"])
            if c is best[sch][0]:
                sr = f"**{sr}**"
            if c is best[sch][1]:
                ps = f"**{ps}**"
            if c["n"] != n_max:
                sr += f" (n={c['n']})"
            row += [sr, ps]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def paired_differences(summary: dict) -> list[str]:
    """The paired differences against exrap, readable: "exrap - saycan at high: +12.3 points
    [4.1, 20.5] (2 seeds)" (SR, exrap minus the other agent, in points of %)."""
    out = []
    multi_scale = len(summary["scales"]) > 1
    for c in summary["cells"]:
        m = c.get("sr_diff_vs_exrap")
        if m is None:
            continue
        where = c["schedule"] + (f", scale {c['scale']}" if multi_scale else "")
        lo, hi = c.get("sr_diff_ci95_lo"), c.get("sr_diff_ci95_hi")
        pts = lambda x: round(-100 * x, 1) + 0.0  # noqa: E731 (exrap minus the agent; no "-0.0")
        iv = "" if lo is None else f" [{pts(hi):.1f}, {pts(lo):.1f}]"
        n = c.get("sr_diff_n", c["n"])
        verdict = ""
        if lo is not None:
            verdict = ("; excludes 0: exrap better" if hi < 0 else "; excludes 0: exrap worse" if lo > 0
                       else "; includes 0")
        out.append(f"exrap - {c['agent']} at {where}: {pts(m):+.1f} points{iv} "
                   f"({n} paired seed{'s' if n != 1 else ''}{verdict})")
    return out


def _schedule_label(name: str, spec: dict | None) -> str:
    if not spec:
        return name
    if spec.get("period"):
        return f"{name}\n(every {spec['period']})"
    return f"{name}\n(p={spec['rate']:g}/step)"


def _seed_text(seeds: list[int]) -> str:
    seeds = sorted(set(seeds))
    if not seeds:
        return "no seeds"
    if seeds == list(range(seeds[0], seeds[-1] + 1)) and len(seeds) > 2:
        return f"seeds {seeds[0]}-{seeds[-1]}"
    return "seed" + ("s " if len(seeds) > 1 else " ") + ", ".join(map(str, seeds))


def _title_name(summary: dict) -> str:
    info = summary.get("scenario_info") or {}
    name = info.get("name") or Path(summary.get("scenario", "")).stem or "compare"
    env = info.get("env")
    return f"{name} ({env})" if env and env != name else name


def plots(summary: dict, rows: list[dict], out: Path, scenario: str) -> list[Path]:
    """sr_ps_scale<S>.png per scale (SR in % and PS, mean with 95% interval bars, one legend)
    and exploration.png. Returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    schedules, agents = summary["schedules"], summary["agents"]
    specs = summary.get("schedule_specs") or {}
    cmap = plt.get_cmap("tab20" if len(agents) > 10 else "tab10")
    colours = {a: cmap(i % cmap.N) for i, a in enumerate(agents)}
    written = []
    for sc in summary["scales"]:
        cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == sc}
        ns = sorted({c["n"] for c in cells.values()})
        n_text = f"{ns[-1]} seeds" if len(ns) == 1 else f"{ns[0]}-{ns[-1]} seeds"
        fig, axes = plt.subplots(1, 2, figsize=(12.5, 4.8), layout="constrained")
        width = min(0.7, 0.09 * len(agents))
        handles = []
        for i, a in enumerate(agents):
            dx = (i - (len(agents) - 1) / 2) * (width / max(len(agents) - 1, 1))
            bound = a in BOUNDS
            for ax, key, k in ((axes[0], "sr", 100.0), (axes[1], "ps", 1.0)):
                xs, ys, lo, hi = [], [], [], []
                for j, s in enumerate(schedules):
                    c = cells.get((a, s))
                    if c is None or c[f"{key}_mean"] is None:
                        continue
                    m = c[f"{key}_mean"] * k
                    xs.append(j + dx)
                    ys.append(m)
                    lo.append(m - (c[f"{key}_ci95_lo"] * k if c[f"{key}_ci95_lo"] is not None else m))
                    hi.append((c[f"{key}_ci95_hi"] * k if c[f"{key}_ci95_hi"] is not None else m) - m)
                if not xs:
                    continue
                h = ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", ms=5 if a == "exrap" else 4, capsize=3,
                                color=colours[a], linewidth=2.6 if a == "exrap" else 1.2,
                                linestyle="--" if bound else "-", elinewidth=1.0, alpha=0.95, label=a)
                if ax is axes[0]:
                    handles.append(h)
        axes[0].set_ylabel("SR [% of task instances completed]  (higher is better)")
        axes[0].set_ylim(-2, 102)
        axes[1].set_ylabel("PS [skill steps from onset to completion]  (lower is better)")
        # A bound's huge PS interval (random: two completions) must not squash the others.
        ps = [c for c in cells.values() if c["ps_mean"] is not None]
        top = max([c["ps_mean"] for c in ps] + [c["ps_ci95_hi"] for c in ps
                                                if c["ps_ci95_hi"] is not None and c["agent"] not in BOUNDS],
                  default=1.0) * 1.12
        axes[1].set_ylim(0, top)
        cut = sorted({c["agent"] for c in ps if (c["ps_ci95_hi"] or 0) > top})
        if cut:
            axes[1].text(0.99, 0.98, "interval runs past the top: " + ", ".join(cut), transform=axes[1].transAxes,
                         ha="right", va="top", fontsize=8, color="#555555")
        for ax, title in zip(axes, ("success rate (SR)", "pending steps (PS)")):
            ax.set_xticks(range(len(schedules)), [_schedule_label(s, specs.get(s)) for s in schedules])
            ax.set_xlim(-0.6, len(schedules) - 0.4)
            ax.set_xlabel("non-stationarity schedule (a condition toggled every N skill steps)")
            ax.set_title(title)
            ax.grid(alpha=0.3)
        fig.legend(handles=handles, labels=[h.get_label() for h in handles], loc="outside right center",
                   title="agent (dashed: bound)", fontsize=9, title_fontsize=9, frameon=False)
        fig.suptitle(f"{_title_name(summary)}: scale {sc} (active instructions), {n_text} per point; "
                     "mean and 95% interval (SR: t over seeds clipped to [0, 100] %, at least Wilson)",
                     fontsize=10.5)
        path = out / f"sr_ps_scale{sc}.png"
        _save(fig, path)
        plt.close(fig)
        written.append(path)
    got = heatmaps(rows, out, agents, scenario, summary)
    return written + ([got] if got else [])


def _save(fig, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    atomic_write_bytes(path, buf.getvalue())


def _visits(path: str) -> tuple[str, dict[str, int]]:
    from collections import Counter

    from exrap_drive.recording import topics
    from exrap_drive.recording.reader import read_messages

    counts: Counter[str] = Counter()
    kind = "home"
    for m in read_messages(path, {topics.TRUTH}):
        st = m.json()["state"]
        if "edge" in st:
            kind = "drive"
            counts[st["edge"]] += 1
        else:
            counts[st["agent_room"]] += 1
    return kind, counts


def _streets(shapes: dict[str, list[tuple[float, float]]]) -> dict[str, str]:
    """Each edge -> the id standing for its street (an edge and its reverse are drawn as one)."""
    import math as _m

    rep: dict[str, str] = {}
    ends = {e: (pts[0], pts[-1]) for e, pts in shapes.items()}
    for e in sorted(shapes):
        if e in rep:
            continue
        rep[e] = e
        s, t = ends[e]
        for f in sorted(shapes):
            if f not in rep and _m.dist(ends[f][0], t) < 12 and _m.dist(ends[f][1], s) < 12:
                rep[f] = e
                break
    return rep


def _network_folder(scenario: str, summary: dict | None) -> Path:
    info = (summary or {}).get("scenario_info") or {}
    if info.get("network"):
        return Path(info["network"])
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(scenario)
    return Path(sc.network or Path(__file__).resolve().parents[2] / "networks" / "grid5x5")


def heatmaps(rows: list[dict], out: Path, agents: list[str], scenario: str,
             summary: dict | None = None) -> Path | None:
    """exploration.png from the logs: drive, the share of each agent's skill steps on each street
    (an edge and its reverse together); home, the share of steps per room. One colour scale for
    all agents, with its bar; the title says which episodes are pooled."""
    import matplotlib

    matplotlib.use("Agg")
    from collections import Counter

    import matplotlib.pyplot as plt
    import numpy as np

    per_agent: dict[str, Counter] = {a: Counter() for a in agents}
    pooled: dict[str, list[dict]] = {a: [] for a in agents}
    kind = "home"
    for r in rows:
        if r["status"] == "ok" and r.get("mcap") and Path(r["mcap"]).is_file() and r["agent"] in per_agent:
            kind, c = _visits(r["mcap"])
            per_agent[r["agent"]].update(c)
            pooled[r["agent"]].append(r)
    agents = [a for a in agents if per_agent[a]]
    if not agents:
        return None
    eps = [r for a in agents for r in pooled[a]]
    n_per = sorted({len(pooled[a]) for a in agents})
    what = (f"pooled per agent over schedules {', '.join(dict.fromkeys(r['schedule'] for r in eps))}; "
            f"scale {', '.join(dict.fromkeys(str(r['scale']) for r in eps))}; "
            f"{_seed_text([int(r['seed']) for r in eps])} "
            f"({n_per[-1] if len(n_per) == 1 else f'{n_per[0]}-{n_per[-1]}'} episodes per agent)")
    if kind == "drive":
        net = None
        try:
            from exrap_drive.envs.sumo.network import load_network

            net = load_network(_network_folder(scenario, summary))
        except Exception:  # noqa: BLE001 (no network folder here: no map)
            return None
        street = _streets(net.shapes)
        shares = {}
        for a in agents:
            total = sum(per_agent[a].values())
            sh: Counter[str] = Counter()
            for e, v in per_agent[a].items():
                sh[street.get(e, e)] += v / total
            shares[a] = sh
        top = max(max(sh.values()) for sh in shares.values())
        norm = matplotlib.colors.Normalize(0, 100 * top)
        cmap = plt.get_cmap("inferno_r")
        n = len(agents)
        cols = min(4, n)
        rws = (n + cols - 1) // cols
        fig, axes = plt.subplots(rws, cols, figsize=(3.6 * cols + 1.2, 3.6 * rws + 0.9), squeeze=False,
                                 layout="constrained")
        xs_all = [x for pts in net.shapes.values() for x, _ in pts]
        ys_all = [y for pts in net.shapes.values() for _, y in pts]
        pad = 0.08 * max(max(xs_all) - min(xs_all), max(ys_all) - min(ys_all))
        for ax, a in zip(axes.flat, agents):
            sh = shares[a]
            for e, pts in net.shapes.items():
                if street[e] != e:
                    continue
                v = sh.get(e, 0.0)
                xs, ys = zip(*pts)
                ax.plot(xs, ys, color=cmap(norm(100 * v)) if v else (0.85, 0.85, 0.85),
                        linewidth=1.2 + 4.5 * v / top, solid_capstyle="round", zorder=2)
            for b in net.buildings.values():
                ax.scatter([b.xy[0]], [b.xy[1]], color=[tuple(v / 255 for v in b.colour)], marker="s", s=46,
                           edgecolors="k", linewidths=0.8, zorder=3)
                ax.annotate(b.name, b.xy, xytext=(4, 4), textcoords="offset points", fontsize=7, zorder=4,
                            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75})
            ax.set_title(f"{a} ({len(pooled[a])} episodes)", fontsize=9)
            ax.set_xlim(min(xs_all) - pad, max(xs_all) + pad)
            ax.set_ylim(min(ys_all) - pad, max(ys_all) + pad)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=axes, shrink=0.8,
                     label="share of the agent's skill steps on the street [%] (grey: never)")
        fig.suptitle(f"{_title_name(summary or {})}: where each agent drove (squares: buildings)\n{what}",
                     fontsize=10)
    else:
        rooms = sorted({r for a in agents for r in per_agent[a]})
        grid = np.array([[100 * per_agent[a].get(r, 0) / max(sum(per_agent[a].values()), 1) for r in rooms]
                         for a in agents])
        fig, ax = plt.subplots(figsize=(1.15 * len(rooms) + 4.2, 0.42 * len(agents) + 2.6), layout="constrained")
        im = ax.imshow(grid, cmap="inferno_r", aspect="auto", vmin=0)
        for i in range(len(agents)):
            for j in range(len(rooms)):
                v = grid[i, j]
                ax.text(j, i, f"{v:.0f}", ha="center", va="center", fontsize=8,
                        color="white" if v > 0.6 * grid.max() else "black")
        ax.set_xticks(range(len(rooms)), rooms, rotation=30, ha="right")
        ax.set_yticks(range(len(agents)), agents)
        ax.set_xlabel("room")
        ax.set_ylabel("agent")
        fig.colorbar(im, ax=ax, label="share of steps [%]")
        ax.set_title(f"{_title_name(summary or {})}: time spent per room\n{what}", fontsize=10)
    path = out / "exploration.png"
    _save(fig, path)
    plt.close(fig)
    return path
