"""The exrap-drive command line: ExRAP agents on a SUMO delivery world and a household."""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time
import traceback
from pathlib import Path

from exrap_drive.errors import InputError, RecordingError

EXIT_CODES = """exit codes:
  0    done
  1    an episode failed (run, compare: the others are kept) or a check found problems
       (logs doctor) or two logs differ (logs diff)
  2    bad input: a message names the file, field, flag or instruction; nothing is written
  3    logs recover: the input was cut short and its unfinished tail was dropped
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
    results = [interp.read(t) for t in texts]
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


def cmd_run(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.runner import (
        fmt,
        prepare,
        progress_printer,
        run_episode,
        summarize,  # noqa: F401
        write_json,
    )
    from exrap_drive.experiments.scenario import MAX_SEED, load_scenario, parse_seeds

    sc = load_scenario(args.scenario)
    if args.steps is not None:
        if args.steps < 1:
            raise InputError(f"--steps must be >= 1, got {args.steps}")
        from dataclasses import replace

        sc = replace(sc, steps=args.steps)
    agent = args.agent or sc.agent
    schedule = args.schedule or sc.schedule
    if args.seed is not None:
        if not 0 <= args.seed <= MAX_SEED:
            raise InputError(f"--seed must be in 0..{MAX_SEED}, got {args.seed}")
        seeds = [args.seed]
    else:
        seeds = parse_seeds(args.seeds if args.seeds is not None else sc.seeds)
    if args.gui:
        if sc.env != "drive":
            raise InputError("--gui is for drive scenarios (it runs sumo-gui through TraCI)")
        from dataclasses import replace

        sc = replace(sc, traffic={**sc.traffic, "gui": True})
    rc = prepare(sc, agent, schedule, lm=args.lm, use_cache=not args.no_cache, interpreter=args.lm_interpreter)
    out = Path(args.out) if args.out else _default_out(Path(args.scenario),
                                                       f"{Path(args.scenario).stem}-{agent}-{schedule}")
    out.mkdir(parents=True, exist_ok=True)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    for notice in getattr(rc.env, "notices", ()):
        print(f"note: {notice}", file=sys.stderr)
    from exrap_drive.experiments.runner import METRICS_LEGEND

    say(f"legend: {METRICS_LEGEND}")
    say(f"{agent} ({rc.reasoner_name}) on {sc.env}{'/' + sc.profile if sc.env == 'home' else ''}, schedule {schedule}, "
        f"scale {sc.scale}, {sc.steps} steps, seeds {seeds[0]}..{seeds[-1]} -> {out}")
    _say_tasks(say, rc.interpretation, f"{rc.reasoner_name} interpreter" if rc.reasoner_name != "embedded"
               else "embedded interpreter")
    episodes = []
    failed = 0
    interrupted = False
    for seed in seeds:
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
        except Exception as exc:  # one failed episode must not lose the others
            failed += 1
            print(f"seed {seed}: FAILED: {exc!r} (partial log kept: {path})", file=sys.stderr)
            traceback.print_exc()
            continue
        episodes.append(ep)
        say(f"seed {seed}: SR {fmt(ep['sr'], True)} ({ep['completed']}/{ep['instances']}) "
            f"PS {fmt(ep['ps'])} PS* {fmt(ep['ps_censored'])} [{time.perf_counter() - t0:.1f} s] {path.name}")
    rc.env.close()
    summary = summarize(rc, agent, schedule, episodes)
    summary["failed"] = failed
    summary["interrupted"] = interrupted
    write_json(out / "summary.json", summary)
    from exrap_drive.experiments.runner import fmt_interval

    iv = lambda k, pct=False: fmt_interval(summary[f"{k}_mean"], summary[f"{k}_ci95_lo"],  # noqa: E731
                                           summary[f"{k}_ci95_hi"], pct)
    print(f"{agent}: SR {iv('sr', True)}  PS {iv('ps')}  PS* {iv('ps_censored')}  "
          f"over {len(episodes)} seed(s) (mean [95% interval]); summary: {out / 'summary.json'}")
    if interrupted:
        return 130
    return 1 if failed else 0


def cmd_compare(args: argparse.Namespace) -> int:
    import shlex

    from exrap_drive.agents import REGISTRY
    from exrap_drive.experiments.runner import METRICS_LEGEND, prepare
    from exrap_drive.experiments.scenario import load_scenario, parse_seeds
    from exrap_drive.experiments.sweep import compare, paired_differences, render_table

    sc = load_scenario(args.scenario)
    seeds = parse_seeds(args.seeds)
    agents = [a.strip() for a in args.agents.split(",") if a.strip()]
    schedules = [s.strip() for s in args.schedules.split(",") if s.strip()]
    for a in agents:
        if a not in REGISTRY:
            raise InputError(f"unknown agent {a!r} in --agents; accepted: {', '.join(sorted(REGISTRY))}")
    for s in schedules:
        if s not in sc.schedules:
            raise InputError(f"unknown schedule {s!r} in --schedules; accepted: {', '.join(sorted(sc.schedules))}")
    try:
        scales = [int(x) for x in (args.scales or str(sc.scale)).split(",")]
    except ValueError as exc:
        raise InputError(f"--scales must be integers, got {args.scales!r}") from exc
    if args.jobs < 1 or any(x < 1 for x in scales) or (args.steps is not None and args.steps < 1):
        raise InputError("--jobs, --scales and --steps must be >= 1")
    if args.executor not in ("local", "dask"):
        raise InputError(f"--executor must be local or dask, got {args.executor!r}")
    if args.executor == "dask":
        try:
            import distributed  # noqa: F401
        except ImportError as exc:
            raise InputError("--executor dask needs Dask distributed: pip install 'exrap-drive[dask]'") from exc
    lms = [x.strip() for x in args.lm.split(",") if x.strip()]
    from exrap_drive.reasoners import parse_lm

    for lm in lms:
        parse_lm(lm)
    rc = prepare(sc, "oracle", schedules[0])  # every input checked before any output
    for notice in getattr(rc.env, "notices", ()):
        print(f"note: {notice}", file=sys.stderr)
    rc.env.close()
    if not args.quiet:
        who = "embedded interpreter" + ("; language-model reasoners read them in their workers"
                                        if any(lm != "embedded" for lm in lms) else "")
        _say_tasks(lambda *a: print(*a, flush=True), rc.interpretation, who)
    command = "exrap-drive " + " ".join(shlex.quote(a) for a in getattr(args, "argv", None) or sys.argv[1:])
    summary = compare(args.scenario, agents, schedules, scales, seeds, Path(args.out), args.jobs,
                      args.executor, args.scheduler, args.resume, args.quiet, lms, not args.no_cache,
                      args.steps, command=command, gifs=not args.no_gifs)
    for scale in scales:
        print(render_table(summary, scale))
        print()
    diffs = paired_differences(summary)
    if diffs:
        print("Paired differences of SR against exrap (points of %, mean [95% interval] over paired seeds):")
        for d in diffs:
            print("  " + d)
    print(f"legend: {METRICS_LEGEND}")
    out = Path(args.out)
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


def _sigterm(signum, frame):  # noqa: ARG001
    raise KeyboardInterrupt


def cmd_demos(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.demos import generate_demos

    path = generate_demos(args.env, profile=args.profile, out=Path(args.out) if args.out else None,
                          network=args.network, quiet=args.quiet)
    print(f"wrote {path}")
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

        try:
            w, h = (int(v) for v in args.size.lower().split("x"))
        except ValueError as exc:
            raise InputError(f"--size must be WxH, got {args.size!r}") from exc
        if args.fps <= 0 or w < 64 or h < 64:
            raise InputError("--fps must be > 0 and --size at least 64x64")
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


def build_parser() -> argparse.ArgumentParser:
    agents = _agents_help()
    p = argparse.ArgumentParser(prog="exrap-drive", description=__doc__, formatter_class=_Help,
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
    r.add_argument("--out", help="output folder (default: logs/<scenario>-<agent>-<schedule>)")
    r.add_argument("--quiet", action="store_true", help="print the summary only")
    r.add_argument("--lm", default="embedded",
                   help="reasoner: embedded, smollm2, hf:PATH_OR_ID, openai:MODEL@URL")
    r.add_argument("--no-cache", action="store_true", help="do not use the language-model call cache")
    r.add_argument("--lm-interpreter", choices=["lm+embedded", "lm", "embedded", "grammar", "lm+grammar"],
                   help="who reads the instructions for a language-model reasoner: lm+embedded (default:"
                        " the model, and the embedded interpreter where its answer does not ground), lm"
                        " (the model only; an answer that does not ground stops the run), embedded"
                        " (grammar and lm+grammar are older names)")
    r.add_argument("--render", action="store_true",
                   help="also write rendered frames into each MCAP (foxglove.CompressedImage)")
    r.add_argument("--gui", action="store_true",
                   help="drive: the same episode through TraCI and sumo-gui (needs a display)")
    r.set_defaults(func=cmd_run)
    it = sub.add_parser("interpret", help="show how instructions are understood (tasks), or why not")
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
    c.add_argument("--seeds", default="10",
                   help="seeds per agent, schedule and scale: a count N (0..N-1), a range A-B or a list a,b,c"
                        " (default: 10)")
    c.add_argument("--jobs", type=int, default=1, help="worker processes")
    c.add_argument("--executor", default="local", choices=["local", "dask"],
                   help="local: a process pool; dask: Dask distributed (pip install 'exrap-drive[dask]')")
    c.add_argument("--scheduler", help="dask: scheduler address (default: a local cluster of --jobs workers)")
    c.add_argument("--resume", action="store_true", help="skip episodes already in results.csv")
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


def main(argv: list[str] | None = None) -> int:
    import signal

    parser = build_parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    if threading_is_main():
        signal.signal(signal.SIGTERM, _sigterm)  # finish logs on SIGTERM as on Ctrl-C
    try:
        return args.func(args)
    except InputError as exc:
        print(f"exrap-drive: error: {exc}", file=sys.stderr)
        return 2
    except RecordingError as exc:
        print(f"exrap-drive: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("exrap-drive: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `... | head`
        sys.stdout = open(os.devnull, "w")
        return 0


if __name__ == "__main__":
    sys.exit(main())
