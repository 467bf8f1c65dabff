"""Writing a sweep's tables: the Markdown table per scale (table.md, the README's tables, the
report's), and the paired differences against exrap in words."""

from __future__ import annotations

from exrap_drive.experiments.plan import FLEET_MARK, fleet_of
from exrap_drive.experiments.stats import FEW_SEEDS, SR_INTERVAL, separated

# The references, never bolded: oracle (greedy with the true state: it serves the open task
# nearest completion; not an optimal policy, so not an upper bound on every seed set, and its
# PS is no lower bound) and random (a floor). Labelled "(reference)" in the tables.
BOUNDS = ("oracle", "random")


def is_reference(label: str) -> bool:
    """oracle and random, on a fleet axis too (`oracle×3`)."""
    return fleet_of(label)[0] in BOUNDS


def _fmt(m, lo, hi, pct=False):
    """`mean [lo, hi]`; SR in % (its ends in points of %), PS in skill steps."""
    if m is None:
        return "n/a"
    if pct:
        s = f"{100 * m:.1f}%"
        return s if lo is None else f"{s} [{100 * lo:.1f}, {100 * hi:.1f}]"
    return f"{m:.2f}" if lo is None else f"{m:.2f} [{lo:.2f}, {hi:.2f}]"


def _best(cands: list[dict], key: str, higher: bool) -> dict | None:
    """The cell to bold in a column: the best mean; with fewer than FEW_SEEDS seeds, only if its
    interval separates from every other candidate's (else None)."""
    cands = [c for c in cands if c[f"{key}_mean"] is not None]
    if not cands:
        return None
    best = (max if higher else min)(cands, key=lambda c: c[f"{key}_mean"])
    if min(c["n"] for c in cands) >= FEW_SEEDS:
        return best
    iv = lambda c: (c[f"{key}_ci95_lo"], c[f"{key}_ci95_hi"])  # noqa: E731
    others = [c for c in cands if c is not best]
    return best if others and all(separated(iv(best), iv(c)) for c in others) else None


def table_caption(summary: dict, scale: int) -> list[str]:
    cells = [c for c in summary["cells"] if c["scale"] == scale]
    n = max((c["n"] for c in cells), default=0)
    lines = [f"Scale {scale}: mean [95% interval] over {n} seed{'s' if n != 1 else ''}; SR in % "
             f"({summary.get('sr_interval', SR_INTERVAL)}), PS and PS* in skill steps (Student-t over seeds; "
             "PS* counts the unfinished instances at their elapsed steps); best in bold, references "
             "(oracle: greedy with the true state; random) aside"]
    if cells and min(c["n"] for c in cells) < FEW_SEEDS:
        lines.append(f"With fewer than {FEW_SEEDS} seeds the intervals are wide: a cell is bold only "
                     "when its interval separates from every other non-reference agent's.")
    return lines


def render_table(summary: dict, scale: int) -> str:
    """Rows: agents; per schedule SR, PS and PS* as `mean [lo, hi]`. The best value of each column
    among the non-references in bold (with fewer than 5 seeds only where intervals separate)."""
    cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == scale}
    schedules, agents = summary["schedules"], summary["agents"]
    n_max = max((c["n"] for c in cells.values()), default=0)
    best = {}
    for sch in schedules:
        cand = [cells[(a, sch)] for a in agents if (a, sch) in cells and not is_reference(a)]
        best[sch] = (_best(cand, "sr", True), _best(cand, "ps", False), _best(cand, "ps_censored", False))
    head = "| Agent | " + " | ".join(f"{s} SR (↑) | {s} PS (↓) | {s} PS* (↓)" for s in schedules) + " |"
    lines = [*table_caption(summary, scale), "", head, "|" + "---|" * (1 + 3 * len(schedules))]
    for a in agents:
        row = [a + (" (reference)" if is_reference(a) else "")]
        for sch in schedules:
            c = cells.get((a, sch))
            if c is None:
                row += ["", "", ""]
                continue
            sr = _fmt(c["sr_mean"], c["sr_ci95_lo"], c["sr_ci95_hi"], True)
            ps = _fmt(c["ps_mean"], c["ps_ci95_lo"], c["ps_ci95_hi"])
            psc = _fmt(c.get("ps_censored_mean"), c.get("ps_censored_ci95_lo"), c.get("ps_censored_ci95_hi"))
            if c is best[sch][0]:
                sr = f"**{sr}**"
            if c is best[sch][1]:
                ps = f"**{ps}**"
            if c is best[sch][2]:
                psc = f"**{psc}**"
            if c["n"] != n_max:
                sr += f" (n={c['n']})"
            row += [sr, ps, psc]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def paired_differences(summary: dict) -> list[str]:
    """The paired differences against exrap, readable: "exrap - saycan at high: +12.3 points
    [4.1, 20.5] (2 seeds)" (SR, exrap minus the other agent, in points of %)."""
    out = []
    multi_scale = len(summary["scales"]) > 1
    for c in summary["cells"]:
        m = c.get("sr_diff_vs_exrap")
        if m is None:
            continue
        where = c["schedule"] + (f", scale {c['scale']}" if multi_scale else "")
        fleet = fleet_of(c["agent"])[1]
        ex = "exrap" if fleet is None else f"exrap{FLEET_MARK}{fleet}"
        lo, hi = c.get("sr_diff_ci95_lo"), c.get("sr_diff_ci95_hi")
        pts = lambda x: round(-100 * x, 1) + 0.0  # noqa: E731 (exrap minus the agent; no "-0.0")
        iv = "" if lo is None else f" [{pts(hi):.1f}, {pts(lo):.1f}]"
        n = c.get("sr_diff_n", c["n"])
        if m == 0 and (lo is None or lo == hi == 0):
            # every paired seed gave the same SR: an interval [0.0, 0.0] would read as a measurement
            out.append(f"{ex} - {c['agent']} at {where}: identical in every seed ({n} paired seed"
                       f"{'s' if n != 1 else ''})")
            continue
        verdict = ""
        if lo is not None:
            verdict = (f"; excludes 0: {ex} better" if hi < 0 else f"; excludes 0: {ex} worse" if lo > 0
                       else "; includes 0")
        out.append(f"{ex} - {c['agent']} at {where}: {pts(m):+.1f} points{iv} "
                   f"({n} paired seed{'s' if n != 1 else ''}{verdict})")
    return out


def render_fleet_table(summary: dict, scale: int) -> str:
    """A fleet axis's own table: per agent and fleet size, per schedule the call-finding latency
    (skills from a condition becoming true to the first sight of it by any vehicle; unseen
    instances counted, censored, with the skills they stayed unseen) and the idle share (skills
    chosen with nothing due and nothing uncertain in reach; agents that report values only)."""
    cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == scale}
    schedules = summary["schedules"]
    head = "| Agent | Vehicles | " + " | ".join(f"{s} SR (↑) | {s} find latency* (↓) | {s} idle share"
                                               for s in schedules) + " |"
    lines = [f"Fleet sizes at scale {scale}: mean [95% interval] over seeds; find latency* in skills "
             "(censored: an instance no vehicle saw counts with the skills it stayed unseen); idle share: "
             "skills chosen with E_t empty and v_R 0 for every skill (n/a: the agent reports no values)",
             "", head, "|" + "---|" * (2 + 3 * len(schedules))]
    rows = sorted({a for a, _ in cells}, key=lambda a: (summary["agents"].index(a), ))
    for a in rows:
        base, n = fleet_of(a)
        row = [base + (" (reference)" if is_reference(a) else ""), str(n if n is not None else 1)]
        for sch in schedules:
            c = cells.get((a, sch))
            if c is None:
                row += ["", "", ""]
                continue
            row += [_fmt(c["sr_mean"], c["sr_ci95_lo"], c["sr_ci95_hi"], True),
                    _fmt(c.get("find_latency_censored_mean"), c.get("find_latency_censored_ci95_lo"),
                         c.get("find_latency_censored_ci95_hi")),
                    _fmt(c.get("idle_share_mean"), None, None, True)]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def seed_text(seeds: list[int]) -> str:
    seeds = sorted(set(seeds))
    if not seeds:
        return "no seeds"
    if seeds == list(range(seeds[0], seeds[-1] + 1)) and len(seeds) > 2:
        return f"seeds {seeds[0]}-{seeds[-1]}"
    return "seed" + ("s " if len(seeds) > 1 else " ") + ", ".join(map(str, seeds))
