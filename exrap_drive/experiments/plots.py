"""Writing a sweep's plots: SR and PS per schedule (sr_ps_scale<S>.png) and where each agent
went (exploration.png, from the logs). matplotlib is imported only here, when a plot is drawn."""

from __future__ import annotations

import io
from pathlib import Path

from exrap_drive.experiments.plan import fleet_of
from exrap_drive.experiments.tables import is_reference, seed_text
from exrap_drive.safeio import atomic_write_bytes


def _schedule_label(name: str, spec: dict | None) -> str:
    if not spec:
        return name
    if spec.get("period"):
        return f"{name}\n(every {spec['period']})"
    return f"{name}\n(p={spec['rate']:g}/step)"


def _title_name(summary: dict) -> str:
    info = summary.get("scenario_info") or {}
    name = info.get("name") or Path(summary.get("scenario", "")).stem or "compare"
    env = info.get("env")
    return f"{name} ({env})" if env and env != name else name


def plots(summary: dict, rows: list[dict], out: Path, scenario: str) -> list[Path]:
    """sr_ps_scale<S>.png per scale (SR in % and PS, mean with 95% interval bars, one legend)
    and exploration.png. Returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    schedules, agents = summary["schedules"], summary["agents"]
    specs = summary.get("schedule_specs") or {}
    cmap = plt.get_cmap("tab20" if len(agents) > 10 else "tab10")
    colours = {a: cmap(i % cmap.N) for i, a in enumerate(agents)}
    written = []
    for sc in summary["scales"]:
        cells = {(c["agent"], c["schedule"]): c for c in summary["cells"] if c["scale"] == sc}
        ns = sorted({c["n"] for c in cells.values()})
        n_text = f"{ns[-1]} seeds" if len(ns) == 1 else f"{ns[0]}-{ns[-1]} seeds"
        fig, axes = plt.subplots(1, 2, figsize=(12.5, 4.8), layout="constrained")
        width = min(0.7, 0.09 * len(agents))
        handles = []
        for i, a in enumerate(agents):
            dx = (i - (len(agents) - 1) / 2) * (width / max(len(agents) - 1, 1))
            bound = is_reference(a)
            for ax, key, k in ((axes[0], "sr", 100.0), (axes[1], "ps", 1.0)):
                xs, ys, lo, hi = [], [], [], []
                for j, s in enumerate(schedules):
                    c = cells.get((a, s))
                    if c is None or c[f"{key}_mean"] is None:
                        continue
                    m = c[f"{key}_mean"] * k
                    xs.append(j + dx)
                    ys.append(m)
                    lo.append(m - (c[f"{key}_ci95_lo"] * k if c[f"{key}_ci95_lo"] is not None else m))
                    hi.append((c[f"{key}_ci95_hi"] * k if c[f"{key}_ci95_hi"] is not None else m) - m)
                if not xs:
                    continue
                h = ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", ms=5 if a == "exrap" else 4, capsize=3,
                                color=colours[a], linewidth=2.6 if a == "exrap" else 1.2,
                                linestyle="--" if bound else "-", elinewidth=1.0, alpha=0.95, label=a)
                if ax is axes[0]:
                    handles.append(h)
        axes[0].set_ylabel("SR [% of task instances completed]  (higher is better)")
        axes[0].set_ylim(-2, 102)
        axes[1].set_ylabel("PS [skill steps from onset to completion]  (lower is better)")
        # A bound's huge PS interval (random: two completions) must not squash the others.
        ps = [c for c in cells.values() if c["ps_mean"] is not None]
        top = max([c["ps_mean"] for c in ps] + [c["ps_ci95_hi"] for c in ps
                                                if c["ps_ci95_hi"] is not None and not is_reference(c["agent"])],
                  default=1.0) * 1.12
        axes[1].set_ylim(0, top)
        cut = sorted({c["agent"] for c in ps if (c["ps_ci95_hi"] or 0) > top})
        if cut:
            axes[1].text(0.99, 0.98, "interval runs past the top: " + ", ".join(cut), transform=axes[1].transAxes,
                         ha="right", va="top", fontsize=8, color="#555555")
        for ax, title in zip(axes, ("success rate (SR)", "pending steps (PS)")):
            ax.set_xticks(range(len(schedules)), [_schedule_label(s, specs.get(s)) for s in schedules])
            ax.set_xlim(-0.6, len(schedules) - 0.4)
            ax.set_xlabel("non-stationarity schedule (a condition toggled every N skill steps)")
            ax.set_title(title)
            ax.grid(alpha=0.3)
        fig.legend(handles=handles, labels=[h.get_label() for h in handles], loc="outside right center",
                   title="agent (dashed: reference)", fontsize=9, title_fontsize=9, frameon=False)
        fig.suptitle(f"{_title_name(summary)}: scale {sc} (active instructions), {n_text} per point; "
                     "mean and 95% interval (SR: t over seeds clipped to [0, 100] %, at least Wilson)",
                     fontsize=10.5)
        path = out / f"sr_ps_scale{sc}.png"
        _save(fig, path)
        plt.close(fig)
        written.append(path)
    got = heatmaps(rows, out, agents, scenario, summary)
    written += [got] if got else []
    if summary.get("fleets"):
        written += fleet_plot(summary, out, plt, colours)
        got = heatmaps(rows, out, agents, scenario, summary, per_vehicle=True)
        written += [got] if got else []
    return written


def fleet_plot(summary: dict, out: Path, plt, colours) -> list[Path]:
    """fleet_scale<S>.png: SR, PS* and the call-finding latency* against fleet size, a line per
    agent and schedule (a marker per schedule, references dashed), mean with 95% interval bars."""
    written = []
    markers = ["o", "s", "^", "D"]
    for sc in summary["scales"]:
        cells = [c for c in summary["cells"] if c["scale"] == sc and c.get("fleet") is not None]
        if not cells:
            continue
        bases = list(dict.fromkeys(c["base_agent"] for c in cells))
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), layout="constrained")
        handles = []
        for key, k, ax, label in (("sr", 100.0, axes[0], "SR [%] (higher is better)"),
                                  ("ps_censored", 1.0, axes[1], "PS* [skill steps] (lower is better)"),
                                  ("find_latency_censored", 1.0, axes[2],
                                   "call-finding latency* [skills] (lower is better)")):
            for b in bases:
                for j, sch in enumerate(summary["schedules"]):
                    pts = sorted((c["fleet"], c) for c in cells if c["base_agent"] == b and c["schedule"] == sch
                                 and c.get(f"{key}_mean") is not None)
                    if not pts:
                        continue
                    xs = [n for n, _ in pts]
                    ys = [c[f"{key}_mean"] * k for _, c in pts]
                    lo = [y - (c[f"{key}_ci95_lo"] * k if c.get(f"{key}_ci95_lo") is not None else y)
                          for y, (_, c) in zip(ys, pts)]
                    hi = [(c[f"{key}_ci95_hi"] * k if c.get(f"{key}_ci95_hi") is not None else y) - y
                          for y, (_, c) in zip(ys, pts)]
                    colour = colours.get(pts[0][1]["agent"], "k")
                    h = ax.errorbar(xs, ys, yerr=[lo, hi], marker=markers[j % len(markers)], capsize=3,
                                    color=colour, linestyle="--" if is_reference(b) else "-",
                                    linewidth=2.4 if b == "exrap" else 1.3, label=f"{b}, {sch}")
                    if ax is axes[0]:
                        handles.append(h)
            ax.set_xlabel("vehicles in the fleet")
            ax.set_ylabel(label)
            ax.set_xticks(sorted({c["fleet"] for c in cells}))
            ax.grid(alpha=0.3)
        axes[0].set_ylim(bottom=0)
        fig.legend(handles=handles, labels=[h.get_label() for h in handles], loc="outside right center",
                   title="agent, schedule (dashed: reference)", fontsize=8, title_fontsize=9, frameon=False)
        ns = sorted({c["n"] for c in cells})
        fig.suptitle(f"{_title_name(summary)}: fleet size, scale {sc}, {ns[-1]} seeds per point; mean and 95% "
                     "interval (* censored: unfinished or unseen instances count with their elapsed skills)",
                     fontsize=10.5)
        path = out / f"fleet_scale{sc}.png"
        _save(fig, path)
        plt.close(fig)
        written.append(path)
    return written


def _save(fig, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    atomic_write_bytes(path, buf.getvalue())


def _visits(path: str, per_vehicle: bool = False) -> tuple[str, dict[str, int] | list[dict[str, int]]]:
    """Steps per place of a log (vehicle 1 of a fleet), or with `per_vehicle` one count per vehicle."""
    from collections import Counter

    from exrap_drive.recording import topics
    from exrap_drive.recording.reader import read_messages

    counts: Counter[str] = Counter()
    each: list[Counter[str]] = []
    kind = "home"
    for m in read_messages(path, {topics.TRUTH}):
        st = m.json()["state"]
        if "edge" in st:
            kind = "drive"
            counts[st["edge"]] += 1
            for k, v in enumerate(st.get("fleet") or [st]):
                while len(each) <= k:
                    each.append(Counter())
                each[k][v["edge"]] += 1
        else:
            counts[st["agent_room"]] += 1
    return kind, (each if per_vehicle else counts)


def _streets(shapes: dict[str, list[tuple[float, float]]]) -> dict[str, str]:
    """Each edge -> the id standing for its street (an edge and its reverse are drawn as one)."""
    import math as _m

    rep: dict[str, str] = {}
    ends = {e: (pts[0], pts[-1]) for e, pts in shapes.items()}
    for e in sorted(shapes):
        if e in rep:
            continue
        rep[e] = e
        s, t = ends[e]
        for f in sorted(shapes):
            if f not in rep and _m.dist(ends[f][0], t) < 12 and _m.dist(ends[f][1], s) < 12:
                rep[f] = e
                break
    return rep


def _network_folder(scenario: str, summary: dict | None) -> Path:
    info = (summary or {}).get("scenario_info") or {}
    if info.get("network"):
        return Path(info["network"])
    from exrap_drive.experiments.scenario import load_scenario

    sc = load_scenario(scenario)
    return Path(sc.network or Path(__file__).resolve().parents[2] / "networks" / "grid5x5")


def heatmaps(rows: list[dict], out: Path, agents: list[str], scenario: str,
             summary: dict | None = None, per_vehicle: bool = False) -> Path | None:
    """exploration.png from the logs: drive, the share of each agent's skill steps on each street
    (an edge and its reverse together); home, the share of steps per room. One colour scale for
    all agents, with its bar; the title says which episodes are pooled. With `per_vehicle`
    (a fleet axis), exploration_fleet.png: a panel per vehicle of each agent's largest fleet."""
    import matplotlib

    matplotlib.use("Agg")
    from collections import Counter

    import matplotlib.pyplot as plt
    import numpy as np

    per_agent: dict[str, Counter] = {a: Counter() for a in agents}
    pooled: dict[str, list[dict]] = {a: [] for a in agents}
    kind = "home"
    if per_vehicle:  # each base agent's largest fleet, a panel per vehicle
        largest: dict[str, tuple[int, str]] = {}
        for a in agents:
            base, n = fleet_of(a)
            if n is not None and n > 1 and n > largest.get(base, (0, ""))[0]:
                largest[base] = (n, a)
        labels = [f"{a} vehicle {k + 1}" for _, (n, a) in largest.items() for k in range(n)]
        per_agent = {x: Counter() for x in labels}
        pooled = {x: [] for x in labels}
        for r in rows:
            if r["status"] != "ok" or not r.get("mcap") or not Path(r["mcap"]).is_file():
                continue
            if r["agent"] not in {a for _, a in largest.values()}:
                continue
            kind, each = _visits(r["mcap"], per_vehicle=True)
            for k, c in enumerate(each):
                x = f"{r['agent']} vehicle {k + 1}"
                if x in per_agent:
                    per_agent[x].update(c)
                    pooled[x].append(r)
        agents = labels
    else:
        for r in rows:
            if r["status"] == "ok" and r.get("mcap") and Path(r["mcap"]).is_file() and r["agent"] in per_agent:
                kind, c = _visits(r["mcap"])
                per_agent[r["agent"]].update(c)
                pooled[r["agent"]].append(r)
    if per_vehicle and kind != "drive":
        return None
    agents = [a for a in agents if per_agent[a]]
    if not agents:
        return None
    eps = [r for a in agents for r in pooled[a]]
    n_per = sorted({len(pooled[a]) for a in agents})
    what = (f"pooled per agent over schedules {', '.join(dict.fromkeys(r['schedule'] for r in eps))}; "
            f"scale {', '.join(dict.fromkeys(str(r['scale']) for r in eps))}; "
            f"{seed_text([int(r['seed']) for r in eps])} "
            f"({n_per[-1] if len(n_per) == 1 else f'{n_per[0]}-{n_per[-1]}'} episodes per agent)")
    if kind == "drive":
        net = None
        try:
            from exrap_drive.envs.sumo.network import load_network

            net = load_network(_network_folder(scenario, summary))
        except Exception:  # noqa: BLE001 (no network folder here: no map)
            return None
        street = _streets(net.shapes)
        shares = {}
        for a in agents:
            total = sum(per_agent[a].values())
            sh: Counter[str] = Counter()
            for e, v in per_agent[a].items():
                sh[street.get(e, e)] += v / total
            shares[a] = sh
        top = max(max(sh.values()) for sh in shares.values())
        norm = matplotlib.colors.Normalize(0, 100 * top)
        # inferno_r without its palest fifth: the least-driven street is a clear orange-yellow,
        # never mistaken for the grey, dotted "never"
        cmap = matplotlib.colors.ListedColormap(plt.get_cmap("inferno_r")(np.linspace(0.2, 1.0, 256)))
        n = len(agents)
        cols = min(4, n)
        rws = (n + cols - 1) // cols
        fig, axes = plt.subplots(rws, cols, figsize=(3.6 * cols + 1.2, 3.6 * rws + 0.9), squeeze=False,
                                 layout="constrained")
        xs_all = [x for pts in net.shapes.values() for x, _ in pts]
        ys_all = [y for pts in net.shapes.values() for _, y in pts]
        pad = 0.08 * max(max(xs_all) - min(xs_all), max(ys_all) - min(ys_all))
        for ax, a in zip(axes.flat, agents):
            sh = shares[a]
            for e, pts in net.shapes.items():
                if street[e] != e:
                    continue
                v = sh.get(e, 0.0)
                xs, ys = zip(*pts)
                if v:
                    ax.plot(xs, ys, color=cmap(norm(100 * v)), linewidth=1.2 + 4.5 * v / top,
                            solid_capstyle="round", zorder=2)
                else:
                    ax.plot(xs, ys, color=(0.72, 0.72, 0.72), linewidth=1.0, linestyle=(0, (2, 2)), zorder=2)
            for b in net.buildings.values():
                ax.scatter([b.xy[0]], [b.xy[1]], color=[tuple(v / 255 for v in b.colour)], marker="s", s=46,
                           edgecolors="k", linewidths=0.8, zorder=3)
                ax.annotate(b.name, b.xy, xytext=(4, 4), textcoords="offset points", fontsize=7, zorder=4,
                            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75})
            ax.set_title(f"{a} ({len(pooled[a])} episodes)", fontsize=9)
            ax.set_xlim(min(xs_all) - pad, max(xs_all) + pad)
            ax.set_ylim(min(ys_all) - pad, max(ys_all) + pad)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        # two short lines: one long line ran past the bar's ends and was cut at the figure's edge
        fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=axes, shrink=0.8,
                     label="share of the agent's skill steps\non the street [%] (grey dotted: never)")
        who = "each vehicle of the largest fleet" if per_vehicle else "each agent"
        fig.suptitle(f"{_title_name(summary or {})}: where {who} drove (squares: buildings)\n{what}",
                     fontsize=10)
    else:
        rooms = sorted({r for a in agents for r in per_agent[a]})
        grid = np.array([[100 * per_agent[a].get(r, 0) / max(sum(per_agent[a].values()), 1) for r in rooms]
                         for a in agents])
        fig, ax = plt.subplots(figsize=(1.15 * len(rooms) + 4.2, 0.42 * len(agents) + 2.6), layout="constrained")
        im = ax.imshow(grid, cmap="inferno_r", aspect="auto", vmin=0)
        for i in range(len(agents)):
            for j in range(len(rooms)):
                v = grid[i, j]
                ax.text(j, i, f"{v:.0f}", ha="center", va="center", fontsize=8,
                        color="white" if v > 0.6 * grid.max() else "black")
        ax.set_xticks(range(len(rooms)), rooms, rotation=30, ha="right")
        ax.set_yticks(range(len(agents)), agents)
        ax.set_xlabel("room")
        ax.set_ylabel("agent")
        fig.colorbar(im, ax=ax, label="share of steps [%]")
        ax.set_title(f"{_title_name(summary or {})}: time spent per room\n{what}", fontsize=10)
    path = out / ("exploration_fleet.png" if per_vehicle else "exploration.png")
    _save(fig, path)
    plt.close(fig)
    return path
