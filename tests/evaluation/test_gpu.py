"""Evaluation on a CUDA device: the same episodes and metrics as on the CPU (skipped without CUDA)."""

from __future__ import annotations

import pytest
import torch

from etsac.baselines import APFPolicy
from etsac.evaluation.metrics import episode_metrics
from etsac.evaluation.rollout import run_episodes
from etsac.policy import export_torchscript, load_policy
from etsac.sim import Outcome, scenario_config

pytestmark = [
    pytest.mark.gpu,
    pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device"),
]


def test_apf_rollout_on_cuda_matches_cpu_outcomes():
    cfg = scenario_config("dynamic2d", max_steps=150)
    apf = lambda env: APFPolicy(env.cfg)  # noqa: E731
    cpu = episode_metrics(run_episodes(cfg, apf, 64)[0], 1.0, cfg.integration.control_period)
    gpu = episode_metrics(run_episodes(cfg, apf, 64, device="cuda")[0], 1.0, cfg.integration.control_period)
    assert gpu["return"].device.type == "cuda"
    # float32 on two devices: trajectories may part after many steps, so compare in bulk
    agree = (cpu["outcome"] == gpu["outcome"].cpu()).float().mean()
    assert float(agree) > 0.9
    assert int((gpu["outcome"] == int(Outcome.running)).sum()) == 0


def test_policy_on_cuda_and_export_to_a_cpu_file(run_dir, tmp_path):
    cpu, gpu = load_policy(run_dir), load_policy(run_dir, device="cuda")
    state = torch.randn(16, 17)
    assert torch.allclose(gpu(state.cuda()).cpu(), cpu(state), atol=1e-5)
    module = torch.jit.load(str(export_torchscript(gpu, tmp_path / "p.ts")))
    assert torch.allclose(module(state), cpu(state), atol=1e-5)
