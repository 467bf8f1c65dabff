"""Running a sweep's jobs: a local process pool by default (libsumo holds one simulation per
process), or Dask distributed for clusters (`pip install "exrap-drive[dask]"`), giving the same
rows. Every finished episode's row goes to a callback as it finishes; an interrupt cuts the
running episodes (their logs finished) and records them.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import replace
from pathlib import Path
from typing import Any

from exrap_drive import interrupts
from exrap_drive.errors import InputError
from exrap_drive.experiments.plan import Job, log_name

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
        key = (job.scenario, job.scale, job.lm, job.fleet)
        rc = _CONTEXTS.get(key)
        if rc is None:
            sc = replace(load_scenario(job.scenario), scale=job.scale)
            if job.fleet is not None:
                sc = replace(sc, fleet=job.fleet)
            rc = _CONTEXTS[key] = prepare(sc, "exrap", job.schedule, job.lm, job.use_cache)
        mcap = Path(job.out) / "logs" / log_name(job)
        row["mcap"] = str(mcap)
        ep = run_episode(rc, job.agent, job.schedule, job.seed, mcap, steps=job.steps, progress=_check_stop)
        row.update({k: ep.get(k) for k in ("sr", "ps", "ps_censored", "ps_sim_s", "instances", "completed",
                                           "sim_s", "places_visited", "skills_off_table", "teleports", "mcap",
                                           "fleet", "find_latency", "find_latency_censored", "idle_share")},
                   **vehicle_columns(ep), status="ok", error="")
    except Exception as exc:  # noqa: BLE001 (a failed episode is recorded, the sweep goes on)
        from exrap_drive.reasoners import redact_lm

        text = f"{type(exc).__name__}: {exc}"
        if "@" in job.lm:
            text = text.replace(job.lm, redact_lm(job.lm))
        row.update(status="failed", error=text[:500])


def vehicle_columns(ep: dict) -> dict[str, str]:
    """Per-vehicle figures as results.csv columns: one value per vehicle, `;` between."""
    vs = ep.get("vehicles") or []
    return {f"vehicle_{k}": ";".join("" if v.get(k) is None else f"{v[k]:g}" for v in vs)
            for k in ("completed", "skills", "distance_m")}


def _check_stop(t: int, steps: int) -> None:  # noqa: ARG001
    """After each step: a stop asked for (a signal, or `_ask_stop` from a Dask client) cuts the
    episode here; its log is finished on the way out."""
    if _STOP:
        raise KeyboardInterrupt


def _ask_stop() -> None:
    """Run on every Dask worker at an interrupt (its tasks run in threads signals cannot reach)."""
    global _STOP
    _STOP = True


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


def execute(jobs: list[Job], n_jobs: int, executor: str, scheduler: str | None, on_row) -> bool:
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
