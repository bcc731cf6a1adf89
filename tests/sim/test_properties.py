"""Invariants of states and rewards over random rollouts (hypothesis with few examples, small N,
and seeded rollouts): finite values within the ranges the state's normalisation promises."""

from __future__ import annotations

import math

import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from etsac.sim import SCENARIOS, make_env

EPS = 1e-5


def _index(dim):
    if dim == 3:
        return dict(
            v=[0, 1, 2],
            rates=[3, 4],
            pos=[5, 6, 7],
            pairs=[(8, 9), (10, 11), (15, 16), (17, 18), (20, 21), (22, 23)],
            flags=[12, 13, 24, 25],
            e_d=12,
            e_r=13,
            rho_o=14,
            rho_b=19,
            angles_o=[15, 16, 17, 18],
        )
    return dict(
        v=[0, 1],
        rates=[2],
        pos=[3, 4],
        pairs=[(5, 6), (10, 11), (13, 14)],
        flags=[7, 8, 15, 16],
        e_d=7,
        e_r=8,
        rho_o=9,
        rho_b=12,
        angles_o=[10, 11],
    )


def check_state_ranges(state: torch.Tensor, dim: int, final: bool = False):
    """Ranges of Eq. (11)-(24) for a batch of states (N, state_dim)."""
    ix = _index(dim)
    assert bool(torch.isfinite(state).all())
    speed = state[:, ix["v"]].double().norm(dim=-1)
    assert bool((speed <= math.sqrt(dim) + EPS).all()), "v_bar beyond sqrt(dim): |u|,|v|(,|w|) <= v_max violated"
    assert bool((state[:, ix["rates"]].abs() <= 1 + EPS).all()), "q_bar / r_bar outside [-1, 1]"
    pos = state[:, ix["pos"]]
    if final:  # a vehicle that just left the area is at most one step (< 1 m) outside
        assert bool(((pos >= -0.05) & (pos <= 1.05)).all())
    else:
        assert bool(((pos >= 0) & (pos <= 1)).all()), "a running or fresh vehicle is inside the area"
    for s, c in ix["pairs"]:
        assert bool((state[:, [s, c]].abs() <= 1 + EPS).all())
        torch.testing.assert_close(state[:, s] ** 2 + state[:, c] ** 2, torch.ones_like(state[:, s]), atol=1e-5, rtol=0)
    flags = state[:, ix["flags"]]
    assert bool(((flags == 0) | (flags == 1)).all()), "flags must be exactly 0 or 1"
    assert bool((state[:, ix["e_r"]] <= state[:, ix["e_d"]]).all()), "unsafe (E_r) but not detected (E_d)"
    assert bool((state[:, ix["rho_o"]] <= 1 + EPS).all()), "rho_bar_o > 1"
    undetected = state[:, ix["e_d"]] == 0
    assert bool((state[undetected, ix["rho_o"]] == 1).all())
    assert bool((state[:, ix["rho_b"]] >= 0).all()), "rho_bar_b < 0"
    if not final:
        assert bool((state[:, ix["flags"][-2:]] == 0).all()), "a returned state is never terminal"


def _rollout(scenario, n, seed, steps, max_steps, action_seed):
    env = make_env(scenario, n, seed=seed, max_steps=max_steps)
    state = env.reset()
    check_state_ranges(state, env.dim)
    g = torch.Generator().manual_seed(action_seed)
    for _ in range(steps):
        a = 2 * torch.rand(n, env.action_dim, generator=g) - 1
        a = torch.where(torch.rand(n, 1, generator=g) < 0.3, torch.sign(a), a)  # often at the bounds
        state, reward, terminated, truncated, info = env.step(a)
        check_state_ranges(state, env.dim)
        check_state_ranges(info["final_state"], env.dim, final=True)
        assert bool(torch.isfinite(reward).all())
        for value in info["reward_components"].values():
            assert bool(torch.isfinite(value).all())
        assert bool((info["reward_components"]["r_e"] <= 0).all() and (info["reward_components"]["r_b"] <= 0).all())
        assert bool((info["reward_components"]["r_e"] >= -0.01 * env.action_dim - EPS).all())
        assert bool(torch.isfinite(env.eta).all() and torch.isfinite(env.nu).all())


@settings(max_examples=8, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    scenario=st.sampled_from(SCENARIOS),
    seed=st.integers(0, 2**40),
    action_seed=st.integers(0, 1000),
    n=st.integers(1, 4),
)
def test_property_random_rollouts_stay_in_range(scenario, seed, action_seed, n):
    _rollout(scenario, n, seed, steps=20, max_steps=8, action_seed=action_seed)


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_seeded_rollout_stays_in_range(scenario):
    _rollout(scenario, 16, seed=77, steps=120, max_steps=60, action_seed=3)
