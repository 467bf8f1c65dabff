"""`exrap-drive logs ...`: look into what an agent did and why (in the spirit of the mcap CLI)."""

from __future__ import annotations

import io
import json
import math
import re
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from exrap_drive.envs.tasks import call_finding, episode_outcome
from exrap_drive.errors import InputError, RecordingError
from exrap_drive.recording import topics
from exrap_drive.recording.reader import EpisodeLog, LoggedMessage, intact, read_log

EXIT_DROPPED = 3


def _summary(path: Path):
    """The indexed summary of a finished file whose CRCs all match, else None (a file cut
    short, damaged, or too old to carry a data-section CRC is read whole instead)."""
    from mcap.reader import make_reader

    if intact(path) is not True:
        return None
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
    try:
        found = p.is_file()
    except OSError as exc:
        raise InputError(f"log {str(p)[:200]}: {exc.strerror or exc}") from None
    if not found:
        raise InputError(f"log {p} not found")
    return p


def warn_damage(path, log: EpisodeLog, err=None) -> None:
    """The warning info, cat, events and metrics give for a damaged or unfinished file."""
    if log.damaged:
        print(f"warning: {path} is damaged: {log.damage_text()}; figures below leave the damaged parts out"
              " ('exrap-drive logs doctor' for details)", file=err or sys.stderr)
    elif not log.complete:
        print(f"warning: {path} is unfinished (cut short): what follows covers the steps it holds"
              " ('exrap-drive logs recover' makes it whole)", file=err or sys.stderr)


def steps_done(log: EpisodeLog) -> int:
    """The last step recorded whole: the outcome's count, else (a cut file) the last step whose
    /task/metrics message, written last in a step, is in the file."""
    done = log.metadata.get("outcome", {}).get("steps_done")
    if done is not None:
        try:
            return int(done)
        except ValueError:
            pass
    ts = [m.json().get("t", 0) for m in log.messages if m.topic == topics.METRICS]
    return max(ts, default=0)


def info(path: str | Path, out=sys.stdout) -> int:
    path = _need(path)
    got = _summary(path)
    log = None
    if got is not None:
        summary, meta = got
        st = summary.statistics
        counts = {summary.channels[cid].topic: n for cid, n in st.channel_message_counts.items()}
        schemas = {summary.channels[cid].topic: summary.schemas[summary.channels[cid].schema_id].name
                   for cid in summary.channels}
        start, end, complete = st.message_start_time, st.message_end_time, True
        evs = [m.json() for m in _messages(path, {topics.TASK_EVENTS}, None, None)]
        done = meta.get("outcome", {}).get("steps_done")
        done = int(done) if done is not None and re.fullmatch(r"[0-9]{1,12}", str(done)) else None
    else:
        log = read_log(path)
        meta, complete = log.metadata, log.complete and not log.damaged
        counts = Counter(m.topic for m in log.messages)
        schemas = {m.topic: m.schema for m in log.messages}
        times = [m.log_time for m in log.messages] or [0]
        start, end = min(times), max(times)
        evs = _events(log.messages)
        done = steps_done(log)
        if log.damaged:
            warn_damage(path, log, out)
        elif not log.complete:
            print(f"warning: {path} is unfinished (no summary/footer); figures below come from a full"
                  " read of what was flushed. 'exrap-drive logs recover' makes it whole.", file=out)
    ep = meta.get("episode", {})
    print(f"file: {path}", file=out)
    print(f"complete: {'yes' if complete else 'no'}{' (damaged)' if log is not None and log.damaged else ''}",
          file=out)
    print(f"simulated time: {start / 1e9:.1f} s .. {end / 1e9:.1f} s ({(end - start) / 1e9:.1f} s)", file=out)
    print("episode: " + ", ".join(f"{k}={ep[k]}" for k in ("env", "profile", "agent", "reasoner", "schedule",
                                                           "seed", "steps", "scale", "fleet", "version") if ep.get(k)),
          file=out)
    try:
        instructions = json.loads(ep.get("instructions", "[]"))
    except ValueError:
        instructions = []
    for i, text in enumerate(instructions if isinstance(instructions, list) else []):
        print(f"  instruction {i}: {text}", file=out)
    if done is not None:
        o = _outcome(evs, done, ep)
        print(f"outcome: SR {_pct(o['sr'])} ({o['completed']}/{o['instances']}), PS {_steps(o['ps'])},"
              f" PS* {_steps(o['ps_censored'])}, steps done {done}"
              + ("" if "outcome" in meta else " (the run did not finish)"), file=out)
    else:
        print("outcome: none recorded (the run did not finish)", file=out)
    print("channels:", file=out)
    for topic in sorted(counts):
        print(f"  {topic:<22} {counts[topic]:>7} msgs  {schemas.get(topic, '')}", file=out)
    return 0


def _pct(x) -> str:
    """SR as every other command prints it: 47.4%."""
    return "n/a" if x is None else f"{100 * x:.1f}%"


def _steps(x) -> str:
    """PS in skill steps, two decimals (n/a with nothing completed)."""
    return "n/a" if x is None else f"{x:.2f}"


def _outcome(evs: list[dict], done: int, ep: dict) -> dict:
    try:
        steps = int(ep.get("steps", 0))
    except ValueError:
        steps = 0
    return episode_outcome(evs, min(done, steps) if steps else done)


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
    log = read_log(path)
    warn_damage(path, log)
    for m in log.messages:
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
    s_ns, e_ns = seconds_ns(start, "--start"), seconds_ns(end, "--end")
    for m in _messages(path, chosen, s_ns, e_ns):
        if fmt == "ndjson":
            out.write(json.dumps({"topic": m.topic, "log_time": m.log_time, "data": m.json()}, sort_keys=True) + "\n")
        else:
            out.write(f"{m.log_time / 1e9:10.3f} {m.topic:<18} {m.data.decode()}\n")
    return 0


MAX_SECONDS = 9.0e9  # what nanoseconds in a 64-bit log_time can hold


def seconds_ns(x: float | None, flag: str) -> int | None:
    """Simulated seconds from a flag, as nanoseconds; a value no log can hold is refused."""
    if x is None:
        return None
    if not math.isfinite(x) or not 0 <= x <= MAX_SECONDS:
        raise InputError(f"{flag} must be simulated seconds in 0..{MAX_SECONDS:g}, got {x}")
    return int(x * 1e9)


def _events(log_msgs) -> list[dict]:
    return [m.json() for m in log_msgs if m.topic == topics.TASK_EVENTS]


def events(path, out=sys.stdout) -> int:
    path = _need(path)
    evs = [(m.log_time, m.json()) for m in _messages(path, {topics.TASK_EVENTS}, None, None)]
    for ns, e in evs:
        what = {"onset": "condition true in the world", "detection": "agent believes it",
                "completion": "completed", "lapse": "lapsed"}[e["kind"]]
        extra = f" after {e['pending']} steps" if "pending" in e else ""
        extra += f" by vehicle {e['vehicle']}" if "vehicle" in e else ""
        print(f"step {e['t']:>4}  {ns / 1e9:8.1f} s  {e['kind']:<10} task {e['task']}: {what}{extra}"
              f" - {e.get('instruction', '')}", file=out)
    return 0


def episode_metrics(path: Path, log: EpisodeLog | None = None) -> dict[str, Any]:
    """SR, PS, PS* of a logged episode from its task events (the run's own definition)."""
    log = log or read_log(path)
    ep = log.metadata.get("episode", {})
    try:
        seed = int(ep.get("seed", -1))
    except ValueError:
        seed = -1
    try:
        scale = int(ep.get("scale", 0) or 0)
    except ValueError:
        scale = 0
    skills = [m.json() for m in log.messages if m.topic == topics.SKILL]
    evs = _events(log.messages)
    done = steps_done(log)
    try:
        fleet = max(int(ep.get("fleet", 1) or 1), 1)
    except ValueError:
        fleet = 1
    seen: dict[int, set[str]] = {}
    for m in log.messages:
        if m.topic == topics.OBSERVATION:
            o = m.json()
            seen.setdefault(int(o.get("t", 0)), set()).update(str(tr[0]) for tr in o.get("triples", ()) if tr)
    try:
        subjects = [str(t["condition"][0]) for t in json.loads(ep.get("tasks", "[]"))]
    except (ValueError, TypeError, KeyError, IndexError):
        subjects = []
    found, cens = call_finding(evs, seen, subjects, done) if subjects else ([], [])
    vehicles = [{"vehicle": k + 1,
                 "skills": sum(1 for d in skills if d.get("vehicle", 1) == k + 1 and d.get("success")),
                 "completed": sum(1 for e in evs if e["kind"] == "completion" and e.get("vehicle", 1) == k + 1
                                  and e["t"] <= done)}
                for k in range(fleet)]
    return {"file": str(path), "seed": seed, "agent": ep.get("agent", "?"),
            "fleet": fleet, "vehicles": vehicles,
            "find_latency": sum(found) / len(found) if found else None,
            "find_latency_censored": sum(cens) / len(cens) if cens else None,
            "reasoner": ep.get("reasoner", "embedded"), "schedule": ep.get("schedule", "?"), "scale": scale,
            "env": ep.get("env", "?"),
            # drive: skills that ended where SUMO forced them, not where the skill table says
            "skills_off_table": sum("off_table" in d for d in skills),
            "teleports": sum(int(d.get("teleports", 0) or 0) for d in skills),
            **_outcome(evs, done, ep)}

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
             "skills_off_table": sum(e.get("skills_off_table", 0) for e in eps),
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
    rows = []
    for f in files:
        log = read_log(f)
        warn_damage(f, log)
        rows.append(episode_metrics(f, log))
    if as_json:
        out.write(json.dumps(rows[0] if len(rows) == 1 and not target.is_dir() else rows, indent=2,
                             sort_keys=True) + "\n")
        return 0
    base = target if target.is_dir() else target.parent
    for r in rows:
        name = Path(r["file"]).relative_to(base).as_posix() if Path(r["file"]).is_relative_to(base) else r["file"]
        road = (f"  off-table skills {r['skills_off_table']}  teleports {r['teleports']}"
                if r.get("env") == "drive" else "")
        fleet = f" fleet {r['fleet']}" if r.get("fleet", 1) > 1 else ""
        print(f"{name}: {r['agent']}{fleet} {r['schedule']} scale {r['scale']} seed {r['seed']}: "
              f"SR {_pct(r['sr'])} ({r['completed']}/{r['instances']})  PS {_f2(r['ps'])}  "
              f"PS* {_f2(r['ps_censored'])}{road}  find latency* {_f2(r.get('find_latency_censored'))}", file=out)
        if r.get("fleet", 1) > 1:
            for v in r["vehicles"]:
                print(f"  vehicle {v['vehicle']}: {v['skills']} skills, {v['completed']} task(s) completed", file=out)
    if target.is_dir():
        groups = aggregate(rows)
        road = any(r.get("env") == "drive" for r in rows)
        table = [("agent", "schedule", "scale", "episodes", "SR", "PS", "PS*")
                 + (("off-table skills",) if road else ())]
        for g in groups:
            table.append((g["agent"], g["schedule"], str(g["scale"]), str(g["episodes"]),
                          _iv(g["sr_mean"], g["sr_ci95_lo"], g["sr_ci95_hi"], True)
                          + f" ({g['completed']}/{g['instances']})",
                          _iv(g["ps_mean"], g["ps_ci95_lo"], g["ps_ci95_hi"]),
                          _iv(g["ps_censored_mean"], g["ps_censored_ci95_lo"], g["ps_censored_ci95_hi"]))
                         + ((str(g["skills_off_table"]),) if road else ()))
        widths = [max(len(row[i]) for row in table) for i in range(len(table[0]))]
        print(f"\nper agent, schedule and scale: mean [95% interval] over episodes (seeds); "
              f"{len(rows)} episodes in {len(groups)} group(s)", file=out)
        for row in table:
            print("  " + "  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip(), file=out)
    return 0


def recover(src, dst, out=sys.stdout) -> int:
    """Rewrite what a cut or damaged file holds into a valid, indexed MCAP: damaged chunks are
    dropped. Exit 3 if anything was lost (a cut tail, damaged chunks)."""
    from mcap.writer import CompressionType, Writer

    from exrap_drive.safeio import atomic_write_bytes

    src = _need(src)
    dst = Path(dst)
    if dst.is_dir():
        raise InputError(f"-o {dst} is a folder; give the recovered file's name, e.g. {dst / src.name}")
    if not dst.parent.is_dir():
        raise InputError(f"-o {dst}: folder {dst.parent} does not exist")
    log: EpisodeLog = read_log(src)
    buf = io.BytesIO()
    w = Writer(buf, compression=CompressionType.ZSTD, enable_data_crcs=True)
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
    atomic_write_bytes(dst, buf.getvalue())
    steps = {m.json().get("t") for m in log.messages if m.topic == topics.SKILL}
    print(f"recovered {len(log.messages)} messages ({len(steps)} steps) into {dst}", file=out)
    lost_any = not log.complete
    if log.damaged:
        lost = "an unknown number of" if log.lost is None else str(log.lost)
        print(f"the input is damaged: {'; '.join(log.damage)}", file=out)
        if log.lost != 0:
            print(f"dropped the damaged parts: {lost} message(s) lost", file=out)
            lost_any = True
        elif all(d.startswith("summary-section") for d in log.damage):
            print("no message was lost; the index was rebuilt", file=out)
        else:  # metadata or an attachment may be wrong, and nothing tells which
            print("no message was lost, but a record outside the messages (metadata, attachments) is damaged"
                  " and was copied as it reads", file=out)
            lost_any = True
    if not log.complete:
        print("the input was cut short: its unfinished tail was dropped", file=out)
    return EXIT_DROPPED if lost_any else 0


def doctor(path, sample: int = 20, out=sys.stdout) -> int:
    import jsonschema

    path = _need(path)
    problems = []
    log = read_log(path)
    for d in log.damage:
        problems.append(d)
    if log.damaged and log.lost != 0:
        problems.append(f"{'an unknown number of' if log.lost is None else log.lost} message(s) lost to the"
                        " damage ('logs recover' keeps the rest)")
    if not log.complete:
        problems.append("no readable summary/footer: the file is unfinished (use 'logs recover')")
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
