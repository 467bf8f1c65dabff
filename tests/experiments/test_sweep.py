"""`exrap-drive compare`: tidy rows, cells with intervals, tables, pictures, resume, Dask."""

from __future__ import annotations

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from exrap_drive.experiments.results import summarize
from exrap_drive.experiments.tables import render_table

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
    assert 0.0 <= cell["sr_ci95_lo"] <= cell["sr_ci95_hi"] <= 1.0
    table = (out / "table.md").read_text()
    assert "| exrap |" in table and "over 2 seeds" in table and "intervals are wide" in table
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


def _rows(srs_by_agent, completed=None):
    rows = []
    for agent, srs in srs_by_agent:
        for seed, sr in enumerate(srs):
            rows.append({"agent": agent, "schedule": "high", "scale": "5", "seed": str(seed), "sr": str(sr),
                         "completed": str(round(10 * sr)), "instances": "10",
                         "ps": "3", "ps_censored": "4", "ps_sim_s": "", "status": "ok"})
    return rows


def test_table_bolds_the_best_non_bound_only_when_it_is_clear():
    agents = ["exrap", "saycan", "oracle"]
    # Two seeds, overlapping intervals: nothing is bolded, and the table says why.
    s = summarize(_rows((("exrap", (0.5, 0.7)), ("saycan", (0.4, 0.5)), ("oracle", (0.9, 0.9)))), agents,
                  ["high"], [5])
    table = render_table(s, 5)
    assert "**" not in table and "intervals are wide" in table and "over 2 seeds" in table
    assert "| oracle (reference) | 90.0% [" in table and "| exrap | 60.0% [0.0, 100.0] |" in table
    cell = next(c for c in s["cells"] if c["agent"] == "saycan")
    assert cell["sr_diff_vs_exrap"] == pytest.approx(-0.15)
    # Two seeds whose intervals separate: bolded.
    s = summarize(_rows((("exrap", (0.9, 0.91)), ("saycan", (0.1, 0.11)))), agents, ["high"], [5])
    assert "**90.5% [" in render_table(s, 5)
    # Five seeds: the best mean is bolded, and the warning is gone.
    s = summarize(_rows((("exrap", (0.5, 0.7, 0.6, 0.6, 0.5)), ("saycan", (0.4, 0.5, 0.4, 0.6, 0.5)))), agents,
                  ["high"], [5])
    table = render_table(s, 5)
    assert "**58.0% [" in table and "intervals are wide" not in table


def test_the_table_has_ps_star_and_bolds_it_apart_from_ps():
    """An agent that finishes only the nearby tasks has the smallest PS; PS* (unfinished
    instances at their elapsed steps) says what that cost, in its own bolded column."""
    rows = []
    for seed in range(5):
        for agent, sr, ps, psc in (("exrap", 0.8, 6.0, 8.0), ("near-only", 0.3, 3.0, 20.0)):
            rows.append({"agent": agent, "schedule": "high", "scale": "5", "seed": str(seed), "sr": str(sr),
                         "completed": str(round(10 * sr)), "instances": "10", "ps": str(ps + seed / 10),
                         "ps_censored": str(psc + seed / 10), "ps_sim_s": "", "status": "ok"})
    table = render_table(summarize(rows, ["exrap", "near-only"], ["high"], [5]), 5)
    lines = table.splitlines()
    assert "| Agent | high SR (↑) | high PS (↓) | high PS* (↓) |" in lines
    exrap = next(ln for ln in lines if ln.startswith("| exrap |")).split(" | ")
    near = next(ln for ln in lines if ln.startswith("| near-only |")).split(" | ")
    assert exrap[1].startswith("**80.0%") and near[2].startswith("**3.20") and exrap[3].startswith("**8.20")
    assert not near[3].startswith("**")


def test_paired_seeds_that_never_differ_read_identical():
    from exrap_drive.experiments.tables import paired_differences

    rows = _rows((("exrap", (0.5, 0.7, 0.6)), ("oracle", (0.5, 0.7, 0.6))))
    lines = paired_differences(summarize(rows, ["exrap", "oracle"], ["high"], [5]))
    assert lines == ["exrap - oracle at high: identical in every seed (3 paired seeds)"]


def test_sr_intervals_never_leave_0_100():
    s = summarize(_rows((("exrap", (0.625, 0.0)), ("saycan", (1.0, 1.0)), ("random", (0.0, 0.0)))),
                  ["exrap", "saycan", "random"], ["high"], [5])
    for c in s["cells"]:
        assert 0.0 <= c["sr_ci95_lo"] <= c["sr_mean"] <= c["sr_ci95_hi"] <= 1.0
        assert c["sr_ci95_hi"] > c["sr_ci95_lo"]  # seeds that agree still get a Wilson-wide interval
        if c.get("sr_diff_ci95_lo") is not None:
            assert -1.0 <= c["sr_diff_ci95_lo"] <= c["sr_diff_ci95_hi"] <= 1.0
    from exrap_drive.experiments.tables import paired_differences

    lines = paired_differences(s)
    assert any(re.fullmatch(r"exrap - saycan at high: -68\.8 points \[-?[\d.]+, -?[\d.]+\] \(2 paired seeds; .*\)",
                            ln) for ln in lines), lines


def test_a_failed_episode_is_recorded_with_its_error(lexical_scenario, tmp_path):
    from exrap_drive.experiments.executors import run_job
    from exrap_drive.experiments.plan import Job

    row = run_job(Job(str(lexical_scenario), "nobody", "medium", 3, 0, str(tmp_path)))
    assert row["status"] == "failed" and "nobody" in row["error"]
    ok = run_job(Job(str(lexical_scenario), "random", "medium", 3, 0, str(tmp_path)))
    assert ok["status"] == "ok" and Path(ok["mcap"]).is_file()


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                out.append(int(d.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _start_long_sweep(scenario, out, executor="local"):
    args = [str(scenario), "--agents", "exrap,greedy", "--schedules", "medium", "--seeds", "6", "--jobs", "2",
            "--steps", "150", "--executor", executor, "--out", str(out), "--quiet"]
    p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "compare", *args], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 120:
        if (out / "results.csv").is_file() and len(open(out / "results.csv").read().splitlines()) >= 2:
            break
        time.sleep(0.05)
    return p, args


@pytest.mark.parametrize("executor", ["local", "dask"])
def test_ctrl_c_records_every_finished_episode_and_exits_fast(lexical_scenario, tmp_path, executor):
    """Item 3: queuing stops, running episodes are cut, every log is in results.csv, exit 130
    (30 s only bounds a hang; the speed is a benchmark's: a busy 2-core machine took 4.25 s
    where an idle one takes under 3),
    and --resume runs only what is missing."""
    if executor == "dask":
        pytest.importorskip("distributed")
    out = tmp_path / "s"
    p, args = _start_long_sweep(lexical_scenario, out, executor)
    t = time.time()
    p.send_signal(signal.SIGINT)
    p.wait(timeout=60)
    took = time.time() - t
    assert p.returncode == 130 and took < 30.0, (took, p.stderr.read())
    rows = list(csv.DictReader(open(out / "results.csv")))
    logged = {Path(r["mcap"]).name for r in rows if r["mcap"]}
    assert {m.name for m in (out / "logs").glob("*.mcap")} <= logged  # no log left unrecorded
    ok = {(r["agent"], r["seed"]) for r in rows if r["status"] == "ok"}
    assert ok and len(ok) < 12
    stdout = p.stdout.read()
    assert "| exrap |" in stdout  # the table holds what finished
    assert not (out / "report.html").exists() and "report:" not in stdout and "no report (interrupted)" in stdout
    kept = {Path(r["mcap"]).name: Path(r["mcap"]).stat().st_mtime_ns for r in rows if r["status"] == "ok"}
    r = _compare(*args, "--resume")
    assert r.returncode == 0, r.stderr
    final = list(csv.DictReader(open(out / "results.csv")))
    assert len(final) == 12 and all(x["status"] == "ok" for x in final)
    for name, mtime in kept.items():  # finished episodes were not run again
        assert (out / "logs" / name).stat().st_mtime_ns == mtime


def test_sigkill_of_compare_takes_its_workers_with_it(lexical_scenario, tmp_path):
    """Item 4: workers die with their parent."""
    p, _ = _start_long_sweep(lexical_scenario, tmp_path / "k")
    workers = _children(p.pid)
    assert workers
    p.kill()
    p.wait(timeout=30)
    t0 = time.time()
    while any(_alive(w) for w in workers) and time.time() - t0 < 30:
        time.sleep(0.05)
    alive = [w for w in workers if _alive(w)]
    for w in alive:
        os.kill(w, signal.SIGKILL)
    assert not alive, f"workers outlived their parent: {alive}"


def test_compare_checks_scales_and_lm_in_the_parent_before_any_output(lexical_scenario, tmp_path):
    """Item 14: --scales beyond the pool and an unreachable --lm server: exit 2, nothing written."""
    import socket

    out = tmp_path / "never"
    r = _compare(str(lexical_scenario), "--agents", "exrap", "--scales", "100", "--out", str(out))
    assert r.returncode == 2 and "--scales" in r.stderr and not out.exists()
    r = _compare(str(lexical_scenario), "--agents", "exrap", "--scales", "3,20", "--seeds", "1", "--out", str(out))
    assert r.returncode == 2 and "--scales 20 exceeds the 19" in r.stderr and not out.exists()
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # closed again: nobody listens there
    r = _compare(str(lexical_scenario), "--agents", "exrap", "--lm", f"openai:m@http://127.0.0.1:{port}",
                 "--out", str(out), env={**os.environ, "EXRAP_DRIVE_LM_TIMEOUT_S": "2"})
    assert r.returncode == 2 and "unreachable" in r.stderr and not out.exists()


@pytest.mark.parametrize("content", [b"\xff\xfe\x00garbage\n", b"agent,seed\nx,1\n",
                                     b"agent,schedule,scale,seed,status\nexrap,medium,three,0,ok\n"])
def test_resume_over_a_damaged_results_table_exits_2_naming_it(lexical_scenario, tmp_path, content):
    out = tmp_path / "c"
    base = [str(lexical_scenario), "--agents", "random", "--schedules", "medium", "--seeds", "1", "--steps", "3",
            "--out", str(out), "--quiet"]
    assert _compare(*base).returncode == 0
    (out / "results.csv").write_bytes(content)
    r = _compare(*base, "--resume")
    assert r.returncode == 2 and "results.csv" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and (out / "results.csv").read_bytes() == content


def _instant_job(job):
    return {"agent": job.agent, "schedule": job.schedule, "scale": job.scale, "seed": job.seed,
            "status": "ok", "mcap": f"{job.agent}-seed{job.seed}.mcap"}


def test_a_ctrl_c_while_a_row_is_taken_in_does_not_lose_it(monkeypatch, tmp_path):
    """A Ctrl-C that lands while a finished episode's row is being taken in (CI once saw a log
    without its row) waits for the row to be written, then stops the sweep."""
    from exrap_drive import interrupts
    from exrap_drive.experiments import executors
    from exrap_drive.experiments.plan import Job

    monkeypatch.setattr(executors, "run_job", _instant_job)  # the forked workers inherit it
    jobs = [Job("s.toml", "exrap", "medium", 5, s, str(tmp_path)) for s in range(4)]
    rows = []

    def on_row(row):
        interrupts.interrupt()  # what the SIGINT handler calls, half-way through the write
        rows.append(row)

    assert executors._execute_local(jobs, 1, on_row) is False  # stopped by the interrupt
    assert rows and rows[0]["seed"] == 0 and rows[0]["status"] == "ok"
