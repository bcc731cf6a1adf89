"""The optional Gymnasium adapters: env_checker, same-step auto-reset with the true final
observation, agreement with the simulator, and the SB3 VecEnv (each skipped without its package)."""

from __future__ import annotations

import re

import numpy as np
import pytest
import torch

gymnasium = pytest.importorskip("gymnasium")

from etsac.integrations.gymnasium import AUVGymEnv, AUVVectorEnv, make_sb3_vec_env  # noqa: E402
from etsac.sim import Layout, Outcome, make_env  # noqa: E402


@pytest.mark.filterwarnings("ignore:.*Box observation space (minimum|maximum) value:UserWarning")  # open Box, by design
@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_single_env_passes_the_gymnasium_checker(scenario):
    from gymnasium.utils.env_checker import check_env

    env = AUVGymEnv(scenario, seed=3)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=5)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert env.action_space.shape == ((2,) if scenario.endswith("2d") else (3,))


def test_single_env_returns_the_final_state_and_then_the_next_episode():
    env = AUVGymEnv("static2d", seed=11, max_steps=5)
    first, _ = env.reset(seed=11)
    sim = make_env("static2d", num_envs=1, seed=11, max_steps=5)
    assert np.allclose(first, sim.reset()[0].numpy())
    for _t in range(5):
        obs, reward, terminated, truncated, info = env.step(np.zeros(2, dtype=np.float32))
        s, r, _, _, sim_info = sim.step(torch.zeros(1, 2))
        assert reward == pytest.approx(float(r[0]))
        assert np.allclose(obs, sim_info["final_state"][0].numpy())
    assert truncated and not terminated and info["outcome"] == int(Outcome.timeout)
    nxt, _ = env.reset()
    assert np.allclose(nxt, s[0].numpy())  # the simulator's auto-reset episode, not a skipped one


def test_single_env_layout_option():
    lay = Layout("probe", 2, [10.0, 10.0], 0.0, [40.0, 10.0])
    env = AUVGymEnv("static2d", max_obstacles=6)
    obs, _ = env.reset(options={"layout": lay})
    assert obs[3] == pytest.approx(10.0 / 50.0) and obs[4] == pytest.approx(10.0 / 50.0)
    with pytest.raises(ValueError, match="unknown option"):
        env.reset(options={"layouts": [lay]})


def test_vector_env_same_step_autoreset_keeps_the_final_observation():
    from gymnasium.vector import AutoresetMode

    venv = AUVVectorEnv("dynamic2d", num_envs=3, seed=2, max_steps=4)
    assert venv.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    obs, _ = venv.reset(seed=2)
    assert obs.shape == (3, 17) and obs.dtype == np.float32
    assert venv.observation_space.shape == (3, 17) and venv.action_space.shape == (3, 2)
    sim = make_env("dynamic2d", num_envs=3, seed=2, max_steps=4)
    assert np.allclose(obs, sim.reset().numpy())
    for _t in range(4):
        action = np.full((3, 2), 0.5, dtype=np.float32)
        obs, rewards, term, trunc, infos = venv.step(action)
        s, r, _, _, sim_info = sim.step(torch.full((3, 2), 0.5))
        assert np.allclose(rewards, r.numpy()) and np.allclose(obs, s.numpy())
    done = term | trunc
    assert done.all() and infos["_final_obs"].all() and infos["_final_info"].all()
    final = np.stack(list(infos["final_obs"]))
    assert np.allclose(final, sim_info["final_state"].numpy())
    assert not np.allclose(final, obs)  # the returned obs is already the next episode's first state
    assert (infos["final_info"]["episode_length"] == 4).all()


def test_vector_env_final_obs_is_none_where_not_done():
    venv = AUVVectorEnv("static2d", num_envs=2, seed=0, max_steps=50)
    venv.reset()
    action = np.array([[1.0, 0.0], [1.0, 0.0]], dtype=np.float32)
    for _ in range(50):
        _, _, term, trunc, infos = venv.step(action)
        if "final_obs" in infos and not infos["_final_obs"].all():
            i = int(np.nonzero(~infos["_final_obs"])[0][0])
            assert infos["final_obs"][i] is None
            break


def test_sb3_vec_env():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.vec_env import VecEnv

    venv = make_sb3_vec_env("static2d", num_envs=2, seed=4, max_steps=3)
    assert isinstance(venv, VecEnv)
    venv.seed(4)
    obs = venv.reset()
    assert obs.shape == (2, 17)
    for _ in range(3):
        obs, rewards, dones, infos = venv.step(np.zeros((2, 2), dtype=np.float32))
    assert dones.all()
    assert all(info["TimeLimit.truncated"] for info in infos)
    assert all(info["terminal_observation"].shape == (17,) for info in infos)
    assert infos[0]["episode"]["l"] == 3


DOC = __import__("pathlib").Path(__file__).resolve().parents[2] / "docs" / "evaluation.md"


def test_registered_ids_give_specs_bounded_spaces_and_pass_both_checkers_without_warnings():
    import warnings

    from gymnasium.utils.env_checker import check_env

    from etsac.integrations.gymnasium import ENV_IDS

    sb3 = pytest.importorskip("stable_baselines3.common.env_checker")
    for scenario, env_id in ENV_IDS.items():
        env = gymnasium.make(env_id, max_steps=30)
        assert env.spec.id == env_id and env.unwrapped.cfg.name == scenario and env.unwrapped.cfg.max_steps == 30
        space = env.observation_space
        assert np.isfinite(space.low).all() and np.isfinite(space.high).all()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(env.unwrapped)
            sb3.check_env(env.unwrapped, warn=True)
        assert [str(w.message) for w in caught] == []


def test_the_documented_sb3_snippet_runs():
    pytest.importorskip("stable_baselines3")
    import re

    section = DOC.read_text().split("## 8. Gymnasium and Stable-Baselines3", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.DOTALL).group(1)
    namespace: dict = {}
    exec(code, namespace)  # noqa: S102 - our own documentation
    assert namespace["model"].num_timesteps == 300 and namespace["vector"].num_envs == 16


def test_single_env_refuses_an_action_of_another_shape():
    from etsac.integrations.gymnasium import AUVGymEnv

    env = AUVGymEnv("static2d")
    env.reset(seed=0)
    for action in (np.zeros((1, 2), dtype=np.float32), np.zeros(3, dtype=np.float32)):
        with pytest.raises(
            ValueError, match=rf"action must have shape \(2,\) for one vehicle, got {re.escape(str(action.shape))}"
        ):
            env.step(action)
