"""The bounds: `oracle` (knows the true state) and `random`."""

from __future__ import annotations

import numpy as np

from exrap_drive.agents import AgentContext, register
from exrap_drive.core.agent import Decision, EpisodeInfo, StepInput


class OracleAgent:
    """Knows the true state and which conditions hold: the upper limit any agent can reach.

    Each step it serves the open task nearest to completion (least cost-to-go in the true
    state) with the admissible skill that lowers that cost most (ties: the first in the skill
    table); with nothing open it keeps close, on average, to every task's goal and, where the
    world model can tell (`observation_cost`), to the subjects of the conditions, where the
    next task will start (on roads every goal is equally far while no building calls, and
    without this it drove the first admissible skill). It is also the expert of the
    demonstrations.
    """

    name = "oracle"
    needs_truth = True

    def reset(self, episode: EpisodeInfo) -> None:
        self.world = episode.world

    def act(self, step: StepInput) -> Decision:
        state = step.truth["state"]
        open_goals = step.truth["open_goals"]
        all_goals = step.truth["all_goals"]
        skills = step.admissible
        w = self.world
        if open_goals:
            goal = min(open_goals, key=lambda f: (w.cost_to_go(state, f), f.text()))
            costs = [w.cost_to_go(w.predict(state, z), goal) for z in skills]
        else:  # stay close to every task's goal; undoing a finished task costs more
            near = getattr(w, "observation_cost", None)
            subjects = sorted({f.subject for f in step.truth.get("conditions", ())})
            costs = []
            for z in skills:
                after = w.predict(state, z)
                c = sum(w.cost_to_go(after, f) for f in all_goals)
                if near is not None:  # a tie-break: where the next call will be
                    c += 1e-3 * sum(near(after, subj) or 0.0 for subj in subjects)
                costs.append(c)
        i = int(np.argmin(costs)) if skills else 0
        return Decision(skill=skills[i])


class RandomAgent:
    """Uniform over the admissible skills, seeded."""

    name = "random"
    needs_truth = False

    def reset(self, episode: EpisodeInfo) -> None:
        self.rng = np.random.default_rng([episode.seed, 99])

    def act(self, step: StepInput) -> Decision:
        return Decision(skill=step.admissible[int(self.rng.integers(len(step.admissible)))])


@register("oracle", "bound: knows the true state (the upper limit any agent can reach)")
def _oracle(ctx: AgentContext) -> OracleAgent:
    return OracleAgent()


@register("random", "bound: uniform over admissible skills")
def _random(ctx: AgentContext) -> RandomAgent:
    return RandomAgent()
