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
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from exrap_drive.envs.sumo import validate
from exrap_drive.errors import NetworkError

SKILL_OF_DIRECTION = {"l": "turn_left", "L": "turn_left", "r": "turn_right", "R": "turn_right",
                      "s": "go_straight", "t": "turn_around"}
TURN_AROUND = "turn_around"
UNREACHABLE = 10_000  # skills, in the distance tables: "cannot get there"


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
    """The drivable part of a network and the distance tables the planners read.

    `edges` and `turns` are the largest strongly connected part of the skill graph (every edge
    the ego can reach and come back from); `dropped` lists the edges left out (dead ends
    without a turnaround, one-way exits), which background traffic still uses.
    """

    folder: Path
    net_file: Path
    add_file: Path
    edges: list[str]
    turns: dict[str, dict[str, str]]  # edge -> skill -> next edge
    buildings: dict[str, Building]
    length_m: dict[str, float]
    shapes: dict[str, list[tuple[float, float]]] = field(default_factory=dict)
    speed_mps: dict[str, float] = field(default_factory=dict)
    dropped: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.building_on: dict[str, str] = {b.edge: b.name for b in self.buildings.values()}
        self.index = {e: i for i, e in enumerate(self.edges)}
        self.skills_table = self._table(lambda e: 1.0)
        self.seen_from = {b: sorted({e for e in self.edges if self.sees(e, b)}) for b in self.buildings}
        self.visibility_skills = self._visibility(self.skills_table)

    @cached_property
    def seconds_table(self) -> np.ndarray:
        """Like skills_table, in seconds at the speed limits (built on first use: the planners
        count skills, so a run that never asks for seconds never pays for the table)."""
        return self._table(lambda e: self.length_m[e] / max(self.speed_mps.get(e, 13.89), 0.1))

    def _table(self, cost) -> np.ndarray:
        """[i, j]: the cost of entering edge j from the start of edge i, a skill at a time
        (a skill from e costs cost(e), the drive along e; [i, i] is the way round back to i).

        The skill graph is a networkx DiGraph; its all-pairs shortest paths come from scipy's
        compiled Dijkstra (one table per network, ~0.1 s for a 20x20 grid), then the first
        skill out of each edge is added in front.
        """
        import networkx as nx
        from scipy.sparse.csgraph import shortest_path

        g = nx.DiGraph()
        g.add_nodes_from(self.edges)
        g.add_weighted_edges_from((e, nxt, cost(nxt)) for e in self.edges for nxt in self.turns[e].values())
        # between[a, b]: entering a, then skills to enter b, paying each entered edge's drive
        # except the last; shifted to "pay the edge you leave" below.
        between = shortest_path(nx.to_scipy_sparse_array(g, nodelist=self.edges, weight="weight"),
                                method="D", directed=True)
        w = np.array([cost(e) for e in self.edges])
        between = between - w[None, :] + w[:, None]  # pay the edge left, not the edge entered
        np.fill_diagonal(between, 0.0)
        table = np.full((len(self.edges), len(self.edges)), np.inf)
        for e in self.edges:
            i = self.index[e]
            for nxt in self.turns[e].values():
                np.minimum(table[i], w[i] + between[self.index[nxt]], out=table[i])
        table[~np.isfinite(table)] = UNREACHABLE
        return table

    def sees(self, edge: str, building: str) -> bool:
        """A call is seen from the building's own edge and from the edges leading into the
        junction before it (the driver sees the edges out of the junction ahead)."""
        b_edge = self.buildings[building].edge
        return b_edge == edge or b_edge in self.turns.get(edge, {}).values()

    def _visibility(self, table: np.ndarray) -> dict[str, np.ndarray]:
        """building -> [i]: cost from the start of edge i until the building is in view (0 when
        it is in view from edge i)."""
        out = {}
        for b, edges in self.seen_from.items():
            cols = [self.index[e] for e in edges]
            v = table[:, cols].min(axis=1) if cols else np.full(len(self.edges), float(UNREACHABLE))
            v[cols] = 0.0
            out[b] = v
        return out

    def skills_to(self, src: str, dst: str) -> float:
        """Drive skills needed to enter `dst` from the start of `src` (src itself: a loop)."""
        i, j = self.index.get(src), self.index.get(dst)
        return float(UNREACHABLE) if i is None or j is None else float(self.skills_table[i, j])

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


def edge_skills(edge) -> dict[str, str]:
    """A sumolib edge's drive skills: skill -> the next edge it enters. Where two connections
    give the same skill (a left and a partial left), the next edge first by id wins."""
    t: dict[str, str] = {}
    for nxt, conns in sorted(edge.getOutgoing().items(), key=lambda kv: kv[0].getID()):
        for c in conns:
            skill = SKILL_OF_DIRECTION.get(c.getDirection())
            if skill and skill not in t:
                t[skill] = nxt.getID()
    return t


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
    lengths, shapes, speeds = {}, {}, {}
    for e in net.getEdges():
        if e.getFunction() == "internal":
            continue
        lengths[e.getID()] = e.getLength()
        speeds[e.getID()] = e.getSpeed()
        shapes[e.getID()] = [tuple(p) for p in e.getShape()]
        turns[e.getID()] = edge_skills(e)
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
    kept = drivable_part(turns)
    outside = sorted(b.name for b in buildings.values() if b.edge not in kept)
    if outside:
        raise NetworkError(
            f"{add}: building(s) {', '.join(outside)} stand on edges the ego cannot reach and leave "
            f"again with its skills (dead ends without a turnaround, one-way exits): move them onto "
            f"one of the {len(kept)} edges of the network's largest strongly connected part")
    dropped = [e for e in edges if e not in kept]
    drive_turns = {e: {z: n for z, n in turns[e].items() if n in kept} for e in edges if e in kept}
    return RoadNetwork(folder, nets[0], add, [e for e in edges if e in kept], drive_turns, buildings,
                       lengths, shapes, speeds, dropped)


def drivable_part(turns: dict[str, dict[str, str]]) -> set[str]:
    """The largest strongly connected set of edges under the skills (ties: the one holding the
    smallest edge id, so the choice is deterministic)."""
    import networkx as nx

    g = nx.DiGraph()
    g.add_nodes_from(turns)
    g.add_edges_from((e, n) for e, t in turns.items() for n in t.values())
    parts = list(nx.strongly_connected_components(g))
    return set(max(parts, key=lambda c: (len(c), [-ord(ch) for ch in min(c)]))) if parts else set()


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
