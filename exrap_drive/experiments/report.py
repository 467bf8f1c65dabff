"""`report.html`: one self-contained page for a compare folder, to read and to share.

No network requests: styles inline, every image inline as a data: URI (PNG plots, GIF films),
no scripts. It holds the command, the machine, the date and the version; the metric legend;
the tables; every plot; the paired differences against exrap in words; one small film per
agent of its first episode at the most non-stationary schedule (optional); and links to the
MCAP files (relative to the folder, so the folder can be moved or zipped as a whole).
`exrap-drive report DIR` rebuilds it from an existing folder (results.csv and summary.json).
"""

from __future__ import annotations

import base64
import html
import json
import re
import sys
from pathlib import Path
from typing import Any

from exrap_drive.errors import InputError
from exrap_drive.safeio import atomic_write_text, failed, real_folder

GIF_SIZE = (320, 320)
GIF_FPS = 3.0
GIF_MAX_FRAMES = 30

CSS = """
body { font-family: -apple-system, 'Segoe UI', Helvetica, Arial, sans-serif; margin: 0 auto; max-width: 1320px;
       padding: 18px 28px 60px; color: #1d232a; background: #fbfbfc; line-height: 1.45; }
h1 { font-size: 1.6em; margin: 0.2em 0 0.4em; } h2 { border-bottom: 2px solid #d8dde3; padding-bottom: 4px;
     margin-top: 1.8em; font-size: 1.25em; }
code, pre { font-family: Menlo, Consolas, 'DejaVu Sans Mono', monospace; font-size: 0.9em; }
pre { background: #eef1f4; padding: 8px 10px; border-radius: 6px; white-space: pre-wrap; overflow-wrap: anywhere;
      margin: 0; }
table.meta { width: 100%; table-layout: fixed; } table.meta th { width: 130px; }
table { border-collapse: collapse; margin: 8px 0 14px; font-size: 0.92em; background: white; }
th, td { border: 1px solid #d4d9df; padding: 4px 9px; text-align: left; vertical-align: top; }
th { background: #e9edf2; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.bound td { color: #5b6470; font-style: italic; }
.iv { color: #5b6470; font-size: 0.88em; } .wide { overflow-x: auto; }
.note { color: #4a5562; font-size: 0.92em; } .warn { color: #8a4b00; font-weight: 600; }
figure { margin: 10px 0 22px; } figure img { max-width: 100%; border: 1px solid #d4d9df; background: white; }
figcaption { color: #4a5562; font-size: 0.9em; margin-top: 4px; }
.films { display: grid; gap: 14px; } .films figure { margin: 0; } .films figure img { width: 100%; height: auto; }
ul.diffs li { font-family: Menlo, Consolas, 'DejaVu Sans Mono', monospace; font-size: 0.9em; margin: 2px 0; }
.better { color: #0b6b2f; } .worse { color: #a3261b; }
"""


def _e(x: Any) -> str:
    return html.escape(str(x), quote=True)


def _data_uri(path: Path, mime: str) -> str:
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _md_table_to_html(block: str) -> str:
    """One table of table.md (caption lines, then the pipe table) as HTML."""
    lines = [ln for ln in block.splitlines()]
    caption = [ln for ln in lines if ln.strip() and not ln.startswith("|")]
    rows = [ln for ln in lines if ln.startswith("|")]
    out = [f"<p class='note'>{_e(c)}</p>" if not c.startswith("With fewer") else f"<p class='warn'>{_e(c)}</p>"
           for c in caption]
    if not rows:
        return "\n".join(out)

    def cells(line: str) -> list[str]:
        return [c.strip() for c in line.strip().strip("|").split("|")]

    def cell_html(text: str) -> str:
        t = _e(text)
        # the interval under its mean, smaller: nine numeric columns then fit the page
        t = re.sub(r" (\[[-0-9., ]+\])", r"<br><span class='iv'>\1</span>", t)
        return re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", t)

    head = cells(rows[0])
    out.append("<div class='wide'><table><thead><tr>" + "".join(f"<th>{_e(h)}</th>" for h in head)
               + "</tr></thead><tbody>")
    for line in rows[2:]:
        cs = cells(line)
        cls = " class='bound'" if "(reference)" in cs[0] else ""
        out.append(f"<tr{cls}><td>{_e(cs[0])}</td>" + "".join(f"<td class='num'>{cell_html(c)}</td>" for c in cs[1:])
                   + "</tr>")
    out.append("</tbody></table></div>")
    return "\n".join(out)


def highest_schedule(summary: dict) -> str:
    """The most non-stationary schedule of the sweep (the most toggles per step)."""
    schedules = summary["schedules"]
    specs = summary.get("schedule_specs") or {}

    def rate(s: str) -> float:
        sp = specs.get(s) or {}
        if sp.get("period"):
            return 1.0 / sp["period"]
        if sp.get("rate"):
            return float(sp["rate"])
        return -1.0

    if not any(rate(s) >= 0 for s in schedules):
        return schedules[-1]
    return max(schedules, key=lambda s: (rate(s), schedules.index(s)))


def _rel(path: str, out: Path) -> str:
    p = Path(path)
    try:
        return p.resolve().relative_to(out.resolve()).as_posix()
    except (ValueError, OSError, RuntimeError):
        return p.as_posix()


def _link(path: str, out: Path, text: str | None = None) -> str:
    """A link to a file inside the folder, by a relative path; anything else (another place, a
    `javascript:` or `http:` address planted in a shared results.csv) is shown as text only."""
    import urllib.parse

    rel = _rel(path, out)
    label = _e(text if text is not None else rel)
    inside = (not rel.startswith(("/", "../")) and rel != ".." and not urllib.parse.urlsplit(rel).scheme
              and ":" not in rel.split("/")[0] and (out / rel).resolve().is_relative_to(out.resolve()))
    return f"<a href='{_e(urllib.parse.quote(rel))}'>{label}</a>" if inside else label


def film_episodes(summary: dict, rows: list[dict]) -> list[dict]:
    """Per agent, its first episode (lowest seed, first scale) at the highest schedule."""
    sch = highest_schedule(summary)
    scale = summary["scales"][0]
    out = []
    for a in summary["agents"]:
        eps = [r for r in rows if r["agent"] == a and r["schedule"] == sch and int(r["scale"]) == int(scale)
               and r["status"] == "ok" and r.get("mcap")]
        if eps:
            out.append(min(eps, key=lambda r: int(r["seed"])))
    return out


def films_folder(out: Path) -> Path:
    """out/films as a folder of this folder: a link planted at that name is removed (the link,
    never its target), so no film is written through it."""
    d = out / "films"
    if d.is_symlink():
        try:
            d.unlink()
        except OSError as exc:
            raise failed(d, exc) from exc
    return real_folder(d)


def render_films(out: Path, summary: dict, rows: list[dict], quiet: bool = True) -> list[tuple[dict, Path]]:
    """Small GIFs (first GIF_MAX_FRAMES steps) into out/films/; returns (row, gif) pairs."""
    from exrap_drive.recording.render import render_log

    films = []
    for r in film_episodes(summary, rows):
        mcap = Path(r["mcap"])
        if not mcap.is_absolute():
            mcap = out / mcap
        if not mcap.is_file():
            continue
        gif = films_folder(out) / f"{Path(r['mcap']).stem}.gif"
        try:
            render_log(mcap, gif, GIF_FPS, GIF_SIZE, "auto", max_frames=GIF_MAX_FRAMES)
        except Exception as exc:  # noqa: BLE001 (a film that cannot be drawn must not lose the report)
            print(f"report: no film for {r['agent']}: {exc}", file=sys.stderr)
            continue
        films.append((r, gif))
    return films


def _provenance_html(summary: dict) -> str:
    pv = summary.get("provenance") or {}
    m = pv.get("machine") or {}
    machine = ", ".join(x for x in (
        m.get("host") and f"host {m['host']}", m.get("platform"),
        m.get("cpus") and f"{m['cpus']} CPUs", m.get("memory_gib") and f"{m['memory_gib']} GiB memory",
        m.get("processor"), m.get("python") and f"Python {m['python']}") if x) or "not recorded"
    version = pv.get("version") or "not recorded"
    if pv.get("commit"):
        version += f" (commit {pv['commit']})"
    wall = summary.get("wall_s")
    n_ok = summary.get("_n_ok")
    rows = [
        ("command", f"<pre>{_e(pv.get('command') or 'not recorded')}</pre>"),
        ("machine", _e(machine)),
        ("date", _e(pv.get("date") or "not recorded")),
        ("exrap-drive", _e(version)),
        ("scenario", _e(summary.get("scenario", ""))),
        ("episodes", _e(f"{n_ok} finished, {summary.get('failed', 0)} failed"
                        + (", interrupted" if summary.get("interrupted") else "")
                        + (f"; {wall:.0f} s wall with {summary.get('jobs', 1)} job(s)"
                           f" ({summary.get('executor', 'local')})" if wall is not None else ""))),
        ("per episode", _e(f"{summary.get('steps', '?')} skill steps; schedules "
                           + ", ".join(summary["schedules"]) + "; scales " + ", ".join(map(str, summary["scales"]))
                           + "; " + _seeds(summary.get("seeds", 1)))),
    ]
    return "<table class='meta'>" + "".join(f"<tr><th>{k}</th><td>{v}</td></tr>" for k, v in rows) + "</table>"


def build_html(out: Path, summary: dict, rows: list[dict], films: list[tuple[dict, Path]],
               gifs_wanted: bool) -> str:
    from exrap_drive.experiments.runner import METRICS_LEGEND
    from exrap_drive.experiments.tables import paired_differences, render_fleet_table, render_table

    name = (summary.get("scenario_info") or {}).get("name") or Path(summary.get("scenario", "compare")).stem
    parts = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
             f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
             f"<title>exrap-drive compare: {_e(name)}</title><style>{CSS}</style></head><body>",
             f"<h1>exrap-drive compare: {_e(name)}</h1>",
             _provenance_html(summary),
             "<h2>What the numbers mean</h2>",
             f"<p>{_e(METRICS_LEGEND)}.</p>",
             f"<p class='note'>95% intervals: SR {_e(summary.get('sr_interval', ''))}; PS "
             f"{_e(summary.get('ps_interval', 'Student-t over seeds'))}. Seeds are the replicates (each draws "
             "its own instructions, world and traffic). The references are never bolded: oracle is greedy "
             "with the true state (it serves the open task nearest completion), a reference and not an "
             "upper bound on every seed set, and its PS is no lower bound (an agent that finishes only "
             "nearby tasks has a small PS: read PS* beside it); random is a floor.</p>",
             "<h2>Tables</h2>"]
    for scale in summary["scales"]:
        parts.append(_md_table_to_html(render_table(summary, scale)))
    if summary.get("fleets"):
        parts.append("<h2>Fleet sizes</h2><p class='note'>Rows <code>agent×N</code> ran N vehicles in one world: "
                     "exrap shares one memory and coordinates (tasks assigned, exploration spread), exrap-shared "
                     "shares the memory only, exrap-independent and the baselines share nothing (README: Fleets)."
                     "</p>")
        for scale in summary["scales"]:
            parts.append(_md_table_to_html(render_fleet_table(summary, scale)))
    parts.append("<h2>Paired differences against exrap</h2>")
    diffs = paired_differences(summary)
    if diffs:
        parts.append("<p class='note'>SR of exrap minus SR of the other agent, in points of %, over the seeds both "
                     "ran (mean and Student-t 95% interval of the per-seed differences). Positive: exrap did "
                     "better.</p><ul class='diffs'>")
        for d in diffs:
            cls = "better" if " better" in d else "worse" if " worse" in d else ""
            parts.append(f"<li class='{cls}'>{_e(d)}</li>")
        parts.append("</ul>")
    else:
        parts.append("<p class='note'>None: exrap is not in the sweep, or it is the only agent.</p>")
    parts.append("<h2>Plots</h2>")
    pngs = sorted(out.glob("sr_ps_scale*.png")) + sorted(p for p in out.glob("*.png")
                                                         if not p.name.startswith("sr_ps_scale"))
    captions = {"exploration.png": "Where the agents went, from their logs.",
                "exploration_fleet.png": "Where each vehicle of each agent's largest fleet went, from the logs."}
    captions |= {p.name: "SR, PS* and call-finding latency* against fleet size: mean over seeds with 95% "
                         "interval bars." for p in out.glob("fleet_scale*.png")}
    for p in pngs:
        cap = captions.get(p.name, "SR and PS per schedule: mean over seeds with 95% interval bars.")
        parts.append(f"<figure><img alt='{_e(p.name)}' src='{_data_uri(p, 'image/png')}'>"
                     f"<figcaption>{_e(p.name)}: {_e(cap)}</figcaption></figure>")
    if not pngs:
        parts.append("<p class='note'>No plots in this folder.</p>")
    parts.append("<h2>First episode of each agent at the most non-stationary schedule</h2>")
    if films:
        parts.append(f"<p class='note'>Schedule {_e(highest_schedule(summary))}, lowest seed; the first "
                     f"{GIF_MAX_FRAMES} skill steps at most, {GIF_FPS:g} frames per second, drawn from the MCAP "
                     "by <code>exrap-drive logs render</code>.</p>"
                     f"<div class='films' style='grid-template-columns: repeat({film_columns(len(films))}, "
                     f"minmax(0, {GIF_SIZE[0] + 10}px))'>")
        for r, gif in films:
            mcap = _rel(r["mcap"], out)
            parts.append(f"<figure><img alt='{_e(r['agent'])}' src='{_data_uri(gif, 'image/gif')}'>"
                         f"<figcaption><b>{_e(r['agent'])}</b>, {_e(r['schedule'])}, seed {_e(r['seed'])}: "
                         f"SR {_pct(r.get('sr'))}; {_link(r['mcap'], out, Path(mcap).name)}</figcaption></figure>")
        parts.append("</div>")
    else:
        why = ("none could be drawn" if gifs_wanted else
               "the sweep was interrupted; <code>exrap-drive report DIR</code> draws them" if summary.get("interrupted")
               else "made with --no-gifs")
        parts.append(f"<p class='note'>No films: {why}.</p>")
    parts.append("<h2>Episodes and their MCAP files</h2>")
    parts.append("<p class='note'>Each link is the episode's recording (open it in Foxglove, or "
                 "<code>exrap-drive logs info FILE</code>); paths are relative to this folder.</p>")
    parts.append("<table><thead><tr><th>agent</th><th>schedule</th><th>scale</th><th>seed</th><th>SR</th>"
                 "<th>completed / instances</th><th>PS</th><th>PS*</th><th>status</th><th>MCAP</th></tr></thead>"
                 "<tbody>")
    order = {a: i for i, a in enumerate(summary["agents"])}
    sch_order = {s: i for i, s in enumerate(summary["schedules"])}
    for r in sorted(rows, key=lambda r: (int(r["scale"]), order.get(r["agent"], 99), sch_order.get(r["schedule"], 99),
                                         int(r["seed"]))):
        link = ""
        if r.get("mcap"):
            link = _link(r["mcap"], out)
        status = _e(r["status"]) + (f": {_e(r.get('error', ''))}" if r["status"] != "ok" else "")
        parts.append(f"<tr><td>{_e(r['agent'])}</td><td>{_e(r['schedule'])}</td><td class='num'>{_e(r['scale'])}</td>"
                     f"<td class='num'>{_e(r['seed'])}</td><td class='num'>{_pct(r.get('sr'))}</td>"
                     f"<td class='num'>{_e(r.get('completed', ''))} / {_e(r.get('instances', ''))}</td>"
                     f"<td class='num'>{_num(r.get('ps'))}</td><td class='num'>{_num(r.get('ps_censored'))}</td>"
                     f"<td>{status}</td><td>{link}</td></tr>")
    parts.append("</tbody></table>")
    parts.append("<p class='note'>Also in this folder: results.csv (one row per episode), summary.json (the cells "
                 "above with their intervals), table.md.</p></body></html>")
    return "\n".join(parts) + "\n"


def film_columns(n: int, most: int = 4) -> int:
    """Films per row: rows as even as can be (4 films in one row, 7 as 4 + 3, 16 as 4 x 4), never
    more than `most` (a 320-px film stays legible at a page width of 1320 px)."""
    rows = -(-n // most)
    return max(1, -(-n // rows))


def _pct(v) -> str:
    try:
        return f"{100 * float(v):.1f}%"
    except (TypeError, ValueError):
        return "n/a"


def _num(v) -> str:
    try:
        return f"{float(v):.2f}"
    except (TypeError, ValueError):
        return "n/a"


def write_report(out: Path, summary: dict, rows: list[dict], gifs: bool = True, quiet: bool = False) -> Path:
    """Write out/report.html (and out/films/*.gif unless gifs is False)."""
    films = render_films(out, summary, rows) if gifs else []
    summary = {**summary, "_n_ok": sum(r["status"] == "ok" for r in rows)}
    path = out / "report.html"
    atomic_write_text(path, build_html(out, summary, rows, films, gifs))  # never through a link
    if not quiet:
        print(f"report: {path}", file=sys.stderr)
    return path


def rebuild(folder: str | Path, gifs: bool = True, quiet: bool = False) -> Path:
    """`exrap-drive report DIR`: the cells again from results.csv (so an older summary.json gets
    today's intervals), the plots again where the scenario can still be read, then the page."""
    from exrap_drive.experiments.plots import plots
    from exrap_drive.experiments.results import read_results, summarize
    from exrap_drive.experiments.tables import render_fleet_table, render_table

    out = Path(folder)
    if not (out / "results.csv").is_file() or not (out / "summary.json").is_file():
        raise InputError(f"{out} is not a compare folder: it needs results.csv and summary.json")
    from exrap_drive.experiments.schema import SchemaError, check_summary_file

    if (out / "summary.json").stat().st_size > 64 << 20:
        raise InputError(f"{out / 'summary.json'}: larger than a summary grows (64 MiB)")
    try:
        old = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    except (ValueError, RecursionError) as exc:
        raise InputError(f"{out / 'summary.json'}: not JSON: {str(exc)[:120]}") from None
    try:
        check_summary_file(old, str(out / "summary.json"))
    except SchemaError as exc:
        raise InputError(str(exc)) from None
    rows = read_results(out / "results.csv")
    for r in rows:  # a folder moved or unpacked elsewhere: its logs are in logs/
        if r.get("mcap") and not Path(r["mcap"]).is_file() and (out / "logs" / Path(r["mcap"]).name).is_file():
            r["mcap"] = str(out / "logs" / Path(r["mcap"]).name)
    summary = {**old, **summarize(rows, old["agents"], old["schedules"], [int(s) for s in old["scales"]])}
    if "schedule_specs" not in summary or "scenario_info" not in summary:
        try:
            from exrap_drive.experiments.scenario import load_scenario

            sc = load_scenario(summary["scenario"])
            summary.setdefault("schedule_specs", {s: sc.schedules[s].describe() for s in summary["schedules"]
                                                  if s in sc.schedules})
            summary.setdefault("scenario_info", {"name": sc.name or Path(summary["scenario"]).stem, "env": sc.env,
                                                 "network": str(sc.network) if sc.network else None})
        except Exception:  # noqa: BLE001 (the scenario moved: the page still builds)
            pass
    try:
        plots(summary, rows, out, summary.get("scenario", ""))
    except Exception as exc:  # noqa: BLE001 (keep the PNGs already there)
        print(f"report: plots kept as they were ({type(exc).__name__}: {exc})", file=sys.stderr)
    tables = [render_table(summary, sc) for sc in summary["scales"]]
    if summary.get("fleets"):
        tables += [render_fleet_table(summary, sc) for sc in summary["scales"]]
    atomic_write_text(out / "table.md", "\n\n".join(tables) + "\n")
    return write_report(out, summary, rows, gifs=gifs, quiet=quiet)


def _seeds(seeds: int | list[int]) -> str:
    """A sweep's seeds (a count in older summaries, else the list) as text."""
    from exrap_drive.experiments.tables import seed_text

    return seed_text(list(range(seeds)) if isinstance(seeds, int) else list(seeds))

