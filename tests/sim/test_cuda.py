"""The simulator on a CUDA device gives the CPU's results (skipped without CUDA)."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import SCENARIOS, make_env


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
@pytest.mark.parametrize("scenario", SCENARIOS)
def test_cuda_rollout_matches_cpu(scenario):
    n, steps = 16, 30
    envs = {d: make_env(scenario, n, device=d, seed=5, dtype=torch.float64, max_steps=12) for d in ("cpu", "cuda")}
    g = torch.Generator().manual_seed(0)
    actions = 2 * torch.rand(steps, n, envs["cpu"].action_dim, generator=g, dtype=torch.float64) - 1
    out = {}
    for device, env in envs.items():
        records = [env.reset().cpu()]
        for a in actions:
            state, reward, terminated, truncated, info = env.step(a.to(device))
            assert state.device.type == device and reward.device.type == device
            records += [
                state.cpu(),
                reward.cpu()[:, None],
                info["final_state"].cpu(),
                (terminated | truncated).cpu()[:, None].double(),
                env.scene.obstacle_center.cpu().flatten(1),
            ]
        out[device] = torch.cat(records, dim=1)
    assert out["cpu"][:, -1].numel() and bool((out["cpu"] != 0).any())
    torch.testing.assert_close(out["cuda"], out["cpu"], rtol=1e-6, atol=1e-6)
