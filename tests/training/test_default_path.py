"""The default code path end to end: a tiny run through ``run_training`` with the compiled simulator
step (``compile_env: true``, the default), as a user's first run takes it, only shorter."""

from __future__ import annotations

import csv
import math

import torch

from etsac.checkpoint import read_checkpoint
from etsac.train import run_training

# Small networks and buffer, 8 vehicles (the size of the session's shared compiled static2d env in
# tests/conftest.py, so that in one test process both use one compiled step), 400 transitions:
# learning starts at the full 256-transition buffer (step 256), updates from there on.
OVERRIDES = [
    "scenario=static2d",
    "num_envs=8",
    "total_steps=400",
    "agent.buffer_capacity=256",
    "agent.batch_size=16",
    "agent.actor_hidden=[32,32]",
    "agent.critic_hidden=[32,32]",
    "eval_every=200",
    "log_every=200",
    "checkpoint_every=200",
    "select_episodes=20",
    "tensorboard=false",
    "progress=false",
    "figure_every=0",
    "torch_threads=1",
]


def read_rows(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def test_a_tiny_run_on_the_compiled_step_writes_its_run_and_learns_finite_losses(tmp_path, monkeypatch):
    calls: dict[str, int] = {}
    real_compile = torch.compile

    def spy(fn, *args, **kwargs):  # torch.compile, counting the calls of what it returns
        name, fused = getattr(fn, "__qualname__", repr(fn)), real_compile(fn, *args, **kwargs)
        calls.setdefault(name, 0)

        def counted(*call_args, **call_kwargs):
            calls[name] += 1
            return fused(*call_args, **call_kwargs)

        return counted

    monkeypatch.setattr(torch, "compile", spy)
    result = run_training(OVERRIDES, run_dir=tmp_path / "run")

    # compile_env=true (the default) stepped every vector step through the compiled step: 400 / 8
    # (past dynamo's recompile limit tests/conftest.py makes it an error, not an eager fallback)
    assert calls.get("AUVEnv.advance_vehicles") == 50
    run = result.run_dir
    for name in (
        "config.yaml",
        "eval.csv",
        "train.csv",
        "selection.csv",
        "checkpoints/latest.pt",
        "checkpoints/best.pt",
    ):
        assert (run / name).is_file(), name
    assert "compile_env: true" in (run / "config.yaml").read_text()
    evaluations = read_rows(run / "eval.csv")
    assert [int(row["step"]) for row in evaluations] == [0, 200, 400]
    for row in evaluations:
        rates = [float(row[k]) for k in ("success_rate", "collision_rate", "out_of_area_rate", "timeout_rate")]
        assert math.fsum(rates) == 1.0 and all(0.0 <= rate <= 1.0 for rate in rates)
        assert math.isfinite(float(row["return_mean"]))
    logged = read_rows(run / "train.csv")
    assert [int(row["step"]) for row in logged] == [200, 400]
    last = logged[-1]
    assert float(last["train/learning_started"]) == 1.0
    for key in ("loss/critic", "loss/actor", "loss/alpha", "sac/alpha", "sac/q1", "sac/q2"):
        assert math.isfinite(float(last[key])), key
    assert float(last["loss/critic"]) >= 0.0 and float(last["sac/alpha"]) > 0.0
    latest = read_checkpoint(run / "checkpoints" / "latest.pt")
    assert latest["config"]["compile_env"] is True
    assert latest["counters"]["step"] == 400 and latest["counters"]["updates"] > 0
    assert math.isfinite(result.metrics["return_mean"])
