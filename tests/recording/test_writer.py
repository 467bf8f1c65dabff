from __future__ import annotations

import json

import jsonschema

from exrap_drive.envs.tasks import metrics_from_events
from exrap_drive.experiments.runner import prepare, run_episode
from exrap_drive.experiments.scenario import load_scenario
from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_log
from exrap_drive.recording.writer import EpisodeWriter


def test_write_then_read_back_in_memory():
    import io

    buf = io.BytesIO()
    with EpisodeWriter(buf, {"env": "home", "seed": 3}, {"steps": 2}) as w:
        w.write(topics.SKILL, 10**9, {"t": 1, "skill": "walk kitchen", "success": True, "duration_s": 1.0})
        w.end_step()
    buf.seek(0)
    log = read_log(buf)
    assert log.complete and log.metadata["episode"] == {"env": "home", "seed": "3"}
    assert json.loads(log.attachments["scenario.json"]) == {"steps": 2}
    (m,) = log.messages
    assert m.topic == topics.SKILL and m.schema == "exrap.SkillChoice" and m.log_time == 10**9


def test_episode_messages_match_their_schemas_and_metrics(lexical_scenario, tmp_path):
    rc = prepare(load_scenario(lexical_scenario), "exrap", "medium")
    result = run_episode(rc, "exrap", "medium", 0, tmp_path / "e.mcap")
    log = read_log(tmp_path / "e.mcap")
    seen = set()
    for m in log.messages:
        jsonschema.validate(m.json(), topics.SCHEMAS[m.topic][1])
        seen.add(m.topic)
    assert {topics.SKILL, topics.QUERY_EVALS, topics.TASK_EVENTS, topics.TRUTH, topics.METRICS} <= seen
    events = [m.json() for m in log.messages if m.topic == topics.TASK_EVENTS]
    again = metrics_from_events(events, result["steps"])
    assert again["sr"] == result["sr"] and again["ps"] == result["ps"]
    assert again["ps_censored"] == result["ps_censored"]
    meta = log.metadata["episode"]
    assert meta["agent"] == "exrap" and meta["reasoner"] == "embedded" and meta["seed"] == "0"
    assert json.loads(meta["instructions"]) and "version" in meta


def test_a_cut_file_gives_back_what_was_flushed(tmp_path):
    path = tmp_path / "cut.mcap"
    w = EpisodeWriter(path, {"env": "home"}, {})
    for t in range(1, 6):
        w.write(topics.MEMORY, t * 10**9, {"t": t, "current": t})
        w.end_step()
    w._fh.flush()
    data = path.read_bytes()  # never finished: no summary, no footer
    path.write_bytes(data + b"\x05garbage")
    log = read_log(path)
    assert not log.complete and [m.json()["t"] for m in log.messages] == [1, 2, 3, 4, 5]


def test_a_signal_in_the_middle_of_a_write_waits_for_the_write_to_end(tmp_path, monkeypatch):
    """A KeyboardInterrupt raised half-way through a chunk once left a torn chunk in a finished
    log. A handler's `interrupts.interrupt()` inside the writer is held until the write ends."""
    import io

    import pytest

    from exrap_drive import interrupts

    path = tmp_path / "signalled.mcap"
    w = EpisodeWriter(path, {"env": "home"}, {})
    w.write(topics.MEMORY, 10**9, {"t": 1, "current": 1})
    w.end_step()
    real_write = w._fh.write
    torn = []

    def write_with_a_signal_half_way(data):
        half = len(data) // 2
        n = real_write(data[:half])
        if not torn:
            torn.append(True)
            interrupts.interrupt()  # what the SIGTERM handler calls
        return n + real_write(data[half:])

    monkeypatch.setattr(w._fh, "write", write_with_a_signal_half_way)
    w.write(topics.MEMORY, 2 * 10**9, {"t": 2, "current": 2})
    with pytest.raises(KeyboardInterrupt):
        w.end_step()  # the chunk is written whole, then the interrupt is raised
    assert torn
    w.finish()
    log = read_log(path)
    assert log.complete and not log.damaged and [m.json()["t"] for m in log.messages] == [1, 2]
    with pytest.raises(KeyboardInterrupt):  # outside a write it is raised at once
        interrupts.interrupt()
    buf = io.BytesIO()  # and nothing is left pending for the next writer
    with EpisodeWriter(buf, {"env": "home"}, {}) as w2:
        w2.end_step()
