"""The random policy: actions uniform in [-1, 1]^A, from its own seeded generator.

What the paper's curves show left of the red line (Sec. 4: "the random strategy without
learning"). It ignores the state except for its batch size.
"""

from __future__ import annotations

import torch


class RandomPolicy:
    """States (N, S) -> actions (N, action_dim) uniform in [-1, 1].

    Args:
        action_dim: A (2 in 2D, 3 in 3D). seed: seed of the policy's own ``torch.Generator``
            (the global torch RNG is left alone). device: where the actions are made.

    The draws depend on the seed and on the sequence of batch sizes asked for.
    """

    def __init__(self, action_dim: int, seed: int = 0, device="cpu"):
        if action_dim < 1:
            raise ValueError(f"action_dim must be at least 1, got {action_dim}.")
        self.action_dim = action_dim
        self.device = torch.device(device)
        self.generator = torch.Generator(device=self.device)
        self.generator.manual_seed(seed)

    def __call__(self, state: torch.Tensor) -> torch.Tensor:
        n = state.shape[0]
        u = torch.rand(n, self.action_dim, generator=self.generator, device=self.device, dtype=state.dtype)
        return 2.0 * u - 1.0
