"""Regenerate the shipped networks from SUMO's own tools, deterministically.

    python -m exrap_drive.envs.sumo.netgen [--out networks]

A network folder holds one `*.net.xml`, a `buildings.add.xml` (one `parkingArea` per building,
its id the building's name, plus a coloured `poi` for display) and optionally background
route files `routes/seed<N>.rou.xml`; where a seed has no route file, background traffic is
generated with SUMO's randomTrips (see `exrap_drive.envs.sumo.network.background_routes`).
"""

from __future__ import annotations

import argparse
import re
import subprocess
from pathlib import Path

from exrap_drive.envs.sumo.network import sumo_home

COLOURS = {"green": "0,160,0", "red": "220,0,0", "blue": "0,0,220", "yellow": "230,200,0",
           "white": "255,255,255", "black": "20,20,20", "orange": "255,140,0",
           "purple": "140,0,160"}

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
# (`_spread_edges`) when the network was made; the edges are pinned here so the folder
# regenerates byte for byte whatever the sampler does since.
IRREGULAR = {"irregular": dict(seed=3, iterations=60, buildings={
    "green": "-10", "red": "507", "blue": "-440", "yellow": "481", "orange": "-107", "purple": "614"})}


def _netgenerate(net: Path, args: list[str]) -> None:
    bin_ = Path(sumo_home()) / "bin"
    subprocess.run([str(bin_ / "netgenerate"), *args, "-o", str(net), "--no-warnings"], check=True,
                   capture_output=True)
    # The header comment carries a timestamp and paths: drop it so the output is reproducible.
    text = re.sub(r"<!-- generated on .*?-->\s*", "", net.read_text(), flags=re.S)
    net.write_text(text)


def make_network(name: str, out: Path) -> Path:
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    net = folder / f"{name}.net.xml"
    if name in IRREGULAR:
        spec = IRREGULAR[name]
        _netgenerate(net, ["--rand", "--rand.iterations", str(spec["iterations"]), "-L", "2", "-S", "13.89",
                           "--tls.guess", "true", "--no-turnarounds.except-deadend", "--seed", str(spec["seed"])])
        buildings = dict(spec["buildings"])
    else:
        n, tls, buildings = NETWORKS[name]
        _netgenerate(net, ["--grid", "--grid.number", str(n), "--grid.length", "200", "-L", "1", "-S",
                           "13.89", "-j", "priority", "--tls.set", tls, "--no-turnarounds", "--seed", "1"])
    _write_buildings(folder, net, buildings)
    return folder


def _spread_edges(net: Path, n: int, min_length_m: float = 60.0) -> list[str]:
    """`n` drivable edges far apart: farthest-point sampling over skill distances (both ways),
    from the smallest edge id; one building per edge, edges long enough for a parking bay."""
    import sumolib

    from exrap_drive.envs.sumo.network import drivable_part, edge_skills

    netobj = sumolib.net.readNet(str(net))
    # The skills exactly as load_network reads them, so every pick is in the part the ego drives.
    turns = {e.getID(): edge_skills(e) for e in netobj.getEdges() if e.getFunction() != "internal"}
    kept = drivable_part(turns)
    cands = sorted(e for e in kept if netobj.getEdge(e).getLength() >= min_length_m)
    import networkx as nx

    g = nx.DiGraph([(e, n2) for e in kept for n2 in turns[e].values() if n2 in kept])
    dist = dict(nx.all_pairs_shortest_path_length(g))
    chosen = [cands[0]]
    while len(chosen) < n:
        far = max(cands, key=lambda e: (min(dist[c].get(e, 99) + dist[e].get(c, 99) for c in chosen), e))
        chosen.append(far)
    return chosen


def _write_buildings(folder: Path, net: Path, buildings: dict[str, str]) -> None:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<additional>"]
    import sumolib

    netobj = sumolib.net.readNet(str(net))
    for b, edge in buildings.items():
        lane = netobj.getEdge(edge).getLane(0)
        length = lane.getLength()
        start, end = 0.45 * length, 0.45 * length + 25.0
        x, y = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), start + 12.5)
        lines.append(f'    <parkingArea id="{b}" lane="{lane.getID()}" startPos="{start:.2f}" '
                     f'endPos="{end:.2f}" roadsideCapacity="2" friendlyPos="true"/>')
        lines.append(f'    <poi id="{b}_poi" type="building" color="{COLOURS.get(b, "128,128,128")}" x="{x + 12:.2f}" '
                     f'y="{y + 12:.2f}" width="14" height="14" layer="5"/>')
    lines.append("</additional>")
    (folder / "buildings.add.xml").write_text("\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--out", default=str(Path(__file__).resolve().parents[3] / "networks"))
    args = p.parse_args(argv)
    for name in [*NETWORKS, *IRREGULAR]:
        print(f"wrote {make_network(name, Path(args.out))}")


if __name__ == "__main__":
    main()
