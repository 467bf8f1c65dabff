"""compare's fleet axis without running episodes: labels, cells, paired differences, the table."""

from __future__ import annotations

from exrap_drive.experiments.plan import fleet_of, log_name, plan_jobs
from exrap_drive.experiments.results import summarize
from exrap_drive.experiments.tables import paired_differences, render_fleet_table


def test_a_fleet_axis_labels_every_row_with_its_size(tmp_path):
    jobs = plan_jobs("s.toml", ["exrap", "oracle"], ["high"], [5], [0, 1], tmp_path, ["embedded"],
                     fleets=[1, 3])
    assert [j.label for j in jobs[:4]] == ["exrap×1", "exrap×1", "oracle×1", "oracle×1"]
    assert {j.fleet for j in jobs} == {1, 3} and len(jobs) == 8
    assert log_name(jobs[-1]) == "oracle_3-high-scale5-seed1.mcap"
    # no axis: the scenario's own fleet, labels as ever
    assert [j.label for j in plan_jobs("s.toml", ["exrap"], ["high"], [5], [0], tmp_path, ["embedded"])] == ["exrap"]


def test_fleet_of_reads_only_a_fleet_a_world_can_have():
    assert fleet_of("exrap×3") == ("exrap", 3)
    assert fleet_of("saycan@openai:m×8") == ("saycan@openai:m", 8)
    for label in ("exrap", "exrap×0", "exrap×9", "exrap×123456789", "×3", "exrap×٣"):
        assert fleet_of(label)[1] is None, label


def _row(agent, seed, sr, lat):
    return {"agent": agent, "schedule": "high", "scale": "5", "seed": str(seed), "status": "ok", "sr": str(sr),
            "ps": "4.0", "ps_censored": "5.0", "ps_sim_s": "", "instances": "10", "completed": str(int(10 * sr)),
            "find_latency_censored": str(lat), "idle_share": "0.25"}


def test_fleet_cells_pair_with_exrap_of_the_same_size():
    rows = [_row("exrap×1", s, 0.3, 6.0) for s in (0, 1)] + [_row("exrap×3", s, 0.6, 2.0) for s in (0, 1)] \
        + [_row("exrap-independent×3", 0, 0.5, 3.0), _row("exrap-independent×3", 1, 0.4, 3.0)]
    summary = summarize(rows, ["exrap×1", "exrap×3", "exrap-independent×3"], ["high"], [5])
    ind = next(c for c in summary["cells"] if c["agent"] == "exrap-independent×3")
    # exrap×3 - independent×3 per seed: 0.6 - 0.5, 0.6 - 0.4 -> mean 0.15 (not against exrap×1)
    assert abs(ind["sr_diff_vs_exrap"] - (-0.15)) < 1e-12
    assert ind["fleet"] == 3 and ind["base_agent"] == "exrap-independent"
    assert [d for d in paired_differences(summary) if "exrap×3 - exrap-independent×3" in d]
    one = next(c for c in summary["cells"] if c["agent"] == "exrap×1")
    assert one["find_latency_censored_mean"] == 6.0 and one["idle_share_mean"] == 0.25
    table = render_fleet_table({**summary, "fleets": [1, 3]}, 5)
    lines = [x for x in table.splitlines() if x.startswith("| exrap")]
    assert lines[0].startswith("| exrap | 1 | 30.0%") and "| 6.00 [6.00, 6.00] | 25.0% |" in lines[0]
    assert lines[2].startswith("| exrap-independent | 3 | 45.0%")


def test_older_tables_without_fleet_columns_still_summarize():
    rows = [{k: v for k, v in _row("exrap", s, 0.5, 1.0).items() if k not in ("find_latency_censored", "idle_share")}
            for s in (0, 1)]
    cell = summarize(rows, ["exrap"], ["high"], [5])["cells"][0]
    assert "find_latency_censored_mean" not in cell and "fleet" not in cell
