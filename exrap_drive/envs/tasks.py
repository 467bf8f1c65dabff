"""Task instances: when a condition became true in the world, and how it ended.

SR and PS (DESIGN.md section 1) are computed from these events alone, so a log's events
give back the run's metrics.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Task:
    """One active instruction as the world understands it."""

    index: int
    instruction: str
    condition: tuple[str, str, str, bool]  # (subject, relation, value, negated)
    goal: tuple[tuple[str, str, str, bool], ...]


@dataclass
class Instance:
    task: int
    onset: int  # skill step at which the condition became true in the world
    onset_s: float = 0.0  # simulated seconds at onset
    detected: int | None = None
    end: int | None = None
    end_s: float | None = None
    outcome: str = "open"  # open | completed | lapsed


@dataclass
class TaskTracker:
    """Turns per-step condition truths into onset / detection / completion / lapse events."""

    n_tasks: int
    instances: list[Instance] = field(default_factory=list)
    _open: dict[int, Instance] = field(default_factory=dict)

    def start(self, truths: list[bool], sim_s: float = 0.0) -> list[dict]:
        return self.observe(0, truths, cause="initial", sim_s=sim_s)

    def observe(self, t: int, truths: list[bool], cause: str, sim_s: float = 0.0) -> list[dict]:
        """Compare the conditions with the open instances after a change by `cause`.

        cause "agent": a condition the agent's skill made false is a completion (the task's
        goal now holds); cause "world": a condition the world made false lapsed.
        """
        events = []
        for i, truth in enumerate(truths):
            inst = self._open.get(i)
            if truth and inst is None:
                inst = Instance(i, t, sim_s)
                self.instances.append(inst)
                self._open[i] = inst
                events.append({"kind": "onset", "task": i, "t": t, "sim_s": sim_s, "cause": cause})
            elif not truth and inst is not None:
                inst.end, inst.end_s = t, sim_s
                inst.outcome = "completed" if cause == "agent" else "lapsed"
                del self._open[i]
                events.append({"kind": "completion" if inst.outcome == "completed" else "lapse",
                               "task": i, "t": t, "sim_s": sim_s, "onset": inst.onset,
                               "pending": t - inst.onset})
        return events

    def detect(self, t: int, believed: set[int]) -> list[dict]:
        """The first step the agent's belief put an open instance's condition above theta."""
        events = []
        for i, inst in self._open.items():
            if i in believed and inst.detected is None:
                inst.detected = t
                events.append({"kind": "detection", "task": i, "t": t, "onset": inst.onset})
        return events


def metrics_from_events(events: list[dict], end_t: int, end_s: float | None = None) -> dict:
    """SR, PS and censored PS from task events (the same function serves runs and logs).

    SR: completed / instances whose condition became true. PS: mean pending steps of the
    completed ones. Censored PS: every instance counts, the unfinished with the steps that
    elapsed until they lapsed or the episode ended (so finishing little cannot look fast).
    """
    onsets: dict[tuple[int, int], dict] = {}
    ended: dict[tuple[int, int], dict] = {}
    for ev in events:
        if ev["kind"] == "onset":
            onsets[(ev["task"], ev["t"])] = ev
        elif ev["kind"] in ("completion", "lapse"):
            ended[(ev["task"], ev["onset"])] = ev
    n = len(onsets)
    done = [ev for ev in ended.values() if ev["kind"] == "completion"]
    ps = [ev["t"] - ev["onset"] for ev in done]
    cens = []
    ps_s = []
    for key, on in onsets.items():
        ev = ended.get(key)
        cens.append((ev["t"] if ev else end_t) - on["t"])
        if ev is not None and ev["kind"] == "completion" and "sim_s" in ev:
            ps_s.append(ev["sim_s"] - on.get("sim_s", 0.0))
    return {
        "instances": n,
        "completed": len(done),
        "sr": len(done) / n if n else None,
        "ps": sum(ps) / len(ps) if ps else None,
        "ps_censored": sum(cens) / len(cens) if cens else None,
        "ps_sim_s": sum(ps_s) / len(ps_s) if ps_s else None,
    }


def call_finding(events: list[dict], seen: dict[int, set[str]], subjects: list[str], end: int
                 ) -> tuple[list[int], list[int]]:
    """Call-finding latency per instance: the skills from its onset (after skill t0) to the first
    observation of any vehicle that shows the condition's subject (the observations before skill
    t show the world after skill t - 1, so one at t gives t - 1 - t0; 0: in view at once).
    `seen[t]`: the subjects of every triple observed before skill t. Returns the latencies of
    the instances seen while open, and the censored list: every instance, one never seen with
    the skills it stayed unseen (to its end, or to the episode's `end`)."""
    ends = {(ev["task"], ev["onset"]): ev["t"] for ev in events if ev["kind"] in ("completion", "lapse")}
    found, censored = [], []
    for ev in events:
        if ev["kind"] != "onset" or ev["t"] > end:
            continue
        t0, task = ev["t"], ev["task"]
        stop = min(ends.get((task, t0), end), end)
        hit = next((t for t in range(t0 + 1, stop + 1) if subjects[task] in seen.get(t, ())), None)
        if hit is None:
            censored.append(max(stop - t0, 0))
        else:
            found.append(hit - 1 - t0)
            censored.append(hit - 1 - t0)
    return found, censored


def episode_outcome(events: list[dict], steps_done: int) -> dict:
    """An episode's figures, one definition for a run and for its log: the events of the steps
    done (recorded whole), unfinished instances counted up to the last of those steps. An
    interrupted episode is scored at the step it reached, not at the steps it was given."""
    return metrics_from_events([e for e in events if e["t"] <= steps_done], steps_done)
