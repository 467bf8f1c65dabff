"""The delivery world on SUMO (libsumo, headless): drive skills, load/unload, calls.

Skills: `turn_left`, `turn_right`, `go_straight` take the ego from its edge through the next
junction onto the chosen outgoing edge and end when it enters that edge; `load` and `unload`
are a timed parkingArea stop at the building on the current edge (goods and calls live in
Python: TraCI has no container domain). `load` takes the building's own goods (they wait there
while it calls); `unload` leaves all cargo at the building, and goods left at their
destination serve the call. A call is seen only from near the building: on the
current edge or on the edges out of the junction ahead.
"""

from __future__ import annotations

import contextlib
import importlib
import re
from collections.abc import Generator, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from exrap_drive.core.types import Fact, Triple, Vocabulary
from exrap_drive.envs.protocol import Observation, StepOutcome
from exrap_drive.envs.sumo import validate
from exrap_drive.envs.sumo.install import check_display, sumo_home
from exrap_drive.envs.sumo.network import (
    TURN_AROUND,
    RoadNetwork,
    background_routes,
    load_network,
)
from exrap_drive.envs.tasks import Task
from exrap_drive.errors import NetworkError

EGO = "ego"
T = TypeVar("T")
# The skill code is written as generators: each `yield` asks the fleet scheduler (DeliveryEnv._run)
# for one simulation step, which all vehicles share, and the generator's value is the skill's.
Steps = Generator[None, None, T]
SKILLS = ("turn_left", "turn_right", "go_straight", "load", "unload")


EXTRA_SKILLS = (TURN_AROUND, "keep_left", "keep_right")


def skill_table(net: RoadNetwork) -> tuple[str, ...]:
    """The drive skills, plus `turn_around` where the network has turnarounds (dead ends) and
    `keep_left` / `keep_right` where a junction has two exits on one side (skills.py)."""
    used = {z for t in net.turns.values() for z in t}
    return SKILLS + tuple(z for z in EXTRA_SKILLS if z in used)


# A drive skill waits for its edge as long as it takes: a turn across heavy traffic can wait
# minutes, and a vehicle that has stood still for --time-to-teleport (300 s) is moved on by
# SUMO along its route, onto the skill's edge. Only past this safety cap does the skill end
# where it stands (capped, and off its table).
DRIVE_CAP_S = 900.0
TELEPORT_S = 300  # SUMO's --time-to-teleport
SETTLE_CAP_S = 600.0  # an ego off its skill's path has this long to reach a decision edge
LAND_WAIT_S = 120.0  # an ego put back on the road waits this long for room on one edge
STOP_CAP_S = 120.0
STOP_S = 20  # parking stop duration of load / unload [s]
WARMUP_S = 60  # background traffic fills the network before the ego departs [s]
UNKNOWN_COST = 40.0
DEFAULT_BUILDINGS = ("green", "red", "blue", "yellow", "white", "black", "orange", "purple")


def delivery_instructions(buildings: tuple[str, ...]) -> list[str]:
    """Two delivery instructions per building (16 for the default eight): each building sends
    to two others, in several phrasings."""
    n = len(buildings)
    steps: list[int] = []  # to the next building and the third after it, where those differ
    for step in (1, 3, 2):
        if step % n and step % n not in {x % n for x in steps} and len(steps) < 2:
            steps.append(step)
    forms = ("If the {a} building calls, load the goods from the {a} building to the {b} building.",
             "When the {a} building calls, deliver the goods from the {a} building to the {b} building.",
             "Whenever the {a} building calls, take the goods from the {a} building to the {b} building.",
             "If the {a} building is calling, bring the goods from the {a} building to the {b} building.")
    out = []
    for i, a in enumerate(buildings):
        for j, step in enumerate(steps):
            b = buildings[(i + step) % n]
            out.append(forms[(2 * i + j) % len(forms)].format(a=a, b=b))
    return out


DRIVE_INSTRUCTION_SETS = {"drive": delivery_instructions(DEFAULT_BUILDINGS)}


def goods_of(building: str) -> str:
    return f"goods_{building}"


def drive_vocabulary(net: RoadNetwork) -> Vocabulary:
    names = tuple(sorted(net.buildings))
    return Vocabulary(
        agent=EGO,
        entities=names + tuple(goods_of(b) for b in names) + tuple(net.edges),
        exclusive_groups=(frozenset({"calling", "idle"}),),
        state_relation="is",
        location_relations={"at": "source", "carries": "target", "on": "source"},
        graph_relations=frozenset({"leads_to", "on", "at", "carries"}),
        object_types={f"{b} building": b for b in names} | {f"{b}'s building": b for b in names},
        state_words={"calls": "calling", "calling": "calling", "called": "calling", "idle": "idle",
                     "quiet": "idle"},
        descriptions={b: f"the {b} building" for b in names},
        place_relation={b: "at" for b in names},
        cargo_of={b: goods_of(b) for b in names},
        directed_relations=frozenset({"leads_to"}),
    )


@dataclass
class DriveState:
    """What changes; as a belief, missing keys are unknown."""

    edge: str
    before: tuple[str, ...] = ()  # buildings still ahead on the edge (a stop is possible)
    cargo: frozenset[str] = frozenset()
    goods_at: dict[str, str] = field(default_factory=dict)
    calls: dict[str, str] = field(default_factory=dict)

    def copy(self) -> DriveState:
        return DriveState(self.edge, self.before, self.cargo, dict(self.goods_at), dict(self.calls))


def transfer(s: DriveState, skill: str, building: str) -> list[str]:
    """The goods a stop moves (in place): `load` takes the building's own goods if they wait
    there; `unload` leaves all cargo at the building. Returns the goods unloaded."""
    if skill == "load":
        g = goods_of(building)
        if s.goods_at.get(g) == building:
            del s.goods_at[g]
            s.cargo = s.cargo | {g}
        return []
    dropped = sorted(s.cargo)
    for g in dropped:
        s.goods_at[g] = building
    s.cargo = frozenset()
    return dropped


class DriveWorldModel:
    """Skill dynamics over the road topology (for the core's planners and the oracle)."""

    # The map's leads_to and building facts carry no state: belief() reads the ego, goods and
    # calls only, so the agent hands it G_t without the static facts.
    belief_reads_static = False

    def __init__(self, net: RoadNetwork):
        self.net = net

    def belief(self, triples: Mapping[Triple, int] | Iterable[Triple]) -> DriveState:
        s = DriveState(edge=self.net.edges[0])
        before = []
        cargo = set()
        for a, r, b in triples:
            if a == EGO and r == "on":
                s.edge = b
            elif a == EGO and r == "before":
                before.append(b)
            elif a == EGO and r == "carries":
                cargo.add(b)
            elif r == "at" and b in self.net.buildings:
                s.goods_at[a] = b
            elif r == "is":
                s.calls[a] = b
        s.before, s.cargo = tuple(sorted(before)), frozenset(cargo)
        return s

    def predict(self, state: DriveState, skill: str) -> DriveState:
        s = state.copy()
        net = self.net
        if skill in ("load", "unload"):
            b = net.building_on.get(s.edge)
            if b is None or b not in s.before:
                return s
            transfer(s, skill, b)
            s.before = tuple(x for x in s.before if x != b)
            return s
        nxt = net.turns.get(s.edge, {}).get(skill)
        if nxt is None:
            return s
        s.edge = nxt
        s.before = (net.building_on[nxt],) if nxt in net.building_on else ()
        return s

    def _reach(self, state: DriveState, building: str) -> float:
        """Skills until a stop at `building` is possible."""
        target = self.net.buildings[building].edge
        if state.edge == target and building in state.before:
            return 0.0
        return min(self.net.skills_to(state.edge, target), UNKNOWN_COST)

    def affected(self, state: DriveState, skill: str) -> set[str]:
        """Entities whose state `skill` itself may change: a stop's building, and for an
        unload the senders of the goods delivered (their calls are served)."""
        b = self.net.building_on.get(state.edge) if skill in ("load", "unload") else None
        if b is None:
            return set()
        out = {b}
        if skill == "unload":
            out |= {g[len("goods_"):] for g in state.cargo}
        return out

    def observation_cost(self, state: DriveState, subject: str) -> float | None:
        """Skills from `state` until `subject` (a building) is in view: 0 when it is now.
        None for what is not a building (goods are seen where they wait)."""
        v = self.net.visibility_skills.get(subject)
        i = self.net.index.get(state.edge)
        return None if v is None or i is None else float(v[i])

    def cost_to_go(self, state: DriveState, fact: Fact) -> float:
        goods, rel, dest = fact.subject, fact.relation, fact.value
        if rel == "is":  # a call state: only the world changes it
            return 0.0 if state.calls.get(goods) == dest else UNKNOWN_COST
        if state.goods_at.get(goods) == dest:
            return 0.0
        if goods in state.cargo:
            return self._reach(state, dest) + 1.0
        src = state.goods_at.get(goods)
        if src is None or goods != goods_of(src):  # `load` takes only a building's own goods
            return UNKNOWN_COST
        via = state.copy()
        via.edge, via.before = self.net.buildings[src].edge, ()
        return self._reach(state, src) + 1.0 + self._reach(via, dest) + 1.0

    def triple_vocabulary(self) -> list[Triple]:
        """Every non-static triple an observation or the memory can hold on this network (the
        ego's edge, stops and cargo; calls; goods at, or missing from, a building): a finite
        set, embedded once per process at the first reset instead of one text at a time in
        the middle of decisions."""
        names = sorted(self.net.buildings)
        out = [Triple(EGO, "on", e) for e in self.net.edges]
        for b in names:
            out += [Triple(EGO, "before", b), Triple(EGO, "carries", goods_of(b)),
                    Triple(b, "is", "calling"), Triple(b, "is", "idle")]
            for c in names:
                out += [Triple(goods_of(b), "at", c), Triple(goods_of(b), "not at", c)]
        return out

    def agent_triples(self, state: DriveState) -> list[Triple]:
        out = [Triple(EGO, "on", state.edge)]
        out += [Triple(EGO, "before", b) for b in state.before]
        out += [Triple(EGO, "carries", g) for g in sorted(state.cargo)]
        return out


@dataclass
class _Vehicle:
    """One ego vehicle's side of the world: its SUMO id, its DriveState (edge, stops ahead and
    cargo are its own; `goods_at` and `calls` are the fleet's shared dicts) and the bookkeeping
    of the skill under way (see DeliveryEnv._drive)."""

    id: str
    state: DriveState | None = None
    route: list[str] = field(default_factory=list)
    start: int = 0  # SUMO's route index of route[0]
    base: int | None = 0  # route edges dropped from the front since the skill began
    teleports: int = 0
    reinserted: int = 0
    in_transfer: bool = False  # SUMO has it in a teleport (off every lane)
    landed_late: str = ""  # why a landing went past the edge it was meant for
    off: list[str] = field(default_factory=list)  # why the skill under way left its path, if it did
    notices: set[str] = field(default_factory=set)  # calls it served, confirmed to its driver
    held: bool = False  # standing on its edge, waiting for the fleet's step to end


def _per_vehicle(name: str) -> property:
    """An attribute of the vehicle the code runs for (DeliveryEnv._v): the skill code reads
    `self._route`, `self.state`, ... as it did for one ego, and the fleet scheduler points
    `_v` at each vehicle in turn."""
    return property(lambda self: getattr(self._v, name), lambda self, value: setattr(self._v, name, value))


def fleet_ids(n: int) -> tuple[str, ...]:
    """SUMO ids of a fleet's vehicles: one ego is `ego` (as ever), a fleet `ego1` .. `egoN`."""
    return (EGO,) if n == 1 else tuple(f"{EGO}{k}" for k in range(1, n + 1))


# A fleet's colours, vehicle 1 first (magenta is the single ego's, as ever).
FLEET_COLOURS = ((255, 0, 255), (0, 170, 255), (255, 140, 0), (0, 200, 90), (150, 80, 255),
                 (230, 40, 40), (0, 200, 200), (160, 110, 40))


class DeliveryEnv:
    """A delivery vehicle (or a fleet of them) in SUMO serving calls from coloured buildings.

    Args:
        network: the network folder, read and checked.
        traffic_period: randomTrips' -p (a vehicle every P seconds); 1.5 gives ~70 vehicles on
            grid5x5.
        horizon_s: simulated seconds of background traffic to generate.
        gui: run sumo-gui through TraCI instead of libsumo (needs a display).
        routes: the scenario's own route files instead of randomTrips (checked).
        additional: its additional files: signal programs, vehicle types, bus stops (checked).
        depart_jitter_s: with `routes`, each vehicle departs up to this much later, drawn per
            seed (SUMO's --random-depart-offset).
        demand_scale: with `routes`, SUMO's --scale: below 1 a seed drops that share of the
            vehicles at random, above 1 it adds copies.
        warmup_s: simulated seconds of traffic before the ego departs.
        fleet: ego vehicles in the one simulation (`step_fleet`); 1 is the single ego.
    """

    name = "drive"
    state = _per_vehicle("state")
    _id = _per_vehicle("id")
    _route = _per_vehicle("route")
    _start = _per_vehicle("start")
    _base = _per_vehicle("base")
    _teleports = _per_vehicle("teleports")
    _reinserted = _per_vehicle("reinserted")
    _in_transfer = _per_vehicle("in_transfer")
    _landed_late = _per_vehicle("landed_late")
    _off = _per_vehicle("off")
    _notices = _per_vehicle("notices")

    def __init__(self, network: RoadNetwork, traffic_period: float = 1.5, horizon_s: int = 7200,
                 gui: bool = False, routes: Iterable[Path] | None = None, additional: Iterable[Path] = (),
                 depart_jitter_s: float = 0.0, demand_scale: float = 1.0, warmup_s: int = WARMUP_S,
                 fleet: int = 1):
        self.fleet = int(fleet)
        self._vs = [_Vehicle(i) for i in fleet_ids(self.fleet)]
        self._v = self._vs[0]
        self.net = network
        self.vocab = drive_vocabulary(network)
        self.skills = skill_table(network)
        self.traffic_period = traffic_period
        self.horizon_s = horizon_s
        self.gui = gui
        self.routes = [Path(r) for r in routes] if routes is not None else None
        self.additional = [Path(a) for a in additional]
        self.depart_jitter_s = depart_jitter_s
        self.demand_scale = demand_scale
        self.warmup_s = warmup_s
        edges = set(network.length_m)
        for r in self.routes or ():
            validate.check_route_edges(r, edges)
        for a in self.additional:
            validate.check_traffic_additional(a)
        self._sumo = None
        self.deliveries: dict[str, str] = {}
        self.served_by: dict[str, int] = {}  # a served call's building -> the vehicle that served it
        # Said once at the start of a run (cli): what the loader left out of the ego's roads.
        self.notices: list[str] = []
        if network.dropped:
            self.notices.append(
                f"network {network.folder.name}: the ego drives the largest strongly connected part "
                f"({len(network.edges)} edges); {len(network.dropped)} edge(s) it could not leave again "
                f"or cannot enter by a skill are left to background traffic: {', '.join(network.dropped[:8])}"
                + (" ..." if len(network.dropped) > 8 else ""))

    @classmethod
    def from_scenario(cls, scenario) -> DeliveryEnv:
        folder = scenario.network or (Path(__file__).resolve().parents[3] / "networks" / "grid5x5")
        options = _traffic_options(scenario.traffic, scenario.path)
        if options.get("gui"):
            check_display("[traffic] gui = true")
        net = load_network(folder)
        env = cls(net, **options, fleet=getattr(scenario, "fleet", 1))
        env.check_instructions(scenario.instructions, where=str(scenario.path or "scenario"))
        return env

    def check_instructions(self, instructions: Iterable[str], where: str) -> None:
        """A building named in an instruction must stand in the network (checked before SUMO)."""
        for text in instructions:
            for word in re.findall(r"\b(\w+)(?:'s)? building\b", text.lower()):
                if word not in self.net.buildings:
                    raise NetworkError(
                        f"{where}: instruction {text!r} names the {word} building, which is not in "
                        f"network {self.net.folder} (buildings: {', '.join(sorted(self.net.buildings))})")

    # -- lifecycle -------------------------------------------------------------------------
    def set_tasks(self, tasks: list[Task]) -> None:
        self.deliveries = {g[0]: g[2] for t in tasks for g in t.goal}

    def traffic_files(self, setting: int) -> tuple[list[Path], list[Path]]:
        """The route files and additional files SUMO loads for a setting: the scenario's own,
        or the setting's randomTrips file (generated once, then cached)."""
        if self.routes is not None:
            return list(self.routes), [self.net.add_file, *self.additional]
        return ([background_routes(self.net, setting, self.horizon_s, self.traffic_period)],
                [self.net.add_file, *self.additional])

    def reset(self, seed: int, setting: int) -> None:
        self.close()
        routes, adds = self.traffic_files(setting)
        self._sumo = importlib.import_module("traci" if self.gui else "libsumo")
        binary = str(Path(sumo_home()) / "bin" / ("sumo-gui" if self.gui else "sumo"))
        cmd = [binary, "-n", str(self.net.net_file), "-r", ",".join(map(str, routes)),
               "-a", ",".join(map(str, adds)),
               "--no-step-log", "--no-warnings", "--duration-log.disable", "--seed", str(setting),
               "--step-length", "1", "--time-to-teleport", str(TELEPORT_S)]
        if self.routes is not None:
            if self.depart_jitter_s:
                cmd += ["--random-depart-offset", f"{self.depart_jitter_s:g}"]
            if self.demand_scale != 1.0:
                cmd += ["--scale", f"{self.demand_scale:g}"]
            cmd += ["--ignore-route-errors"]  # a published demand may hold a route SUMO rejects today
        if self.gui:
            cmd += ["--start", "--quit-on-end"]
        self._sumo.start(cmd)
        sim = self._sumo
        for _ in range(self.warmup_s):
            sim.simulationStep()
        rng = np.random.default_rng([setting, 5])
        starts = [e for e in self.net.edges if self.net.turns.get(e)]
        # Vehicle 1 starts where the single ego does; the others on edges drawn after it, each
        # another edge while there are edges enough.
        self._vs = [_Vehicle(i) for i in fleet_ids(self.fleet)]
        chosen: list[str] = []
        for k, v in enumerate(self._vs):
            free = [e for e in starts if e not in chosen] or starts
            start = free[int(rng.integers(len(free)))] if k else starts[int(rng.integers(len(starts)))]
            chosen.append(start)
            v.route = list(self.net.paths[start][self.net.continuation(start)])
            rid = "ego_route" if k == 0 else f"ego_route{k + 1}"
            sim.route.add(rid, v.route)
            sim.vehicle.add(v.id, rid, departPos="0", departSpeed="0")
            sim.vehicle.setColor(v.id, (*FLEET_COLOURS[k % len(FLEET_COLOURS)], 255))
        # A fleet's vehicles that are in stand at the start of their edge until all are (a vehicle
        # driving on meanwhile would reach its short route's end and leave the simulation), and
        # each may wait its own 300 s for room; one ego never stands (it is in, or not yet).
        standing: set[str] = set()
        for _ in range(300 * len(self._vs)):
            sim.simulationStep()
            present = set(sim.vehicle.getIDList())
            if all(v.id in present for v in self._vs):
                break
            for v in self._vs:
                if v.id in present and v.id not in standing:
                    sim.vehicle.setSpeed(v.id, 0.0)
                    standing.add(v.id)
        else:
            late = [f"{v.id} on {e}" for v, e in zip(self._vs, chosen) if v.id not in sim.vehicle.getIDList()]
            raise RuntimeError(f"the ego could not enter the network: {', '.join(late)}")
        for vid in sorted(standing):
            sim.vehicle.setSpeed(vid, -1)
        self._t0 = sim.simulation.getTime()
        calls: dict[str, str] = {}
        goods_at: dict[str, str] = {}
        for v in self._vs:
            self._v = v
            edge = self._edge()
            v.state = DriveState(edge, self._ahead(edge), goods_at=goods_at, calls=calls)
        self._v = self._vs[0]
        self.served_by = {}

    def close(self) -> None:
        if self._sumo is not None:
            try:
                self._sumo.close()
            except Exception:  # noqa: BLE001 (already closed)
                pass
            self._sumo = None

    # -- helpers ---------------------------------------------------------------------------
    def _edge(self) -> str:
        return self._sumo.vehicle.getRoadID(self._id)

    def _ahead(self, edge: str) -> tuple[str, ...]:
        b = self.net.building_on.get(edge)
        if b is None:
            return ()
        pos = self._sumo.vehicle.getLanePosition(self._id)
        return (b,) if pos + 10.0 < self.net.buildings[b].start_m else ()

    def _tick(self) -> Steps[None]:
        """One simulation step; the ego's route never runs out (its last edge, a decision edge,
        gets that edge's continuation as soon as the ego enters it), a teleport is counted, and
        an ego SUMO removed anyway is put back where it last chose."""
        yield
        sim = self._sumo
        try:
            idx = sim.vehicle.getRouteIndex(self._id) - self._start
        except Exception:  # noqa: BLE001 (libsumo: "Vehicle 'ego' is not known")
            yield from self._reinsert()
            return
        if self._id in sim.simulation.getStartingTeleportIDList():
            self._teleports += 1
            self._in_transfer = True  # off the road until SUMO finds it room
        if self._in_transfer and self._id in sim.simulation.getEndingTeleportIDList():
            self._in_transfer = False
        last = self._route[-1]
        if idx >= len(self._route) - 1 and last in self.net.paths:
            base = None if self._base is None else self._base + idx
            if self._set_route(self._route[idx:] + list(self.net.paths[last][self.net.continuation(last)][1:])):
                self._base = base

    def _set_route(self, edges: list[str]) -> bool:
        """Give SUMO the ego's route from the edge it is on; False, and the old route kept, if
        SUMO refuses it. SUMO keeps the edges already passed in front of the new ones: `_start`
        is the route index of `edges[0]`, and `_base` = 0 counts the skill's edges from here."""
        sim = self._sumo
        try:
            sim.vehicle.setRoute(self._id, edges)
        except Exception as exc:  # noqa: BLE001 (libsumo raises TraCIException)
            self._off.append(f"SUMO refused the route {' '.join(edges[:4])}: {str(exc)[:120]}")
            return False
        self._route, self._base, self._start = list(edges), 0, sim.vehicle.getRouteIndex(self._id)
        return True

    def _reinsert(self) -> Steps[None]:
        """SUMO removed the ego (a teleport past its route's end, an arrival): add it again at
        the start of the last decision edge it chose on, so the episode goes on."""
        s = self.state
        self._off.append(f"SUMO removed the ego; put back on edge {s.edge}")
        self._base = None
        yield from self._place(list(self.net.paths[s.edge][self.net.continuation(s.edge)]), 0, None)

    def _add_ego(self, route: list[str], speed_factor: float | None, wait_s: float) -> Steps[bool]:
        """Add the ego wherever there is room on `route[0]` and step until SUMO has inserted
        it; False, and the ego taken out of the insertion queue again, if none came within
        `wait_s`."""
        sim = self._sumo
        self._reinserted += 1
        rid = f"{self._id}_back{self._reinserted}"  # one ego: ego_back1, ... as ever
        sim.route.add(rid, route)
        sim.vehicle.add(self._id, rid, departPos="free", departSpeed="0", departLane="free")
        self._route, self._start = list(route), 0
        for _ in range(int(wait_s)):
            yield
            if self._id in sim.vehicle.getIDList():
                sim.vehicle.setColor(self._id, (*FLEET_COLOURS[self._vs.index(self._v) % len(FLEET_COLOURS)], 255))
                if speed_factor is not None:
                    sim.vehicle.setSpeedFactor(self._id, speed_factor)
                return True
        with contextlib.suppress(Exception):  # still waiting for room: out of the queue
            sim.vehicle.remove(self._id)
        return False

    def _place(self, route: list[str], k: int, speed_factor: float | None, hold: int | None = None,
               budget: float = LAND_WAIT_S) -> Steps[int]:
        """Insert the ego wherever there is room on route[k], else on the next edge of the route
        that has room within LAND_WAIT_S (a jam can fill an edge for many minutes); returns the
        index it went in at. Edges past route[hold] (the skill's edge; default k) are tried only
        once `budget` seconds of waiting on route[k..hold], each in turn, are spent. The route
        goes on past its end when all of it is full."""
        route = list(route)
        hold = k if hold is None else max(k, min(hold, len(route) - 1))
        waited = 0.0
        while True:  # the skill's own edges first, as long as the budget lasts
            for j in range(k, hold + 1):
                if (yield from self._add_ego(route[j:], speed_factor, LAND_WAIT_S)):
                    return j
                waited += LAND_WAIT_S
            if waited >= budget:
                break
        start = hold + 1
        while True:
            for j in range(start, len(route)):
                if (yield from self._add_ego(route[j:], speed_factor, LAND_WAIT_S)):
                    return j
                waited += LAND_WAIT_S
                if waited >= budget + SETTLE_CAP_S * 4:
                    raise RuntimeError(f"SUMO found no room for the ego on edges {' '.join(route[k:j + 1])}"
                                       f" in {waited:.0f} s")
            last = route[-1]
            start, route = len(route), route + list(self.net.paths[last][self.net.continuation(last)][1:])

    def _land(self, k: int, teleport: bool, hold: int | None = None, budget: float = LAND_WAIT_S) -> Steps[None]:
        """Put the ego back on the road at `_route[k]`, wherever SUMO has room on it, or on the
        next edge of its route with room within LAND_WAIT_S; past `_route[hold]` (the skill's
        edge) only once `budget` is spent on the edges up to it (then the skill is off its
        table). Two cases, both given what the skill's cap leaves (a car in the queue would
        wait too): an ego SUMO has taken off the road in a jam teleport and cannot place (it
        would carry it past the skill's edge; k = hold = the skill's edge), and an ego that has
        stood TELEPORT_S in a building's bay after its stop unable to find a gap to rejoin the
        traffic (SUMO lets a parked car wait for ever and never teleports it; k = the edge it is
        on: it joins the end of the queue there). `k` is a place in `_route` (a path may pass
        its own first edge again). A bay exit counts as a teleport."""
        sim = self._sumo
        factor = sim.vehicle.getSpeedFactor(self._id)
        sim.vehicle.remove(self._id)
        self._teleports += teleport
        self._in_transfer = False
        route, base = self._route, self._base
        t0 = self._now()
        j = yield from self._place(route, k, factor, hold, budget)
        self._base = None if base is None else base + j
        if j > (k if hold is None else hold):  # past the skill's edge: the drive loop puts it off its table
            self._landed_late = f"no room on {' '.join(route[k:(hold or k) + 1])} for {self._now() - t0:.0f} s"
        elif j != k:
            self._landed_late = f"no room on {route[k]} for {LAND_WAIT_S:.0f} s"

    def _hold_on(self, target: str) -> bool:
        """An ego that has just landed on its skill's edge so near the end that one step from
        standing would carry it into the junction (SUMO inserts it wherever there is room) is
        held there for the step that ends the skill; True if it was."""
        sim = self._sumo
        if sim.vehicle.getRoadID(self._id) != target:
            return False
        if sim.vehicle.getLanePosition(self._id) + sim.vehicle.getAccel(self._id) + 1.0 < self.net.length_m[target]:
            return False
        sim.vehicle.setSpeed(self._id, 0.0)
        return True

    def _now(self) -> float:
        return self._sumo.simulation.getTime() - self._t0

    # -- protocol --------------------------------------------------------------------------
    def static(self) -> tuple[Triple, ...]:
        out = [Triple(e, "leads_to", n) for e in self.net.edges for n in sorted(self.net.turns[e].values())]
        out += [Triple(b.name, "on", b.edge) for b in sorted(self.net.buildings.values(), key=lambda b: b.name)]
        return tuple(out)

    def visible_buildings(self, vehicle: int | None = None) -> list[str]:
        if vehicle is not None:
            self._v = self._vs[vehicle]
        s = self.state
        edges = [s.edge] + sorted(self.net.turns.get(s.edge, {}).values())
        return [self.net.building_on[e] for e in edges if e in self.net.building_on]

    def observe(self, vehicle: int = 0) -> Observation:
        """What vehicle `vehicle` sees (the single ego: 0); each sees itself as `ego`."""
        self._v = self._vs[vehicle]
        s = self.state
        triples = [Triple(EGO, "on", s.edge)]
        triples += [Triple(EGO, "before", b) for b in s.before]
        triples += [Triple(EGO, "carries", g) for g in sorted(s.cargo)]
        seen = self.visible_buildings()
        for b in sorted(self._notices - set(seen)):  # a served call is confirmed to the driver
            triples.append(Triple(b, "is", s.calls.get(b, "idle")))
        self._notices = set()
        for b in seen:
            triples.append(Triple(b, "is", s.calls.get(b, "idle")))
        for g, b in sorted(s.goods_at.items()):
            if b in seen:
                triples.append(Triple(g, "at", b))
        return Observation(tuple(triples), tuple(seen), tuple(z for z in self.skills if self._admissible(z)))

    def _admissible(self, skill: str) -> bool:
        s = self.state
        if skill in ("load", "unload"):
            b = self.net.building_on.get(s.edge)
            if b is None or b not in s.before:
                return False
            if skill == "load":  # a building's own goods, waiting at it
                return s.goods_at.get(goods_of(b)) == b
            return bool(s.cargo)
        return skill in self.net.turns.get(s.edge, {})

    def step(self, skill: str) -> StepOutcome:
        """One skill of the single ego (vehicle 1 of a fleet)."""
        return self.step_fleet([skill])[0]

    def step_fleet(self, skills: list[str]) -> list[StepOutcome]:
        """One skill per vehicle, driven together in the one simulation. A fleet step ends when
        every vehicle's skill has ended; a vehicle done first waits on its edge (it brakes to
        stand before the edge's end and is released when the step ends), so each vehicle is
        where its skill left it when the fleet decides again. Each outcome's duration is that
        vehicle's own skill; `last_step_s` is the step's (the longest)."""
        if len(skills) != len(self._vs):
            raise ValueError(f"step_fleet: {len(skills)} skill(s) for a fleet of {len(self._vs)}")
        start = self._now()
        outcomes: list[StepOutcome | None] = [None] * len(skills)
        work = []
        for k, (v, skill) in enumerate(zip(self._vs, skills)):
            self._v = v
            if not self._admissible(skill):
                outcomes[k] = StepOutcome(False, 0.0)
                continue
            v.teleports, v.off, v.landed_late = 0, [], ""
            work.append((k, self._stop(skill) if skill in ("load", "unload") else self._drive(skill)))
        ends, waited = self._run(work)
        for k, (capped, end) in ends.items():
            v = self._v = self._vs[k]
            outcomes[k] = StepOutcome(True, end - start, capped, "; ".join(v.off) or None, v.teleports)
        if waited:
            self._release(waited, outcomes, start)
        self._v = self._vs[0]
        self.last_step_s = self._now() - start
        return outcomes

    def _run(self, work: list[tuple[int, Steps[bool]]]) -> tuple[dict[int, tuple[bool, float]], list[int]]:
        """Drive skill generators together: each round one simulation step, then every vehicle
        in fleet order. Returns each vehicle's (capped, simulated time its skill ended) and the
        vehicles that waited for the others (see `_wait`)."""
        ends: dict[int, tuple[bool, float]] = {}
        live: dict[int, Steps] = {}
        waiting: dict[int, Steps] = {}
        for k, gen in work:
            self._v = self._vs[k]
            try:
                next(gen)
                live[k] = gen
            except StopIteration as done:
                ends[k] = (bool(done.value), self._now())
        if len(self._vs) > 1:  # who has nothing to drive, or is done already, waits for the rest
            for k in range(len(self._vs)):
                if k not in live and live:
                    waiting[k] = self._start_wait(k)
        while live:
            self._sumo.simulationStep()
            for k in range(len(self._vs)):
                gen = live.get(k) or waiting.get(k)
                if gen is None:
                    continue
                self._v = self._vs[k]
                try:
                    gen.send(None)
                except StopIteration as done:
                    del live[k]
                    ends[k] = (bool(done.value), self._now())
                    if live:
                        waiting[k] = self._start_wait(k)
        for gen in waiting.values():
            gen.close()
        return ends, sorted(waiting)

    def run_steps(self, steps: Steps[T], vehicle: int = 0) -> T:
        """Drive one vehicle's piece of skill code (a generator of `Steps`) to its end, alone,
        and return its value (for tools and tests that call a part of a skill directly)."""
        self._v = self._vs[vehicle]
        try:
            next(steps)
            while True:
                self._sumo.simulationStep()
                self._v = self._vs[vehicle]
                steps.send(None)
        except StopIteration as done:
            return done.value
        finally:
            self._v = self._vs[0]

    def _start_wait(self, k: int) -> Steps[None]:
        self._v = self._vs[k]
        gen = self._wait()
        next(gen)
        return gen

    def _wait(self) -> Steps[None]:
        """A vehicle done before the rest of its fleet: it goes on along its route (the next
        skill's way is not chosen yet) but brakes to stand before its edge's end, or before the
        bay of a building still ahead of it (a stop there stays possible, as for a vehicle that
        decides as it enters the edge), and its route is kept from running out as while
        driving."""
        v = self._v
        v.held = False
        edge = v.state.edge
        limit = self.net.length_m[edge]
        for b in v.state.before:
            limit = min(limit, self.net.buildings[b].start_m - 11.0)
        while True:
            sim = self._sumo
            with contextlib.suppress(Exception):  # noqa: BLE001 (off the road: a teleport, a bay)
                if not v.held and sim.vehicle.getRoadID(v.id) == edge:
                    speed = sim.vehicle.getSpeed(v.id)
                    room = limit - sim.vehicle.getLanePosition(v.id)
                    if room <= speed * speed / (2.0 * sim.vehicle.getDecel(v.id)) + 2.0 * speed + 2.0:
                        sim.vehicle.setSpeed(v.id, 0.0)
                        v.held = True
            yield from self._tick()

    def _release(self, waited: list[int], outcomes: list, start: float, depth: int = 0) -> None:
        """End the wait of the vehicles that waited: released, with the stops still ahead of
        them re-read; one that went past its edge anyway (it could not brake in time, a
        teleport) is driven on to the next decision edge, and its skill is off its table."""
        sim = self._sumo
        lost = []
        for k in waited:
            v = self._v = self._vs[k]
            if getattr(v, "held", False):
                with contextlib.suppress(Exception):  # noqa: BLE001 (libsumo: not on the road)
                    sim.vehicle.setSpeed(v.id, -1)
                v.held = False
            road = sim.vehicle.getRoadID(v.id) if v.id in sim.vehicle.getIDList() else ""
            if road == v.state.edge or depth:
                v.state.before = self._ahead(road) if road == v.state.edge else v.state.before
            else:
                v.off.append(f"waited for the fleet and went past {v.state.edge} onto {road or 'no edge'}")
                lost.append(k)
        work = []
        for k in lost:
            self._v = self._vs[k]
            work.append((k, self._settle(capped=False, leaving=None)))
        ends, again = self._run(work) if work else ({}, [])
        if again:
            self._release(again, outcomes, start, depth + 1)
        for k in lost:
            v = self._vs[k]
            o = outcomes[k]
            outcomes[k] = StepOutcome(o.success, o.duration_s, o.capped, "; ".join(v.off), v.teleports)

    def _drive(self, skill: str) -> Steps[bool]:
        """Drive the skill's path (through any short edges) and end on the decision edge it
        names. Progress is SUMO's route index, so no edge is missed however short; the path
        ends on an edge the ego cannot cross within one step, so the skill ends on it. Where
        SUMO forces otherwise (a teleport past it, a refused route, a removed ego) the skill
        ends on the next decision edge the ego reaches, and the reason is kept (`off_table`)."""
        s = self.state
        path = self.net.paths[s.edge][skill]
        target, goal = path[-1], len(path) - 1
        if not self._set_route(list(path) + list(self.net.paths[target][self.net.continuation(target)][1:])):
            return (yield from self._settle(capped=False, leaving=s.edge))
        t0 = self._now()
        off_road_since = None
        held = False  # held on its edge after a landing near its end (released on the way out)
        try:
            while True:
                yield from self._tick()
                idx, road = self._where()
                if idx >= 0 and self._base is not None and self._base + idx <= goal \
                        and not self._sumo.vehicle.getLaneID(self._id):
                    left = max(LAND_WAIT_S, DRIVE_CAP_S - (self._now() - t0))  # of the skill's cap
                    if self._in_transfer:  # SUMO is teleporting it (a jam) and found no room on the next edge
                        yield from self._land(goal - self._base, teleport=False, hold=goal - self._base, budget=left)
                        held = self._hold_on(target) or held
                        continue
                    off_road_since = self._now() if off_road_since is None else off_road_since
                    if self._now() - off_road_since >= TELEPORT_S:  # in a bay, no gap to leave it: in
                        yield from self._land(idx, teleport=True, hold=goal - self._base, budget=left)  # at the end of
                        # the queue on its own edge, or the next of the skill's edges with room
                        held = self._hold_on(target) or held
                        off_road_since = None
                        continue
                else:
                    off_road_since = None
                if self._base is None:  # the ego was put back: the path is void
                    return (yield from self._settle(capped=False))
                done = self._base + idx
                if done >= goal:
                    if done == goal and road == target:
                        break
                    self._off.append(f"the ego passed {target} and is on {road or 'no edge'}"
                                     + (f" after {self._teleports} teleport(s)" if self._teleports else "")
                                     + (f" ({self._landed_late})" if self._landed_late else ""))
                    return (yield from self._settle(capped=False))
                if self._now() - t0 >= DRIVE_CAP_S:
                    if done == 0 and road == s.edge:  # still on the edge it started on
                        self._off.append(f"capped after {DRIVE_CAP_S:.0f} s, still on {road}")
                        s.before = self._ahead(road)
                        return True
                    return (yield from self._settle(capped=True))
        finally:
            if held:  # the next skill's route is set before the ego moves on
                with contextlib.suppress(Exception):  # noqa: BLE001 (libsumo: the ego was removed)
                    self._sumo.vehicle.setSpeed(self._id, -1)
        s.edge = target
        s.before = self._ahead(s.edge)
        return False

    def _where(self) -> tuple[int, str]:
        """(position in `_route`, the road the ego is on: an edge, an internal lane ':...')."""
        try:
            return self._sumo.vehicle.getRouteIndex(self._id) - self._start, self._sumo.vehicle.getRoadID(self._id)
        except Exception:  # noqa: BLE001 (not known: removed this step; _tick puts it back)
            return -1, ""

    def _settle(self, capped: bool, leaving: str | None = None) -> Steps[bool]:
        """Off its skill's path: drive on (the route always goes on) until the ego is on a
        decision edge (another than `leaving`: a skill whose route SUMO refused still moves the
        ego on, never stands for no time), and make that the edge it is on."""
        s = self.state
        t0 = self._now()
        while True:
            _idx, road = self._where()
            if road in self.net.index and road != leaving:
                break
            if road and not road.startswith(":") and road not in self._route:
                yield from self._rejoin()  # teleported onto an edge outside the drivable part
                road = self._edge()
                break
            if self._now() - t0 >= SETTLE_CAP_S:
                raise RuntimeError(f"the ego could not reach a decision edge from {road or s.edge}")
            yield from self._tick()
        if not self._off:
            self._off.append(f"capped after {DRIVE_CAP_S:.0f} s between edges; ended on {road}")
        s.edge = road
        s.before = self._ahead(road)
        return capped

    def _rejoin(self) -> Steps[None]:
        """SUMO teleported the ego (a jam) onto an edge outside the drivable part: let SUMO's
        router take it back to the nearest drivable edge it can reach, so every state the
        agent sees has admissible skills."""
        sim, s = self._sumo, self.state
        x, y = sim.vehicle.getPosition(self._id)
        near = sorted(self.net.edges, key=lambda e: ((self.net.shapes[e][0][0] - x) ** 2
                                                     + (self.net.shapes[e][0][1] - y) ** 2, e))
        for target in near[:20]:
            try:
                sim.vehicle.changeTarget(self._id, target)
                break
            except Exception:  # noqa: BLE001 (libsumo raises TraCIException: no route there)
                continue
        else:
            raise RuntimeError(f"the ego was teleported onto edge {self._edge()}, from which no drivable "
                               "edge can be reached")
        self._start = sim.vehicle.getRouteIndex(self._id)
        self._route, self._base = list(sim.vehicle.getRoute(self._id))[self._start:], None
        self._off.append(f"teleported onto {self._edge()}, outside the drivable part; routed back to {target}")
        t0 = self._now()
        while self._edge() not in self.net.index:
            yield from self._tick()
            if self._now() - t0 >= 4 * DRIVE_CAP_S:
                raise RuntimeError(f"the ego could not rejoin the drivable network from edge {s.edge}")
        s.edge = self._edge()

    def _stop(self, skill: str) -> Steps[bool]:
        """A timed stop in the building's bay; True if it could not be made (the skill's cap,
        or SUMO's refusal: a bay the ego cannot brake for from its speed)."""
        sim, s = self._sumo, self.state
        b = self.net.building_on[s.edge]
        if not self._set_route(list(self.net.paths[s.edge][self.net.continuation(s.edge)])):
            self._off.pop()  # the route past the building is only the way on: the stop can still be made
        try:
            sim.vehicle.setParkingAreaStop(self._id, b, duration=STOP_S)
        except Exception:  # noqa: BLE001 (libsumo: "... too close to brake"): no stop this time
            s.before = tuple(x for x in s.before if x != b)
            return True
        t0 = self._now()
        stopped = capped = False
        while True:
            yield from self._tick()
            parked = sim.vehicle.isStoppedParking(self._id)
            if parked:
                stopped = True
            elif stopped:
                break
            if self._now() - t0 >= STOP_CAP_S:
                capped = True
                break
        if stopped:
            for g in transfer(s, skill, b):
                src = g[len("goods_"):]
                if self.deliveries.get(g) == b and s.calls.get(src) == "calling":
                    s.calls[src] = "idle"  # the call is served, and the driver is told so
                    self._notices.add(src)
                    self.served_by[src] = self._vs.index(self._v)
        s.before = tuple(x for x in s.before if x != b)
        road = self._edge()
        if road != s.edge:  # past the end of the building's edge already (a bay near its end)
            self._off.append(f"the ego left {s.edge} during the stop and is on {road or 'no edge'}")
            yield from self._settle(capped, leaving=s.edge)
        return capped or not stopped

    @property
    def vehicle_states(self) -> list[DriveState]:
        """Every vehicle's DriveState (sealed with the environment while an agent acts)."""
        return [v.state for v in self._vs]

    def odometer(self, vehicle: int = 0) -> float:
        """Metres vehicle `vehicle` has driven (SUMO's odometer; it restarts when SUMO had to
        put the vehicle back)."""
        with contextlib.suppress(Exception):  # noqa: BLE001 (not known this instant)
            return float(self._sumo.vehicle.getDistance(self._vs[vehicle].id))
        return 0.0

    def world_model(self) -> DriveWorldModel:
        return DriveWorldModel(self.net)

    def truth(self, vehicle: int = 0) -> DriveState:
        """The true state as vehicle `vehicle` would believe it: its own edge, stops and cargo,
        the fleet's goods and calls."""
        return self._vs[vehicle].state.copy()

    def carried(self) -> frozenset[str]:
        """Goods on board any vehicle of the fleet."""
        return frozenset().union(*(v.state.cargo for v in self._vs))

    def holds(self, fact: tuple[str, str, str, bool]) -> bool:
        subject, rel, value, negated = fact
        s = self._vs[0].state
        truth = s.calls.get(subject, "idle") == value if rel == "is" else s.goods_at.get(subject) == value
        return truth != negated

    def set_condition(self, task: Task, truth: bool, rng: np.random.Generator) -> bool:
        b, rel, value, negated = task.condition
        if rel != "is" or b not in self.net.buildings:
            return False
        s = self._vs[0].state
        calling = truth != negated if value == "calling" else truth == negated
        s.calls[b] = "calling" if calling else "idle"
        g = goods_of(b)
        if calling and g not in self.carried():
            s.goods_at[g] = b  # fresh goods wait at the caller
        elif not calling and s.goods_at.get(g) == b:
            del s.goods_at[g]
        return True

    def poses(self) -> dict[str, Any]:
        """Poses at the end of the step: the ego and every background vehicle [m, deg]."""
        sim = self._sumo
        out = []
        for vid in sorted(sim.vehicle.getIDList()):
            x, y = sim.vehicle.getPosition(vid)
            out.append([vid, round(x, 2), round(y, 2), round(sim.vehicle.getAngle(vid), 1)])
        ids = [v.id for v in self._vs]
        egos = []
        for vid in ids:
            ego = next((v for v in out if v[0] == vid), None)
            if ego is None:  # off every lane (in a bay, in a teleport): where SUMO last placed it
                x, y = sim.vehicle.getPosition(vid)
                ego = [vid, round(x, 2), round(y, 2), round(sim.vehicle.getAngle(vid), 1)]
            egos.append(ego[1:])
        poses = {"ego": egos[0], "vehicles": [v for v in out if v[0] not in ids]}
        if len(ids) > 1:
            poses["fleet"] = egos
        return poses

    def layout(self) -> dict[str, Any]:
        """Static geometry for pictures: road centre lines and buildings."""
        return {"kind": "roads",
                "edges": {e: [[round(x, 2), round(y, 2)] for x, y in pts]
                          for e, pts in sorted(self.net.shapes.items())},
                "buildings": {b.name: {"xy": list(b.xy), "colour": list(b.colour), "edge": b.edge}
                              for b in sorted(self.net.buildings.values(), key=lambda b: b.name)},
                "network": str(self.net.folder)}

    def snapshot(self) -> dict[str, Any]:
        """The true state for the log: vehicle 1 as the single ego ever was, and with a fleet
        every vehicle's edge, cargo and pose under `fleet`."""
        s = self._vs[0].state
        out = {"edge": s.edge, "cargo": sorted(s.cargo), "goods_at": dict(sorted(s.goods_at.items())),
               "calls": dict(sorted(s.calls.items())), "sim_s": round(self._now(), 3)}
        if self._sumo is not None:
            x, y = self._sumo.vehicle.getPosition(self._vs[0].id)
            out["ego_xy"] = [round(x, 2), round(y, 2)]
            out["ego_angle"] = round(self._sumo.vehicle.getAngle(self._vs[0].id), 2)
            out["vehicles"] = len(self._sumo.vehicle.getIDList())
        if len(self._vs) > 1:
            fleet = []
            for v in self._vs:
                item = {"id": v.id, "edge": v.state.edge, "cargo": sorted(v.state.cargo)}
                if self._sumo is not None:
                    x, y = self._sumo.vehicle.getPosition(v.id)
                    item |= {"xy": [round(x, 2), round(y, 2)], "angle": round(self._sumo.vehicle.getAngle(v.id), 2)}
                fleet.append(item)
            out["fleet"] = fleet
        return out


def _traffic_options(traffic: dict, path) -> dict:
    """The [traffic] table as DeliveryEnv's arguments; file paths relative to the scenario."""
    allowed = {"period": "traffic_period", "horizon_s": "horizon_s", "gui": "gui", "routes": "routes",
               "additional": "additional", "depart_jitter_s": "depart_jitter_s",
               "demand_scale": "demand_scale", "warmup_s": "warmup_s"}
    unknown = sorted(set(traffic) - set(allowed))
    if unknown:
        raise NetworkError(f"{path}: [traffic] unknown key(s) {unknown}; accepted: {sorted(allowed)}")
    out = {allowed[k]: v for k, v in traffic.items()}
    base = Path(path).parent if path else Path.cwd()
    for key in ("routes", "additional"):
        if out.get(key) is not None:
            files = [(base / f).resolve() if not Path(f).is_absolute() else Path(f) for f in out[key]]
            for f, given in zip(files, out[key]):
                if not f.exists():
                    raise NetworkError(f"{path}: [traffic] {key}: {given!r} not found (looked at {f})")
                if not f.is_file():
                    raise NetworkError(f"{path}: [traffic] {key}: {given!r} is not a regular file ({f})")
            out[key] = files
    return out
