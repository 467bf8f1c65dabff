"""Gymnasium's pattern: every registered id passes check_env, a seeded rollout repeats, pickles."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import exrap_drive.envs.gym  # noqa: F401 (registration)

IDS = ["exrap/Home-v0", "exrap/SumoDelivery-v0"]
KW = {"exrap/Home-v0": {}, "exrap/SumoDelivery-v0": {"traffic_period": 3.0}}


@pytest.mark.parametrize("env_id", IDS)
def test_check_env(env_id):
    env = gym.make(env_id, **KW[env_id])
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def _rollout(env_id, seed=3, n=12):
    env = gym.make(env_id, steps=n, **KW[env_id])
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(0)
    trace = [sorted(map(tuple, info["triples"]))]
    for _ in range(n):
        mask = obs["mask"]
        action = int(rng.choice(np.flatnonzero(mask)))
        obs, reward, term, trunc, info = env.step(action)
        trace.append((action, reward, sorted(map(tuple, info["triples"])), round(info["sim_s"], 6)))
        if term or trunc:
            break
    env.close()
    return trace


@pytest.mark.parametrize("env_id", IDS)
def test_seeded_rollout_is_deterministic(env_id):
    assert _rollout(env_id) == _rollout(env_id)


def test_home_env_pickles():
    env = gym.make("exrap/Home-v0")
    env.reset(seed=1)
    clone = pickle.loads(pickle.dumps(env.unwrapped))
    assert clone.skills == env.unwrapped.skills


def test_the_gym_adapter_does_not_import_the_runner():
    """Layering: envs/ builds on core/ only; the runner (experiments/) builds on envs/."""
    import subprocess
    import sys

    code = "import sys, exrap_drive.envs.gym; print(any(m.startswith('exrap_drive.experiments.runner') for m in sys.modules))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "False", r.stderr
