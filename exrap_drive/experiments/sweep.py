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

from exrap_drive.errors import InputError, OutputError
from exrap_drive.experiments.stats import mean_ci95
from exrap_drive.safeio import atomic_write_bytes, atomic_write_text, failed, open_append, real_folder

COLUMNS = ["agent", "schedule", "scale", "seed", "sr", "ps", "ps_censored", "ps_sim_s", "instances",
           "completed", "sim_s", "wall_s", "mcap", "status", "error"]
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
        raise KeyboardInterrupt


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
                                           "sim_s", "mcap")}, status="ok", error="")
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


def read_results(path: Path) -> list[dict]:
    """The rows of an earlier sweep's results.csv, checked (InputError names the file)."""
    if not path.is_file():
        if path.is_symlink() or path.exists():
            raise InputError(f"{path} is not a regular file")
        return []
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            rows = list(reader)
            header = reader.fieldnames or []
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a results table (not UTF-8 text); move it away or use --force") from None
    except (csv.Error, OSError) as exc:
        raise InputError(f"{path}: unreadable results table: {exc}; move it away or use --force") from None
    need = {"agent", "schedule", "scale", "seed", "status"}
    if rows and not need <= set(header):
        raise InputError(f"{path}: not a results table of exrap-drive (columns {sorted(need - set(header))}"
                         " missing); move it away or use --force")
    for i, r in enumerate(rows, start=2):
        try:
            int(r["scale"]), int(r["seed"])
            if r["status"] not in _STATUSES or not r["agent"] or not r["schedule"]:
                raise ValueError
        except (TypeError, ValueError):
            raise InputError(f"{path}: line {i} is not a valid row (agent, schedule, integer scale and seed,"
                             f" status one of {', '.join(_STATUSES)}); move it away or use --force") from None
    return rows


def _num(v):
    if v in (None, "", "None"):
        return None
    try:
        return float(v)
    except ValueError:
        return v


class _Progress:
    def __init__(self, total: int, quiet: bool):
        self.total, self.done, self.t0, self.quiet = total, 0, time.perf_counter(), quiet
        self.tty = sys.stderr.isatty()
        self._shown = -1

    def tick(self, n: int = 1) -> None:
        self.done += n
        if self.quiet:
            return
        el = time.perf_counter() - self.t0
        eta = el / self.done * (self.total - self.done) if self.done else 0
        bar = "#" * int(30 * self.done / max(self.total, 1))
        line = f"[{bar:<30}] {self.done}/{self.total}  elapsed {el / 60:4.1f} min  eta {eta / 60:4.1f} min"
        if self.tty:
            sys.stderr.write("\r" + line + ("\n" if self.done == self.total else ""))
        elif 10 * self.done // max(self.total, 1) != self._shown:  # a line per 10% in logs
            self._shown = 10 * self.done // max(self.total, 1)
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


STOP_WAIT_S = 2.0  # after Ctrl-C: how long running episodes get to finish their logs


def _interrupted_row(job: Job, why: str) -> dict:
    return {"agent": job.label, "schedule": job.schedule, "scale": job.scale, "seed": job.seed,
            "status": "interrupted", "error": why}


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
            seen.add(fut.key)
            on_row(fut.result())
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


def compare(scenario: str, agents: list[str], schedules: list[str], scales: list[int], seeds: int,
            out: Path, n_jobs: int = 1, executor: str = "local", scheduler: str | None = None,
            resume: bool = False, quiet: bool = False, lms: list[str] | None = None,
            use_cache: bool = True, steps: int | None = None) -> dict[str, Any]:
    lms = lms or ["embedded"]
    out.mkdir(parents=True, exist_ok=True)
    real_folder(out / "logs")  # a link planted there is refused, not written through
    results = out / "results.csv"
    rows = read_results(results) if resume else []
    done = {(r["agent"], r["schedule"], int(r["scale"]), int(r["seed"])) for r in rows if r["status"] == "ok"}
    rows = [r for r in rows if r["status"] == "ok"]  # failed and interrupted ones are run again
    jobs = [Job(str(Path(scenario).resolve()), a, sch, sc, s, str(out.resolve()), lm, use_cache, steps)
            for sc in scales for sch in schedules for lm in lms for a in agents for s in range(seeds)]
    labels = list(dict.fromkeys(j.label for j in jobs))
    todo = [j for j in jobs if j.key not in done]
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    w.writeheader()
    for r in rows:  # rewrite the finished rows, then append
        w.writerow({k: r.get(k, "") for k in COLUMNS})
    atomic_write_text(results, buf.getvalue())
    progress = _Progress(len(jobs), quiet)
    if len(jobs) != len(todo):  # resumed: count what is already done
        progress.tick(len(jobs) - len(todo))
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
            print(f"\n{row['agent']} {row['schedule']} scale {row['scale']} seed {row['seed']} failed: "
                  f"{row['error']}", file=sys.stderr)
        progress.tick()

    t0 = time.perf_counter()
    try:
        finished = _execute(todo, n_jobs, executor, scheduler, on_row)
    finally:
        with contextlib.suppress(OSError):
            fh.close()
    summary = summarize(rows, labels, schedules, scales)
    summary.update(scenario=str(scenario), seeds=seeds, executor=executor, jobs=n_jobs,
                   failed=sum(r["status"] == "failed" for r in rows),
                   interrupted=not finished, wall_s=round(time.perf_counter() - t0, 1))
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, sort_keys=True) + "\n")
    tables = [render_table(summary, sc) for sc in scales]
    atomic_write_text(out / "table.md", "\n\n".join(tables) + "\n")
    if not finished:
        print("interrupted: plots skipped (--resume finishes the sweep and draws them)", file=sys.stderr)
        return summary
    try:
        plots(summary, rows, out, scenario)
    except ImportError:
        print("matplotlib is not installed: no PNGs (pip install matplotlib)", file=sys.stderr)
    return summary


def summarize(rows: Iterable[dict], agents, schedules, scales) -> dict[str, Any]:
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
                cell = {"agent": a, "schedule": sch, "scale": sc, "n": len(eps)}
                for k in ("sr", "ps", "ps_censored", "ps_sim_s"):
                    m, ci = mean_ci95([_num(e[k]) for e in eps.values()])
                    cell[f"{k}_mean"], cell[f"{k}_ci95"] = m, ci
                if a != "exrap" and base:
                    common = sorted(set(eps) & set(base))
                    for k in ("sr", "ps_censored"):
                        diffs = [(_num(eps[s][k]) or 0.0) - (_num(base[s][k]) or 0.0) for s in common]
                        m, ci = mean_ci95(diffs)
                        cell[f"{k}_diff_vs_exrap"], cell[f"{k}_diff_ci95"] = m, ci
                cells.append(cell)
    return {"cells": cells, "agents": agents, "schedules": schedules, "scales": scales}


def _fmt(m, ci, pct=False):
    if m is None:
        return "n/a"
    s = f"{100 * m:.1f}%" if pct else f"{m:.2f}"
    return s + ("" if ci is None else f" ± {100 * ci:.1f}" if pct else f" ± {ci:.2f}")


def render_table(summary: dict, scale: int) -> str:
    """Rows: agents; per schedule SR and PS. Best non-bound value of each column in bold."""
    cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == scale}
    schedules, agents = summary["schedules"], summary["agents"]
    best = {}
    for sch in schedules:
        cand = [cells[(a, sch)] for a in agents if (a, sch) in cells and a not in BOUNDS]
        srs = [c["sr_mean"] for c in cand if c["sr_mean"] is not None]
        pss = [c["ps_mean"] for c in cand if c["ps_mean"] is not None]
        best[sch] = (max(srs) if srs else None, min(pss) if pss else None)
    head = "| Agent | " + " | ".join(f"{s} SR (↑) | {s} PS (↓)" for s in schedules) + " |"
    lines = [f"Scale {scale} (mean ± 95% CI over seeds; best non-bound in bold)", "", head,
             "|" + "---|" * (1 + 2 * len(schedules))]
    for a in agents:
        row = [a + (" (bound)" if a in BOUNDS else "")]
        for sch in schedules:
            c = cells.get((a, sch))
            if c is None:
                row += ["", ""]
                continue
            sr = _fmt(c["sr_mean"], c["sr_ci95"], True)
            ps = _fmt(c["ps_mean"], c["ps_ci95"])
            if a not in BOUNDS and c["sr_mean"] is not None and c["sr_mean"] == best[sch][0]:
                sr = f"**{sr}**"
            if a not in BOUNDS and c["ps_mean"] is not None and c["ps_mean"] == best[sch][1]:
                ps = f"**{ps}**"
            row += [sr, ps]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def plots(summary: dict, rows: list[dict], out: Path, scenario: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    schedules, agents = summary["schedules"], summary["agents"]
    for sc in summary["scales"]:
        cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == sc}
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for a in agents:
            xs = [i for i, s in enumerate(schedules) if (a, s) in cells]
            for ax, key in zip(axes, ("sr_mean", "ps_mean")):
                ys = [cells[(a, schedules[i])][key] for i in xs]
                ax.plot(xs, [y if y is not None else float("nan") for y in ys], marker="o", label=a,
                        linewidth=2.5 if a == "exrap" else 1.2)
        for ax, title in zip(axes, ("SR (higher is better)", "PS [skill steps] (lower is better)")):
            ax.set_xticks(range(len(schedules)), schedules)
            ax.set_xlabel("non-stationarity schedule")
            ax.set_title(title)
            ax.grid(alpha=0.3)
        axes[1].legend(fontsize=7, ncol=2)
        fig.tight_layout()
        _save(fig, out / f"sr_ps_scale{sc}.png")
        plt.close(fig)
    heatmaps(rows, out, agents, scenario)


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


def heatmaps(rows: list[dict], out: Path, agents: list[str], scenario: str) -> None:
    """Exploration heatmaps from the logs: drive, edges coloured by visits; home, rooms."""
    import matplotlib.pyplot as plt
    from collections import Counter

    per_agent: dict[str, Counter] = {a: Counter() for a in agents}
    kind = "home"
    for r in rows:
        if r["status"] == "ok" and r.get("mcap") and Path(r["mcap"]).is_file() and r["agent"] in per_agent:
            kind, c = _visits(r["mcap"])
            per_agent[r["agent"]].update(c)
    agents = [a for a in agents if per_agent[a]]
    if not agents:
        return
    if kind == "drive":
        from exrap_drive.envs.sumo.network import load_network
        from exrap_drive.experiments.scenario import load_scenario

        sc = load_scenario(scenario)
        net = load_network(sc.network or Path(__file__).resolve().parents[2] / "networks" / "grid5x5")
        n = len(agents)
        cols = min(4, n)
        fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(3.2 * cols, 3.2 * ((n + cols - 1) // cols)),
                                 squeeze=False)
        cmap = plt.get_cmap("inferno_r")
        for ax, a in zip(axes.flat, agents):
            c = per_agent[a]
            top = max(c.values())
            for e, pts in net.shapes.items():
                xs, ys = zip(*pts)
                ax.plot(xs, ys, color=cmap(0.08 + 0.92 * c.get(e, 0) / top), linewidth=1 + 3 * c.get(e, 0) / top)
            for b in net.buildings.values():
                ax.scatter([b.xy[0]], [b.xy[1]], color=[tuple(v / 255 for v in b.colour)], s=30,
                           edgecolors="k", zorder=3)
            ax.set_title(a, fontsize=9)
            ax.set_aspect("equal")
            ax.axis("off")
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.suptitle("exploration: edge visits (darker = more)")
    else:
        rooms = sorted({r for a in agents for r in per_agent[a]})
        import numpy as np

        grid = np.array([[per_agent[a].get(r, 0) / max(sum(per_agent[a].values()), 1) for r in rooms]
                         for a in agents])
        fig, ax = plt.subplots(figsize=(1.1 * len(rooms) + 3, 0.4 * len(agents) + 1.5))
        im = ax.imshow(grid, cmap="inferno_r", aspect="auto")
        ax.set_xticks(range(len(rooms)), rooms, rotation=30)
        ax.set_yticks(range(len(agents)), agents)
        fig.colorbar(im, ax=ax, label="share of steps in the room")
        ax.set_title("exploration: time spent per room")
    fig.tight_layout()
    _save(fig, out / "exploration.png")
    plt.close(fig)
