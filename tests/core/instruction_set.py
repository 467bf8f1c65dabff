"""The interpreter's sentence set (tests/core/data/instructions.jsonl): worlds and scoring.

Run `python -m tests.core.instruction_set [tune|test|new|all|every] [-v]` for the accuracy of a half (or
of both) and the time per sentence, `python -m tests.core.instruction_set bench` for the time
of 20 instructions with the encoder loaded, `python -m tests.core.instruction_set prototypes` to
embed the similarity stage's fixed prototypes and the household's descriptions again (after
editing either).
"""

from __future__ import annotations

import json
import sys
import time
from functools import cache
from pathlib import Path
from types import SimpleNamespace

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"


OTHER_NETWORKS = {"drive-custom": ("cyan", "magenta", "brown", "pink", "teal"),
                  "drive-colours": ("amber", "violet", "indigo", "crimson", "gold", "silver")}


SPLITS = ("tune", "test", "new", "held26", "held27", "held28", "held29", "held30", "held31", "held32", "held33",
          "held34", "held35", "held36", "held37", "held38", "held39", "held40", "held41", "held42", "held43", "held44",
          "held45", "held46", "held47", "held48", "held49", "held50", "held51", "held52", "held53", "held54",
          "held55", "held56", "held57", "held58", "held59", "held60", "held61")
# the second: issue 22's set (split "new"); the third: 150 sentences written blind after those
# changes and scored once before any further change (split "held26")
FILES = ("instructions.jsonl", "instructions_new.jsonl", "instructions_held26.jsonl", "instructions_held27.jsonl",
         "instructions_held28.jsonl", "instructions_held29.jsonl", "instructions_held30.jsonl",
         "instructions_held31.jsonl", "instructions_held32.jsonl", "instructions_held33.jsonl",
         "instructions_held34.jsonl", "instructions_held35.jsonl", "instructions_held36.jsonl",
         "instructions_held37.jsonl", "instructions_held38.jsonl", "instructions_held39.jsonl",
         "instructions_held40.jsonl", "instructions_held41.jsonl", "instructions_held42.jsonl",
         "instructions_held43.jsonl", "instructions_held44.jsonl", "instructions_held45.jsonl",
         "instructions_held46.jsonl", "instructions_held47.jsonl", "instructions_held48.jsonl",
         "instructions_held49.jsonl", "instructions_held50.jsonl", "instructions_held51.jsonl",
         "instructions_held52.jsonl", "instructions_held53.jsonl", "instructions_held54.jsonl",
         "instructions_held55.jsonl", "instructions_held56.jsonl", "instructions_held57.jsonl",
         "instructions_held58.jsonl", "instructions_held59.jsonl", "instructions_held60.jsonl",
         "instructions_held61.jsonl")


def load(split: str = "all") -> list[dict]:
    """Rows of a split ("tune", "test", "new"), or of the first set ("all": tune and test), or
    of every file ("every")."""
    files = FILES[:1] if split in ("tune", "test", "all") else FILES
    rows = [json.loads(line) for f in files for line in (DATA / f).read_text().splitlines() if line.strip()]
    return [r for r in rows if split in ("all", "every") or r["split"] == split]


def load_contradictions() -> list[dict]:
    """Pairs of instructions of one scenario, each marked whether they contradict each other."""
    return [json.loads(line) for line in (DATA / "contradictions.jsonl").read_text().splitlines() if line.strip()]


@cache
def world(name: str):
    """The vocabulary of a named world of the set."""
    from exrap_drive.envs.home import home_vocabulary
    from exrap_drive.envs.sumo.delivery import drive_vocabulary

    if name == "home":
        return home_vocabulary()
    if name in OTHER_NETWORKS:  # other networks' building names
        names = dict.fromkeys(OTHER_NETWORKS[name])
        return drive_vocabulary(SimpleNamespace(buildings=names, edges=("e1", "e2", "e3")))
    from exrap_drive.envs.sumo.network import load_network

    folder = "grid4x4" if name == "drive-grid4x4" else "grid5x5"
    return drive_vocabulary(load_network(ROOT / "networks" / folder))


def shipped_descriptions() -> list[str]:
    """The bundled household's texts for vague mentions, shipped with the prototypes' vectors."""
    from exrap_drive.core.understand import InstructionInterpreter

    return list(InstructionInterpreter(world("home")).similarity.described().values())


def pairs(interp, text: str) -> list[tuple[str, str]] | None:
    """The (condition, goal) texts of a reading, or None for a refusal."""
    got = read(interp, text)
    return None if got is None else [(t["condition"], t["goal"]) for t in got]


def read(interp, text: str) -> list[dict] | None:
    """The tasks as `interpret --json` writes them, or None for a refusal."""
    from exrap_drive.errors import GroundingError

    try:
        pairs = interp.parse(text)
    except GroundingError:
        return None
    return [{"condition": c.text(), "goal": " and ".join(g.text() for g in goal)} for c, goal in pairs]


def score(rows: list[dict], interpreters: dict) -> dict:
    right, refused, misread, wrong = 0, 0, [], []
    for r in rows:
        got = read(interpreters[r["world"]], r["instruction"])
        want = None if r.get("refuse") else r["tasks"]
        if got == want:
            right += 1
        elif got is None:
            refused += 1
            wrong.append((r, got))
        else:
            misread.append((r, got))
            wrong.append((r, got))
    n = len(rows)
    return {"n": n, "right": right, "accuracy": right / n if n else None, "refused": refused,
            "misread": misread, "wrong": wrong}


def read_together(interp, texts: list[str]) -> list[dict]:
    """Instructions given together, as `interpret` reads them (contradictions checked across)."""
    together = getattr(interp, "read_all", None)
    return together(texts) if together else [interp.read(t) for t in texts]


def score_contradictions(rows: list[dict], interpreters: dict) -> dict:
    """A contradiction is right when the instructions that contradict are refused, each naming another; a
    compatible pair when both are understood. Accepting a contradiction is a silent misread."""
    right, refused, misread = 0, [], []
    for r in rows:
        got = read_together(interpreters[r["world"]], r["instructions"])
        errors = ["error" in g for g in got]
        if r["contradiction"]:
            texts = r["instructions"]
            bad = [k for k, e in enumerate(errors) if e]
            named = len(bad) >= 2 and all(any(texts[j] in got[k]["error"] for j in bad if j != k) for k in bad)
            if named:
                right += 1
            elif any(errors):
                refused.append((r, got))
            else:
                misread.append((r, got))
        elif not any(errors):
            right += 1
        else:
            refused.append((r, got))
    return {"n": len(rows), "right": right, "refused": refused, "misread": misread}


def interpreters() -> dict:
    from exrap_drive.core.understand import InstructionInterpreter

    names = sorted({r["world"] for r in load("every")})
    return {n: InstructionInterpreter(world(n)) for n in names}


def encoder_load_s() -> float:
    """Seconds to load the sentence encoder (0 when this process has loaded it already)."""
    from exrap_drive.core.understand import shared_minilm

    t0 = time.perf_counter()
    shared_minilm().encode(["warm up"])
    return time.perf_counter() - t0


def bench(split: str = "test") -> tuple[float, int, int]:
    """Seconds to interpret 20 sentences of a split, and the texts the encoder embedded for
    them alone and in batches, with the encoder loaded and no text embedded yet (as in a fresh
    process)."""
    from exrap_drive.core import retrieval
    from exrap_drive.core.understand import _VECTORS, InstructionInterpreter, shared_minilm

    shared_minilm().encode(["warm up"])
    rows = load(split)
    rows = rows[::max(1, len(rows) // 20)][:20]
    _VECTORS.clear()
    retrieval._VECTORS.clear()
    interps = {w: InstructionInterpreter(world(w)) for w in {r["world"] for r in rows}}
    before = dict(retrieval.EMBEDDED)
    t0 = time.perf_counter()
    for r in rows:
        read(interps[r["world"]], r["instruction"])
    dt = time.perf_counter() - t0
    return dt, *(retrieval.EMBEDDED[k] - before.get(k, 0) for k in ("alone", "batched"))


def main(argv: list[str]) -> int:
    if "prototypes" in argv:
        from exrap_drive.core.understand.similarity import PROTOTYPE_FILE, write_prototype_vectors

        n = write_prototype_vectors(shipped_descriptions())
        print(f"{n} prototype and description vectors written to {PROTOTYPE_FILE}")
        return 0
    if "bench" in argv:
        print(f"encoder loaded in {encoder_load_s():.2f} s")
        for split in ("test", "new"):
            dt, alone, batched = bench(split)
            print(f"20 instructions ({split}) interpreted in {dt:.3f} s (encoder loaded), texts embedded:"
                  f" {alone} alone, {batched} in batches")
        return 0
    if "contradictions" in argv:
        s = score_contradictions(load_contradictions(), interpreters())
        print(f"contradictions: {s['right']}/{s['n']} right, {len(s['refused'])} refused otherwise, "
              f"{len(s['misread'])} accepted although they contradict")
        if "-v" in argv:
            for r, got in s["refused"] + s["misread"]:
                print(f"  [{r['world']}] {r['instructions']} contradiction={r['contradiction']}\n     got  {got}")
        return 0
    split = next((a for a in argv if a in (*SPLITS, "all", "every")), "all")
    interps = interpreters()
    rows = load(split)
    t0 = time.perf_counter()
    s = score(rows, interps)
    dt = time.perf_counter() - t0
    print(f"{split}: {s['right']}/{s['n']} right ({100 * s['accuracy']:.1f}%), {s['refused']} refused, "
          f"{len(s['misread'])} misread; {1e3 * dt / max(s['n'], 1):.1f} ms a sentence")
    if "-v" in argv:
        for r, got in s["wrong"]:
            print(f"  [{r['split']}/{r['world']}] {r['instruction']}\n     want {r.get('tasks', 'REFUSE')}\n"
                  f"     got  {got}")
            if got is None:
                try:
                    interps[r["world"]].parse(r["instruction"])
                except Exception as exc:  # noqa: BLE001
                    print(f"     why  {exc}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
