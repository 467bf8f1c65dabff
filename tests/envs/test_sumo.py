"""The SUMO delivery world on the small grid4x4 network."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from exrap_drive.envs.sumo.delivery import DeliveryEnv, DriveWorldModel
from exrap_drive.envs.sumo.network import load_network
from exrap_drive.envs.tasks import Task
from exrap_drive.errors import NetworkError

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"


@pytest.fixture(scope="module")
def env():
    e = DeliveryEnv(load_network(GRID4), traffic_period=3.0, horizon_s=3000)
    yield e
    e.close()


def test_network_topology_from_sumolib():
    net = load_network(GRID4)
    assert sorted(net.buildings) == ["blue", "green", "red", "yellow"]
    # heading north on A0A1: straight to A1A2, right to A1B1, no left off the grid, no U-turn
    assert net.turns["A0A1"] == {"go_straight": "A1A2", "turn_right": "A1B1"}
    assert net.skills_to("A0A1", "A1B1") == 1 and net.skills_to("A0A1", "A0A1") == 4  # around the block


def test_skills_move_the_ego_through_junctions(env):
    env.reset(0, 1000)
    start = env.state.edge
    obs = env.observe()
    turns = [z for z in obs.admissible if z.startswith(("turn", "go"))]
    assert turns and set(turns) == set(env.net.turns[start])
    skill = turns[0]
    out = env.step(skill)
    assert out.success and not out.capped and out.duration_s > 0
    assert env.state.edge == env.net.turns[start][skill]
    assert env.step("load").success is False  # no goods called for here


def test_load_and_unload_serve_a_call(env):
    env.reset(1, 1001)
    task = Task(0, "x", ("green", "is", "calling", False), (("goods_green", "at", "red", False),))
    env.set_tasks([task])
    env.set_condition(task, True, np.random.default_rng(0))
    model = DriveWorldModel(env.net)
    for _ in range(40):  # drive the cost-to-go down, as the oracle does
        if env.holds(("goods_green", "at", "red", False)):
            break
        obs = env.observe()
        state = env.truth()
        goal = ("goods_green", "at", "red")
        from exrap_drive.core.types import Fact

        costs = [model.cost_to_go(model.predict(state, z), Fact(*goal)) for z in obs.admissible]
        assert env.step(obs.admissible[int(np.argmin(costs))]).success
    assert env.holds(("goods_green", "at", "red", False))
    assert not env.holds(("green", "is", "calling", False))  # the call is served
    assert any(t == ("green", "is", "idle") for t in env.observe().triples)  # and the driver told


# grid4x4's buildings: green on A0A1, red on D2D3, blue on B1C1, yellow on C3B3. A call is
# seen from the building's own edge and from the edges that turn onto it; worked by hand:
SEEN_FROM = {
    "A0A1": {"green"},  # its own edge
    "D1D2": {"red"},  # D2's exits: D2C2, D2D3 (red)
    "A1B1": {"blue"},  # B1's exits: B1B0, B1B2, B1C1 (blue)
    "D3C3": {"yellow"},  # C3's exits: C3B3 (yellow), C3C2
    "B2B3": set(),  # beside yellow's street, but C3B3 runs into B3, not out of it
    "B2C2": set(),  # C2's exits hold no building
}


@pytest.mark.parametrize("edge", sorted(SEEN_FROM))
def test_calls_are_seen_only_near_the_building(env, edge):
    env.reset(2, 1002)
    for b in env.net.buildings.values():
        env.state.calls[b.name] = "calling"
    env.state.edge, env.state.before = edge, ()
    seen = {t[0] for t in env.observe().triples if t[1] == "is"}
    assert seen == SEEN_FROM[edge]


def test_bad_network_folders_are_named(tmp_path):
    with pytest.raises(NetworkError, match="not found"):
        load_network(tmp_path / "nowhere")
    bad = tmp_path / "bad"
    shutil.copytree(GRID4, bad)
    (bad / "buildings.add.xml").write_text("<additional><parkingArea id='x' lane='nope_0'/>")
    with pytest.raises(NetworkError, match="malformed XML"):
        load_network(bad)
    (bad / "buildings.add.xml").write_text("<additional><parkingArea id='x' lane='nope_0'/></additional>")
    with pytest.raises(NetworkError, match="'x' stands on lane 'nope_0'"):
        load_network(bad)
    (bad / "grid4x4.net.xml").unlink()
    with pytest.raises(NetworkError, match="exactly one"):
        load_network(bad)


def _drive_scenario(tmp_path, instructions, extra=""):
    p = tmp_path / "d.toml"
    lines = "\n".join(f'  "{s}",' for s in instructions)
    p.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nscale = 2\nsteps = 12\nretriever = "lexical"\n'
                 f"instructions = [\n{lines}\n]\n[traffic]\nperiod = 3.0\nhorizon_s = 3000\n{extra}")
    return p


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True,
                          text=True, timeout=600)


def test_drive_run_and_bad_inputs(tmp_path):
    ok = _drive_scenario(tmp_path, [
        "If the green building calls, load the goods from the green building to the red building.",
        "When the blue building calls, deliver the goods from the blue building to the yellow building.",
    ])
    r = _cli("run", str(ok), "--seed", "0", "--out", str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    import json

    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["env"] == "drive" and "ps_sim_s_mean" in s and s["episodes"][0]["sim_s"] > 0
    absent = _drive_scenario(tmp_path, [
        "If the purple building calls, load the goods from the purple building to the red building.",
        "If the green building calls, load the goods from the green building to the red building."])
    r = _cli("run", str(absent), "--out", str(tmp_path / "o2"))
    assert r.returncode == 2 and "purple building" in r.stderr and not (tmp_path / "o2").exists()
    missing = tmp_path / "m.toml"
    missing.write_text(f'env = "drive"\nnetwork = "{tmp_path / "nonet"}"\n')
    r = _cli("run", str(missing), "--out", str(tmp_path / "o3"))
    assert r.returncode == 2 and "nonet" in r.stderr and not (tmp_path / "o3").exists()


def test_unreadable_route_file_is_named(tmp_path):
    net = tmp_path / "net"
    shutil.copytree(GRID4, net)
    (net / "routes").mkdir()
    (net / "routes" / "seed1000.rou.xml").write_text("<routes><vehicle")
    with pytest.raises(NetworkError, match="seed1000.rou.xml"):  # at load, before any output
        load_network(net)


def test_drive_episode_is_the_same_in_two_processes(tmp_path):
    import os

    from exrap_drive.recording import topics
    from exrap_drive.recording.reader import read_messages

    sc = _drive_scenario(tmp_path, [
        "If the green building calls, load the goods from the green building to the red building.",
        "If the yellow building calls, take the goods from the yellow building to the blue building."])
    outs = []
    for h in ("3", "4"):
        r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "2",
                            "--out", str(tmp_path / h), "--quiet"], capture_output=True, text=True,
                           env={**os.environ, "PYTHONHASHSEED": h}, timeout=600)
        assert r.returncode == 0, r.stderr
        outs.append([(m.topic, m.log_time, m.data) for m in read_messages(tmp_path / h / "exrap-medium-seed2.mcap")
                     if m.topic not in topics.WALL_CLOCK_TOPICS])
    assert len(outs[0]) > 50 and outs[0] == outs[1]


IRREGULAR = ROOT / "networks" / "irregular"


def test_irregular_network_turns_around_at_dead_ends():
    from exrap_drive.envs.sumo.delivery import skill_table

    net = load_network(IRREGULAR)
    # 154 edges, all driven: the five entered only by a second connection of one direction
    # (once dropped, when the skill table kept one edge per direction) are keep_left / keep_right
    assert len(net.edges) == 154 and not net.dropped and not net.lost and len(net.buildings) == 6
    dead_ends = [e for e, t in net.turns.items() if set(t) == {"turn_around"}]
    assert dead_ends  # a dead end offers only the U-turn SUMO builds there
    assert skill_table(net)[5:] == ("turn_around", "keep_left", "keep_right")
    assert skill_table(load_network(GRID4)) == ("turn_left", "turn_right", "go_straight", "load", "unload")
    # every drivable edge has a skill, and every building is reachable from everywhere
    assert all(net.turns[e] for e in net.edges)
    assert max(net.skills_to(e, b.edge) for e in net.edges for b in net.buildings.values()) < 60


def test_network_without_turnarounds_keeps_its_strongly_connected_part(tmp_path):
    """netgenerate --rand --no-turnarounds leaves dead ends from which no skill leads out: the
    loader keeps the largest strongly connected part, says what it dropped, and refuses a
    building the ego could never leave."""
    from exrap_drive.envs.sumo.netgen import make_folder, netgenerate

    net_file = tmp_path / "rand.net.xml"
    netgenerate(net_file, ["--rand", "--rand.iterations", "40", "-L", "1", "--no-turnarounds", "--seed", "11"])
    folder = make_folder(net_file, tmp_path / "rand", buildings=3).folder
    net = load_network(folder)
    assert net.dropped and set(net.dropped).isdisjoint(net.edges)
    assert all(net.turns[e] and set(net.turns[e].values()) <= set(net.edges) for e in net.edges)
    text = (folder / "buildings.add.xml").read_text()
    lane = next(e for e in net.dropped if net.length_m[e] > 30) + "_0"
    red = 'lane="' + net.buildings["red"].lane + '"'
    (folder / "buildings.add.xml").write_text(text.replace(red, f'lane="{lane}"'))
    with pytest.raises(NetworkError, match="red .edge .* cannot be reached and left again"):
        load_network(folder)


def test_placed_buildings_stand_where_the_loader_lets_the_ego_drive(tmp_path):
    """The building policy reads skills as the loader does (one skill graph), so a made
    network always loads; the old sampler once picked an edge the loader dropped (seed 11, 80
    iterations, one lane)."""
    from exrap_drive.envs.sumo.netgen import make_folder, netgenerate

    net_file = tmp_path / "rand.net.xml"
    netgenerate(net_file, ["--rand", "--rand.iterations", "80", "-L", "1", "--tls.guess", "true",
                           "--no-turnarounds.except-deadend", "--seed", "11"])
    names = ["green", "red", "blue", "yellow", "white"]
    folder = make_folder(net_file, tmp_path / "rand", buildings=5, names=names).folder
    net = load_network(folder)
    assert sorted(net.buildings) == sorted(names) and all(b.edge in net.index for b in net.buildings.values())


def test_observation_cost_and_distance_tables():
    net = load_network(GRID4)
    model = DriveWorldModel(net)
    from exrap_drive.envs.sumo.delivery import DriveState

    # green stands on A0A1: seen from A0A1 itself and from the edges into junction A0
    assert set(net.seen_from["green"]) == {"A0A1", "B0A0"}
    assert model.observation_cost(DriveState("A0A1"), "green") == 0.0
    assert model.observation_cost(DriveState("B0A0"), "green") == 0.0
    # from A1A2 (heading north): A2 -> B2 ... the shortest way back to B0A0 or A0A1, by hand
    expect = min(net.skills_to("A1A2", "B0A0"), net.skills_to("A1A2", "A0A1"))
    assert model.observation_cost(DriveState("A1A2"), "green") == expect > 0
    assert model.observation_cost(DriveState("A1A2"), "goods_green") is None
    # seconds: the drive along each edge left, at its speed limit
    assert net.seconds_to("A0A1", "A1B1") == pytest.approx(net.length_m["A0A1"] / net.speed_mps["A0A1"])
    assert net.seconds_to("A0A1", "A1A2") + net.length_m["A1A2"] / net.speed_mps["A1A2"] == pytest.approx(
        net.seconds_to("A0A1", "A2A3"))


def test_goods_left_at_a_wrong_building_cannot_be_loaded():
    from exrap_drive.core.types import Fact
    from exrap_drive.envs.sumo.delivery import DriveState

    model = DriveWorldModel(load_network(GRID4))
    at_home = DriveState("B1C1", goods_at={"goods_green": "green"})
    stranded = DriveState("B1C1", goods_at={"goods_green": "blue"})  # unloaded at the wrong place
    goal = Fact("goods_green", "at", "red")
    assert model.cost_to_go(at_home, goal) < 40.0
    assert model.cost_to_go(stranded, goal) == 40.0  # `load` at blue takes blue's own goods only


def test_the_drive_belief_is_the_same_without_the_static_facts():
    """DriveWorldModel.belief_reads_static is False: the agent hands it TEKG.observed (G_t
    without the map) instead of G_t; the believed state must be the same."""
    from exrap_drive.core.memory import TEKG
    from exrap_drive.core.types import Triple
    from exrap_drive.envs.sumo.delivery import drive_vocabulary

    net = load_network(GRID4)
    model = DriveWorldModel(net)
    assert model.belief_reads_static is False
    static = [Triple(e, "leads_to", n) for e in net.edges for n in sorted(net.turns[e].values())]
    static += [Triple(b.name, "on", b.edge) for b in net.buildings.values()]
    g = TEKG(drive_vocabulary(net), static)
    b = sorted(net.buildings)[0]
    g.update([Triple("ego", "on", net.buildings[b].edge), Triple("ego", "before", b),
              Triple(b, "is", "calling"), Triple(f"goods_{b}", "at", b)], 1)
    g.update([Triple("ego", "on", net.edges[3]), Triple("ego", "carries", f"goods_{b}")], 2)
    assert model.belief(g.observed) == model.belief(g.current)
    assert model.belief(g.observed).cargo == frozenset({f"goods_{b}"})


def test_a_delivery_is_not_a_change_of_the_world():
    from exrap_drive.envs.sumo.delivery import DriveState

    model = DriveWorldModel(load_network(GRID4))
    s = DriveState("B1C1", before=("blue",), cargo=frozenset({"goods_green"}))
    assert model.affected(s, "unload") == {"blue", "green"}  # green's call is served by it
    assert model.affected(s, "go_straight") == set()


@pytest.mark.slow
def test_an_episode_on_the_irregular_network_runs_and_covers_edges(tmp_path):
    """Dead ends, two lanes, guessed lights: a short exrap episode runs, turns around where it
    must, and summary.json reports the edges it drove."""
    import json

    sc = tmp_path / "irr.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{IRREGULAR}"\nscale = 3\nsteps = 25\nretriever = "lexical"\n'
                  "[traffic]\nperiod = 3.0\nhorizon_s = 3000\n")
    r = _cli("run", str(sc), "--seed", "0", "--out", str(tmp_path / "o"), "--quiet")
    assert r.returncode == 0, r.stderr
    ep = json.loads((tmp_path / "o" / "summary.json").read_text())["episodes"][0]
    assert ep["places_total"] == 154 and 5 <= ep["places_visited"] <= 26


def test_the_drive_vocabulary_holds_every_triple_an_episode_observes_or_remembers(tmp_path):
    """What `triple_vocabulary` lists is embedded at reset; an episode (random skills, calls
    toggled often) must meet nothing outside it and the static facts, or decisions would
    again wait for the encoder."""
    from dataclasses import replace

    from exrap_drive.core.memory import TEKG
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(ROOT / "scenarios" / "drive-grid4x4.toml")
    sc = replace(sc, retriever="lexical", steps=60, traffic={**sc.traffic, "period": 3.0, "horizon_s": 3000})
    rc = prepare(sc, "random", "high")
    vocabulary = set(rc.env.world_model().triple_vocabulary()) | set(rc.env.static())
    memory = TEKG(rc.env.vocab, rc.env.static())
    met: set = set()

    def on_step(step, decision, tasks, truths):
        met.update(step.observation)
        memory.update(step.observation, step.t, step.covers)
        met.update(memory.history)

    try:
        run_episode(rc, "random", "high", 3, None, on_step=on_step)
    finally:
        rc.env.close()
    assert len(met) > 30 and met <= vocabulary, sorted(map(str, met - vocabulary))[:5]
    assert any(tr.relation == "not at" for tr in met)  # absences are remembered too


def test_distance_columns_equal_a_breadth_first_search_from_every_edge():
    """The planners' distances come from one reverse Dijkstra per target (RoadNetwork.columns),
    not a table of all pairs: they must equal skills counted by a plain BFS over the skill graph
    (the first skill out of an edge, then one per edge entered; an edge back to itself: the way
    round)."""
    from collections import deque

    net = load_network(IRREGULAR)
    for src in net.edges[::7]:
        dist = {}
        todo = deque((n, 1) for n in net.turns[src].values())
        while todo:
            e, d = todo.popleft()
            if e in dist:
                continue
            dist[e] = d
            todo.extend((n, d + 1) for n in net.turns[e].values())
        for dst in net.edges:
            assert net.skills_to(src, dst) == dist[dst], (src, dst)
