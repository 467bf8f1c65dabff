"""`exrap-drive compare`: tidy rows, cells with intervals, tables, pictures, resume, Dask."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from exrap_drive.experiments.sweep import render_table, summarize

ROOT = Path(__file__).resolve().parents[2]


def _compare(*args, **kw):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", "compare", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=900, **kw)


def test_compare_end_to_end_and_resume(lexical_scenario, tmp_path):
    out = tmp_path / "c"
    r = _compare(str(lexical_scenario), "--agents", "exrap,saycan,random", "--schedules", "medium,high",
                 "--seeds", "2", "--jobs", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 12 and all(r["status"] == "ok" for r in rows)
    assert {"agent", "schedule", "scale", "seed", "sr", "ps", "ps_censored", "sim_s", "wall_s", "mcap",
            "status"} <= set(rows[0])
    s = json.loads((out / "summary.json").read_text())
    cell = next(c for c in s["cells"] if c["agent"] == "saycan" and c["schedule"] == "high")
    assert cell["n"] == 2 and "sr_ci95" in cell and "sr_diff_vs_exrap" in cell
    assert "| exrap |" in (out / "table.md").read_text() and "**" in (out / "table.md").read_text()
    assert (out / "sr_ps_scale3.png").stat().st_size > 1000 and (out / "exploration.png").is_file()
    assert "medium SR" in r.stdout
    assert r.stdout.count("understood 19 instructions") == 1 and "  cabinet is open -> cabinet is closed" in r.stdout
    r = _compare(str(lexical_scenario), "--agents", "exrap,saycan,random", "--schedules", "medium,high",
                 "--seeds", "3", "--jobs", "2", "--resume", "--out", str(out))
    assert r.returncode == 0
    rows2 = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows2) == 18 and rows2[:12] == rows  # finished rows kept, only new seeds ran


def test_sigint_then_resume_finishes(lexical_scenario, tmp_path):
    out = tmp_path / "s"
    args = [str(lexical_scenario), "--agents", "exrap,greedy", "--schedules", "medium", "--seeds", "8",
            "--jobs", "2", "--out", str(out), "--quiet"]
    p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "compare", *args], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 120:
        if (out / "results.csv").is_file() and len(open(out / "results.csv").read().splitlines()) >= 3:
            break
        time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    p.wait(timeout=120)
    assert p.returncode == 130
    done = list(csv.DictReader(open(out / "results.csv")))
    assert 2 <= len(done) < 16
    r = _compare(*args, "--resume")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 16 and len({(r["agent"], r["seed"]) for r in rows}) == 16


def test_bad_compare_inputs(lexical_scenario, tmp_path):
    r = _compare(str(lexical_scenario), "--agents", "exrap,nobody", "--out", str(tmp_path / "x"))
    assert r.returncode == 2 and "nobody" in r.stderr and not (tmp_path / "x").exists()
    r = _compare(str(lexical_scenario), "--agents", "exrap", "--schedules", "weekly", "--out", str(tmp_path / "y"))
    assert r.returncode == 2 and "weekly" in r.stderr


def test_dask_gives_the_same_rows_as_the_local_pool(lexical_scenario, tmp_path):
    pytest.importorskip("distributed")
    outs = {}
    for ex in ("local", "dask"):
        r = _compare(str(lexical_scenario), "--agents", "exrap,random", "--schedules", "medium", "--seeds", "2",
                     "--jobs", "2", "--executor", ex, "--out", str(tmp_path / ex), "--quiet")
        assert r.returncode == 0, r.stderr
        rows = list(csv.DictReader(open(tmp_path / ex / "results.csv")))
        outs[ex] = sorted((r["agent"], r["seed"], r["sr"], r["ps"], r["ps_censored"]) for r in rows)
    assert outs["local"] == outs["dask"]


def test_table_bolds_the_best_non_bound():
    rows = []
    for agent, srs in (("exrap", (0.5, 0.7)), ("saycan", (0.4, 0.5)), ("oracle", (0.9, 0.9))):
        for seed, sr in enumerate(srs):
            rows.append({"agent": agent, "schedule": "high", "scale": "5", "seed": str(seed), "sr": str(sr),
                         "ps": "3", "ps_censored": "4", "ps_sim_s": "", "status": "ok"})
    s = summarize(rows, ["exrap", "saycan", "oracle"], ["high"], [5])
    table = render_table(s, 5)
    assert "**60.0%" in table and "| oracle (bound) | 90.0%" in table
    cell = next(c for c in s["cells"] if c["agent"] == "saycan")
    assert cell["sr_diff_vs_exrap"] == pytest.approx(-0.15)


def test_a_failed_episode_is_recorded_with_its_error(lexical_scenario, tmp_path):
    from exrap_drive.experiments.sweep import Job, run_job

    row = run_job(Job(str(lexical_scenario), "nobody", "medium", 3, 0, str(tmp_path)))
    assert row["status"] == "failed" and "nobody" in row["error"]
    ok = run_job(Job(str(lexical_scenario), "random", "medium", 3, 0, str(tmp_path)))
    assert ok["status"] == "ok" and Path(ok["mcap"]).is_file()
