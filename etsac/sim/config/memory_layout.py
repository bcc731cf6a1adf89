"""The memory layout of the simulator's (N, C) tensors.

Poses, velocities and states are (N, C) tensors stored column-major, so that every elementwise
operation of the batched step, which works on whole columns, runs over contiguous memory.

``rows`` and ``assign_rows`` read and write the rows of some vehicles in a tensor or in a dataclass
of them (a ``Scene``, the disturbance ``Conditions``). A dataclass made by ``packed`` holds all its
fields as views of one block per dtype, so that reading or writing the rows of its vehicles is one
indexing operation per block instead of one per field (advanced indexing costs tens of microseconds
a call on the CPU, whatever the size).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import torch


def stack_columns(columns: tuple[torch.Tensor, ...]) -> torch.Tensor:
    """Stack (N,) columns into an (N, C) tensor stored column-major (a transposed (C, N) block).

    Every later elementwise operation on such tensors then runs over contiguous memory, which is
    what makes the batched step fast; the values and the (N, C) shape are those of
    ``torch.stack(columns, dim=-1)``.
    """
    return torch.stack(columns, dim=0).transpose(0, 1)


def index_tensor(indices: tuple[int, ...], device) -> torch.Tensor:
    """``indices`` as an int64 tensor on ``device``: built once per tuple when eager (no host copy per
    step), in the graph when compiled (``torch.compile`` does not trace through a cache)."""
    if torch.compiler.is_compiling():
        return torch.tensor(indices, dtype=torch.int64, device=device)
    return _cached_index_tensor(indices, device)


@functools.lru_cache(maxsize=128)
def _cached_index_tensor(indices: tuple[int, ...], device) -> torch.Tensor:
    return torch.tensor(indices, dtype=torch.int64, device=device)


def packed(value):
    """A copy of ``value``, a dataclass of (N, ...) tensors, whose fields are views of one block per
    dtype: a (W, N) block, vehicles along its last dimension, so that each (N,) field is a contiguous
    row of it (what the batched step reads), and an (N, k) field its k rows transposed.

    Write into such fields in place (``field.copy_(new)``): ``assign_rows`` refuses a packed
    dataclass whose field was replaced by another tensor, which its blocks would no longer reach.
    """
    tensors = {f.name: getattr(value, f.name) for f in dataclasses.fields(value)}
    first = next(iter(tensors.values()))
    n, device = first.shape[0], first.device
    layout, widths = [], {}
    for name, tensor in tensors.items():
        width = math.prod(tensor.shape[1:])
        layout.append((name, tensor.dtype, widths.get(tensor.dtype, 0), tuple(tensor.shape[1:])))
        widths[tensor.dtype] = widths.get(tensor.dtype, 0) + width
    blocks = {dtype: torch.empty(width, n, dtype=dtype, device=device) for dtype, width in widths.items()}
    result = _from_blocks(type(value), layout, blocks)
    for name, tensor in tensors.items():
        getattr(result, name).copy_(tensor)
    return result


def _from_blocks(kind, layout, blocks):
    views = {}
    for name, dtype, offset, tail in layout:
        block = blocks[dtype][offset : offset + math.prod(tail)]
        views[name] = block.view(*tail, -1).permute(len(tail), *range(len(tail)))  # (N, *tail)
    result = kind(**views)
    result._packing = (layout, blocks, views)
    return result


def _packing(value):
    packing = getattr(value, "_packing", None)
    if packing is not None:
        for name, view in packing[2].items():
            if getattr(value, name) is not view:
                raise RuntimeError(
                    f"{type(value).__name__}.{name} was replaced by another tensor; a packed "
                    f"dataclass must be written in place ({name}.copy_(...))."
                )
    return packing


def rows(value, ids: torch.Tensor):
    """Rows ``ids`` of a tensor, or of every tensor of a dataclass (a new one of the same type,
    packed like ``value`` if it is)."""
    if isinstance(value, torch.Tensor):
        return value[ids]
    packing = _packing(value)
    if packing is not None:
        layout, blocks, _ = packing
        return _from_blocks(type(value), layout, {dtype: block[:, ids] for dtype, block in blocks.items()})
    return type(value)(**{f.name: getattr(value, f.name)[ids] for f in dataclasses.fields(value)})


def assign_rows(target, ids: torch.Tensor, value) -> None:
    """Write ``value`` into rows ``ids`` of ``target`` (a tensor, or a dataclass of them), in place."""
    if isinstance(target, torch.Tensor):
        target[ids] = value
        return
    mine, theirs = _packing(target), _packing(value)
    if mine is not None and theirs is not None and mine[0] == theirs[0]:  # the same layout: block by block
        for dtype, block in mine[1].items():
            block[:, ids] = theirs[1][dtype]
        return
    for f in dataclasses.fields(target):
        getattr(target, f.name)[ids] = getattr(value, f.name)
