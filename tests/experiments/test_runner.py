from __future__ import annotations

from pathlib import Path

import pytest

from exrap_drive.experiments.runner import compile_pool, draw_tasks, prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario
from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_messages


def _rc(path, agent="exrap"):
    sc = load_scenario(path)
    return prepare(sc, agent, "medium")


def test_draw_avoids_conflicting_goals(vocab):
    from home_sim.catalog import VIRTUALHOME_INSTRUCTIONS

    pool = compile_pool(VIRTUALHOME_INSTRUCTIONS, vocab)
    for seed in range(30):
        tasks = draw_tasks(pool, 7, seed, vocab)
        places = [g[0] for t in tasks for g in t.goal if g[1] in ("on", "inside")]
        assert len(places) == len(set(places)), seed  # never two places for one object


def test_same_seed_same_episode_bit_for_bit(lexical_scenario, tmp_path):
    rc = _rc(lexical_scenario)
    a = run_episode(rc, "exrap", "medium", 4, tmp_path / "a.mcap")
    b = run_episode(rc, "exrap", "medium", 4, tmp_path / "b.mcap")
    assert {k: a[k] for k in ("sr", "ps", "ps_censored", "instances")} == \
           {k: b[k] for k in ("sr", "ps", "ps_censored", "instances")}
    ma = [m for m in read_messages(tmp_path / "a.mcap") if m.topic not in topics.WALL_CLOCK_TOPICS]
    mb = [m for m in read_messages(tmp_path / "b.mcap") if m.topic not in topics.WALL_CLOCK_TOPICS]
    assert len(ma) > 100 and [(m.topic, m.log_time, m.data) for m in ma] == \
           [(m.topic, m.log_time, m.data) for m in mb]


def _drive_scenario(tmp_path):
    grid4 = Path(__file__).resolve().parents[2] / "networks" / "grid4x4"
    path = tmp_path / "drive-tiny.toml"
    path.write_text(f'env = "drive"\nnetwork = "{grid4}"\nscale = 3\nsteps = 8\nretriever = "lexical"\n'
                    '[traffic]\nperiod = 3.0\nhorizon_s = 3000\n')
    return path


class _Peek:
    """An agent that keeps a reference to the environment (as a world model might) and reads
    the true state through it when it acts."""

    needs_truth = False
    name = "peek"

    def __init__(self, env, read):
        self.env, self.read = env, read

    def reset(self, episode):
        self.first = None

    def act(self, step):
        self.read(self.env)
        return None


@pytest.mark.parametrize("read", [lambda env: env.truth(), lambda env: env.holds(("tv", "is", "on", False)),
                                  lambda env: env.state.power, lambda env: vars(env)],
                         ids=["truth", "holds", "state", "vars"])
def test_the_seal_catches_a_reference_to_the_environment(lexical_scenario, monkeypatch, read):
    """A non-oracle agent that reads the true state through any channel it could hold (the
    environment's truth() or holds(), its state object, its attributes) stops the episode."""
    from exrap_drive import agents
    from exrap_drive.errors import TruthLeakError

    rc = _rc(lexical_scenario, "random")
    monkeypatch.setitem(agents.REGISTRY, "peek", (lambda ctx: _Peek(rc.env, read), "test"))
    with pytest.raises(TruthLeakError):
        run_episode(rc, "peek", "medium", 2, None, steps=3)
    assert rc.env.truth() is not None  # unsealed again on the way out


def test_a_reference_to_the_state_taken_before_is_sealed_too(lexical_scenario):
    from exrap_drive.envs.seal import sealed
    from exrap_drive.errors import TruthLeakError

    env = _rc(lexical_scenario, "random").env
    env.reset(0, 0)
    state = env.state
    room = state.agent_room
    with sealed(env, env.state):
        with pytest.raises(TruthLeakError):
            state.agent_room  # noqa: B018 (the read is the test)
        with pytest.raises(TruthLeakError):
            env.observe()
    assert state.agent_room == room and type(state).__name__ == "HouseState"


@pytest.mark.slow
@pytest.mark.parametrize("world", ["home", "drive"])
def test_only_the_oracle_reads_the_truth(world, lexical_scenario, tmp_path):
    """Every registered agent but the oracle runs its episode with the environment, its true
    state and the condition truths sealed (any read raises TruthLeakError, see envs.seal) in
    both worlds; the oracle reads the truth from its step input and cannot run without it."""
    from exrap_drive.agents import agent_names

    path = lexical_scenario if world == "home" else _drive_scenario(tmp_path)

    def forbidden():
        raise AssertionError("the oracle's truth was withheld")

    for agent in agent_names():
        rc = _rc(path, agent)
        try:
            if agent == "oracle":
                rc.env.truth = forbidden
                with pytest.raises(AssertionError):
                    run_episode(rc, agent, "medium", 2, None, steps=8)
                continue
            got = run_episode(rc, agent, "medium", 2, None, steps=8)
        finally:
            rc.env.close()
        assert got["instances"] >= 0, agent


def test_oracle_beats_random(lexical_scenario):
    rc = _rc(lexical_scenario, "oracle")
    o = [run_episode(rc, "oracle", "medium", s, None)["sr"] for s in range(3)]
    r = [run_episode(rc, "random", "medium", s, None)["sr"] for s in range(3)]
    assert sum(x or 0 for x in o) > sum(x or 0 for x in r) + 1.0


def test_seed_ranges_and_lists():
    from exrap_drive.errors import InputError
    from exrap_drive.experiments.scenario import parse_seeds

    assert parse_seeds("3") == [0, 1, 2] and parse_seeds(2) == [0, 1]
    assert parse_seeds("20-23") == [20, 21, 22, 23]
    assert parse_seeds("3,5,8") == [3, 5, 8] and parse_seeds("1,4-6,4") == [1, 4, 5, 6]
    for bad in ("", "0", "-1", "5-3", "a", "1,,2", "2147483647-2147483648", "1-20000"):
        with pytest.raises(InputError, match="--seeds"):
            parse_seeds(bad)


def test_idle_oracle_heads_for_the_callers():
    """With nothing open on roads every goal is equally far; the oracle then keeps near the
    buildings whose calls start tasks instead of taking the first admissible skill."""
    from exrap_drive.agents.bounds import OracleAgent
    from exrap_drive.core.agent import StepInput
    from exrap_drive.core.types import Fact
    from exrap_drive.envs.sumo.delivery import DriveState, DriveWorldModel
    from exrap_drive.envs.sumo.network import load_network

    net = load_network(Path(__file__).resolve().parents[2] / "networks" / "grid4x4")
    w = DriveWorldModel(net)
    oracle = OracleAgent()
    oracle.world = w
    state = DriveState("B1C1")  # heading east; blue stands on B1C1, green on A0A1 (far west)
    conditions = [Fact("green", "is", "calling")]
    goals = [Fact("goods_green", "at", "red")]
    skills = tuple(z for z in ("turn_left", "turn_right", "go_straight") if z in net.turns["B1C1"])
    d = oracle.act(StepInput(1, (), (), skills, True, {"state": state, "open_goals": [], "all_goals": goals,
                                                       "conditions": conditions}))
    after = {z: w.observation_cost(w.predict(state, z), "green") for z in skills}
    assert after[d.skill] == min(after.values())


def test_a_skill_excluded_after_a_failure_is_recorded_as_excluded():
    """LLM-Planner replans around a failed skill by giving it a total of -inf; the log holds
    JSON without NaN or infinity, so that total is left out and the skill marked excluded (a
    Bologna episode failed on it: a stop SUMO refused, then `Out of range float values are not
    JSON compliant`). The message still meets the topic's schema."""
    import json
    from types import SimpleNamespace

    from exrap_drive.experiments.runner import skill_message
    from exrap_drive.recording.writer import _dumps

    decision = SimpleNamespace(skill="turn_left", values={"turn_left": (0.5, 0.25, 0.75),
                                                          "go_straight": (0.5, 0.0, float("-inf"))})
    outcome = SimpleNamespace(success=False, duration_s=41.0, capped=False, off_table=None, teleports=0)
    msg = json.loads(_dumps(skill_message(7, decision, outcome, SimpleNamespace(admissible=("turn_left",
                                                                                             "go_straight")))))
    assert msg["values"]["go_straight"] == {"v_t": 0.5, "v_r": 0.0, "excluded": True}
    assert msg["values"]["turn_left"] == {"v_t": 0.5, "v_r": 0.25, "total": 0.75}
    assert "off_table" not in msg and "teleports" not in msg
    import jsonschema

    from exrap_drive.recording import topics

    jsonschema.validate(msg, topics.SCHEMAS[topics.SKILL][1])
