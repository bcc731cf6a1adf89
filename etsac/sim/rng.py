"""Counter-based random numbers: one independent stream per vehicle, batched, on any device.

A layout drawn for vehicle i depends only on (its seed, its episode index, the draw index), never
on how many other vehicles share the batch or which of them reset in the same step. That is what
makes a batch of N reproduce N single runs with the matching seeds, and it needs no
``torch.Generator`` per vehicle.

The mixer is a 32-bit integer hash (xor-shift-multiply, in the style of Wang/lowbias32) computed in
int64 with multipliers below 2**31, so every product stays below 2**63 and no overflow occurs
(``_mix64``, the reference). On the CPU, outside ``torch.compile``, the same bits are computed on
int32 lanes that hold the 32 bits in two's complement (``_mix_lanes_``): ATen's int32 multiply
keeps the low 32 bits of the product (vector ``mullo`` instructions) and masking makes each right
shift a logical one. The lanes compute the (N, M) blocks of draws (``_block``), where the int64
hash needs emulated 64-bit vector multiplies and twice the memory traffic: about 10x faster on an
(N, 12) block; ``tests/sim/test_rng.py`` checks them bit for bit against the reference. The
per-key hashes (N,) stay on int64, where the conversions would cost more than they save.
Compiled graphs and CUDA use the reference: code generated from int32 products may rely on signed
overflow never happening, and then differs.
"""

from __future__ import annotations

import torch

_MASK32 = 0xFFFFFFFF
_MUL_A = 0x7FEB352D
_MUL_B = 0x5BD1E995
_GOLDEN = 0x9E3779B9
_STEP_BIT = 1 << 31


def _mix64(x: torch.Tensor) -> torch.Tensor:
    """The hash on int64 (the reference): x ^= x >> 16; x *= A; x ^= x >> 15; x *= B; x ^= x >> 16, mod 2**32."""
    x = x & _MASK32
    x = x ^ (x >> 16)
    x = (x * _MUL_A) & _MASK32
    x = x ^ (x >> 15)
    x = (x * _MUL_B) & _MASK32
    return x ^ (x >> 16)


def _lanes(x: torch.Tensor) -> torch.Tensor:
    """The low 32 bits of int64 values as int32 lanes (values >= 2**31 become negative): ATen's
    int64 -> int32 conversion truncates (checked bit for bit in ``tests/sim/test_rng.py``)."""
    return x.to(torch.int32)


def _mix_lanes_(x: torch.Tensor) -> torch.Tensor:
    """``_mix64`` on int32 lanes, in place on ``x`` (the CPU fast path, bit-identical; in place
    because large eager temporaries cost more than the arithmetic)."""
    t = x >> 16
    x ^= t.bitwise_and_(0xFFFF)  # the mask makes the arithmetic shift a logical one
    x *= _MUL_A  # the low 32 bits of the product
    t = x >> 15
    x ^= t.bitwise_and_(0x1FFFF)
    x *= _MUL_B
    t = x >> 16
    x ^= t.bitwise_and_(0xFFFF)
    return x


def _on_lanes(x: torch.Tensor) -> bool:
    """Whether the int32 lanes compute the hash here: eager, on the CPU."""
    return x.device.type == "cpu" and not torch.compiler.is_compiling()


def mix32(x: torch.Tensor) -> torch.Tensor:
    """Hash int64 values in [0, 2**32) to int64 values in [0, 2**32), elementwise (the keys' and
    counters' hashes; the (N, M) blocks of draws go through ``_block``)."""
    return _mix64(x)


def _block(row_keys: torch.Tensor, column_keys: torch.Tensor, dtype, by_column: bool) -> torch.Tensor:
    """Uniforms in [0, 1), (N, M): the top 24 bits of mix32(row_keys[i] ^ column_keys[j]) over
    2**24 (both int64 in [0, 2**32)); ``by_column``: stored column by column (a transposed (M, N)
    block, each draw ``u[:, j]`` a contiguous (N,) column), else row by row."""
    if by_column:
        rows, columns = row_keys[None, :], column_keys[:, None]
    else:
        rows, columns = row_keys[:, None], column_keys[None, :]
    if _on_lanes(row_keys):
        bits = _mix_lanes_(_lanes(rows) ^ _lanes(columns))
        u = (bits >> 8).bitwise_and_(0xFFFFFF).to(dtype).mul_(1.0 / 16777216.0)
    else:
        u = (_mix64(rows ^ columns) >> 8).to(dtype) * (1.0 / 16777216.0)
    return u.T if by_column else u


def stream_keys(seeds: torch.Tensor) -> torch.Tensor:
    """Per-vehicle stream keys from integer seeds, shape (N,) int64 -> (N,) int64."""
    low = seeds & _MASK32
    high = (seeds >> 32) & _MASK32
    return mix32(low ^ mix32(high + _GOLDEN))


def uniform(keys: torch.Tensor, episode: torch.Tensor, counters: torch.Tensor, dtype=torch.float32) -> torch.Tensor:
    """Uniform samples in [0, 1) for each vehicle's stream.

    Args:
        keys: (N,) int64 stream keys from ``stream_keys``.
        episode: (N,) int64 episode index of each vehicle (its own reset count).
        counters: (M,) int64 draw indices, the same for every vehicle.
        dtype: floating dtype of the result.

    Returns:
        (N, M) tensor; entry (i, j) depends only on ``keys[i], episode[i], counters[j]``.
    """
    return _block(
        episode_keys(keys, episode), mix32(counters * 2 + 1), dtype, by_column=False
    )  # 24 random bits -> [0, 1)


def salted_keys(keys: torch.Tensor, salt: int) -> torch.Tensor:
    """Keys of another family of streams of the same vehicles, (N,) int64 -> (N,) int64.

    The disturbances draw from ``salted_keys(keys, salt)`` so that turning them on never changes
    the layouts a vehicle sees (those use ``keys`` itself).
    """
    return mix32(keys ^ mix32(torch.full_like(keys, salt & _MASK32)))


def normal_from_uniform(u1: torch.Tensor, u2: torch.Tensor) -> torch.Tensor:
    """Standard normal samples from two uniform tensors in [0, 1) (Box-Muller), same shape."""
    radius = torch.sqrt(-2.0 * torch.log1p(-u1))  # 1 - u1 in (0, 1]: finite
    return radius * torch.cos(2.0 * torch.pi * u2)


def episode_keys(keys: torch.Tensor, episode: torch.Tensor) -> torch.Tensor:
    """The key of each vehicle's episode ``episode`` (N,) in its stream ``keys`` (N,), int64 (N,):
    what ``uniform`` and ``step_uniform`` hash first (constant over an episode)."""
    return mix32(keys ^ mix32(episode + _GOLDEN))


def step_hashes(count: int, device=None) -> torch.Tensor:
    """The hash of each step index 0 .. count - 1 that ``step_uniform`` mixes into the episode key,
    (count,) int64: a table, so that a step looks it up instead of hashing its step counters."""
    return mix32((torch.arange(count, device=device) * 2 + 1) | _STEP_BIT)


def step_uniform(
    keys: torch.Tensor,
    episode: torch.Tensor,
    step: torch.Tensor,
    columns: torch.Tensor,
    dtype=torch.float32,
    episode_key: torch.Tensor | None = None,
    step_hash: torch.Tensor | None = None,
) -> torch.Tensor:
    """Uniforms in [0, 1) for draws within an episode, one hash per draw: (N, M).

    Entry (i, j) depends only on ``keys[i], episode[i], step[i]`` (int64, (N,)) and the draw index
    ``columns[j]`` (int64, (M,)): a key per vehicle and step is hashed once, and each draw mixes it
    with its index's own hash (a constant of the M columns). The result is stored column by column
    (a transposed (M, N) block), so each draw ``u[:, j]`` is a contiguous (N,) column.

    ``episode_key`` (``episode_keys(keys, episode)``) and ``step_hash`` (``step_hashes(...)[step]``),
    where the caller keeps them, replace their computation (the same values).
    """
    if episode_key is None:
        episode_key = episode_keys(keys, episode)
    if step_hash is None:
        # The step's input has bit 31 set, which no counter of ``uniform`` has (counters < 2**30): the
        # hashes of steps and of per-episode counters never coincide (mix32 is a bijection on 32 bits).
        step_hash = mix32((step * 2 + 1) | _STEP_BIT)
    step_key = mix32(episode_key ^ step_hash)  # (N,)
    return _block(step_key, mix32(columns * 2 + 1), dtype, by_column=True)


def normal_pair(u1: torch.Tensor, u2: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Two independent standard normals from two uniforms in [0, 1) (both halves of Box-Muller)."""
    radius = torch.sqrt(-2.0 * torch.log1p(-u1))
    angle = 2.0 * torch.pi * u2
    return radius * torch.cos(angle), radius * torch.sin(angle)


def vehicle_seeds(seed: int, seeds, num_envs: int, device) -> torch.Tensor:
    """The (N,) int64 stream seeds of an environment's N vehicles: ``seeds`` (N non-negative integers,
    one per vehicle), or ``seed + i`` for vehicle i when ``seeds`` is ``None``."""
    if seeds is None:
        return seed + torch.arange(num_envs, device=device, dtype=torch.int64)
    if len(seeds) != num_envs or any(isinstance(v, bool) or int(v) != v or v < 0 for v in seeds):
        raise ValueError(f"seeds must be {num_envs} non-negative integers (one per vehicle), got {list(seeds)!r}.")
    return torch.tensor([int(v) for v in seeds], device=device, dtype=torch.int64)
