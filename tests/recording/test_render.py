"""Pictures without a display: frames are not blank and show what the log says."""

from __future__ import annotations

import base64
import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_log
from exrap_drive.recording.render import BG, EGO, DriveRenderer, HomeRenderer, _Steps

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"


@pytest.fixture(scope="module")
def drive_log(tmp_path_factory):
    d = tmp_path_factory.mktemp("drive")
    sc = d / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nscale = 2\nsteps = 8\nretriever = "lexical"\n'
                  'instructions = ["If the green building calls, load the goods from the green building to the red building.",'
                  ' "If the blue building calls, load the goods from the blue building to the yellow building."]\n'
                  "[traffic]\nperiod = 3.0\nhorizon_s = 3000\n")
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "1", "--render",
                        "--out", str(d / "out"), "--quiet"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return d / "out" / "exrap-medium-seed1.mcap"


def _near(img, xy, colour, radius=6):
    x, y = xy
    patch = img[max(0, y - radius):y + radius + 1, max(0, x - radius):x + radius + 1].reshape(-1, 3)
    return bool((np.abs(patch.astype(int) - np.array(colour)).sum(axis=1) < 60).any())


def test_drive_frame_shows_roads_and_the_ego_where_the_log_says(drive_log):
    steps = _Steps(drive_log)
    rec = {**steps.steps[5], "t": 5}
    r = DriveRenderer(GRID4, (600, 600), follow="none")
    img = r.frame(rec)
    assert img.shape == (600, 600, 3) and img.std() > 10  # not blank
    ex, ey, _ = rec[topics.POSES]["ego"]
    from highway_env.road.graphics import WorldSurface

    ws = WorldSurface((600, 600), 0, r.pg.Surface((600, 600)))
    ws.scaling, ws.origin = r.scale, np.array([r.x0, r.y0])
    assert _near(img, ws.vec2pix((ex, -ey)), EGO)
    edge, pts = next(iter(r.net.shapes.items()))
    mid = ((pts[0][0] + pts[-1][0]) / 2, -(pts[0][1] + pts[-1][1]) / 2)
    px = ws.vec2pix(mid)
    assert tuple(img[px[1], px[0]]) != BG  # a road is drawn where the network has one
    follow = DriveRenderer(GRID4, (400, 400), follow="ego").frame(rec)
    assert _near(follow, (200, 200), EGO, 10)  # follow=ego keeps it centred


def test_run_render_writes_compressed_images(drive_log):
    import imageio.v2 as imageio
    import jsonschema

    imgs = [m for m in read_log(drive_log).messages if m.topic == topics.RENDER]
    assert len(imgs) == 8
    msg = imgs[0].json()
    jsonschema.validate(msg, topics.SCHEMAS[topics.RENDER][1])
    frame = imageio.imread(io.BytesIO(base64.b64decode(msg["data"])), format="png")
    assert frame.shape[:2] == (480, 480) and frame.std() > 10


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_logs_render_command(drive_log, tmp_path, suffix):
    out = tmp_path / f"film{suffix}"
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "render", str(drive_log), "-o", str(out),
                        "--size", "320x240", "--fps", "5"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 1000 and "ms per frame" in r.stdout
    import imageio.v3 as iio

    frames = iio.imread(out, index=None)
    assert frames.shape[0] == 8 and frames.shape[1:3] == (240, 320)
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "render", str(drive_log), "-o",
                        str(tmp_path / "x.avi")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and ".gif or .mp4" in r.stderr


def test_home_floor_plan(lexical_scenario, tmp_path):
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario

    rc = prepare(load_scenario(lexical_scenario), "exrap", "medium")
    run_episode(rc, "exrap", "medium", 0, tmp_path / "h.mcap", steps=4)
    steps = _Steps(tmp_path / "h.mcap")
    from exrap_drive.recording.render import _home_layout

    img = HomeRenderer((400, 400)).frame({**steps.steps[3], "t": 3}, _home_layout(steps))
    assert img.std() > 10 and (np.abs(img.astype(int) - np.array(EGO)).sum(axis=2) < 60).any()
