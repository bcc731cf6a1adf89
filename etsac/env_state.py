"""Save and restore the complete state of a batched ``AUVEnv`` mid-episode (for exact resume).

The simulator keeps no hidden random state (its layouts come from counter-based streams keyed by
seed and episode index, etsac/sim/rng.py), so these tensors are everything a step depends on:
poses ``eta`` (N, 5|3), velocities ``nu`` (N, 5|3), every ``scene`` field (obstacle positions move
with time), ``step_count`` (N,), ``episode`` (N,), the current ``state`` (N, S), and the private
latched flags ``_latched`` (N, 2) and running returns ``_return`` (N,). The simulator is not ours to
change, so this module reads and writes those attributes from outside.
"""

from __future__ import annotations

import dataclasses

import torch

from etsac.sim import AUVEnv
from etsac.sim.scene import Scene

_TENSORS = ("eta", "nu", "step_count", "episode", "state", "_latched", "_return")


def env_state_dict(env: AUVEnv) -> dict:
    """Copies (on the CPU) of every tensor an ``env.step`` depends on, plus identity fields."""
    if env.scene is None:
        raise RuntimeError("env_state_dict needs a reset environment (env.scene is None).")
    return {
        "scenario": env.cfg.name,
        "num_envs": env.num_envs,
        "seed": env.seed,
        "tensors": {name: getattr(env, name).detach().cpu().clone() for name in _TENSORS},
        "scene": {f.name: getattr(env.scene, f.name).detach().cpu().clone() for f in dataclasses.fields(Scene)},
    }


def load_env_state(env: AUVEnv, saved: dict) -> torch.Tensor:
    """Put ``env`` (created with the same scenario, num_envs and seed) into the saved state.

    Returns the current state (N, S), the ``s`` that the next action is computed from.
    """
    for key in ("scenario", "num_envs", "seed"):
        have = env.cfg.name if key == "scenario" else getattr(env, key)
        if saved[key] != have:
            raise ValueError(f"the saved environment has {key}={saved[key]!r} but this one has {have!r}.")
    device, dtype = env.device, env.dtype

    def placed(value: torch.Tensor) -> torch.Tensor:
        kind = dtype if value.is_floating_point() else value.dtype
        return value.to(device=device, dtype=kind).clone()

    for name in _TENSORS:
        setattr(env, name, placed(saved["tensors"][name]))
    env.scene = Scene(**{name: placed(value) for name, value in saved["scene"].items()})
    return env.state
