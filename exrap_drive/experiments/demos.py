"""The expert dataset: oracle trajectories on training settings (never evaluation ones)."""

from __future__ import annotations

from pathlib import Path

from exrap_drive.core.demos import save_demos
from exrap_drive.core.protocols import Demonstration
from exrap_drive.experiments.scenario import scenario_from_mapping

# Paper section 4: 100 trajectories over 10 settings for the household, 50 for driving.
HOME_SETTINGS, HOME_PER_SETTING = 10, 10
DRIVE_SETTINGS, DRIVE_PER_SETTING = 10, 5
DEMO_STEPS = 60
DEMO_SCALE = 5


def generate_demos(env: str, profile: str = "virtualhome", out: Path | None = None,
                   network: str | None = None, quiet: bool = False) -> Path:
    """Run the oracle on the training settings and store its steps. Deterministic."""
    from exrap_drive.experiments.runner import demo_path, prepare, run_episode

    data = {"env": env, "retriever": "lexical", "scale": DEMO_SCALE, "steps": DEMO_STEPS}
    if env == "home":
        data.update(profile=profile, instructions=profile)
        settings, per = HOME_SETTINGS, HOME_PER_SETTING
    else:
        if network:
            data["network"] = str(Path(network).resolve())
        settings, per = DRIVE_SETTINGS, DRIVE_PER_SETTING
    sc = scenario_from_mapping(data)
    rc = prepare(sc, "oracle", "medium")
    trajectories = []
    for setting in range(settings):
        for k in range(per):
            seed = setting * per + k
            steps: list[Demonstration] = []

            def keep(step_in, decision, tasks, truths, steps=steps):
                exe = tuple(" and ".join(" ".join(g[:3]) for g in task.goal)
                            for task, tr in zip(tasks, truths) if tr)
                steps.append(Demonstration(frozenset(step_in.observation), exe, decision.skill))

            run_episode(rc, "oracle", "medium", seed, None, setting=setting, on_step=keep)
            trajectories.append(steps)
        if not quiet:
            print(f"  setting {setting}: {per} trajectories", flush=True)
    path = out or demo_path(sc)
    save_demos(path, trajectories, {"env": env, "profile": profile if env == "home" else None,
                                    "settings": list(range(settings)), "per_setting": per,
                                    "steps": DEMO_STEPS, "agent": "oracle", "schedule": "medium"})
    rc.env.close()
    return path
