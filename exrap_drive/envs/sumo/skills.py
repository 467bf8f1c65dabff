"""The ego's skill graph on any SUMO network: where it can choose, and what each skill drives.

A drive skill starts on a *decision edge*: an edge the ego's vehicle class may drive that is
long enough for the ego to be on it at the end of a one-second simulation step whatever its
speed, and to change lanes on it before the next junction (`stand_length_m`). A shorter edge
(the 0.2-9 m pieces netconvert leaves between the nodes of a junction cluster, slip-lane stubs,
short roundabout segments) is not a place to choose at: a skill from a decision edge follows
SUMO's connections through such edges to the next decision edge, and that chain of edges is
the skill's path, handed to SUMO whole as the ego's route.

Only what the vehicle class may use counts: lanes and connections that allow it (no bus lanes
for a passenger car), and through short edges only the lanes a connection reaches (no lane
change on a piece of a few metres). The skill of a path is its direction: a direct connection
keeps SUMO's own (`l`/`L` left, `r`/`R` right, `s` straight, `t` turnaround); a path through
short edges is named by its heading change from the end of the first edge to the start of the
last (`direction_of_turn`). Where two exits share a skill, a direct connection comes first
(the next edge first by id, as for the generated grids), then the path whose heading change is
closest to the skill's; the other exit is left out (`SkillGraph.lost`).

On networks with no short edges (SUMO's generated grids and `--rand` networks) every edge is a
decision edge and every path is one connection. Where no two exits of an edge share a
direction (the generated grids) the graph is the one read straight off the connections; where
they do (junctions of `--rand` networks with a left and a partial left), the second exit is
now a keep_left / keep_right skill instead of being left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

VCLASS = "passenger"  # the ego drives SUMO's default vehicle type, a passenger car
SKILL_OF_DIRECTION = {"l": "turn_left", "L": "turn_left", "r": "turn_right", "R": "turn_right",
                      "s": "go_straight", "t": "turn_around"}
KEEP = {"turn_left": "keep_left", "turn_right": "keep_right"}  # the second exit on one side
TURN_AROUND = "turn_around"
CANONICAL_DEG = {"go_straight": 0.0, "keep_left": 40.0, "turn_left": 90.0, "keep_right": -40.0,
                 "turn_right": -90.0, TURN_AROUND: 180.0}
STEP_S = 1.0  # the simulation step the skills run at [s]
MIN_STAND_M = 20.0  # a decision edge is at least this long [m]
STAND_STEPS = 1.5  # ... and longer than this many steps of travel at the fastest speed into it
LANE_CHANGE_M = 10.0  # ... plus this per lane beyond the first, to reach the lane of the next turn [m]
MAX_THROUGH = 8  # short edges one skill may drive through


def stand_length_m(speed_mps: float, lanes: int) -> float:
    """How long an edge must be to choose a skill on it [m]: the ego (speed factor up to ~1.3
    for SUMO's default type) covers at most `speed * step` metres a step, so an edge longer
    than 1.5 steps of travel is never crossed between two looks."""
    return max(MIN_STAND_M, STAND_STEPS * speed_mps * STEP_S) + LANE_CHANGE_M * max(0, lanes - 1)


def direction_of_turn(turn_deg: float) -> str:
    """A heading change [deg, counter-clockwise positive, in (-180, 180]] as a skill."""
    a = abs(turn_deg)
    if a <= 30.0:
        return "go_straight"
    if a > 150.0:
        return TURN_AROUND
    return "turn_left" if turn_deg > 0 else "turn_right"


def _heading(shape, at_end: bool) -> float | None:
    """The heading [deg, counter-clockwise from +x] of a shape's first or last segment."""
    pts = list(shape)[::-1] if at_end else list(shape)
    for q in pts[1:]:
        p = pts[0]
        dx, dy = (p[0] - q[0], p[1] - q[1]) if at_end else (q[0] - p[0], q[1] - p[1])
        if abs(dx) + abs(dy) > 1e-6:
            return math.degrees(math.atan2(dy, dx))
    return None


def turn_deg(from_shape, to_shape) -> float:
    """Heading change from the end of one shape to the start of another, in (-180, 180]."""
    a, b = _heading(from_shape, True), _heading(to_shape, False)
    if a is None or b is None:
        return 0.0
    d = (b - a) % 360.0
    return d - 360.0 if d > 180.0 else d


@dataclass
class SkillGraph:
    """Decision edges and the skills between them.

    Attributes:
        turns: decision edge -> skill -> the decision edge it ends on.
        paths: decision edge -> skill -> the SUMO edges driven, both ends included.
        through: the short edges driven through inside skills.
        closed: edges the vehicle class may not drive (bus-only, rail, footpaths).
        lost: (edge, exit) pairs that no skill names (another exit took the direction).
        stand_m: edge -> the length a decision edge needs there [m].
    """

    turns: dict[str, dict[str, str]]
    paths: dict[str, dict[str, tuple[str, ...]]]
    through: set[str] = field(default_factory=set)
    closed: set[str] = field(default_factory=set)
    lost: list[tuple[str, str]] = field(default_factory=list)
    stand_m: dict[str, float] = field(default_factory=dict)


def is_road(edge) -> bool:
    """A normal edge: not inside a junction (internal lanes, crossings, walking areas)."""
    return edge.getFunction() in ("", "normal")


def _allowed_conns(edge, vclass: str):
    """(next edge, connection) for the connections the class may take, next edge by id."""
    for nxt, conns in sorted(edge.getOutgoing().items(), key=lambda kv: kv[0].getID()):
        for c in conns:
            if c.getFromLane().allows(vclass) and c.getToLane().allows(vclass) and c.allows(vclass):
                yield nxt, c


def build_skill_graph(net, vclass: str = VCLASS) -> SkillGraph:
    """The skill graph of a sumolib network (read without internal edges) for `vclass`."""
    edges = [e for e in net.getEdges() if is_road(e)]
    closed = {e.getID() for e in edges if not e.allows(vclass)}
    drivable = [e for e in edges if e.getID() not in closed]
    fastest_in = {e.getID(): e.getSpeed() for e in drivable}
    for e in drivable:
        for nxt, _c in _allowed_conns(e, vclass):
            fastest_in[nxt.getID()] = max(fastest_in.get(nxt.getID(), 0.0), e.getSpeed())
    lanes = {e.getID(): sum(1 for ln in e.getLanes() if ln.allows(vclass)) for e in drivable}
    stand = {e.getID(): stand_length_m(fastest_in[e.getID()], lanes[e.getID()]) for e in drivable}
    decision = {e.getID() for e in drivable if e.getLength() >= stand[e.getID()]}
    turns: dict[str, dict[str, str]] = {}
    paths: dict[str, dict[str, tuple[str, ...]]] = {}
    through: set[str] = set()
    lost: list[tuple[str, str]] = []
    for e in sorted(drivable, key=lambda x: x.getID()):
        if e.getID() not in decision:
            continue
        t, p, via, miss = _skills_from(e, decision, vclass)
        turns[e.getID()], paths[e.getID()] = t, p
        through |= via
        lost += [(e.getID(), x) for x in miss]
    return SkillGraph(turns, paths, through, closed, lost, stand)


def _skills_from(edge, decision: set[str], vclass: str):
    """Skills out of one decision edge. Every exit (the next decision edge of a direct
    connection, or of a path through short edges) wants a skill: a direct connection SUMO's
    direction, a path the class of its heading change. Direct exits ask first (next edge by
    id, as SUMO lists the connections), then paths (the heading change closest to the skill's,
    the shorter path, ids). An exit whose skill is taken takes the skill of its own heading
    change if that is free (SUMO calls some U-turns through a joined junction `r`); else,
    where two exits want one turn, the sharper keeps it and the other becomes `keep_left` /
    `keep_right`, and of two straight exits the straighter keeps it. An exit with no skill
    left is lost."""
    eid = edge.getID()
    start_lanes = {ln.getIndex() for ln in edge.getLanes() if ln.allows(vclass)}
    exits: list[tuple[tuple, tuple[str, ...], str, float]] = []  # (order, path, skill, heading change)
    seen: set[str] = set()
    short_next: dict[str, tuple[object, set[int]]] = {}
    for nxt, c in _allowed_conns(edge, vclass):
        nid = nxt.getID()
        if nid in decision:
            skill = SKILL_OF_DIRECTION.get(c.getDirection())
            if skill is not None and nid not in seen:
                seen.add(nid)
                exits.append(((0, len(exits)), (eid, nid), skill, turn_deg(edge.getShape(), nxt.getShape())))
        elif c.getFromLane().getIndex() in start_lanes:
            short_next.setdefault(nid, (nxt, set()))[1].add(c.getToLane().getIndex())
    stack = [((edge, nxt), lanes) for _nid, (nxt, lanes) in sorted(short_next.items(), reverse=True)]
    composite = []
    while stack:  # depth-first through short edges, on the lanes the connections reach
        path, lanes_here = stack.pop()
        reached: dict[str, tuple[object, set[int]]] = {}
        for nxt, c in _allowed_conns(path[-1], vclass):
            if c.getFromLane().getIndex() in lanes_here:
                reached.setdefault(nxt.getID(), (nxt, set()))[1].add(c.getToLane().getIndex())
        for nid, (nxt, to_lanes) in sorted(reached.items(), reverse=True):
            if nid in decision:
                full = tuple(x.getID() for x in path) + (nid,)
                deg = turn_deg(edge.getShape(), nxt.getShape())
                composite.append(((1, abs(_gap(deg, direction_of_turn(deg))), len(full), full), full,
                                  direction_of_turn(deg), deg))
            elif len(path) <= MAX_THROUGH and all(nid != x.getID() for x in path):
                stack.append((path + (nxt,), to_lanes))
    exits += sorted(composite)
    holder: dict[str, tuple] = {}  # skill -> the exit that has it
    spare = []
    seen_ends: set[str] = set()
    for ex in exits:  # each exit its own skill, first come first served; one skill per exit
        if ex[1][-1] in seen_ends:
            continue
        seen_ends.add(ex[1][-1])
        if ex[2] in holder:
            spare.append(ex)
        else:
            holder[ex[2]] = ex
    for ex in spare:  # an exit whose skill is taken: its own heading's skill, if free, else
        skill, deg = ex[2], ex[3]  # the sharper turn keeps the turn, the other keeps left / right
        geo = direction_of_turn(deg)
        if geo != skill and geo not in holder:
            holder[geo] = ex
            continue
        if skill == TURN_AROUND:
            continue
        other = holder[skill]
        if skill == "go_straight":
            if abs(deg) < abs(other[3]):  # the straighter one goes straight
                holder[skill], ex = ex, other
            alt = "keep_left" if ex[3] > 0 else "keep_right"
        else:
            if abs(deg) > abs(other[3]):
                holder[skill], ex = ex, other
            alt = KEEP[skill]
        if alt not in holder:
            holder[alt] = ex
    chosen = {z: ex[1] for z, ex in holder.items()}
    turns = {z: p[-1] for z, p in chosen.items()}
    via = {x for p in chosen.values() for x in p[1:-1]}
    lost = sorted({ex[1][-1] for ex in exits} - set(turns.values()))
    return turns, chosen, via, lost


def _gap(deg: float, skill: str) -> float:
    d = (deg - CANONICAL_DEG[skill]) % 360.0
    return d - 360.0 if d > 180.0 else d
