"""Counter-based per-vehicle random streams (etsac/sim/rng.py)."""

from __future__ import annotations

import torch

from etsac.sim import rng


def _mix32_int64(x: torch.Tensor) -> torch.Tensor:
    """The hash as first written, on int64 with explicit masks: the reference for the int32 lanes."""
    x = x & 0xFFFFFFFF
    x = x ^ (x >> 16)
    x = (x * 0x7FEB352D) & 0xFFFFFFFF
    x = x ^ (x >> 15)
    x = (x * 0x5BD1E995) & 0xFFFFFFFF
    return x ^ (x >> 16)


def test_the_int32_lane_hash_is_bit_identical_to_the_int64_formula():
    edges = torch.tensor([0, 1, 2**15, 2**16 - 1, 2**31 - 1, 2**31, 2**31 + 1, 2**32 - 2, 2**32 - 1])
    values = torch.cat((edges, torch.randint(0, 2**32, (100_003,), generator=torch.Generator().manual_seed(0))))

    def on_lanes(x):
        return rng._mix_lanes_(rng._lanes(x)).to(torch.int64) & 0xFFFFFFFF

    for size in (values.numel(), 7, 1):  # odd sizes run the kernels' scalar tails
        assert torch.equal(rng.mix32(values[:size]), _mix32_int64(values[:size]))
        assert torch.equal(on_lanes(values[:size]), _mix32_int64(values[:size]))
    assert torch.equal(
        on_lanes(values.view(-1, 1)[:12].expand(12, 5)), _mix32_int64(values[:12]).view(-1, 1).expand(12, 5)
    )
    # the draws built on it, against the formula of their docstrings
    keys, episode, step = rng.stream_keys(torch.arange(37)), torch.arange(37) % 4, torch.arange(37) % 9
    counters = torch.arange(13)
    episode_key = _mix32_int64(keys ^ _mix32_int64(episode + 0x9E3779B9))
    bits = _mix32_int64(episode_key[:, None] ^ _mix32_int64(counters * 2 + 1)[None, :])
    assert torch.equal(rng.uniform(keys, episode, counters), (bits >> 8).to(torch.float32) / 16777216.0)
    step_key = _mix32_int64(episode_key ^ _mix32_int64((step * 2 + 1) | (1 << 31)))
    bits = _mix32_int64(step_key[:, None] ^ _mix32_int64(counters * 2 + 1)[None, :])
    assert torch.equal(rng.step_uniform(keys, episode, step, counters), (bits >> 8).to(torch.float32) / 16777216.0)


def test_uniforms_lie_in_unit_interval_and_look_uniform():
    keys = rng.stream_keys(torch.arange(8))
    u = rng.uniform(keys, torch.zeros(8, dtype=torch.int64), torch.arange(4096))
    assert u.shape == (8, 4096) and u.dtype == torch.float32
    assert bool(((u >= 0) & (u < 1)).all())
    assert abs(u.mean().item() - 0.5) < 0.01 and abs(u.var().item() - 1 / 12) < 0.005
    hist = torch.histc(u, bins=10, min=0, max=1) / u.numel()
    assert bool(((hist - 0.1).abs() < 0.01).all())


def test_each_entry_depends_only_on_key_episode_counter():
    keys = rng.stream_keys(torch.tensor([3, 4, 5]))
    episode = torch.tensor([0, 2, 1])
    counters = torch.arange(10, 20)
    full = rng.uniform(keys, episode, counters)
    assert torch.equal(rng.uniform(keys[1:2], episode[1:2], counters[3:5]), full[1:2, 3:5])
    assert torch.equal(rng.uniform(keys, episode, counters), full)  # deterministic
    assert not torch.equal(rng.uniform(keys, episode + 1, counters), full)  # episodes differ
    # distinct seeds give distinct keys, also for seeds that agree in their low 32 bits
    seeds = torch.tensor([0, 1, 2, 2**32, -1])
    assert len(set(rng.stream_keys(seeds).tolist())) == 5
    assert bool((rng.mix32(torch.arange(1000)) < 2**32).all())


def test_step_uniforms_depend_only_on_key_episode_step_column_and_look_uniform():
    keys = rng.stream_keys(torch.arange(4000))
    episode, step = torch.arange(4000) % 3, torch.arange(4000) % 7
    columns = torch.arange(16)
    full = rng.step_uniform(keys, episode, step, columns)
    assert full.shape == (4000, 16) and bool(((full >= 0) & (full < 1)).all())
    assert torch.equal(rng.step_uniform(keys[5:9], episode[5:9], step[5:9], columns[[3, 11]]), full[5:9][:, [3, 11]])
    assert not torch.equal(rng.step_uniform(keys, episode, step + 1, columns), full)  # steps differ
    assert not torch.equal(rng.step_uniform(keys, episode + 1, step, columns), full)  # episodes differ
    hist = torch.histc(full, bins=10, min=0, max=1) / full.numel()
    assert bool(((hist - 0.1).abs() < 0.005).all())
    correlation = torch.corrcoef(full.T)  # the columns of one step are independent
    assert float((correlation - torch.eye(16)).abs().max()) < 0.06


def test_a_normal_pair_is_two_independent_standard_normals():
    u = rng.step_uniform(
        rng.stream_keys(torch.arange(50000)),
        torch.zeros(50000, dtype=torch.int64),
        torch.zeros(50000, dtype=torch.int64),
        torch.arange(2),
        torch.float64,
    )
    a, b = rng.normal_pair(u[:, 0], u[:, 1])
    for x in (a, b):
        assert abs(float(x.mean())) < 0.02 and abs(float(x.std()) - 1) < 0.02
    assert abs(float(torch.corrcoef(torch.stack((a, b)))[0, 1])) < 0.02
    assert abs(float((a * a * b * b).mean()) - 1) < 0.05  # E[a^2 b^2] = 1 for independent normals


def test_step_uniforms_from_kept_episode_keys_and_the_step_table_are_the_same_draws():
    keys, episode, step = rng.stream_keys(torch.arange(300)), torch.arange(300) % 5, torch.arange(300) % 41
    columns = torch.arange(7)
    kept = rng.step_uniform(
        keys, episode, step, columns, episode_key=rng.episode_keys(keys, episode), step_hash=rng.step_hashes(41)[step]
    )
    assert torch.equal(kept, rng.step_uniform(keys, episode, step, columns))
