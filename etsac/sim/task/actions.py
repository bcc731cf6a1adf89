"""The action of a step: what ``AUVEnv.step`` accepts (Eq. (25): a in [-1, 1], scaled to +-tau_max)."""

from __future__ import annotations

import torch


def check_action(action, num_envs: int, action_dim: int) -> None:
    """Refuse an action that is not a finite (num_envs, action_dim) tensor in [-1, 1]."""
    if not isinstance(action, torch.Tensor):
        raise TypeError(
            f"action must be a torch.Tensor of shape ({num_envs}, {action_dim}), got {type(action).__name__}."
        )
    if action.shape != (num_envs, action_dim):
        raise ValueError(f"action must have shape ({num_envs}, {action_dim}), got {tuple(action.shape)}.")
    in_range = action.abs() <= 1.0 + 1e-6  # False for NaN as well
    if not bool(in_range.all()):
        if not bool(torch.isfinite(action).all()):
            raise ValueError("action contains NaN or inf; the policy or controller produced invalid values.")
        worst = action.flatten()[action.abs().flatten().argmax()]
        raise ValueError(f"action must lie in [-1, 1] (it is scaled to +-tau_max); got {float(worst):.8g}.")
