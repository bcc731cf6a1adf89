"""What the sonar-only planners read, decoded: the target from the state, the beams as points.

Pure functions shared by ``policy=dwa`` and ``policy=bug``; every planner sees only the paper's
state block (its target terms, Eq. (22)-(23)) and the beam ranges (``readings["beams"]``), never
the map. Positions are earth-frame m, angles rad, batched over N vehicles.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.sensing.beams import beam_angles, earth_directions
from etsac.sim.sensing.geometry import Attitude
from etsac.sim.sensing.state_names import scenario_state_names


def wrap(angle: torch.Tensor) -> torch.Tensor:
    """Angles wrapped to [-pi, pi), rad."""
    return torch.remainder(angle + math.pi, 2 * math.pi) - math.pi


def body_unit(alpha: torch.Tensor, beta: torch.Tensor | None) -> torch.Tensor:
    """Body-frame unit vectors (..., 2|3) of bearings alpha (azimuth) and beta (elevation; ``None``
    in 2D), rad: Eq. (7)-(8) inverted."""
    if beta is None:
        return torch.stack((torch.cos(alpha), torch.sin(alpha)), dim=-1)
    cb = torch.cos(beta)
    return torch.stack((cb * torch.cos(alpha), cb * torch.sin(alpha), torch.sin(beta)), dim=-1)


def attitude_of(pose: torch.Tensor, dim: int) -> Attitude:
    """The ``Attitude`` of poses (N, 5|3) [x, y, (z, theta,) psi] (m, rad)."""
    return Attitude.of(pose[:, 3] if dim == 3 else None, pose[:, -1])


class SonarView:
    """Decodes, for one scenario, the state's target terms and the beams' directions.

    ``alpha``, ``beta``: (K,) the beams' body-frame azimuth and elevation (rad; ``beta`` ``None`` in
    2D); ``body``: (K, d) their body-frame unit directions; ``rho_max``: the beams' range, m.
    """

    def __init__(self, scenario: ScenarioConfig, dtype=torch.float32, device=None):
        self.cfg, self.dim = scenario, scenario.dim
        self.column = {name: i for i, name in enumerate(scenario_state_names(scenario))}
        alpha, beta = beam_angles(scenario.sensing.beams)
        self.alpha = torch.tensor(alpha, dtype=dtype, device=device)
        self.beta = torch.tensor(beta, dtype=dtype, device=device) if self.dim == 3 else None
        self.body = body_unit(self.alpha, self.beta)
        self.rho_max = scenario.sensing.rho_max
        diagonal = math.sqrt(sum(m * m for m in scenario.area_max))
        self.target_scale = diagonal - scenario.target_radius  # denominator of Eq. (22)

    def angle(self, state: torch.Tensor, name: str) -> torch.Tensor:
        """The angle (N,) rad of the state's sin_<name>, cos_<name> columns."""
        return torch.atan2(state[:, self.column[f"sin_{name}"]], state[:, self.column[f"cos_{name}"]])

    def target_body(self, state: torch.Tensor) -> torch.Tensor:
        """The target centre (N, d) in the body frame, m: Eq. (22)-(23) inverted (the scale taken
        with the scenario's target radius phi_b)."""
        distance = state[:, self.column["rho_b"]] * self.target_scale  # Eq. (22) inverted
        beta = self.angle(state, "beta_b") if self.dim == 3 else None
        return distance[:, None] * body_unit(self.angle(state, "alpha_b"), beta)  # Eq. (23) inverted

    def target_earth(self, state: torch.Tensor, pose: torch.Tensor) -> torch.Tensor:
        """The target centre (N, d) in the earth frame, m, from the state and the pose (N, 5|3)."""
        offset = earth_directions(self.target_body(state)[:, None], attitude_of(pose, self.dim))[:, 0]
        return pose[:, : self.dim] + offset

    def hit_points(self, beams: torch.Tensor, pose: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Earth-frame points (N, K, d) m where the beams (N, K) m met a surface, and (N, K) bool
        which did (a reading under rho_max; the others' points lie at rho_max and are not surfaces)."""
        earth = earth_directions(self.body[None], attitude_of(pose, self.dim))  # (N, K, d)
        points = pose[:, None, : self.dim] + beams[..., None] * earth
        return points, beams < self.rho_max - 1e-3
