"""The NaN/inf guard of the training loop: the error, its one-sentence message, the parameter check.

A run stops as diverged when a loss, a logged metric, a network parameter, the temperature or an
action becomes NaN or infinite; nothing is saved then, and the message names the last good
checkpoint (C of ``Counters.last_checkpoint_step``).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import torch

from etsac.training.counters import Counters


class TrainingDiverged(RuntimeError):
    """A loss, a metric, a parameter or an action became NaN or infinite."""


def diverged(counters: Counters, what: str, checkpoint: Path, name: str = "") -> TrainingDiverged:
    """The error for ``what`` at C; ``checkpoint``: the file a resume would continue from;
    ``name``: the learner's prefix in a study (``"seed 3: "``)."""
    if counters.last_checkpoint_step is None:
        kept = "no checkpoint had been written yet"
    else:
        kept = f"the last good checkpoint is {checkpoint} (C = {counters.last_checkpoint_step})"
    return TrainingDiverged(f"training diverged at C = {counters.step}: {name}{what}; stopped without saving, {kept}.")


def all_finite(tensors: list[torch.Tensor]) -> bool:
    """Whether every tensor is free of NaN and inf (one host sync)."""
    return bool(torch.stack([t.detach().isfinite().all() for t in tensors]).all())


def step_or_diverge(env, action: torch.Tensor, counters: Counters, checkpoint: Callable[[], Path]):
    """``env.step(action)`` for actions (N, A); an action that is NaN or inf stops the run as
    diverged (``checkpoint()``: as ``diverged``'s file, asked for only then), any other refusal
    of the env is raised as it is."""
    try:
        return env.step(action)
    except ValueError:
        if not bool(torch.isfinite(action).all()):
            raise diverged(counters, "the policy produced NaN/inf actions", checkpoint()) from None
        raise
