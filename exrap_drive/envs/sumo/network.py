"""Network folders: reading, validating and the road topology the skills drive on.

A folder holds exactly one `*.net.xml` (or `*.net.xml.gz`), a `buildings.add.xml` with one
`parkingArea` per building (its `id` is the building's name; at most one building per edge)
and a `poi` per building for display, optionally `routes/seed<N>.rou.xml` background-traffic
files, and, when `exrap-drive network` made it, `provenance.json`. Nothing here assumes grid
ids or a fixed set of buildings; the skill graph comes from `skills.build_skill_graph`.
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
from exrap_drive.envs.sumo.install import sumo_home
from exrap_drive.envs.sumo.skills import TURN_AROUND, VCLASS, build_skill_graph, is_road
from exrap_drive.errors import NetworkError

__all__ = ["TURN_AROUND", "VCLASS", "Building", "RoadNetwork", "load_network", "net_files"]
UNREACHABLE = 10_000  # skills, in the distance tables: "cannot get there"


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

    `edges` are the decision edges (`skills.py`) of the largest strongly connected part of the
    skill graph (every edge the ego can reach and come back from); `turns[e][z]` is the
    decision edge skill z ends on and `paths[e][z]` the SUMO edges it drives there (both ends
    included; more than two where it drives through short edges, `through`). `dropped` lists
    the edges the ego's vehicle class may drive that are left out (dead ends without a
    turnaround, one-way exits), `closed` those it may not drive (bus lanes, rails, footpaths);
    background traffic still uses both. `shapes` holds every road edge, for pictures.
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
    paths: dict[str, dict[str, tuple[str, ...]]] = field(default_factory=dict)
    through: list[str] = field(default_factory=list)
    closed: list[str] = field(default_factory=list)
    lost: list[tuple[str, str]] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not self.paths:  # a network built by hand (tests): every skill is one connection
            self.paths = {e: {z: (e, n) for z, n in t.items()} for e, t in self.turns.items()}
        self.building_on: dict[str, str] = {b.edge: b.name for b in self.buildings.values()}
        self.index = {e: i for i, e in enumerate(self.edges)}
        self.through_set = set(self.through)
        self._columns: dict[tuple[str, str], np.ndarray] = {}
        self.seen_from = {b: sorted({e for e in self.edges if self.sees(e, b)}) for b in self.buildings}
        self.visibility_skills = self._visibility()

    # -- distances ---------------------------------------------------------------------------
    def _cost(self, kind: str) -> np.ndarray:
        if kind == "skills":
            return np.ones(len(self.edges))
        return np.array([self.length_m[e] / max(self.speed_mps.get(e, 13.89), 0.1) for e in self.edges])

    @cached_property
    def _successors(self) -> tuple[np.ndarray, np.ndarray]:
        """(i, j) for every skill from edge i to edge j, in one pair of arrays."""
        # one arc per (edge, next edge): two skills onto one edge are one way there (a sparse
        # matrix would add their weights)
        pairs = sorted({(self.index[e], self.index[n]) for e in self.edges for n in self.turns[e].values()})
        a = np.array(pairs, dtype=np.int64).reshape(-1, 2)
        return a[:, 0], a[:, 1]

    def columns(self, targets: list[str], kind: str = "skills") -> dict[str, np.ndarray]:
        """target -> [i]: the cost of entering the target edge from the start of edge i, a skill
        at a time (a skill from e costs cost(e), the drive along e; [t, t] is the way round back
        to t); "skills" counts skills, "seconds" drives at the speed limits.

        One reverse Dijkstra per target over the skill graph (scipy's compiled csgraph), then
        the first skill out of each edge in front: the cost grows with the buildings and the
        edges they are seen from, not with the square of the network (a city's table of all
        pairs would not fit in memory). Cached per target.
        """
        todo = [t for t in dict.fromkeys(targets) if (t, kind) not in self._columns]
        if todo:
            from scipy.sparse import csr_matrix
            from scipy.sparse.csgraph import dijkstra

            w = self._cost(kind)
            src, dst = self._successors
            n = len(self.edges)
            # reversed: an arc j -> i for each skill i -> j, weighted by the cost of entering j
            rev = csr_matrix((w[dst], (dst, src)), shape=(n, n))
            idx = [self.index[t] for t in todo]
            dist = np.atleast_2d(dijkstra(rev, directed=True, indices=idx))  # dist[k, a] = cost a -> t_k
            for k, (t, j) in enumerate(zip(todo, idx)):
                # between[a] = dist(a, t) - w[t] + w[a]: pay the edge left, not the edge entered
                between = dist[k] - w[j] + w
                between[j] = 0.0
                col = np.full(n, np.inf)
                np.minimum.at(col, src, w[src] + between[dst])
                col[~np.isfinite(col)] = UNREACHABLE
                self._columns[(t, kind)] = col
        return {t: self._columns[(t, kind)] for t in targets}

    def sees(self, edge: str, building: str) -> bool:
        """A call is seen from the building's own edge and from the edges whose skills lead
        onto it (the driver sees the edges out of the junction ahead)."""
        b_edge = self.buildings[building].edge
        return b_edge == edge or b_edge in self.turns.get(edge, {}).values()

    def _visibility(self) -> dict[str, np.ndarray]:
        """building -> [i]: skills from the start of edge i until the building is in view (0
        when it is in view from edge i)."""
        out = {}
        cols_of = self.columns([e for edges in self.seen_from.values() for e in edges]
                               + [b.edge for b in self.buildings.values()])
        for b, edges in self.seen_from.items():
            cols = [self.index[e] for e in edges]
            if cols:
                v = np.min(np.stack([cols_of[e] for e in edges], axis=1), axis=1)
            else:
                v = np.full(len(self.edges), float(UNREACHABLE))
            v[cols] = 0.0
            out[b] = v
        return out

    def skills_to(self, src: str, dst: str) -> float:
        """Drive skills needed to enter `dst` from the start of `src` (src itself: a loop)."""
        i = self.index.get(src)
        if i is None or dst not in self.index:
            return float(UNREACHABLE)
        col = self._columns.get((dst, "skills"))
        if col is None:
            col = self.columns([dst])[dst]
        return float(col[i])

    def seconds_to(self, src: str, dst: str) -> float:
        """Like skills_to, in seconds driven at the speed limits (the planners count skills)."""
        i = self.index.get(src)
        if i is None or dst not in self.index:
            return float(UNREACHABLE)
        return float(self.columns([dst], "seconds")[dst][i])

    def continuation(self, edge: str) -> str:
        """The skill a route goes on with past `edge` while no skill has been chosen there yet:
        the one onto the next edge first by id."""
        t = self.turns[edge]
        return min(t, key=lambda z: (t[z], z))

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


def net_files(folder: Path) -> list[Path]:
    """The network files of a folder: `*.net.xml` and `*.net.xml.gz`."""
    return sorted([*folder.glob("*.net.xml"), *folder.glob("*.net.xml.gz")])


ROAD_CLASSES = ("passenger", "bus", "truck", "delivery", "taxi", "motorcycle", "emergency")


def load_network(folder: str | Path) -> RoadNetwork:
    """Read and check a network folder; NetworkError names what is missing or wrong."""
    import sumolib

    folder = Path(folder)
    if not folder.is_dir():
        raise NetworkError(f"network folder {folder} not found")
    nets = net_files(folder)
    if len(nets) != 1:
        raise NetworkError(f"network folder {folder} must hold exactly one *.net.xml (or *.net.xml.gz),"
                           f" found {len(nets)}")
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
    graph = build_skill_graph(net, VCLASS)
    lengths, shapes, speeds = {}, {}, {}
    for e in net.getEdges():
        if not is_road(e):
            continue
        lengths[e.getID()] = e.getLength()
        speeds[e.getID()] = e.getSpeed()
        if any(e.allows(v) for v in ROAD_CLASSES):  # no rails, waterways or footpaths in pictures
            shapes[e.getID()] = [tuple(p) for p in e.getShape()]
    buildings = _read_buildings(add, root, nets[0], lengths)
    kept = drivable_part(graph.turns)
    outside = sorted(b.name for b in buildings.values() if b.edge not in kept)
    if outside:
        where = {b.name: _why_not(b.edge, graph, kept) for b in buildings.values() if b.name in outside}
        raise NetworkError(
            f"{add}: building(s) {', '.join(f'{n} ({where[n]})' for n in outside)} stand where the ego cannot "
            f"stop and leave again with its skills: move them onto one of the {len(kept)} edges of the "
            f"network's largest strongly connected part (`exrap-drive network` places buildings there)")
    edges = sorted(kept)
    dropped = sorted(e for e in graph.turns if e not in kept)
    drive_turns = {e: {z: n for z, n in graph.turns[e].items() if n in kept} for e in edges}
    drive_paths = {e: {z: graph.paths[e][z] for z in drive_turns[e]} for e in edges}
    through = sorted({x for t in drive_paths.values() for p in t.values() for x in p[1:-1]})
    return RoadNetwork(folder, nets[0], add, edges, drive_turns, buildings, lengths, shapes, speeds, dropped,
                       drive_paths, through, sorted(graph.closed), [x for x in graph.lost if x[0] in kept])


def _why_not(edge: str, graph, kept: set[str]) -> str:
    if edge in graph.closed:
        return f"edge {edge!r} is closed to {VCLASS} cars"
    if edge in graph.through:
        return f"edge {edge!r} is too short to stop on: skills drive through it"
    if edge not in graph.turns:
        return f"edge {edge!r} is shorter than a stop needs"
    return f"edge {edge!r} cannot be reached and left again"


def _read_buildings(add: Path, root, net_path: Path, lengths: dict[str, float]) -> dict[str, Building]:
    pois = {p.get("id"): p for p in root.iter("poi")}
    buildings: dict[str, Building] = {}
    for pa in root.iter("parkingArea"):
        name, lane = pa.get("id"), pa.get("lane", "")
        if not name:
            raise NetworkError(f"{add}: a parkingArea has no id")
        edge = lane.rsplit("_", 1)[0]
        if edge not in lengths:
            raise NetworkError(f"{add}: parkingArea {name!r} stands on lane {lane!r}, which is not in {net_path.name}")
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
    return buildings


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
        last = (r.stderr.strip().splitlines() or [""])[-1][-300:]
        raise NetworkError(f"randomTrips failed for {net.net_file}: {last}")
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
