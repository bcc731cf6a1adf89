"""One learner of Algorithm 1 (``seed=<n>``): its environment, agent and replay buffer, and one record.

``SingleRun`` builds what Algorithm 1's lines 1-4 initialise, makes one vector step of lines 11-35
(``collect_and_learn``: act, step the N vehicles, store their transitions, U updates once learning
started) and hands its states to its ``LearnerRecord`` when a checkpoint is written. The loop
around it is ``etsac.training.loop.train``; ``run.train()`` runs it.

Host synchronisation happens only at log intervals (metric means, the NaN/inf check), evaluations
and checkpoints; between them everything stays on the device.
"""

from __future__ import annotations

import logging
import random
from pathlib import Path

import numpy as np
import torch

from etsac import checkpoint as ckpt
from etsac.agent import SAC, ReplayBuffer
from etsac.sim import make_env
from etsac.training.config import TrainConfig, learning_threshold
from etsac.training.counters import Counters
from etsac.training.diverged import step_or_diverge
from etsac.training.periodic_eval import periodic_evaluation
from etsac.training.record import LearnerParts, LearnerRecord, learner_parts

log = logging.getLogger(__name__)


class SingleRun:
    """One training run in ``run_dir``.

    Args:
        cfg: the validated ``TrainConfig``. run_dir: where everything is written.
        checkpoint: a loaded checkpoint to continue from (``resume``), or ``None`` for a new run.
        initial_agent: for a new run, an agent's ``state_dict`` whose networks and temperature
            replace the random ones of Algorithm 1, lines 2-3 (``init_from``: fine-tuning).
    """

    def __init__(
        self, cfg: TrainConfig, run_dir: Path, checkpoint: dict | None = None, initial_agent: dict | None = None
    ):
        self.cfg, self.run_dir, self.device = cfg, Path(run_dir), torch.device(cfg.device)
        torch.manual_seed(cfg.seed)
        np.random.seed(cfg.seed % 2**32)
        random.seed(cfg.seed)
        # Algorithm 1, line 1: initialise the environment (N vehicles, vehicle i on stream seed + i).
        self.env = make_env(
            cfg.scenario, num_envs=cfg.num_envs, device=self.device, seed=cfg.seed, compile=cfg.compile_env
        )
        # Algorithm 1, lines 2-3: Q_theta1, Q_theta2, pi_omega at random; targets theta_bar_k <- theta_k.
        self.agent = SAC(self.env.state_dim, self.env.action_dim, cfg.agent, device=self.device)
        if initial_agent is not None and checkpoint is None:  # init_from: another run's networks instead
            try:
                self.agent.load_networks(initial_agent)
            except ValueError as err:
                raise ckpt.CheckpointError(f"init_from={cfg.init_from} cannot start this run: {err}.") from None
        # Algorithm 1, line 4: replay buffer D of capacity B, empty.
        self.buffer = ReplayBuffer(
            cfg.agent.buffer_capacity, self.env.state_dim, self.env.action_dim, device=self.device
        )
        self.learning_threshold = learning_threshold(cfg.agent)  # |D| at which learning starts
        self.learning = False
        if checkpoint is None:
            self.counters = Counters.new(cfg)  # Algorithm 1, line 5: C <- 0
            # Algorithm 1, lines 8-10: t <- 0, A <- [0, 0], E_d, E_r <- 0, s <- s_0 (every vehicle).
            self.state = self.env.reset()
        else:
            self.counters = Counters.restored(checkpoint, cfg)
            self.state = self._load(learner_parts(checkpoint))
        self.record = LearnerRecord(cfg, self.run_dir, self.counters, checkpoint)
        self.records = [self.record]
        self.stats = self.record.stats
        self.learning_started()

    def _load(self, parts: LearnerParts) -> torch.Tensor:
        """Continue from a checkpoint's states: agent, buffer (if saved), env, then the generators."""
        self.agent.load_state_dict(parts.agent)
        if parts.buffer is not None:
            self.buffer.load_state_dict(parts.buffer)
        else:
            log.warning(
                "the checkpoint holds no replay buffer (save_buffer=false): D starts empty and learning "
                "waits until it refills"
            )
        state = self.env.load_state_dict(parts.env)
        ckpt.set_rng_state(parts.rng, self.device)
        return state

    def train(self) -> dict[str, float]:
        """Algorithm 1 until C reaches ``total_steps`` (``etsac.training.loop.train``)."""
        from etsac.training.loop import train

        return train(self)

    # ------------------------------------------------------------ the loop's steps
    def learning_started(self) -> bool:
        """Algorithm 1, line 27: |D| == B (``learning_starts`` = 0), else |D| >= learning_starts.
        D only grows, so once true it stays true."""
        if not self.learning:
            self.learning = len(self.buffer) >= self.learning_threshold
        return self.learning

    def collect_and_learn(self) -> None:
        """One vector step of Algorithm 1 for all N vehicles, then U updates once learning started."""
        state, counters = self.state, self.counters
        # Algorithm 1, lines 12-13: mu, ln sigma <- pi_omega(s); a = tanh(mu + sigma chi), chi ~ N(0, 1)
        # (the squashed Gaussian of Eq. (41); the environment scales a to +-tau_max).
        action = self.agent.act(state)
        # Algorithm 1, lines 14-25: partial states and rewards, A and done (lines 15-17), E_d
        # (lines 18-20), E_r (lines 21-23), s' (Eq. (24)) and r (Eq. (32)), all inside env.step.
        next_state, reward, terminated, truncated, info = step_or_diverge(
            self.env, action, self.counters, self.checkpoint_path
        )
        # Algorithm 1, line 26: D <- D u {(s, a, s', r)} with s' the true next state (before any
        # auto-reset) and the done flags kept apart: terminated (A = [1, x]) and truncated (A = [0, 1]).
        self.buffer.add(state, action, reward, info["final_state"], terminated, truncated)
        self.stats.add_step(reward, terminated, truncated, info)
        counters.step += self.env.num_envs  # C counts vehicle-steps
        counters.env_steps += 1
        # Algorithm 1, line 27: if |D| == B then (or |D| >= learning_starts).
        if self.learning or self.learning_started():
            for _ in range(self.cfg.agent.updates_per_step):
                batch = self.buffer.sample(self.cfg.agent.batch_size)  # Algorithm 1, line 28
                metrics = self.agent.update(batch)  # Algorithm 1, lines 29-32: Eq. (38), (44), (47), (39)
                self.stats.add_update(metrics)
                counters.updates += 1
        # Algorithm 1, line 35: t <- t + 1, s <- s'. Line 36 (until done) and lines 8-10 (reset)
        # happen per vehicle inside env.step: a finished vehicle already starts its next episode.
        self.state = next_state

    def evaluate(self, episodes: int, record_obstacles: bool = False) -> list[tuple[dict, object]]:
        """``episodes`` deterministic episodes of the evaluation seed: [(summary, episodes)]."""
        agent, cfg = self.agent, self.cfg
        return [
            periodic_evaluation(
                lambda state: agent.act(state, deterministic=True),
                cfg.scenario,
                episodes,
                seed=cfg.eval_seed_offset + cfg.seed,
                device=self.device,
                record_obstacles=record_obstacles,
            )
        ]

    # ------------------------------------------------------------ checkpoints
    def parameters(self, k: int = 0) -> list[torch.Tensor]:
        """Every tensor of the networks and the temperature (for the NaN/inf check)."""
        agent = self.agent
        return [p for module in (agent.actor, agent.critic, agent.critic_target) for p in module.parameters()] + [
            agent.log_alpha
        ]

    def parts(self, k: int = 0, with_buffer: bool = False) -> LearnerParts:
        """The states a checkpoint of this run holds."""
        buffer = self.buffer.state_dict() if with_buffer else None
        return LearnerParts(self.agent.state_dict(), self.env.state_dict(), buffer, ckpt.rng_state(self.device))

    def checkpoint_path(self) -> Path:
        """The checkpoint a ``resume=`` of this run continues from."""
        return self.record.checkpoint_path()

    def save_checkpoint(self) -> dict:
        """Write checkpoints/latest.pt atomically (after checking that the parameters are finite)."""
        return self.record.save_latest(self.parts(with_buffer=self.cfg.save_buffer), self.parameters())
