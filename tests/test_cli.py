"""The commands, run as a user runs them."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from exrap_drive.cli import main

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=600)


def test_help_starts_fast():
    r = _run("--help")
    assert r.returncode == 0 and "run" in r.stdout and "demos" in r.stdout


def test_help_lists_defaults_agents_and_every_exit_code():
    from exrap_drive.agents import REGISTRY

    top = _run("--help").stdout
    for code in ("0 ", "1 ", "2 ", "3 ", "130 "):
        assert f"\n  {code}" in top, code
    comp = _run("compare", "--help").stdout
    flat = " ".join(comp.split())
    assert "(default: low,medium,high)" in flat and "(default: 10)" in flat and "(default: local)" in flat
    assert "--out OUT output folder" in flat and "--no-gifs" in flat
    run = _run("run", "--help").stdout
    for text in (comp, run):
        assert all(f"\n  {a} " in text for a in REGISTRY), "every agent is listed"
        assert "130" in text
    assert "grammar" not in run  # the older names of --lm-interpreter are accepted, not shown
    interpret = _run("interpret", "--help").stdout
    assert "exit codes:" in interpret and "\n  2 " in interpret
    render = _run("logs", "render", "--help").stdout
    cat = _run("logs", "cat", "--help").stdout
    assert "exclusive" in " ".join(render.split()) and "exclusive" in " ".join(cat.split())


def test_run_writes_summary_and_one_mcap_per_episode(lexical_scenario, tmp_path):
    out = tmp_path / "out"
    r = _run("run", str(lexical_scenario), "--seeds", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "seed 0:" in r.stdout and "seed 1:" in r.stdout and "SR" in r.stdout
    first = r.stdout.splitlines()[0]
    assert first.startswith("legend: SR = ") and "PS = " in first and "PS* = " in first
    s = json.loads((out / "summary.json").read_text())
    for key in ("env", "agent", "reasoner", "schedule", "scale", "seeds", "sr_mean", "sr_ci95",
                "sr_ci95_lo", "sr_ci95_hi", "ps_mean", "ps_ci95", "episodes"):
        assert key in s
    assert 0.0 <= s["sr_ci95_lo"] <= s["sr_mean"] <= s["sr_ci95_hi"] <= 1.0
    last = r.stdout.splitlines()[-1]
    assert f"SR {100 * s['sr_mean']:.1f}% [{100 * s['sr_ci95_lo']:.1f}, {100 * s['sr_ci95_hi']:.1f}]" in last
    assert s["agent"] == "exrap" and s["reasoner"] == "embedded" and s["seeds"] == [0, 1]
    for ep in s["episodes"]:
        assert set(("seed", "sr", "ps", "ps_censored", "instances", "completed", "steps", "mcap")) <= set(ep)
        assert Path(ep["mcap"]).is_file() and ep["steps"] == 30


def test_default_output_goes_under_logs_beside_scenarios(lexical_scenario):
    assert main(["run", str(lexical_scenario), "--seed", "1", "--steps", "5", "--agent", "random",
                 "--quiet"]) == 0
    # The name tells runs apart that differ from the scenario's own in steps, seeds or reasoner.
    logs = lexical_scenario.parent.parent / "logs" / "tiny-random-medium-steps5-seed1"
    assert (logs / "summary.json").is_file() and (logs / "random-medium-seed1.mcap").is_file()


@pytest.mark.parametrize("args,needle", [
    (["--agent", "nobody"], "unknown agent 'nobody'"),
    (["--schedule", "weekly"], "unknown schedule 'weekly'"),
    (["--steps", "0"], "--steps"),
])
def test_bad_flags_exit_2_and_write_nothing(lexical_scenario, tmp_path, args, needle):
    out = tmp_path / "never"
    r = _run("run", str(lexical_scenario), "--out", str(out), *args)
    assert r.returncode == 2 and needle in r.stderr
    assert not out.exists()


def test_bad_scenarios_exit_2_naming_the_culprit(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('env = "home"\nscale = [\n')
    r = _run("run", str(bad), "--out", str(tmp_path / "o1"))
    assert r.returncode == 2 and "bad.toml" in r.stderr and "malformed TOML" in r.stderr
    r = _run("run", str(tmp_path / "missing.toml"), "--out", str(tmp_path / "o2"))
    assert r.returncode == 2 and "missing.toml" in r.stderr and "not found" in r.stderr
    bad.write_text('env = "home"\nscale = 2\ninstructions = ["If the radio is off, turn it on.",'
                   ' "If the unicorn sings, dance."]\nretriever = "lexical"\n')
    r = _run("run", str(bad), "--out", str(tmp_path / "o3"))
    assert r.returncode == 2 and "If the unicorn sings, dance." in r.stderr
    bad.write_text('env = "home"\nscale = "five"\n')
    r = _run("run", str(bad), "--out", str(tmp_path / "o4"))
    assert r.returncode == 2 and "'scale'" in r.stderr
    assert not any((tmp_path / f"o{i}").exists() for i in range(1, 5))


def test_demos_command_is_deterministic(tmp_path):
    out = tmp_path / "demos.jsonl.gz"
    assert main(["demos", "--env", "home", "--out", str(out), "--quiet"]) == 0
    packaged = ROOT / "exrap_drive" / "data" / "demos" / "home-virtualhome.jsonl.gz"
    assert out.read_bytes() == packaged.read_bytes()


def _payloads(path):
    from exrap_drive.recording import topics
    from exrap_drive.recording.reader import read_messages

    return [(m.topic, m.log_time, m.data) for m in read_messages(path)
            if m.topic not in topics.WALL_CLOCK_TOPICS]


def test_determinism_across_processes(lexical_scenario, tmp_path):
    """Same scenario, agent and seed in two processes with different hash seeds: same bytes."""
    import os

    outs = []
    for h in ("1", "2"):
        out = tmp_path / f"h{h}"
        r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(lexical_scenario),
                            "--seed", "5", "--out", str(out), "--quiet"], capture_output=True, text=True,
                           cwd=ROOT, env={**os.environ, "PYTHONHASHSEED": h}, timeout=600)
        assert r.returncode == 0, r.stderr
        outs.append(_payloads(out / "exrap-medium-seed5.mcap"))
    assert len(outs[0]) > 50 and outs[0] == outs[1]


def test_network_regeneration_is_deterministic(tmp_path):
    from exrap_drive.envs.sumo.netgen import main as netgen

    netgen(["--out", str(tmp_path)])
    for name in ("grid5x5", "grid4x4", "irregular"):
        for f in (f"{name}.net.xml", "buildings.add.xml"):
            assert (tmp_path / name / f).read_bytes() == (ROOT / "networks" / name / f).read_bytes(), f


def test_readme_main_job_shortened(tmp_path):
    """The quick start's main job (drive, ExRAP, MiniLM retriever), cut to 8 skills."""
    out = tmp_path / "main"
    r = _run("run", "scenarios/drive.toml", "--seed", "0", "--steps", "8", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "Loading weights" not in r.stderr + r.stdout  # the encoder loads silently
    s = json.loads((out / "summary.json").read_text())
    assert s["env"] == "drive" and s["agent"] == "exrap" and len(s["episodes"]) == 1
    assert Path(s["episodes"][0]["mcap"]).is_file()


def test_drive_demos_regenerate_byte_for_byte(tmp_path):
    out = tmp_path / "drive.jsonl.gz"
    assert main(["demos", "--env", "drive", "--out", str(out), "--quiet"]) == 0
    assert out.read_bytes() == (ROOT / "exrap_drive" / "data" / "demos" / "drive.jsonl.gz").read_bytes()


def test_bad_lm_spec_exits_2(lexical_scenario, tmp_path):
    r = _run("run", str(lexical_scenario), "--lm", "gpt-9000", "--out", str(tmp_path / "o"))
    assert r.returncode == 2 and "gpt-9000" in r.stderr and not (tmp_path / "o").exists()


def test_run_takes_a_seed_list_or_range(lexical_scenario, tmp_path):
    r = _run("run", str(lexical_scenario), "--seeds", "3,5", "--steps", "3", "--out", str(tmp_path / "a"), "--quiet")
    assert r.returncode == 0, r.stderr
    assert "over 2 seeds (mean [95% interval over seeds])" in r.stdout
    one = _run("run", str(lexical_scenario), "--seed", "4", "--steps", "3", "--out", str(tmp_path / "o"), "--quiet")
    assert "over seeds" not in one.stdout and "1 seed (SR [95% Wilson interval over its task instances]" in one.stdout
    assert json.loads((tmp_path / "a" / "summary.json").read_text())["seeds"] == [3, 5]
    r = _run("run", str(lexical_scenario), "--seeds", "7-8", "--steps", "3", "--out", str(tmp_path / "b"), "--quiet")
    assert r.returncode == 0 and sorted(p.name for p in (tmp_path / "b").glob("*.mcap")) == \
        ["exrap-medium-seed7.mcap", "exrap-medium-seed8.mcap"]
    r = _run("run", str(lexical_scenario), "--seeds", "8-7", "--out", str(tmp_path / "c"))
    assert r.returncode == 2 and "--seeds" in r.stderr and not (tmp_path / "c").exists()


@pytest.mark.slow
def test_interpret_prints_one_json_object_and_exits_2_on_a_refusal(lexical_scenario):
    r = _run("interpret", str(lexical_scenario), "--json", "--instruction", "Don't ever turn the TV on.",
             "--instruction", "If the TV is on, ignore it.", "--instruction", "Put the mugs in the sink.")
    assert r.returncode == 2, r.stderr
    data = json.loads(r.stdout)  # exactly one object: anything else on stdout would not parse
    assert list(data) == ["instructions"]
    ok, refused, loc = data["instructions"]
    assert ok == {"instruction": "Don't ever turn the TV on.",
                  "tasks": [{"condition": "tv is on", "goal": "tv is off"}]}
    assert set(refused) == {"instruction", "error"} and "did you mean" in refused["error"]
    assert loc["tasks"] == [{"condition": "mug not inside sink", "goal": "mug inside sink"}]


def test_interpret_reads_the_scenarios_own_instructions(lexical_scenario):
    r = _run("interpret", str(lexical_scenario), "--json")
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)["instructions"]
    pinned = json.loads((ROOT / "tests" / "core" / "data" / "pinned_interpretations.json").read_text())
    assert rows == pinned["virtualhome"]
    plain = _run("interpret", str(lexical_scenario))
    assert plain.returncode == 0 and "task: when tv is off: tv is on" in plain.stdout
    assert "19 of 19 instruction(s) understood" in plain.stdout


def test_interpret_refuses_two_instructions_that_contradict_naming_both(lexical_scenario):
    a, b = "When the TV is on, turn the radio on.", "Whenever the telly is on, switch the radio off."
    r = _run("interpret", str(lexical_scenario), "--json", "--instruction", a, "--instruction", b,
             "--instruction", "Put the mugs in the sink.")
    assert r.returncode == 2, r.stderr
    first, second, fine = json.loads(r.stdout)["instructions"]
    assert b in first["error"] and a in second["error"] and "contradicts" in first["error"]
    assert fine["tasks"] == [{"condition": "mug not inside sink", "goal": "mug inside sink"}]


def test_run_refuses_a_scenario_whose_instructions_all_active_contradict(tmp_path):
    sc = tmp_path / "scenarios" / "clash.toml"
    sc.parent.mkdir()
    sc.write_text('env = "home"\nprofile = "virtualhome"\nscale = 2\nsteps = 3\nseeds = 1\nretriever = "lexical"\n'
                  'instructions = ["When the TV is on, turn the radio on.", "If the TV is on, switch the radio off."]\n')
    r = _run("run", str(sc), "--agent", "random", "--out", str(tmp_path / "o"))
    assert r.returncode == 2 and "contradicts" in r.stderr and "clash.toml" in r.stderr, r.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.slow
def test_interpret_uses_the_scenarios_network(tmp_path):
    sc = tmp_path / "d.toml"
    sc.write_text(f'env = "drive"\nnetwork = "{ROOT / "networks" / "grid4x4"}"\n'
                  'instructions = ["If the blue building calls, take its goods to the green building."]\n')
    r = _run("interpret", str(sc), "--json", "--instruction", "If the purple building calls, take its goods to red.",
             "--instruction", "Whenever yellow rings, bring yellow's goods over to red.")
    assert r.returncode == 2
    purple, yellow = json.loads(r.stdout)["instructions"]
    assert "error" in purple and yellow["tasks"] == [{"condition": "yellow is calling", "goal": "goods_yellow at red"}]
    assert json.loads(_run("interpret", str(sc), "--json").stdout)["instructions"][0]["tasks"] == \
        [{"condition": "blue is calling", "goal": "goods_blue at green"}]


def test_run_prints_the_understood_tasks_once(lexical_scenario, tmp_path):
    r = _run("run", str(lexical_scenario), "--seeds", "2", "--steps", "3", "--out", str(tmp_path / "o"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("understood 19 instructions as 19 task(s)") == 1
    assert "  tv is off -> tv is on   <- If no one is watching the TV, turn it on." in r.stdout
