"""A fleet as a PettingZoo ParallelEnv: `exrap_drive.envs.multi.SumoFleetEnv` (also
`exrap_drive.envs.multi.parallel_env(...)`, PettingZoo's convention).

Agents `vehicle_1` .. `vehicle_N` drive in one SUMO world (the drive world with `fleet = N`).
Each step every live agent gives one skill index; the vehicles drive their skills together
(DeliveryEnv.step_fleet) and the schedule runs once, as in `exrap-drive run --fleet N`. Each
agent's observation is its own admissibility mask and the step counter, as in the gymnasium
environments; what it reasons with goes in its `infos` entry (its observed triples, the
places seen completely, its admissible skills; at reset the static facts, the skill table and
the instructions). An agent's reward is the task instances it completed in the step (the
vehicle that delivered the goods); every agent is truncated at the episode's last step.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
from gymnasium import spaces

from exrap_drive.envs.episode import EVAL_SETTING_OFFSET, EpisodeWorld, compile_pool, draw_tasks
from exrap_drive.envs.gym import _count, _schedule
from exrap_drive.envs.limits import MAX_FLEET, MAX_SCALE, MAX_STEPS
from exrap_drive.errors import InputError

try:
    from pettingzoo import ParallelEnv
except ImportError:  # pragma: no cover (pettingzoo is a dependency; the error says how to get it)
    ParallelEnv = object  # type: ignore[misc,assignment]


class SumoFleetEnv(ParallelEnv):
    """exrap fleet: N delivery vehicles in one libsumo world (grid5x5 by default)."""

    metadata = {"render_modes": [], "name": "exrap_sumo_fleet_v0", "is_parallelizable": True}

    def __init__(self, fleet: int = 2, network: str | None = None, scale: int = 5, steps: int = 150,
                 schedule: str = "medium", traffic_period: float = 1.5):
        if ParallelEnv is object:
            raise InputError("the fleet environment needs PettingZoo: pip install pettingzoo")
        from pathlib import Path

        from exrap_drive.envs.sumo.delivery import DeliveryEnv, delivery_instructions
        from exrap_drive.envs.sumo.network import load_network

        n = _count(fleet, "fleet", 1, MAX_FLEET)
        folder = network or Path(__file__).resolve().parents[2] / "networks" / "grid5x5"
        net = load_network(folder)
        self.world = DeliveryEnv(net, traffic_period=traffic_period, fleet=n)
        instructions = delivery_instructions(tuple(sorted(net.buildings)))  # the network's own buildings
        self.pool = compile_pool(tuple(instructions), self.world.vocab)
        self.scale = _count(scale, "scale", 1, min(MAX_SCALE, len(self.pool)))
        self.steps = _count(steps, "steps", 1, MAX_STEPS)
        self.schedule = _schedule(schedule)
        self.skills = tuple(self.world.skills)
        self.possible_agents = [f"vehicle_{k + 1}" for k in range(n)]
        self.agents: list[str] = []
        self._episode: EpisodeWorld | None = None

    @functools.lru_cache(maxsize=None)  # noqa: B019 (PettingZoo's documented pattern: one space per agent)
    def observation_space(self, agent: str) -> spaces.Dict:
        return spaces.Dict({"mask": spaces.MultiBinary(len(self.skills)), "t": spaces.Discrete(self.steps + 1)})

    @functools.lru_cache(maxsize=None)  # noqa: B019
    def action_space(self, agent: str) -> spaces.Discrete:
        return spaces.Discrete(len(self.skills))

    def _observe(self) -> tuple[dict, dict]:
        obs, infos = {}, {}
        for k, a in enumerate(self.possible_agents):
            o = self.world.observe(k)
            obs[a] = {"mask": np.array([z in o.admissible for z in self.skills], dtype=np.int8),
                      "t": self._episode.t}
            infos[a] = {"triples": list(o.triples), "covers": list(o.covers), "admissible": list(o.admissible),
                        "sim_s": self._episode.sim_s}
        return obs, infos

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        episode = int(np.random.default_rng().integers(1 << 30)) if seed is None else int(seed)
        options = options or {}
        setting = int(options.get("setting", EVAL_SETTING_OFFSET + episode))
        tasks = draw_tasks(self.pool, self.scale, episode, self.world.vocab)
        self._episode = EpisodeWorld(self.world, tasks, self.schedule, episode, setting)
        events = self._episode.reset()
        self.agents = list(self.possible_agents)
        obs, infos = self._observe()
        shared = {"static": list(self.world.static()), "skills": list(self.skills), "events": events,
                  "instructions": list(dict.fromkeys(t.instruction for t in tasks))}
        for a in infos:
            infos[a].update(shared)
        return obs, infos

    def step(self, actions: dict[str, Any]):
        if self._episode is None or not self.agents:
            raise InputError("step() before reset() (or after the episode ended): call reset() first")
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise InputError(f"actions: no skill for {', '.join(missing)} (every live agent acts each step)")
        skills = []
        for a in self.possible_agents:
            act = actions[a]
            if isinstance(act, (bool, np.bool_)) or not isinstance(act, (int, np.integer)) \
                    or not 0 <= int(act) < len(self.skills):
                raise InputError(f"actions[{a!r}] must be an integer skill index in 0..{len(self.skills) - 1}"
                                 f" ({', '.join(self.skills)}), got {act!r}")
            skills.append(self.skills[int(act)])
        outcomes, events = self._episode.step_fleet(skills)
        obs, infos = self._observe()
        rewards = {a: 0.0 for a in self.agents}
        for e in events:
            if e["kind"] == "completion":
                rewards[self.possible_agents[e.get("vehicle", 1) - 1]] += 1.0
        for a, o in zip(self.possible_agents, outcomes):
            infos[a].update(success=o.success, duration_s=o.duration_s, capped=o.capped, off_table=o.off_table,
                            events=events)
        done = self._episode.t >= self.steps
        terminations = {a: False for a in self.agents}
        truncations = {a: done for a in self.agents}
        if done:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def close(self):
        self.world.close()


def parallel_env(**kw) -> SumoFleetEnv:
    return SumoFleetEnv(**kw)
