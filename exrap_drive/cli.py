"""The exrap-drive command line. Exit codes: 0 done, 1 a run failed, 2 bad input."""

from __future__ import annotations

import argparse
import sys
import time
import traceback
from pathlib import Path

from exrap_drive.errors import InputError


def _default_out(scenario_path: Path, name: str) -> Path:
    """logs/ beside the scenarios/ folder a scenario sits in, else beside the scenario."""
    parent = scenario_path.resolve().parent
    root = parent.parent if parent.name == "scenarios" else parent
    return root / "logs" / name


def cmd_run(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.runner import (fmt, prepare, progress_printer, run_episode,
                                                summarize, write_json)
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(args.scenario)
    if args.steps is not None:
        if args.steps < 1:
            raise InputError(f"--steps must be >= 1, got {args.steps}")
        from dataclasses import replace

        sc = replace(sc, steps=args.steps)
    agent = args.agent or sc.agent
    schedule = args.schedule or sc.schedule
    if args.seed is not None:
        seeds = [args.seed]
    else:
        n = args.seeds if args.seeds is not None else sc.seeds
        if n < 1:
            raise InputError(f"--seeds must be >= 1, got {n}")
        seeds = list(range(n))
    if args.gui:
        if sc.env != "drive":
            raise InputError("--gui is for drive scenarios (it runs sumo-gui through TraCI)")
        from dataclasses import replace

        sc = replace(sc, traffic={**sc.traffic, "gui": True})
    rc = prepare(sc, agent, schedule)
    out = Path(args.out) if args.out else _default_out(Path(args.scenario),
                                                       f"{Path(args.scenario).stem}-{agent}-{schedule}")
    out.mkdir(parents=True, exist_ok=True)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    say(f"{agent} on {sc.env}{'/' + sc.profile if sc.env == 'home' else ''}, schedule {schedule}, "
        f"scale {sc.scale}, {sc.steps} steps, seeds {seeds[0]}..{seeds[-1]} -> {out}")
    episodes = []
    failed = 0
    for seed in seeds:
        t0 = time.perf_counter()
        path = out / f"{agent}-{schedule}-seed{seed}.mcap"
        try:
            ep = run_episode(rc, agent, schedule, seed, path, progress=progress_printer(seed, args.quiet))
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
    write_json(out / "summary.json", summary)
    ci = lambda m, c, pct=False: fmt(m, pct) + ("" if c is None else f" ± {fmt(c, pct)}")  # noqa: E731
    print(f"{agent}: SR {ci(summary['sr_mean'], summary['sr_ci95'], True)}  "
          f"PS {ci(summary['ps_mean'], summary['ps_ci95'])}  "
          f"PS* {ci(summary['ps_censored_mean'], summary['ps_censored_ci95'])}  "
          f"over {len(episodes)} seed(s); summary: {out / 'summary.json'}")
    return 1 if failed else 0


def cmd_demos(args: argparse.Namespace) -> int:
    from exrap_drive.experiments.demos import generate_demos

    path = generate_demos(args.env, profile=args.profile, out=Path(args.out) if args.out else None,
                          network=args.network, quiet=args.quiet)
    print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="exrap-drive", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a scenario: one agent, one schedule, one or more seeds")
    r.add_argument("scenario", help="scenario TOML file")
    r.add_argument("--agent", help="agent name (default: the scenario's)")
    r.add_argument("--schedule", help="schedule name: low, medium, high or one from the scenario")
    g = r.add_mutually_exclusive_group()
    g.add_argument("--seeds", type=int, help="run seeds 0..N-1")
    g.add_argument("--seed", type=int, help="run this one seed")
    r.add_argument("--steps", type=int, help="skill steps per episode")
    r.add_argument("--out", help="output folder (default: logs/<scenario>-<agent>-<schedule>)")
    r.add_argument("--quiet", action="store_true", help="print the summary only")
    r.add_argument("--gui", action="store_true",
                   help="drive: the same episode through TraCI and sumo-gui (needs a display)")
    r.set_defaults(func=cmd_run)
    d = sub.add_parser("demos", help="(re)generate the expert dataset from the oracle")
    d.add_argument("--env", choices=["home", "drive"], required=True)
    d.add_argument("--profile", default="virtualhome", choices=["virtualhome", "alfred"])
    d.add_argument("--network", help="drive: network folder (default: networks/grid5x5)")
    d.add_argument("--out", help="output file (default: the packaged dataset)")
    d.add_argument("--quiet", action="store_true")
    d.set_defaults(func=cmd_demos)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"exrap-drive: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("exrap-drive: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
