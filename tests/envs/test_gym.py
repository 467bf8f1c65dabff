"""Gymnasium's pattern: every registered id passes check_env, a seeded rollout repeats, pickles."""

from __future__ import annotations

import pickle
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import exrap_drive

gym.register_envs(exrap_drive)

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


def test_home_env_pickles_mid_episode_and_the_clone_goes_on_the_same():
    """A pickled environment is the same episode: after the round trip, the same actions give
    the same observations, masks, rewards and facts as the original (the world, the schedule,
    the tasks and the random state all travel)."""
    env = gym.make("exrap/Home-v0", steps=20).unwrapped
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(5)
    for _ in range(4):  # into the episode: the resident has had time to change things
        obs, *_ = env.step(int(rng.choice(np.flatnonzero(obs["mask"]))))
    clone = pickle.loads(pickle.dumps(env))
    assert clone.skills == env.skills
    for _ in range(10):
        action = int(rng.choice(np.flatnonzero(obs["mask"])))
        obs, reward, term, trunc, info = env.step(action)
        c_obs, c_reward, c_term, c_trunc, c_info = clone.step(action)
        assert all(np.array_equal(obs[k], c_obs[k]) for k in obs)
        assert (reward, term, trunc) == (c_reward, c_term, c_trunc)
        assert sorted(map(tuple, info["triples"])) == sorted(map(tuple, c_info["triples"]))
        assert info.get("truths") == c_info.get("truths")


def _fresh(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                          cwd=Path(__file__).resolve().parents[2])


def test_import_exrap_drive_registers_the_ids_cheaply():
    """ale-py / highway-env convention, in a fresh interpreter: the import registers, nothing heavy."""
    r = _fresh("import sys, gymnasium as g, exrap_drive; g.register_envs(exrap_drive)\n"
               "from gymnasium.envs.registration import registry\n"
               "assert 'exrap/Home-v0' in registry and 'exrap/SumoDelivery-v0' in registry\n"
               "heavy = [m for m in ('torch', 'libsumo', 'sumolib', 'traci', 'sentence_transformers', 'scipy',\n"
               "                     'exrap_drive.envs.gym', 'exrap_drive.envs.sumo') if m in sys.modules]\n"
               "assert not heavy, heavy\n"
               "env = g.make('exrap/Home-v0'); obs, info = env.reset(seed=0); env.step(int(obs['mask'].argmax()))\n"
               "print('ok', env.spec.id)")
    assert r.returncode == 0 and "ok exrap/Home-v0" in r.stdout, r.stderr


def test_make_with_module_prefix_in_a_fresh_interpreter():
    r = _fresh("import gymnasium as g\n"
               "env = g.make('exrap_drive.envs.gym:exrap/Home-v0'); env.reset(seed=1)\n"
               "print('ok', env.spec.id)")
    assert r.returncode == 0 and "ok exrap/Home-v0" in r.stdout, r.stderr


def test_no_dead_gymnasium_entry_point():
    text = (Path(__file__).resolve().parents[2] / "pyproject.toml").read_text()
    assert "gymnasium.envs" not in text  # gymnasium 1.x no longer loads plugin entry points


def test_the_gym_adapter_does_not_import_the_runner():
    """Layering: envs/ builds on core/ only; the runner (experiments/) builds on envs/."""
    r = _fresh("import sys, exrap_drive.envs.gym; "
               "print(any(m.startswith('exrap_drive.experiments.runner') for m in sys.modules))")
    assert r.returncode == 0 and r.stdout.strip() == "False", r.stderr
