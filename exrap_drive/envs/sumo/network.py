"""Network folders: reading, validating and the road topology the skills drive on.

A folder holds exactly one `*.net.xml`, a `buildings.add.xml` with one `parkingArea` per
building (its `id` is the building's name; at most one building per edge) and a `poi` per
building for display, and optionally `routes/seed<N>.rou.xml` background-traffic files.
Nothing here assumes grid ids or a fixed set of buildings.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

from exrap_drive.envs.sumo import validate
from exrap_drive.errors import NetworkError

SKILL_OF_DIRECTION = {"l": "turn_left", "L": "turn_left", "r": "turn_right", "R": "turn_right",
                      "s": "go_straight"}


def sumo_home() -> str:
    """The SUMO installation with bin/ and tools/ (eclipse-sumo's, unless SUMO_HOME has them).

    Importing libsumo sets SUMO_HOME to the sumo-data package, which has data/ but no
    tools/, so the variable alone cannot be trusted.
    """
    home = os.environ.get("SUMO_HOME")
    if home and (Path(home) / "tools" / "randomTrips.py").is_file():
        return home
    try:
        import sumo
    except ImportError as exc:
        raise NetworkError("SUMO is not installed: pip install eclipse-sumo libsumo sumolib") from exc
    return sumo.SUMO_HOME


@dataclass(frozen=True)
class Building:
    name: str
    edge: str
    lane: str
    start_m: float
    end_m: float
    colour: tuple[int, int, int] = (128, 128, 128)
    xy: tuple[float, float] = (0.0, 0.0)


@dataclass
class RoadNetwork:
    folder: Path
    net_file: Path
    add_file: Path
    edges: list[str]
    turns: dict[str, dict[str, str]]  # edge -> skill -> next edge
    buildings: dict[str, Building]
    length_m: dict[str, float]
    shapes: dict[str, list[tuple[float, float]]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.building_on: dict[str, str] = {b.edge: b.name for b in self.buildings.values()}
        self.hops = {e: self._bfs(e) for e in self.edges}

    def _bfs(self, src: str) -> dict[str, int]:
        """Drive skills needed to *enter* each edge from the start of `src` (src itself: a loop)."""
        dist: dict[str, int] = {}
        queue = deque([(src, 0)])
        seen = set()
        while queue:
            e, d = queue.popleft()
            for nxt in self.turns.get(e, {}).values():
                if nxt not in dist:
                    dist[nxt] = d + 1
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append((nxt, d + 1))
        return dist

    def route_files(self) -> dict[int, Path]:
        d = self.folder / "routes"
        out = {}
        if d.is_dir():
            for p in d.glob("seed*.rou.xml"):
                try:
                    out[int(p.name[4:-8])] = p
                except ValueError:
                    continue
        return out


def load_network(folder: str | Path) -> RoadNetwork:
    """Read and check a network folder; NetworkError names what is missing or wrong."""
    import sumolib

    folder = Path(folder)
    if not folder.is_dir():
        raise NetworkError(f"network folder {folder} not found")
    nets = sorted(folder.glob("*.net.xml"))
    if len(nets) != 1:
        raise NetworkError(f"network folder {folder} must hold exactly one *.net.xml, found {len(nets)}")
    add = folder / "buildings.add.xml"
    if not add.is_file():
        raise NetworkError(f"network folder {folder} has no buildings.add.xml")
    validate.check_folder(folder, nets[0], add)  # what SUMO would execute or refuse, named
    try:
        net = sumolib.net.readNet(str(nets[0]), withInternal=False)
    except Exception as exc:  # sumolib raises bare exceptions on bad XML
        raise NetworkError(f"{nets[0]}: unreadable network: {exc}") from exc
    try:
        root = ET.parse(add).getroot()
    except ET.ParseError as exc:
        raise NetworkError(f"{add}: malformed XML: {exc}") from exc
    edges = sorted(e.getID() for e in net.getEdges() if e.getFunction() != "internal")
    turns: dict[str, dict[str, str]] = {}
    lengths, shapes = {}, {}
    for e in net.getEdges():
        if e.getFunction() == "internal":
            continue
        lengths[e.getID()] = e.getLength()
        shapes[e.getID()] = [tuple(p) for p in e.getShape()]
        t: dict[str, str] = {}
        for nxt, conns in sorted(e.getOutgoing().items(), key=lambda kv: kv[0].getID()):
            for c in conns:
                skill = SKILL_OF_DIRECTION.get(c.getDirection())
                if skill and skill not in t:
                    t[skill] = nxt.getID()
        turns[e.getID()] = t
    pois = {p.get("id"): p for p in root.iter("poi")}
    buildings: dict[str, Building] = {}
    for pa in root.iter("parkingArea"):
        name, lane = pa.get("id"), pa.get("lane", "")
        if not name:
            raise NetworkError(f"{add}: a parkingArea has no id")
        edge = lane.rsplit("_", 1)[0]
        if edge not in lengths:
            raise NetworkError(f"{add}: parkingArea {name!r} stands on lane {lane!r}, which is not in {nets[0].name}")
        if any(b.edge == edge for b in buildings.values()):
            other = next(b.name for b in buildings.values() if b.edge == edge)
            raise NetworkError(f"{add}: buildings {other!r} and {name!r} share edge {edge!r}; one per edge")
        try:
            start, end = float(pa.get("startPos", 0)), float(pa.get("endPos", lengths[edge]))
        except ValueError as exc:
            raise NetworkError(f"{add}: parkingArea {name!r}: bad startPos/endPos") from exc
        poi = pois.get(f"{name}_poi")
        colour, xy = (128, 128, 128), (0.0, 0.0)
        if poi is not None:
            try:
                colour = tuple(int(float(c)) for c in poi.get("color", "128,128,128").split(","))[:3]
                xy = (float(poi.get("x", 0)), float(poi.get("y", 0)))
            except ValueError:
                pass
        buildings[name] = Building(name, edge, lane, start, end, colour, xy)
    if len(buildings) < 2:
        raise NetworkError(f"{add}: needs at least two buildings (parkingArea elements), found {len(buildings)}")
    return RoadNetwork(folder, nets[0], add, edges, turns, buildings, lengths, shapes)


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "exrap-drive" / "routes"


def background_routes(net: RoadNetwork, seed: int, end_s: int, period: float) -> Path:
    """The background route file for a seed: the folder's own, else randomTrips (cached)."""
    own = net.route_files().get(seed)
    if own is not None:
        check_route_file(own)
        return own
    digest = hashlib.sha1(net.net_file.read_bytes()).hexdigest()[:12]
    out = _cache_dir() / digest / f"seed{seed}-p{period:g}-e{end_s}.rou.xml"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + f".{os.getpid()}.tmp.rou.xml")
    script = Path(sumo_home()) / "tools" / "randomTrips.py"
    cmd = [sys.executable, str(script), "-n", str(net.net_file), "-r", str(tmp), "-b", "0",
           "-e", str(end_s), "-p", str(period), "--seed", str(seed), "--min-distance", "300",
           "--validate", "-o", str(tmp.with_suffix(".trips.xml"))]
    r = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "SUMO_HOME": sumo_home()})
    if r.returncode != 0 or not tmp.is_file():
        raise NetworkError(f"randomTrips failed for {net.net_file}: {(r.stderr.strip().splitlines() or [''])[-1][-300:]}")
    tmp.with_suffix(".trips.xml").unlink(missing_ok=True)
    tmp.replace(out)
    return out


def check_route_file(path: Path) -> None:
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise NetworkError(f"route file {path} is unreadable: {exc}") from exc
    if root.tag != "routes":
        raise NetworkError(f"route file {path}: root element must be <routes>, got <{root.tag}>")
    validate.check_route_elements(path, root)
