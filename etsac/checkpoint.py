"""Checkpoint files: the format, atomic writing, and loading for resume.

A checkpoint is ``torch.save`` of a dict (format ``"etsac-checkpoint-v1"``):

- ``"format"``: ``"etsac-checkpoint-v1"``;
- ``"agent"``: ``SAC.state_dict()`` (networks, target networks, optimizers, log_alpha);
- ``"counters"``: ``step`` (C, vehicle-steps), ``env_steps`` (calls of env.step), ``updates``,
  ``episodes`` (finished training episodes);
- ``"rng"``: torch's CPU generator state, CUDA generator states when on a GPU, numpy's and Python's;
- ``"config"``: the resolved config as plain values (``etsac.config.config_to_dict``);
- ``"metrics"``: the last evaluation (a dict of floats, empty before the first one);
- ``"buffer"`` (only with ``save_buffer=true`` in ``latest.pt``): ``ReplayBuffer.state_dict()``;
- ``"env"``: the training environment's tensors (``etsac.env_state``), so that a resumed run
  continues mid-episode exactly where the saved one was;
- ``"workspace"``: the training loop's own bookkeeping (next evaluation/log/checkpoint steps,
  best return, metric sums of the open log interval, elapsed wall time).

Files are written atomically: a temporary file in the same folder, flushed and fsync'ed, then
``os.replace``'d over the target (and the folder fsync'ed), so a crash or SIGKILL at any moment
leaves either the old or the new checkpoint, never a torn one.
"""

from __future__ import annotations

import os
import random
from pathlib import Path
from typing import Any

import numpy as np
import torch

FORMAT = "etsac-checkpoint-v1"
LATEST = "latest.pt"
BEST = "best.pt"


class CheckpointError(RuntimeError):
    """A checkpoint cannot be used; the message says which file and why."""


def atomic_save(obj: Any, path: Path) -> None:
    """``torch.save(obj)`` to ``path`` atomically (temp file + fsync + os.replace + dir fsync)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        with open(temporary, "wb") as handle:
            torch.save(obj, handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)
    finally:
        os.close(directory)


def rng_state(device: torch.device) -> dict:
    """Every random generator the training loop draws from (the simulator has none of its own)."""
    state = {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}
    if device.type == "cuda":
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def set_rng_state(state: dict, device: torch.device) -> None:
    torch.set_rng_state(state["torch"])
    np.random.set_state(state["numpy"])
    random.setstate(state["python"])
    if device.type == "cuda" and "cuda" in state:
        torch.cuda.set_rng_state_all(state["cuda"])


def load_checkpoint(path: Path) -> dict:
    """Load a checkpoint onto the CPU and check its format; raises ``CheckpointError``."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint at {path}; resume needs a run directory with checkpoints/{LATEST}.")
    try:
        checkpoint = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as err:  # a torn or foreign file
        raise CheckpointError(f"cannot read checkpoint {path}: {err}.") from None
    if not isinstance(checkpoint, dict) or checkpoint.get("format") != FORMAT:
        found = checkpoint.get("format") if isinstance(checkpoint, dict) else type(checkpoint).__name__
        raise CheckpointError(f"{path} is not an {FORMAT} checkpoint (format: {found!r}).")
    return checkpoint
