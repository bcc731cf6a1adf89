"""Helpers for the tests: a real (untrained, small) SAC checkpoint in the ``etsac-checkpoint-v1``
format and eval.csv files in the contract's columns, so that no test needs a training run.
(A module with a unique name: every test folder may have its own conftest.py.)"""

from __future__ import annotations

import csv
from pathlib import Path

import torch
from omegaconf import OmegaConf

from etsac.agent import SAC, SACConfig
from etsac.sim import scenario_config

EVAL_HEADER = [
    "step",
    "env_steps",
    "wall_time",
    "return_mean",
    "return_min",
    "return_max",
    "success_rate",
    "collision_rate",
    "out_of_area_rate",
    "timeout_rate",
    "learning_started",
]


def plain(dataclass_value) -> dict:
    """A dataclass as plain values with enums stored by their string value (the contract)."""
    return OmegaConf.to_container(OmegaConf.structured(dataclass_value), enum_to_str=True)


def write_checkpoint(path: Path, scenario: str = "static2d", seed: int = 0) -> SAC:
    """Save a freshly initialised small SAC in the checkpoint format of the brief; returns it."""
    cfg = scenario_config(scenario)
    agent_cfg = SACConfig(actor_hidden=[32, 32], critic_hidden=[32, 32], target_entropy=-0.5 if cfg.dim == 2 else -3.0)
    torch.manual_seed(seed)
    agent = SAC(cfg.state_dim, cfg.action_dim, agent_cfg)
    checkpoint = {
        "format": "etsac-checkpoint-v1",
        "agent": agent.state_dict(),
        "counters": {"step": 1000, "env_steps": 1000, "updates": 10, "episodes": 3},
        "rng": {"torch": torch.get_rng_state()},
        "config": {"scenario": plain(cfg), "agent": plain(agent_cfg), "seed": seed, "device": "cpu"},
        "metrics": {},
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(checkpoint, path)
    return agent


def write_eval_csv(path: Path, steps, returns, spread=0.5, learning_from=None, success=None) -> None:
    """An eval.csv with the contract's columns; return_min/max = mean -/+ spread."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(EVAL_HEADER)
        for i, (step, ret) in enumerate(zip(steps, returns)):
            started = int(learning_from is not None and step >= learning_from)
            rate = success[i] if success is not None else 0.0
            writer.writerow([step, step, 0.1 * i, ret, ret - spread, ret + spread, rate, 1 - rate, 0, 0, started])
