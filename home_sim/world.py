"""The house: layout, state, skills, observations and the resident's changes."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from home_sim.catalog import BASE_ROOMS, EXTRA_ROOMS, FURNITURE, MOVABLES, Furniture, Movable

AGENT = "agent"
UNKNOWN_COST = 30.0  # cost-to-go when the object's place is unknown [skill steps]
PROFILES = ("virtualhome", "alfred")
# A fact is (subject, relation, value, negated), e.g. ("tv", "is", "on", False).
Fact = tuple[str, str, str, bool]


@dataclass
class HouseState:
    """Everything that changes. In a belief state a missing key means "unknown"."""

    agent_room: str
    near: str | None = None
    holding: str | None = None
    place: dict[str, tuple[str, str]] = field(default_factory=dict)  # obj -> (on|inside, furniture)
    power: dict[str, str] = field(default_factory=dict)  # on | off
    door: dict[str, str] = field(default_factory=dict)  # open | closed
    # Belief only: where an object of unknown place may be, with weights (receptacles looked
    # at long ago weigh more). Empty in the true state.
    candidates: tuple[tuple[str, float], ...] = ()

    def copy(self) -> HouseState:
        return HouseState(self.agent_room, self.near, self.holding, dict(self.place),
                          dict(self.power), dict(self.door), self.candidates)


class House:
    """A layout (rooms, adjacency, where furniture stands) and the rules of its skills.

    Args:
        rooms: room names.
        adjacency: pairs of adjacent rooms.
        furniture_room: furniture name -> room.
        profile: "virtualhome" (walk room|object, grab, switch, put, putin, open, close;
            walking only to adjacent rooms and to objects in the same room) or "alfred"
            (goto, grab, toggle, put, open, close).
    """

    def __init__(self, rooms: list[str], adjacency: list[tuple[str, str]],
                 furniture_room: dict[str, str], profile: str = "virtualhome"):
        if profile not in PROFILES:
            raise ValueError(f"unknown profile {profile!r}; accepted: {PROFILES}")
        self.rooms = list(rooms)
        self.adjacency = sorted(tuple(sorted(p)) for p in adjacency)
        self.furniture_room = dict(furniture_room)
        self.profile = profile
        self.spec: dict[str, Furniture] = {f.name: f for f in FURNITURE if f.name in furniture_room}
        self.movables: dict[str, Movable] = {m.name: m for m in MOVABLES}
        self.neighbours: dict[str, set[str]] = {r: set() for r in self.rooms}
        for a, b in self.adjacency:
            self.neighbours[a].add(b)
            self.neighbours[b].add(a)
        self.dist = {r: self._bfs(r) for r in self.rooms}
        self.skills = self._all_skills()
        self.receptacles = sorted(f for f, s in self.spec.items() if s.surface or s.container)

    def _bfs(self, src: str) -> dict[str, int]:
        dist = {src: 0}
        queue = deque([src])
        while queue:
            u = queue.popleft()
            for v in sorted(self.neighbours[u]):
                if v not in dist:
                    dist[v] = dist[u] + 1
                    queue.append(v)
        return dist

    # -- skills ----------------------------------------------------------------------------
    def _all_skills(self) -> list[str]:
        furn = sorted(self.spec)
        movs = sorted(self.movables)
        things = furn + movs
        sw = [f for f in furn if self.spec[f].switchable]
        op = [f for f in furn if self.spec[f].openable]
        if self.profile == "virtualhome":
            # Every room name the catalog knows, so the table is the same for every layout.
            out = [f"walk {r}" for r in BASE_ROOMS + EXTRA_ROOMS] + [f"walk {x}" for x in things]
            out += [f"grab {o}" for o in movs] + [f"switch {f}" for f in sw]
            out += [f"put {f}" for f in furn if self.spec[f].surface]
            out += [f"putin {f}" for f in furn if self.spec[f].container]
        else:
            out = [f"goto {x}" for x in things] + [f"grab {o}" for o in movs]
            out += [f"toggle {f}" for f in sw]
            out += [f"put {f}" for f in furn if self.spec[f].surface or self.spec[f].container]
        out += [f"open {f}" for f in op] + [f"close {f}" for f in op]
        return out

    def room_of(self, state: HouseState, x: str) -> str | None:
        if x in self.furniture_room:
            return self.furniture_room[x]
        if state.holding == x:
            return state.agent_room
        p = state.place.get(x)
        return self.furniture_room[p[1]] if p else None

    def at(self, state: HouseState, furniture: str) -> bool:
        """Near the furniture, or near an object standing on or in it."""
        if state.near == furniture:
            return True
        p = state.place.get(state.near) if state.near else None
        return p is not None and p[1] == furniture

    def admissible(self, state: HouseState, skill: str) -> bool:
        verb, _, arg = skill.partition(" ")
        spec = self.spec.get(arg)
        if verb == "walk":
            if arg in self.neighbours:
                return arg in self.neighbours[state.agent_room]
            return arg != state.near and arg != state.holding and \
                self.room_of(state, arg) == state.agent_room
        if verb == "goto":
            if arg in self.spec:
                return arg != state.near
            return arg != state.holding and self.room_of(state, arg) == state.agent_room \
                and arg != state.near
        if verb == "grab":
            p = state.place.get(arg)
            if state.holding is not None or p is None:
                return False
            if state.near != arg and not self.at(state, p[1]):
                return False
            return not (p[0] == "inside" and self.spec[p[1]].openable and state.door.get(p[1]) != "open")
        if spec is None or not self.at(state, arg):
            return False
        if verb in ("switch", "toggle"):
            return spec.switchable
        if verb in ("open", "close"):
            want = "closed" if verb == "open" else "open"
            return spec.openable and state.door.get(arg) == want
        if verb == "put":
            if state.holding is None:
                return False
            if spec.surface:
                return True
            return self.profile == "alfred" and spec.container and \
                (not spec.openable or state.door.get(arg) == "open")
        if verb == "putin":
            return state.holding is not None and spec.container and \
                (not spec.openable or state.door.get(arg) == "open")
        return False

    def apply(self, state: HouseState, skill: str) -> HouseState:
        """The state after `skill` (no admissibility check; unknowns stay unknown)."""
        s = state.copy()
        verb, _, arg = skill.partition(" ")
        if verb == "walk" and arg in self.neighbours:
            s.agent_room, s.near = arg, None
        elif verb in ("walk", "goto"):
            room = self.room_of(s, arg)
            if room is not None:
                s.agent_room = room
            s.near = arg
        elif verb == "grab":
            s.place.pop(arg, None)
            s.holding = arg
        elif verb in ("switch", "toggle"):
            cur = s.power.get(arg)
            if cur is not None:
                s.power[arg] = "off" if cur == "on" else "on"
        elif verb in ("open", "close"):
            s.door[arg] = "open" if verb == "open" else "closed"
        elif verb in ("put", "putin") and s.holding is not None:
            spec = self.spec[arg]
            rel = "inside" if verb == "putin" or not spec.surface else "on"
            s.place[s.holding] = (rel, arg)
            s.holding = None
        return s

    # -- observation -----------------------------------------------------------------------
    def static_triples(self) -> list[tuple[str, str, str]]:
        out = [(a, "adjacent", b) for a, b in self.adjacency]
        out += [(f, "in", r) for f, r in sorted(self.furniture_room.items())]
        return out

    def observe(self, state: HouseState) -> tuple[list[tuple[str, str, str]], list[str]]:
        """Triples the agent sees in its room, and the places it sees completely."""
        room = state.agent_room
        out = [(AGENT, "in", room)]
        if state.near:
            out.append((AGENT, "near", state.near))
        if state.holding:
            out.append((AGENT, "holds", state.holding))
        here = sorted(f for f, r in self.furniture_room.items() if r == room)
        for f in here:
            out.append((f, "in", room))
            if f in state.power:
                out.append((f, "is", state.power[f]))
            if f in state.door:
                out.append((f, "is", state.door[f]))
        for o, (rel, f) in sorted(state.place.items()):
            if self.furniture_room[f] == room:
                out.append((o, rel, f))
        return out, [room] + here

    def agent_triples(self, state: HouseState) -> list[tuple[str, str, str]]:
        out = [(AGENT, "in", state.agent_room)]
        if state.near:
            out.append((AGENT, "near", state.near))
        if state.holding:
            out.append((AGENT, "holds", state.holding))
        return out

    # -- facts -----------------------------------------------------------------------------
    def holds(self, state: HouseState, fact: Fact) -> bool:
        subject, rel, value, negated = fact
        if rel == "is":
            table = state.power if value in ("on", "off") else state.door
            truth = table.get(subject) == value
        else:
            truth = state.place.get(subject) == (rel, value)
        return truth != negated

    def set_fact(self, state: HouseState, fact: Fact, truth: bool, rng: np.random.Generator) -> bool:
        """The resident makes `fact` true or false. False if it cannot (the agent holds it)."""
        subject, rel, value, negated = fact
        positive = truth != negated
        if rel == "is":
            table = state.power if value in ("on", "off") else state.door
            other = {"on": "off", "off": "on", "open": "closed", "closed": "open"}[value]
            table[subject] = value if positive else other
            return True
        if state.holding == subject:
            return False
        if positive:
            state.place[subject] = (rel, value)
        else:
            choices = [f for f in self.receptacles if f != value and
                       (state.place.get(subject) or ("", ""))[1] != f]
            f = choices[int(rng.integers(len(choices)))]
            spec = self.spec[f]
            state.place[subject] = ("on" if spec.surface else "inside", f)
        if state.near == subject:
            state.near = None
        return True

    # -- planning help (the dynamics are known; the state may be a belief) -------------------
    def reach(self, state: HouseState, x: str) -> float | None:
        """Skills until the agent is near x (or near the furniture that holds x)."""
        if state.near == x or state.holding == x or (x in self.spec and self.at(state, x)):
            return 0.0
        if x not in self.spec:
            p = state.place.get(x)
            if p is None:
                return None
            if self.at(state, p[1]):
                return 0.0
            x = p[1]
        if self.profile == "alfred":
            return 1.0
        room = self.furniture_room[x]
        return float(self.dist[state.agent_room].get(room, 99) + 1)

    def cost_to_go(self, state: HouseState, fact: Fact) -> float:
        """Skill steps to make a positive fact true from `state` (exact when fully known)."""
        subject, rel, value, negated = fact
        if negated:
            return 0.0 if self.holds(state, fact) else 1.0
        if self.holds(state, fact):
            return 0.0
        if rel == "is":
            r = self.reach(state, subject)
            return UNKNOWN_COST if r is None else r + 1.0
        dest = self._open_cost(state, value, rel)
        if state.holding == subject:
            return self.reach(state, value) + dest + 1.0
        p = state.place.get(subject)
        if p is None:
            if not state.candidates:
                return UNKNOWN_COST
            # Unknown place: the expected cost over the places it may be.
            total = weight = 0.0
            for f, w in state.candidates:
                s = state.copy()
                s.place[subject] = ("on" if self.spec[f].surface else "inside", f)
                total += w * self.cost_to_go(s, fact)
                weight += w
            return total / weight
        r = self.reach(state, subject)
        grab = 1.0 + self._open_cost(state, p[1], p[0]) + (1.0 if state.holding else 0.0)
        if self.profile == "alfred":
            move = 1.0
        else:
            move = float(self.dist[self.furniture_room[p[1]]][self.furniture_room[value]] + 1)
        return r + grab + move + dest + 1.0

    def _open_cost(self, state: HouseState, furniture: str, rel: str) -> float:
        spec = self.spec[furniture]
        if rel == "inside" and spec.openable and state.door.get(furniture) != "open":
            return 1.0
        return 0.0


def make_house(setting: int, profile: str = "virtualhome") -> tuple[House, HouseState]:
    """A layout and initial placement, deterministic in `setting`.

    Settings 0-9 are the training settings (expert demonstrations); evaluation uses
    settings >= 1000. Each has 6 or 7 rooms in a random tree with at most one extra door.
    """
    rng = np.random.default_rng([setting, 1234])
    n_extra = 2 + int(rng.integers(2))
    rooms = list(BASE_ROOMS) + [str(r) for r in rng.choice(EXTRA_ROOMS, size=n_extra, replace=False)]
    order = [rooms[i] for i in rng.permutation(len(rooms))]
    adjacency = []
    for i in range(1, len(order)):
        adjacency.append((order[i], order[int(rng.integers(max(0, i - 2), i))]))
    furniture_room = {}
    for f in FURNITURE:
        options = [r for r in f.rooms if r in rooms]
        furniture_room[f.name] = options[0] if options else str(rng.choice(BASE_ROOMS))
    house = House(rooms, adjacency, furniture_room, profile)
    state = HouseState(agent_room=str(rng.choice(rooms)))
    for f in sorted(house.spec):
        spec = house.spec[f]
        if spec.switchable:
            state.power[f] = "on" if rng.random() < 0.5 else "off"
        if spec.openable:
            state.door[f] = "open" if rng.random() < 0.5 else "closed"
    for m in sorted(house.movables):
        f = house.receptacles[int(rng.integers(len(house.receptacles)))]
        state.place[m] = ("on" if house.spec[f].surface else "inside", f)
    return house, state
