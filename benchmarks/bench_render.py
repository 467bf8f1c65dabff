"""Rendering benchmark (issue: Pictures of a drive without a display). Prints figures.

    python benchmarks/bench_render.py   # a 150-step drive episode at 800x800, GIF and MP4
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario
from exrap_drive.recording.render import render_log

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    sc = load_scenario(ROOT / "scenarios" / "drive.toml")
    rc = prepare(sc, "exrap", "medium")
    with tempfile.TemporaryDirectory() as d:
        log = Path(d) / "e.mcap"
        run_episode(rc, "exrap", "medium", 0, log)
        rc.env.close()
        for follow in ("ego", "none"):
            for suffix in (".gif", ".mp4"):
                t0, c0 = time.perf_counter(), time.process_time()
                r = render_log(log, Path(d) / f"film{suffix}", size=(800, 800), follow=follow)
                total, cpu = time.perf_counter() - t0, time.process_time() - c0
                size = (Path(d) / f"film{suffix}").stat().st_size / 1e6
                # CPU time as well as wall: on a shared machine only the CPU time is comparable
                print(f"follow={follow:<4} {suffix}: {r['frames']} frames, {1e3 * r['s_per_frame']:.1f} ms "
                      f"per frame drawn, {total:.1f} s in all with encoding ({cpu:.1f} s CPU), {size:.2f} MB")
