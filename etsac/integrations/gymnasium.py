"""Optional Gymnasium (1.x) adapters for the batched simulator, and a thin Stable-Baselines3 VecEnv.

Install with ``pip install 'etsac[gym]'`` (Stable-Baselines3 separately). Nothing else in etsac
imports this module, so the core never needs gymnasium.

* ``AUVGymEnv(scenario, seed)``: a ``gymnasium.Env`` of one vehicle. Observations are the state of
  Eq. (24) as float32 (S,), actions float32 (A,) in [-1, 1] (Box spaces). ``step`` returns the true
  final state of a finished episode; the simulator has then already drawn the next layout, which
  the following ``reset()`` returns (``reset(seed=s)`` starts over from episode 0 of seed s).
  ``reset(options={"layout": Layout})`` starts an explicit layout.
* ``AUVVectorEnv(scenario, num_envs, seed)``: a ``gymnasium.vector.VectorEnv`` of N vehicles
  stepped as one batch, with **same-step** auto-reset (``metadata["autoreset_mode"]`` =
  ``AutoresetMode.SAME_STEP``): a finished vehicle's observation is already its next episode's
  first state, and the true final observation is in ``info["final_obs"]`` (an object array, None
  where the vehicle did not finish, mask ``info["_final_obs"]``) with its info in
  ``info["final_info"]`` (arrays with ``_key`` masks), as Gymnasium's own vector envs do.
* ``make_sb3_vec_env(scenario, num_envs, seed)``: the same batch as a Stable-Baselines3
  ``VecEnv`` (final observation in ``infos[i]["terminal_observation"]``, time limits flagged by
  ``infos[i]["TimeLimit.truncated"]``).

Per-step info (single env: floats; vector env: (N,) arrays with ``_key`` masks): ``E_d``, ``E_r``,
``clearance`` (m), ``outcome`` (``etsac.sim.Outcome`` code), ``r_o``, ``r_b``, ``r_e``, ``r_f``,
``episode_return``, ``episode_length``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.vector import AutoresetMode, VectorEnv
    from gymnasium.vector.utils import batch_space
except ImportError as err:  # pragma: no cover - exercised only without gymnasium
    raise ImportError("etsac.integrations.gymnasium needs gymnasium >= 1.0: pip install 'etsac[gym]'.") from err

from etsac.sim import AUVEnv, make_env, scenario_config
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.sensing.state_vector import state_bounds

INFO_KEYS = ("E_d", "E_r", "clearance", "outcome", "episode_return", "episode_length")


def _spaces(cfg: ScenarioConfig):
    # The state's bounds (etsac.sim.sensing.state_vector.state_bounds: final states included); every action entry
    # is a normalised force or torque in [-1, 1].
    low, high = state_bounds(cfg)
    observation = spaces.Box(np.array(low, dtype=np.float32), np.array(high, dtype=np.float32), dtype=np.float32)
    action = spaces.Box(-1.0, 1.0, shape=(cfg.action_dim,), dtype=np.float32)
    return observation, action


ENV_IDS = {
    "static2d": "etsac/Static2d-v0",
    "dynamic2d": "etsac/Dynamic2d-v0",
    "static3d": "etsac/Static3d-v0",
    "dynamic3d": "etsac/Dynamic3d-v0",
}
"""Gymnasium ids of the four scenarios, registered when this module is imported."""


def register_envs() -> None:
    """Register ``ENV_IDS`` (idempotent): ``gym.make(id, **scenario_overrides)`` gives an
    ``AUVGymEnv`` and ``gym.make_vec(id, num_envs, vectorization_mode="vector_entry_point")`` an
    ``AUVVectorEnv``; keyword arguments are scenario fields (``max_steps=150``,
    ``layout={"num_static": 3}``), ``seed`` and ``device``."""
    for scenario, env_id in ENV_IDS.items():
        if env_id in gymnasium.registry:
            continue
        gymnasium.register(
            id=env_id,
            entry_point=f"{__name__}:AUVGymEnv",
            vector_entry_point=f"{__name__}:AUVVectorEnv",
            kwargs={"scenario": scenario},
        )


def _info_arrays(info: dict) -> dict[str, np.ndarray]:
    """The simulator's per-step info as numpy arrays of shape (N,)."""
    out = {k: info[k].cpu().numpy() for k in INFO_KEYS}
    out.update({k: v.cpu().numpy() for k, v in info["reward_components"].items()})
    return out


class AUVGymEnv(gymnasium.Env):
    """One AUV as a Gymnasium environment (module docstring).

    Args:
        scenario: a scenario name, ``ScenarioConfig`` or mapping (``etsac.sim.scenario_config``).
        seed: the simulator seed used until ``reset(seed=...)`` gives another.
        device: torch device of the simulator. overrides: scenario fields, e.g. ``max_steps=100``.
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario="static2d", seed: int = 0, device="cpu", **overrides):
        self.cfg = scenario_config(scenario, **overrides)
        self.observation_space, self.action_space = _spaces(self.cfg)
        self.device = torch.device(device)
        self._seed = seed
        self._env: AUVEnv | None = None
        self._next_state: torch.Tensor | None = None  # first state of the auto-reset episode

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"layout"}
        if unknown:
            raise ValueError(f"AUVGymEnv.reset: unknown option(s) {sorted(unknown)}; the only option is 'layout'.")
        if seed is not None or self._env is None:
            self._seed = self._seed if seed is None else int(seed)
            self._env = make_env(self.cfg, num_envs=1, device=self.device, seed=self._seed)
            self._next_state = None
        if "layout" in options:
            state = self._env.reset(layouts=[options["layout"]])
        elif self._next_state is not None:  # the simulator already started the next episode
            state = self._next_state
        else:
            state = self._env.reset()
        self._next_state = None
        return state[0].cpu().numpy().astype(np.float32), {}

    def step(self, action):
        if self._env is None:
            raise RuntimeError("call reset() before step().")
        shape = np.shape(action)
        if shape != (self.cfg.action_dim,):
            raise ValueError(f"action must have shape ({self.cfg.action_dim},) for one vehicle, got {shape}.")
        a = torch.as_tensor(np.asarray(action, dtype=np.float32), device=self.device).reshape(1, -1)
        state, reward, terminated, truncated, info = self._env.step(a.to(self._env.dtype))
        done = bool(terminated[0] | truncated[0])
        self._next_state = state.clone() if done else None
        arrays = _info_arrays(info)
        step_info: dict[str, Any] = {k: v[0].item() for k, v in arrays.items()}
        observation = info["final_state"][0].cpu().numpy().astype(np.float32)
        return observation, float(reward[0]), bool(terminated[0]), bool(truncated[0]), step_info


class AUVVectorEnv(VectorEnv):
    """N AUVs as one Gymnasium vector environment with same-step auto-reset (module docstring).

    Args:
        scenario: a scenario name, ``ScenarioConfig`` or mapping. num_envs: N.
        seed: vehicle i uses simulator seed ``seed + i`` until ``reset(seed=...)``.
        device: torch device of the simulator. overrides: scenario fields.
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(self, scenario="static2d", num_envs: int = 1, seed: int = 0, device="cpu", **overrides):
        self.cfg = scenario_config(scenario, **overrides)
        self.num_envs = int(num_envs)
        self.single_observation_space, self.single_action_space = _spaces(self.cfg)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.device = torch.device(device)
        self._seed = seed
        self._env = make_env(self.cfg, num_envs=self.num_envs, device=self.device, seed=seed)
        self._started = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start new episodes for every vehicle; ``seed`` restarts the streams (vehicle i: seed + i).

        ``options={"layouts": [...]}`` starts explicit layouts (one for all or one per vehicle).
        """
        options = options or {}
        unknown = set(options) - {"layouts"}
        if unknown:
            raise ValueError(f"AUVVectorEnv.reset: unknown option(s) {sorted(unknown)}; the only option is 'layouts'.")
        if seed is not None:
            self._seed = int(seed)
            self._env = make_env(self.cfg, num_envs=self.num_envs, device=self.device, seed=self._seed)
        state = self._env.reset(layouts=options.get("layouts"))
        self._started = True
        return state.cpu().numpy().astype(np.float32), {}

    def step(self, actions):
        if not self._started:
            raise RuntimeError("call reset() before step().")
        a = torch.as_tensor(np.asarray(actions, dtype=np.float32), device=self.device).reshape(self.num_envs, -1)
        state, reward, terminated, truncated, info = self._env.step(a.to(self._env.dtype))
        term, trunc = terminated.cpu().numpy(), truncated.cpu().numpy()
        done = term | trunc
        arrays = _info_arrays(info)
        everyone = np.ones(self.num_envs, dtype=bool)
        infos: dict[str, Any] = {}
        for key, value in arrays.items():
            infos[key], infos[f"_{key}"] = value, everyone
        if done.any():
            final_state = info["final_state"].cpu().numpy().astype(np.float32)
            final_obs = np.full(self.num_envs, None, dtype=object)
            for i in np.nonzero(done)[0]:
                final_obs[i] = final_state[i]
            final_info: dict[str, Any] = {}
            for key, value in arrays.items():
                final_info[key] = np.where(done, value, np.zeros_like(value))
                final_info[f"_{key}"] = done.copy()
            infos.update(
                {
                    "final_obs": final_obs,
                    "_final_obs": done.copy(),
                    "final_info": final_info,
                    "_final_info": done.copy(),
                }
            )
        obs = state.cpu().numpy().astype(np.float32)
        return obs, reward.cpu().numpy().astype(np.float32), term, trunc, infos


_SB3_CLASS = None


def make_sb3_vec_env(scenario="static2d", num_envs: int = 1, seed: int = 0, device="cpu", **overrides):
    """The batch as a Stable-Baselines3 ``VecEnv`` (needs stable-baselines3; imported here)."""
    global _SB3_CLASS
    if _SB3_CLASS is None:
        try:
            from stable_baselines3.common.vec_env import VecEnv
        except ImportError as err:
            raise ImportError("make_sb3_vec_env needs stable-baselines3: pip install stable-baselines3.") from err

        class AUVSB3VecEnv(VecEnv):
            """SB3 view of ``AUVVectorEnv``: ``step_wait`` -> (obs, rewards, dones, infos list)."""

            def __init__(self, vector_env: AUVVectorEnv):
                self.vector_env = vector_env
                self.render_mode = None
                super().__init__(
                    vector_env.num_envs, vector_env.single_observation_space, vector_env.single_action_space
                )
                self._actions = None

            def reset(self):
                seed = self._seeds[0]  # SB3's seed(s) sets seed + i for env i: the same convention
                obs, _ = self.vector_env.reset(seed=seed)
                self._reset_seeds()
                self._reset_options()
                return obs

            def step_async(self, actions):
                self._actions = actions

            def step_wait(self):
                obs, rewards, term, trunc, info = self.vector_env.step(self._actions)
                infos = [{} for _ in range(self.num_envs)]
                for i in np.nonzero(term | trunc)[0]:
                    infos[i]["terminal_observation"] = info["final_obs"][i]
                    infos[i]["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
                    infos[i]["outcome"] = int(info["final_info"]["outcome"][i])
                    infos[i]["episode"] = {
                        "r": float(info["final_info"]["episode_return"][i]),
                        "l": int(info["final_info"]["episode_length"][i]),
                    }
                return obs, rewards, term | trunc, infos

            def close(self):
                pass

            def _indices(self, indices):
                if indices is None:
                    return list(range(self.num_envs))
                return [indices] if isinstance(indices, int) else list(indices)

            def get_attr(self, attr_name, indices=None):
                return [getattr(self, attr_name) for _ in self._indices(indices)]

            def set_attr(self, attr_name, value, indices=None):
                raise AttributeError("the AUV batch shares one configuration; attributes cannot be set per env.")

            def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
                raise AttributeError(f"the AUV batch has no per-env method '{method_name}'.")

            def env_is_wrapped(self, wrapper_class, indices=None):
                return [False for _ in self._indices(indices)]

        _SB3_CLASS = AUVSB3VecEnv
    return _SB3_CLASS(AUVVectorEnv(scenario, num_envs, seed, device, **overrides))


register_envs()
