"""etsac's SAC update against Stable-Baselines3 SAC at the paper's sizes, side by side.

Both use the Table 2 networks (policy 320-320-160, twin Q 320-320-160-80, ReLU), Adam at 3e-4,
gamma 0.99, tau 0.005, automatic temperature, one torch thread, and a replay buffer filled with
random transitions of the paper's state and action sizes. Only the gradient updates are timed:
``SAC.train(gradient_steps=G)`` for Stable-Baselines3, ``G`` calls of ``etsac`` ``SAC.update``
on sampled batches for etsac, interleaved round by round. Needs ``pip install stable-baselines3``.

    python experiments/bench/sb3_updates.py
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import SAC as SB3SAC
from updates import SIZES, make  # this folder's helper: a learner and a filled buffer at the paper's sizes


class RandomBoxEnv(gym.Env):
    """Random observations of the paper's sizes; only used to fill SB3's buffer."""

    def __init__(self, state_dim: int, action_dim: int):
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (state_dim,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (action_dim,), np.float32)

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        return self.observation_space.sample().clip(-3, 3), {}

    def step(self, action):
        return self.observation_space.sample().clip(-3, 3), float(np.random.randn() * 0.01), False, False, {}


def make_sb3_sac(dim: str) -> SB3SAC:
    """Stable-Baselines3 SAC at the paper's sizes for ``dim`` ("2d" or "3d"), its buffer filled."""
    state_dim, action_dim, batch, entropy = SIZES[dim]
    env = RandomBoxEnv(state_dim, action_dim)
    policy_kwargs = dict(net_arch=dict(pi=[320, 320, 160], qf=[320, 320, 160, 80]), activation_fn=torch.nn.ReLU)
    sb3 = SB3SAC(
        "MlpPolicy",
        env,
        learning_rate=3e-4,
        buffer_size=10_000,
        learning_starts=990,
        batch_size=batch,
        tau=0.005,
        gamma=0.99,
        ent_coef="auto",
        target_entropy=entropy,
        policy_kwargs=policy_kwargs,
        device="cpu",
        verbose=0,
    )
    sb3.learn(total_timesteps=1_000)  # fills the buffer with 1,000 transitions; ten updates past learning_starts
    return sb3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--updates", type=int, default=40)
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"# torch {torch.__version__}, 1 thread")
    for dim in SIZES:
        sb3 = make_sb3_sac(dim)
        agent, buffer, batch = make(dim)
        times = {"etsac": [], "sb3": []}
        for _ in range(args.rounds):
            start = time.perf_counter()
            for _ in range(args.updates):
                agent.update(buffer.sample(batch))
            times["etsac"].append((time.perf_counter() - start) / args.updates)
            start = time.perf_counter()
            sb3.train(gradient_steps=args.updates, batch_size=batch)
            times["sb3"].append((time.perf_counter() - start) / args.updates)
        ours, theirs = statistics.median(times["etsac"]), statistics.median(times["sb3"])
        print(
            f"{dim} batch {batch}: etsac {ours * 1e3:.2f} ms/update, Stable-Baselines3 {theirs * 1e3:.2f} ms/update, "
            f"etsac takes {ours / theirs:.2f} of SB3's time",
            flush=True,
        )


if __name__ == "__main__":
    main()
