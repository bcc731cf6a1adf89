"""Memory in the state (``sensing.history``, not in the paper): the current observation o_t followed
by the k previous observations o_{t-1}, ..., o_{t-k} and, with ``sensing.history_actions``, the k
previous normalised actions a_{t-1}, ..., a_{t-k} (each in [-1, 1]).

The stacked state of O observation entries and A action entries is, in this order::

    o_t (O), o_{t-1} (O), ..., o_{t-k} (O), a_{t-1} (A), ..., a_{t-k} (A)

so its first O entries are the observation itself, under their own names. The stacked state is its
own history buffer: the next one is a function of the next observation, this state and the action
taken (``pushed_state``), so nothing besides the state is kept between steps. An episode starts
from its own first observation repeated k + 1 times and zero actions (``first_stacked_state``):
nothing of a previous episode enters it. k is at most the episode's step limit (``max_steps``):
beyond it every older entry would be the episode's first observation again.

Pure functions; tensors (M, ...) with one row per vehicle. Imports nothing of etsac (the state's
names, ``etsac.sim.sensing.state_names``, stack through ``history_names``).
"""

from __future__ import annotations

import torch

HISTORY_MARK = "@"  # "x@-2": entry x of o_{t-2}; "a_0@-1": the first action entry of a_{t-1}


def history_names(names: tuple[str, ...], action_dim: int, steps: int, actions: bool = True) -> tuple[str, ...]:
    """The stacked state's names from the observation's ``names``: those names for o_t, then
    ``<name>@-j`` for o_{t-j} (j = 1..k), then ``a_<i>@-j`` for entry i of a_{t-j} with ``actions``.
    ``steps`` = k = 0 gives ``names`` unchanged."""
    if steps <= 0:
        return tuple(names)
    past = tuple(f"{name}{HISTORY_MARK}-{j}" for j in range(1, steps + 1) for name in names)
    done = tuple(f"a_{i}{HISTORY_MARK}-{j}" for j in range(1, steps + 1) for i in range(action_dim)) if actions else ()
    return tuple(names) + past + done


def base_name(name: str) -> str:
    """The observation entry a stacked name repeats (``"rho_o@-3"`` -> ``"rho_o"``), or the name itself."""
    return name.split(HISTORY_MARK, 1)[0]


def first_stacked_state(observation: torch.Tensor, action_dim: int, steps: int, actions: bool = True) -> torch.Tensor:
    """The first stacked state of new episodes: their first observation (M, O) repeated k + 1 times,
    then k zero actions (A = ``action_dim`` each) with ``actions``. Returns (M, (k + 1) O + k A), or
    (M, (k + 1) O) without ``actions``, contiguous."""
    blocks = [observation] * (steps + 1)
    if actions and steps:
        blocks.append(observation.new_zeros(observation.shape[0], steps * action_dim))
    return torch.cat(blocks, dim=-1)


def pushed_state(
    observation: torch.Tensor, previous: torch.Tensor, action: torch.Tensor, steps: int, actions: bool = True
) -> torch.Tensor:
    """The stacked state after a step: the new observation (N, O), the k most recent observations of
    the ``previous`` stacked state (N, S), then with ``actions`` the ``action`` (N, A) just taken and
    the k - 1 most recent actions of ``previous``. Returns (N, S), contiguous.

    The oldest observation and action of ``previous`` (o_{t-k}, a_{t-k}) drop out; k = 0 gives the
    observation itself.
    """
    if steps <= 0:
        return observation
    width = observation.shape[-1]
    kept = previous[:, : steps * width]  # o_t .. o_{t-k+1} become o_{t-1} .. o_{t-k}
    blocks = [observation, kept]
    if actions:
        start = (steps + 1) * width
        blocks += [action, previous[:, start : start + (steps - 1) * action.shape[-1]]]  # a_{t-1}.. -> a_{t-2}..
    return torch.cat(blocks, dim=-1)
