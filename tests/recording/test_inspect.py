"""The `logs` commands, on real runs (killed, interrupted, finished)."""

from __future__ import annotations

import json
import re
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
    assert r.returncode == 0 and "complete: yes" in r.stdout and "/agent/skill" in r.stdout
    # SR as every other command prints it (47.4%), PS and PS* with two decimals or n/a
    assert re.search(r"^outcome: SR \d{1,3}\.\d% \(\d+/\d+\), PS (\d+\.\d\d|n/a), PS\* (\d+\.\d\d|n/a), ",
                     r.stdout, re.M), r.stdout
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


def _flip_inside_a_chunk(src: Path, dst: Path, which: int = 1) -> None:
    from mcap.reader import make_reader

    with open(src, "rb") as fh:
        chunk = make_reader(fh).get_summary().chunk_indexes[which]
    data = bytearray(src.read_bytes())
    data[chunk.chunk_start_offset + chunk.chunk_length - 40] ^= 0x10  # inside the compressed records
    dst.write_bytes(bytes(data))


def test_a_flipped_bit_is_found_by_every_command(lexical_scenario, tmp_path):
    """Item 5: CRCs are checked; doctor fails, info and metrics warn, recover drops the damaged
    chunk, says what it lost and exits 3."""
    assert _cli("run", str(lexical_scenario), "--seed", "3", "--steps", "20", "--out", str(tmp_path / "a"),
                "--quiet").returncode == 0
    good = tmp_path / "a" / "exrap-medium-seed3.mcap"
    bad = tmp_path / "bad.mcap"
    _flip_inside_a_chunk(good, bad, 5)
    r = _cli("logs", "doctor", str(bad))
    assert r.returncode != 0 and "damaged" in r.stdout and " ok" not in r.stdout
    r = _cli("logs", "info", str(bad))
    assert r.returncode == 0 and "complete: no (damaged)" in r.stdout and "warning" in r.stdout
    r = _cli("logs", "metrics", str(bad))
    assert "damaged" in r.stderr and "message(s) lost" in r.stderr
    fixed = tmp_path / "fixed.mcap"
    r = _cli("logs", "recover", str(bad), "-o", str(fixed))
    assert r.returncode == 3 and "message(s) lost" in r.stdout
    lost = int(r.stdout.split("dropped the damaged parts: ")[1].split()[0])
    rec, full = read_log(fixed), read_log(good)
    assert lost > 0 and len(rec.messages) == len(full.messages) - lost and not rec.damaged
    assert _cli("logs", "doctor", str(good)).returncode == 0


def test_info_and_metrics_agree_on_an_interrupted_episode(lexical_scenario, tmp_path):
    """Item 7: one definition of the figures (the steps recorded whole), one code path."""
    import io

    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario
    from exrap_drive.recording import inspect

    rc = prepare(load_scenario(lexical_scenario), "random", "high")
    mcap = tmp_path / "cut.mcap"

    def cut(t, steps):
        if t == 25:
            raise KeyboardInterrupt  # as Ctrl-C does, mid-episode, with instances still open

    try:
        run_episode(rc, "random", "high", 2, mcap, steps=150, progress=cut)
    except KeyboardInterrupt:
        pass
    buf = io.StringIO()
    inspect.info(mcap, out=buf)
    line = next(x for x in buf.getvalue().splitlines() if x.startswith("outcome:"))
    m = inspect.episode_metrics(mcap)
    fmt = lambda x, pct=False: "n/a" if x is None else f"{100 * x:.1f}%" if pct else f"{x:.2f}"  # noqa: E731
    assert (f"SR {fmt(m['sr'], True)} ({m['completed']}/{m['instances']}), PS {fmt(m['ps'])}, "
            f"PS* {fmt(m['ps_censored'])}") in line
    assert "steps done 25" in line
    log = read_log(mcap)
    outcome = {k: json.loads(v) for k, v in log.metadata["outcome"].items() if k != "steps_done"}
    assert outcome["ps_censored"] == m["ps_censored"] and outcome["instances"] == m["instances"]
    assert m["ps_censored"] is not None and m["ps_censored"] <= 25  # unfinished ones end at the cut


def test_bad_logs_flags_exit_2_with_one_line(lexical_scenario, tmp_path):
    """Item 12: cat --start nan|1e300, render --size/--fps, recover -o DIR."""
    assert _cli("run", str(lexical_scenario), "--seed", "3", "--steps", "3", "--out", str(tmp_path / "a"),
                "--quiet").returncode == 0
    f = str(tmp_path / "a" / "exrap-medium-seed3.mcap")
    cases = [(["cat", f, "--start", "nan"], "--start"), (["cat", f, "--start", "1e300"], "--start"),
             (["cat", f, "--end=-inf"], "--end"), (["cat", f, "--end", "x"], "--end"),
             (["render", f, "-o", str(tmp_path / "x.gif"), "--size", "100000x100000"], "--size"),
             (["render", f, "-o", str(tmp_path / "x.gif"), "--fps", "nan"], "--fps"),
             (["render", f, "-o", str(tmp_path / "x.gif"), "--fps", "inf"], "--fps"),
             (["recover", f, "-o", str(tmp_path)], "is a folder")]
    for args, needle in cases:
        r = _cli("logs", *args)
        assert r.returncode == 2 and needle in r.stderr, (args, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert not (tmp_path / "x.gif").exists()
