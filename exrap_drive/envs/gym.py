"""Gymnasium environments: `exrap/Home-v0` and `exrap/SumoDelivery-v0`.

`import exrap_drive` registers both ids; `gymnasium.make("exrap/Home-v0")` then imports this
module, and `gymnasium.make("exrap_drive.envs.gym:exrap/Home-v0")` imports it first by name.

The observation is the admissibility mask and the step counter; what an agent reasons with
goes in `info` (gymnasium 1.x wrappers no longer forward custom attributes): the observed
triples, the places seen completely, the admissible skills, and at reset the static facts,
the skill table and the active instructions. The reward is the number of task instances
completed by the step. Per-episode variation goes through reset(seed=..., options=...) and
never changes the spaces.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from exrap_drive.envs.episode import EVAL_SETTING_OFFSET, EpisodeWorld, compile_pool, draw_tasks
from exrap_drive.envs.limits import MAX_SCALE, MAX_STEPS
from exrap_drive.envs.schedules import builtin_schedules
from exrap_drive.errors import InputError


def _count(value: Any, name: str, lo: int, hi: int) -> int:
    """An integer argument in [lo, hi] (no bool, no float): the CLI's checks, in its words."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= int(value) <= hi:
        raise InputError(f"{name} must be an integer in {lo}..{hi}, got {value!r}")
    return int(value)


def _schedule(name: str):
    """A built-in schedule by name, or InputError listing them."""
    schedules = builtin_schedules()
    if name not in schedules:
        raise InputError(f"schedule must be one of {', '.join(sorted(schedules))}, got {name!r}")
    return schedules[name]


class _ExrapEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self, env, instructions, scale: int = 5, steps: int = 150, schedule: str = "medium"):
        self.env = env
        self.pool = compile_pool(tuple(instructions), env.vocab)
        self.scale = _count(scale, "scale", 1, min(MAX_SCALE, len(self.pool)))
        self.steps = _count(steps, "steps", 1, MAX_STEPS)
        self.schedule = _schedule(schedule)
        self.skills = tuple(env.skills)
        self.action_space = spaces.Discrete(len(self.skills))
        self.observation_space = spaces.Dict({
            "mask": spaces.MultiBinary(len(self.skills)),
            "t": spaces.Discrete(steps + 1),
        })
        self._world: EpisodeWorld | None = None

    def _obs(self) -> tuple[dict, dict]:
        o = self.env.observe()
        mask = np.array([z in o.admissible for z in self.skills], dtype=np.int8)
        info = {"triples": list(o.triples), "covers": list(o.covers), "admissible": list(o.admissible),
                "sim_s": self._world.sim_s}
        return {"mask": mask, "t": self._world.t}, info

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        episode = int(self.np_random.integers(1 << 30)) if seed is None else int(seed)
        options = options or {}
        setting = int(options.get("setting", EVAL_SETTING_OFFSET + episode))
        tasks = draw_tasks(self.pool, self.scale, episode, self.env.vocab)
        self._world = EpisodeWorld(self.env, tasks, self.schedule, episode, setting)
        events = self._world.reset()
        obs, info = self._obs()
        info.update(static=list(self.env.static()), skills=list(self.skills), events=events,
                    instructions=list(dict.fromkeys(t.instruction for t in tasks)))
        return obs, info

    def step(self, action):
        if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)) \
                or not self.action_space.contains(int(action)):
            raise InputError(f"action must be an integer skill index in 0..{len(self.skills) - 1}"
                             f" ({', '.join(self.skills)}), got {action!r}")
        if self._world is None:
            raise InputError("step() before reset(): call reset() first")
        skill = self.skills[int(action)]
        outcome, events = self._world.step(skill)
        obs, info = self._obs()
        info.update(success=outcome.success, duration_s=outcome.duration_s, capped=outcome.capped,
                    off_table=outcome.off_table, events=events)
        reward = float(sum(e["kind"] == "completion" for e in events))
        truncated = self._world.t >= self.steps
        return obs, reward, False, truncated, info

    def close(self):
        self.env.close()


class HomeEnv(_ExrapEnv):
    """exrap/Home-v0: the household (VirtualHome profile by default)."""

    def __init__(self, profile: str = "virtualhome", scale: int = 5, steps: int = 150,
                 schedule: str = "medium"):
        from exrap_drive.envs.home import HomeEnv as World
        from home_sim.catalog import INSTRUCTION_SETS

        super().__init__(World(profile), INSTRUCTION_SETS[profile], scale, steps, schedule)


class SumoDeliveryEnv(_ExrapEnv):
    """exrap/SumoDelivery-v0: the delivery world on libsumo (grid5x5 by default)."""

    def __init__(self, network: str | None = None, scale: int = 5, steps: int = 150,
                 schedule: str = "medium", traffic_period: float = 1.5):
        from pathlib import Path

        from pydantic import ValidationError

        from exrap_drive.envs.limits import TrafficSpec
        from exrap_drive.envs.sumo.delivery import DRIVE_INSTRUCTION_SETS, DeliveryEnv
        from exrap_drive.envs.sumo.network import load_network

        try:  # the scenario file's [traffic] checks
            TrafficSpec(period=traffic_period)
        except ValidationError as exc:
            err = exc.errors(include_url=False)[0]
            raise InputError(f"traffic_period: {err['msg'][0].lower() + err['msg'][1:]}, got {traffic_period!r}") from None
        folder = network or Path(__file__).resolve().parents[2] / "networks" / "grid5x5"
        world = DeliveryEnv(load_network(folder), traffic_period=traffic_period)
        world.check_instructions(DRIVE_INSTRUCTION_SETS["drive"], where="exrap/SumoDelivery-v0")
        super().__init__(world, DRIVE_INSTRUCTION_SETS["drive"], scale, steps, schedule)


def register_envs() -> None:
    """Kept for callers of the old name: `import exrap_drive` registers the ids already."""
    from exrap_drive import register_gymnasium_envs

    register_gymnasium_envs()


register_envs()
