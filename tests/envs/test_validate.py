"""Network folders are checked before SUMO sees them (issue 12, items 9 and 12)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from exrap_drive.envs.sumo.network import load_network
from exrap_drive.errors import NetworkError

ROOT = Path(__file__).resolve().parents[2]
GRID4 = ROOT / "networks" / "grid4x4"


@pytest.fixture
def net(tmp_path):
    folder = tmp_path / "net"
    shutil.copytree(GRID4, folder)
    return folder


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


def test_output_elements_in_the_buildings_file_are_refused_and_nothing_is_written(net, tmp_path):
    victim = tmp_path / "elsewhere" / "victim.xml"
    _edit(net / "buildings.add.xml", "</additional>",
          f'<edgeData id="x" file="{victim}" period="1"/></additional>')
    with pytest.raises(NetworkError, match="<edgeData> is not accepted in buildings.add.xml"):
        load_network(net)
    assert not victim.exists() and not victim.parent.exists()
    _edit(net / "buildings.add.xml", f'<edgeData id="x" file="{victim}" period="1"/>',
          '<include href="other.xml"/>')
    with pytest.raises(NetworkError, match="include"):
        load_network(net)


@pytest.mark.parametrize("file,old,new,needle", [
    ("grid4x4.net.xml", 'to="A1"', 'to="NOWHERE"', "to='NOWHERE' names no junction"),
    ("buildings.add.xml", 'color="0,160,0"', 'color="zz"', "color='zz' is not a colour"),
    ("buildings.add.xml", 'startPos="85.32"', 'startPos="far"', "startPos='far' is not a number"),
    ("buildings.add.xml", 'lane="A0A1_0"', 'lane="A0A1_7"', "stands on lane 'A0A1_7'"),
])
def test_bad_references_are_named(net, file, old, new, needle):
    _edit(net / file, old, new)
    with pytest.raises(NetworkError, match=needle):
        load_network(net)


def test_route_files_naming_unknown_edges_or_writing_are_refused(net):
    (net / "routes").mkdir()
    route = net / "routes" / "seed1000.rou.xml"
    route.write_text('<routes><route id="r" edges="A0A1 NOWHERE"/></routes>')
    with pytest.raises(NetworkError, match="names edge 'NOWHERE'"):
        load_network(net)
    route.write_text('<routes><trip id="t" depart="0" from="A0A1" to="ZZ"/></routes>')
    with pytest.raises(NetworkError, match="names edge 'ZZ'"):
        load_network(net)
    route.write_text('<routes><edgeData id="x" file="/tmp/x.xml"/></routes>')
    with pytest.raises(NetworkError, match="<edgeData> is not accepted"):
        load_network(net)


def test_what_sumo_itself_refuses_is_reported_in_its_words(net):
    _edit(net / "buildings.add.xml", 'friendlyPos="true"', 'friendlyPos="maybe"')
    with pytest.raises(NetworkError, match="SUMO cannot load.*Invalid Bool Format"):
        load_network(net)


def test_colours():
    from exrap_drive.envs.sumo.validate import colour_ok

    for ok in ("0,160,0", "1,0.5,0", "255,255,255,128", "#ff00aa", "red"):
        assert colour_ok(ok), ok
    for bad in ("zz", "1,2", "300,0,0", "nan,0,0", "#12"):
        assert not colour_ok(bad), bad


def test_a_bad_network_file_is_exit_2_naming_it_before_anything_is_written(net, tmp_path):
    _edit(net / "grid4x4.net.xml", 'to="A1"', 'to="NOWHERE"')
    sc = tmp_path / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{net}"\nscale = 1\nsteps = 2\nretriever = "lexical"\n'
                  'instructions = ["If the green building calls, load the goods from the green building to the'
                  ' red building."]\n')
    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert r.returncode == 2 and "grid4x4.net.xml" in r.stderr and "NOWHERE" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not out.exists()
