"""The memory layout of the simulator's (N, C) tensors.

Poses, velocities and states are (N, C) tensors stored column-major, so that every elementwise
operation of the batched step, which works on whole columns, runs over contiguous memory.

``rows`` and ``assign_rows`` read and write the rows of some vehicles in a tensor or in a dataclass
of them (a ``Scene``, the disturbance ``Conditions``).
"""

from __future__ import annotations

import dataclasses

import torch


def stack_columns(columns: tuple[torch.Tensor, ...]) -> torch.Tensor:
    """Stack (N,) columns into an (N, C) tensor stored column-major (a transposed (C, N) block).

    Every later elementwise operation on such tensors then runs over contiguous memory, which is
    what makes the batched step fast; the values and the (N, C) shape are those of
    ``torch.stack(columns, dim=-1)``.
    """
    return torch.stack(columns, dim=0).transpose(0, 1)


def rows(value, ids: torch.Tensor):
    """Rows ``ids`` of a tensor, or of every tensor of a dataclass (a new one of the same type)."""
    if isinstance(value, torch.Tensor):
        return value[ids]
    return type(value)(**{f.name: getattr(value, f.name)[ids] for f in dataclasses.fields(value)})


def assign_rows(target, ids: torch.Tensor, value) -> None:
    """Write ``value`` into rows ``ids`` of ``target`` (a tensor, or a dataclass of them), in place."""
    if isinstance(target, torch.Tensor):
        target[ids] = value
        return
    for f in dataclasses.fields(target):
        getattr(target, f.name)[ids] = getattr(value, f.name)
