"""Bad input never shows a traceback, never writes, and exits 2 with one line naming the file
and field or flag (issue 12, items 6, 8, 12, 13, 16, 17)."""

from __future__ import annotations

import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from exrap_drive.cli import main

ROOT = Path(__file__).resolve().parents[1]
GRID4 = ROOT / "networks" / "grid4x4"
HOME = 'env = "home"\nprofile = "virtualhome"\ninstructions = "virtualhome"\nscale = 3\nsteps = 4\nseeds = 1\n' \
       'retriever = "lexical"\n'


def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=300, **kw)


def _refused(capsys, argv, needle, written: list[Path]):
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2, (argv, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in err, (argv, err)
    for p in written:
        assert not p.exists(), p
    return lines[0]


# Scenario fields: (TOML appended to a valid household scenario, text the message must hold).
FIELDS = [
    ('[traffic]\nperiod = "abc"\n', "[traffic] period"),
    ("[traffic]\nperiod = [1]\n", "[traffic] period"),
    ("[traffic]\nperiod = 0\n", "[traffic] period"),
    ("[traffic]\nperiod = 1e-9\n", "[traffic] period"),
    ("[traffic]\nperiod = true\n", "[traffic] period"),
    ('[traffic]\ngui = "yes"\n', "[traffic] gui"),
    ("[traffic]\nhorizon_s = -1\n", "[traffic] horizon_s"),
    ("[traffic]\nperiod = 0.5\nhorizon_s = 86400\n", "vehicles"),
    ("[agent_config]\nk = 1.5\n", "[agent_config] k"),
    ('[agent_config]\nk = "x"\n', "[agent_config] k"),
    ('[agent_config]\nw_r = "x"\n', "[agent_config] w_r"),
    ('[agent_config]\nw_t = "x"\n', "[agent_config] w_t"),
    ('[agent_config]\ndemonstrations = "x"\n', "[agent_config] demonstrations"),
    ('[agent_config]\nentropy_margin = "x"\n', "[agent_config] entropy_margin"),
    ("[agent_config]\nw_r = nan\n", "[agent_config] w_r"),
    ("[agent_config]\nretrieval_temperature = inf\n", "[agent_config] retrieval_temperature"),
    ("[agent_config]\ndemonstrations = -1\n", "[agent_config] demonstrations"),
    ("[agent_config]\nmax_new_tokens = -1\n", "[agent_config] max_new_tokens"),
    ('[agent_config]\nexplore_clip = "no"\n', "[agent_config] explore_clip"),
    ("[agent_config]\nsamples = 101\n", "[agent_config] samples"),
    ("[agent_config]\nnope = 1\n", "unknown field 'nope'"),
    ('[schedules."/../../../../elsewhere/victim"]\nperiod = 3\n', "[schedules]"),
    ("[schedules.fast]\nperiod = 3\nrate = 0.5\n", "[schedules.fast]"),
]
TOP = [  # replacing a top-level line
    ("steps = 4", "steps = 100001", "field 'steps'"),
    ("seeds = 1", "seeds = 10001", "field 'seeds'"),
    ("scale = 3", "scale = 51", "field 'scale'"),
    ("scale = 3", "scale = true", "field 'scale'"),
    ("seeds = 1", 'seeds = 1\nschedule = "/../../../../elsewhere/victim"', "field 'schedule'"),
    ("seeds = 1", 'seeds = 1\nagent = "../x"', "field 'agent'"),
]


@pytest.mark.parametrize("extra,needle", FIELDS)
def test_bad_scenario_fields(tmp_path, capsys, extra, needle):
    sc = tmp_path / "s.toml"
    sc.write_text(HOME + extra)
    line = _refused(capsys, ["run", str(sc), "--out", str(tmp_path / "o")], needle, [tmp_path / "o"])
    assert str(sc) in line


@pytest.mark.parametrize("old,new,needle", TOP)
def test_bad_top_level_fields(tmp_path, capsys, old, new, needle):
    sc = tmp_path / "s.toml"
    sc.write_text(HOME.replace(old, new))
    line = _refused(capsys, ["run", str(sc), "--out", str(tmp_path / "o")], needle, [tmp_path / "o"])
    assert str(sc) in line


def test_nesting_deep_enough_for_a_recursion_error(tmp_path, capsys):
    sc = tmp_path / "deep.toml"
    sc.write_text(HOME + "x = " + "[" * 50_000 + "]" * 50_000 + "\n")
    _refused(capsys, ["run", str(sc), "--out", str(tmp_path / "o")], "deep.toml", [tmp_path / "o"])


def test_a_schedule_name_never_writes_outside_the_output_folder(tmp_path, capsys):
    """Item 8, with and without --out."""
    root = tmp_path / "proj"
    (root / "scenarios").mkdir(parents=True)
    sc = root / "scenarios" / "s.toml"
    sc.write_text(HOME + '[schedules."/../../../../elsewhere/victim"]\nperiod = 3\n')
    for extra in ([], ["--out", str(root / "o")]):
        _refused(capsys, ["run", str(sc), "--schedule", "/../../../../elsewhere/victim", *extra], "schedule",
                 [root / "logs", root / "o"])
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["proj", "s.toml", "scenarios"]


@pytest.fixture
def home(tmp_path):
    sc = tmp_path / "s.toml"
    sc.write_text(HOME)
    return sc


@pytest.mark.parametrize("args,needle", [
    (["--seed", "-1"], "--seed"), (["--seed", "2147483648"], "--seed"), (["--seeds", "0"], "--seeds"),
    (["--seeds", "100000"], "--seeds"), (["--steps", "1000000"], "--steps"), (["--steps", "abc"], "--steps"),
    (["--agent", ""], "--agent"), (["--schedule", ""], "--schedule"), (["--agent", "../x"], "--agent"),
    (["--out", ""], "--out"), (["--out", "/dev/null"], "--out"), (["--out", "/proc/x"], "--out"),
    (["--lm", "openai:m@notaurl"], "--lm"), (["--lm", "openai:m@http://[::1"], "--lm"),
    (["--lm", "openai:m@ftp://host/"], "--lm"),
    (["--out", "/tmp/" + "y" * 300], "File name too long"),
])
def test_bad_run_flags(home, tmp_path, capsys, args, needle):
    _refused(capsys, ["run", str(home), *(["--out", str(tmp_path / "o")] if "--out" not in args else []), *args],
             needle, [tmp_path / "o", Path("/proc/x")])


def test_a_path_too_long_for_the_system(capsys):
    _refused(capsys, ["logs", "doctor", "x" * 500], "File name too long", [])
    _refused(capsys, ["run", "x" * 500], "File name too long", [])


def test_out_an_existing_file(home, tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("mine")
    _refused(capsys, ["run", str(home), "--out", str(f)], "is not a folder", [])
    assert f.read_text() == "mine"


@pytest.mark.parametrize("args,needle", [
    (["--schedules", ""], "--schedules"), (["--agents", ""], "--agents"), (["--agent", ""], "--agents"),
    (["--schedule", ""], "--schedules"), (["--out", ""], "--out"), (["--scales", "0"], "--scales"),
    (["--scales", "x"], "--scales"), (["--seeds", "-3"], "--seeds"), (["--lm", ","], "--lm"),
    (["--jobs", "0"], "--jobs"),
])
def test_bad_compare_flags(home, tmp_path, capsys, args, needle):
    base = {"--agents": "exrap", "--out": str(tmp_path / "o")}
    for a in args[::2]:
        base.pop("--agents" if a == "--agent" else a, None)
    argv = ["compare", str(home), *[x for kv in base.items() for x in kv], *args]
    _refused(capsys, argv, needle, [tmp_path / "o"])


def test_bad_network_files_are_exit_2_before_anything_is_written(tmp_path, capsys):
    net = tmp_path / "net"
    shutil.copytree(GRID4, net)
    sc = tmp_path / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{net}"\nscale = 1\nsteps = 2\nretriever = "lexical"\n'
                  'instructions = ["If the green building calls, load the goods from the green building to the'
                  ' red building."]\n')
    add = net / "buildings.add.xml"
    good = add.read_text()
    add.write_text(good.replace('color="0,160,0"', 'color="zz"'))
    _refused(capsys, ["run", str(sc), "--out", str(tmp_path / "o")], "color='zz'", [tmp_path / "o"])
    add.write_text(good)
    (net / "routes").mkdir()
    (net / "routes" / "seed1000.rou.xml").write_text('<routes><route id="r" edges="A0A1 NOWHERE"/></routes>')
    _refused(capsys, ["run", str(sc), "--out", str(tmp_path / "o")], "NOWHERE", [tmp_path / "o"])


def test_gui_without_a_display_is_refused_at_once(tmp_path):
    """Item 16: no display, or one that does not answer: exit 2 at once (not after TraCI's 61 s
    of retries; the bound leaves a loaded 2-core machine its margin), nothing written."""
    sc = tmp_path / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nscale = 1\nsteps = 2\nretriever = "lexical"\n'
                  'instructions = ["If the green building calls, load the goods from the green building to the'
                  ' red building."]\n')
    for display in (None, ":97"):
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        if display:
            env["DISPLAY"] = display
        t0 = time.time()
        r = _cli("run", str(sc), "--gui", "--out", str(tmp_path / "o"), env=env)
        assert r.returncode == 2 and "display" in r.stderr and time.time() - t0 < 30, r.stderr
        assert not (tmp_path / "o").exists()


def test_a_full_disk_is_one_clear_message_and_what_was_written_stays_readable(home, tmp_path):
    """Item 6 (a file-size limit stands in for a full disk: the same failing write)."""
    from exrap_drive.recording.reader import read_log

    out = tmp_path / "o"
    limit = 120_000

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(home), "--seeds", "2", "--steps", "300",
                        "--out", str(out), "--quiet"], capture_output=True, text=True, cwd=ROOT, timeout=300,
                       preexec_fn=small_files)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "cannot write" in lines[0] and "seed0.mcap" in lines[0], r.stderr
    assert not [p for p in out.iterdir() if ".exrap-tmp" in p.name or p.name.endswith(".tmp")]
    log = read_log(out / "exrap-medium-seed0.mcap")
    assert len(log.messages) > 100 and "episode" in log.metadata  # flushed steps are readable
    assert json.loads((out / "summary.json").read_text())["episodes"] == []


def test_a_failed_summary_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    from exrap_drive.errors import OutputError
    from exrap_drive.safeio import atomic_write_text

    target = tmp_path / "summary.json"
    target.write_text("old")

    def full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputError, match="No space left on device"):
        atomic_write_text(target, "new")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_three_sigterms_in_a_row_still_exit_130_with_the_log_finished(home, tmp_path):
    """Item 17."""
    from exrap_drive.recording.reader import read_log

    out = tmp_path / "t"
    p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "run", str(home), "--steps", "5000",
                          "--out", str(out), "--quiet"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    mcap = out / "exrap-medium-seed0.mcap"
    t0 = time.time()
    while not (mcap.exists() and mcap.stat().st_size > 30_000) and time.time() - t0 < 120:
        time.sleep(0.05)
    for _ in range(3):
        p.send_signal(signal.SIGTERM)
        time.sleep(0.015)
    assert p.wait(timeout=60) == 130, p.stderr.read()
    log = read_log(mcap)
    assert log.complete and not log.damaged and "outcome" in log.metadata
