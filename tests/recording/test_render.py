"""Pictures without a display: frames are not blank and show what the log says."""

from __future__ import annotations

import base64
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_log
from exrap_drive.recording.render import BG, DUE, EGO, PANEL_BG, DriveRenderer, HomeRenderer, _Steps

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"


@pytest.fixture(scope="module")
def drive_log(tmp_path_factory):
    d = tmp_path_factory.mktemp("drive")
    sc = d / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nscale = 2\nsteps = 8\nretriever = "lexical"\n'
                  'instructions = ["If the green building calls, load the goods from the green building to the red'
                  ' building.",'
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
    poses = rec[topics.POSES]
    ex, ey, _ = poses["ego"]
    assert _near(img, r.to_pixel(poses, ex, ey), EGO)
    edge, pts = next(iter(r.net.shapes.items()))
    mid = ((pts[0][0] + pts[-1][0]) / 2, (pts[0][1] + pts[-1][1]) / 2)
    px = r.to_pixel(poses, *mid)
    assert tuple(img[px[1], px[0]]) != BG  # a road is drawn where the network has one
    follow = DriveRenderer(GRID4, (400, 400), follow="ego")
    f = follow.frame(rec)
    assert _near(f, (200, follow.map_size[1] // 2), EGO, 10)  # follow=ego keeps it centred in the map
    assert follow.minimap is not None


def test_whole_network_by_default_and_nothing_covers_the_map(drive_log):
    steps = _Steps(drive_log)
    rec = {**steps.steps[3], "t": 3}
    r = DriveRenderer(GRID4, (480, 480), tasks=json.loads(steps.meta["tasks"]))
    assert r.follow == "none" and r.map_size[1] < 480  # auto: the whole network fits; panel below
    img = r.frame(rec)
    poses = rec[topics.POSES]
    for b in r.net.buildings.values():  # every building square is visible, none under the overlay
        x, y = r.to_pixel(poses, *b.xy)
        assert 0 <= x < 480 and 0 <= y < r.map_size[1], b.name
        assert tuple(img[y, x]) == tuple(b.colour), b.name
    panel = img[r.map_size[1] + 2:]
    assert (np.abs(panel.astype(int) - np.array(PANEL_BG)).sum(axis=2) < 10).mean() > 0.6
    due = (np.abs(panel.astype(int) - np.array(DUE)).sum(axis=2) < 60).any()
    assert due == any(rec[topics.TRUTH]["conditions"])  # due instructions are shown in yellow


def test_render_end_is_exclusive_like_cat(drive_log, tmp_path):
    steps = _Steps(drive_log)
    times = sorted(rec["sim_s"] for rec in steps.steps.values())
    start, end = times[2], times[5]
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "cat", str(drive_log), "--topics",
                        "/agent/skill", "--start", str(start), "--end", str(end), "--format", "ndjson"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    n_cat = len(r.stdout.splitlines())
    from exrap_drive.recording.render import render_log

    got = render_log(drive_log, tmp_path / "x.gif", 4, (200, 200), start=start, end=end)
    assert got["frames"] == n_cat == 3
    assert render_log(drive_log, tmp_path / "y.gif", 4, (200, 200), max_frames=2)["frames"] == 2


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

    layout = _home_layout(steps)
    for size in ((400, 400), (800, 800), (640, 360)):
        h = HomeRenderer(size, json.loads(steps.meta["tasks"]))
        img = h.frame({**steps.steps[3], "t": 3}, layout)
        assert img.shape == (size[1], size[0], 3)
        assert img.std() > 10 and (np.abs(img.astype(int) - np.array(EGO)).sum(axis=2) < 60).any()
        rects = [r for _, r in h.labels]
        assert len(rects) >= len(layout["rooms"]) + len(layout["furniture_room"]) - 2
        for i, a in enumerate(rects):  # no label covers another, and all are inside the picture
            assert a[0] >= 0 and a[1] >= 0 and a[0] + a[2] <= size[0] and a[1] + a[3] <= h.map_size[1]
            for b in rects[i + 1:]:
                assert (a[0] + a[2] <= b[0] or b[0] + b[2] <= a[0] or a[1] + a[3] <= b[1]
                        or b[1] + b[3] <= a[1]), (a, b)
        # no wasted area: the rooms fill the picture above the panel (ground shows only between rooms)
        plan = img[: h.map_size[1]]
        assert (np.abs(plan.astype(int) - np.array(BG)).sum(axis=2) < 10).mean() < 0.06


def test_a_map_larger_than_one_surface_is_drawn_in_tiles_the_same_as_whole(drive_log, monkeypatch):
    """A city at the ego view's scale would be a surface of tens of thousands of pixels a side
    (SDL stops near 32,767): the road layer is then drawn in tiles as the view needs them. The
    tiled picture equals the whole one but for seams of a pixel."""
    from exrap_drive.recording import render

    steps = _Steps(drive_log)
    rec = {**steps.steps[5], "t": 5}
    whole = DriveRenderer(GRID4, (400, 400), follow="ego")
    assert not whole.world.tiled
    monkeypatch.setattr(render, "MAX_LAYER_PX", 300)
    monkeypatch.setattr(render, "TILE_PX", 128)
    tiled = DriveRenderer(GRID4, (400, 400), follow="ego")
    assert tiled.world.tiled and not tiled.world._tiles
    a, b = whole.frame(rec), tiled.frame(rec)
    assert 0 < len(tiled.world._tiles) <= 16  # only the tiles the view needed
    differ = (np.abs(a.astype(int) - b.astype(int)).sum(axis=2) > 30).mean()
    assert differ < 0.02, differ


def test_lanes_under_a_metre_are_tarmac_only():
    from highway_env.road.lane import LineType, PolyLaneFixedWidth

    from exrap_drive.recording.render import _lane

    assert _lane(PolyLaneFixedWidth, LineType, [(0.0, 0.0), (0.2, 0.0)]) is None  # 0.2 m: highway-env refuses it
    assert _lane(PolyLaneFixedWidth, LineType, [(0.0, 0.0), (0.0, 0.0)]) is None
    assert _lane(PolyLaneFixedWidth, LineType, [(0.0, 0.0), (10.0, 0.0)]) is not None


def test_render_makes_the_output_folder(drive_log, tmp_path):
    out = tmp_path / "films" / "new" / "x.gif"
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "render", str(drive_log), "-o", str(out),
                        "--max-frames", "2", "--size", "160x160"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert out.is_file()
    (tmp_path / "afile").write_text("x")
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "render", str(drive_log), "-o",
                        str(tmp_path / "afile" / "x.gif")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "is not a folder" in r.stderr


def test_frames_use_dejavu_sans_whose_letters_are_evenly_spaced():
    """pygame's default font spaced 'bookshel f' and 'goods f rom'; the frames use DejaVu Sans
    from matplotlib, the same file on every machine."""
    from exrap_drive.recording.render import _pygame, ui_font

    font = ui_font(_pygame(), 20)
    assert font.name == "DejaVu Sans"
    # an 'f' before another letter advances no further than it does at the end of a word
    def w(text):
        return font.size(text)[0]

    # (pygame's FreeSans at this size: 7 px for an 'f' after 'el', 6 px for an 'f' alone)
    assert w("elf") - w("el") <= w("f") and w("from") - w("rom") <= w("f")


def test_no_label_covers_the_ego_and_the_panel_has_a_legend(drive_log):
    """The ego parked where a building's label would go: the label moves elsewhere and the
    ring shows whole; the panel's legend draws the ring, the traffic dot and the call frame."""
    steps = _Steps(drive_log)
    rec = json.loads(json.dumps({**steps.steps[3], "t": 3}))
    r = DriveRenderer(GRID4, (480, 480), follow="none")
    b = sorted(r.net.buildings.values(), key=lambda b: b.name)[0]
    # just right of the square: the first place its label is tried
    poses = rec[topics.POSES]
    poses["ego"] = [b.xy[0] + 40 / r.scale, b.xy[1], 0.0]
    img = r.frame(rec)
    ring = r._ring_rect(_view_for(r, poses), poses)
    assert not r.label_rects[b.name].colliderect(ring)
    assert _near(img, r.to_pixel(poses, *poses["ego"][:2]), EGO, r._ring_radius() + 2)
    panel = img[r.map_size[1] + 2:]
    assert (np.abs(panel.astype(int) - np.array(EGO)).sum(axis=2) < 60).any()  # the legend's ring
    assert (np.abs(panel.astype(int) - np.array(DUE)).sum(axis=2) < 60).any()  # the legend's call frame


def _view_for(r, poses):
    from highway_env.road.graphics import WorldSurface

    view = WorldSurface(r.map_size, 0, r.pg.Surface(r.map_size))
    view.scaling = r.scale
    view.origin = r.view_origin(poses)
    return view
