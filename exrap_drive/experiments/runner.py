"""The episode runner: one world, one agent, one schedule, one seed -> metrics and an MCAP."""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import exrap_drive
from exrap_drive.agents import AgentContext, make_agent
from exrap_drive.core.agent import EpisodeInfo, StepInput
from exrap_drive.core.demos import DemoIndex, load_demos
from exrap_drive.core.interpreter import GrammarInterpreter
from exrap_drive.core.retrieval import LexicalEncoder, MiniLMEncoder, TextEncoder
from exrap_drive.core.types import Fact, Vocabulary
from exrap_drive.envs.tasks import Task, TaskTracker, episode_outcome, metrics_from_events
from exrap_drive.errors import InputError, OutputError
from exrap_drive.experiments.scenario import Scenario
from exrap_drive.experiments.stats import mean_ci95
from exrap_drive.recording import scene, topics
from exrap_drive.recording.writer import EpisodeWriter

DATA = Path(exrap_drive.__file__).parent / "data"
EVAL_SETTING_OFFSET = 1000  # evaluation settings never overlap the training settings 0..99


class LazyEncoder:
    """MiniLM loaded on first use (grounding a vague mention is rare; loading costs ~8 s)."""

    name = "minilm"

    def __init__(self) -> None:
        self._enc: MiniLMEncoder | None = None

    def encode(self, texts):
        if self._enc is None:
            self._enc = MiniLMEncoder()
        return self._enc.encode(texts)


def build_env(scenario: Scenario):
    if scenario.env == "home":
        from exrap_drive.envs.home import HomeEnv

        return HomeEnv(scenario.profile)
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    return DeliveryEnv.from_scenario(scenario)


def build_encoder(scenario: Scenario, vocab: Vocabulary) -> TextEncoder:
    if scenario.retriever == "lexical":
        corpus = list(vocab.entities) + [f"{e} {d}" for e, d in vocab.descriptions.items()]
        return LexicalEncoder(corpus)
    return MiniLMEncoder()


def demo_path(scenario: Scenario) -> Path:
    name = f"home-{scenario.profile}" if scenario.env == "home" else "drive"
    return DATA / "demos" / f"{name}.jsonl.gz"


def load_demo_index(scenario: Scenario) -> DemoIndex | None:
    path = demo_path(scenario)
    if not path.is_file():
        return None
    _, trajs = load_demos(path)
    return DemoIndex([d for traj in trajs for d in traj])


def _fact_tuple(f: Fact) -> tuple[str, str, str, bool]:
    return (f.subject, f.relation, f.value, f.negated)


def compile_pool(instructions: tuple[str, ...], vocab: Vocabulary) -> list[list[Task]]:
    """The world's reading of each instruction (raises GroundingError naming the culprit)."""
    interp = GrammarInterpreter(vocab, LazyEncoder())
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


@dataclass
class RunContext:
    """Everything validated and built once per run (reused across seeds)."""

    scenario: Scenario
    env: Any
    pool: list[list[Task]]
    agent_ctx: AgentContext
    reasoner_name: str
    new_reasoner: Callable[[], Any] | None = None


def prepare(scenario: Scenario, agent_name: str, schedule: str, lm: str = "embedded",
            use_cache: bool = True, interpreter: str | None = None) -> RunContext:
    """Check every input and build the shared parts; raises InputError before any output."""
    from exrap_drive.agents import REGISTRY
    from exrap_drive.reasoners import parse_lm, reasoner_factory

    if agent_name not in REGISTRY:
        raise InputError(f"unknown agent {agent_name!r}; accepted: {', '.join(sorted(REGISTRY))}")
    if schedule not in scenario.schedules:
        raise InputError(f"unknown schedule {schedule!r}; accepted: {', '.join(sorted(scenario.schedules))}"
                         " (add one under [schedules.NAME] in the scenario)")
    env = build_env(scenario)
    pool = compile_pool(scenario.instructions, env.vocab)
    if scenario.scale > len(pool):
        raise InputError(f"{scenario.path}: scale {scenario.scale} exceeds the {len(pool)} instructions")
    parse_lm(lm)  # a bad --lm is bad input, before anything loads
    needs_encoder = agent_name not in ("oracle", "random")
    encoder = build_encoder(scenario, env.vocab) if needs_encoder else LexicalEncoder()
    factory, name = reasoner_factory(lm, env.vocab, encoder, use_cache=use_cache, interpreter=interpreter,
                                     max_new_tokens=scenario.agent_config.max_new_tokens)
    reasoner = factory()
    # The agent's own interpreter must ground every instruction it may be given.
    reasoner.interpret(scenario.instructions)
    demos = load_demo_index(scenario) if needs_encoder else None
    ctx = AgentContext(reasoner, encoder, demos, scenario.agent_config)
    return RunContext(scenario, env, pool, ctx, name, factory)


def check_world(rc: RunContext, seed: int) -> None:
    """What starting an episode needs, checked before any output: for a drive world, the first
    seed's background traffic (generated now, cached for the episode) and SUMO's load of it."""
    env = rc.env
    if getattr(env, "name", "") != "drive":
        return
    from exrap_drive.envs.sumo.network import background_routes
    from exrap_drive.envs.sumo.validate import check_sumo_loads

    net = env.net
    routes = background_routes(net, EVAL_SETTING_OFFSET + seed, env.horizon_s, env.traffic_period)
    check_sumo_loads(net.folder, net.net_file, net.add_file, routes)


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


def run_episode(rc: RunContext, agent_name: str, schedule_name: str, seed: int,
                mcap_path: Path | None, setting: int | None = None, steps: int | None = None,
                on_step: Callable[[StepInput, Any, list[Task], list[bool]], None] | None = None,
                progress: Callable[[int, int], None] | None = None,
                render: bool = False) -> dict[str, Any]:
    """Run one episode; record it to `mcap_path` if given (with rendered frames on
    /camera/render when `render`). Returns its metrics."""
    sc = rc.scenario
    env = rc.env
    steps = steps or sc.steps
    setting = EVAL_SETTING_OFFSET + seed if setting is None else setting
    # A fresh reasoner per episode: its estimates and counters must not leak between episodes.
    ctx = rc.agent_ctx
    reasoner = rc.new_reasoner() if rc.new_reasoner else ctx.reasoner
    ctx = AgentContext(reasoner, ctx.encoder, ctx.demos, ctx.config)
    agent = make_agent(agent_name, ctx)
    tasks = draw_tasks(rc.pool, sc.scale, seed, env.vocab)
    world_side = EpisodeWorld(env, tasks, sc.schedules[schedule_name], seed, setting)
    events = world_side.reset()
    world = env.world_model()
    agent.reset(EpisodeInfo(seed, tuple(dict.fromkeys(t.instruction for t in tasks)), env.vocab,
                            env.static(), env.skills, world))
    all_goals = [Fact(*g) for t in tasks for g in t.goal]
    meta = {"env": sc.env, "profile": sc.profile if sc.env == "home" else "", "agent": agent_name,
            "reasoner": rc.reasoner_name, "schedule": schedule_name, "seed": seed,
            "setting": setting, "steps": steps, "scale": sc.scale,
            "instructions": json.dumps([t.instruction for t in tasks]),
            "tasks": json.dumps([{"instruction": t.instruction, "condition": list(t.condition),
                                  "goal": [list(g) for g in t.goal]} for t in tasks]),
            "reasoner_settings": json.dumps(reasoner.describe(), sort_keys=True),
            "version": exrap_drive.__version__, "schema_version": topics.SCHEMA_VERSION}
    writer = EpisodeWriter(mcap_path, meta, sc.resolved()) if mcap_path else None
    all_events = list(events)
    agent_ms = []
    env_ms = []
    capped = 0
    last_success = True
    done_t = -1  # the last step recorded whole (its events and metrics are in the log)
    try:
        layout = env.layout()
        painter = _painter(env, layout) if render and writer else None
        if writer:
            writer.write(topics.SCENE, 0, scene.scene_static(layout))
            for ev in events:
                writer.write(topics.TASK_EVENTS, 0, {**ev, "instruction": tasks[ev["task"]].instruction})
                writer.write(topics.LOG, 0, scene.log_message(0, _describe(ev, tasks)))
            writer.end_step()
        done_t = 0
        for t in range(1, steps + 1):
            obs = env.observe()
            truth = None
            if agent.needs_truth:
                truth = {"state": env.truth(), "all_goals": all_goals, "open_goals": world_side.open_goals()}
            step_in = StepInput(t, obs.triples, obs.covers, obs.admissible, last_success, truth)
            a0 = time.perf_counter()
            decision = agent.act(step_in)
            a1 = time.perf_counter()
            if on_step is not None:
                on_step(step_in, decision, tasks, world_side.truths)
            sim_before = world_side.sim_s
            outcome, step_events = world_side.step(decision.skill,
                                                   {_fact_tuple(f) for f in decision.believed})
            a2 = time.perf_counter()
            agent_ms.append((a1 - a0) * 1e3)
            env_ms.append((a2 - a1) * 1e3)
            capped += outcome.capped
            last_success = outcome.success and not outcome.capped
            all_events += step_events
            if writer:
                _record_step(writer, t, sim_before, world_side.sim_s, obs, decision, outcome, tasks,
                             world_side.truths, step_events, env, agent_ms[-1], env_ms[-1], all_events,
                             layout, painter)
            done_t = t
            if progress is not None:
                progress(t, steps)
    finally:
        # One definition with `logs metrics` and `logs info`: the steps recorded whole.
        result = episode_outcome(all_events, max(done_t, 0))
        pending = sys.exc_info()[1]  # an exception on its way out (an interrupt, a full disk)
        if writer:
            try:
                writer.add_metadata("outcome", {**{k: json.dumps(v) for k, v in result.items()},
                                                "steps_done": max(done_t, 0)})
                writer.finish()
            except OutputError:
                if pending is None:  # else the error on its way out says it (and it is often this one)
                    raise
    result.update({
        "seed": seed, "setting": setting, "steps": steps, "mcap": str(mcap_path) if mcap_path else None,
        "sim_s": world_side.sim_s, "capped_skills": capped,
        "agent_ms_median": float(np.median(agent_ms)) if agent_ms else None,
        "env_ms_median": float(np.median(env_ms)) if env_ms else None,
        "agent_s": sum(agent_ms) / 1e3, "env_s": sum(env_ms) / 1e3,
        "reasoner_stats": dict(getattr(reasoner, "stats", {}) or {}),
        "wall_s": (sum(agent_ms) + sum(env_ms)) / 1e3,
    })
    return result


def _toggle(env, tasks: list[Task], rng: np.random.Generator) -> None:
    """The world toggles one active instruction's condition, chosen uniformly; a condition the
    world cannot toggle now (the agent holds the object) passes the turn to another."""
    for i in rng.permutation(len(tasks)):
        task = tasks[int(i)]
        if env.set_condition(task, not env.holds(task.condition), rng):
            return


def _painter(env, layout: dict):
    """A frame renderer for `run --render` (pictures cost time: off unless asked for)."""
    from exrap_drive.recording.render import DriveRenderer, HomeRenderer

    if layout["kind"] == "roads":
        r = DriveRenderer(layout["network"], (480, 480), "ego")
        return r.frame
    h = HomeRenderer((480, 480))
    return lambda rec: h.frame(rec, layout)


def _describe(ev: dict, tasks: list[Task]) -> str:
    text = tasks[ev["task"]].instruction
    if ev["kind"] == "onset":
        return f"condition became true: {text}"
    if ev["kind"] == "detection":
        return f"agent believes (after {ev['t'] - ev['onset']} steps): {text}"
    if ev["kind"] == "completion":
        return f"completed after {ev['pending']} steps: {text}"
    return f"lapsed after {ev['pending']} steps: {text}"


def _record_step(writer, t, sim_before, sim_s, obs, decision, outcome, tasks, truths, events, env,
                 agent_ms, env_ms, all_events, layout, painter=None) -> None:
    ns0, ns1 = int(round(sim_before * 1e9)), int(round(sim_s * 1e9))
    writer.write(topics.OBSERVATION, ns0, {"t": t, "triples": [list(x) for x in obs.triples],
                                           "covers": list(obs.covers)})
    if decision.queries:
        writer.write(topics.QUERY_EVALS, ns0, {"t": t, "active": decision.active, "queries": [
            {"query": q.query, "text": q.text, "p": q.p, "entropy": q.entropy, "prior": q.prior,
             "kept": q.kept, "samples": q.samples, "projected": q.projected, "refined": q.refined,
             "retrieved": [list(x) for x in q.retrieved]} for q in decision.queries]})
    writer.write(topics.SKILL, ns1, {
        "t": t, "skill": decision.skill, "success": outcome.success, "duration_s": outcome.duration_s,
        "capped": outcome.capped, "admissible": list(obs.admissible),
        "values": {z: {"v_t": v[0], "v_r": v[1], "total": v[2]} for z, v in decision.values.items()}})
    if decision.memory:
        writer.write(topics.MEMORY, ns1, {"t": t, **decision.memory})
    writer.write(topics.TIMING, ns1, {"t": t, "agent_ms": agent_ms, "env_ms": env_ms,
                                      "parts_ms": decision.timing_ms})
    snap = env.snapshot()
    writer.write(topics.TRUTH, ns1, {"t": t, "conditions": truths, "state": snap})
    poses = env.poses()
    if poses:
        writer.write(topics.POSES, ns1, {"t": t, **poses})
    writer.write(topics.SCENE, ns1, scene.scene_step(layout, snap, poses, ns1))
    if painter is not None:
        import base64

        rec = {"t": t, "sim_s": sim_s, topics.POSES: poses, topics.TRUTH: {"state": snap},
               topics.SKILL: {"skill": decision.skill}}
        from exrap_drive.recording.render import png_bytes

        writer.write(topics.RENDER, ns1, {"timestamp": scene.stamp(ns1), "frame_id": "agent", "format": "png",
                                          "data": base64.b64encode(png_bytes(painter(rec))).decode()})
    writer.write(topics.TF, ns1, scene.agent_transform(layout, snap, poses, ns1))
    if not outcome.success or outcome.capped:
        why = "failed" if not outcome.success else "hit its time cap"
        writer.write(topics.LOG, ns1, scene.log_message(ns1, f"skill {decision.skill} {why}", scene.LOG_WARNING))
    for ev in events:
        writer.write(topics.TASK_EVENTS, ns1, {**ev, "instruction": tasks[ev["task"]].instruction})
        writer.write(topics.LOG, ns1, scene.log_message(ns1, _describe(ev, tasks)))
    m = metrics_from_events(all_events, t)
    writer.write(topics.METRICS, ns1, {"t": t, "instances": m["instances"], "completed": m["completed"],
                                       "sr": m["sr"], "ps": m["ps"], "ps_censored": m["ps_censored"]})
    writer.end_step()


def summarize(rc: RunContext, agent: str, schedule: str, episodes: list[dict]) -> dict[str, Any]:
    sc = rc.scenario
    sr_m, sr_ci = mean_ci95([e["sr"] for e in episodes])
    ps_m, ps_ci = mean_ci95([e["ps"] for e in episodes])
    pc_m, pc_ci = mean_ci95([e["ps_censored"] for e in episodes])
    pss_m, pss_ci = mean_ci95([e.get("ps_sim_s") for e in episodes])
    return {
        "env": sc.env, "profile": sc.profile if sc.env == "home" else None, "agent": agent,
        "reasoner": rc.reasoner_name, "schedule": schedule,
        "schedule_spec": sc.schedules[schedule].describe(), "scale": sc.scale, "steps": sc.steps,
        "seeds": [e["seed"] for e in episodes],
        "sr_mean": sr_m, "sr_ci95": sr_ci, "ps_mean": ps_m, "ps_ci95": ps_ci,
        "ps_censored_mean": pc_m, "ps_censored_ci95": pc_ci,
        "ps_sim_s_mean": pss_m, "ps_sim_s_ci95": pss_ci,
        "episodes": [{k: e.get(k) for k in ("seed", "sr", "ps", "ps_censored", "ps_sim_s", "instances",
                                            "completed", "steps", "sim_s", "capped_skills", "mcap",
                                            "agent_ms_median", "env_ms_median", "wall_s", "reasoner_stats")}
                     for e in episodes],
    }


def fmt(x: float | None, pct: bool = False) -> str:
    if x is None:
        return "n/a"
    return f"{100 * x:.1f}%" if pct else f"{x:.2f}"


def write_json(path: Path, data: dict) -> None:
    """Through a temporary file and a rename: a planted link is replaced, not followed, and a
    full disk leaves the previous file whole (OutputError names the file)."""
    from exrap_drive.safeio import atomic_write_text

    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=True) + "\n")


def progress_printer(seed: int, quiet: bool) -> Callable[[int, int], None] | None:
    if quiet or not sys.stderr.isatty():
        return None

    def show(t: int, steps: int) -> None:
        if t % 10 == 0 or t == steps:
            sys.stderr.write(f"\r  seed {seed}: step {t}/{steps}")
            if t == steps:
                sys.stderr.write("\r" + " " * 40 + "\r")
            sys.stderr.flush()

    return show
