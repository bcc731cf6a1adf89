"""What a rollout offers a policy beyond the state: readings it declares it needs, where each
vehicle's episode starts, and the explicit layouts the first episodes run.

The plain policy is any callable ``policy(state) -> action``: states (N, S) to normalised actions
(N, A) in [-1, 1]. A policy may also have, both optional:

- ``needs``: a set of names from ``READINGS``. The rollout then turns on what they cost (the beams:
  ``AUVEnv.enable_beams``) and calls ``policy(state, readings)``, ``readings`` a dict holding exactly
  those names, each (N, ...) for the same vehicles and moment as ``state``:
  ``"beams"`` (N, K) the sonar's beam ranges in m (``sensing.beams``; sensed with ``disturbance.sensors``),
  ``"pose"`` (N, 5|3) the pose [x, y, (z, theta,) psi] the navigation reports (m, rad; the state's
  Eq. (14)-(15) inverted, the truth without navigation errors),
  ``"velocity"`` (N, 5|3) the body velocities [u, v, (w, q,) r] (m/s, rad/s; those of the state).
- ``reset(episode_start)``: ``episode_start`` (N,) bool, the vehicles whose episode starts now (their
  next call is that episode's first action). The rollout calls it with every vehicle before the
  first action, and after each step in which some vehicle finished and was auto-reset, with those
  vehicles: a planner keeps memory within an episode and clears it there.
- ``first_layouts(layouts)``: ``layouts`` the ``Layout`` each vehicle's first episode runs (a list of
  N), when the rollout runs explicit layouts (a suite, a frozen split); called once, before the first
  ``reset``, and not at all on random episodes. What a layout file stores with a layout is then at
  hand: the oracle (``etsac.baselines.OraclePolicy``) follows a split's stored path instead of
  planning it again. A policy that must see only the sonar has no use for it.

A policy without any of them is called as before; ``state`` stays the only input the learner's policies read.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence

import torch

from etsac.sim import AUVEnv, Layout

READINGS = ("beams", "pose", "velocity")
"""The readings a policy may declare in ``needs``."""


def policy_needs(policy: Callable) -> frozenset[str]:
    """The readings ``policy`` declares (``policy.needs``; none if it has no such attribute); an
    unknown name is refused with one sentence before anything runs."""
    needs = frozenset(getattr(policy, "needs", None) or ())
    unknown = sorted(needs - set(READINGS))
    if unknown:
        raise ValueError(
            f"policy {type(policy).__name__} needs {', '.join(unknown)}, which no rollout offers; "
            f"a policy may need {', '.join(READINGS)}."
        )
    return needs


def prepare(env: AUVEnv, needs: Collection[str]) -> None:
    """Turn on in ``env`` what the readings ``needs`` cost to compute (the beams)."""
    if "beams" in needs:
        env.enable_beams()


def readings(env: AUVEnv, state: torch.Tensor, needs: Collection[str]) -> dict[str, torch.Tensor]:
    """The readings ``needs`` of ``env``'s vehicles at ``state`` (N, S), the state ``env`` last
    returned (after a step's auto-resets: the new episodes' first)."""
    from etsac.evaluation.rollout import pose_from_state  # the rollout imports this module

    out = {}
    if "beams" in needs:
        out["beams"] = env.beams
    if "pose" in needs:
        out["pose"] = pose_from_state(state, env.state_names, env.cfg.area_max)
    if "velocity" in needs:
        out["velocity"] = env.nu.clone()  # the env writes its rows at a reset
    return out


def act(policy: Callable, env: AUVEnv, state: torch.Tensor, needs: Collection[str]) -> torch.Tensor:
    """The policy's actions (N, A) at ``state``: ``policy(state)``, or ``policy(state, readings)``
    when it ``needs`` readings."""
    if not needs:
        return policy(state)
    return policy(state, readings(env, state, needs))


def tell_layouts(policy: Callable, layouts: Sequence[Layout]) -> None:
    """Give ``policy`` (if it has ``first_layouts``) the N layouts its vehicles' first episodes run."""
    first_layouts = getattr(policy, "first_layouts", None)
    if callable(first_layouts):
        first_layouts(list(layouts))


def start_episodes(policy: Callable, episode_start: torch.Tensor) -> None:
    """Tell ``policy`` (if it has ``reset``) that the episodes of ``episode_start`` (N,) bool start now."""
    reset = getattr(policy, "reset", None)
    if callable(reset):
        reset(episode_start)
