"""The sonar's errors on each beam (``disturbance.sensors``, not in the paper): the errors of
``etsac.sim.sensing.sensor_errors`` drawn for every beam on streams of their own.

With sensor errors on, each beam of each vehicle and step gets, with the episode's magnitudes
(``sensor_errors.magnitudes``, the same sonar as the nearest-obstacle block's):

- a pointing error of ``bearing_noise_std`` on its azimuth (and its elevation in 3D): the beam reads
  the range along the direction it really points at (elevation clamped to [-pi/2, pi/2]);
- a range noise of ``range_noise_std`` on the range to the first surface (at least 0);
- a detection range of rho_max times the episode's ``range_scale``: a surface farther than that is
  not seen, and a detection is missed with ``miss_probability``; an undetected beam reads rho_max,
  or, with ``false_probability``, a phantom echo at a range uniform within the detection range.

Gaussian errors are clipped to ``sensor_errors.CLIP`` standard deviations. Navigation errors (position,
heading) do not enter: the sonar is mounted on the vehicle. Every draw is a pure function of (the
vehicle's beam stream key, its episode index, the step within the episode, the beam index):
``rng.step_uniform`` over columns ``COLUMNS_PER_BEAM * beam + column``, each draw at a fixed column,
so that turning one error on never changes another's draws, nor the layouts, the physics' or the
nearest-obstacle sonar's draws (other streams).
"""

from __future__ import annotations

import math

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import index_tensor
from etsac.sim.disturbances.config import SensorConfig
from etsac.sim.sensing.sensor_errors import CLIP

BEAM_SALT = 0xBEA3  # the beam streams: rng.salted_keys(layout keys, BEAM_SALT)
COLUMNS_PER_BEAM = 8
# A beam's draws by the columns they use: the two halves of a Box-Muller pair (columns 0-1) give the
# range and azimuth normals, a second pair (2-3) the elevation's; then one uniform each (column 7 unused).
_COLUMNS = {"range": (0, 1), "alpha": (0, 1), "beta": (2, 3), "miss": (4,), "false": (5,), "false_range": (6,)}
_MAGNITUDE = {name: j for j, name in enumerate(SensorConfig.MAGNITUDES)}


def beam_draws(cfg: SensorConfig, dim: int) -> tuple[str, ...]:
    """The names of the draws a beam needs for the errors of ``cfg`` that are on."""
    names = []
    if cfg.on("range_noise_std"):
        names.append("range")
    if cfg.on("bearing_noise_std"):
        names += ["alpha"] + (["beta"] if dim == 3 else [])
    if cfg.on("miss_probability"):
        names.append("miss")
    if cfg.on("false_probability"):
        names += ["false", "false_range"]
    return tuple(names)


def beam_errors(
    cfg: SensorConfig,
    dim: int,
    keys: torch.Tensor,
    episode: torch.Tensor,
    step: torch.Tensor,
    size: torch.Tensor,
    num_beams: int,
    dtype=torch.float32,
) -> dict[str, torch.Tensor]:
    """This step's errors of K beams of M vehicles, by name (only those that are on).

    Args:
        keys: (M,) int64 beam stream keys (``rng.salted_keys(keys, BEAM_SALT)``). episode, step: (M,)
            int64, the episode index and the step within it (0: the first reading).
        size: (M, 7) the episode's sensor error magnitudes (``sensor_errors.magnitudes``).

    Returns:
        ``reach`` (M, 1) the detection range factor, and where on: ``range`` (M, K) m, ``alpha`` /
        ``beta`` (M, K) rad, ``miss`` / ``false`` (M, K) bool, ``false_range`` (M, K) the phantom's
        range as a fraction of the detection range.
    """
    out = {"reach": size[:, _MAGNITUDE["range_scale"], None]}
    names = beam_draws(cfg, dim)
    if not names:
        return out
    drawn = sorted({column for name in names for column in _COLUMNS[name]})
    index = tuple(COLUMNS_PER_BEAM * k + c for k in range(num_beams) for c in drawn)
    u = rng.step_uniform(keys, episode, step, index_tensor(index, keys.device), dtype)
    u = u.reshape(-1, num_beams, len(drawn))  # (M, K, C)
    draw = {c: u[..., j] for j, c in enumerate(drawn)}

    def normal(first: int, cosine: bool) -> torch.Tensor:
        radius = torch.sqrt(-2.0 * torch.log1p(-draw[first]))
        angle = 2.0 * math.pi * draw[first + 1]
        return (radius * (torch.cos(angle) if cosine else torch.sin(angle))).clamp(-CLIP, CLIP)

    range_std = size[:, _MAGNITUDE["range_noise_std"], None]
    bearing_std = size[:, _MAGNITUDE["bearing_noise_std"], None]
    if "range" in names:
        out["range"] = range_std * normal(0, cosine=True)  # columns 0-1, first half
    if "alpha" in names:
        out["alpha"] = bearing_std * normal(0, cosine=False)  # columns 0-1, second half
    if "beta" in names:
        out["beta"] = bearing_std * normal(2, cosine=True)  # columns 2-3
    if "miss" in names:
        out["miss"] = draw[4] < size[:, _MAGNITUDE["miss_probability"], None]
    if "false" in names:
        out["false"] = draw[5] < size[:, _MAGNITUDE["false_probability"], None]
        out["false_range"] = draw[6]
    return out


def sensed_ranges(true_range: torch.Tensor, error: dict, rho_max: float) -> torch.Tensor:
    """The readings (M, K), m in [0, rho_max], of beams whose first surface lies at ``true_range``
    (M, K) (+inf: none), with this step's ``beam_errors`` (see the module docstring)."""
    reach = rho_max * error["reach"]
    measured = true_range
    if "range" in error:
        measured = (measured + error["range"]).clamp(min=0.0)
    detected = measured <= reach
    if "miss" in error:
        detected = detected & ~error["miss"]
    reading = torch.where(detected, measured, torch.full_like(measured, rho_max))
    if "false" in error:
        reading = torch.where(~detected & error["false"], error["false_range"] * reach, reading)
    return reading.clamp(max=rho_max)
