"""Recording benchmarks (issue: Record every episode to MCAP). Prints figures.

    python benchmarks/bench_recording.py overhead   # wall time with and without the recorder
    python benchmarks/bench_recording.py info       # `logs info` on a 1,000-step episode
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def overhead(reps: int = 3) -> None:
    for name in ("drive", "home-virtualhome"):
        sc = load_scenario(ROOT / "scenarios" / f"{name}.toml")
        rc = prepare(sc, "exrap", "medium")
        run_episode(rc, "exrap", "medium", 0, None, steps=5)
        with tempfile.TemporaryDirectory() as d:
            off, on = [], []
            for r in range(reps):
                for seed in (0, 1):
                    t0 = time.perf_counter()
                    run_episode(rc, "exrap", "medium", seed, None)
                    off.append(time.perf_counter() - t0)
                    t0 = time.perf_counter()
                    run_episode(rc, "exrap", "medium", seed, Path(d) / f"{r}-{seed}.mcap")
                    on.append(time.perf_counter() - t0)
            size = sum(p.stat().st_size for p in Path(d).glob("*.mcap")) / len(on)
        a, b = statistics.median(off), statistics.median(on)
        print(f"{name}: 150-step episode {a:.2f} s without recording, {b:.2f} s with "
              f"(+{100 * (b - a) / a:.1f}%), {size / 1e6:.2f} MB per episode")
        rc.env.close()


def info() -> None:
    sc = load_scenario(ROOT / "scenarios" / "home-virtualhome.toml")
    rc = prepare(sc, "exrap", "medium")
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "long.mcap"
        run_episode(rc, "exrap", "medium", 0, path, steps=1000)
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "info", str(path)],
                           check=True, capture_output=True)
            times.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        from exrap_drive.recording.inspect import info as info_fn

        with open("/dev/null", "w") as null:
            info_fn(path, out=null)
        inproc = time.perf_counter() - t0
    print(f"logs info on a 1000-step episode ({path.name}): {min(times):.2f} s as a command "
          f"(process start included), {inproc * 1e3:.0f} ms in process")


if __name__ == "__main__":
    {"overhead": overhead, "info": info}[sys.argv[1] if len(sys.argv) > 1 else "overhead"]()
