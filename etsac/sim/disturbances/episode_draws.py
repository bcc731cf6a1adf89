"""The conditions of each vehicle's episode: the disturbance magnitudes drawn at its start, and the
disturbance states that evolve during it (Gauss-Markov deviations, the delay line, the lag).

``draw_conditions`` is a pure function of the vehicles' disturbance stream keys and episode
indices (``etsac.sim.rng``): vehicle i of a batch gets the conditions it would get alone, and a
resumed run draws the same. The environment keeps one ``Conditions`` for its N vehicles and
rewrites the rows of the vehicles that start an episode (one write per dtype: the fields are views
of packed blocks, ``etsac.sim.config.memory_layout.packed``, and the step updates the evolving ones in place).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import index_tensor, packed
from etsac.sim.disturbances.config import CurrentField, DisturbanceConfig

DISTURBANCE_SALT = 0x5EA  # the disturbance streams: rng.salted_keys(layout keys, DISTURBANCE_SALT)

# Per-episode draws: counter blocks of the episode's stream (one uniform per counter).
_CURRENT, _FORCE, _ACTUATOR = 0, 1024, 2048
# Per-step draws (``rng.step_uniform``, keyed by the step): the columns of one step.
CURRENT_COLUMNS = 0  # 0-1: the Gauss-Markov speed and direction of the current
FORCE_COLUMNS = 2  # 2-7: the Gauss-Markov noise of d, one per degree of freedom (up to 5)
TURN_COLUMNS = 8  # 8, 9, ...: the heading random walk of each obstacle slot (drawn for the moving slots' pairs only)


@dataclass
class Conditions:
    """Disturbance tensors of M vehicles; A inputs, D = 3 (2D) or 5 (3D) degrees of freedom, F sinusoids.

    Drawn per episode: ``current_speed``, ``current_direction`` (M,) m/s and rad (the horizontal
    uniform current), ``current_vertical`` (M,) m/s (3D; 0 in 2D), ``shear_rate`` (M,) 1/s,
    ``vortex_circulation`` (M,) m^2/s, ``force_scale`` (M,), ``force_frequency`` and
    ``force_phase`` (M, D, F) rad/s and rad, ``delay`` (M,) int64 control periods, ``stuck`` (M, A)
    bool, ``stuck_value`` (M, A) normalised, ``effectiveness`` (M, A), ``tau_scale`` (M,),
    ``lag_time`` (M,) s. Evolving: ``current_speed_dev``, ``current_direction_dev`` (M,) (the
    Gauss-Markov deviations), ``force_noise`` (M, D), ``delay_line`` (M, L, A) the last L
    commanded actions (newest first), ``tau_applied`` (M, A) N and N*m (the lag's output).
    """

    current_speed: torch.Tensor
    current_direction: torch.Tensor
    current_vertical: torch.Tensor
    shear_rate: torch.Tensor
    vortex_circulation: torch.Tensor
    current_speed_dev: torch.Tensor
    current_direction_dev: torch.Tensor
    force_scale: torch.Tensor
    force_frequency: torch.Tensor
    force_phase: torch.Tensor
    force_noise: torch.Tensor
    delay: torch.Tensor
    delay_line: torch.Tensor
    stuck: torch.Tensor
    stuck_value: torch.Tensor
    effectiveness: torch.Tensor
    tau_scale: torch.Tensor
    lag_time: torch.Tensor
    tau_applied: torch.Tensor

    def state_dict(self) -> dict:
        """CPU copies of every tensor, by field name (``Conditions(**...)`` rebuilds it)."""
        return {f.name: getattr(self, f.name).detach().cpu().clone() for f in dataclasses.fields(self)}


def _between(u: torch.Tensor, pair) -> torch.Tensor:
    low, high = float(pair[0]), float(pair[1])
    return low + (high - low) * u


def draw_conditions(
    cfg: DisturbanceConfig, dim: int, keys: torch.Tensor, episode: torch.Tensor, dtype=torch.float32
) -> Conditions:
    """The conditions of M vehicles starting episode ``episode`` (M,), keys (M,) from the salted stream.

    Every entry is drawn even when its part is off (the counters are fixed, so turning one part on
    never changes another part's draws); an off part draws its neutral value.
    """
    m, device = keys.shape[0], keys.device
    inputs, dofs = (3, 5) if dim == 3 else (2, 3)
    f, a, c = cfg.force, cfg.actuator, cfg.current
    sinusoids = f.sinusoids

    def uniforms(base: int, count: int) -> torch.Tensor:
        return rng.uniform(keys, episode, torch.arange(base, base + count, device=device), dtype)

    u = uniforms(_CURRENT, 8)
    velocity = list(c.velocity) or [0.0] * dim
    fixed = torch.tensor(velocity[:2], dtype=dtype, device=device)
    drawn_speed = _between(u[:, 0], c.speed)
    drawn_direction = _between(u[:, 1], c.direction)
    # The uniform horizontal current: the constant velocity plus the drawn one, as speed and direction.
    horizontal = fixed + torch.stack(
        (drawn_speed * torch.cos(drawn_direction), drawn_speed * torch.sin(drawn_direction)), -1
    )
    speed = torch.linalg.vector_norm(horizontal, dim=-1)
    direction = torch.atan2(horizontal[:, 1], horizontal[:, 0])
    vertical = torch.full((m,), float(velocity[2]) if dim == 3 else 0.0, dtype=dtype, device=device)
    varies = cfg.current_varies
    speed_dev = rng.normal_from_uniform(u[:, 2], u[:, 3]) * c.speed_std if varies else torch.zeros_like(speed)
    direction_dev = rng.normal_from_uniform(u[:, 4], u[:, 5]) * c.direction_std if varies else torch.zeros_like(speed)
    shear = _between(u[:, 6], c.shear_rate) if c.field == CurrentField.shear else torch.zeros_like(speed)
    circulation = _between(u[:, 7], c.vortex_circulation) if c.field == CurrentField.vortex else torch.zeros_like(speed)

    u = uniforms(_FORCE, 1 + 2 * dofs * sinusoids + 2 * dofs)
    force_scale = _between(u[:, 0], f.amplitude_scale)
    frequency = _between(u[:, 1 : 1 + dofs * sinusoids], f.frequency).view(m, dofs, sinusoids)
    phase = (2.0 * math.pi * u[:, 1 + dofs * sinusoids : 1 + 2 * dofs * sinusoids]).view(m, dofs, sinusoids)
    noise_std = torch.tensor(list(f.noise_std) or [0.0] * dofs, dtype=dtype, device=device)
    tail = u[:, 1 + 2 * dofs * sinusoids :]
    force_noise = rng.normal_from_uniform(tail[:, :dofs], tail[:, dofs:]) * noise_std  # stationary start

    u = uniforms(_ACTUATOR, 8)
    low, high = a.delay_steps
    delay = (low + torch.floor(u[:, 0] * (high - low + 1))).to(torch.int64).clamp(max=high)
    stuck = torch.zeros(m, inputs, dtype=torch.bool, device=device)
    stuck_value = torch.zeros(m, inputs, dtype=dtype, device=device)
    if a.stuck_input >= 0:
        stuck[:, a.stuck_input] = True
        stuck_value[:, a.stuck_input] = a.stuck_value
    which = torch.floor(u[:, 1] * inputs).to(torch.int64).clamp(max=inputs - 1)
    one_hot = torch.nn.functional.one_hot(which, inputs).to(torch.bool)
    randomly_stuck = (u[:, 2] < a.stuck_probability)[:, None] & one_hot & ~stuck
    stuck_value = torch.where(randomly_stuck, (2.0 * u[:, 3] - 1.0)[:, None].to(dtype), stuck_value)
    stuck = stuck | randomly_stuck
    effectiveness = torch.tensor(list(a.effectiveness) or [1.0] * inputs, dtype=dtype, device=device).expand(m, -1)
    weak_which = torch.nn.functional.one_hot(
        torch.floor(u[:, 4] * inputs).to(torch.int64).clamp(max=inputs - 1), inputs
    ).to(torch.bool)
    effectiveness = torch.where(weak_which, effectiveness * _between(u[:, 5], a.weak_input)[:, None], effectiveness)
    tau_scale = _between(u[:, 6], a.tau_max_scale)
    lag_time = _between(u[:, 7], a.lag_time)
    return packed(
        Conditions(
            current_speed=speed,
            current_direction=direction,
            current_vertical=vertical,
            shear_rate=shear,
            vortex_circulation=circulation,
            current_speed_dev=speed_dev,
            current_direction_dev=direction_dev,
            force_scale=force_scale,
            force_frequency=frequency,
            force_phase=phase,
            force_noise=force_noise,
            delay=delay,
            delay_line=torch.zeros(m, high + 1, inputs, dtype=dtype, device=device),
            stuck=stuck,
            stuck_value=stuck_value,
            effectiveness=effectiveness.contiguous(),
            tau_scale=tau_scale,
            lag_time=lag_time,
            tau_applied=torch.zeros(m, inputs, dtype=dtype, device=device),
        )
    )


def step_normals(
    keys: torch.Tensor,
    episode: torch.Tensor,
    step: torch.Tensor,
    pairs: tuple[int, ...],
    dtype=torch.float32,
    episode_key: torch.Tensor | None = None,
    step_hash: torch.Tensor | None = None,
) -> torch.Tensor:
    """Standard normals (M, 2 P) for step ``step`` (M,) of each vehicle's episode: for each pair p of
    ``pairs`` (P of them, increasing), the draws of columns 2p and 2p + 1 of that step (both
    Box-Muller halves of the uniforms of those columns), stored column by column (each normal
    ``[:, j]`` a contiguous (M,) column). A column's normal depends only on its pair, so drawing a
    subset of the pairs gives the same values as drawing them all. ``episode_key``, ``step_hash``:
    as in ``rng.step_uniform``."""
    columns = index_tensor(tuple(c for p in pairs for c in (2 * p, 2 * p + 1)), keys.device)
    u = rng.step_uniform(keys, episode, step, columns, dtype, episode_key, step_hash).T
    halves = rng.normal_pair(u[0::2], u[1::2])  # (P, M) each: columns 2p and 2p + 1
    return torch.stack(halves, dim=1).reshape(2 * len(pairs), -1).T


def gauss_markov(deviation: torch.Tensor, std, time_constant: float, dt: float, normal: torch.Tensor) -> torch.Tensor:
    """One exact step of a first-order Gauss-Markov process of stationary std ``std`` and
    correlation time ``time_constant`` (s): x' = x e^{-dt/T} + std sqrt(1 - e^{-2 dt/T}) n."""
    decay = math.exp(-dt / time_constant)
    return deviation * decay + normal * (std * math.sqrt(1.0 - decay * decay))
