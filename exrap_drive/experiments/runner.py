"""The episode runner: one world, one agent, one schedule, one seed -> metrics and an MCAP."""

from __future__ import annotations

import contextlib
import json
import math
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
from exrap_drive.core.retrieval import LexicalEncoder, MiniLMEncoder, TextEncoder
from exrap_drive.core.types import Fact, Vocabulary
from exrap_drive.envs.episode import (  # noqa: F401
    EVAL_SETTING_OFFSET,
    EpisodeWorld,
    _fact_tuple,
    compile_pool,
    draw_tasks,
)
from exrap_drive.envs.seal import sealed
from exrap_drive.envs.tasks import Task, call_finding, episode_outcome, metrics_from_events
from exrap_drive.errors import InputError, OutputError
from exrap_drive.experiments.scenario import Scenario
from exrap_drive.experiments.stats import SR_INTERVAL, interval95, sr_interval95
from exrap_drive.recording import scene, topics
from exrap_drive.recording.writer import EpisodeWriter

DATA = Path(exrap_drive.__file__).parent / "data"


def build_env(scenario: Scenario):
    if scenario.env == "home":
        from exrap_drive.envs.home import HomeEnv

        return HomeEnv(scenario.profile)
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    return DeliveryEnv.from_scenario(scenario)


def scenario_vocabulary(scenario: Scenario) -> Vocabulary:
    """The vocabulary of a scenario's world (its network's buildings for drive), without
    starting a simulator or checking the scenario's instructions."""
    if scenario.env == "home":
        from exrap_drive.envs.home import home_vocabulary

        return home_vocabulary()
    from exrap_drive.envs.sumo.delivery import drive_vocabulary
    from exrap_drive.envs.sumo.network import load_network

    folder = scenario.network or (Path(exrap_drive.__file__).resolve().parents[1] / "networks" / "grid5x5")
    return drive_vocabulary(load_network(folder))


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


@dataclass
class RunContext:
    """Everything validated and built once per run (reused across seeds)."""

    scenario: Scenario
    env: Any
    pool: list[list[Task]]
    agent_ctx: AgentContext
    reasoner_name: str
    new_reasoner: Callable[[], Any] | None = None
    interpretation: Any = None  # the agent's reading of the scenario's instructions


def prepare(scenario: Scenario, agent_name: str, schedule: str, lm: str = "embedded",
            use_cache: bool = True, interpreter: str | None = None) -> RunContext:
    """Check every input and build the shared parts; raises InputError before any output."""
    from exrap_drive.agents import REGISTRY, unknown_agent
    from exrap_drive.reasoners import parse_lm, reasoner_factory

    if agent_name not in REGISTRY:
        raise unknown_agent(agent_name)
    if schedule not in scenario.schedules:
        raise InputError(f"unknown schedule {schedule!r}; accepted: {', '.join(sorted(scenario.schedules))}"
                         " (add one under [schedules.NAME] in the scenario)")
    env = build_env(scenario)
    pool = compile_pool(scenario.instructions, env.vocab)
    if scenario.scale > len(pool):
        raise InputError(f"{scenario.path}: scale {scenario.scale} exceeds the {len(pool)} instructions")
    if scenario.scale >= len(pool):  # every instruction active at once: none may contradict another
        check_together(scenario.instructions, env.vocab, scenario.path)
    parse_lm(lm)  # a bad --lm is bad input, before anything loads
    needs_encoder = agent_name not in ("oracle", "random")
    encoder = build_encoder(scenario, env.vocab) if needs_encoder else LexicalEncoder()
    factory, name = reasoner_factory(lm, env.vocab, encoder, use_cache=use_cache, interpreter=interpreter,
                                     max_new_tokens=scenario.agent_config.max_new_tokens)
    reasoner = factory()
    # The agent's own interpreter must ground every instruction it may be given.
    interpretation = reasoner.interpret(scenario.instructions)
    demos = load_demo_index(scenario) if needs_encoder else None
    ctx = AgentContext(reasoner, encoder, demos, scenario.agent_config)
    return RunContext(scenario, env, pool, ctx, name, factory, interpretation)


def check_together(instructions, vocab, where) -> None:
    """Raise InputError naming both instructions of the first pair that contradict each other."""
    from exrap_drive.core.interpreter import InstructionInterpreter

    for r in InstructionInterpreter(vocab).read_all(list(instructions)):
        if "error" in r:
            raise InputError(f"{where}: field 'instructions': {r['error']}")


def check_world(rc: RunContext, seed: int) -> None:
    """What starting an episode needs, checked before any output: for a drive world, the first
    seed's background traffic (generated now, cached for the episode) and SUMO's load of it."""
    env = rc.env
    if getattr(env, "name", "") != "drive":
        return
    from exrap_drive.envs.sumo.validate import check_sumo_loads

    net = env.net
    routes, adds = env.traffic_files(EVAL_SETTING_OFFSET + seed)
    check_sumo_loads(net.folder, net.net_file, net.add_file, routes, adds[1:])


def task_lines(interpretation) -> list[str]:
    """One line per understood task: 'condition -> goal   <- instruction'."""
    out = []
    for q, e in zip(interpretation.queries, interpretation.executions):
        src = interpretation.instructions[interpretation.sources[q.index]] if interpretation.sources else ""
        out.append(f"  {q.text} -> {e.text}" + (f"   <- {src}" if src else ""))
    return out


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
    n_fleet = getattr(env, "fleet", 1)
    if n_fleet > 1:
        from exrap_drive.agents.fleet import make_fleet

        agent = make_fleet(agent_name, ctx, n_fleet, rc.new_reasoner)
    else:
        agent = make_agent(agent_name, ctx)
    tasks = draw_tasks(rc.pool, sc.scale, seed, env.vocab)
    world_side = EpisodeWorld(env, tasks, sc.schedules[schedule_name], seed, setting)
    events = world_side.reset()
    world = env.world_model()
    info = EpisodeInfo(seed, tuple(dict.fromkeys(t.instruction for t in tasks)), env.vocab, env.static(),
                       env.skills, world)

    def truth_sealed():
        """While an agent that may not know the true state resets or acts, the environment, its
        state (every vehicle's) and the episode's condition truths raise TruthLeakError on any
        read (envs.seal)."""
        if agent.needs_truth:
            return contextlib.nullcontext()
        states = list(getattr(env, "vehicle_states", ())) or [getattr(env, "state", None)]
        return sealed(env, *states, world_side)

    with truth_sealed():
        if n_fleet > 1:
            agent.reset(info, n_fleet)
        else:
            agent.reset(info)
    all_goals = [Fact(*g) for t in tasks for g in t.goal]
    conditions = [Fact(*t.condition) for t in tasks]
    meta = {"env": sc.env, "profile": sc.profile if sc.env == "home" else "", "agent": agent_name,
            "reasoner": rc.reasoner_name, "schedule": schedule_name, "seed": seed,
            "setting": setting, "steps": steps, "scale": sc.scale,
            "instructions": json.dumps([t.instruction for t in tasks]),
            "tasks": json.dumps([{"instruction": t.instruction, "condition": list(t.condition),
                                  "goal": [list(g) for g in t.goal]} for t in tasks]),
            "reasoner_settings": json.dumps(reasoner.describe(), sort_keys=True),
            "version": exrap_drive.__version__, "schema_version": topics.SCHEMA_VERSION}
    if n_fleet > 1:
        meta["fleet"] = n_fleet
    writer = EpisodeWriter(mcap_path, meta, sc.resolved()) if mcap_path else None
    all_events = list(events)
    agent_ms = []
    env_ms = []
    visited: set[str] = set()  # edge coverage (drive) or rooms (home): the agent's places
    capped = off_table = teleports = 0
    last_success = True
    fleet = FleetBook(n_fleet, tasks, env)  # per vehicle: tasks, skills, distance; idle share; call finding
    fleet.events(events, 0)
    done_t = -1  # the last step recorded whole (its events and metrics are in the log)
    try:
        layout = env.layout()
        painter = _painter(env, layout, tasks) if render and writer else None
        if writer:
            writer.write(topics.SCENE, 0, scene.scene_static(layout))
            for ev in events:
                writer.write(topics.TASK_EVENTS, 0, {**ev, "instruction": tasks[ev["task"]].instruction})
                writer.write(topics.LOG, 0, scene.log_message(0, _describe(ev, tasks)))
            writer.end_step()
        done_t = 0
        for t in range(1, steps + 1):
            if n_fleet > 1:
                last_success = _fleet_step(rc, agent, world_side, writer, t, tasks, all_goals, conditions, fleet,
                                           agent_ms, env_ms, all_events, visited, layout, painter, on_step,
                                           last_success, truth_sealed)
                capped, off_table, teleports = fleet.capped, fleet.off_table, fleet.teleports
                done_t = t
                if progress is not None:
                    progress(t, steps)
                continue
            obs = env.observe()
            fleet.sees(t, [obs])
            visited.update(_places(obs.triples, env.vocab))
            truth = None
            if agent.needs_truth:
                truth = {"state": env.truth(), "all_goals": all_goals, "open_goals": world_side.open_goals(),
                         "conditions": conditions}
            step_in = StepInput(t, obs.triples, obs.covers, obs.admissible, last_success, truth)
            a0 = time.perf_counter()
            with truth_sealed():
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
            off_table += outcome.off_table is not None
            teleports += outcome.teleports
            last_success = outcome.success and not outcome.capped and outcome.off_table is None
            all_events += step_events
            fleet.after(t, [decision], [outcome], step_events)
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
                                                "steps_done": max(done_t, 0), "skills_off_table": off_table,
                                                "teleports": teleports})
                writer.finish()
            except OutputError:
                if pending is None:  # else the error on its way out says it (and it is often this one)
                    raise
    result.update({
        "seed": seed, "setting": setting, "steps": steps, "mcap": str(mcap_path) if mcap_path else None,
        "sim_s": world_side.sim_s, "capped_skills": capped, "skills_off_table": off_table,
        "teleports": teleports, **fleet.metrics(max(done_t, 0)),
        "places_visited": len(visited), "places_total": _place_count(env),
        "agent_ms_median": float(np.median(agent_ms)) if agent_ms else None,
        "env_ms_median": float(np.median(env_ms)) if env_ms else None,
        "agent_s": sum(agent_ms) / 1e3, "env_s": sum(env_ms) / 1e3,
        "reasoner_stats": dict(getattr(reasoner, "stats", {}) or {}),
        "wall_s": (sum(agent_ms) + sum(env_ms)) / 1e3,
    })
    return result


class FleetBook:
    """What an episode counts per vehicle (a single ego is a fleet of one): skills done, tasks
    completed (the vehicle that delivered), distance driven; the idle share (skills chosen with
    nothing due and nothing uncertain in reach: E_t empty and v_R 0 for every skill, for agents
    that report values); and call finding: skills from a condition becoming true to the first
    observation of any vehicle that shows its subject (0: in view at once)."""

    def __init__(self, n: int, tasks: list[Task], env):
        self.n, self.tasks, self.env = n, tasks, env
        self.seen: dict[int, set[str]] = {}  # step -> subjects any vehicle observed before it
        self.all_events: list[dict] = []
        self.skills = [0] * n
        self.completed = [0] * n
        self.idle: list[bool] = []
        self.capped = self.off_table = self.teleports = 0
        self.odometer = getattr(env, "odometer", None)
        self.distance = [0.0] * n if self.odometer else None
        self._odo = [self.odometer(k) for k in range(n)] if self.odometer else None

    def events(self, events: list[dict], t: int) -> None:
        self.all_events += events
        for ev in events:
            if ev["kind"] == "completion":
                self.completed[ev.get("vehicle", 1) - 1] += 1

    def sees(self, t: int, observations) -> None:
        """The observations before skill t (the world after skill t - 1)."""
        self.seen[t] = {tr.source for o in observations for tr in o.triples}

    def after(self, t: int, decisions, outcomes, events: list[dict]) -> None:
        for k, (d, o) in enumerate(zip(decisions, outcomes)):
            self.skills[k] += bool(o.success)
            if d.values:
                self.idle.append(not d.active and all(abs(v[1]) < 1e-9 for v in d.values.values()))
        if self.odometer:
            for k in range(self.n):
                now = self.odometer(k)
                self.distance[k] += now - self._odo[k] if now >= self._odo[k] else now  # put back: a new odometer
                self._odo[k] = now
        self.events(events, t)

    def metrics(self, end: int) -> dict[str, Any]:
        """`end`: the steps done (envs.tasks.call_finding: one definition with `logs metrics`)."""
        found, cens = call_finding(self.all_events, self.seen, [t.condition[0] for t in self.tasks], end)
        return {
            "find_latency": _mean(found), "find_latency_censored": _mean(cens),
            "find_unseen": len(cens) - len(found),
            "idle_share": _mean([float(x) for x in self.idle]),
            "fleet": self.n,
            "vehicles": [{"vehicle": k + 1, "skills": self.skills[k], "completed": self.completed[k],
                          "distance_m": round(self.distance[k], 1) if self.distance else None}
                         for k in range(self.n)],
        }


def _fleet_step(rc, agent, world_side, writer, t, tasks, all_goals, conditions, book, agent_ms, env_ms,
                all_events, visited, layout, painter, on_step, last_success, seal) -> list[bool]:
    """One fleet step: every vehicle observes, the fleet agent decides, the vehicles drive."""
    env = rc.env
    n = env.fleet
    obs = [env.observe(k) for k in range(n)]
    for o in obs:
        visited.update(_places(o.triples, env.vocab))
    book.sees(t, obs)
    last = last_success if isinstance(last_success, list) else [last_success] * n
    steps_in = []
    for k, o in enumerate(obs):
        truth = None
        if agent.needs_truth:
            truth = {"state": env.truth(k), "all_goals": all_goals, "open_goals": world_side.open_goals(),
                     "conditions": conditions}
        steps_in.append(StepInput(t, o.triples, o.covers, o.admissible, last[k], truth))
    a0 = time.perf_counter()
    with seal():
        decisions = agent.act(steps_in)
    a1 = time.perf_counter()
    if on_step is not None:
        for step_in, d in zip(steps_in, decisions):
            on_step(step_in, d, tasks, world_side.truths)
    sim_before = world_side.sim_s
    believed = {_fact_tuple(f) for d in decisions for f in d.believed}
    outcomes, step_events = world_side.step_fleet([d.skill for d in decisions], believed)
    a2 = time.perf_counter()
    agent_ms.append((a1 - a0) * 1e3 / n)  # per vehicle: the fleet's decision, shared
    env_ms.append((a2 - a1) * 1e3 / n)  # per skill: SUMO drives n of them at once
    all_events += step_events
    book.after(t, decisions, outcomes, step_events)
    for o in outcomes:
        book.capped += o.capped
        book.off_table += o.off_table is not None
        book.teleports += o.teleports
    if writer:
        _record_fleet_step(writer, t, sim_before, world_side.sim_s, obs, decisions, outcomes, tasks,
                           world_side.truths, step_events, env, agent_ms[-1], env_ms[-1], all_events, layout,
                           painter)
    return [o.success and not o.capped and o.off_table is None for o in outcomes]


def _query_message(t, decision, active=None) -> dict:
    return {"t": t, "active": decision.active if active is None else active, "queries": [
        {"query": q.query, "text": q.text, "p": q.p, "entropy": q.entropy, "prior": q.prior,
         "kept": q.kept, "samples": q.samples, "projected": q.projected, "refined": q.refined,
         "retrieved": [list(x) for x in q.retrieved]} for q in decision.queries]}


def _record_fleet_step(writer, t, sim_before, sim_s, obs, decisions, outcomes, tasks, truths, events, env,
                       agent_ms, env_ms, all_events, layout, painter=None) -> None:
    """A fleet step in the log: an observation and a skill message per vehicle (field
    `vehicle`, 1-based); the queries and memory once where the fleet shares them (else per
    vehicle); the truth and poses with every vehicle under `fleet`."""
    ns0, ns1 = int(round(sim_before * 1e9)), int(round(sim_s * 1e9))
    for k, o in enumerate(obs):
        writer.write(topics.OBSERVATION, ns0, {"t": t, "vehicle": k + 1, "triples": [list(x) for x in o.triples],
                                               "covers": list(o.covers)})
    shared = all(d.queries is decisions[0].queries for d in decisions)
    if shared and decisions[0].queries:
        active = sorted({i for d in decisions for i in d.active})
        writer.write(topics.QUERY_EVALS, ns0, _query_message(t, decisions[0], active))
    elif not shared:
        for k, d in enumerate(decisions):
            if d.queries:
                writer.write(topics.QUERY_EVALS, ns0, {"vehicle": k + 1, **_query_message(t, d)})
    for k, (d, o, ob) in enumerate(zip(decisions, outcomes, obs)):
        msg = {**skill_message(t, d, o, ob), "vehicle": k + 1}
        if shared:
            msg["active"] = d.active  # the tasks this vehicle plans for (the others' assigned ones left out)
        writer.write(topics.SKILL, ns1, msg)
    if shared and decisions[0].memory:
        writer.write(topics.MEMORY, ns1, {"t": t, **decisions[0].memory})
    elif not shared:
        for k, d in enumerate(decisions):
            if d.memory:
                writer.write(topics.MEMORY, ns1, {"t": t, "vehicle": k + 1, **d.memory})
    writer.write(topics.TIMING, ns1, {"t": t, "agent_ms": agent_ms, "env_ms": env_ms,
                                      "parts_ms": decisions[0].timing_ms})
    snap = env.snapshot()
    writer.write(topics.TRUTH, ns1, {"t": t, "conditions": truths, "state": snap})
    poses = env.poses()
    writer.write(topics.POSES, ns1, {"t": t, **poses})
    writer.write(topics.SCENE, ns1, scene.scene_step(layout, snap, poses, ns1))
    if painter is not None:
        import base64

        from exrap_drive.recording.render import png_bytes

        rec = {"t": t, "sim_s": sim_s, topics.POSES: poses, topics.TRUTH: {"state": snap, "conditions": truths},
               topics.SKILL: {"skill": decisions[0].skill, "fleet": [d.skill for d in decisions]}}
        writer.write(topics.RENDER, ns1, {"timestamp": scene.stamp(ns1), "frame_id": "agent", "format": "png",
                                          "data": base64.b64encode(png_bytes(painter(rec))).decode()})
    writer.write(topics.TF, ns1, scene.agent_transform(layout, snap, poses, ns1))
    for k, (d, o) in enumerate(zip(decisions, outcomes)):
        _skill_warnings(writer, ns1, d, o, f"vehicle {k + 1}: ")
    _events_and_metrics(writer, ns1, t, events, tasks, all_events)
    writer.end_step()


def _skill_warnings(writer, ns1, decision, outcome, who: str = "") -> None:
    """/log warnings for a skill that failed, hit its cap, ended off its table or was teleported."""
    if not outcome.success or outcome.capped:
        why = "failed" if not outcome.success else "hit its time cap"
        writer.write(topics.LOG, ns1, scene.log_message(ns1, f"{who}skill {decision.skill} {why}", scene.LOG_WARNING))
    if outcome.off_table is not None or outcome.teleports:
        where = f"ended off its skill table: {outcome.off_table}" if outcome.off_table else "ended as planned"
        tele = f" ({outcome.teleports} teleport(s))" if outcome.teleports else ""
        writer.write(topics.LOG, ns1, scene.log_message(ns1, f"{who}skill {decision.skill} {where}{tele}",
                                                        scene.LOG_WARNING))


def _events_and_metrics(writer, ns1, t, events, tasks, all_events) -> None:
    """The step's task events (with a /log line each, naming the vehicle of a fleet's completion)
    and the running metrics."""
    for ev in events:
        writer.write(topics.TASK_EVENTS, ns1, {**ev, "instruction": tasks[ev["task"]].instruction})
        who = f"vehicle {ev['vehicle']}: " if "vehicle" in ev else ""
        writer.write(topics.LOG, ns1, scene.log_message(ns1, who + _describe(ev, tasks)))
    m = metrics_from_events(all_events, t)
    writer.write(topics.METRICS, ns1, {"t": t, "instances": m["instances"], "completed": m["completed"],
                                       "sr": m["sr"], "ps": m["ps"], "ps_censored": m["ps_censored"]})


def _places(triples, vocab: Vocabulary) -> list[str]:
    """Where the agent is, from its own location triples ((ego, on, edge), (agent, in, room))."""
    return [tr.target for tr in triples if tr.source == vocab.agent and tr.relation in ("on", "in")]


def _place_count(env) -> int | None:
    net = getattr(env, "net", None)
    if net is not None:
        return len(net.edges)
    house = getattr(env, "house", None)
    return len(house.rooms) if house is not None else None


def _painter(env, layout: dict, tasks: list[Task]):
    """A frame renderer for `run --render` (pictures cost time: off unless asked for)."""
    from exrap_drive.recording.render import DriveRenderer, HomeRenderer

    meta = [{"instruction": t.instruction, "condition": list(t.condition), "goal": [list(g) for g in t.goal]}
            for t in tasks]
    if layout["kind"] == "roads":
        r = DriveRenderer(layout["network"], (480, 480), "auto", meta)
        return r.frame
    h = HomeRenderer((480, 480), meta)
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


def _values(v_t: float, v_r: float, total: float) -> dict:
    """A skill's values as JSON can hold them (the log's schema, unchanged): a value that is
    not finite is left out, and a total of -inf (LLM-Planner replanning around the skill
    that just failed) is marked `excluded`."""
    out = {k: x for k, x in (("v_t", v_t), ("v_r", v_r), ("total", total)) if math.isfinite(x)}
    if total == float("-inf"):
        out["excluded"] = True
    return out


def skill_message(t, decision, outcome, obs) -> dict:
    """The /agent/skill message of one step."""
    msg = {
        "t": t, "skill": decision.skill, "success": outcome.success, "duration_s": outcome.duration_s,
        "capped": outcome.capped, "admissible": list(obs.admissible),
        "values": {z: _values(*v) for z, v in decision.values.items()}}
    if outcome.off_table is not None:  # only where it happened: other logs read as before
        msg["off_table"] = outcome.off_table
    if outcome.teleports:
        msg["teleports"] = outcome.teleports
    return msg


def _record_step(writer, t, sim_before, sim_s, obs, decision, outcome, tasks, truths, events, env,
                 agent_ms, env_ms, all_events, layout, painter=None) -> None:
    ns0, ns1 = int(round(sim_before * 1e9)), int(round(sim_s * 1e9))
    writer.write(topics.OBSERVATION, ns0, {"t": t, "triples": [list(x) for x in obs.triples],
                                           "covers": list(obs.covers)})
    if decision.queries:
        writer.write(topics.QUERY_EVALS, ns0, _query_message(t, decision))
    writer.write(topics.SKILL, ns1, skill_message(t, decision, outcome, obs))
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

        rec = {"t": t, "sim_s": sim_s, topics.POSES: poses, topics.TRUTH: {"state": snap, "conditions": truths},
               topics.SKILL: {"skill": decision.skill}}
        from exrap_drive.recording.render import png_bytes

        writer.write(topics.RENDER, ns1, {"timestamp": scene.stamp(ns1), "frame_id": "agent", "format": "png",
                                          "data": base64.b64encode(png_bytes(painter(rec))).decode()})
    writer.write(topics.TF, ns1, scene.agent_transform(layout, snap, poses, ns1))
    _skill_warnings(writer, ns1, decision, outcome)
    _events_and_metrics(writer, ns1, t, events, tasks, all_events)
    writer.end_step()


def summarize(rc: RunContext, agent: str, schedule: str, episodes: list[dict]) -> dict[str, Any]:
    """The run's summary: means over seeds and 95% intervals (half-width `*_ci95`, ends
    `*_ci95_lo` / `*_ci95_hi`; SR's as fractions in [0, 1], see `experiments.stats`)."""
    sc = rc.scenario
    out = {
        "env": sc.env, "profile": sc.profile if sc.env == "home" else None, "agent": agent,
        "reasoner": rc.reasoner_name, "schedule": schedule,
        "schedule_spec": sc.schedules[schedule].describe(), "scale": sc.scale, "steps": sc.steps,
        "seeds": [e["seed"] for e in episodes],
        "sr_interval": SR_INTERVAL, "ps_interval": "Student-t over seeds, low end clipped at 0",
        "places_visited_mean": _mean([e.get("places_visited") for e in episodes]),
    }
    m, half, lo, hi = sr_interval95([e["sr"] for e in episodes], [e.get("completed") for e in episodes],
                                    [e.get("instances") for e in episodes])
    out.update(sr_mean=m, sr_ci95=half, sr_ci95_lo=lo, sr_ci95_hi=hi)
    for k in ("ps", "ps_censored", "ps_sim_s", "find_latency", "find_latency_censored", "idle_share"):
        m, half, lo, hi = interval95([e.get(k) for e in episodes], lo=0.0)
        out.update({f"{k}_mean": m, f"{k}_ci95": half, f"{k}_ci95_lo": lo, f"{k}_ci95_hi": hi})
    out["fleet"] = sc.fleet
    out["episodes"] = [{k: e.get(k) for k in ("seed", "sr", "ps", "ps_censored", "ps_sim_s", "instances",
                                              "completed", "steps", "sim_s", "capped_skills", "skills_off_table",
                                              "teleports", "mcap",
                                              "places_visited", "places_total",
                                              "agent_ms_median", "env_ms_median", "wall_s", "reasoner_stats",
                                              "find_latency", "find_latency_censored", "find_unseen", "idle_share",
                                              "fleet", "vehicles")}
                       for e in episodes]
    return out


def fmt_interval(m: float | None, lo: float | None, hi: float | None, pct: bool = False) -> str:
    """`mean [lo, hi]` (SR in %, the ends in points of %); the mean alone without an interval."""
    if m is None:
        return "n/a"
    if lo is None:
        return fmt(m, pct)
    if pct:
        return f"{100 * m:.1f}% [{100 * lo:.1f}, {100 * hi:.1f}]"
    return f"{m:.2f} [{lo:.2f}, {hi:.2f}]"


METRICS_LEGEND = ("SR = share of the task instances (a condition became true in the world) completed in time; "
                  "PS = skill steps from onset to completion, completed instances only; PS* = PS with the "
                  "unfinished ones counted at their elapsed steps; [lo, hi] = 95% interval over seeds")


def _mean(xs: list) -> float | None:
    xs = [x for x in xs if x is not None]
    return float(np.mean(xs)) if xs else None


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
