"""Interpreter benchmark (issue: Instructions in the user's own words). Prints figures.

    python benchmarks/bench_interpret.py   # accuracy on both halves of the sentence set, and
                                           # the time of 20 instructions with the encoder loaded
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from exrap_drive.core.understand import shared_minilm  # noqa: E402
from tests.core.instruction_set import bench, interpreters, load, score  # noqa: E402

if __name__ == "__main__":
    shared_minilm().encode(["load the encoder first"])
    interps = interpreters()
    for split in ("tune", "test"):
        rows = load(split)
        t0 = time.perf_counter()
        s = score(rows, interps)
        dt = time.perf_counter() - t0
        print(f"{split}: {s['right']}/{s['n']} right ({100 * s['accuracy']:.1f}%), {s['refused']} refused "
              f"although readable, {len(s['misread'])} misread; {1e3 * dt / len(rows):.1f} ms a sentence")
    print(f"20 instructions interpreted in {bench():.3f} s (encoder loaded, fresh interpreters)")
