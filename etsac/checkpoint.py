"""Checkpoint files: the format, the atomic write, and the one reader (resume and ``load_policy``).

Below both the training app (``etsac.training``, which writes them) and ``etsac.policy`` (which
reads them): it imports only ``etsac.atomic``. Where the files lie in a run directory, and which
one a run's name stands for: ``etsac.run_directory``.

A checkpoint is ``torch.save`` of a dict (format ``"etsac-checkpoint-v1"``):

- ``"format"``: ``"etsac-checkpoint-v1"``;
- ``"agent"``: ``SAC.state_dict()`` (networks, target networks, optimizers, log_alpha);
- ``"counters"``: ``step`` (C, vehicle-steps), ``env_steps`` (calls of env.step), ``updates``,
  ``episodes`` (finished training episodes);
- ``"rng"``: torch's CPU generator state, CUDA generator states when on a GPU, numpy's and Python's;
- ``"config"``: the resolved config as plain values (``etsac.training.config.config_to_dict``);
- ``"metrics"``: the last evaluation (a dict of floats, empty before the first one);
- ``"buffer"`` (only with ``save_buffer=true`` in ``latest.pt``): ``ReplayBuffer.state_dict()``;
- ``"env"``: the training environment's tensors (``AUVEnv.state_dict()``), so that a resumed run
  continues mid-episode exactly where the saved one was;
- ``"workspace"``: the training loop's own bookkeeping (next evaluation/log/checkpoint steps,
  best return, metric sums of the open log interval, elapsed wall time).

Files are written with ``etsac.atomic.atomic_write`` (temporary file, fsync, ``os.replace``, folder
fsync), so a crash or SIGKILL at any moment leaves either the old or the new checkpoint.
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import torch

from etsac.atomic import atomic_torch_save

FORMAT = "etsac-checkpoint-v1"


class CheckpointError(ValueError):
    """A checkpoint cannot be used; the message says which file and why."""


def save_checkpoint(checkpoint: dict, path: Path) -> Path:
    """Write a checkpoint dict to ``path`` atomically (``etsac.atomic.atomic_torch_save``)."""
    return atomic_torch_save(checkpoint, path)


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


def read_checkpoint(path: str | Path, device="cpu", require: tuple[str, ...] = (), format: str = FORMAT) -> dict:
    """Load a checkpoint onto ``device`` and check its format: the one reader of checkpoint files.

    Args:
        path: the file. device: where its tensors are put. require: top-level entries it must have
            (``load_policy`` needs ``agent`` and a ``config`` with ``scenario`` and ``agent``).
        format: the ``"format"`` entry it must carry (a study checkpoint's is
            ``etsac.run_directory.STUDY_FORMAT``).

    Raises ``CheckpointError`` with one sentence (missing, unreadable, foreign, incomplete).
    Checkpoints are pickles (``weights_only=False``): load only files you trust.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint at {path}.")
    try:
        checkpoint = torch.load(path, map_location=torch.device(device), weights_only=False)
    except Exception as err:  # torch raises many kinds (pickle, zip, EOF) for a torn or foreign file
        raise CheckpointError(
            f"checkpoint '{path}' cannot be read: {type(err).__name__}: {str(err).splitlines()[0]}"
        ) from None
    if not isinstance(checkpoint, dict) or checkpoint.get("format") != format:
        found = checkpoint.get("format") if isinstance(checkpoint, dict) else type(checkpoint).__name__
        raise CheckpointError(f"'{path}' is not an {format} checkpoint (format: {found!r}).")
    for key in require:
        if key not in checkpoint:
            raise CheckpointError(f"checkpoint '{path}' has no '{key}' entry.")
    if "config" in require:
        config = checkpoint["config"]
        if not isinstance(config, dict) or "scenario" not in config or "agent" not in config:
            raise CheckpointError(f"checkpoint '{path}': config must hold 'scenario' and 'agent' sections.")
    return checkpoint
