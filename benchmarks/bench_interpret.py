"""Interpreter benchmark (issues: Instructions in the user's own words; issue 22). Prints figures.

    python benchmarks/bench_interpret.py   # accuracy on the sentence sets, the encoder's load
                                           # time, and the time of 20 instructions with it loaded
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.core.instruction_set import SPLITS, bench, encoder_load_s, interpreters, load, score  # noqa: E402

if __name__ == "__main__":
    print(f"encoder loaded in {encoder_load_s():.2f} s (once per process; never when no sentence needs it)")
    interps = interpreters()
    for split in SPLITS:
        rows = load(split)
        t0 = time.perf_counter()
        s = score(rows, interps)
        dt = time.perf_counter() - t0
        print(f"{split}: {s['right']}/{s['n']} right ({100 * s['accuracy']:.1f}%), {s['refused']} refused "
              f"although readable, {len(s['misread'])} misread; {1e3 * dt / len(rows):.1f} ms a sentence")
    for split in ("test", "new"):
        dt, alone, batched = bench(split)
        print(f"20 instructions ({split}) interpreted in {dt:.3f} s (encoder loaded, fresh interpreters and"
              f" vector caches), texts embedded: {alone} alone, {batched} in batches")
