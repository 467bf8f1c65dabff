"""Real geometry: short edges, joined junctions, bus lanes, turnarounds; the network command;
a scenario's own traffic. Networks are made here from hand-written inputs (plain XML through
netconvert, and a small OpenStreetMap extract, `osm_town.py`), not taken from the examples."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from exrap_drive.envs.sumo.install import sumo_home
from exrap_drive.envs.sumo.network import load_network
from exrap_drive.envs.sumo.skills import build_skill_graph, direction_of_turn, stand_length_m, turn_deg
from exrap_drive.errors import NetworkError
from tests.envs.osm_town import write_town

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"

# A road west to east with two short pieces (7.4 m and 4.3 m at these node positions) between
# three junctions: the ego at ~14 m/s crosses either between two one-second looks. A loop back,
# a street north from the middle junction and back in from the south, and a bus-only street.
NODES = """<nodes>
  <node id="W" x="0" y="0"/> <node id="J1" x="200" y="0" type="priority"/>
  <node id="J2" x="208" y="0" type="priority"/> <node id="J3" x="216" y="0" type="priority"/>
  <node id="E" x="400" y="0"/> <node id="N" x="208" y="200"/> <node id="S" x="208" y="-200"/>
</nodes>"""
EDGES = """<edges>
  <edge id="we" from="W" to="J1" numLanes="1" speed="13.89"/>
  <edge id="s1" from="J1" to="J2" numLanes="1" speed="13.89"/>
  <edge id="s2" from="J2" to="J3" numLanes="1" speed="13.89"/>
  <edge id="ee" from="J3" to="E" numLanes="1" speed="13.89"/>
  <edge id="back" from="E" to="W" numLanes="1" speed="13.89" shape="400,0 400,-300 0,-300 0,0"/>
  <edge id="up" from="J2" to="N" numLanes="1" speed="13.89"/>
  <edge id="down" from="N" to="S" numLanes="1" speed="13.89" shape="208,200 600,200 600,-200 208,-200"/>
  <edge id="in" from="S" to="J2" numLanes="1" speed="13.89"/>
  <edge id="bus" from="S" to="W" numLanes="1" speed="13.89" allow="bus"/>
</edges>"""


def _netconvert(folder: Path, nodes: str = NODES, edges: str = EDGES) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "n.nod.xml").write_text(nodes)
    (folder / "n.edg.xml").write_text(edges)
    net = folder / "short.net.xml"
    subprocess.run([str(Path(sumo_home()) / "bin" / "netconvert"), "-n", str(folder / "n.nod.xml"), "-e",
                    str(folder / "n.edg.xml"), "-o", str(net), "--no-turnarounds", "--no-warnings",
                    "--default.junctions.radius", "0.5"], check=True, capture_output=True)
    return net


@pytest.fixture(scope="module")
def short_net(tmp_path_factory) -> Path:
    return _netconvert(tmp_path_factory.mktemp("plain"))


def _cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True,
                          timeout=timeout)


def test_short_edges_are_driven_through_and_bus_lanes_are_closed(short_net):
    import sumolib

    net = sumolib.net.readNet(str(short_net))
    lengths = {e.getID(): e.getLength() for e in net.getEdges()}
    assert lengths["s1"] < 10 and lengths["s2"] < 10  # both shorter than a step's travel at 13.9 m/s + margin
    g = build_skill_graph(net)
    assert g.through == {"s1", "s2"} and g.closed == {"bus"} and not g.lost
    assert set(g.turns) == {"we", "ee", "back", "up", "down", "in"}  # the decision edges
    # from we: straight through both short pieces to ee, left through s1 onto the northern street
    assert g.paths["we"] == {"turn_left": ("we", "s1", "up"), "go_straight": ("we", "s1", "s2", "ee")}
    assert g.turns["in"] == {"go_straight": "up", "turn_right": "ee"}
    assert g.paths["in"]["turn_right"] == ("in", "s2", "ee")


def test_headings_and_stand_lengths_by_hand():
    assert turn_deg([(0, 0), (10, 0)], [(10, 0), (10, 10)]) == pytest.approx(90.0)  # a left turn
    assert turn_deg([(0, 0), (10, 0)], [(10, 0), (10, -10)]) == pytest.approx(-90.0)
    assert turn_deg([(0, 0), (10, 0)], [(10, 1), (0, 1)]) == pytest.approx(180.0)
    assert [direction_of_turn(a) for a in (0, 25, -31, 95, -140, 160, -175)] == [
        "go_straight", "go_straight", "turn_right", "turn_left", "turn_right", "turn_around", "turn_around"]
    # 1.5 steps of travel at 13.89 m/s is 20.8 m; 20 m floor; 10 m per extra lane
    assert stand_length_m(13.89, 1) == pytest.approx(20.835)
    assert stand_length_m(8.0, 1) == 20.0 and stand_length_m(13.89, 3) == pytest.approx(40.835)


def test_two_exits_on_one_side_keep_their_names(tmp_path):
    """A five-way junction: two exits to the left (a sharp and a slight one). The sharper keeps
    turn_left, the slighter becomes keep_left; no exit is lost."""
    nodes = """<nodes><node id="C" x="0" y="0" type="priority"/><node id="S" x="0" y="-200"/>
      <node id="N" x="0" y="200"/><node id="E" x="200" y="0"/><node id="W" x="-200" y="0"/>
      <node id="NW" x="-150" y="150"/></nodes>"""
    edges = """<edges><edge id="sc" from="S" to="C"/><edge id="cn" from="C" to="N"/><edge id="ce" from="C" to="E"/>
      <edge id="cw" from="C" to="W"/><edge id="cnw" from="C" to="NW"/><edge id="nc" from="N" to="C"/>
      <edge id="ec" from="E" to="C"/><edge id="wc" from="W" to="C"/><edge id="nwc" from="NW" to="C"/></edges>"""
    import sumolib

    g = build_skill_graph(sumolib.net.readNet(str(_netconvert(tmp_path, nodes, edges))))
    assert g.turns["sc"] == {"go_straight": "cn", "turn_right": "ce", "turn_left": "cw", "keep_left": "cnw"}
    assert not g.lost


def _folder_from_net(net: Path, out: Path, **kw) -> Path:
    from exrap_drive.envs.sumo.netgen import make_folder

    return make_folder(net, out, **kw).folder


def test_a_skill_across_edges_shorter_than_one_step_ends_on_its_edge(short_net, tmp_path):
    """The crash of real networks: the ego crossed a 0.2-9 m edge between two looks, was only
    ever seen on internal lanes, its route ran out and SUMO removed it. Now progress is the
    route index: every skill ends on the edge the table names, the ego never leaves."""
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    folder = _folder_from_net(short_net, tmp_path / "short", buildings=2)
    net = load_network(folder)
    assert "s1" in net.through and "bus" in net.closed and "s1" not in net.edges
    env = DeliveryEnv(net, traffic_period=20.0, horizon_s=3000)
    try:
        rng = np.random.default_rng(0)
        crossed = 0
        for setting in (1000, 1001):
            env.reset(0, setting)
            for _ in range(40):
                edge = env.state.edge
                drives = [z for z in env.observe().admissible if z in net.turns[edge]]
                z = drives[int(rng.integers(len(drives)))]
                out = env.step(z)
                assert out.success and out.off_table is None, out
                assert env.state.edge == net.turns[edge][z] == env._sumo.vehicle.getRoadID("ego")
                crossed += len(net.paths[edge][z]) > 2
        assert crossed >= 10  # the short pieces were driven through, many times
    finally:
        env.close()


def test_a_teleport_is_recorded_and_the_episode_goes_on(short_net, tmp_path):
    """A vehicle stopped for good ahead of the ego: after --time-to-teleport SUMO moves the ego
    along its route, onto the skill's edge; the skill counts the teleport and ends where the
    table says."""
    from exrap_drive.envs.sumo import delivery
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    folder = _folder_from_net(short_net, tmp_path / "short", buildings=2)
    env = DeliveryEnv(load_network(folder), traffic_period=3600.0, horizon_s=4000)
    old = delivery.TELEPORT_S
    delivery.TELEPORT_S = 30
    try:
        env.reset(0, 1000)
        sim = env._sumo
        while env.state.edge != "we":
            env.step(next(z for z in env.observe().admissible if z in env.net.turns[env.state.edge]))
        # a blocker parked on the lane at the end of "we", for longer than the episode
        sim.route.add("blk", ["we", "s1", "s2", "ee"])
        sim.vehicle.add("blk", "blk", departPos=str(env.net.length_m["we"] - 20), departSpeed="0")
        sim.simulationStep()
        sim.vehicle.setStop("blk", "we", pos=env.net.length_m["we"] - 5, duration=100000)
        out = env.step("go_straight")
        assert out.teleports >= 1 and env.state.edge == "ee" and out.off_table is None
        assert env.step(next(iter(env.observe().admissible))).success  # and the episode goes on
    finally:
        delivery.TELEPORT_S = old
        env.close()


def test_network_command_from_a_net_xml_and_its_bad_inputs(short_net, tmp_path):
    r = _cli("network", str(short_net), "--out", str(tmp_path / "made"), "--buildings", "3")
    assert r.returncode == 0, r.stderr
    prov = json.loads((tmp_path / "made" / "provenance.json").read_text())
    assert prov["source"]["kind"] == "net" and "exrap-drive network" in prov["command"]
    assert prov["left_out"]["closed_to_cars"]["edges"] == ["bus"] and prov["edges"]["through_inside_skills"] == 2
    assert sorted(prov["buildings"]) == ["_policy", "blue", "green", "red"]
    assert sorted(load_network(tmp_path / "made").buildings) == ["blue", "green", "red"]
    # bad input: exit 2, one line, nothing left behind
    foot = tmp_path / "foot"
    _netconvert(foot, NODES, EDGES.replace(" allow=\"bus\"", "")
                .replace("numLanes=\"1\"", "numLanes=\"1\" allow=\"pedestrian bus\""))
    cases = [
        ([str(foot / "short.net.xml")], "no drivable edges"),
        ([str(short_net), "--buildings", "9"], "can hold a building"),
        ([str(tmp_path / "made" / "buildings.add.xml")], "not an OpenStreetMap extract"),
        ([str(tmp_path / "nothere.net.xml")], "not found"),
    ]
    notnet = tmp_path / "routes.net.xml"
    notnet.write_text("<routes/>")
    cases.append(([str(notnet)], "root element must be <net>"))
    for args, says in cases:
        out = tmp_path / "refused"
        r = _cli("network", *args, "--out", str(out))
        assert r.returncode == 2, (args, r.stderr)
        assert says in r.stderr and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
        assert not out.exists() and not list(tmp_path.glob(".refused*"))


def test_network_command_from_a_sumocfg_keeps_its_traffic_and_drops_what_writes(tmp_path):
    import shutil

    src = tmp_path / "scn"
    src.mkdir()
    shutil.copy(GRID4 / "grid4x4.net.xml", src / "city.net.xml")
    (src / "cars.rou.xml").write_text('<routes><vType id="car" vClass="passenger"/>'
                                      + "".join(f'<vehicle id="v{i}" type="car" depart="{5 * i}"><route edges='
                                                f'"A0A1 A1A2 A2A3"/></vehicle>' for i in range(200)) + "</routes>")
    (src / "tls.add.xml").write_text('<additional><vType id="slow" maxSpeed="8"/></additional>')
    (src / "det.add.xml").write_text('<additional><e1Detector id="d" lane="A0A1_0" pos="5" period="60" '
                                     'file="out.xml"/></additional>')
    (src / "run.sumocfg").write_text('<configuration><input><net-file value="city.net.xml"/>'
                                     '<route-files value="cars.rou.xml"/><additional-files value="tls.add.xml,'
                                     'det.add.xml,gone.add.xml"/></input></configuration>')
    r = _cli("network", str(src / "run.sumocfg"), "--out", str(tmp_path / "made"), "--buildings", "4")
    assert r.returncode == 0, r.stderr
    prov = json.loads((tmp_path / "made" / "provenance.json").read_text())
    assert prov["traffic"] == {**prov["traffic"], "routes": ["demand/cars.rou.xml"],
                               "additional": ["demand/tls.add.xml"]}
    dropped = {d["file"]: d["why"] for d in prov["left_out"]["files"]}
    assert set(dropped) == {"det.add.xml", "gone.add.xml"} and "e1Detector" in dropped["det.add.xml"]
    assert "routes =" in r.stdout
    # the scenario's own traffic drives an episode; a seed jitters the departures
    sc = tmp_path / "own.toml"
    sc.write_text('env = "drive"\nnetwork = "made"\nscale = 2\nsteps = 6\nretriever = "lexical"\n'
                  '[traffic]\nroutes = ["made/demand/cars.rou.xml"]\nadditional = ["made/demand/tls.add.xml"]\n'
                  "depart_jitter_s = 20\n")
    r = _cli("run", str(sc), "--agent", "oracle", "--seeds", "0,1", "--out", str(tmp_path / "o"), "--quiet")
    assert r.returncode == 0, r.stderr
    eps = json.loads((tmp_path / "o" / "summary.json").read_text())["episodes"]
    assert [e["skills_off_table"] for e in eps] == [0, 0]
    # a route file that writes or names edges the network lacks is refused before SUMO starts
    (tmp_path / "bad.rou.xml").write_text('<routes><vehicle id="x" depart="0"><route edges="nope"/></vehicle></routes>')
    sc.write_text(sc.read_text().replace("made/demand/cars.rou.xml", "bad.rou.xml"))
    r = _cli("run", str(sc), "--agent", "oracle", "--seed", "0", "--out", str(tmp_path / "o2"), "--quiet")
    assert r.returncode == 2 and "names edge 'nope'" in r.stderr and not (tmp_path / "o2").exists()


@pytest.fixture(scope="module")
def town(tmp_path_factory) -> Path:
    """The hand-written OSM town, made into a folder with the shops' names."""
    d = tmp_path_factory.mktemp("town")
    osm = write_town(d / "town.osm", seed=4)
    r = _cli("network", str(osm), "--out", str(d / "town"), "--names", "osm", "--buildings", "4")
    assert r.returncode == 0, r.stderr
    return d / "town"


def test_network_command_from_an_osm_extract(town):
    import sumolib

    prov = json.loads((town / "provenance.json").read_text())
    assert prov["source"]["kind"] == "osm" and prov["netconvert"][0] == "netconvert"
    assert prov["buildings"]["_policy"]["names"] == "osm"
    names = [b for b in prov["buildings"] if b != "_policy"]
    kinds = {"bakery", "pharmacy", "butcher", "cafe", "florist", "school", "postoffice", "bookshop"}
    assert len(names) == 4 and set(names) <= kinds
    assert prov["left_out"]["closed_to_cars"]["count"] >= 1  # the bus street
    lo, hi = prov["buildings"]["_policy"]["skills_apart"]
    assert hi <= 10  # the default district: at most 10 skills between any two, both ways
    net = sumolib.net.readNet(str(next(town.glob("*.net.xml"))))
    lengths = [e.getLength() for e in net.getEdges() if e.getFunction() != "internal"]
    assert sum(x < 10 for x in lengths) >= 10  # a real-shaped network: many short edges
    loaded = load_network(town)
    assert loaded.through and all(b.edge in loaded.index for b in loaded.buildings.values())


def test_the_town_reads_its_instructions_and_drives_without_leaving_its_table(town, tmp_path):
    sc = tmp_path / "town.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{town}"\nscale = 3\nsteps = 40\nretriever = "lexical"\n'
                  "[traffic]\nperiod = 4.0\nhorizon_s = 3000\n")
    r = _cli("interpret", str(sc))
    assert r.returncode == 0, r.stdout + r.stderr
    r = _cli("run", str(sc), "--agent", "exrap", "--seeds", "0-1", "--schedule", "high", "--out",
             str(tmp_path / "o"), "--quiet")
    assert r.returncode == 0, r.stderr
    eps = json.loads((tmp_path / "o" / "summary.json").read_text())["episodes"]
    assert all(e["skills_off_table"] == 0 for e in eps)
    r = _cli("logs", "metrics", str(tmp_path / "o"))
    assert r.returncode == 0 and "off-table skills 0" in r.stdout


def test_random_trips_are_made_once_per_seed(tmp_path, monkeypatch):
    from exrap_drive.envs.sumo import network

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    net = load_network(GRID4)
    first = network.background_routes(net, 7, 600, 5.0)
    calls = []
    monkeypatch.setattr(network.subprocess, "run", lambda *a, **k: calls.append(a))
    assert network.background_routes(net, 7, 600, 5.0) == first and not calls  # nothing generated
    assert first.is_relative_to(tmp_path / "cache" / "exrap-drive")


def test_a_scenario_gui_without_a_display_is_one_line_and_quick(tmp_path, monkeypatch):
    sc = tmp_path / "g.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{GRID4}"\nscale = 2\nsteps = 3\nretriever = "lexical"\n'
                  "[traffic]\ngui = true\nperiod = 3.0\nhorizon_s = 3000\n")
    env = {k: v for k, v in __import__("os").environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "0", "--out",
                        str(tmp_path / "o")], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 2 and time.monotonic() - t0 < 30
    assert "[traffic] gui = true" in r.stderr and "display" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_traffic_keys_are_checked(tmp_path):
    from exrap_drive.errors import ScenarioError
    from exrap_drive.experiments.scenario import load_scenario

    for table, says in (('routes = ["x.rou.xml"]\nperiod = 2.0\n', "either randomTrips"),
                        ("depart_jitter_s = 5\n", "give 'routes'"),
                        ('routes = []\n', "routes"), ("demand_scale = 0\n", "demand_scale")):
        p = tmp_path / "t.toml"
        p.write_text(f'env = "drive"\nnetwork = "{GRID4}"\n[traffic]\n{table}')
        with pytest.raises(ScenarioError, match=says):
            load_scenario(p)


def test_a_building_where_the_ego_cannot_stop_is_refused_with_the_reason(short_net, tmp_path):
    folder = _folder_from_net(short_net, tmp_path / "short", buildings=2)
    text = (folder / "buildings.add.xml").read_text()
    first = load_network(folder).buildings
    name = sorted(first)[0]
    (folder / "buildings.add.xml").write_text(text.replace(f'lane="{first[name].lane}"', 'lane="s1_0"'))
    with pytest.raises(NetworkError, match="too short to stop on"):
        load_network(folder)


def test_a_stop_the_ego_cannot_brake_for_fails_without_ending_the_episode(tmp_path):
    """On a fast road the bay can be nearer than the braking distance when the ego enters its
    edge; SUMO then refuses the stop ("too close to brake"). The load fails, the episode goes on."""
    import sumolib

    from exrap_drive.envs.sumo.delivery import DeliveryEnv
    from exrap_drive.envs.sumo.netgen import make_folder, netgenerate, write_buildings

    net_file = tmp_path / "fast.net.xml"
    netgenerate(net_file, ["--grid", "--grid.number", "5", "--grid.length", "150", "-L", "1", "-S", "27",
                           "-j", "priority", "--no-turnarounds", "--seed", "1"])
    folder = make_folder(net_file, tmp_path / "fast", buildings=2).folder
    # green mid-grid on B2B3, entered straight from B1B2 at speed
    write_buildings(folder, sumolib.net.readNet(str(next(folder.glob("*.net.xml")))), {"green": "B2B3", "red": "D3D2"})
    net = load_network(folder)
    env = DeliveryEnv(net, traffic_period=3600.0, horizon_s=4000)
    try:
        env.reset(0, 1000)
        refused = 0
        goal = net.buildings["green"].edge
        for _ in range(120):
            s = env.state
            if s.edge == goal and s.before:
                speed = env._sumo.vehicle.getSpeed("ego")
                out = env.run_steps(env._stop("load"))  # as if admissible: what matters is SUMO's answer
                refused += out and speed > 20
                assert "ego" in env._sumo.vehicle.getIDList() and not env.state.before
            lane = {"B0B1": "B1B2", "B1B2": "B2B3"}.get(s.edge)  # straight up column B, gathering speed
            drives = sorted(net.turns[s.edge], key=lambda z: (net.turns[s.edge][z] != lane,
                                                              net.skills_to(net.turns[s.edge][z], "B0B1"), z))
            assert env.step(drives[0]).success
        assert refused  # the case was met, and survived
    finally:
        env.close()


def test_an_ego_that_cannot_leave_a_bay_is_moved_on_to_its_skills_edge(short_net, tmp_path):
    """SUMO lets a parked car wait for ever for a gap to rejoin the road and never teleports it:
    after TELEPORT_S the ego joins the road where there is room (here behind the cars boxing
    it in, where SUMO's own jam teleport then takes it on), counted as a teleport, and the skill
    ends where the table says."""
    from exrap_drive.envs.sumo import delivery
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    folder = _folder_from_net(short_net, tmp_path / "short", buildings=2)
    net = load_network(folder)
    env = DeliveryEnv(net, traffic_period=3600.0, horizon_s=4000)
    old = delivery.TELEPORT_S
    delivery.TELEPORT_S = 5
    try:
        env.reset(0, 1000)
        sim = env._sumo
        b = sorted(net.buildings.values(), key=lambda x: x.name)[0]
        for _ in range(40):  # to the building's edge, before its bay
            if env.state.edge == b.edge and env.state.before:
                break
            s = env.state
            nxt = net.turns[s.edge]
            env.step(min(nxt, key=lambda z: (0 if nxt[z] == b.edge else net.skills_to(nxt[z], b.edge), z)))
        assert env.state.edge == b.edge and env.state.before
        sim.vehicle.setParkingAreaStop("ego", b.name, duration=100000)  # parked, then boxed in
        for _ in range(200):
            sim.simulationStep()
            if sim.vehicle.isStoppedParking("ego"):
                break
        sim.route.add("box", [b.edge, *net.paths[b.edge][net.continuation(b.edge)][1:]])
        spots = [b.start_m + 6.0 + 8.0 * i for i in range(int((b.end_m - b.start_m) / 8.0) + 2)]
        for i, pos in enumerate(spots):  # cars stopped on the lane all along the bay
            sim.vehicle.add(f"box{i}", "box", departPos=str(pos - 5.0), departSpeed="0")
        sim.simulationStep()
        for i, pos in enumerate(spots):
            sim.vehicle.setStop(f"box{i}", b.edge, pos=pos, duration=100000)
        for _ in range(20):
            sim.simulationStep()
        sim.vehicle.resume("ego")  # the stop ends; the lane beside the bay is blocked
        skill = next(iter(net.turns[b.edge]))
        out = env.step(skill)
        assert out.success and out.off_table is None and out.teleports >= 1, out
        assert env.state.edge == net.turns[b.edge][skill] == sim.vehicle.getRoadID("ego")
    finally:
        delivery.TELEPORT_S = old
        env.close()


def _landing_world(short_net, tmp_path):
    """The short network with its ego reset, and the route of `go_straight` from "we" onto "ee"
    and on: the world the landing tests take the ego out of."""
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    net = load_network(_folder_from_net(short_net, tmp_path / "short", buildings=2))
    env = DeliveryEnv(net, traffic_period=3600.0, horizon_s=4000)
    env.reset(0, 1000)
    return net, env, list(net.paths["we"]["go_straight"]) + list(net.paths["ee"][net.continuation("ee")][1:])


def test_an_edge_without_room_for_minutes_sends_the_ego_on_not_the_episode_down(short_net, tmp_path, monkeypatch):
    """A jam can fill the skill's edge for longer than a landing waits (Bologna at rush hour,
    edge 59: 600 s): the ego then goes in on the next edge of its route with room, the skill is
    off its table, and the episode goes on (it used to end with 'SUMO found no room')."""
    from exrap_drive.envs.sumo import delivery
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    net, env, route = _landing_world(short_net, tmp_path)
    try:
        real = DeliveryEnv._add_ego
        tried = []

        def full_on_ee(self, r, factor, wait_s):  # skill code is a generator of simulation steps
            tried.append(r[0])
            if r[0] == "ee":  # the skill's edge never has room
                for _ in range(int(wait_s)):
                    yield
                return False
            return (yield from real(self, r, factor, wait_s))

        monkeypatch.setattr(DeliveryEnv, "_add_ego", full_on_ee)
        env._sumo.vehicle.remove("ego")
        j = env.run_steps(env._place(route, route.index("ee"), None))
        assert tried[0] == "ee" and route[j] == tried[-1] != "ee" and j > route.index("ee")
        assert env._sumo.vehicle.getRoadID("ego") == route[j]
        assert delivery.LAND_WAIT_S * 1 <= env._now()  # it waited for ee first
    finally:
        env.close()


def test_a_jam_teleport_waits_for_room_on_the_skills_edge_as_long_as_the_cap_leaves(short_net, tmp_path,
                                                                                   monkeypatch):
    """An ego SUMO took off the road in a jam lands on its skill's edge when room opens there
    within what the skill's cap leaves (a car in the queue would wait too), not on the next
    edge after LAND_WAIT_S. Bologna's one off-table skill in 480 episodes was of this kind (an
    ego that could not leave a bay on edge 22 for 300 s, then no room on 22 for 120 s); both
    cases hold the ego to its skill's edges as long as the cap leaves."""
    from exrap_drive.envs.sumo import delivery
    from exrap_drive.envs.sumo.delivery import DeliveryEnv

    net, env, route = _landing_world(short_net, tmp_path)
    try:
        real = DeliveryEnv._add_ego
        opens = env._now() + 2.5 * delivery.LAND_WAIT_S  # room on ee only after this

        def full_on_ee_for_a_while(self, r, factor, wait_s):
            if r[0] == "ee":
                for _ in range(int(wait_s)):
                    yield
                    if self._now() >= opens:
                        return (yield from real(self, r, factor, wait_s))
                return False
            return (yield from real(self, r, factor, wait_s))

        monkeypatch.setattr(DeliveryEnv, "_add_ego", full_on_ee_for_a_while)
        env._sumo.vehicle.remove("ego")
        k = route.index("ee")
        assert env.run_steps(env._place(route, k, None, hold=k, budget=delivery.DRIVE_CAP_S)) == k
        assert env._sumo.vehicle.getRoadID("ego") == "ee" and env._now() >= opens
    finally:
        env.close()
