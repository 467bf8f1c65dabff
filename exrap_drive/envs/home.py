"""The household adapter: joins home_sim to the ExRAP core."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from exrap_drive.core.types import Fact, Triple, Vocabulary
from exrap_drive.envs.protocol import Observation, StepOutcome
from exrap_drive.envs.tasks import Task
from home_sim.catalog import ALIASES, BASE_ROOMS, EXTRA_ROOMS, FURNITURE, MOVABLES
from home_sim.world import AGENT, House, HouseState, make_house

SKILL_SECONDS = 1.0  # the household has no clock of its own: one skill is one second


def home_vocabulary() -> Vocabulary:
    furniture = {f.name: f for f in FURNITURE}
    place_relation = {f.name: ("on" if f.surface else "inside") for f in FURNITURE
                      if f.surface or f.container}
    object_types = dict(ALIASES)
    for m in MOVABLES:
        for a in m.aliases:
            object_types[a] = m.name
    descriptions = {f.name: f.description for f in FURNITURE}
    descriptions.update({m.name: m.description for m in MOVABLES})
    # What a thing can be, and what the skills can make it: switch and open/close exist for
    # exactly the switchable and openable furniture, in both skill profiles.
    states_of = {}
    for f in FURNITURE:
        values = (frozenset({"on", "off"}) if f.switchable else frozenset()) | \
            (frozenset({"open", "closed"}) if f.openable else frozenset())
        if values:
            states_of[f.name] = values
    return Vocabulary(
        agent=AGENT,
        entities=tuple(BASE_ROOMS + EXTRA_ROOMS) + tuple(furniture) + tuple(m.name for m in MOVABLES),
        exclusive_groups=(frozenset({"on", "off"}), frozenset({"open", "closed"})),
        state_relation="is",
        location_relations={"on": "source", "inside": "source", "in": "source", "holds": "target"},
        graph_relations=frozenset({"on", "inside", "in", "adjacent", "near", "holds"}),
        object_types=object_types,
        home_of={m.name: m.home for m in MOVABLES},
        state_words={"on": "on", "off": "off", "open": "open", "opened": "open", "closed": "closed",
                     "close": "closed", "shut": "closed"},
        descriptions=descriptions,
        place_relation=place_relation,
        states_of=states_of,
        settable=dict(states_of),
        movables=frozenset(m.name for m in MOVABLES),
    )


def _fact(f: Fact) -> tuple[str, str, str, bool]:
    return (f.subject, f.relation, f.value, f.negated)


class HomeWorldModel:
    """The household's skill dynamics for the core's planners (no access to the truth)."""

    def __init__(self, house: House):
        self.house = house

    # An unseen object is as likely at any receptacle not looked at for this many steps; at one
    # looked at more recently, proportionally less likely (it may have been moved there since).
    STALE_STEPS = 20

    def belief(self, triples: Mapping[Triple, int] | Iterable[Triple]) -> HouseState:
        """The believed house from G_t (a mapping triple -> step last observed, or triples)."""
        h = self.house
        state = HouseState(agent_room=h.rooms[0])
        seen = triples if isinstance(triples, Mapping) else {}
        for s, r, o in triples:
            if s == AGENT:
                if r == "in":
                    state.agent_room = o
                elif r == "near":
                    state.near = o
                elif r == "holds":
                    state.holding = o
            elif r in ("on", "inside") and s in h.movables and o in h.spec:
                state.place[s] = (r, o)
            elif r == "is" and s in h.spec:
                (state.power if o in ("on", "off") else state.door)[s] = o
        now = max(seen.values(), default=0)
        cands = []
        for f in h.receptacles:
            t_f = seen.get(Triple(f, "in", h.furniture_room[f]), 0)  # 0: never looked at
            w = 1.0 if t_f == 0 else min(1.0, (now - t_f) / self.STALE_STEPS)
            if w > 0 and h.furniture_room[f] != state.agent_room:
                cands.append((f, w))
        state.candidates = tuple(cands)
        return state

    def predict(self, state: HouseState, skill: str) -> HouseState:
        return self.house.apply(state, skill)

    def cost_to_go(self, state: HouseState, fact: Fact) -> float:
        return self.house.cost_to_go(state, _fact(fact))

    def agent_triples(self, state: HouseState) -> list[Triple]:
        return [Triple(*t) for t in self.house.agent_triples(state)]

    def observation_cost(self, state: HouseState, subject: str) -> float | None:
        """Skills until `subject` is in view: the agent sees what is in its room. An object of
        unknown place counts the expected walk over the places it may be; None if there are
        none (or the subject is no object of this house)."""
        h = self.house
        room = h.room_of(state, subject)
        if room is not None:
            return self._walk(state.agent_room, room)
        if subject not in h.movables or not state.candidates:
            return None
        total = sum(w * self._walk(state.agent_room, h.furniture_room[f]) for f, w in state.candidates)
        return total / sum(w for _, w in state.candidates)

    def _walk(self, src: str, dst: str) -> float:
        if src == dst:
            return 0.0
        if self.house.profile == "alfred":  # goto reaches any furniture in one skill
            return 1.0
        return float(self.house.dist[src].get(dst, 99))


class HomeEnv:
    """The household world for ExRAP: observation = the agent's room.

    Args:
        profile: "virtualhome" or "alfred" (the skill profile).
    """

    name = "home"

    def __init__(self, profile: str = "virtualhome"):
        self.profile = profile
        self.vocab = home_vocabulary()
        # The skill table is the same for every setting (gymnasium spaces must not change).
        house, _ = make_house(0, profile)
        self.skills = tuple(house.skills)
        self.house: House | None = None
        self.state: HouseState | None = None

    def reset(self, seed: int, setting: int) -> None:
        self.house, self.state = make_house(setting, profile=self.profile)
        self.setting = setting
        assert tuple(self.house.skills) == self.skills  # one skill table for every layout

    def set_tasks(self, tasks: list[Task]) -> None:
        """The household needs no task knowledge: goals and conditions are plain facts."""

    def static(self) -> tuple[Triple, ...]:
        return tuple(Triple(*t) for t in self.house.static_triples())

    def observe(self) -> Observation:
        triples, covers = self.house.observe(self.state)
        adm = tuple(s for s in self.skills if self.house.admissible(self.state, s))
        return Observation(tuple(Triple(*t) for t in triples), tuple(covers), adm)

    def step(self, skill: str) -> StepOutcome:
        if not self.house.admissible(self.state, skill):
            return StepOutcome(False, SKILL_SECONDS)
        self.state = self.house.apply(self.state, skill)
        return StepOutcome(True, SKILL_SECONDS)

    def world_model(self) -> HomeWorldModel:
        return HomeWorldModel(self.house)

    def truth(self) -> HouseState:
        return self.state.copy()

    def holds(self, fact: tuple[str, str, str, bool]) -> bool:
        return self.house.holds(self.state, fact)

    def set_condition(self, task: Task, truth: bool, rng: np.random.Generator) -> bool:
        return self.house.set_fact(self.state, task.condition, truth, rng)

    def snapshot(self) -> dict[str, Any]:
        s = self.state
        return {"agent_room": s.agent_room, "near": s.near, "holding": s.holding,
                "place": {k: list(v) for k, v in sorted(s.place.items())},
                "power": dict(sorted(s.power.items())), "door": dict(sorted(s.door.items()))}

    def poses(self) -> dict[str, Any]:
        return {}

    def layout(self) -> dict[str, Any]:
        h = self.house
        return {"kind": "house", "rooms": h.rooms, "adjacency": [list(p) for p in h.adjacency],
                "furniture_room": dict(sorted(h.furniture_room.items()))}

    def close(self) -> None:
        pass
