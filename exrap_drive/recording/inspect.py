"""`exrap-drive logs ...`: look into what an agent did and why (in the spirit of the mcap CLI)."""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from exrap_drive.envs.tasks import metrics_from_events
from exrap_drive.errors import InputError, RecordingError
from exrap_drive.recording import topics
from exrap_drive.recording.reader import EpisodeLog, LoggedMessage, read_log

EXIT_DROPPED = 3


def _summary(path: Path):
    """The indexed summary of a finished file, or None for a file cut short."""
    from mcap.reader import make_reader

    try:
        with open(path, "rb") as fh:
            reader = make_reader(fh)
            summary = reader.get_summary()
            if summary is None:
                return None
            meta = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
            return summary, meta
    except Exception:  # noqa: BLE001 (a cut file reads garbage as its footer)
        return None


def _need(path: str | Path) -> Path:
    p = Path(path)
    if not p.is_file():
        raise InputError(f"log {p} not found")
    return p


def info(path: str | Path, out=sys.stdout) -> int:
    path = _need(path)
    got = _summary(path)
    if got is not None:
        summary, meta = got
        st = summary.statistics
        counts = {summary.channels[cid].topic: n for cid, n in st.channel_message_counts.items()}
        schemas = {summary.channels[cid].topic: summary.schemas[summary.channels[cid].schema_id].name
                   for cid in summary.channels}
        start, end, complete = st.message_start_time, st.message_end_time, True
    else:
        log = read_log(path)
        meta, complete = log.metadata, False
        counts = Counter(m.topic for m in log.messages)
        schemas = {m.topic: m.schema for m in log.messages}
        times = [m.log_time for m in log.messages] or [0]
        start, end = min(times), max(times)
        print(f"warning: {path} is unfinished (no summary/footer); figures below come from a full"
              " read of what was flushed. 'exrap-drive logs recover' makes it whole.", file=out)
    ep = meta.get("episode", {})
    print(f"file: {path}", file=out)
    print(f"complete: {'yes' if complete else 'no'}", file=out)
    print(f"simulated time: {start / 1e9:.1f} s .. {end / 1e9:.1f} s ({(end - start) / 1e9:.1f} s)", file=out)
    print("episode: " + ", ".join(f"{k}={ep[k]}" for k in ("env", "profile", "agent", "reasoner", "schedule",
                                                           "seed", "steps", "scale", "version") if ep.get(k)),
          file=out)
    for i, text in enumerate(json.loads(ep.get("instructions", "[]"))):
        print(f"  instruction {i}: {text}", file=out)
    if "outcome" in meta:
        o = {k: json.loads(v) if k != "steps_done" else v for k, v in meta["outcome"].items()}
        print(f"outcome: SR {o.get('sr')} ({o.get('completed')}/{o.get('instances')}), PS {o.get('ps')}, "
              f"PS* {o.get('ps_censored')}, steps done {o.get('steps_done')}", file=out)
    else:
        print("outcome: none recorded (the run did not finish)", file=out)
    print("channels:", file=out)
    for topic in sorted(counts):
        print(f"  {topic:<22} {counts[topic]:>7} msgs  {schemas.get(topic, '')}", file=out)
    return 0


def _messages(path: Path, topic_set: set[str] | None, start_ns: int | None, end_ns: int | None):
    got = _summary(path)
    if got is not None:
        from mcap.reader import make_reader

        with open(path, "rb") as fh:
            reader = make_reader(fh)
            for schema, channel, msg in reader.iter_messages(topics=sorted(topic_set) if topic_set else None,
                                                              start_time=start_ns, end_time=end_ns,
                                                              log_time_order=True):
                yield LoggedMessage(channel.topic, schema.name if schema else "", msg.log_time, msg.data)
        return
    for m in read_log(path).messages:
        if topic_set and m.topic not in topic_set:
            continue
        if start_ns is not None and m.log_time < start_ns or end_ns is not None and m.log_time >= end_ns:
            continue
        yield m


def cat(path, topic_list: str | None = None, start: float | None = None, end: float | None = None,
        fmt: str = "text", out=sys.stdout) -> int:
    path = _need(path)
    if fmt not in ("text", "ndjson"):
        raise InputError(f"--format must be text or ndjson, got {fmt!r}")
    chosen = {t.strip() for t in topic_list.split(",") if t.strip()} if topic_list else None
    if chosen:
        unknown = sorted(chosen - set(topics.SCHEMAS))
        if unknown:
            raise InputError(f"unknown topic(s) {unknown}; accepted: {', '.join(sorted(topics.SCHEMAS))}")
    s_ns = None if start is None else int(start * 1e9)
    e_ns = None if end is None else int(end * 1e9)
    for m in _messages(path, chosen, s_ns, e_ns):
        if fmt == "ndjson":
            out.write(json.dumps({"topic": m.topic, "log_time": m.log_time, "data": m.json()}, sort_keys=True) + "\n")
        else:
            out.write(f"{m.log_time / 1e9:10.3f} {m.topic:<18} {m.data.decode()}\n")
    return 0


def _events(log_msgs) -> list[dict]:
    return [m.json() for m in log_msgs if m.topic == topics.TASK_EVENTS]


def events(path, out=sys.stdout) -> int:
    path = _need(path)
    evs = [(m.log_time, m.json()) for m in _messages(path, {topics.TASK_EVENTS}, None, None)]
    for ns, e in evs:
        what = {"onset": "condition true in the world", "detection": "agent believes it",
                "completion": "completed", "lapse": "lapsed"}[e["kind"]]
        extra = f" after {e['pending']} steps" if "pending" in e else ""
        print(f"step {e['t']:>4}  {ns / 1e9:8.1f} s  {e['kind']:<10} task {e['task']}: {what}{extra}"
              f" - {e.get('instruction', '')}", file=out)
    return 0


def episode_metrics(path: Path) -> dict[str, Any]:
    log = read_log(path)
    ep = log.metadata.get("episode", {})
    steps = int(ep.get("steps", 0))
    done = log.metadata.get("outcome", {}).get("steps_done")
    end_t = int(done) if done is not None else max((m.json()["t"] for m in log.messages
                                                    if m.topic == topics.SKILL), default=0)
    m = metrics_from_events(_events(log.messages), min(end_t, steps) if steps else end_t)
    reasoner = ep.get("reasoner", "embedded")
    return {"file": str(path), "seed": int(ep.get("seed", -1)), "agent": ep.get("agent", "?"),
            "reasoner": reasoner, "schedule": ep.get("schedule", "?"), "scale": int(ep.get("scale", 0) or 0),
            **m}


def _pct(x) -> str:
    return "n/a" if x is None else f"{100 * x:.1f}%"


def _f2(x) -> str:
    return "n/a" if x is None else f"{x:.2f}"


def aggregate(rows: list[dict]) -> list[dict]:
    """Per agent (and reasoner), schedule and scale: episodes, mean and 95% interval of SR (as
    in compare), PS and PS*."""
    from exrap_drive.experiments.stats import interval95, sr_interval95

    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        label = r["agent"] if r.get("reasoner", "embedded") == "embedded" else f"{r['agent']}@{r['reasoner']}"
        groups.setdefault((label, r["schedule"], r["scale"]), []).append(r)
    out = []
    for (agent, schedule, scale), eps in groups.items():
        g = {"agent": agent, "schedule": schedule, "scale": scale, "episodes": len(eps),
             "seeds": sorted(e["seed"] for e in eps),
             "instances": sum(e["instances"] for e in eps), "completed": sum(e["completed"] for e in eps)}
        m, _h, lo, hi = sr_interval95([e["sr"] for e in eps], [e["completed"] for e in eps],
                                      [e["instances"] for e in eps])
        g.update(sr_mean=m, sr_ci95_lo=lo, sr_ci95_hi=hi)
        for k in ("ps", "ps_censored"):
            m, _h, lo, hi = interval95([e[k] for e in eps], lo=0.0)
            g.update({f"{k}_mean": m, f"{k}_ci95_lo": lo, f"{k}_ci95_hi": hi})
        out.append(g)
    return out


def _iv(m, lo, hi, pct=False) -> str:
    f = _pct if pct else _f2
    if m is None:
        return "n/a"
    if lo is None:
        return f(m)
    return f"{f(m)} [{100 * lo:.1f}, {100 * hi:.1f}]" if pct else f"{f(m)} [{lo:.2f}, {hi:.2f}]"


def metrics(target, as_json: bool = False, out=sys.stdout) -> int:
    """SR, PS and PS* from the task events of a file, or of every .mcap under a folder
    (recursively: a run's folder or a compare's), with the aggregate per agent and schedule."""
    target = Path(target)
    if target.is_dir():
        files = sorted(target.rglob("*.mcap"))
        if not files:
            raise InputError(f"no .mcap files in {target} or its subfolders")
    else:
        files = [_need(target)]
    rows = [episode_metrics(f) for f in files]
    if as_json:
        out.write(json.dumps(rows[0] if len(rows) == 1 and not target.is_dir() else rows, indent=2,
                             sort_keys=True) + "\n")
        return 0
    base = target if target.is_dir() else target.parent
    for r in rows:
        name = Path(r["file"]).relative_to(base).as_posix() if Path(r["file"]).is_relative_to(base) else r["file"]
        print(f"{name}: {r['agent']} {r['schedule']} scale {r['scale']} seed {r['seed']}: "
              f"SR {_pct(r['sr'])} ({r['completed']}/{r['instances']})  PS {_f2(r['ps'])}  "
              f"PS* {_f2(r['ps_censored'])}", file=out)
    if target.is_dir():
        groups = aggregate(rows)
        table = [("agent", "schedule", "scale", "episodes", "SR", "PS", "PS*")]
        for g in groups:
            table.append((g["agent"], g["schedule"], str(g["scale"]), str(g["episodes"]),
                          _iv(g["sr_mean"], g["sr_ci95_lo"], g["sr_ci95_hi"], True) + f" ({g['completed']}/{g['instances']})",
                          _iv(g["ps_mean"], g["ps_ci95_lo"], g["ps_ci95_hi"]),
                          _iv(g["ps_censored_mean"], g["ps_censored_ci95_lo"], g["ps_censored_ci95_hi"])))
        widths = [max(len(row[i]) for row in table) for i in range(len(table[0]))]
        print(f"\nper agent, schedule and scale: mean [95% interval] over episodes (seeds); "
              f"{len(rows)} episodes in {len(groups)} group(s)", file=out)
        for row in table:
            print("  " + "  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip(), file=out)
    return 0


def recover(src, dst, out=sys.stdout) -> int:
    """Rewrite what a cut file holds into a valid, indexed MCAP. Exit 3 if a tail was dropped."""
    from mcap.writer import CompressionType, Writer

    src = _need(src)
    log: EpisodeLog = read_log(src)
    dst = Path(dst)
    tmp = dst.with_suffix(dst.suffix + ".tmp")
    with open(tmp, "wb") as fh:
        w = Writer(fh, compression=CompressionType.ZSTD)
        w.start(profile="", library="exrap-drive recover")
        schema_ids: dict[str, int] = {}
        chans: dict[str, int] = {}
        for m in log.messages:
            if m.topic not in chans:
                name, schema = topics.SCHEMAS.get(m.topic, (m.schema, {}))
                if name not in schema_ids:
                    schema_ids[name] = w.register_schema(name, "jsonschema", json.dumps(schema).encode())
                chans[m.topic] = w.register_channel(m.topic, "json", schema_ids[name])
            w.add_message(chans[m.topic], log_time=m.log_time, data=m.data, publish_time=m.log_time)
        for name, data in log.metadata.items():
            w.add_metadata(name, data)
        for name, data in log.attachments.items():
            w.add_attachment(log_time=0, create_time=0, name=name, media_type="application/json", data=data)
        w.finish()
    tmp.replace(dst)
    steps = {m.json().get("t") for m in log.messages if m.topic == topics.SKILL}
    print(f"recovered {len(log.messages)} messages ({len(steps)} steps) into {dst}", file=out)
    if not log.complete:
        print("the input was cut short: its unfinished tail was dropped", file=out)
        return EXIT_DROPPED
    return 0


def doctor(path, sample: int = 20, out=sys.stdout) -> int:
    import jsonschema

    path = _need(path)
    problems = []
    got = _summary(path)
    if got is None:
        problems.append("no readable summary/footer: the file is unfinished (use 'logs recover')")
    log = read_log(path)
    last: dict[str, int] = {}
    checked: Counter[str] = Counter()
    for m in log.messages:
        if m.log_time < last.get(m.topic, -1):
            problems.append(f"{m.topic}: log_time goes back at {m.log_time} ns")
        last[m.topic] = m.log_time
        if m.topic in topics.SCHEMAS and checked[m.topic] < sample:
            checked[m.topic] += 1
            try:
                jsonschema.validate(m.json(), topics.SCHEMAS[m.topic][1])
            except (jsonschema.ValidationError, ValueError) as exc:
                problems.append(f"{m.topic}: message at {m.log_time} ns fails its schema: {str(exc)[:200]}")
        elif m.topic not in topics.SCHEMAS:
            problems.append(f"unknown topic {m.topic}")
    for k in ("episode",):
        if k not in log.metadata:
            problems.append(f"no '{k}' metadata record")
    if "scenario.json" not in log.attachments:
        problems.append("no scenario.json attachment")
    print(f"{path}: {len(log.messages)} messages on {len(last)} topics; schemas checked on "
          f"{sum(checked.values())} messages", file=out)
    for p in dict.fromkeys(problems):
        print(f"  problem: {p}", file=out)
    print("  ok" if not problems else f"  {len(set(problems))} problem(s)", file=out)
    return 0 if not problems else 1


def diff(a, b, out=sys.stdout) -> int:
    """The first message where two episodes differ (wall-clock topics left out). 0: identical."""
    la, lb = read_log(_need(a)), read_log(_need(b))
    ma = [m for m in la.messages if m.topic not in topics.WALL_CLOCK_TOPICS]
    mb = [m for m in lb.messages if m.topic not in topics.WALL_CLOCK_TOPICS]
    for i, (x, y) in enumerate(zip(ma, mb)):
        if (x.topic, x.log_time, x.data) != (y.topic, y.log_time, y.data):
            print(f"first difference at message {i}: {x.topic} @ {x.log_time / 1e9:.3f} s vs "
                  f"{y.topic} @ {y.log_time / 1e9:.3f} s", file=out)
            if x.topic == y.topic:
                dx, dy = x.json(), y.json()
                keys = sorted(k for k in set(dx) | set(dy) if dx.get(k) != dy.get(k))
                for k in keys[:10]:
                    print(f"  {k}: {json.dumps(dx.get(k))[:200]}  !=  {json.dumps(dy.get(k))[:200]}", file=out)
            return 1
    if len(ma) != len(mb):
        print(f"one episode is longer: {len(ma)} vs {len(mb)} messages (identical up to the shorter)", file=out)
        return 1
    print(f"identical: {len(ma)} messages (wall-clock topics {sorted(topics.WALL_CLOCK_TOPICS)} left out)", file=out)
    return 0


__all__ = ["cat", "diff", "doctor", "events", "info", "metrics", "recover", "RecordingError"]
