"""Imperfect sonar and navigation (``disturbance.sensors``, not in the paper): what the state reports.

The paper's state (Eq. (16)-(24)) is the true geometry. With sensor errors on, the environment
computes the truth as before -- for the reward (Eq. (27)-(32)), the terminal flags (Table 1) and
``info`` -- and builds the state from a *sensed* view of it (``sense``):

- the sonar measures the nearest obstacle's surface distance rho - phi_o with a noise and its
  bearings alpha (beta) with a noise; it detects the obstacle when the measured distance is within
  this episode's detection range rho_max * s (Eq. (16) on the measurement); a detection is missed
  with a probability per step; with nothing detected, a phantom may be reported (a false
  detection). E_r (Eq. (26)) is the measured distance's test, and only for a detected obstacle.
  The sonar is mounted on the vehicle, so its bearings are body-frame: navigation errors do not
  enter them.
- the navigation reports the position and the yaw with a noise; the position entries (Eq. (14)),
  the attitude entries (Eq. (15)), the rotation of the velocity (Eq. (11)-(12)), the target's
  distance and bearing (Eq. (22)-(23)) and the optional boundary block come from the reported pose.

Every random number is a pure function of the vehicle's sensor stream key, its episode index and
the step within the episode (``etsac.sim.rng``; step 0 is the episode's first state; the
magnitudes of an episode are drawn at its start), so a batch of
N reproduces N single runs, a resumed run continues exactly, and turning the sensor errors on
never changes the layouts or the physics' disturbance draws (they use other streams).

Tensors are (M,) columns unless stated; distances in m, angles in rad.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import index_tensor
from etsac.sim.disturbances.config import SensorConfig
from etsac.sim.sensing.geometry import Attitude, Bearing, NearestObstacle, relative_geometry
from etsac.sim.sensing.state_vector import obstacle_terms, target_distance_scale

SENSOR_SALT = 0x5E45  # the sensor streams: rng.salted_keys(layout keys, SENSOR_SALT)
CLIP = 3.0  # every Gaussian error is clipped to this many standard deviations

# The draws of one step (``rng.step_uniform`` columns). Normals come in pairs from two uniforms (both
# halves of Box-Muller); every draw has a fixed column, so turning one error on never changes
# another's draws.
_NORMAL_PAIRS = (
    ("range", "range2"),
    ("alpha", "beta"),
    ("alpha2", "beta2"),
    ("position_x", "position_y"),
    ("position_z", "heading"),
)  # columns 0-1, 2-3, 4-5, 6-7, 8-9
_UNIFORMS = ("miss", "miss2", "false", "false_range", "false_alpha", "false_beta")  # columns 10-15


@dataclass
class SensedObstacle:
    """An obstacle as the sonar reports it: ``detected`` (M,) bool, ``surface`` (M,) the measured
    rho - phi_o (m, +inf when nothing is there), ``bearing`` (its angles with their noise) and
    ``phantom`` (M,) bool, the detection is a false one."""

    detected: torch.Tensor
    surface: torch.Tensor
    bearing: Bearing
    phantom: torch.Tensor


@dataclass
class SensedPose:
    """The pose the navigation reports: ``eta`` (M, 5|3), ``position`` its columns, ``attitude``."""

    eta: torch.Tensor
    position: tuple[torch.Tensor, ...]
    attitude: Attitude


def magnitudes(cfg: SensorConfig, keys: torch.Tensor, episode: torch.Tensor, dtype=torch.float32) -> torch.Tensor:
    """Each vehicle's error magnitudes in its episode, (M, 7) in the order of ``SensorConfig.MAGNITUDES``,
    drawn uniformly from their ranges (``keys`` (M,) sensor stream keys, ``episode`` (M,)); stored
    column by column, so that each magnitude ``[:, j]`` is a contiguous (M,) column."""
    names = SensorConfig.MAGNITUDES
    u = rng.uniform(keys, episode, torch.arange(len(names), device=keys.device), dtype)
    low = torch.tensor([float(getattr(cfg, n)[0]) for n in names], dtype=dtype, device=keys.device)
    high = torch.tensor([float(getattr(cfg, n)[1]) for n in names], dtype=dtype, device=keys.device)
    return (low[:, None] + (high - low)[:, None] * u.T).T  # stored column by column: each magnitude contiguous


def errors(
    cfg: SensorConfig,
    dim: int,
    second: bool,
    keys: torch.Tensor,
    episode: torch.Tensor,
    step: torch.Tensor,
    size: torch.Tensor,
    dtype=torch.float32,
    episode_key: torch.Tensor | None = None,
    step_hash: torch.Tensor | None = None,
) -> dict[str, torch.Tensor]:
    """What the sensors of M vehicles get wrong at this step, by name (only the errors that are on).

    Args:
        keys: (M,) int64 sensor stream keys (``rng.salted_keys(keys, SENSOR_SALT)``). episode: (M,)
            int64 episode index. step: (M,) int64 step within the episode (0: the first state).
        second: the second obstacle is reported (``sensing.second_obstacle``).
        size: (M, 7) the episode's ``magnitudes``. episode_key, step_hash: as in ``rng.step_uniform``.

    Returns:
        ``reach`` (M,) the detection range factor of the episode (times rho_max), and where on:
        ``range`` / ``range2`` (M,) m and ``alpha``, ``beta``, ``alpha2``, ``beta2`` (M,) rad the
        sonar's errors on the nearest / second obstacle, ``miss`` / ``miss2`` (M,) bool a detection
        is missed, ``false`` (M,) bool a phantom is reported if nothing is detected, with
        ``false_range`` (M,) its distance as a fraction of the range and ``false_alpha`` /
        ``false_beta`` (M,) its bearings, rad; ``position`` (M, dim) m and ``heading`` (M,) rad the
        navigation's errors. Gaussian errors are clipped to +-CLIP standard deviations.
    """
    index = {name: j for j, name in enumerate(SensorConfig.MAGNITUDES)}
    normals = {}  # name -> the magnitude that scales it
    if cfg.on("range_noise_std"):
        normals.update({"range": "range_noise_std", **({"range2": "range_noise_std"} if second else {})})
    if cfg.on("bearing_noise_std"):
        for k in ("", "2") if second else ("",):
            normals.update(
                {"alpha" + k: "bearing_noise_std", **({"beta" + k: "bearing_noise_std"} if dim == 3 else {})}
            )
    if cfg.on("position_noise_std"):
        normals.update({f"position_{axis}": "position_noise_std" for axis in "xyz"[:dim]})
    if cfg.on("heading_noise_std"):
        normals["heading"] = "heading_noise_std"
    uniforms = []
    if cfg.on("miss_probability"):
        uniforms += ["miss"] + (["miss2"] if second else [])
    if cfg.on("false_probability"):
        uniforms += ["false", "false_range", "false_alpha"] + (["false_beta"] if dim == 3 else [])
    pairs = [j for j, pair in enumerate(_NORMAL_PAIRS) if any(name in normals for name in pair)]
    columns = [c for j in pairs for c in (2 * j, 2 * j + 1)] + [10 + _UNIFORMS.index(name) for name in uniforms]
    out = {"reach": size[:, index["range_scale"]]}
    if not columns:
        return out
    u = rng.step_uniform(
        keys, episode, step, index_tensor(tuple(columns), keys.device), dtype, episode_key, step_hash
    ).T  # (C, M) rows
    if pairs:  # every pair at once: (P, M) blocks of the first and the second halves
        halves = rng.normal_pair(u[0 : 2 * len(pairs) : 2], u[1 : 2 * len(pairs) : 2])
        for half, names in zip(halves, zip(*(_NORMAL_PAIRS[j] for j in pairs))):
            scale = size.T[
                index_tensor(tuple(index[normals.get(name, "range_noise_std")] for name in names), keys.device)
            ]
            scaled = scale * half.clamp(-CLIP, CLIP)  # (P, M)
            out.update((name, row) for name, row in zip(names, scaled) if name in normals)
    for k, name in enumerate(uniforms):
        out[name] = u[2 * len(pairs) + k]
    for name in ("miss", "miss2"):
        if name in out:
            out[name] = out[name] < size[:, index["miss_probability"]]
    if "false" in out:
        out["false"] = out["false"] < size[:, index["false_probability"]]
        out["false_alpha"] = (2.0 * out["false_alpha"] - 1.0) * math.pi  # uniform in [-pi, pi)
        if dim == 3:
            out["false_beta"] = (out["false_beta"] - 0.5) * math.pi  # uniform in [-pi/2, pi/2)
    if "position_x" in out:
        out["position"] = torch.stack([out.pop(f"position_{axis}") for axis in "xyz"[:dim]], dim=-1)
    return out


def _wrap(angle: torch.Tensor) -> torch.Tensor:
    """An angle wrapped to [-pi, pi), rad."""
    return torch.remainder(angle + math.pi, 2.0 * math.pi) - math.pi


def sense_obstacle(
    obstacle: NearestObstacle, error: dict, rho_max: float, dim: int, suffix: str = "", phantoms: bool = True
) -> SensedObstacle:
    """The sonar's report of one obstacle (the nearest, or the second with ``suffix="2"``).

    The measured surface distance is the true one plus its error, at least 0 (a sonar reports no
    negative range); the obstacle is detected when the measurement is within rho_max times the
    episode's ``reach`` and the detection is not missed. With ``phantoms`` and nothing detected, a
    false detection is reported where ``error["false"]``, at a distance uniform in the detection
    range and uniform bearings. Bearings: alpha (beta) plus their errors, alpha wrapped, beta
    clamped to [-pi/2, pi/2]. ``error``: this step's ``errors``.
    """
    reach = rho_max * error["reach"]
    surface = obstacle.surface
    if "range" + suffix in error:
        surface = (surface + error["range" + suffix]).clamp(min=0.0)
    detected = surface <= reach  # Eq. (16) on the measurement
    if "miss" + suffix in error:
        detected = detected & ~error["miss" + suffix]
    true_bearing = obstacle.bearing
    alpha, beta = true_bearing.alpha, true_bearing.beta
    if "alpha" + suffix in error:
        alpha = _wrap(alpha + error["alpha" + suffix])
    if dim == 3 and "beta" + suffix in error:
        beta = (beta + error["beta" + suffix]).clamp(-math.pi / 2, math.pi / 2)
    phantom = torch.zeros_like(detected)
    if phantoms and "false" in error:
        phantom = ~detected & error["false"]
        surface = torch.where(phantom, error["false_range"] * reach, surface)
        alpha = torch.where(phantom, error["false_alpha"], alpha)
        if dim == 3:
            beta = torch.where(phantom, error["false_beta"], beta)
        detected = detected | phantom
    if alpha is true_bearing.alpha and beta is true_bearing.beta:
        seen = true_bearing
    else:
        seen = Bearing(true_bearing.rho, alpha, torch.sin(alpha), torch.cos(alpha))
        if dim == 3:
            seen.beta, seen.sin_beta, seen.cos_beta = beta, torch.sin(beta), torch.cos(beta)
    return SensedObstacle(detected, surface, seen, phantom)


def as_nearest(obstacle: NearestObstacle, sensed: SensedObstacle) -> NearestObstacle:
    """``obstacle`` with the sonar's surface distance and bearing, for ``state.obstacle_terms``."""
    return dataclasses.replace(obstacle, surface=sensed.surface, bearing=sensed.bearing, second=None)


def sense_pose(eta: torch.Tensor, error: dict, dim: int) -> SensedPose:
    """The navigation's report of the pose ``eta`` (M, 5|3): the position plus ``error["position"]``
    and the yaw plus ``error["heading"]`` (wrapped to [-pi, pi)); the pitch (3D) as it is."""
    reported = eta
    if "position" in error:
        reported = torch.cat((eta[:, :dim] + error["position"], eta[:, dim:]), dim=-1)
    if "heading" in error:
        psi = _wrap(reported[:, -1] + error["heading"])
        reported = torch.cat((reported[:, :-1], psi[:, None]), dim=-1)
    pose = reported.unbind(-1)
    return SensedPose(reported, pose[:dim], Attitude.of(pose[3] if dim == 3 else None, pose[-1]))


@dataclass
class SensedView:
    """Everything the state (Eq. (24)) is built from, as the vehicle senses it.

    ``pose`` the reported pose; ``e_d``, ``e_r`` (M,) 0/1 the sonar's flags of Eq. (16), (26);
    ``rho_bar_o`` (M,) and ``obstacle`` the event-triggered terms of Eq. (17)-(21) from the sonar;
    ``real`` (M,) 0/1 a real obstacle is reported (not a phantom: only it has a velocity);
    ``target`` and ``rho_bar_b`` Eq. (22)-(23) from the reported pose; ``second`` the sonar's report
    of the second nearest obstacle (or ``None``) and ``e_d2`` its detection flag.
    """

    pose: SensedPose
    e_d: torch.Tensor
    e_r: torch.Tensor
    rho_bar_o: torch.Tensor
    obstacle: Bearing
    real: torch.Tensor
    target: Bearing
    rho_bar_b: torch.Tensor
    second: NearestObstacle | None = None
    e_d2: torch.Tensor | None = None


def sensed_view(
    scenario,
    eta: torch.Tensor,
    nearest: NearestObstacle,
    target_center: torch.Tensor,
    target_radius: torch.Tensor,
    error: dict,
    true_target: tuple[Bearing, torch.Tensor],
) -> SensedView:
    """The sensed view of M vehicles (``scenario``: a ``ScenarioConfig`` with sensor errors on).

    Args:
        eta: (M, 5|3) the true pose. nearest: the true nearest obstacle (``geometry.nearest_obstacle``,
            body-frame bearings from the true attitude: the sonar turns with the vehicle).
        target_center: (M, d) m. target_radius: (M,) m. error: this step's ``errors``.
        true_target: the true target bearing and rho_bar_b (Eq. (22)-(23)), kept without navigation errors.
    """

    dim, sensing = scenario.dim, scenario.sensing
    pose = sense_pose(eta, error, dim)
    sonar = sense_obstacle(nearest, error, sensing.rho_max, dim)
    e_d = sonar.detected.to(eta.dtype)  # Eq. (16) on the measurement
    e_r = (sonar.detected & (sonar.surface - sensing.rho_c <= sensing.rho_s)).to(eta.dtype)  # Eq. (26) on it
    rho_bar_o, obstacle = obstacle_terms(e_d, as_nearest(nearest, sonar), sensing)  # Eq. (17)-(21)
    real = (sonar.detected & ~sonar.phantom).to(eta.dtype)
    if pose.eta is eta:  # no navigation errors: the target as it is
        target, rho_bar_b = true_target
    else:
        target = relative_geometry(pose.position, pose.attitude, target_center.unbind(-1))  # Eq. (5)-(8)
        rho_bar_b = target.rho / target_distance_scale(scenario.area_max, target_radius)  # Eq. (22)
    view = SensedView(pose, e_d, e_r, rho_bar_o, obstacle, real, target, rho_bar_b)
    if nearest.second is not None:
        sonar2 = sense_obstacle(nearest.second, error, sensing.rho_max, dim, suffix="2", phantoms=False)
        view.second, view.e_d2 = as_nearest(nearest.second, sonar2), sonar2.detected.to(eta.dtype)
    return view
