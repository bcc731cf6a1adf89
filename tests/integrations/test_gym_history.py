"""The Gymnasium adapters with memory in the state (``sensing.history``): the observation space is the
stacked state's, with its repeated bounds, and holds every observation, final ones included."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from etsac.integrations.gymnasium import AUVGymEnv, AUVVectorEnv  # noqa: E402
from etsac.sim.sensing.state_vector import state_bounds  # noqa: E402


def test_the_single_env_with_history_passes_the_checker_and_stays_in_its_space():
    from gymnasium.utils.env_checker import check_env

    env = AUVGymEnv("static2d", seed=3, max_steps=6, sensing={"history": 2})
    assert env.observation_space.shape == (3 * 17 + 2 * 2,)
    low, high = state_bounds(env.cfg)
    assert np.allclose(env.observation_space.low, np.array(low, dtype=np.float32))
    assert env.observation_space.high[17 + 3] == env.observation_space.high[3]  # x@-1 bounded as x
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=4)
    for _ in range(8):  # through the step limit: the true final observation, then the next episode
        obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            obs, _ = env.reset()
            assert env.observation_space.contains(obs) and np.array_equal(obs[17:34], obs[:17])


def test_the_vector_env_with_history_gives_stacked_final_observations():
    venv = AUVVectorEnv("dynamic2d", num_envs=3, seed=2, max_steps=3, sensing={"history": 1})
    obs, _ = venv.reset(seed=2)
    assert obs.shape == (3, 2 * 17 + 2)
    for _ in range(3):
        obs, _, terminated, truncated, info = venv.step(np.full((3, 2), 0.5, dtype=np.float32))
    assert (terminated | truncated).all()
    final = np.stack(info["final_obs"])
    assert final.shape == (3, 36) and np.allclose(final[:, -2:], 0.5)  # a_{t-1}: the last action taken
    assert np.array_equal(obs[:, 17:34], obs[:, :17]) and (obs[:, -2:] == 0).all()  # the new episodes' first
