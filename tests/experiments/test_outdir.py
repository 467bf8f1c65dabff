"""Output folders (issue 12, items 1, 2, 10): one run at a time, never over another run's
results, never through a planted link."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import time
from pathlib import Path

from exrap_drive.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=600, **kw)


def test_two_compares_into_one_folder_the_second_is_refused_naming_the_first(lexical_scenario, tmp_path):
    out = tmp_path / "x"
    args = [str(lexical_scenario), "--agents", "exrap,greedy", "--schedules", "medium", "--seeds", "3",
            "--jobs", "2", "--out", str(out), "--quiet"]
    first = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "compare", *args], cwd=ROOT,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while not (out / ".exrap-run.json").is_file() and time.time() - t0 < 120:
        time.sleep(0.05)
    second = _cli("compare", *args)
    assert first.wait(timeout=300) == 0, first.stderr.read()
    assert second.returncode == 2, second.stderr
    assert "in use by another run" in second.stderr and f"process {first.pid}" in second.stderr
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 6 and len({(r["agent"], r["seed"]) for r in rows}) == 6  # nothing doubled
    assert all(r["status"] == "ok" for r in rows)


def test_a_folder_of_another_run_is_refused_and_force_replaces_it(lexical_scenario, tmp_path):
    d = tmp_path / "d"
    assert main(["run", str(lexical_scenario), "--seed", "0", "--steps", "12", "--out", str(d), "--quiet"]) == 0
    before = (d / "summary.json").read_bytes()
    r = _cli("run", str(lexical_scenario), "--seed", "0", "--steps", "5", "--out", str(d), "--quiet")
    assert r.returncode == 2 and "holds another run" in r.stderr and "steps: 12 there, 5 here" in r.stderr
    assert "--force" in r.stderr and (d / "summary.json").read_bytes() == before
    assert main(["run", str(lexical_scenario), "--seed", "1", "--steps", "5", "--out", str(d), "--quiet",
                 "--force"]) == 0
    assert sorted(p.name for p in d.glob("*.mcap")) == ["exrap-medium-seed1.mcap"]  # nothing of the old run
    assert json.loads((d / "summary.json").read_text())["steps"] == 5
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    r = _cli("run", str(lexical_scenario), "--seed", "0", "--steps", "5", "--out", str(other), "--quiet")
    assert r.returncode == 2 and "holds no record of an exrap-drive run" in r.stderr


def test_compare_over_an_earlier_sweep_needs_resume_or_force(lexical_scenario, tmp_path):
    out = tmp_path / "c"
    base = [str(lexical_scenario), "--agents", "random", "--schedules", "medium", "--steps", "4", "--out", str(out),
            "--quiet"]
    assert _cli("compare", *base, "--seeds", "3").returncode == 0
    table = (out / "results.csv").read_text()
    for extra in ([], ["--seeds", "1"]):  # the same sweep again, or a smaller one: results would be lost
        r = _cli("compare", *base, "--seeds", "3", *extra) if not extra else _cli("compare", *base, *extra)
        assert r.returncode == 2 and ("--resume" in r.stderr and "--force" in r.stderr), r.stderr
        assert (out / "results.csv").read_text() == table
    r = _cli("compare", *[a if a != "4" else "5" for a in base], "--seeds", "3", "--resume")
    assert r.returncode == 2 and "steps: 4 there, 5 here" in r.stderr  # resume must not mix step counts
    assert _cli("compare", *base, "--seeds", "4", "--resume").returncode == 0
    assert len(list(csv.DictReader(open(out / "results.csv")))) == 4
    assert _cli("compare", *base, "--seeds", "1", "--force").returncode == 0
    assert len(list(csv.DictReader(open(out / "results.csv")))) == 1
    assert len(list((out / "logs").glob("*.mcap"))) == 1  # no orphan logs of the old sweep


def test_a_refused_folder_is_the_only_thing_compare_says(lexical_scenario, tmp_path):
    """Without --quiet, compare prints the interpretation of every instruction: a folder that
    is refused must be refused before it, so the one-line error is not buried."""
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    r = _cli("compare", str(lexical_scenario), "--agents", "random", "--schedules", "medium", "--seeds", "1",
             "--steps", "3", "--out", str(out))
    assert r.returncode == 2 and "holds no record of an exrap-drive run" in r.stderr
    assert r.stdout == "" and len(r.stderr.strip().splitlines()) == 1, (r.stdout, r.stderr)


def test_the_same_run_again_is_rerun_in_place_and_resume_keeps_finished_seeds(lexical_scenario, tmp_path):
    """The README quick start run twice: its default folder holds the same run."""
    argv = ["run", str(lexical_scenario), "--quiet"]
    assert main(argv) == 0
    folder = lexical_scenario.parent.parent / "logs" / "tiny-exrap-medium"
    first = json.loads((folder / "summary.json").read_text())
    assert main(argv) == 0
    again = json.loads((folder / "summary.json").read_text())
    assert [e["sr"] for e in again["episodes"]] == [e["sr"] for e in first["episodes"]]
    mtime = (folder / "exrap-medium-seed0.mcap").stat().st_mtime_ns
    assert main(argv[:2] + ["--seeds", "3", "--quiet", "--out", str(folder)]) == 2  # another run: 3 seeds
    assert main(argv[:2] + ["--seeds", "3", "--quiet", "--out", str(folder), "--resume"]) == 0
    s = json.loads((folder / "summary.json").read_text())
    assert s["seeds"] == [0, 1, 2] and (folder / "exrap-medium-seed0.mcap").stat().st_mtime_ns == mtime


def test_default_folder_names_tell_runs_apart():
    from exrap_drive.cli import run_folder_name

    names = {run_folder_name("drive", "exrap", "medium", None, None, None),
             run_folder_name("drive", "exrap", "medium", 10, None, None),
             run_folder_name("drive", "exrap", "medium", None, 3, None),
             run_folder_name("drive", "exrap", "medium", None, None, 2),
             run_folder_name("drive", "exrap", "medium", None, None, None, "smollm2"),
             run_folder_name("drive", "exrap", "medium", None, None, None, "openai:m@http://a:1/?k=SECRET"),
             run_folder_name("drive", "exrap", "medium", None, None, None, "openai:n@http://a:1/")}
    assert len(names) == 7 and "drive-exrap-medium" in names
    assert not any("SECRET" in n or "/" in n for n in names)


def test_planted_links_are_replaced_not_followed(lexical_scenario, tmp_path):
    d = tmp_path / "d"
    argv = ["run", str(lexical_scenario), "--seed", "0", "--steps", "5", "--out", str(d), "--quiet"]
    assert main(argv) == 0
    victims = {name: tmp_path / f"victim-{name}" for name in ("exrap-medium-seed0.mcap", "summary.json",
                                                               ".summary.json.tmp")}
    for name, victim in victims.items():
        victim.write_text("precious")
        (d / name).unlink(missing_ok=True)
        (d / name).symlink_to(victim)
    assert main(argv) == 0
    for name, victim in victims.items():
        assert victim.read_text() == "precious", name
    for name in ("exrap-medium-seed0.mcap", "summary.json"):
        assert not (d / name).is_symlink() and (d / name).stat().st_size > 0
    # A compare folder's logs/ planted as a link to elsewhere: refused, nothing written there.
    c = tmp_path / "c"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    c.mkdir()
    (c / "logs").symlink_to(elsewhere)
    r = _cli("compare", str(lexical_scenario), "--agents", "random", "--schedules", "medium", "--seeds", "1",
             "--steps", "3", "--out", str(c), "--force", "--quiet")
    assert r.returncode == 0, r.stderr  # --force removed the link itself
    assert list(elsewhere.iterdir()) == [] and not (c / "logs").is_symlink()
    (c / "x").mkdir()
    c2 = tmp_path / "c2"
    c2.mkdir()
    (c2 / "logs").symlink_to(elsewhere)
    r = _cli("compare", str(lexical_scenario), "--agents", "random", "--schedules", "medium", "--seeds", "1",
             "--steps", "3", "--out", str(c2), "--quiet")
    assert r.returncode == 2 and list(elsewhere.iterdir()) == []
