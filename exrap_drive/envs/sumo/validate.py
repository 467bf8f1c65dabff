"""Checks of a network folder's files before SUMO sees them (called by network.py).

SUMO executes what its input files say: an additional file may hold output elements
(`<edgeData file=...>`, `<edgeData>`'s friends) that write wherever they name, and an
`<include href=...>` pulls in another file. So `buildings.add.xml` may hold only what the
format documents (parkingArea and poi, with their param / space children), route files only
routes, vehicles and their types, and no file an include. References are checked too: every
edge names junctions the network has, a parkingArea a lane it has, a poi a colour SUMO reads,
a route only edges it has. Last, SUMO itself loads the network and the buildings with no
output and no time simulated; what it refuses is reported with its own words.

Every problem raises NetworkError naming the file, the element and the attribute.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET
from functools import cache
from pathlib import Path

from exrap_drive.envs.sumo.install import sumo_home
from exrap_drive.errors import NetworkError

ADDITIONAL_ELEMENTS = {"parkingArea": {"param", "space"}, "poi": {"param"}}
ROUTE_ELEMENTS = {"vType", "vTypeDistribution", "route", "routeDistribution", "vehicle", "trip", "flow",
                  "interval", "param"}
ROUTE_CHILDREN = {"route", "stop", "param", "vType", "routeDistribution"}
_NUMERIC = {"parkingArea": ("startPos", "endPos", "roadsideCapacity", "width", "length", "angle"),
            "poi": ("x", "y", "width", "height", "layer", "angle", "pos", "posLat", "lon", "lat")}
_COLOUR_NAMES = {"red", "green", "blue", "yellow", "cyan", "magenta", "orange", "white", "black", "grey",
                 "gray", "invisible"}
SUMO_CHECK_TIMEOUT_S = 30
# A scenario's own traffic additional files: signal programs, vehicle types, stops, shapes.
TRAFFIC_ADDITIONAL = {"tlLogic": {"phase", "param", "condition", "assignment", "function"},
                      "vType": {"param", "carFollowing-Krauss", "carFollowing-IDM"},
                      "vTypeDistribution": {"vType", "param"},
                      "busStop": {"access", "param"}, "trainStop": {"access", "param"},
                      "containerStop": {"param"}, "parkingArea": {"param", "space"},
                      "route": {"stop", "param"}, "poi": {"param"}, "poly": {"param"}}


def _parse(path: Path, what: str) -> ET.Element:
    if not path.is_file():  # a FIFO or a device would block the reader: regular files only
        raise NetworkError(f"{what} {path} is not a regular file")
    try:
        if path.name.endswith(".gz"):
            import gzip

            with gzip.open(path, "rb") as f:
                return ET.parse(f).getroot()
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise NetworkError(f"{path}: malformed XML: {exc}") from None
    except (OSError, EOFError, RecursionError, ValueError) as exc:
        raise NetworkError(f"{what} {path} is unreadable: {exc}") from None


def _number(path: Path, el: ET.Element, attr: str) -> float | None:
    v = el.get(attr)
    if v is None:
        return None
    try:
        x = float(v)
    except ValueError:
        x = math.nan
    if not math.isfinite(x):
        raise NetworkError(f"{path}: <{el.tag} id={el.get('id')!r}> {attr}={v!r} is not a number")
    return x


def colour_ok(text: str) -> bool:
    """SUMO's colour forms: R,G,B[,A] in 0-255 (or all in 0-1), #RRGGBB[AA], or a colour name."""
    t = text.strip()
    if t.lower() in _COLOUR_NAMES:
        return True
    if re.fullmatch(r"#[0-9A-Fa-f]{6}([0-9A-Fa-f]{2})?", t):
        return True
    parts = t.split(",")
    if len(parts) not in (3, 4):
        return False
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        return False
    return all(math.isfinite(v) and 0 <= v <= 255 for v in vals)


def _no_include(path: Path, root: ET.Element) -> None:
    for el in root.iter():
        if el.tag in ("include", "xi:include") or el.tag.endswith("}include"):
            raise NetworkError(f"{path}: <{el.tag}> pulls in another file; not accepted in a network folder")


def check_net(path: Path) -> tuple[set[str], set[str]]:
    """Edges name junctions the file has, connections name edges it has. Returns the edge and
    lane ids."""
    root = _parse(path, "network")
    if root.tag != "net":
        raise NetworkError(f"{path}: root element must be <net>, got <{root.tag}>")
    _no_include(path, root)
    junctions = {j.get("id") for j in root.iter("junction")}
    edges: set[str] = set()
    lanes: set[str] = set()
    for e in root.iter("edge"):
        eid = e.get("id")
        if not eid:
            raise NetworkError(f"{path}: an <edge> has no id")
        edges.add(eid)
        if e.get("function") in ("internal", "crossing", "walkingarea"):  # junction inside: no from/to
            continue
        for end in ("from", "to"):
            j = e.get(end)
            if j is None or j not in junctions:
                raise NetworkError(f"{path}: edge {eid!r}: {end}={j!r} names no junction of the network")
        for lane in e.iter("lane"):
            lanes.add(lane.get("id"))
            for attr in ("length", "speed"):
                x = _number(path, lane, attr)
                if x is not None and x < 0:
                    raise NetworkError(f"{path}: lane {lane.get('id')!r}: {attr} must be >= 0, got {x:g}")
    for c in root.iter("connection"):
        for end in ("from", "to"):
            if c.get(end) not in edges:
                raise NetworkError(f"{path}: a connection's {end}={c.get(end)!r} names no edge of the network")
    return edges, lanes


def check_buildings(path: Path, net_path: Path, lanes: set[str]) -> None:
    """Only parkingArea and poi elements, on lanes the network has, with colours SUMO reads."""
    root = _parse(path, "buildings file")
    if root.tag != "additional":
        raise NetworkError(f"{path}: root element must be <additional>, got <{root.tag}>")
    for el in root:
        if not isinstance(el.tag, str):  # comments and processing instructions
            continue
        if el.tag not in ADDITIONAL_ELEMENTS:
            raise NetworkError(f"{path}: <{el.tag}> is not accepted in buildings.add.xml; only"
                               f" {' and '.join(sorted(ADDITIONAL_ELEMENTS))} elements are")
        for child in el.iter():
            if child is not el and isinstance(child.tag, str) and child.tag not in ADDITIONAL_ELEMENTS[el.tag]:
                raise NetworkError(f"{path}: <{child.tag}> inside <{el.tag} id={el.get('id')!r}> is not accepted")
        for attr in _NUMERIC[el.tag]:
            _number(path, el, attr)
        if el.tag == "parkingArea":
            name, lane = el.get("id"), el.get("lane", "")
            if not name:
                raise NetworkError(f"{path}: a parkingArea has no id")
            if lane not in lanes:
                raise NetworkError(f"{path}: parkingArea {name!r} stands on lane {lane!r}, which is not in"
                                   f" {net_path.name}")
        else:
            colour = el.get("color")
            if colour is not None and not colour_ok(colour):
                raise NetworkError(f"{path}: poi {el.get('id')!r}: color={colour!r} is not a colour"
                                   " (R,G,B with 0-255, #RRGGBB, or a name)")
            lane = el.get("lane")
            if lane is not None and lane not in lanes:
                raise NetworkError(f"{path}: poi {el.get('id')!r} names lane {lane!r}, which is not in"
                                   f" {net_path.name}")


def _no_output(path: Path, root: ET.Element) -> None:
    """Nothing in a traffic file may make SUMO write: an attribute naming an output file, or a
    device switched on or given a file through a `param` (`has.ssm.device` writes ssm_*.xml,
    `device.ssm.file` writes where it says). Rerouting, which writes nothing, is kept."""
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue
        for attr in el.attrib:
            low = attr.lower()
            if low in ("file", "output") or low.endswith(("file", "output")):
                raise NetworkError(f"{path}: <{el.tag} id={el.get('id')!r}> {attr}= would make SUMO write a file;"
                                   " not accepted")
        if el.tag == "param":
            key = (el.get("key") or "").lower()
            device = key.startswith("device.") or (key.startswith("has.") and key.endswith(".device"))
            if device and not key.startswith(("device.rerouting.", "has.rerouting.")) \
                    or key.endswith(("file", "output")):
                raise NetworkError(f"{path}: <param key={el.get('key')!r}> switches on a device or an output that"
                                   " writes files; not accepted (rerouting is)")


def _no_ego_type(path: Path, root: ET.Element) -> None:
    """The ego drives SUMO's default vehicle type, a passenger car, for which the skill graph is
    built: a file that redefines it would change the ego's class under that graph."""
    for el in root.iter("vType"):
        if el.get("id") == "DEFAULT_VEHTYPE":
            raise NetworkError(f"{path}: <vType id='DEFAULT_VEHTYPE'> redefines the ego's vehicle type; give the"
                               " type another id")


def _only(path: Path, root: ET.Element, allowed: dict[str, set[str]], what: str) -> None:
    """Top-level elements of the kinds `allowed` names, each holding only the children it lists
    (or elements of the top-level kinds: a vType inside a vTypeDistribution)."""
    for el in root:
        if not isinstance(el.tag, str):  # comments and processing instructions
            continue
        if el.tag not in allowed:
            raise NetworkError(f"{what} {path}: <{el.tag}> is not accepted; {what}s hold"
                               f" {', '.join(sorted(allowed))}")
        for child in el.iter():
            if child is not el and isinstance(child.tag, str) and child.tag not in allowed[el.tag] | set(allowed):
                raise NetworkError(f"{what} {path}: <{child.tag}> inside <{el.tag} id={el.get('id')!r}> is not"
                                   " accepted")


def check_route_elements(path: Path, root: ET.Element) -> None:
    """A route file holds routes, vehicles and their types, and nothing that writes or includes."""
    _no_include(path, root)
    _only(path, root, dict.fromkeys(ROUTE_ELEMENTS, ROUTE_CHILDREN), "route file")
    _no_output(path, root)
    _no_ego_type(path, root)


def check_route_edges(path: Path, edges: set[str]) -> None:
    """Every edge a route, trip or flow names is an edge of the network."""
    root = _parse(path, "route file")
    if root.tag != "routes":
        raise NetworkError(f"route file {path}: root element must be <routes>, got <{root.tag}>")
    check_route_elements(path, root)
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue
        names = []
        if el.tag == "route":
            names += (el.get("edges") or "").split()
        if el.tag in ("trip", "flow", "vehicle"):
            names += [el.get(a) for a in ("from", "to") if el.get(a) is not None]
            names += (el.get("via") or "").split()
        for n in names:
            if n not in edges:
                raise NetworkError(f"route file {path}: <{el.tag} id={el.get('id')!r}> names edge {n!r},"
                                   " which is not in the network")


def check_traffic_additional(path: Path, root: ET.Element | None = None) -> None:
    """An additional file for traffic holds only signal programs, vehicle types, stops and
    shapes (TRAFFIC_ADDITIONAL), and nothing that writes a file or includes another."""
    root = _parse(path, "additional file") if root is None else root
    if root.tag not in ("additional", "add", "routes"):
        raise NetworkError(f"{path}: root element must be <additional>, got <{root.tag}>")
    _no_include(path, root)
    _only(path, root, TRAFFIC_ADDITIONAL, "traffic additional file")
    _no_output(path, root)
    _no_ego_type(path, root)


@cache
def _sumo_check(net: str, add: str, routes: str | None, stamp: tuple) -> str | None:
    """SUMO's own load of the files (comma lists for `add` and `routes`), or None if it loads."""
    home = sumo_home()
    binary = Path(home) / "bin" / "sumo"
    if not binary.is_file():
        return None
    cmd = [str(binary), "-n", net, "-a", add, "--begin", "0", "--end", "0", "--no-step-log",
           "--no-warnings", "--duration-log.disable", "--xml-validation", "never"]
    if routes:
        cmd += ["-r", routes]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=SUMO_CHECK_TIMEOUT_S,
                           env={**os.environ, "SUMO_HOME": home}, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return f"SUMO took over {SUMO_CHECK_TIMEOUT_S} s to load it"
    except OSError:
        return None
    if r.returncode == 0:
        return None
    lines = [ln.strip() for ln in (r.stderr + r.stdout).splitlines() if ln.strip().startswith("Error")]
    return (lines[0] if lines else (r.stderr.strip() or r.stdout.strip())[-300:]) or f"exit {r.returncode}"


def check_folder(folder: Path, net_path: Path, add_path: Path) -> None:
    """Every check above on a network folder, then a load by SUMO itself (cached per file
    version: ~0.1 s once)."""
    edges, lanes = check_net(net_path)
    check_buildings(add_path, net_path, lanes)
    routes = folder / "routes"
    if routes.is_dir():
        for p in sorted(routes.glob("seed*.rou.xml")):
            check_route_edges(p, edges)
    check_sumo_loads(folder, net_path, add_path)


def check_sumo_loads(folder: Path, net_path: Path, add_path: Path, routes=None, additional=()) -> None:
    """SUMO loads the network, the buildings, any traffic additional files and (given) route
    files, simulating nothing. `routes`: a path or a list of them."""
    routes = [] if routes is None else [routes] if isinstance(routes, Path) else list(routes)
    adds = [add_path, *additional]
    for p in [*adds, *routes]:
        if "," in str(p):
            raise NetworkError(f"{p}: a path with a comma cannot be given to SUMO (it splits file lists at"
                               " commas); rename or move it")
    files = [net_path, *adds, *routes]
    stamp = tuple((p.stat().st_mtime_ns, p.stat().st_size) for p in files)
    problem = _sumo_check(str(net_path), ",".join(map(str, adds)), ",".join(map(str, routes)) or None, stamp)
    if problem:
        with_routes = "".join(f" and {p.name}" for p in [*adds[1:], *routes])
        raise NetworkError(f"network folder {folder}: SUMO cannot load {net_path.name} with {add_path.name}"
                           f"{with_routes}: {problem}")
