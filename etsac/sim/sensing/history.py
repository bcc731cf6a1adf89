"""Memory in the state (``sensing.history`` and ``sensing.trace``, not in the paper): the current
observation o_t followed by the k previous observations o_{t-1}, ..., o_{t-k}, with
``sensing.history_actions`` the k previous normalised actions a_{t-1}, ..., a_{t-k} (each in
[-1, 1]), and for each decay lambda_j of ``sensing.trace`` an exponential trace of the observations,
m_j,t = lambda_j m_j,t-1 + (1 - lambda_j) o_t, a memory of the whole episode so far (its weights
fall to 1/e after 1 / (1 - lambda_j) steps). With ``sensing.trace_of`` a trace holds only the named
entries of the observation (T of its O; the pose ``[x, y]``: where the vehicle has been), else all.

The stacked state of O observation entries and A action entries is, in this order::

    o_t (O), o_{t-1} (O), ..., o_{t-k} (O), a_{t-1} (A), ..., a_{t-k} (A), m_1,t (T), ..., m_J,t (T)

so its first O entries are the observation itself, under their own names. The stacked state is its
own history buffer: the next one is a function of the next observation, this state and the action
taken (``pushed_state``), so nothing besides the state is kept between steps. An episode starts
from its own first observation repeated k + 1 times, zero actions and every trace at that first
observation (``first_stacked_state``): nothing of a previous episode enters it. k is at most the
episode's step limit (``max_steps``): beyond it every older entry would be the episode's first
observation again. A trace is a weighted mean of observations, so each of its entries stays within
the bounds of the entry it traces.

Pure functions; tensors (M, ...) with one row per vehicle. Imports nothing of etsac (the state's
names, ``etsac.sim.sensing.state_names``, stack through ``history_names``).
"""

from __future__ import annotations

import torch

HISTORY_MARK = "@"  # "x@-2": entry x of o_{t-2}; "a_0@-1": the first action entry of a_{t-1}
TRACE_MARK = "~"  # "x~0.99": entry x of the trace with decay 0.99


def traced_columns(names: tuple[str, ...], traced: tuple[str, ...] = ()) -> tuple[int, ...] | None:
    """The positions in the observation's ``names`` of the ``traced`` entries, in the observation's
    order (``sensing.trace_of``), or ``None`` for every entry (``traced`` empty). A name that is not an
    entry of the observation raises ``ValueError`` naming the entries there are."""
    if not traced:
        return None
    missing = [name for name in traced if name not in names]
    if missing:
        raise ValueError(
            f"sensing.trace_of names {missing[0]!r}, not an entry of this observation; name entries of "
            f"{', '.join(names)} (or [] for all)."
        )
    return tuple(i for i, name in enumerate(names) if name in traced)


def _traced(observation: torch.Tensor, columns: tuple[int, ...] | None) -> torch.Tensor:
    """The traced entries (M, T) of ``observation`` (M, O): a slice where ``columns`` (ascending,
    distinct: ``traced_columns``) run in one block."""
    if columns is None:
        return observation
    if columns[-1] - columns[0] + 1 == len(columns):
        return observation[:, columns[0] : columns[-1] + 1]
    return observation[:, list(columns)]


def history_names(
    names: tuple[str, ...],
    action_dim: int,
    steps: int,
    actions: bool = True,
    decays: tuple[float, ...] = (),
    columns: tuple[int, ...] | None = None,
) -> tuple[str, ...]:
    """The stacked state's names from the observation's ``names``: those names for o_t, then
    ``<name>@-j`` for o_{t-j} (j = 1..k), then ``a_<i>@-j`` for entry i of a_{t-j} with ``actions``,
    then ``<name>~<decay>`` for each trace of the entries at ``columns`` (``traced_columns``; ``None``:
    all). ``steps`` = k = 0 and no ``decays`` give ``names`` unchanged."""
    past = tuple(f"{name}{HISTORY_MARK}-{j}" for j in range(1, steps + 1) for name in names)
    done = tuple(f"a_{i}{HISTORY_MARK}-{j}" for j in range(1, steps + 1) for i in range(action_dim)) if actions else ()
    traced = names if columns is None else tuple(names[i] for i in columns)
    traces = tuple(f"{name}{TRACE_MARK}{decay:g}" for decay in decays for name in traced)
    return tuple(names) + past + done + traces


def base_name(name: str) -> str:
    """The observation entry a stacked name repeats or traces (``"rho_o@-3"``, ``"rho_o~0.99"`` ->
    ``"rho_o"``), or the name itself."""
    return name.split(HISTORY_MARK, 1)[0].split(TRACE_MARK, 1)[0]


def first_stacked_state(
    observation: torch.Tensor,
    action_dim: int,
    steps: int,
    actions: bool = True,
    decays: tuple[float, ...] = (),
    columns: tuple[int, ...] | None = None,
) -> torch.Tensor:
    """The first stacked state of new episodes: their first observation (M, O) repeated k + 1 times,
    then k zero actions (A = ``action_dim`` each) with ``actions``, then the first observation's traced
    entries (T: those at ``columns``, ``None`` all O) once per trace (J = ``len(decays)``). Returns
    (M, (k + 1) O + k A + J T), without ``actions`` (M, (k + 1) O + J T), contiguous."""
    blocks = [observation] * (steps + 1)
    if actions and steps:
        blocks.append(observation.new_zeros(observation.shape[0], steps * action_dim))
    blocks += [_traced(observation, columns)] * len(decays)
    return torch.cat(blocks, dim=-1)


def pushed_state(
    observation: torch.Tensor,
    previous: torch.Tensor,
    action: torch.Tensor,
    steps: int,
    actions: bool = True,
    decays: tuple[float, ...] = (),
    columns: tuple[int, ...] | None = None,
) -> torch.Tensor:
    """The stacked state after a step: the new observation (N, O), the k most recent observations of
    the ``previous`` stacked state (N, S), then with ``actions`` the ``action`` (N, A) just taken and
    the k - 1 most recent actions of ``previous``, then each trace of ``previous`` moved towards the
    new observation's traced entries (those at ``columns``, ``None`` all), lambda m + (1 - lambda) o.
    Returns (N, S), contiguous.

    The oldest observation and action of ``previous`` (o_{t-k}, a_{t-k}) drop out; k = 0 and no
    ``decays`` give the observation itself.
    """
    if steps <= 0 and not decays:
        return observation
    width = observation.shape[-1]
    kept = previous[:, : steps * width]  # o_t .. o_{t-k+1} become o_{t-1} .. o_{t-k}
    blocks = [observation, kept]
    end = (steps + 1) * width  # where the previous actions start
    if actions and steps:
        blocks += [action, previous[:, end : end + (steps - 1) * action.shape[-1]]]  # a_{t-1}.. -> a_{t-2}..
        end += steps * action.shape[-1]
    traced = _traced(observation, columns)
    traced_width = traced.shape[-1]
    for j, decay in enumerate(decays):
        trace = previous[:, end + j * traced_width : end + (j + 1) * traced_width]
        blocks.append(torch.lerp(traced, trace, decay))  # lambda m + (1 - lambda) o
    return torch.cat(blocks, dim=-1)
