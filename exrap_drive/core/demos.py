"""Demonstrations for the exploitation planner, retrieved by graph similarity (eq. 9)."""

from __future__ import annotations

import gzip
import json
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path

from exrap_drive.core.protocols import Demonstration
from exrap_drive.core.types import Triple
from exrap_drive.errors import InputError


class DemoIndex:
    """Finds the expert steps whose observation graph is most like the current one.

    Similarity is the Jaccard index of the two observations' triple sets (the graph
    similarity of two small knowledge graphs with shared entity names). An inverted index
    from triple to steps keeps the search proportional to the overlap, and results are cached
    per observation, which repeats often.
    """

    def __init__(self, demos: Sequence[Demonstration]):
        self.demos = list(demos)
        self._inverted: dict[Triple, list[int]] = {}
        for i, d in enumerate(self.demos):
            for tr in d.observation:
                self._inverted.setdefault(tr, []).append(i)
        self._cache: dict[frozenset[Triple], tuple[Demonstration, ...]] = {}

    def __len__(self) -> int:
        return len(self.demos)

    def retrieve(self, observation: Iterable[Triple], n: int = 3) -> tuple[Demonstration, ...]:
        obs = frozenset(observation)
        hit = self._cache.get(obs)
        if hit is not None:
            return hit
        overlap: Counter[int] = Counter()
        for tr in obs:
            overlap.update(self._inverted.get(tr, ()))
        scored = sorted(((inter / (len(obs) + len(self.demos[i].observation) - inter), -i)
                         for i, inter in overlap.items()), reverse=True)
        out = tuple(self.demos[-j] for _, j in scored[:n])
        if len(self._cache) > 4096:
            self._cache.clear()
        self._cache[obs] = out
        return out


def save_demos(path: Path, trajectories: Sequence[Sequence[Demonstration]], meta: dict) -> None:
    """Write trajectories as gzip JSON lines: a header line, then one line per trajectory.

    The gzip header carries no timestamp so the same dataset gives the same bytes.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as raw, gzip.GzipFile(filename="", fileobj=raw, mode="wb", mtime=0) as fh:
        fh.write((json.dumps({"meta": meta}, sort_keys=True) + "\n").encode())
        for traj in trajectories:
            steps = [{"obs": sorted(list(tr) for tr in d.observation), "exe": list(d.executions),
                      "skill": d.skill} for d in traj]
            fh.write((json.dumps(steps, sort_keys=True) + "\n").encode())
    tmp.replace(path)


def load_demos(path: Path) -> tuple[dict, list[list[Demonstration]]]:
    if not path.is_file():
        raise InputError(f"expert dataset {path} not found; make it with 'exrap-drive demos'")
    try:
        with gzip.open(path, "rt") as fh:
            meta = json.loads(fh.readline())["meta"]
            trajs = []
            for line in fh:
                trajs.append([Demonstration(frozenset(Triple(*tr) for tr in s["obs"]),
                                            tuple(s["exe"]), s["skill"]) for s in json.loads(line)])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(f"expert dataset {path} is unreadable: {exc}") from exc
    return meta, trajs
