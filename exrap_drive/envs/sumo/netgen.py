"""Make a network folder from any SUMO network, and regenerate the shipped ones.

    exrap-drive network SOURCE --out DIR [--buildings N] [--names colours|osm|a,b,...]
                        [--center X,Y --radius M | --max-skills K] [--seed S] [--licence FILE]
    exrap-drive network --builtin [grid5x5|grid4x4|irregular|all] [--out networks]
    python -m exrap_drive.envs.sumo.netgen          # the same as --builtin all

SOURCE is one of:

- an OpenStreetMap extract (`.osm`, `.osm.xml`, `.osm.gz`, `.osm.xml.gz`), converted by
  netconvert with the options in `OSM_NETCONVERT` (a delivery car's roads: no footpaths,
  rails or waterways; junction clusters joined; roundabouts, ramps and signals guessed; no
  turnarounds but at dead ends);
- a SUMO network (`.net.xml`, `.net.xml.gz`), copied;
- a SUMO scenario (`.sumocfg`): its network, and its route and additional files (signal
  programs, vehicle types, bus stops) under `demand/`, for `[traffic] routes` and
  `additional`; a file that writes output (detectors) or is missing is left out and said so.

Buildings (the policy, `place_buildings`): only on decision edges (skills.py) of the part the
ego can reach and leave, at least `MIN_BUILDING_EDGE_M` long, with a parking bay on the
rightmost lane a car may use; kept within a district, either a centre and radius [m, the
network's coordinates] or at most K drive skills between any two buildings (both ways; the
default, K = `DEFAULT_MAX_SKILLS`, about what the 5x5 grid's buildings are apart); and spread
as far apart as the district allows (farthest-point sampling over skill distances, from the
start that spreads them most). Names are colours by default; `osm` names them after the shops
and amenities of the extract (the kind, `bakery`, `pharmacy`, each once), standing at the
decision edge nearest each; or a list.

The folder gets `provenance.json`: the source and its sha256, the exact command, the
netconvert call, the licence (given, or a LICENSE file beside the source), and what was left
out and why (edges the car may not drive, edges it could not leave again, files dropped).
"""

from __future__ import annotations

import argparse
import contextlib
import gzip
import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from exrap_drive.envs.sumo import validate
from exrap_drive.envs.sumo.install import sumo_home
from exrap_drive.envs.sumo.network import drivable_part, net_files
from exrap_drive.envs.sumo.skills import VCLASS, build_skill_graph, is_road
from exrap_drive.errors import NetworkError
from exrap_drive.safeio import TMP_SUFFIX

COLOURS = {"green": "0,160,0", "red": "220,0,0", "blue": "0,0,220", "yellow": "230,200,0",
           "white": "255,255,255", "black": "20,20,20", "orange": "255,140,0",
           "purple": "140,0,160", "cyan": "0,200,200", "brown": "140,80,20", "pink": "255,120,180",
           "grey": "128,128,128", "lime": "140,230,0", "navy": "0,0,110", "teal": "0,120,120",
           "maroon": "120,0,0"}
NAME_RE = re.compile(r"^[a-z][a-z0-9]{1,30}$")
RESERVED = {"building", "buildings", "goods", "ego", "car", "vehicle", "the", "it", "its", "other", "one",
            "any", "every", "each", "all", "same"}

DEFAULT_BUILDINGS = 5
DEFAULT_MAX_SKILLS = 10  # grid5x5's eight buildings stand 2-9 skills apart
MIN_BUILDING_EDGE_M = 70.0  # the ego enters, is still before the bay, stops, and leaves on the edge
BAY_M = 25.0  # parking bay length [m]
AMENITY_RADIUS_M = 150.0  # a shop further than this from every candidate edge is not used

# netconvert for an OpenStreetMap extract: the roads a delivery car drives, as the SUMO
# documentation's osm import recommends (typemap default, ramps/roundabouts/signals guessed,
# junction clusters joined), no turnarounds except at dead ends (as on real streets).
OSM_NETCONVERT = ["--geometry.remove", "--roundabouts.guess", "--ramps.guess", "--junctions.join",
                  "--tls.guess-signals", "--tls.discard-simple", "--tls.join", "--tls.default-type", "actuated",
                  "--remove-edges.isolated", "--keep-edges.by-vclass", "passenger,bus,truck,delivery",
                  "--no-turnarounds.except-deadend", "--output.street-names", "--osm.all-attributes",
                  "--no-warnings"]
OSM_SUFFIXES = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz")
NET_SUFFIXES = (".net.xml", ".net.xml.gz")



@dataclass
class Made:
    """What `make_folder` did, for the command's output and provenance."""

    folder: Path
    buildings: dict[str, str]  # name -> edge
    provenance: dict = field(default_factory=dict)


def kind_of(source: Path) -> str:
    name = source.name.lower()
    if name.endswith(OSM_SUFFIXES):
        return "osm"
    if name.endswith(NET_SUFFIXES):
        return "net"
    if name.endswith(".sumocfg"):
        return "sumocfg"
    raise NetworkError(f"{source}: not an OpenStreetMap extract ({', '.join(OSM_SUFFIXES)}), a SUMO network"
                       f" ({', '.join(NET_SUFFIXES)}) or a SUMO scenario (.sumocfg)")


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _bin(tool: str) -> str:
    return str(Path(sumo_home()) / "bin" / tool)


def _strip_header(path: Path) -> None:
    """netconvert and netgenerate write a comment with a timestamp and paths: drop it, so the
    same input makes the same bytes."""
    text = path.read_text(encoding="utf-8")
    path.write_text(re.sub(r"<!-- generated on .*?-->\s*", "", text, count=1, flags=re.S), encoding="utf-8")


def _netconvert_osm(source: Path, net: Path, extra: list[str]) -> list[str]:
    cmd = [_bin("netconvert"), "--osm-files", str(source), *OSM_NETCONVERT, *extra, "-o", str(net)]
    r = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL, env=_tool_env())
    if r.returncode != 0 or not net.is_file():
        last = [ln for ln in (r.stderr + r.stdout).splitlines() if ln.strip()]
        raise NetworkError(f"{source}: netconvert could not convert it: {(last or ['no output'])[-1][:300]}")
    _strip_header(net)
    return ["netconvert", "--osm-files", source.name, *OSM_NETCONVERT, *extra, "-o", net.name]


def _read_sumocfg(cfg: Path) -> tuple[Path, list[Path], list[Path], list[dict]]:
    """A .sumocfg's network, route files and additional files (paths relative to it)."""
    try:
        root = ET.parse(cfg).getroot()
    except (ET.ParseError, OSError) as exc:
        raise NetworkError(f"{cfg}: not a readable SUMO configuration: {exc}") from None

    def values(tag: str, many: bool = True) -> list[str]:
        out = []
        for el in root.iter(tag):  # SUMO splits file lists at commas; one file name may hold a space
            v = (el.get("value") or "").strip()
            out += [x.strip() for x in v.split(",") if x.strip()] if many else ([v] if v else [])
        return out

    nets = values("net-file", many=False)
    if len(nets) != 1:
        raise NetworkError(f"{cfg}: <net-file> must name one network, found {len(nets)}")
    dropped = []
    routes, adds = [], []
    for tag, into in (("route-files", routes), ("additional-files", adds)):
        for v in values(tag):
            p = (cfg.parent / v).resolve()
            if p.is_file():
                into.append(p)
            else:
                dropped.append({"file": v, "why": f"named in <{tag}> but not found beside {cfg.name}"})
    return (cfg.parent / nets[0]).resolve(), routes, adds, dropped


def _copy_traffic(files: list[Path], kind: str, into: Path, edges: set[str], dropped: list[dict]) -> list[str]:
    """Route files and additional files of a scenario, checked: what writes output or pulls in
    other files is left out (detectors: `<e1Detector file=...>`), with the reason."""
    kept = []
    for src in files:
        root = validate._parse(src, f"{kind} file")
        try:
            if kind == "route":
                validate.check_route_edges(src, edges)
            else:
                validate.check_traffic_additional(src, root)
        except NetworkError as exc:
            dropped.append({"file": src.name, "why": str(exc).split(": ", 1)[-1][:200]})
            continue
        name = src.name[:-3] if src.name.endswith(".gz") else src.name
        if "," in name:
            dropped.append({"file": src.name, "why": "its name holds a comma, which SUMO's file lists split at"})
            continue
        k = 2
        while (into / name).exists():  # two files of one name from different folders
            stem = src.name[:-3] if src.name.endswith(".gz") else src.name
            name = f"{k}-{stem}"
            k += 1
        into.mkdir(parents=True, exist_ok=True)
        if src.name.endswith(".gz"):
            with gzip.open(src, "rb") as f:
                (into / name).write_bytes(f.read())
        else:
            shutil.copyfile(src, into / name)
        kept.append(f"{into.name}/{name}")
    return kept


# -- buildings ----------------------------------------------------------------------------------
@dataclass
class Candidate:
    edge: str
    lane: str
    length_m: float
    mid: tuple[float, float]


def candidates(net_obj, kept: set[str]) -> list[Candidate]:
    """Edges a building may stand on: decision edges the ego can reach and leave, long enough
    for a bay (MIN_BUILDING_EDGE_M), with a lane a car may park from."""
    import sumolib

    out = []
    for eid in sorted(kept):
        e = net_obj.getEdge(eid)
        if e.getLength() < MIN_BUILDING_EDGE_M:
            continue
        lanes = [ln for ln in e.getLanes() if ln.allows(VCLASS)]
        if not lanes:
            continue
        lane = min(lanes, key=lambda ln: ln.getIndex())  # the rightmost a car may use
        mid = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), lane.getLength() / 2)
        out.append(Candidate(eid, lane.getID(), lane.getLength(), (float(mid[0]), float(mid[1]))))
    return out


def skill_distances(turns: dict[str, dict[str, str]], cands: list[str]):
    """[a, b]: drive skills from candidate edge a until edge b is entered (numpy), the planners'
    count (`RoadNetwork.skills_to`): each arc of the skill graph is one skill."""
    import numpy as np
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    nodes = sorted(turns)
    index = {e: i for i, e in enumerate(nodes)}
    arcs = sorted({(index[e], index[n]) for e in nodes for n in turns[e].values() if n in index})  # one each
    src, dst = [a for a, _ in arcs], [b for _, b in arcs]
    g = csr_matrix((np.ones(len(src)), (src, dst)), shape=(len(nodes), len(nodes)))
    idx = [index[c] for c in cands]
    # skills from a to b as RoadNetwork.skills_to counts them; 0 on the diagonal (no distance to itself)
    return dijkstra(g, directed=True, indices=idx)[:, idx]


def spread(dist, n: int, allowed=None, max_pair: float | None = None, starts: list[int] | None = None):
    """Farthest-point sampling of n indices over a symmetric distance matrix: from each start,
    add the index farthest from those chosen (ties: the lowest), within `max_pair` of every one
    chosen; the set with the largest smallest gap wins. None if no start reaches n."""
    import numpy as np

    m = dist.shape[0]
    ok = np.ones(m, bool) if allowed is None else np.asarray(allowed, bool)
    best, best_gap = None, -1.0
    for s in starts if starts is not None else range(m):
        if not ok[s]:
            continue
        chosen = [s]
        near = dist[s].copy()
        far = dist[s].copy()
        while len(chosen) < n:
            cand = ok.copy()
            cand[chosen] = False
            if max_pair is not None:
                cand &= far <= max_pair
            if not cand.any():
                break
            score = np.where(cand, near, -np.inf)
            k = int(np.argmax(score))
            chosen.append(k)
            near = np.minimum(near, dist[k])
            far = np.maximum(far, dist[k])
        if len(chosen) == n:
            gap = float(min(dist[a, b] for i, a in enumerate(chosen) for b in chosen[i + 1:])) if n > 1 else 0.0
            if gap > best_gap:
                best, best_gap = chosen, gap
    return best


def _tool_env() -> dict:
    """SUMO's tools with SUMO_HOME and the PROJ database eclipse-sumo ships (else PROJ warns)."""
    home = sumo_home()
    proj = Path(home) / "data" / "proj"
    return {**os.environ, "SUMO_HOME": home, **({"PROJ_DATA": str(proj), "PROJ_LIB": str(proj)}
                                                 if proj.is_dir() else {})}


def osm_amenities(osm: Path, net: Path) -> list[tuple[str, float, float]]:
    """(kind, x, y) of the shops and amenities of an OpenStreetMap extract in the network's
    coordinates: SUMO's polyconvert projects them as netconvert projected the roads (points,
    and outlines at their centre), in id order."""
    out_file = net.with_name("amenities.tmp.xml")
    typemap = Path(sumo_home()) / "data" / "typemap" / "osmPolyconvert.typ.xml"
    cmd = [_bin("polyconvert"), "--net-file", str(net), "--osm-files", str(osm), "--type-file", str(typemap),
           "--osm.keep-full-type", "--no-warnings", "-o", str(out_file)]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL, env=_tool_env(),
                           timeout=600)
        if r.returncode != 0 or not out_file.is_file():
            return []
        root = ET.parse(out_file).getroot()
    except (OSError, subprocess.TimeoutExpired, ET.ParseError):
        return []
    finally:
        out_file.unlink(missing_ok=True)
    found = []
    for el in root:
        kind = el.get("type") or ""
        head, _, value = kind.partition(".")
        if head not in ("shop", "amenity") or not value:
            continue
        try:
            if el.tag == "poi":
                x, y = float(el.get("x")), float(el.get("y"))
            else:
                pts = [tuple(map(float, q.split(","))) for q in (el.get("shape") or "").split()]
                x, y = sum(q[0] for q in pts) / len(pts), sum(q[1] for q in pts) / len(pts)
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        found.append((el.get("id") or "", value, x, y))
    return [(v, x, y) for _id, v, x, y in sorted(found, key=lambda f: (len(f[0]), f[0]))]


def osm_name(kind: str) -> str | None:
    name = re.sub(r"[^a-z]", "", kind.lower())
    return name if NAME_RE.match(name) and name not in RESERVED and name not in COLOURS else None


def place_buildings(net_obj, turns: dict[str, dict[str, str]], n: int, names: list[str] | None = None,
                    center: tuple[float, float] | None = None, radius_m: float | None = None,
                    max_skills: float | None = None, amenities: list[tuple[str, float, float]] | None = None,
                    seed: int = 0) -> tuple[dict[str, Candidate], dict]:
    """The building policy (module docstring) over the drivable part's skills `turns`.
    Returns name -> candidate and what was decided."""
    import numpy as np

    cands = candidates(net_obj, set(turns))
    if center is not None:
        cands = [c for c in cands if math.dist(c.mid, center) <= radius_m]
    if len(cands) < n:
        where = f" within {radius_m:g} m of {center}" if center is not None else ""
        raise NetworkError(f"only {len(cands)} edge(s){where} can hold a building (a decision edge of at least "
                           f"{MIN_BUILDING_EDGE_M:g} m that the ego can reach and leave), {n} asked for")
    kinds: list[str | None] = [None] * len(cands)
    if amenities:
        by_kind: dict[str, int] = {}
        for kind, x, y in amenities:
            name = osm_name(kind)
            if name is None or name in by_kind:
                continue
            i = min(range(len(cands)), key=lambda j: (math.dist(cands[j].mid, (x, y)), cands[j].edge))
            if math.dist(cands[i].mid, (x, y)) <= AMENITY_RADIUS_M and kinds[i] is None:
                kinds[i] = name
                by_kind[name] = i
    ids = [c.edge for c in cands]
    d = skill_distances(turns, ids)
    pair = np.maximum(d, d.T)  # both ways
    allowed = None
    if amenities is not None:
        allowed = [k is not None for k in kinds]
        if sum(allowed) < n:
            allowed = None  # too few shops: colours fill in
    limit = None if center is not None else (max_skills if max_skills is not None else DEFAULT_MAX_SKILLS)
    rng = np.random.default_rng(seed)
    starts = list(range(len(ids))) if len(ids) <= 400 else sorted(rng.choice(len(ids), 400, replace=False).tolist())
    chosen = spread(pair, n, allowed, limit, starts)
    if chosen is None and allowed is not None:
        allowed = None
        chosen = spread(pair, n, None, limit, starts)
    if chosen is None:
        raise NetworkError(f"no {n} building edges lie within {limit:g} skills of each other (both ways) among the "
                           f"{len(ids)} that can hold one: ask for fewer buildings, a larger --max-skills, or a "
                           "--center and --radius")
    chosen = sorted(chosen, key=lambda i: ids[i])
    given = names is not None
    if names is None:
        if allowed is not None:
            names = [kinds[i] for i in chosen]
        else:
            names = list(COLOURS)[:n]
            if n > len(COLOURS):
                names += [f"building{k}" for k in range(len(COLOURS) + 1, n + 1)]
    out = {name: cands[i] for name, i in zip(names, chosen)}
    gaps = [pair[a, b] for k, a in enumerate(chosen) for b in chosen[k + 1:]]
    return out, {"candidates": len(ids), "max_skills": limit, "center": center, "radius_m": radius_m,
                 "skills_apart": [float(min(gaps)), float(max(gaps))] if gaps else [0.0, 0.0],
                 "names": "osm" if allowed is not None and amenities else ("given" if given else "colours")}


def write_buildings(folder: Path, net_obj, placed: dict[str, str | Candidate]) -> Path:
    """buildings.add.xml: a parkingArea (bay) and a coloured poi per building. The bay lies
    mid-edge on the rightmost lane a car may use (45 % along on the generated grids), with room
    before it to be entered and after it to leave."""
    import sumolib

    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<additional>"]
    for b, where in placed.items():
        edge = where if isinstance(where, str) else where.edge
        e = net_obj.getEdge(edge)
        lane = min((ln for ln in e.getLanes() if ln.allows(VCLASS)), key=lambda ln: ln.getIndex())
        length = lane.getLength()
        start = 0.45 * length
        if start + BAY_M > length - 10.0:
            start = max(0.0, (length - BAY_M) / 2)
        end = start + BAY_M
        x, y = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), start + BAY_M / 2)
        lines.append(f'    <parkingArea id="{b}" lane="{lane.getID()}" startPos="{start:.2f}" '
                     f'endPos="{end:.2f}" roadsideCapacity="2" friendlyPos="true"/>')
        lines.append(f'    <poi id="{b}_poi" type="building" color="{COLOURS.get(b, "128,128,128")}" x="{x + 12:.2f}" '
                     f'y="{y + 12:.2f}" width="14" height="14" layer="5"/>')
    lines.append("</additional>")
    path = folder / "buildings.add.xml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _licence_of(source: Path, given: str | None) -> dict | None:
    """The licence: a file given or found beside the source (copied as LICENSE*, never under a
    name the folder uses itself), or a name."""

    def found(p: Path) -> dict:
        name = p.name if p.name.upper().startswith(("LICEN", "COPYING")) and not p.name.endswith(
            (".xml", ".gz", ".json")) else f"LICENSE-{re.sub(r'[^A-Za-z0-9_.-]', '_', p.stem)}.txt"
        return {"file": name, "from": p.name, "text_sha256": sha256(p), "_copy": str(p)}

    if given:
        p = Path(given)
        if p.is_file():
            return found(p)
        if p.exists():
            raise NetworkError(f"--licence {given}: not a regular file")
        return {"name": given}
    for d in (source.parent, source.parent.parent):
        for p in sorted(d.glob("LICEN[CS]E*")):
            if p.is_file():
                return found(p)
    return None


def make_folder(source: str | Path, out: str | Path, buildings: int = DEFAULT_BUILDINGS,
                names: str | list[str] = "colours", center: tuple[float, float] | None = None,
                radius_m: float | None = None, max_skills: float | None = None, seed: int = 0,
                licence: str | None = None, command: str | None = None,
                netconvert_options: list[str] | None = None) -> Made:
    """Make a network folder at `out` (which must not exist, or be empty) from `source`.
    NetworkError (exit 2) for what cannot become a delivery world, with nothing left at `out`."""

    source, out = Path(source), Path(os.path.normpath(os.path.abspath(out)))
    if not source.exists():
        raise NetworkError(f"{source}: not found")
    if not source.is_file():
        raise NetworkError(f"{source}: not a file")
    kind = kind_of(source)
    if buildings < 2:
        raise NetworkError(f"--buildings must be at least 2, got {buildings}")
    if (center is None) != (radius_m is None):
        raise NetworkError("--center and --radius go together")
    if center is not None and max_skills is not None:
        raise NetworkError("give a district as --center and --radius, or as --max-skills, not both")
    given_names = None
    if isinstance(names, list) or (names not in ("colours", "osm")):
        given_names = names if isinstance(names, list) else [x.strip() for x in names.split(",") if x.strip()]
        bad = [x for x in given_names if not NAME_RE.match(x) or x in RESERVED]
        if bad or len(set(given_names)) != len(given_names):
            raise NetworkError(f"--names: {', '.join(bad) or 'duplicates'}: names are distinct lower-case words "
                               "(letters, then letters or digits), not one of " + ", ".join(sorted(RESERVED)))
        if len(given_names) != buildings:
            raise NetworkError(f"--names gives {len(given_names)} names for {buildings} buildings")
    if names == "osm" and kind != "osm":
        raise NetworkError("--names osm needs an OpenStreetMap extract as SOURCE")
    if out.is_symlink():
        raise NetworkError(f"--out {out} is a link; give a folder of your own")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise NetworkError(f"{out} exists and is not an empty folder; choose another --out")
    if "," in str(out.resolve()):
        raise NetworkError(f"--out {out}: a path with a comma cannot be given to SUMO (it splits file lists at"
                           " commas); choose another")
    name = out.resolve().name
    made_dirs = []  # folders made here for --out, removed again if the command fails
    up = out.resolve().parent
    while not up.exists():
        made_dirs.append(up)
        up = up.parent
    try:
        out.resolve().parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=out.resolve().parent, prefix=f".{name}.", suffix=TMP_SUFFIX))
    except OSError as exc:
        raise NetworkError(f"--out {out}: cannot write there ({exc.strerror or exc})") from None
    try:
        try:
            made = _make(source, kind, tmp, name, buildings, names, given_names, center, radius_m, max_skills,
                         seed, licence, command, netconvert_options or [])
        except NetworkError as exc:  # say --out, never the folder being made beside it
            raise NetworkError(str(exc).replace(str(tmp), str(out))) from None
        if out.exists():  # an empty folder given (`.` included): the files move in
            for p in sorted(tmp.iterdir()):
                p.rename(out / p.name)
            tmp.rmdir()
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        for d in made_dirs:
            with contextlib.suppress(OSError):
                d.rmdir()
        raise
    made.folder = out
    return made


def _make(source, kind, tmp, name, n, names, given_names, center, radius_m, max_skills, seed, licence,
          command, nc_extra) -> Made:
    import sumolib

    dropped_files: list[dict] = []
    net = tmp / f"{name}.net.xml"
    prov: dict = {"source": {"file": source.name, "kind": kind, "sha256": sha256(source)},
                  "command": command or "", "made_with": {"sumo": _sumo_version()}}
    routes: list[str] = []
    adds: list[str] = []
    if kind == "osm":
        prov["netconvert"] = _netconvert_osm(source, net, nc_extra)
    else:
        net_src = source
        if kind == "sumocfg":
            net_src, route_files, add_files, dropped_files = _read_sumocfg(source)
            if not net_src.is_file():
                raise NetworkError(f"{source}: its network {net_src.name} is not found")
            prov["source"]["files"] = [{"file": p.name, "sha256": sha256(p)} for p in [net_src, *route_files,
                                                                                   *add_files]]
        if net_src.name.endswith(".gz"):
            net = tmp / f"{name}.net.xml.gz"
        validate.check_net(net_src)  # errors name the file the user gave, not the copy
        shutil.copyfile(net_src, net)
    edges, _lanes = validate.check_net(net)
    try:
        net_obj = sumolib.net.readNet(str(net), withInternal=False)
    except Exception as exc:  # noqa: BLE001 (sumolib raises bare exceptions on bad XML)
        raise NetworkError(f"{source}: unreadable network: {exc}") from None
    normal = [e.getID() for e in net_obj.getEdges() if is_road(e)]
    try:
        graph = build_skill_graph(net_obj)
    except (IndexError, KeyError, ValueError, TypeError, AttributeError) as exc:
        raise NetworkError(f"{source}: not a network SUMO can drive ({type(exc).__name__}: {exc})") from None
    kept = drivable_part(graph.turns)
    if not graph.turns or not kept:
        raise NetworkError(f"{source}: no drivable edges for a passenger car (of {len(normal)} edges, "
                           f"{len(graph.closed)} closed to cars)")
    if kind == "sumocfg":
        routes = _copy_traffic(route_files, "route", tmp / "demand", edges, dropped_files)
        adds = _copy_traffic(add_files, "additional", tmp / "demand", edges, dropped_files)
    drive_turns = {e: {z: x for z, x in graph.turns[e].items() if x in kept} for e in kept}
    through = {x for e in kept for z, path in graph.paths[e].items() if path[-1] in kept for x in path[1:-1]}
    amen = osm_amenities(source, net) if names == "osm" else None
    try:
        placed, decided = place_buildings(net_obj, drive_turns, n, given_names, center, radius_m, max_skills,
                                          amen, seed)
    except NetworkError as exc:
        raise NetworkError(f"{source}: {exc}") from None
    write_buildings(tmp, net_obj, placed)
    lic = _licence_of(source, licence)
    if lic and "_copy" in lic:
        shutil.copyfile(lic.pop("_copy"), tmp / lic["file"])
    prov["licence"] = lic or "unknown: say where the source came from and under what terms before sharing"
    prov["buildings"] = {b: c.edge for b, c in placed.items()} | {"_policy": decided}
    prov["edges"] = {"in_network": len(normal), "decision": len(graph.turns), "driven": len(kept),
                     "through_inside_skills": len(through), "closed_to_cars": len(graph.closed)}
    prov["left_out"] = {
        "closed_to_cars": {"count": len(graph.closed), "why": "no lane a passenger car may use (bus lanes, "
                           "rails, footpaths, waterways)", "edges": sorted(graph.closed)[:50]},
        "not_driven": {"count": len(graph.turns) - len(kept), "why": "the ego could not reach them and leave "
                       "again with its skills (dead ends, one-way exits, a cut boundary)",
                       "edges": sorted(set(graph.turns) - kept)[:50]},
        "exits_without_a_skill": {"count": len(graph.lost), "why": "a junction had more exits on one side "
                                  "than skills name", "pairs": graph.lost[:50]},
        "files": dropped_files}
    if routes or adds:
        prov["traffic"] = {"routes": routes, "additional": adds,
                           "scenario": "[traffic] routes = [...] and additional = [...], paths from the scenario"}
    files = sorted(p.relative_to(tmp).as_posix() for p in tmp.rglob("*") if p.is_file())
    prov["files"] = files + ["provenance.json"]
    (tmp / "provenance.json").write_text(json.dumps(prov, indent=2, sort_keys=True) + "\n")
    validate.check_folder(tmp, net_files(tmp)[0], tmp / "buildings.add.xml")
    return Made(tmp, {b: c.edge for b, c in placed.items()}, prov)


def _sumo_version() -> str:
    try:
        r = subprocess.run([_bin("sumo"), "--version"], capture_output=True, text=True, timeout=30)
        return (r.stdout.splitlines() or ["?"])[0].strip()
    except (OSError, subprocess.TimeoutExpired):
        return "?"


# -- the shipped networks, regenerated byte for byte ----------------------------------------------
# name: (grid size, traffic lights, building -> edge)
NETWORKS = {
    "grid5x5": (5, "B1,D1,C2,B3,D3", {
        "green": "A0A1", "red": "E3E4", "blue": "B2C2", "yellow": "D0E0",
        "white": "C4B4", "black": "A3A2", "orange": "D2D3", "purple": "B1B0"}),
    "grid4x4": (4, "B1,C2", {
        "green": "A0A1", "red": "D2D3", "blue": "B1C1", "yellow": "C3B3"}),
}

# An irregular network: netgenerate --rand, two lanes, guessed traffic lights, turnarounds only
# at dead ends (as on real streets), six buildings. They were spread by farthest-point sampling
# when the network was made; the edges are pinned here so the folder regenerates byte for byte
# whatever the sampler does since.
IRREGULAR = {"irregular": dict(seed=3, iterations=60, buildings={
    "green": "-10", "red": "507", "blue": "-440", "yellow": "481", "orange": "-107", "purple": "614"})}
BUILTIN = (*NETWORKS, *IRREGULAR)


def netgenerate(net: Path, args: list[str]) -> None:
    r = subprocess.run([_bin("netgenerate"), *args, "-o", str(net), "--no-warnings"], capture_output=True, text=True,
                       stdin=subprocess.DEVNULL, env=_tool_env())
    if r.returncode != 0 or not net.is_file():
        last = [ln for ln in (r.stderr + r.stdout).splitlines() if ln.strip()]
        raise NetworkError(f"netgenerate could not write {net}: {(last or ['no output'])[-1][:300]}")
    _strip_header(net)


def make_builtin(name: str, out: Path) -> Path:
    """Regenerate a shipped network into out/NAME: made in a fresh folder beside it, then each
    file renamed over its old one (a link at a file's name is replaced, never written through;
    nothing else in the folder is touched)."""
    import sumolib

    folder = out / name
    for p in (out, folder):
        if p.is_symlink() or (p.exists() and not p.is_dir()):
            raise NetworkError(f"--out: {p} is not a folder of its own (a file or a link)")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=folder, prefix=".builtin.", suffix=TMP_SUFFIX))
    except OSError as exc:
        raise NetworkError(f"--out {out}: cannot write there ({exc.strerror or exc})") from None
    try:
        net = tmp / f"{name}.net.xml"
        if name in IRREGULAR:
            spec = IRREGULAR[name]
            netgenerate(net, ["--rand", "--rand.iterations", str(spec["iterations"]), "-L", "2", "-S", "13.89",
                              "--tls.guess", "true", "--no-turnarounds.except-deadend", "--seed", str(spec["seed"])])
            buildings = dict(spec["buildings"])
        else:
            n, tls, buildings = NETWORKS[name]
            netgenerate(net, ["--grid", "--grid.number", str(n), "--grid.length", "200", "-L", "1", "-S",
                              "13.89", "-j", "priority", "--tls.set", tls, "--no-turnarounds", "--seed", "1"])
        write_buildings(tmp, sumolib.net.readNet(str(net)), buildings)
        for p in sorted(tmp.iterdir()):
            os.replace(p, folder / p.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return folder


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=str(Path(__file__).resolve().parents[3] / "networks"))
    args = p.parse_args(argv)
    for name in BUILTIN:
        print(f"wrote {make_builtin(name, Path(args.out))}")


if __name__ == "__main__":
    main(sys.argv[1:])
