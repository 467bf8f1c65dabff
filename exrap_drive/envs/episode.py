"""The world side of an episode: task draws from the instruction pool, the schedule's toggles
and the task bookkeeping. The runner (experiments/) and the gymnasium adapter both build on it."""

from __future__ import annotations

from typing import Any

import numpy as np

from exrap_drive.core.interpreter import InstructionInterpreter
from exrap_drive.core.types import Fact, Vocabulary
from exrap_drive.envs.tasks import Task, TaskTracker
from exrap_drive.errors import InputError

EVAL_SETTING_OFFSET = 1000  # evaluation settings never overlap the training settings 0..99


def _fact_tuple(f: Fact) -> tuple[str, str, str, bool]:
    return (f.subject, f.relation, f.value, f.negated)


def compile_pool(instructions: tuple[str, ...], vocab: Vocabulary) -> list[list[Task]]:
    """The world's reading of each instruction (raises GroundingError naming the culprit).

    The embedded interpreter reads them; the sentence encoder loads only if a sentence needs
    it (an unknown word, a vague mention, a refusal's suggestions)."""
    interp = InstructionInterpreter(vocab)
    pool = []
    for text in instructions:
        pool.append([Task(-1, text, _fact_tuple(c), tuple(_fact_tuple(g) for g in goal))
                     for c, goal in interp.parse(text)])
    return pool


def _keys(tasks: list[Task], vocab: Vocabulary) -> dict[tuple[str, str], tuple]:
    out = {}
    for task in tasks:
        for g in task.goal:
            kind = "place" if g[1] in vocab.location_relations or g[1] in vocab.place_relation.values() \
                else str(sorted(vocab.group_of(g[2]) or [g[2]]))
            out[(g[0], kind)] = g
    return out


def draw_tasks(pool: list[list[Task]], scale: int, seed: int, vocab: Vocabulary) -> list[Task]:
    """`scale` instructions drawn by seed, skipping ones whose goals fight an earlier pick
    (two places for one towel), so that completing one task never undoes another."""
    if scale > len(pool):
        raise InputError(f"scale {scale} exceeds the {len(pool)} instructions in the scenario")
    rng = np.random.default_rng([seed, 31])
    order = [int(i) for i in rng.permutation(len(pool))]
    chosen, taken, rest = [], {}, []
    for i in order:
        keys = _keys(pool[i], vocab)
        if any(k in taken and taken[k] != g for k, g in keys.items()):
            rest.append(i)
            continue
        chosen.append(i)
        taken.update(keys)
        if len(chosen) == scale:
            break
    chosen += rest[: scale - len(chosen)]
    tasks = []
    for i in chosen:
        for t in pool[i]:
            tasks.append(Task(len(tasks), t.instruction, t.condition, t.goal))
    return tasks


class EpisodeWorld:
    """The world side of an episode: the environment, its tasks, the schedule's toggles and
    the task bookkeeping. The runner and the gymnasium environments both drive it."""

    def __init__(self, env, tasks: list[Task], schedule, seed: int, setting: int):
        self.env, self.tasks, self.schedule = env, tasks, schedule
        self.seed, self.setting = seed, setting
        self.rng = np.random.default_rng([seed, 17])
        self.sim_s = 0.0
        self.t = 0

    def reset(self) -> list[dict]:
        env = self.env
        env.reset(self.seed, self.setting)
        env.set_tasks(self.tasks)
        for task in self.tasks:  # initial conditions: each true with probability 1/2
            env.set_condition(task, bool(self.rng.random() < 0.5), self.rng)
        self.tracker = TaskTracker(len(self.tasks))
        self.truths = [env.holds(t.condition) for t in self.tasks]
        return self.tracker.start(self.truths, self.sim_s)

    def open_goals(self) -> list[Fact]:
        return [Fact(*g) for task, tr in zip(self.tasks, self.truths) if tr for g in task.goal]

    def step(self, skill: str, believed: set[tuple] = frozenset()) -> tuple[Any, list[dict]]:
        """Run one skill, then the schedule; returns the outcome and the task events."""
        self.t += 1
        t, env, tasks = self.t, self.env, self.tasks
        outcome = env.step(skill)
        self.sim_s += outcome.duration_s
        events = self.tracker.detect(t, {i for i, task in enumerate(tasks) if task.condition in believed})
        self.truths = [env.holds(task.condition) for task in tasks]
        events += self.tracker.observe(t, self.truths, "agent", self.sim_s)
        if self.schedule.fires(t, self.rng):
            _toggle(env, tasks, self.rng)
            self.truths = [env.holds(task.condition) for task in tasks]
            events += self.tracker.observe(t, self.truths, "world", self.sim_s)
        return outcome, events


    def step_fleet(self, skills: list[str], believed: set[tuple] = frozenset()) -> tuple[list[Any], list[dict]]:
        """One skill per vehicle (env.step_fleet), then the schedule, as `step`. A completion
        names the vehicle that served it (1-based `vehicle`), where the world tells."""
        self.t += 1
        t, env, tasks = self.t, self.env, self.tasks
        env.served_by = {}
        outcomes = env.step_fleet(skills)
        self.sim_s += env.last_step_s
        events = self.tracker.detect(t, {i for i, task in enumerate(tasks) if task.condition in believed})
        self.truths = [env.holds(task.condition) for task in tasks]
        done = self.tracker.observe(t, self.truths, "agent", self.sim_s)
        for ev in done:
            k = env.served_by.get(tasks[ev["task"]].condition[0])
            if ev["kind"] == "completion" and k is not None:
                ev["vehicle"] = k + 1
        events += done
        if self.schedule.fires(t, self.rng):
            _toggle(env, tasks, self.rng)
            self.truths = [env.holds(task.condition) for task in tasks]
            events += self.tracker.observe(t, self.truths, "world", self.sim_s)
        return outcomes, events


def _toggle(env, tasks: list[Task], rng: np.random.Generator) -> None:
    """The world toggles one active instruction's condition, chosen uniformly; a condition the
    world cannot toggle now (the agent holds the object) passes the turn to another."""
    for i in rng.permutation(len(tasks)):
        task = tasks[int(i)]
        if env.set_condition(task, not env.holds(task.condition), rng):
            return
