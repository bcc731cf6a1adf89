"""DirectFusedAdam makes the same updates as torch.optim.Adam(fused=True), bit for bit."""

from __future__ import annotations

import copy

import pytest
import torch
from torch import nn

from etsac.agent.optim import DirectFusedAdam


def _net(seed: int = 0) -> nn.Module:
    torch.manual_seed(seed)
    return nn.Sequential(nn.Linear(5, 7), nn.ReLU(), nn.Linear(7, 3))


def _steps(net: nn.Module, optimizer: torch.optim.Optimizer, count: int, seed: int = 1) -> None:
    generator = torch.Generator().manual_seed(seed)
    for _ in range(count):
        x = torch.randn(11, 5, generator=generator)
        optimizer.zero_grad(set_to_none=True)
        net(x).square().mean().backward()
        optimizer.step()


def _assert_same(a: nn.Module, b: nn.Module) -> None:
    for pa, pb in zip(a.parameters(), b.parameters()):
        assert torch.equal(pa, pb)


@pytest.mark.parametrize("lr", [3e-4, 1e-2])
def test_same_parameters_and_state_as_torch_fused_adam(lr):
    reference, direct = _net(), _net()
    torch_adam = torch.optim.Adam(reference.parameters(), lr=lr, fused=True)
    ours = DirectFusedAdam(direct.parameters(), lr=lr)
    _steps(reference, torch_adam, 25)
    _steps(direct, ours, 25)
    _assert_same(reference, direct)
    theirs_state, our_state = torch_adam.state_dict()["state"], ours.state_dict()["state"]
    for key in theirs_state:
        for name in ("step", "exp_avg", "exp_avg_sq"):
            assert torch.equal(theirs_state[key][name], our_state[key][name])


def test_learning_rate_changes_and_state_dict_round_trip_keep_it_equal():
    reference, direct = _net(), _net()
    torch_adam = torch.optim.Adam(reference.parameters(), lr=1e-3, fused=True)
    ours = DirectFusedAdam(direct.parameters(), lr=1e-3)
    _steps(reference, torch_adam, 5)
    _steps(direct, ours, 5)
    for opt in (torch_adam, ours):
        opt.param_groups[0]["lr"] = 5e-3
    _steps(reference, torch_adam, 5, seed=2)
    _steps(direct, ours, 5, seed=2)
    _assert_same(reference, direct)
    # A fresh optimizer resumed from the saved state continues exactly as the original.
    resumed_net = copy.deepcopy(direct)
    resumed = DirectFusedAdam(resumed_net.parameters(), lr=5e-3)
    resumed.load_state_dict(copy.deepcopy(ours.state_dict()))
    _steps(direct, ours, 5, seed=3)
    _steps(resumed_net, resumed, 5, seed=3)
    _steps(reference, torch_adam, 5, seed=3)
    _assert_same(direct, resumed_net)
    _assert_same(reference, direct)


def test_zero_grad_sets_gradients_to_none_and_closure_is_refused():
    net = _net()
    opt = DirectFusedAdam(net.parameters(), lr=1e-3)
    _steps(net, opt, 2)
    net(torch.randn(2, 5)).sum().backward()
    opt.zero_grad()
    assert all(p.grad is None for p in net.parameters())
    with pytest.raises(ValueError, match="takes no closure"):
        opt.step(lambda: 0.0)


def test_a_deep_copy_steps_its_own_tensors():
    net = _net()
    opt = DirectFusedAdam(net.parameters(), lr=1e-3)
    _steps(net, opt, 3)
    net_copy, opt_copy = copy.deepcopy((net, opt))
    _steps(net_copy, opt_copy, 3, seed=5)
    _steps(net, opt, 3, seed=5)
    _assert_same(net, net_copy)
    assert all(a.data_ptr() != b.data_ptr() for a, b in zip(net.parameters(), net_copy.parameters()))


def test_parameters_share_one_step_count_that_counts_every_step():
    net = _net()
    ours = DirectFusedAdam(net.parameters(), lr=1e-3)
    _steps(net, ours, 4)
    steps = [ours.state[p]["step"] for p in net.parameters()]
    assert all(step is steps[0] for step in steps)  # one tensor, incremented once per step
    assert steps[0].item() == 4.0


def test_step_hooks_still_run_and_give_the_same_step():
    hooked_net, plain_net = _net(), _net()
    hooked, plain = DirectFusedAdam(hooked_net.parameters(), lr=1e-3), DirectFusedAdam(plain_net.parameters(), lr=1e-3)
    calls = []
    hooked.register_step_pre_hook(lambda optimizer, args, kwargs: calls.append("pre"))
    hooked.register_step_post_hook(lambda optimizer, args, kwargs: calls.append("post"))
    _steps(hooked_net, hooked, 3)
    _steps(plain_net, plain, 3)
    assert calls == ["pre", "post"] * 3
    _assert_same(hooked_net, plain_net)
