"""The random streams of S independent learners: one ``torch.Generator`` per learner.

A single run draws everything it draws during training (the policy's noise chi when it acts, the
minibatch indices, the noise of the two reparameterised actions of an update) from torch's global
generator, seeded with the run's seed. A study of S learners in one process gives learner k a
generator of its own, in the state the global one has in a single run of seed k at the same point,
and makes each of learner k's draws from it in the single run's order; so learner k draws exactly
the numbers that single run draws (``tests/training/test_study.py``).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch


class LearnerStreams:
    """S generators on ``device``; draws are stacked along a leading learner dimension.

    Args:
        states: each learner's generator state (``torch.Generator.get_state()`` of the device's
            generator type).
        device: where the generators draw.
    """

    def __init__(self, states: Sequence[torch.Tensor], device):
        self.device = torch.device(device)
        self.generators = []
        for state in states:
            generator = torch.Generator(device=self.device)
            generator.set_state(state)
            self.generators.append(generator)

    def __len__(self) -> int:
        return len(self.generators)

    def normal(self, *shape: int, dtype=torch.float32) -> torch.Tensor:
        """Standard normals (S, *shape): learner k's from its own generator."""
        return torch.stack([torch.randn(shape, generator=g, device=self.device, dtype=dtype) for g in self.generators])

    def randint(self, high: int, count: int) -> torch.Tensor:
        """Integers uniform in [0, high), (S, count) int64: learner k's from its own generator."""
        return torch.stack([torch.randint(0, high, (count,), generator=g, device=self.device) for g in self.generators])

    def get_state(self, learner: int) -> torch.Tensor:
        return self.generators[learner].get_state()

    def set_state(self, learner: int, state: torch.Tensor) -> None:
        self.generators[learner].set_state(state)
