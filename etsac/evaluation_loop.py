"""The in-training evaluation of Sec. 4: 10 episodes of the deterministic policy, run as one batch.

A separate environment of ``num_episodes`` vehicles is created for every evaluation with the seed
``seed`` (the training seed plus ``eval_seed_offset``): vehicle i draws its layout from the stream
seed + i, and each vehicle runs exactly its first episode, so every evaluation of a run faces the
same 10 layouts and evaluations at different steps are comparable. The policy is deterministic,
a = tanh(mean) (``agent.act(state, deterministic=True)``), so evaluation draws no random numbers
and leaves the training's random streams untouched.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from etsac.sim import Outcome, make_env
from etsac.sim.config import ScenarioConfig


@dataclass
class EvalResult:
    """Per-episode results, (E,) numpy arrays, and the first vehicle's episode for a figure.

    ``path``: (T + 1, d) positions of vehicle 0 in m, start first. ``obstacle_path``:
    (T + 1, K, d) obstacle centres of vehicle 0's scene. ``scene``: vehicle 0's obstacle_radius
    (K,), obstacle_moving (K,), target_center (d,), target_radius (float).
    """

    returns: np.ndarray
    lengths: np.ndarray
    outcomes: np.ndarray
    path: np.ndarray
    obstacle_path: np.ndarray
    scene: dict

    def summary(self) -> dict[str, float]:
        """Mean/min/max/std return, mean length, and the outcome rates over the E episodes."""
        outcomes = self.outcomes

        def rate(*codes: Outcome) -> float:
            return float(np.isin(outcomes, [int(c) for c in codes]).mean())

        return {
            "return_mean": float(self.returns.mean()),
            "return_min": float(self.returns.min()),
            "return_max": float(self.returns.max()),
            "return_std": float(self.returns.std()),
            "episode_length": float(self.lengths.mean()),
            "success_rate": rate(Outcome.success),
            "collision_rate": rate(Outcome.collision_static, Outcome.collision_moving),
            "collision_static_rate": rate(Outcome.collision_static),
            "collision_moving_rate": rate(Outcome.collision_moving),
            "out_of_area_rate": rate(Outcome.out_of_area),
            "timeout_rate": rate(Outcome.timeout),
        }


def evaluate(agent, scenario: ScenarioConfig, num_episodes: int, seed: int, device="cpu") -> EvalResult:
    """Run ``num_episodes`` deterministic episodes at once and collect their results.

    Args:
        agent: anything with ``act(state (E, S), deterministic=True) -> (E, A)``.
        scenario: the training scenario. num_episodes: E. seed: the evaluation seed stream.
        device: where the evaluation environment lives.
    """
    env = make_env(scenario, num_envs=num_episodes, device=device, seed=seed)
    state = env.reset()
    dim = scenario.dim
    position_index = [env.state_names.index(name) for name in ("x", "y", "z")[:dim]]
    area = torch.tensor(scenario.area_max, dtype=env.dtype, device=env.device)
    scene = {
        "obstacle_radius": env.scene.obstacle_radius[0].cpu().numpy().copy(),
        "obstacle_moving": env.scene.obstacle_moving[0].cpu().numpy().copy(),
        "target_center": env.scene.target_center[0].cpu().numpy().copy(),
        "target_radius": float(env.scene.target_radius[0]),
    }
    path = [env.eta[0, :dim].clone()]
    obstacle_path = [env.scene.obstacle_center[0].clone()]
    finished = torch.zeros(num_episodes, dtype=torch.bool, device=env.device)
    returns = torch.zeros(num_episodes, dtype=env.dtype, device=env.device)
    lengths = torch.zeros(num_episodes, dtype=torch.int64, device=env.device)
    outcomes = torch.zeros(num_episodes, dtype=torch.int64, device=env.device)
    for _ in range(scenario.max_steps):  # every episode ends by the step limit at the latest
        action = agent.act(state, deterministic=True)  # a = tanh(mean)
        obstacle_now = env.scene.obstacle_center[0].clone()
        state, _, terminated, truncated, info = env.step(action)
        ends_now = (terminated | truncated) & ~finished
        returns = torch.where(ends_now, info["episode_return"], returns)
        lengths = torch.where(ends_now, info["episode_length"], lengths)
        outcomes = torch.where(ends_now, info["outcome"], outcomes)
        if not bool(finished[0]):
            path.append(info["final_state"][0, position_index] * area)
            # obstacles of a finished vehicle are re-drawn at auto-reset: keep the pre-reset ones
            obstacle_path.append(obstacle_now if bool(ends_now[0]) else env.scene.obstacle_center[0].clone())
        finished |= ends_now
        if bool(finished.all()):
            break
    if not bool(finished.all()):
        raise RuntimeError(f"evaluation episodes did not end within max_steps={scenario.max_steps} steps.")
    return EvalResult(
        returns=returns.cpu().numpy(),
        lengths=lengths.cpu().numpy(),
        outcomes=outcomes.cpu().numpy(),
        path=torch.stack(path).cpu().numpy(),
        obstacle_path=torch.stack(obstacle_path).cpu().numpy(),
        scene=scene,
    )
