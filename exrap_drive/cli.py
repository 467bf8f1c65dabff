"""The exrap-drive command line. Exit codes: 0 done, 1 a run failed, 2 bad input."""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time
import traceback
from pathlib import Path

from exrap_drive.errors import InputError, RecordingError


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
    from exrap_drive.experiments.runner import (fmt, prepare, progress_printer, run_episode,
                                                summarize, write_json)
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
    ci = lambda m, c, pct=False: fmt(m, pct) + ("" if c is None else f" ± {fmt(c, pct)}")  # noqa: E731
    print(f"{agent}: SR {ci(summary['sr_mean'], summary['sr_ci95'], True)}  "
          f"PS {ci(summary['ps_mean'], summary['ps_ci95'])}  "
          f"PS* {ci(summary['ps_censored_mean'], summary['ps_censored_ci95'])}  "
          f"over {len(episodes)} seed(s); summary: {out / 'summary.json'}")
    if interrupted:
        return 130
    return 1 if failed else 0


def cmd_compare(args: argparse.Namespace) -> int:
    from exrap_drive.agents import REGISTRY
    from exrap_drive.experiments.runner import prepare
    from exrap_drive.experiments.scenario import load_scenario, parse_seeds
    from exrap_drive.experiments.sweep import compare, render_table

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
    summary = compare(args.scenario, agents, schedules, scales, seeds, Path(args.out), args.jobs,
                      args.executor, args.scheduler, args.resume, args.quiet, lms, not args.no_cache,
                      args.steps)
    for scale in scales:
        print(render_table(summary, scale))
    print(f"results: {Path(args.out) / 'results.csv'}; summary: {Path(args.out) / 'summary.json'}")
    if summary["interrupted"]:
        print("interrupted: run again with --resume to finish", file=sys.stderr)
        return 130
    if summary["failed"]:
        print(f"{summary['failed']} episode(s) failed; see the 'error' column of results.csv", file=sys.stderr)
        return 1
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
        r = render_log(args.file, args.output, args.fps, (w, h), args.follow, args.start, args.end)
        print(f"wrote {r['out']}: {r['frames']} frames, {1e3 * r['s_per_frame']:.1f} ms per frame")
        return 0
    return inspect.diff(args.a, args.b)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="exrap-drive", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a scenario: one agent, one schedule, one or more seeds")
    r.add_argument("scenario", help="scenario TOML file")
    r.add_argument("--agent", help="agent name (default: the scenario's)")
    r.add_argument("--schedule", help="schedule name: low, medium, high or one from the scenario")
    g = r.add_mutually_exclusive_group()
    g.add_argument("--seeds", help="seeds: a count N (0..N-1), a range A-B or a list a,b,c "
                                   "(default: the scenario's count)")
    g.add_argument("--seed", type=int, help="run this one seed")
    r.add_argument("--steps", type=int, help="skill steps per episode")
    r.add_argument("--out", help="output folder (default: logs/<scenario>-<agent>-<schedule>)")
    r.add_argument("--quiet", action="store_true", help="print the summary only")
    r.add_argument("--lm", default="embedded",
                   help="reasoner: embedded (default), smollm2, hf:PATH_OR_ID, openai:MODEL@URL")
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
    d = sub.add_parser("demos", help="(re)generate the expert dataset from the oracle")
    d.add_argument("--env", choices=["home", "drive"], required=True)
    d.add_argument("--profile", default="virtualhome", choices=["virtualhome", "alfred"])
    d.add_argument("--network", help="drive: network folder (default: networks/grid5x5)")
    d.add_argument("--out", help="output file (default: the packaged dataset)")
    d.add_argument("--quiet", action="store_true")
    d.set_defaults(func=cmd_demos)
    c = sub.add_parser("compare", help="agents x schedules x scales x seeds: the paper's tables")
    c.add_argument("scenario")
    c.add_argument("--agents", required=True, help="comma-separated agent names")
    c.add_argument("--schedules", default="low,medium,high")
    c.add_argument("--scales", help="comma-separated instruction scales (default: the scenario's)")
    c.add_argument("--seeds", default="10",
                   help="seeds: a count N (0..N-1), a range A-B or a list a,b,c (default: 10)")
    c.add_argument("--jobs", type=int, default=1, help="worker processes")
    c.add_argument("--executor", default="local", help="local (process pool) or dask")
    c.add_argument("--scheduler", help="dask: scheduler address (default: a local cluster)")
    c.add_argument("--resume", action="store_true", help="skip episodes already in results.csv")
    c.add_argument("--lm", default="embedded",
                   help="reasoner(s), comma-separated; with several, rows are labelled agent@lm")
    c.add_argument("--no-cache", action="store_true")
    c.add_argument("--steps", type=int, help="skill steps per episode (default: the scenario's)")
    c.add_argument("--out", required=True)
    c.add_argument("--quiet", action="store_true")
    c.set_defaults(func=cmd_compare)
    lg = sub.add_parser("logs", help="inspect recorded episodes (MCAP)")
    ls = lg.add_subparsers(dest="logs_command", required=True)
    x = ls.add_parser("info", help="duration, channels, schemas, episode metadata and outcome")
    x.add_argument("file")
    x = ls.add_parser("cat", help="print messages")
    x.add_argument("file")
    x.add_argument("--topics", help="comma-separated topics")
    x.add_argument("--start", type=float, help="simulated seconds, inclusive")
    x.add_argument("--end", type=float, help="simulated seconds, exclusive")
    x.add_argument("--format", default="text", choices=["text", "ndjson"])
    x = ls.add_parser("events", help="the timeline of task events")
    x.add_argument("file")
    x = ls.add_parser("metrics", help="SR, PS and censored PS recomputed from the task events")
    x.add_argument("target", help="an .mcap file or a folder of them")
    x.add_argument("--json", action="store_true")
    x = ls.add_parser("recover", help="make a crashed file whole (exit 3 if a tail was dropped)")
    x.add_argument("input")
    x.add_argument("-o", "--output", required=True)
    x = ls.add_parser("doctor", help="structure, schema validation of a sample, log_time order")
    x.add_argument("file")
    x = ls.add_parser("render", help="draw an episode to OUT.gif or OUT.mp4 (no display needed)")
    x.add_argument("file")
    x.add_argument("-o", "--output", required=True, help="OUT.gif or OUT.mp4")
    x.add_argument("--fps", type=float, default=4.0)
    x.add_argument("--size", default="800x800", help="WxH in pixels")
    x.add_argument("--follow", default="ego", choices=["ego", "none"])
    x.add_argument("--start", type=float, help="simulated seconds, inclusive")
    x.add_argument("--end", type=float, help="simulated seconds, inclusive")
    x = ls.add_parser("diff", help="the first message where two episodes differ")
    x.add_argument("a")
    x.add_argument("b")
    lg.set_defaults(func=cmd_logs)
    return p


def main(argv: list[str] | None = None) -> int:
    import signal

    parser = build_parser()
    args = parser.parse_args(argv)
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
