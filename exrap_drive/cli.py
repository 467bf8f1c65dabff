"""The exrap-drive command line: ExRAP agents on a SUMO delivery world and a household."""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import math
import os
import re
import signal
import sys
import threading
import time
import traceback
from pathlib import Path

from exrap_drive import interrupts
from exrap_drive.errors import ExrapError, InputError, OutputError, RecordingError, ServiceError

EXIT_CODES = """exit codes:
  0    done
  1    an episode failed (run, compare: the others are kept), a file could not be written
       (a full disk: one line names it), a check found problems (logs doctor) or two logs
       differ (logs diff)
  2    bad input: a message names the file, field, flag or instruction; nothing is written
  3    logs recover: the input was cut short or damaged, and data was dropped
  130  interrupted (Ctrl-C or SIGTERM): logs are finished; compare --resume goes on"""


def _default_out(scenario_path: Path, name: str) -> Path:
    """logs/ beside the scenarios/ folder a scenario sits in, else beside the scenario."""
    parent = scenario_path.resolve().parent
    root = parent.parent if parent.name == "scenarios" else parent
    return root / "logs" / name


def _say_tasks(say, interpretation, who: str) -> None:
    from exrap_drive.experiments.runner import task_lines

    n = len(interpretation.instructions)
    say(f"understood {n} instruction{'s' if n != 1 else ''} as {len(interpretation.queries)} task(s) ({who}):")
    for line in task_lines(interpretation):
        say(line)


def cmd_interpret(args: argparse.Namespace) -> int:
    import json

    from exrap_drive.core.interpreter import InstructionInterpreter
    from exrap_drive.experiments.runner import scenario_vocabulary
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(args.scenario)
    texts = list(args.instruction) if args.instruction else list(sc.instructions)
    interp = InstructionInterpreter(scenario_vocabulary(sc))
    # Sentences given together, or a scenario whose instructions are all active at once, are
    # checked against each other; a larger pool is drawn from without pairs that fight.
    together = bool(args.instruction) or sc.scale >= len(texts)
    results = interp.read_all(texts) if together else [interp.read(t) for t in texts]
    if args.json:
        print(json.dumps({"instructions": results}))
    else:
        for r in results:
            print(r["instruction"])
            if "error" in r:
                print(f"  refused: {r['error']}")
            for t in r.get("tasks", ()):
                print(f"  task: when {t['condition']}: {t['goal']}")
        refused = sum("error" in r for r in results)
        print(f"{len(results) - refused} of {len(results)} instruction(s) understood"
              + (f", {refused} refused" if refused else ""))
    return 2 if any("error" in r for r in results) else 0


def _safe(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_.") or "x"


def _lm_tag(lm: str, interpreter: str | None) -> str:
    """A file-name part for a reasoner: its kind, the model's last name and a short hash."""
    from exrap_drive.reasoners import parse_lm, redact_lm

    s = parse_lm(lm)
    if s["kind"] == "embedded" and not interpreter:
        return ""
    tag = {"embedded": "embedded", "smollm2": "smollm2"}.get(s["kind"])
    if tag is None:
        tail = Path(s["model"].rstrip("/")).name or s["model"]
        digest = hashlib.sha256(redact_lm(lm).encode()).hexdigest()[:6]
        tag = f"{s['kind']}-{_safe(tail)[:24]}-{digest}"
    return tag + (f"-{interpreter}" if interpreter else "")


def run_folder_name(stem: str, agent: str, schedule: str, steps: int | None, seed: int | None,
                    seeds: int | None, lm: str = "embedded", interpreter: str | None = None) -> str:
    """`<scenario>-<agent>-<schedule>`, then what differs from the scenario's own run: steps,
    seed(s), reasoner. Runs that differ in any of them never share a default folder."""
    name = f"{_safe(stem)}-{agent}-{schedule}"
    if steps is not None:
        name += f"-steps{steps}"
    if seed is not None:
        name += f"-seed{seed}"
    elif seeds is not None:
        name += f"-seeds{seeds}"
    tag = _lm_tag(lm, interpreter)
    return name + (f"-{tag}" if tag else "")


def _count(value: int | None, flag: str, lo: int, hi: int) -> int | None:
    if value is not None and not lo <= value <= hi:
        raise InputError(f"{flag} must be in {lo}..{hi}, got {value}")
    return value


def _name_flag(value: str | None, flag: str) -> str | None:
    if value is not None and not re.fullmatch(r"[A-Za-z0-9_.-]+", value):
        raise InputError(f"{flag} must be a name (letters, digits, '_', '.', '-'), got {value!r}")
    return value


def _names(value: str, flag: str) -> list[str]:
    names = list(dict.fromkeys(x.strip() for x in value.split(",") if x.strip()))
    if not names:
        raise InputError(f"{flag} must name at least one, got {value!r}")
    for n in names:
        _name_flag(n, flag)
    return names


def check_gui() -> None:
    """sumo-gui needs its binary and a display that answers: refuse at once, not after TraCI's
    75 s of retries."""
    from exrap_drive.envs.sumo.install import check_display

    check_display("--gui")


def _fleet_sizes(text: str, sc, flag: str) -> list[int]:
    """`--fleet 3` or `--fleet 1,2,4`: vehicle counts, checked (a drive world only)."""
    from exrap_drive.envs.limits import MAX_FLEET

    try:
        sizes = list(dict.fromkeys(int(x) for x in text.split(",")))
    except ValueError:
        raise InputError(f"{flag} must be vehicle counts like 3 or 1,2,4, got {text!r}") from None
    for n in sizes:
        _count(n, flag, 1, MAX_FLEET)
    if sc.env != "drive" and sizes != [1]:
        raise InputError(f"{flag}: a fleet runs in the drive world only; the household holds one robot "
                         "(README: Fleets)")
    return sizes


def cmd_run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from exrap_drive.experiments.outdir import OutputFolder, check_out_path, scenario_identity
    from exrap_drive.experiments.runner import (
        check_world,
        fmt,
        prepare,
        progress_printer,
        run_episode,
        summarize,
        write_json,
    )
    from exrap_drive.experiments.scenario import MAX_SEED, load_scenario, parse_seeds
    from exrap_drive.experiments.schema import MAX_STEPS
    from exrap_drive.reasoners import parse_lm, redact_lm

    out_arg = check_out_path(args.out, "--out")
    _name_flag(args.agent, "--agent")
    _name_flag(args.schedule, "--schedule")
    _count(args.steps, "--steps", 1, MAX_STEPS)
    _count(args.seed, "--seed", 0, MAX_SEED)
    given_seeds = parse_seeds(args.seeds) if args.seeds is not None else None
    parse_lm(args.lm)
    sc = load_scenario(args.scenario)
    ident = scenario_identity(sc)
    file_steps, file_seeds = sc.steps, sc.seeds
    if args.steps is not None:
        sc = replace(sc, steps=args.steps)
    if args.fleet is not None:
        sc = replace(sc, fleet=_fleet_sizes(str(args.fleet), sc, "--fleet")[0])
    agent = args.agent if args.agent is not None else sc.agent
    schedule = args.schedule if args.schedule is not None else sc.schedule
    seeds = [args.seed] if args.seed is not None else (given_seeds or parse_seeds(sc.seeds))
    if args.gui:
        if sc.env != "drive":
            raise InputError("--gui is for drive scenarios (it runs sumo-gui through TraCI)")
        check_gui()
        sc = replace(sc, traffic={**sc.traffic, "gui": True})
    rc = prepare(sc, agent, schedule, lm=args.lm, use_cache=not args.no_cache, interpreter=args.lm_interpreter)
    check_world(rc, seeds[0])
    scenario_path = Path(args.scenario)
    count_only = args.seeds is not None and re.fullmatch(r"[0-9]+", str(args.seeds).strip()) is not None
    seeds_tag = (str(len(seeds)) if count_only else _safe(str(args.seeds))[:40]) if args.seeds is not None else None
    if seeds_tag is not None and count_only and len(seeds) == file_seeds:
        seeds_tag = None
    out = out_arg or _default_out(scenario_path, run_folder_name(
        scenario_path.stem, agent, schedule, sc.steps if sc.steps != file_steps else None, args.seed,
        seeds_tag, args.lm, args.lm_interpreter))
    identity = {"command": "run", **ident, "agent": agent, "schedule": schedule, "steps": sc.steps,
                "seeds": seeds, "lm": redact_lm(args.lm), "lm_interpreter": args.lm_interpreter}
    with OutputFolder(out, identity, "--out", resume=args.resume, force=args.force, resumable=("seeds",)) as folder:
        return _run_seeds(args, rc, sc, agent, schedule, seeds, out, folder, fmt, progress_printer, run_episode,
                          summarize, write_json)


def _previous_episodes(out: Path, folder) -> dict[int, dict]:
    """--resume: the finished episodes of the folder's summary whose log is still there."""
    prev = folder.previous or {}
    if not folder.resume or prev.get("command") != "run":
        return {}
    try:
        data = json.loads((out / "summary.json").read_text(encoding="utf-8"))
        eps = {int(e["seed"]): e for e in data.get("episodes", [])}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return {}
    return {s: e for s, e in eps.items() if e.get("mcap") and Path(e["mcap"]).is_file()}


def _run_seeds(args, rc, sc, agent, schedule, seeds, out, folder, fmt, progress_printer, run_episode,
               summarize, write_json) -> int:
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    for notice in getattr(rc.env, "notices", ()):
        print(f"note: {notice}", file=sys.stderr)
    from exrap_drive.experiments.runner import METRICS_LEGEND

    say(f"legend: {METRICS_LEGEND}")
    say(f"{agent} ({rc.reasoner_name}) on {sc.env}{'/' + sc.profile if sc.env == 'home' else ''}, schedule {schedule}, "
        f"scale {sc.scale}, {sc.steps} steps, seeds {seeds[0]}..{seeds[-1]} -> {out}")
    _say_tasks(say, rc.interpretation, f"{rc.reasoner_name} interpreter" if rc.reasoner_name != "embedded"
               else "embedded interpreter")
    done_before = _previous_episodes(out, folder)
    episodes = []
    failed = 0
    interrupted = False
    write_error: OutputError | None = None
    for seed in seeds:
        if seed in done_before:
            episodes.append(done_before[seed])
            say(f"seed {seed}: done before (--resume), kept")
            continue
        t0 = time.perf_counter()
        path = out / f"{agent}-{schedule}-seed{seed}.mcap"
        try:
            ep = run_episode(rc, agent, schedule, seed, path, progress=progress_printer(seed, args.quiet),
                             render=args.render)
        except KeyboardInterrupt:  # SIGINT or SIGTERM: the episode's log was finished on the way out
            interrupted = True
            print(f"seed {seed}: interrupted; its log is finished and kept: {path}", file=sys.stderr)
            break
        except InputError:
            raise
        except OutputError as exc:  # a full disk: the other seeds would fail the same way
            write_error = OutputError(f"{exc}; stopped at seed {seed} (what its log holds stays readable:"
                                      " 'exrap-drive logs recover')")
            break
        except Exception as exc:  # noqa: BLE001 (one failed episode must not lose the others)
            failed += 1
            print(f"seed {seed}: FAILED: {type(exc).__name__}: {exc} (partial log kept: {path})", file=sys.stderr)
            _debug_traceback()
            continue
        episodes.append(ep)
        say(f"seed {seed}: SR {fmt(ep['sr'], True)} ({ep['completed']}/{ep['instances']}) "
            f"PS {fmt(ep['ps'])} PS* {fmt(ep['ps_censored'])} [{time.perf_counter() - t0:.1f} s] {path.name}")
    with contextlib.suppress(Exception):
        rc.env.close()
    summary = summarize(rc, agent, schedule, episodes)
    summary["failed"] = failed
    summary["interrupted"] = interrupted
    try:
        write_json(out / "summary.json", summary)
    except OutputError:
        if write_error is None:
            raise
        raise OutputError(f"{write_error}; summary.json not written either") from None
    if write_error is not None:
        raise OutputError(f"{write_error}; the seeds before it are in {out / 'summary.json'}")
    from exrap_drive.experiments.runner import fmt_interval

    iv = lambda k, pct=False: fmt_interval(summary[f"{k}_mean"], summary[f"{k}_ci95_lo"],  # noqa: E731
                                           summary[f"{k}_ci95_hi"], pct)
    if len(episodes) == 1:  # no spread over seeds to speak of: SR's interval is its task instances' (Wilson)
        over = "1 seed (SR [95% Wilson interval over its task instances]; PS and PS* of the one episode)"
    else:
        over = f"over {len(episodes)} seeds (mean [95% interval over seeds])"
    print(f"{agent}: SR {iv('sr', True)}  PS {iv('ps')}  PS* {iv('ps_censored')}  {over}; "
          f"summary: {out / 'summary.json'}")
    if interrupted:
        return 130
    return 1 if failed else 0


def _debug_traceback() -> None:
    if os.environ.get("EXRAP_DRIVE_DEBUG"):
        traceback.print_exc()


def _redact_arg(arg: str) -> str:
    """A command-line word as it may be recorded: every reasoner spec in it without credentials."""
    from exrap_drive.reasoners import redact_lm

    if "@" not in arg:
        return arg
    flag, eq, value = arg.partition("=") if arg.startswith("--") else ("", "", arg)
    return flag + eq + ",".join(redact_lm(x) for x in value.split(","))


def cmd_compare(args: argparse.Namespace) -> int:
    import shlex
    from dataclasses import replace

    from exrap_drive.agents import REGISTRY, unknown_agent
    from exrap_drive.experiments.outdir import OutputFolder, check_out_path, scenario_identity
    from exrap_drive.experiments.runner import METRICS_LEGEND, check_world, prepare
    from exrap_drive.experiments.scenario import load_scenario, parse_seeds
    from exrap_drive.experiments.schema import MAX_SCALE, MAX_STEPS
    from exrap_drive.experiments.sweep import compare
    from exrap_drive.experiments.tables import paired_differences, render_fleet_table, render_table
    from exrap_drive.reasoners import check_lm, parse_lm, redact_lm

    out = check_out_path(args.out, "--out")
    agents = _names(args.agents, "--agents")
    schedules = _names(args.schedules, "--schedules")
    for a in agents:
        if a not in REGISTRY:
            raise unknown_agent(a, " in --agents")
    seeds = parse_seeds(args.seeds)
    _count(args.jobs, "--jobs", 1, 256)
    _count(args.steps, "--steps", 1, MAX_STEPS)
    if args.executor not in ("local", "dask"):
        raise InputError(f"--executor must be local or dask, got {args.executor!r}")
    lms = [x.strip() for x in args.lm.split(",") if x.strip()]
    if not lms:
        raise InputError(f"--lm must name at least one reasoner, got {args.lm!r}")
    for lm in lms:
        parse_lm(lm)
    sc = load_scenario(args.scenario)
    for s in schedules:
        if s not in sc.schedules:
            raise InputError(f"unknown schedule {s!r} in --schedules; accepted: {', '.join(sorted(sc.schedules))}")
    try:
        scales = list(dict.fromkeys(int(x) for x in (args.scales or str(sc.scale)).split(",")))
    except ValueError as exc:
        raise InputError(f"--scales must be integers, got {args.scales!r}") from exc
    for x in scales:
        _count(x, "--scales", 1, MAX_SCALE)
    fleets = _fleet_sizes(args.fleet, sc, "--fleet") if args.fleet is not None else None
    if args.executor == "dask":
        try:
            import distributed  # noqa: F401
        except ImportError as exc:
            raise InputError("--executor dask needs Dask distributed: pip install 'exrap-drive[dask]'") from exc
    identity = {"command": "compare", **scenario_identity(sc), "steps": args.steps or sc.steps, "agents": agents,
                "schedules": schedules, "scales": scales, "seeds": seeds, "lms": [redact_lm(x) for x in lms]}
    if fleets is not None:
        identity["fleets"] = fleets
    folder = OutputFolder(out, identity, "--out", resume=args.resume, force=args.force,
                          resumable=("agents", "schedules", "scales", "seeds", "lms", "fleets"), same_run_ok=False)
    folder.check()  # a refused folder is refused before any output (the interpretation is long)
    # Every input checked here, in the parent, before any worker starts or anything is written.
    rc = prepare(replace(sc, scale=min(scales)), "oracle", schedules[0])
    for notice in getattr(rc.env, "notices", ()):
        print(f"note: {notice}", file=sys.stderr)
    check_world(rc, seeds[0])
    rc.env.close()
    too_big = [x for x in scales if x > len(rc.pool)]
    if too_big:
        raise InputError(f"--scales {too_big[0]} exceeds the {len(rc.pool)} instructions of {args.scenario}")
    for lm in lms:
        check_lm(lm)
    if not args.quiet:
        who = "embedded interpreter" + ("; language-model reasoners read them in their workers"
                                        if any(lm != "embedded" for lm in lms) else "")
        _say_tasks(lambda *a: print(*a, flush=True), rc.interpretation, who)
    argv = [_redact_arg(a) for a in (getattr(args, "argv", None) or sys.argv[1:])]
    command = "exrap-drive " + " ".join(shlex.quote(a) for a in argv)
    with folder:
        summary = compare(args.scenario, agents, schedules, scales, seeds, out, args.jobs,
                          args.executor, args.scheduler, args.resume, args.quiet, lms, not args.no_cache,
                          args.steps, command=command, gifs=not args.no_gifs, fleets=fleets)
    for scale in scales:
        print(render_table(summary, scale))
        print()
    for scale in scales if fleets else ():
        print(render_fleet_table(summary, scale))
        print()
    diffs = paired_differences(summary)
    if diffs:
        print("Paired differences of SR against exrap (points of %, mean [95% interval] over paired seeds):")
        for d in diffs:
            print("  " + d)
    print(f"legend: {METRICS_LEGEND}")
    if summary["interrupted"]:  # no plots and no report.html were written: name only what is there
        print(f"results: {out / 'results.csv'}; summary: {out / 'summary.json'}; no report (interrupted)")
    else:
        print(f"results: {out / 'results.csv'}; summary: {out / 'summary.json'}; report: {out / 'report.html'}")
    if summary["interrupted"]:
        print("interrupted: run again with --resume to finish", file=sys.stderr)
        return 130
    if summary["failed"]:
        print(f"{summary['failed']} episode(s) failed; see the 'error' column of results.csv", file=sys.stderr)
        return 1
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.report import rebuild

    path = rebuild(args.folder, gifs=not args.no_gifs, quiet=True)
    print(f"wrote {path}")
    return 0


def threading_is_main() -> bool:
    return threading.current_thread() is threading.main_thread()


_SIGNALLED: list[int] = []


def _on_signal(signum, frame):  # noqa: ARG001
    """SIGINT or SIGTERM: stop as Ctrl-C does (logs finished, exit 130). Later signals are
    ignored, so that finishing the logs is never itself interrupted (three SIGTERMs in a row
    still give 130, not 143)."""
    if _SIGNALLED:
        return
    _SIGNALLED.append(signum)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    interrupts.interrupt()  # now, or once the log write under way has ended


def cmd_demos(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.demos import generate_demos

    if args.out is not None:
        out = Path(args.out)
        if str(args.out).strip() == "" or out.is_dir():
            raise InputError(f"--out must name a file, got {args.out!r}")
        if not out.parent.is_dir():
            raise InputError(f"--out {out}: folder {out.parent} does not exist")
    path = generate_demos(args.env, profile=args.profile, out=Path(args.out) if args.out else None,
                          network=args.network, quiet=args.quiet)
    print(f"wrote {path}")
    return 0


MAX_RENDER_PX = 4096
MAX_FPS = 120.0


def cmd_network(args: argparse.Namespace) -> int:
    """Make a network folder from an OSM extract, a .net.xml or a .sumocfg; or regenerate the
    shipped ones (--builtin)."""
    import shlex

    from exrap_drive.envs.sumo import netgen

    if args.builtin is not None:
        if args.source is not None:
            raise InputError("give a SOURCE or --builtin, not both")
        names = netgen.BUILTIN if args.builtin == "all" else (args.builtin,)
        from exrap_drive.experiments.outdir import check_out_path

        out = check_out_path(args.out, "--out") if args.out else Path(__file__).resolve().parents[1] / "networks"
        for name in names:
            print(f"wrote {netgen.make_builtin(name, out)}")
        return 0
    if args.source is None:
        raise InputError("network: give a SOURCE (.osm, .osm.gz, .net.xml, .sumocfg) or --builtin NAME")
    if args.out is None:
        raise InputError("network: --out DIR is required with a SOURCE")
    from exrap_drive.experiments.outdir import check_out_path

    check_out_path(args.out, "--out")
    center = None
    if args.center is not None:
        parts = args.center.split(",")
        try:
            center = (float(parts[0]), float(parts[1]))
            if len(parts) != 2 or not all(math.isfinite(v) for v in center):
                raise ValueError
        except (ValueError, IndexError):
            raise InputError(f"--center must be X,Y in the network's metres, got {args.center!r}") from None
    if args.radius is not None and not (math.isfinite(args.radius) and args.radius > 0):
        raise InputError(f"--radius must be a positive number of metres, got {args.radius}")
    if args.max_skills is not None and not 1 <= args.max_skills <= 1000:
        raise InputError(f"--max-skills must be in 1..1000, got {args.max_skills}")
    if not 2 <= args.buildings <= 64:
        raise InputError(f"--buildings must be in 2..64, got {args.buildings}")
    if not 0 <= args.seed <= 2**31 - 1:
        raise InputError(f"--seed must be in 0..{2**31 - 1}, got {args.seed}")
    command = "exrap-drive network " + " ".join(shlex.quote(a) for a in args.argv[1:])
    made = netgen.make_folder(args.source, args.out, args.buildings, args.names, center, args.radius,
                              args.max_skills, args.seed, args.licence, command)
    prov = made.provenance
    e = prov["edges"]
    apart = prov["buildings"]["_policy"]["skills_apart"]
    print(f"wrote {made.folder}: {e['driven']} edges driven of {e['in_network']} ({e['through_inside_skills']} short "
          f"ones driven through inside skills, {e['closed_to_cars']} closed to cars); buildings "
          + ", ".join(f"{b} on {x}" for b, x in made.buildings.items())
          + f" ({apart[0]:g}-{apart[1]:g} skills apart); provenance.json says what was left out and why")
    traffic = prov.get("traffic")
    if traffic:
        print("its own traffic, for a scenario's [traffic] table (paths from the scenario file):")
        print(f"  routes = {json.dumps([str(made.folder / r) for r in traffic['routes']])}")
        print(f"  additional = {json.dumps([str(made.folder / a) for a in traffic['additional']])}")
    return 0


def cmd_logs(args: argparse.Namespace) -> int:
    from exrap_drive.recording import inspect

    what = args.logs_command
    if what == "info":
        return inspect.info(args.file)
    if what == "cat":
        return inspect.cat(args.file, args.topics, args.start, args.end, args.format)
    if what == "events":
        return inspect.events(args.file)
    if what == "metrics":
        return inspect.metrics(args.target, args.json)
    if what == "recover":
        return inspect.recover(args.input, args.output)
    if what == "doctor":
        return inspect.doctor(args.file)
    if what == "render":
        from exrap_drive.recording.render import render_log

        m = re.fullmatch(r"\s*(\d{1,6})\s*[xX]\s*(\d{1,6})\s*", args.size)
        if not m:
            raise InputError(f"--size must be WxH in pixels, got {args.size!r}")
        w, h = int(m.group(1)), int(m.group(2))
        if not (64 <= w <= MAX_RENDER_PX and 64 <= h <= MAX_RENDER_PX):
            raise InputError(f"--size must be 64x64 .. {MAX_RENDER_PX}x{MAX_RENDER_PX}, got {args.size!r}")
        if not (math.isfinite(args.fps) and 0 < args.fps <= MAX_FPS):
            raise InputError(f"--fps must be in (0, {MAX_FPS:g}], got {args.fps}")
        inspect.seconds_ns(args.start, "--start")
        inspect.seconds_ns(args.end, "--end")
        out = Path(args.output)
        if str(args.output).strip() == "" or out.is_dir():
            raise InputError(f"-o must name a .gif or .mp4 file, got {args.output!r}")
        up = out.parent
        while not up.exists() and up != up.parent:  # the folder is made when the film is written
            up = up.parent
        if not up.is_dir():
            raise InputError(f"-o {out}: {up} is not a folder")
        if args.max_frames is not None and args.max_frames < 1:
            raise InputError(f"--max-frames must be >= 1, got {args.max_frames}")
        r = render_log(args.file, args.output, args.fps, (w, h), args.follow, args.start, args.end,
                       args.max_frames)
        print(f"wrote {r['out']}: {r['frames']} frames, {1e3 * r['s_per_frame']:.1f} ms per frame")
        return 0
    return inspect.diff(args.a, args.b)


def _agents_help() -> str:
    import textwrap

    from exrap_drive.agents import REGISTRY

    width = max(len(a) for a in REGISTRY)
    lines = ["agents (--agent / --agents):"]
    for a, (_f, d) in REGISTRY.items():
        wrapped = textwrap.wrap(d, 96 - width - 4) or [""]
        lines.append(f"  {a:<{width}}  {wrapped[0]}")
        lines += [" " * (width + 4) + w for w in wrapped[1:]]
    return "\n".join(lines)


class _Help(argparse.RawDescriptionHelpFormatter):
    """Each option's default after its help text (unless the text says it); epilogs (agents,
    exit codes) kept as written."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text or action.default in (None, False, argparse.SUPPRESS) or not action.option_strings:
            return text
        return text + " (default: %(default)s)"


class _Parser(argparse.ArgumentParser):
    """Usage errors in one line that names the flag (exit 2), like every other bad input."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    agents = _agents_help()
    p = _Parser(prog="exrap-drive", description=__doc__, formatter_class=_Help,
                                epilog="Each command has --help. " + EXIT_CODES)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    kw = {"formatter_class": _Help}
    r = sub.add_parser("run", help="run a scenario: one agent, one schedule, one or more seeds",
                       description="Run a scenario: one agent, one schedule, one or more seeds; one MCAP per\n"
                                   "episode and summary.json in the output folder.",
                       epilog=agents + "\n\n" + EXIT_CODES, **kw)
    r.add_argument("scenario", help="scenario TOML file")
    r.add_argument("--agent", help="agent name, see the list below (default: the scenario's, usually exrap)")
    r.add_argument("--schedule", help="schedule name: low, medium, high or one from the scenario "
                                      "(default: the scenario's)")
    g = r.add_mutually_exclusive_group()
    g.add_argument("--seeds", help="seeds: a count N (0..N-1), a range A-B or a list a,b,c "
                                   "(default: the scenario's count)")
    g.add_argument("--seed", type=int, help="run this one seed")
    r.add_argument("--steps", type=int, help="skill steps per episode (default: the scenario's)")
    r.add_argument("--fleet", help="vehicles in the drive world, sharing the work (default: the scenario's "
                                   "`fleet`, 1); see README: Fleets")
    r.add_argument("--out", help="output folder (default: logs/<scenario>-<agent>-<schedule>, then what differs"
                                 " from the scenario: -steps<N>, -seed<N> or -seeds<N>, the reasoner)")
    r.add_argument("--resume", action="store_true",
                   help="keep the finished episodes of the same run in the folder, run the other seeds")
    r.add_argument("--force", action="store_true",
                   help="write into a folder that holds another run (the files runs write are removed first)")
    r.add_argument("--quiet", action="store_true", help="print the summary only")
    r.add_argument("--lm", default="embedded",
                   help="reasoner: embedded, smollm2, hf:PATH_OR_ID, openai:MODEL@URL")
    r.add_argument("--no-cache", action="store_true", help="do not use the language-model call cache")
    # grammar and lm+grammar, the older names, are still accepted but no longer shown.
    r.add_argument("--lm-interpreter", choices=["lm+embedded", "lm", "embedded", "grammar", "lm+grammar"],
                   metavar="{lm+embedded,lm,embedded}",
                   help="who reads the instructions for a language-model reasoner: lm+embedded (default:"
                        " the model, and the embedded interpreter where its answer does not ground), lm"
                        " (the model only; an answer that does not ground stops the run), embedded"
                        " (the embedded interpreter only, never the model)")
    r.add_argument("--render", action="store_true",
                   help="also write rendered frames into each MCAP (foxglove.CompressedImage)")
    r.add_argument("--gui", action="store_true",
                   help="drive: the same episode through TraCI and sumo-gui (needs a display)")
    r.set_defaults(func=cmd_run)
    it = sub.add_parser("interpret", help="show how instructions are understood (tasks), or why not",
                        epilog=EXIT_CODES, **kw)
    it.add_argument("scenario", help="scenario TOML file (its world, network and instructions)")
    it.add_argument("--instruction", action="append", metavar="TEXT",
                    help="an instruction to interpret (repeatable; default: the scenario's own)")
    it.add_argument("--json", action="store_true", help="print one JSON object")
    it.set_defaults(func=cmd_interpret)
    d = sub.add_parser("demos", help="(re)generate the expert dataset from the oracle",
                       epilog=EXIT_CODES, **kw)
    d.add_argument("--env", choices=["home", "drive"], required=True, help="which world")
    d.add_argument("--profile", default="virtualhome", choices=["virtualhome", "alfred"], help="home: profile")
    d.add_argument("--network", help="drive: network folder (default: networks/grid5x5)")
    d.add_argument("--out", help="output file (default: the packaged dataset)")
    d.add_argument("--quiet", action="store_true", help="no progress output")
    d.set_defaults(func=cmd_demos)
    c = sub.add_parser("compare", help="agents x schedules x scales x seeds: the paper's tables and report.html",
                       description="Agents x schedules x scales x seeds, one episode per task. Writes into --out:\n"
                                   "results.csv, summary.json, table.md, sr_ps_scale<S>.png, exploration.png,\n"
                                   "report.html (one self-contained page) and logs/*.mcap.",
                       epilog=agents + "\n\n" + EXIT_CODES, **kw)
    c.add_argument("scenario", help="scenario TOML file")
    c.add_argument("--agents", required=True, help="comma-separated agent names, see the list below")
    c.add_argument("--schedules", default="low,medium,high",
                   help="comma-separated schedule names (built in: low, medium, high; or the scenario's own)")
    c.add_argument("--scales", help="comma-separated instruction scales (default: the scenario's `scale`)")
    c.add_argument("--fleet", help="comma-separated fleet sizes, an axis like --schedules (rows `agent×N`; "
                                   "default: the scenario's `fleet`, no axis)")
    c.add_argument("--seeds", default="10",
                   help="seeds per agent, schedule and scale: a count N (0..N-1), a range A-B or a list a,b,c"
                        " (default: 10)")
    c.add_argument("--jobs", type=int, default=1, help="worker processes")
    c.add_argument("--executor", default="local", choices=["local", "dask"],
                   help="local: a process pool; dask: Dask distributed (pip install 'exrap-drive[dask]')")
    c.add_argument("--scheduler", help="dask: scheduler address (default: a local cluster of --jobs workers)")
    c.add_argument("--resume", action="store_true",
                   help="skip episodes already in results.csv (same scenario and steps)")
    c.add_argument("--force", action="store_true",
                   help="write into a folder that holds another run (the files runs write are removed first)")
    c.add_argument("--lm", default="embedded",
                   help="reasoner(s), comma-separated; with several, rows are labelled agent@lm")
    c.add_argument("--no-cache", action="store_true", help="do not use the language-model call cache")
    c.add_argument("--steps", type=int, help="skill steps per episode (default: the scenario's)")
    c.add_argument("--out", required=True, help="output folder (created; --resume reads it)")
    c.add_argument("--no-gifs", action="store_true",
                   help="report.html without the films (one GIF per agent, first episode, highest schedule)")
    c.add_argument("--quiet", action="store_true", help="no progress bar")
    c.set_defaults(func=cmd_compare)
    rp = sub.add_parser("report", help="rebuild report.html (and the plots) from an existing compare folder",
                        epilog=EXIT_CODES, **kw)
    rp.add_argument("folder", help="a folder written by `exrap-drive compare --out`")
    rp.add_argument("--no-gifs", action="store_true", help="leave the films out")
    rp.set_defaults(func=cmd_report)
    nw = sub.add_parser("network", help="make a network folder from an OSM extract, a .net.xml or a .sumocfg",
                        description="Make a network folder (a drive world) from an OpenStreetMap extract (.osm,"
                                    " .osm.xml, .osm.gz), a SUMO network (.net.xml[.gz]) or a SUMO scenario"
                                    " (.sumocfg: with its routes and signal programs); or regenerate the shipped"
                                    " ones (--builtin). See README, 'Network folders'.",
                        epilog=EXIT_CODES, **kw)
    nw.add_argument("source", nargs="?", help="the OSM extract, .net.xml or .sumocfg")
    nw.add_argument("--out", help="the folder to make (must not exist, or be empty); with --builtin the folder "
                                  "the networks go into (default: the repository's networks/)")
    nw.add_argument("--builtin", choices=["grid5x5", "grid4x4", "irregular", "all"],
                    help="regenerate a shipped network with netgenerate, byte for byte")
    nw.add_argument("--buildings", type=int, default=5, help="how many buildings")
    nw.add_argument("--names", default="colours",
                    help="building names: colours, osm (the kinds of the extract's shops and amenities), or a "
                         "comma-separated list of words")
    nw.add_argument("--center", help="district centre X,Y [m, the network's coordinates]; with --radius")
    nw.add_argument("--radius", type=float, help="district radius [m] around --center")
    nw.add_argument("--max-skills", type=int,
                    help="district: at most this many drive skills between any two buildings, both ways "
                         "(default when no --center: 10)")
    nw.add_argument("--seed", type=int, default=0, help="seed of the search over district starts on large networks")
    nw.add_argument("--licence", help="the source's licence: a file (copied into the folder) or its name "
                                      "(default: a LICENSE* file beside the source)")
    nw.set_defaults(func=cmd_network)
    lg = sub.add_parser("logs", help="inspect recorded episodes (MCAP)", epilog=EXIT_CODES, **kw)
    ls = lg.add_subparsers(dest="logs_command", required=True, metavar="SUBCOMMAND")
    x = ls.add_parser("info", help="duration, channels, schemas, episode metadata and outcome", **kw)
    x.add_argument("file", help="an .mcap file")
    x = ls.add_parser("cat", help="print messages", **kw)
    x.add_argument("file", help="an .mcap file")
    x.add_argument("--topics", help="comma-separated topics (default: all)")
    x.add_argument("--start", type=float, help="simulated seconds, inclusive (default: the start)")
    x.add_argument("--end", type=float, help="simulated seconds, exclusive (default: the end)")
    x.add_argument("--format", default="text", choices=["text", "ndjson"], help="output format")
    x = ls.add_parser("events", help="the timeline of task events", **kw)
    x.add_argument("file", help="an .mcap file")
    x = ls.add_parser("metrics", help="SR, PS and censored PS recomputed from the task events", **kw)
    x.add_argument("target", help="an .mcap file, or a folder searched recursively (a run's or a compare's)")
    x.add_argument("--json", action="store_true", help="JSON: one object for a file, a list for a folder")
    x = ls.add_parser("recover", help="make a crashed file whole (exit 3 if a tail was dropped)", **kw)
    x.add_argument("input", help="the cut .mcap file")
    x.add_argument("-o", "--output", required=True, help="where the whole file goes")
    x = ls.add_parser("doctor", help="structure, schema validation of a sample, log_time order", **kw)
    x.add_argument("file", help="an .mcap file")
    x = ls.add_parser("render", help="draw an episode to OUT.gif or OUT.mp4 (no display needed)", **kw)
    x.add_argument("file", help="an .mcap file")
    x.add_argument("-o", "--output", required=True, help="OUT.gif or OUT.mp4")
    x.add_argument("--fps", type=float, default=4.0, help="frames (skill steps) per second")
    x.add_argument("--size", default="800x800", help="WxH in pixels (the text panel takes the bottom rows)")
    x.add_argument("--follow", default="auto", choices=["auto", "ego", "none"],
                   help="drive: none = the whole network; ego = centred on the ego with a minimap; "
                        "auto = the whole network when it fits legibly, else ego")
    x.add_argument("--start", type=float, help="simulated seconds, inclusive (default: the start)")
    x.add_argument("--end", type=float, help="simulated seconds, exclusive, as in logs cat (default: the end)")
    x.add_argument("--max-frames", type=int, help="stop after this many frames (default: no limit)")
    x = ls.add_parser("diff", help="the first message where two episodes differ (exit 1 if they do)", **kw)
    x.add_argument("a", help="an .mcap file")
    x.add_argument("b", help="another .mcap file")
    lg.set_defaults(func=cmd_logs)
    return p


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


def main(argv: list[str] | None = None) -> int:
    """Exit codes: 0 done, 1 a run failed (or a file could not be written), 2 bad input,
    3 `logs recover` dropped data, 130 interrupted. No traceback reaches the user: an
    unexpected error is one line (EXRAP_DRIVE_DEBUG=1 shows the traceback)."""
    as_process = argv is None
    old = {}
    if threading_is_main():
        _SIGNALLED.clear()
        interrupts.reset()
        for sig in (signal.SIGINT, signal.SIGTERM):
            old[sig] = signal.signal(sig, _on_signal)
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        args.argv = list(sys.argv[1:] if argv is None else argv)
        return args.func(args)
    except (InputError, RecordingError) as exc:
        print(f"exrap-drive: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except (OutputError, ServiceError) as exc:
        print(f"exrap-drive: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("exrap-drive: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `... | head`
        sys.stdout = open(os.devnull, "w")
        return 0
    except OSError as exc:  # a path the system will not take (too long, not permitted): bad input
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"exrap-drive: error: {_one_line(where)}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2, one line)
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    except (ExrapError, Exception) as exc:  # noqa: BLE001 (a bug: one line, never a traceback)
        print(f"exrap-drive: internal error: {type(exc).__name__}: {str(exc)[:300]}"
              " (set EXRAP_DRIVE_DEBUG=1 for the traceback)", file=sys.stderr)
        _debug_traceback()
        return 1
    finally:
        if threading_is_main():
            for sig, handler in old.items():
                # A process that is ending ignores further signals (no exit 143 while it closes).
                signal.signal(sig, signal.SIG_IGN if as_process else handler)


if __name__ == "__main__":
    sys.exit(main())
