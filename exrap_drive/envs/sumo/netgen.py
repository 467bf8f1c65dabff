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


def make_network(name: str, out: Path) -> Path:
    n, tls, buildings = NETWORKS[name]
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    net = folder / f"{name}.net.xml"
    bin_ = Path(sumo_home()) / "bin"
    subprocess.run([str(bin_ / "netgenerate"), "--grid", "--grid.number", str(n), "--grid.length", "200",
                    "-L", "1", "-S", "13.89", "-j", "priority", "--tls.set", tls, "--no-turnarounds",
                    "--seed", "1", "-o", str(net), "--no-warnings"], check=True, capture_output=True)
    # The header comment carries a timestamp and paths: drop it so the output is reproducible.
    text = re.sub(r"<!-- generated on .*?-->\s*", "", net.read_text(), flags=re.S)
    net.write_text(text)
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
        lines.append(f'    <poi id="{b}_poi" type="building" color="{COLOURS[b]}" x="{x + 12:.2f}" '
                     f'y="{y + 12:.2f}" width="14" height="14" layer="5"/>')
    lines.append("</additional>")
    (folder / "buildings.add.xml").write_text("\n".join(lines) + "\n")
    return folder


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--out", default=str(Path(__file__).resolve().parents[3] / "networks"))
    args = p.parse_args(argv)
    for name in NETWORKS:
        print(f"wrote {make_network(name, Path(args.out))}")


if __name__ == "__main__":
    main()
