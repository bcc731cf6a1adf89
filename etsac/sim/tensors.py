"""The memory layout of the simulator's (N, C) tensors.

Poses, velocities and states are (N, C) tensors stored column-major, so that every elementwise
operation of the batched step, which works on whole columns, runs over contiguous memory.
"""

from __future__ import annotations

import torch


def stack_columns(columns: tuple[torch.Tensor, ...]) -> torch.Tensor:
    """Stack (N,) columns into an (N, C) tensor stored column-major (a transposed (C, N) block).

    Every later elementwise operation on such tensors then runs over contiguous memory, which is
    what makes the batched step fast; the values and the (N, C) shape are those of
    ``torch.stack(columns, dim=-1)``.
    """
    return torch.stack(columns, dim=0).transpose(0, 1)
