"""Taking in a sweep's rows: results.csv (written as episodes finish, read back for `--resume`
and checked), the cells per agent, schedule and scale with their 95% intervals, and who made
them (provenance)."""

from __future__ import annotations

import csv
import io
import math
import re
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from exrap_drive.errors import InputError, OutputError
from exrap_drive.experiments.plan import FLEET_MARK, fleet_of
from exrap_drive.experiments.stats import SR_INTERVAL, interval95, sr_interval95
from exrap_drive.safeio import atomic_write_text, failed, open_append

COLUMNS = ["agent", "schedule", "scale", "seed", "sr", "ps", "ps_censored", "ps_sim_s", "instances",
           "completed", "sim_s", "wall_s", "places_visited", "skills_off_table", "teleports", "mcap", "status",
           "error", "fleet", "find_latency", "find_latency_censored", "idle_share", "vehicle_completed",
           "vehicle_skills", "vehicle_distance_m"]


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
        raise InputError(f"{path}: {len(rows)} rows, more than a sweep writes ({MAX_ROWS});"
                         " move it away or use --force")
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


def write_rows(path: Path, rows: list[dict]) -> None:
    """results.csv anew: the header and the rows kept from an earlier sweep (then appended to)."""
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    w.writeheader()
    for r in rows:
        w.writerow({k: r.get(k, "") for k in COLUMNS})
    atomic_write_text(path, buf.getvalue())


class RowSink:
    """Takes in each finished episode's row: appended to results.csv and flushed at once, kept in
    `rows`, a failure shown above the progress bar. A log that cannot be written stops the sweep."""

    def __init__(self, path: Path, rows: list[dict], progress) -> None:
        self.path, self.rows, self.progress = path, rows, progress
        self._fh = open_append(path)
        self._writer = csv.DictWriter(self._fh, fieldnames=COLUMNS)

    def __call__(self, row: dict) -> None:
        results, progress = self.path, self.progress
        try:
            self._writer.writerow({k: row.get(k, "") for k in COLUMNS})
            self._fh.flush()
        except OSError as exc:
            raise failed(results, exc) from None
        self.rows.append({k: str(row.get(k, "")) for k in COLUMNS})
        if row["status"] == "failed" and str(row.get("error", "")).startswith("OutputError: "):
            # A log that cannot be written (a full disk): every other episode would fail alike.
            raise OutputError(f"{row['error'][len('OutputError: '):]}; the sweep stopped ({results} holds"
                              " the finished episodes; --resume goes on from there)")
        if row["status"] == "failed":
            progress.write(f"{row['agent']} {row['schedule']} scale {row['scale']} seed {row['seed']} failed: "
                           f"{row['error']}", file=sys.stderr)
        progress.update()

    def close(self) -> None:
        self._fh.close()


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
            for a in agents:
                exrap = "exrap" if fleet_of(a)[1] is None else f"exrap{FLEET_MARK}{fleet_of(a)[1]}"
                base = by.get((exrap, sch, sc), {})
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
                for k in ("find_latency", "find_latency_censored", "idle_share"):  # older tables lack them
                    vals = [_num(e.get(k)) for e in eps.values()]
                    if any(isinstance(v, float) for v in vals):
                        m, half, lo, hi = interval95([v for v in vals if isinstance(v, float)], lo=0.0)
                        cell.update({f"{k}_mean": m, f"{k}_ci95": half, f"{k}_ci95_lo": lo, f"{k}_ci95_hi": hi})
                base_agent, fleet = fleet_of(a)
                if fleet is not None:
                    cell.update(base_agent=base_agent, fleet=fleet)
                for k in ("skills_off_table", "teleports"):  # drive: summed over the cell's episodes
                    vals = [_num(e.get(k)) for e in eps.values()]
                    if any(v is not None for v in vals):
                        cell[k] = int(sum(v or 0 for v in vals))
                if a != exrap and base:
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
