"""report.html: one self-contained page, shown in headless Chromium; `exrap-drive report DIR`."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _cli(*args, timeout=900):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=timeout)


@pytest.fixture(scope="module")
def compare_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("report")
    sc = d / "scenarios" / "tiny.toml"
    sc.parent.mkdir()
    sc.write_text('env = "home"\nprofile = "virtualhome"\ninstructions = "virtualhome"\n'
                  'scale = 3\nsteps = 30\nseeds = 2\nretriever = "lexical"\n')
    out = d / "c"
    r = _cli("compare", str(sc), "--agents", "exrap,random", "--schedules", "low,high", "--seeds", "2",
             "--steps", "10", "--jobs", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    return out


def test_intervals_stay_on_the_scale(compare_dir):
    s = json.loads((compare_dir / "summary.json").read_text())
    for c in s["cells"]:
        assert c["n"] == 2
        assert 0.0 <= c["sr_ci95_lo"] <= c["sr_mean"] <= c["sr_ci95_hi"] <= 1.0
    table = (compare_dir / "table.md").read_text()
    assert "over 2 seeds" in table and "intervals are wide" in table
    pct = [float(x) for x in re.findall(r"\[(-?[\d.]+), (-?[\d.]+)\]", table) for x in x]
    assert pct and all(0.0 <= x <= 100.0 for x in pct)
    assert "±" not in table


def test_report_is_self_contained_and_complete(compare_dir):
    page = (compare_dir / "report.html").read_text()
    s = json.loads((compare_dir / "summary.json").read_text())
    pv = s["provenance"]
    assert pv["command"].startswith("exrap-drive compare") and "--seeds 2" in pv["command"]
    assert pv["version"] and pv["date"] and pv["machine"]["cpus"]
    assert pv["command"].split()[1] in page and pv["date"] in page and pv["machine"]["platform"] in page
    # no network requests: every src is inline, no stylesheet/script/font links, no url() fetches
    srcs = re.findall(r"""src=['"]([^'"]*)['"]""", page)
    assert srcs and all(u.startswith(("data:image/png;base64,", "data:image/gif;base64,")) for u in srcs)
    assert not re.search(r"<(link|script|iframe|object|embed)\b", page, re.I)
    assert "url(" not in page and "@import" not in page
    hrefs = re.findall(r"""href=['"]([^'"]*)['"]""", page)
    assert hrefs and all(h.startswith("logs/") and h.endswith(".mcap") and (compare_dir / h).is_file()
                         for h in hrefs)
    pngs = sorted(p.name for p in compare_dir.glob("*.png"))
    assert "exploration.png" in pngs and "sr_ps_scale3.png" in pngs
    assert page.count("data:image/png;base64,") == len(pngs)
    assert page.count("data:image/gif;base64,") == 2  # one film per agent
    assert "exrap - random at high:" in page and " points [" in page
    assert "<table" in page and "random (reference)" in page


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def test_report_renders_in_headless_chromium(compare_dir, tmp_path):
    browser = _chromium()
    if browser is None:
        if os.environ.get("CI"):
            pytest.fail("CI must have chromium (Debian package; .ci/run installs it)")
        pytest.skip("no chromium here (apt-get install chromium)")
    shot = tmp_path / "shot.png"
    # No network at all: any request the page tried would fail, and the page must not need one.
    r = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                        "--host-resolver-rules=MAP * ~NOTFOUND", "--window-size=1280,2400",
                        f"--screenshot={shot}", (compare_dir / "report.html").as_uri()],
                       capture_output=True, text=True, timeout=180)
    assert shot.is_file(), r.stderr[-2000:]
    import imageio.v3 as iio

    img = iio.imread(shot)[..., :3].astype(int)
    assert img.shape[0] >= 2000 and img.shape[1] >= 1200
    assert img.std() > 20  # not blank
    dark = (img.sum(axis=2) < 200).mean()  # text, plots and films
    assert 0.01 < dark < 0.6
    colourful = (np.abs(img - img.mean(axis=2, keepdims=True)).max(axis=2) > 40).mean()
    assert colourful > 0.005  # the inline plots and films are drawn, not broken-image icons


def test_report_command_rebuilds_and_no_gifs(compare_dir, tmp_path):
    moved = tmp_path / "moved"
    shutil.copytree(compare_dir, moved)
    (moved / "report.html").unlink()
    shutil.rmtree(moved / "films")
    r = _cli("report", str(moved), "--no-gifs")
    assert r.returncode == 0, r.stderr
    page = (moved / "report.html").read_text()
    assert "data:image/gif" not in page and "--no-gifs" in page and page.count("data:image/png;base64,") == 2
    r = _cli("report", str(moved))
    assert r.returncode == 0, r.stderr
    assert (moved / "report.html").read_text().count("data:image/gif;base64,") == 2  # logs found in logs/
    r = _cli("report", str(tmp_path / "nothing"))
    assert r.returncode == 2 and "not a compare folder" in r.stderr


def test_logs_metrics_on_a_compare_folder(compare_dir):
    r = _cli("logs", "metrics", str(compare_dir))
    assert r.returncode == 0, r.stderr
    assert "logs/exrap-high-scale3-seed0.mcap: exrap high scale 3 seed 0: SR" in r.stdout
    assert "per agent, schedule and scale" in r.stdout
    agg = [ln.split() for ln in r.stdout.splitlines() if ln.startswith("  exrap ") or ln.startswith("  random ")]
    assert len(agg) == 4 and all(row[3] == "2" for row in agg)  # 2 episodes per agent and schedule
    assert "0.47619047619047616" not in r.stdout and "None" not in r.stdout
    rows = json.loads(_cli("logs", "metrics", str(compare_dir), "--json").stdout)
    assert len(rows) == 8 and {"agent", "schedule", "scale", "seed", "sr"} <= set(rows[0])


def test_films_fill_even_rows():
    """Four films in one row, not 3 + 1 with a blank row's worth of page; never more than four."""
    from exrap_drive.experiments.report import film_columns

    assert [film_columns(n) for n in (1, 3, 4, 5, 7, 8, 9, 16)] == [1, 3, 4, 3, 4, 4, 3, 4]
