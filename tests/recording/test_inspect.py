"""The `logs` commands, on real runs (killed, interrupted, finished)."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_log

ROOT = Path(__file__).resolve().parents[2]


def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=600, **kw)


def _start(scenario, out, steps):
    return subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "run", str(scenario), "--seed", "1",
                             "--steps", str(steps), "--out", str(out), "--quiet"], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for_steps(path: Path, n: int, timeout_s: float = 120) -> None:
    t0 = time.time()
    while time.time() - t0 < timeout_s:
        if path.exists() and path.stat().st_size > 0:
            try:
                steps = {m.json()["t"] for m in read_log(path).messages if m.topic == topics.SKILL}
                if len(steps) >= n:
                    return
            except Exception:  # noqa: BLE001 (the file is being written)
                pass
        time.sleep(0.2)
    raise AssertionError(f"{path} never reached {n} steps")


def _payload(msgs, max_t=None):
    out = []
    for m in msgs:
        if m.topic in topics.WALL_CLOCK_TOPICS:
            continue
        if max_t is not None and m.log_time > max_t * 1e9:
            continue
        out.append((m.topic, m.log_time, m.data))
    return out


def test_sigkill_then_recover_keeps_all_but_the_last_step(lexical_scenario, tmp_path):
    out = tmp_path / "run"
    mcap = out / "exrap-medium-seed1.mcap"
    proc = _start(lexical_scenario, out, 5000)
    _wait_for_steps(mcap, 30)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    r = _cli("logs", "info", str(mcap))
    assert r.returncode == 0 and "unfinished" in r.stdout
    fixed = tmp_path / "fixed.mcap"
    r = _cli("logs", "recover", str(mcap), "-o", str(fixed))
    assert r.returncode == 3, r.stdout + r.stderr
    from mcap.reader import make_reader

    with open(fixed, "rb") as fh:
        assert make_reader(fh).get_summary() is not None  # valid and indexed
    rec = read_log(fixed)
    steps = sorted({m.json()["t"] for m in rec.messages if m.topic == topics.SKILL})
    last = steps[-1]
    assert steps == list(range(1, last + 1)) and last >= 30
    # The same episode run to the end: the recovered file is its prefix, all but the last step.
    ref = _cli("run", str(lexical_scenario), "--seed", "1", "--steps", str(last + 1), "--out",
               str(tmp_path / "ref"), "--quiet")
    assert ref.returncode == 0, ref.stderr
    full = read_log(tmp_path / "ref" / "exrap-medium-seed1.mcap")
    assert _payload(rec.messages, last - 1) == _payload(full.messages, last - 1)
    assert rec.metadata["episode"]["seed"] == "1"


def test_sigint_and_sigterm_finish_the_log(lexical_scenario, tmp_path):
    for sig in (signal.SIGINT, signal.SIGTERM):
        out = tmp_path / sig.name
        mcap = out / "exrap-medium-seed1.mcap"
        proc = _start(lexical_scenario, out, 5000)
        _wait_for_steps(mcap, 10)
        proc.send_signal(sig)
        proc.wait(timeout=60)
        assert proc.returncode == 130, proc.stderr.read()
        log = read_log(mcap)
        assert log.complete and "outcome" in log.metadata
        assert json.loads((out / "summary.json").read_text())["interrupted"] is True


def test_metrics_from_logs_equal_the_run(lexical_scenario, tmp_path):
    out = tmp_path / "m"
    assert _cli("run", str(lexical_scenario), "--seeds", "2", "--out", str(out), "--quiet").returncode == 0
    summary = json.loads((out / "summary.json").read_text())
    r = _cli("logs", "metrics", str(out), "--json")
    assert r.returncode == 0
    rows = {row["seed"]: row for row in json.loads(r.stdout)}
    for ep in summary["episodes"]:
        for k in ("sr", "ps", "ps_censored"):
            assert rows[ep["seed"]][k] == ep[k]
    one = json.loads(_cli("logs", "metrics", summary["episodes"][0]["mcap"], "--json").stdout)
    assert {"sr", "ps", "ps_censored"} <= set(one)


def test_info_cat_events_doctor_diff(lexical_scenario, tmp_path):
    for name in ("a", "b"):
        assert _cli("run", str(lexical_scenario), "--seed", "3", "--steps", "20", "--out", str(tmp_path / name),
                    "--quiet").returncode == 0
    a, b = (tmp_path / n / "exrap-medium-seed3.mcap" for n in ("a", "b"))
    r = _cli("logs", "info", str(a))
    assert r.returncode == 0 and "complete: yes" in r.stdout and "/agent/skill" in r.stdout and "outcome: SR" in r.stdout
    r = _cli("logs", "cat", str(a), "--topics", "/agent/skill", "--start", "2", "--end", "5", "--format", "ndjson")
    lines = [json.loads(x) for x in r.stdout.splitlines()]
    assert [x["data"]["t"] for x in lines] == [2, 3, 4] and all(x["topic"] == "/agent/skill" for x in lines)
    r = _cli("logs", "cat", str(a), "--topics", "/nope")
    assert r.returncode == 2 and "/nope" in r.stderr
    r = _cli("logs", "events", str(a))
    assert r.returncode == 0 and "onset" in r.stdout
    r = _cli("logs", "doctor", str(a))
    assert r.returncode == 0 and "ok" in r.stdout
    r = _cli("logs", "diff", str(a), str(b))
    assert r.returncode == 0 and "identical" in r.stdout
    assert _cli("run", str(lexical_scenario), "--seed", "4", "--steps", "20", "--out", str(tmp_path / "c"),
                "--quiet").returncode == 0
    r = _cli("logs", "diff", str(a), str(tmp_path / "c" / "exrap-medium-seed4.mcap"))
    assert r.returncode == 1 and "first difference" in r.stdout
    r = _cli("logs", "info", str(tmp_path / "missing.mcap"))
    assert r.returncode == 2 and "missing.mcap" in r.stderr
