"""A fleet in the SUMO delivery world: several egos in one simulation, the shared calls and goods,
a call served by whichever vehicle delivers, and the fleet run end to end (runner, log, CLI)."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from exrap_drive.envs.sumo.delivery import DeliveryEnv, DriveWorldModel, fleet_ids
from exrap_drive.envs.sumo.network import load_network
from exrap_drive.envs.tasks import Task

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"


@pytest.fixture(scope="module")
def fleet():
    e = DeliveryEnv(load_network(GRID4), traffic_period=3.0, horizon_s=3000, fleet=3)
    yield e
    e.close()


def test_fleet_ids_keep_the_single_ego():
    assert fleet_ids(1) == ("ego",)
    assert fleet_ids(3) == ("ego1", "ego2", "ego3")


def test_every_vehicle_drives_its_own_skill_and_ends_where_it_says(fleet):
    fleet.reset(0, 1000)
    starts = [fleet.truth(k).edge for k in range(3)]
    assert len(set(starts)) == 3  # each starts on an edge of its own
    for _ in range(4):
        chosen = []
        for k in range(3):
            turns = [z for z in fleet.observe(k).admissible if z.startswith(("turn", "go"))]
            chosen.append(turns[0])
        before = [fleet.truth(k).edge for k in range(3)]
        outs = fleet.step_fleet(chosen)
        assert [o.success for o in outs] == [True, True, True]
        for k in range(3):
            # each is where its skill took it, standing there while the others finished
            assert fleet.truth(k).edge == fleet.net.turns[before[k]][chosen[k]]
            if outs[k].off_table is None:
                assert fleet._sumo.vehicle.getRoadID(fleet_ids(3)[k]) == fleet.truth(k).edge
        assert fleet.last_step_s == pytest.approx(max(o.duration_s for o in outs))


def test_each_vehicle_sees_itself_as_the_ego(fleet):
    fleet.reset(1, 1001)
    for k in range(3):
        own = [tr for tr in fleet.observe(k).triples if tr.source == "ego" and tr.relation == "on"]
        assert own == [("ego", "on", fleet.truth(k).edge)]


def test_a_call_is_served_by_whichever_vehicle_delivers(fleet):
    fleet.reset(2, 1002)
    task = Task(0, "x", ("green", "is", "calling", False), (("goods_green", "at", "red", False),))
    fleet.set_tasks([task])
    fleet.set_condition(task, True, np.random.default_rng(0))
    model = DriveWorldModel(fleet.net)
    goal = ("goods_green", "at", "red", False)
    from exrap_drive.core.types import Fact

    for _ in range(60):  # vehicle 2 serves the call (the oracle's rule); 1 and 3 wait where they are
        if fleet.holds(goal):
            break
        state = fleet.truth(1)
        skills = fleet.observe(1).admissible
        best = min(skills, key=lambda z: (model.cost_to_go(model.predict(state, z), Fact(*goal)), z))
        others = [next(z for z in fleet.observe(k).admissible if z.startswith(("turn", "go"))) for k in (0, 2)]
        fleet.served_by = {}
        fleet.step_fleet([others[0], best, others[1]])
    assert fleet.holds(goal)
    assert fleet.served_by == {"green": 1}  # vehicle 2 (0-based 1)
    assert not fleet.holds(("green", "is", "calling", False))
    # the served call is confirmed to the vehicle that served it only
    assert ("green", "is", "idle") in fleet.observe(1).triples


def test_goods_on_board_one_vehicle_are_not_called_again(fleet):
    fleet.reset(3, 1003)
    task = Task(0, "x", ("red", "is", "calling", False), (("goods_red", "at", "blue", False),))
    fleet.set_tasks([task])
    fleet.vehicle_states[2].cargo = frozenset({"goods_red"})
    fleet.set_condition(task, True, np.random.default_rng(0))
    assert "goods_red" not in fleet.truth(0).goods_at  # carried by vehicle 3: no fresh goods appear


def _scenario(tmp_path: Path, fleet: int, steps: int = 12) -> Path:
    p = tmp_path / f"fleet{fleet}.toml"
    p.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nfleet = {fleet}\nsteps = {steps}\nseeds = 1\n'
                 f'retriever = "lexical"\ninstructions = "drive"\n'
                 '[traffic]\nperiod = 3.0\nhorizon_s = 3000\n')
    return p


@pytest.mark.slow
@pytest.mark.parametrize("agent", ["exrap", "exrap-shared", "exrap-independent", "oracle", "saycan"])
def test_a_fleet_episode_runs_and_is_recorded(tmp_path, agent):
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario
    from exrap_drive.recording.inspect import episode_metrics

    sc = load_scenario(_scenario(tmp_path, 2))
    rc = prepare(sc, agent, "high")
    try:
        r = run_episode(rc, agent, "high", 0, tmp_path / "ep.mcap")
        run_episode(rc, agent, "high", 0, tmp_path / "again.mcap")
    finally:
        rc.env.close()
    assert r["fleet"] == 2 and [v["vehicle"] for v in r["vehicles"]] == [1, 2]
    assert sum(v["skills"] for v in r["vehicles"]) > 12  # both drove
    assert sum(v["completed"] for v in r["vehicles"]) == r["completed"]
    assert all(v["distance_m"] > 0 for v in r["vehicles"])
    assert r["find_latency_censored"] is not None and r["skills_off_table"] >= 0
    m = episode_metrics(tmp_path / "ep.mcap")
    # the log gives back the run's figures
    assert (m["sr"], m["fleet"], m["find_latency_censored"]) == (r["sr"], 2, r["find_latency_censored"])
    assert [v["completed"] for v in m["vehicles"]] == [v["completed"] for v in r["vehicles"]]
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "diff", str(tmp_path / "ep.mcap"),
                          str(tmp_path / "again.mcap")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr  # the same episode, bit for bit


@pytest.mark.slow
def test_shared_exrap_never_sends_two_vehicles_after_one_task(tmp_path):
    from exrap_drive.experiments.runner import prepare, run_episode
    from exrap_drive.experiments.scenario import load_scenario
    from exrap_drive.recording import topics
    from exrap_drive.recording.reader import read_messages

    sc = replace(load_scenario(_scenario(tmp_path, 3, steps=30)), scale=4)
    overlaps = {}
    for agent in ("exrap", "exrap-shared"):
        rc = prepare(sc, agent, "high")
        try:
            run_episode(rc, agent, "high", 1, tmp_path / f"{agent}.mcap")
        finally:
            rc.env.close()
        per_step: dict[int, list[set]] = {}
        for m in read_messages(tmp_path / f"{agent}.mcap", {topics.SKILL}):
            d = m.json()
            per_step.setdefault(d["t"], []).append(set(d["active"]))
        overlaps[agent] = sum(1 for sets in per_step.values() for i, a in enumerate(sets) for b in sets[i + 1:]
                              if a & b)
    assert overlaps["exrap"] == 0
    assert overlaps["exrap-shared"] > 0  # without coordination they do (so the check can fail)


@pytest.mark.slow
def test_cli_run_and_compare_with_a_fleet(tmp_path):
    scen = _scenario(tmp_path, 1, steps=8)
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(scen), "--fleet", "2", "--seeds", "0,1",
                          "--out", str(tmp_path / "run"), "--agent", "oracle"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["fleet"] == 2 and "find_latency_censored_mean" in summary
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "compare", str(scen), "--agents", "exrap,oracle",
                          "--schedules", "high", "--fleet", "1,2", "--seeds", "1", "--out", str(tmp_path / "cmp"),
                          "--no-gifs", "--quiet"], capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr
    table = (tmp_path / "cmp" / "table.md").read_text()
    assert "| exrap×2 |" in table and "Fleet sizes at scale" in table and "find latency*" in table
    assert (tmp_path / "cmp" / "fleet_scale5.png").is_file() or (tmp_path / "cmp" / "fleet_scale4.png").is_file()
    rows = (tmp_path / "cmp" / "results.csv").read_text().splitlines()
    assert "vehicle_completed" in rows[0] and any(r.startswith("exrap×2,") for r in rows)
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "logs", "metrics", str(tmp_path / "cmp" / "logs")],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and "vehicle 2:" in out.stdout and "fleet 2" in out.stdout


def test_cli_refuses_a_household_fleet(tmp_path):
    home = ROOT / "scenarios" / "home-virtualhome.toml"
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(home), "--fleet", "2",
                          "--out", str(tmp_path / "x")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 2 and "household holds one robot" in out.stderr
    assert not (tmp_path / "x").exists()
    out = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(ROOT / "scenarios" / "drive.toml"),
                          "--fleet", "9", "--out", str(tmp_path / "y")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 2 and "--fleet" in out.stderr


@pytest.mark.slow
def test_the_fleet_is_a_pettingzoo_parallel_env():
    from pettingzoo.test import parallel_api_test

    from exrap_drive.envs.multi import SumoFleetEnv

    env = SumoFleetEnv(fleet=2, network=str(GRID4), steps=10, traffic_period=3.0)
    try:
        parallel_api_test(env, num_cycles=20)
        obs, infos = env.reset(seed=3)
        assert set(obs) == {"vehicle_1", "vehicle_2"} and "triples" in infos["vehicle_1"]
    finally:
        env.close()


@pytest.mark.slow
def test_a_vehicle_that_enters_late_finds_the_others_standing_where_they_began():
    """grid5x5, seed 18's world: vehicle 3's start edge has no room for 300 s. The two already in
    stand at the start of their edges meanwhile (driving on, they reached their short routes'
    end and left the simulation: the episode could not start), then all three are released."""
    from exrap_drive.envs.episode import EVAL_SETTING_OFFSET

    env = DeliveryEnv(load_network(ROOT / "networks" / "grid5x5"), fleet=3)
    try:
        env.reset(18, EVAL_SETTING_OFFSET + 18)
        sim = env._sumo
        departs = [sim.vehicle.getDeparture(v) for v in fleet_ids(3)]
        assert max(departs) - min(departs) > 100  # the case this test is about
        for k, vid in enumerate(fleet_ids(3)):
            assert sim.vehicle.getRoadID(vid) == env.truth(k).edge  # on its own start edge, a decision edge
            assert env.truth(k).edge in env.net.index
            assert sim.vehicle.getSpeedMode(vid) is not None and vid in sim.vehicle.getIDList()
        outs = env.step_fleet([next(z for z in env.observe(k).admissible if z.startswith(("turn", "go")))
                               for k in range(3)])
        assert all(o.success for o in outs)
    finally:
        env.close()
