"""The torch-batched AUV simulator of the paper (Sec. 2-3). It knows nothing of the learner.

Public entry points: ``derivatives`` (Eq. (1)-(3)), ``make_env``, ``load_layouts``, ``AUVEnv``,
``ScenarioConfig`` and ``scenario_config``.
"""

from __future__ import annotations

import numbers

import torch

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.config.scenarios import SCENARIOS, scenario_config
from etsac.sim.environment import AUVEnv
from etsac.sim.layouts.layout import Layout, LayoutError, Obstacle, load_layouts, save_layouts
from etsac.sim.physics.dynamics import derivatives
from etsac.sim.physics.params import TABLE2, VehicleParams
from etsac.sim.sensing.state_names import state_names
from etsac.sim.task.terminal import Outcome


def make_env(
    scenario,
    num_envs: int,
    device="cpu",
    seed: int = 0,
    dtype=torch.float32,
    compile: bool = False,
    seeds=None,
    **overrides,
) -> AUVEnv:
    """A batched environment of ``num_envs`` vehicles.

    Args:
        scenario: "static2d", "static3d", "dynamic2d", "dynamic3d", a ``ScenarioConfig`` or a
            mapping of its fields.
        num_envs: N, the number of vehicles stepped together.
        device: "cpu", "cuda" or a ``torch.device``. seed: vehicle i uses the stream of seed + i.
        dtype: floating dtype of every tensor (float32 by default).
        compile: fuse the step with ``torch.compile`` (faster, same maths; compiles on first step).
        seeds: ``num_envs`` stream seeds, one per vehicle, instead of ``seed + i``.
        overrides: scenario fields to change, e.g. ``max_steps=100``.

    The environment is returned un-reset: call ``env.reset()`` first.
    """
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:  # as etsac.train's seed=
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}.")
    cfg = scenario_config(scenario, **overrides)
    return AUVEnv(cfg, num_envs, device=device, seed=seed, dtype=dtype, compile=compile, seeds=seeds)


__all__ = [
    "AUVEnv",
    "Layout",
    "LayoutError",
    "Obstacle",
    "Outcome",
    "SCENARIOS",
    "ScenarioConfig",
    "TABLE2",
    "VehicleParams",
    "derivatives",
    "load_layouts",
    "make_env",
    "save_layouts",
    "scenario_config",
    "state_names",
]
