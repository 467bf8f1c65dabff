from __future__ import annotations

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


def test_only_the_oracle_reads_the_truth(lexical_scenario):
    """Hiding the truth from the world must not change any other agent's episode."""
    rc = _rc(lexical_scenario)
    before = run_episode(rc, "exrap", "medium", 2, None)

    def forbidden():
        raise AssertionError("a non-oracle agent read the true state")

    rc.env.truth = forbidden
    after = run_episode(rc, "exrap", "medium", 2, None)
    assert before["sr"] == after["sr"] and before["ps_censored"] == after["ps_censored"]
    rc_o = _rc(lexical_scenario, "oracle")
    rc_o.env.truth = forbidden
    with pytest.raises(AssertionError):
        run_episode(rc_o, "oracle", "medium", 2, None)


def test_oracle_beats_random(lexical_scenario):
    rc = _rc(lexical_scenario, "oracle")
    o = [run_episode(rc, "oracle", "medium", s, None)["sr"] for s in range(3)]
    r = [run_episode(rc, "random", "medium", s, None)["sr"] for s in range(3)]
    assert sum(x or 0 for x in o) > sum(x or 0 for x in r) + 1.0
