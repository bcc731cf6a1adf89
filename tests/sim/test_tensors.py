"""The batched tensors' layout helpers: column-major stacks and packed dataclasses of rows."""

from dataclasses import dataclass

import pytest
import torch

from etsac.sim.config.memory_layout import assign_rows, packed, rows, stack_columns
from etsac.sim.disturbances.config import ActuatorConfig, DisturbanceConfig, ForceConfig
from etsac.sim.disturbances.episode_draws import draw_conditions


@dataclass
class _Rows:
    scalar: torch.Tensor  # (N,) float
    block: torch.Tensor  # (N, 2, 3) float
    count: torch.Tensor  # (N,) int64
    flag: torch.Tensor  # (N, 2) bool


def _example(n: int, seed: int) -> _Rows:
    g = torch.Generator().manual_seed(seed)
    return _Rows(
        torch.rand(n, generator=g),
        torch.randn(n, 2, 3, generator=g),
        torch.randint(0, 9, (n,), generator=g),
        torch.rand(n, 2, generator=g) > 0.5,
    )


def _fields(value: _Rows) -> dict:
    return {name: getattr(value, name) for name in ("scalar", "block", "count", "flag")}


def test_stack_columns_has_the_values_of_torch_stack_and_contiguous_columns():
    columns = tuple(torch.arange(5.0) + 10 * k for k in range(3))
    stacked = stack_columns(columns)
    assert torch.equal(stacked, torch.stack(columns, dim=-1))
    assert stacked[:, 1].is_contiguous()


def test_a_packed_dataclass_reads_and_writes_rows_like_the_plain_one():
    plain, other = _example(7, 0), _example(3, 1)
    pack = packed(plain)
    for name, value in _fields(plain).items():  # the same values and dtypes, each (N,) field contiguous
        assert torch.equal(getattr(pack, name), value) and getattr(pack, name).dtype == value.dtype
    assert pack.scalar.is_contiguous() and pack.count.is_contiguous()
    ids = torch.tensor([5, 0, 3])
    for name, value in _fields(rows(pack, ids)).items():
        assert torch.equal(value, getattr(plain, name)[ids])
    assign_rows(pack, ids, packed(other))  # block by block
    assign_rows(plain, ids, other)  # field by field
    for name, value in _fields(plain).items():
        assert torch.equal(getattr(pack, name), value), name
    pack.scalar.copy_(pack.scalar + 1)  # in place: the blocks see it
    assert torch.equal(rows(pack, ids).scalar, plain.scalar[ids] + 1)


def test_a_packed_dataclass_refuses_a_field_replaced_by_another_tensor():
    pack = packed(_example(4, 0))
    pack.count = pack.count + 1  # no longer a view of the blocks
    with pytest.raises(RuntimeError, match="count was replaced"):
        assign_rows(pack, torch.tensor([1]), packed(_example(1, 2)))


def test_the_disturbance_conditions_are_packed_and_their_rows_match_a_draw_of_those_vehicles():
    cfg = DisturbanceConfig(
        actuator=ActuatorConfig(delay_steps=(0, 3), lag_time=(0.1, 1.0)), force=ForceConfig(amplitude=(1.0, 2.0, 3.0))
    )
    keys, episode = torch.arange(10) * 7919, torch.arange(10) % 3
    conditions = draw_conditions(cfg, 2, keys, episode)
    ids = torch.tensor([8, 2, 5])
    alone = draw_conditions(cfg, 2, keys[ids], episode[ids])
    taken = rows(conditions, ids)
    for name in ("current_speed", "force_phase", "delay", "stuck", "delay_line", "lag_time"):
        assert torch.equal(getattr(taken, name), getattr(alone, name)), name
