"""The SAC learner of ET-SAC (paper Sec. 3.3, Algorithm 1): networks, replay buffer, updates.

It knows nothing of AUVs: it sees states (N, S), actions (N, A) in [-1, 1], rewards and flags.
"""

from etsac.agent.config import Activation, SACConfig
from etsac.agent.networks import FusedTwinCritic, SquashedGaussianActor, TwinCritic, mlp, squashed_log_prob
from etsac.agent.replay_buffer import ReplayBuffer
from etsac.agent.sac import (
    SAC,
    UPDATE_METRICS,
    actor_loss,
    alpha_loss,
    critic_loss,
    done_mask,
    soft_q_target,
    soft_update_,
)

__all__ = [
    "Activation",
    "SACConfig",
    "SAC",
    "UPDATE_METRICS",
    "ReplayBuffer",
    "SquashedGaussianActor",
    "TwinCritic",
    "FusedTwinCritic",
    "mlp",
    "squashed_log_prob",
    "done_mask",
    "soft_q_target",
    "critic_loss",
    "actor_loss",
    "alpha_loss",
    "soft_update_",
]
