"""No way out (issue 20): nothing deleted or written through a planted link, no key sent to
another host, no bad input past the gate. One test per class of defect; each fails without its
fix."""

from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, HTTPServer
from pathlib import Path

import pytest

from exrap_drive.cli import main

ROOT = Path(__file__).resolve().parents[1]
HOME = ('env = "home"\ninstructions = "virtualhome"\nscale = 3\nsteps = 5\nseeds = 1\nretriever = "lexical"\n')


@pytest.fixture
def h(tmp_path) -> Path:
    p = tmp_path / "h.toml"
    p.write_text(HOME)
    return p


def _one_line(capsys, rc_expected: int, argv: list[str], needle: str) -> str:
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == rc_expected, (argv, rc, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in err and "internal error" not in err, err
    return lines[0]


@pytest.fixture(scope="module")
def compare_folder(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("cmp")
    sc = d / "h.toml"
    sc.write_text(HOME)
    assert main(["compare", str(sc), "--agents", "exrap,random", "--schedules", "high", "--seeds", "1",
                 "--no-gifs", "--quiet", "--out", str(d / "c")]) == 0
    return d / "c"


def _copy_compare(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst, symlinks=True, ignore=shutil.ignore_patterns(".exrap-lock"))
    return dst


# -- 1, 5: --force removes what runs write, never through a link, never a user's file --------------
def test_force_never_deletes_through_a_planted_link_nor_a_users_tmp_file(h, tmp_path, capsys):
    out, victims = tmp_path / "out", tmp_path / "v"
    victims.mkdir()
    (victims / "precious.mcap").write_text("k")
    (victims / "film.gif").write_text("k")
    assert main(["run", str(h), "--seed", "0", "--out", str(out), "--quiet"]) == 0
    (out / "logs").symlink_to(victims)
    (out / "films").symlink_to(victims)
    (out / ".draft.tmp").write_text("mine")
    assert main(["run", str(h), "--seed", "0", "--out", str(out), "--force", "--quiet"]) == 0
    assert (victims / "precious.mcap").read_text() == "k" and (victims / "film.gif").read_text() == "k"
    assert (out / ".draft.tmp").read_text() == "mine"
    assert not (out / "logs").exists() and not (out / "films").exists()  # the links themselves went


# -- 2, 3: report writes nothing through a link, and links only to files inside the folder -------
def test_report_never_writes_through_planted_links(compare_folder, tmp_path, capsys):
    c = _copy_compare(compare_folder, tmp_path / "c")
    victims = {name: tmp_path / f"victim-{name.replace('/', '-')}" for name in ("table.md", "report.html")}
    for name, v in victims.items():
        v.write_text("precious")
        (c / name).unlink(missing_ok=True)
        (c / name).symlink_to(v)
    films = tmp_path / "elsewhere"
    films.mkdir()
    (c / "films").symlink_to(films)
    assert main(["report", str(c)]) == 0
    for v in victims.values():
        assert v.read_text() == "precious"
    assert not list(films.iterdir())  # no film was written through films/
    assert (c / "films").is_dir() and not (c / "films").is_symlink() and list((c / "films").glob("*.gif"))
    assert not (c / "table.md").is_symlink() and "Agent" in (c / "table.md").read_text()


def test_report_links_only_to_files_inside_its_folder(compare_folder, tmp_path):
    import csv

    c = _copy_compare(compare_folder, tmp_path / "c")
    rows = list(csv.DictReader(open(c / "results.csv")))
    for planted in (["javascript:alert(1)//x.mcap", "http://example.com/x.mcap"], ["/etc/passwd", "../../out.mcap"]):
        for r, bad in zip(rows, planted):
            r["mcap"] = bad
        with open(c / "results.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        assert main(["report", str(c), "--no-gifs"]) == 0
        page = (c / "report.html").read_text()
        for bad in ("href='javascript", "href='http", "href='/etc", "href='..", "href='%2F"):
            assert bad not in page, bad
        assert "alert(1)" in page or "/etc/passwd" in page  # shown, as text only


# -- 4: the API key never follows a redirect to another origin -----------------------------------
class _Recorder(BaseHTTPRequestHandler):
    seen: list = []
    target = ""

    def log_message(self, *a):
        pass

    def do_POST(self):
        self.rfile.read(int(self.headers.get("Content-Length") or 0))
        type(self).seen.append((self.server.server_port, self.path, self.headers.get("Authorization")))
        if self.path.startswith("/v1/completions") and type(self).target:
            self.send_response(307 if "keep" in type(self).target else 302)
            self.send_header("Location", type(self).target)
            self.end_headers()
            return
        body = json.dumps({"choices": [{"text": "ok", "logprobs": {"top_logprobs": [{" Yes": -0.1}],
                                                                  "token_logprobs": [-0.1], "text_offset": [0]}}]})
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.end_headers()
        self.wfile.write(body.encode())

    do_GET = do_POST


def _serve():
    srv = HTTPServer(("127.0.0.1", 0), _Recorder)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv


def test_the_api_key_is_never_sent_to_another_origin(monkeypatch):
    from exrap_drive.reasoners.openai import OpenAIBackend

    a, b = _serve(), _serve()
    try:
        _Recorder.seen = []
        _Recorder.target = f"http://127.0.0.1:{b.server_port}/elsewhere"
        monkeypatch.setenv("EXRAP_DRIVE_LM_TIMEOUT_S", "5")
        OpenAIBackend("m", f"http://127.0.0.1:{a.server_port}", api_key="SECRET-KEY")
        first, then = _Recorder.seen[0], _Recorder.seen[-1]
        assert first[0] == a.server_port and first[2] == "Bearer SECRET-KEY"
        assert then[0] == b.server_port and then[2] is None  # followed, without the key
    finally:
        a.shutdown()
        b.shutdown()


# -- 6, 7: files from outside are read through a schema, with bounds ------------------------------
@pytest.mark.parametrize("summary,needle", [
    (None, "must be a JSON object"), ("x", "must be a JSON object"),
    ({"agents": ["exrap"], "schedules": ["high"], "scales": ["x"]}, "'scales.0'"),
    ({"agents": 5, "schedules": ["high"], "scales": [5]}, "'agents'"),
    ({"agents": ["exrap"], "schedules": ["high"], "scales": [3], "seeds": 1_000_000_000}, "'seeds'"),
])
def test_report_on_a_bad_summary_is_one_line_exit_2(compare_folder, tmp_path, capsys, summary, needle):
    c = _copy_compare(compare_folder, tmp_path / "c")
    (c / "summary.json").write_text(json.dumps(summary))
    _one_line(capsys, 2, ["report", str(c), "--no-gifs"], needle)


@pytest.mark.parametrize("edit,needle", [("sr=abc", "column 'sr'"), ("drop=sr", "missing"), ("sr=2", "column 'sr'")])
def test_a_bad_results_table_is_one_line_exit_2_for_report_and_resume(compare_folder, tmp_path, capsys, h,
                                                                      edit, needle):
    import csv

    c = _copy_compare(compare_folder, tmp_path / "c")
    rows = list(csv.DictReader(open(c / "results.csv")))
    key, value = edit.split("=")
    fields = [f for f in rows[0] if not (key == "drop" and f == value)]
    if key != "drop":
        rows[0][key] = value
    with open(c / "results.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    _one_line(capsys, 2, ["report", str(c), "--no-gifs"], needle)
    manifest = json.loads((c / ".exrap-run.json").read_text())
    _one_line(capsys, 2, ["compare", manifest["scenario"], "--agents", "exrap,random", "--schedules", "high",
                          "--seeds", "1", "--no-gifs", "--quiet", "--resume", "--out", str(c)], needle)


def test_seeds_of_digits_other_than_ascii_are_refused(h, tmp_path, capsys):
    for cmd in (["run", str(h)], ["compare", str(h), "--agents", "random"]):
        _one_line(capsys, 2, [*cmd, "--seeds", "²", "--out", str(tmp_path / "o")], "--seeds")
    assert not (tmp_path / "o").exists()


def test_lm_timeout_must_be_a_number_and_an_answer_must_be_text(monkeypatch, tmp_path):
    from exrap_drive.errors import GroundingError, InputError
    from exrap_drive.reasoners.openai import OpenAIBackend

    for bad in ("nan", "inf", "-1", "0", "x"):
        monkeypatch.setenv("EXRAP_DRIVE_LM_TIMEOUT_S", bad)
        with pytest.raises(InputError, match="EXRAP_DRIVE_LM_TIMEOUT_S"):
            OpenAIBackend("m", "http://127.0.0.1:9")
    from exrap_drive.core.retrieval import LexicalEncoder
    from exrap_drive.envs.home import home_vocabulary
    from exrap_drive.reasoners.cache import CallCache
    from exrap_drive.reasoners.lm import LMReasoner

    class Numbers:
        backend, model = "fake", "fake"

        def generate(self, prompt, n):
            return 5, 3

    vocab = home_vocabulary()
    r = LMReasoner(Numbers(), vocab, CallCache(tmp_path / "c.sqlite"), LexicalEncoder(list(vocab.entities)),
                   interpreter="lm")
    with pytest.raises(GroundingError, match="not text"):
        r.interpret(["If the tv is off, turn it on."])


# -- 8, 9: a refused folder is left as it was; a finished run leaves no lock ----------------------
def test_a_refusal_leaves_the_folder_as_it_was_and_a_run_leaves_no_lock(h, tmp_path, capsys):
    m = tmp_path / "m"
    m.mkdir()
    (m / "notes.txt").write_text("x")
    _one_line(capsys, 2, ["run", str(h), "--seed", "0", "--out", str(m), "--quiet"], "not empty")
    assert sorted(p.name for p in m.iterdir()) == ["notes.txt"]
    out = tmp_path / "fresh"
    assert main(["run", str(h), "--seed", "0", "--out", str(out), "--quiet"]) == 0
    assert not (out / ".exrap-lock").exists() and (out / ".exrap-run.json").is_file()
    _one_line(capsys, 2, ["run", str(h), "--seed", "0", "--out", str(out), "--resume", "--force"], "exclude")


# -- 10: a full disk during report: exit 1, the file named, nothing half-written ------------------
def test_a_full_disk_during_report_names_the_file_and_leaves_nothing_half_written(compare_folder, tmp_path):
    c = _copy_compare(compare_folder, tmp_path / "c")
    before = (c / "report.html").read_bytes()

    def small():
        resource.setrlimit(resource.RLIMIT_FSIZE, (2000, 2000))

    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "report", str(c), "--no-gifs"], capture_output=True,
                       text=True, preexec_fn=small, timeout=300)
    assert r.returncode == 1, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    assert "cannot write" in line and ("report.html" in line or ".png" in line or "table.md" in line), r.stderr
    assert "Traceback" not in r.stderr
    assert not [p for p in c.rglob("*") if ".exrap-tmp" in p.name or p.name.endswith(".tmp")]
    assert (c / "report.html").read_bytes() == before  # the old page is whole


# -- 12: the gymnasium environments check their inputs as the CLI does ----------------------------
def test_the_gym_environments_check_their_inputs():
    import gymnasium as gym

    import exrap_drive  # noqa: F401 (registers)
    from exrap_drive.errors import InputError

    env = gym.make("exrap/Home-v0", steps=5)
    env.reset(seed=0)
    for action in (-1, 1.7, True, "1", 10_000):
        with pytest.raises(InputError, match="action"):
            env.step(action)
    for kw, needle in ((dict(scale=0), "scale"), (dict(scale=2.5), "scale"), (dict(steps=0), "steps"),
                       (dict(schedule="x"), "schedule")):
        with pytest.raises(InputError, match=needle):
            gym.make("exrap/Home-v0", **kw)
    with pytest.raises(InputError, match="traffic_period"):
        gym.make("exrap/SumoDelivery-v0", traffic_period=1e-3)


# -- 13: an input that is not a regular file is refused, never read (a FIFO would hang) -----------
def test_a_fifo_as_a_network_or_route_file_is_refused_at_once(tmp_path):
    grid = ROOT / "networks" / "grid4x4"
    folder = tmp_path / "net"
    shutil.copytree(grid, folder)
    (folder / "grid4x4.net.xml").unlink()
    os.mkfifo(folder / "grid4x4.net.xml")
    sc = tmp_path / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{folder}"\nscale = 2\nsteps = 2\nretriever = "lexical"\n')
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "0", "--out",
                        str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "not a regular file" in r.stderr and time.monotonic() - t0 < 60
    os.mkfifo(tmp_path / "cars.rou.xml")
    sc.write_text(f'env = "drive"\nnetwork = "{grid}"\nscale = 2\nsteps = 2\nretriever = "lexical"\n'
                  '[traffic]\nroutes = ["cars.rou.xml"]\n')
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "0", "--out",
                        str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "not a regular file" in r.stderr and not (tmp_path / "o").exists()


# -- also: keys a world does not read; an output path that cannot be written ----------------------
def test_a_household_scenario_with_drive_keys_is_refused(tmp_path, capsys):
    for extra in ('network = "../networks/grid4x4"\n', "[traffic]\nperiod = 2.0\n"):
        sc = tmp_path / "h.toml"
        sc.write_text(HOME + extra)
        _one_line(capsys, 2, ["run", str(sc), "--seed", "0", "--out", str(tmp_path / "o")], "is for drive scenarios")


def test_render_to_a_path_that_cannot_be_written_is_one_line(compare_folder, capsys):
    log = next((compare_folder / "logs").glob("*.mcap"))
    _one_line(capsys, 1, ["logs", "render", str(log), "-o", "/proc/r.gif", "--max-frames", "1"], "cannot write")
