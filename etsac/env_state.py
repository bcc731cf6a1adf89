"""Save and restore the complete state of a batched ``AUVEnv`` mid-episode (for exact resume).

The simulator keeps no hidden random state (its layouts come from counter-based streams keyed by
seed and episode index, etsac/sim/rng.py), so these tensors are everything a step depends on:
poses ``eta`` (N, 5|3), velocities ``nu`` (N, 5|3), every ``scene`` field (obstacle positions move
with time), ``step_count`` (N,), ``episode`` (N,), the current ``state`` (N, S), and the private
latched flags ``_latched`` (N, 2) and running returns ``_return`` (N,). The simulator is not ours to
change, so this module reads and writes those attributes from outside. To stay exact if the
simulator grows more per-vehicle state, every tensor attribute of the environment is saved (the
constant ones, such as the stream keys and tau_max, cost a few bytes); the names above must be
among them. ``_moving_slots`` (the obstacle slots that move, a list) is carried as well; the
prefetched next-episode layouts are not (they are a pure function of the stream keys and episode
indices, so a restored environment draws them again identically).
"""

from __future__ import annotations

import copy
import dataclasses

import torch

from etsac.sim import AUVEnv
from etsac.sim.scene import Scene

_REQUIRED = ("eta", "nu", "step_count", "episode", "state", "_latched", "_return")
# Plain Python state of the step, where the simulator has it: the obstacle slots that move.
_PLAIN = ("_moving_slots",)


def env_state_dict(env: AUVEnv) -> dict:
    """Copies (on the CPU) of every tensor an ``env.step`` depends on, plus identity fields."""
    if env.scene is None:
        raise RuntimeError("env_state_dict needs a reset environment (env.scene is None).")
    missing = [name for name in _REQUIRED if not isinstance(getattr(env, name, None), torch.Tensor)]
    if missing:
        raise RuntimeError(
            f"the environment no longer has the tensors {', '.join(missing)}; update etsac/env_state.py."
        )
    return {
        "scenario": env.cfg.name,
        "num_envs": env.num_envs,
        "seed": env.seed,
        "tensors": {name: value.detach().cpu().clone() for name, value in vars(env).items()
                    if isinstance(value, torch.Tensor)},  # fmt: skip
        "scene": {f.name: getattr(env.scene, f.name).detach().cpu().clone() for f in dataclasses.fields(Scene)},
        "plain": {name: copy.deepcopy(getattr(env, name)) for name in _PLAIN if hasattr(env, name)},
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

    missing = [name for name in _REQUIRED if name not in saved["tensors"]]
    if missing:
        raise ValueError(f"the saved environment state lacks {', '.join(missing)}.")
    for name, value in saved["tensors"].items():
        setattr(env, name, placed(value))
    env.scene = Scene(**{name: placed(value) for name, value in saved["scene"].items()})
    for name, value in saved.get("plain", {}).items():
        setattr(env, name, copy.deepcopy(value))
    return env.state
