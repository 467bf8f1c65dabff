"""A small OpenStreetMap extract written by hand, for netconvert: what real towns have and the
generated grids do not.

- a dual carriageway (two one-way ways) crossed by side streets: at 8 m apart netconvert joins
  the two junctions of a crossing into one cluster, at 16 m it does not and leaves a 16 m piece
  of road between them;
- side streets that meet a road a few metres from a junction (edges of 3-9 m);
- a roundabout of short segments;
- a bus-only street and a footpath (closed to cars);
- a dead end;
- shops and amenities (nodes, and one building as a way).

`write_town(path, seed)` writes it; the seed jitters the junction positions, so several towns
of the same kind can be made.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

LAT0, LON0 = 50.0, 8.0
M_PER_DEG_LAT = 111_200.0
M_PER_DEG_LON = 111_200.0 * math.cos(math.radians(LAT0))


class _Osm:
    def __init__(self):
        self.nodes: list[tuple[int, float, float, dict]] = []
        self.ways: list[tuple[int, list[int], dict]] = []
        self._next = 1

    def node(self, x: float, y: float, tags: dict | None = None) -> int:
        nid = self._next
        self._next += 1
        self.nodes.append((nid, LAT0 + y / M_PER_DEG_LAT, LON0 + x / M_PER_DEG_LON, tags or {}))
        return nid

    def way(self, refs: list[int], tags: dict) -> None:
        wid = self._next
        self._next += 1
        self.ways.append((wid, refs, tags))

    def xml(self) -> str:
        out = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="exrap-drive tests">']
        for nid, lat, lon, tags in self.nodes:
            if tags:
                out.append(f'  <node id="{nid}" lat="{lat:.7f}" lon="{lon:.7f}" version="1">')
                out += [f'    <tag k="{k}" v="{v}"/>' for k, v in tags.items()]
                out.append("  </node>")
            else:
                out.append(f'  <node id="{nid}" lat="{lat:.7f}" lon="{lon:.7f}" version="1"/>')
        for wid, refs, tags in self.ways:
            out.append(f'  <way id="{wid}" version="1">')
            out += [f'    <nd ref="{r}"/>' for r in refs]
            out += [f'    <tag k="{k}" v="{v}"/>' for k, v in tags.items()]
            out.append("  </way>")
        out.append("</osm>")
        return "\n".join(out) + "\n"


def write_town(path: Path, seed: int = 0, gap_m: float = 8.0) -> Path:
    """A town of about 1.1 x 0.8 km; `gap_m` is the dual carriageway's width (8: joined clusters)."""
    rng = np.random.default_rng(seed)
    o = _Osm()
    cols, rows = 6, 5
    xs = np.cumsum([0.0] + list(rng.uniform(150, 230, cols - 1)))
    ys = np.cumsum([0.0] + list(rng.uniform(140, 200, rows - 1)))
    grid = {(i, j): o.node(xs[i] + rng.uniform(-12, 12), ys[j] + rng.uniform(-12, 12))
            for i in range(cols) for j in range(rows)}
    pos = {}
    for nid, lat, lon, _t in o.nodes:
        pos[nid] = ((lon - LON0) * M_PER_DEG_LON, (lat - LAT0) * M_PER_DEG_LAT)
    road = {"highway": "residential", "maxspeed": "50"}
    mid = rows // 2
    # side streets that meet a row a few metres past a junction (edges of 3-9 m), and short
    # bridges in the rows (netconvert splits an edge where its attributes change: 4-8 m pieces)
    tees = {(1, 0): 4.0, (3, 1): 7.0, (4, 3): 3.0, (2, 4): 9.0, (0, 1): 5.0, (2, 3): 6.0}
    bridges = {(2, 0): 5.0, (0, 3): 4.0, (3, 4): 8.0, (4, 1): 6.0}
    for j in range(rows):
        if j == mid:
            continue
        for i in range(cols - 1):
            a, b = grid[(i, j)], grid[(i + 1, j)]
            (ax, ay), (bx, by) = pos[a], pos[b]
            ux, uy = (bx - ax) / math.dist((ax, ay), (bx, by)), (by - ay) / math.dist((ax, ay), (bx, by))
            if (i, j) in tees:
                d = tees[(i, j)]
                t = o.node(ax + d * ux, ay + d * uy)
                o.way([a, t, b], {**road, "name": f"Row {j}"})
                away = -1.0 if j > 0 else 1.0
                o.way([t, o.node(ax + d * ux + rng.uniform(-10, 10), ay + away * 90.0)], {**road, "name": f"Stub {i}{j}"})
            elif (i, j) in bridges:
                d = bridges[(i, j)]
                s0 = 0.5 * math.dist((ax, ay), (bx, by)) - d / 2
                p0 = o.node(ax + s0 * ux, ay + s0 * uy)
                p1 = o.node(ax + (s0 + d) * ux, ay + (s0 + d) * uy)
                o.way([a, p0], {**road, "name": f"Row {j}"})
                o.way([p0, p1], {**road, "name": f"Row {j}", "bridge": "yes", "layer": "1", "maxspeed": "30"})
                o.way([p1, b], {**road, "name": f"Row {j}"})
            else:
                o.way([a, b], {**road, "name": f"Row {j}"})
    for i in range(cols):
        street = {**road, "name": f"Column {i}", **({"highway": "tertiary"} if i % 2 else {})}
        o.way([grid[(i, j)] for j in range(mid)], street)
        o.way([grid[(i, j)] for j in range(mid + 1, rows)], street)
    # the avenue: two one-way carriageways gap_m apart, crossed by every column street
    north, south = [], []
    for i in range(cols):
        x, y = pos[grid[(i, mid)]]
        g = gap_m if i % 2 == 0 else 2 * gap_m  # every other crossing too wide to join
        north.append(o.node(x, y + g / 2))
        south.append(o.node(x, y - g / 2))
    avenue = {"highway": "primary", "oneway": "yes", "maxspeed": "50", "lanes": "2", "name": "Avenue"}
    o.way(north, avenue)
    o.way(list(reversed(south)), avenue)
    for i in range(cols):  # the column street crosses both carriageways
        refs = [grid[(i, mid - 1)], south[i], north[i], grid[(i, mid + 1)]]
        o.way(refs, {**road, "name": f"Crossing {i}"})
    # a roundabout east of the town, reached from two rows
    cx, cy = xs[-1] + 160.0, ys[1] + 60.0
    ring = [o.node(cx + 22 * math.cos(a), cy + 22 * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 8, endpoint=False)]
    o.way(ring + [ring[0]], {"highway": "secondary", "junction": "roundabout", "maxspeed": "30", "name": "Ring"})
    o.way([grid[(cols - 1, 1)], ring[4]], {**road, "name": "Ring road west"})
    o.way([grid[(cols - 1, 2)], ring[3]], {**road, "name": "Ring road north"})
    east = o.node(cx + 150.0, cy)
    o.way([ring[0], east], {**road, "name": "Ring road east"})  # a dead end beyond the ring
    # closed to cars: a bus street and a footpath
    bx, by = pos[grid[(0, 0)]]
    bx2, by2 = pos[grid[(0, 1)]]
    b1 = o.node(bx - 120.0, by)
    b2 = o.node(bx2 - 120.0, by2)
    o.way([grid[(0, 0)], b1, b2, grid[(0, 1)]], {"highway": "busway", "name": "Bus street"})
    f1 = o.node(bx - 60.0, by + 40.0)
    o.way([b1, f1], {"highway": "footway"})
    # shops and amenities by the streets
    for k, (i, j, kind) in enumerate(((1, 1, "shop=bakery"), (3, 3, "amenity=pharmacy"), (4, 0, "shop=butcher"),
                                      (0, 3, "amenity=cafe"), (2, 1, "shop=florist"), (5, 4, "amenity=school"),
                                      (1, 4, "shop=bakery"), (4, 1, "amenity=post_office"))):
        x, y = pos[grid[(i, j)]]
        x2, y2 = pos[grid[(min(i + 1, cols - 1), j)]]
        key, value = kind.split("=")
        o.node((x + x2) / 2, (y + y2) / 2 + 15.0, {key: value, "name": f"{value.title()} {k}"})
    # a shop drawn as a building outline
    x, y = pos[grid[(2, 3)]]
    corners = [o.node(x + 40 + dx, y + 20 + dy) for dx, dy in ((0, 0), (20, 0), (20, 15), (0, 15))]
    o.way(corners + [corners[0]], {"building": "retail", "shop": "bookshop", "name": "Books"})
    path.write_text(o.xml(), encoding="utf-8")
    return path


if __name__ == "__main__":
    import sys

    print(write_town(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 0))
