"""The beam range sensor of an environment's N vehicles: the constants of ``sensing.beams`` (beam
directions, the beam streams' keys) and ``read``, the readings of a batch (``etsac.sim.sensing.beams``
for the geometry, ``etsac.sim.sensing.beam_errors`` for the errors of ``disturbance.sensors``)."""

from __future__ import annotations

import torch

from etsac.sim import rng
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.scene import Scene
from etsac.sim.sensing.beam_errors import BEAM_SALT, beam_errors, sensed_ranges
from etsac.sim.sensing.beams import beam_angles, beam_basis, true_ranges
from etsac.sim.sensing.geometry import Attitude


class BeamSensor:
    """K beams of ``cfg.sensing.beams`` on vehicles with stream keys ``keys`` (N,) int64.

    Attributes:
        num_beams: K. alpha, beta: (K,) each beam's body-frame azimuth and elevation, rad (``beta``
            ``None`` in 2D). body: (K, d, d) the beams' body-frame bases (``beams.beam_basis``; row 0
            their unit directions).
    """

    def __init__(self, cfg: ScenarioConfig, keys: torch.Tensor, dtype, device):
        self.cfg, self.dim = cfg, cfg.dim
        beams = cfg.sensing.beams
        self.num_beams = beams.num_beams
        alpha, beta = beam_angles(beams)
        self.alpha = torch.tensor(alpha, dtype=dtype, device=device)
        self.beta = torch.tensor(beta, dtype=dtype, device=device) if self.dim == 3 else None
        self.body = beam_basis(self.alpha, self.beta)
        self.walls = cfg.area_max if beams.walls else None
        self.errors_on = cfg.disturbance.sensors_on
        self.keys = rng.salted_keys(keys, BEAM_SALT) if self.errors_on else None

    def read(
        self,
        eta: torch.Tensor,
        scene: Scene,
        episode: torch.Tensor,
        step: torch.Tensor,
        magnitudes: torch.Tensor | None = None,
        ids: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """The readings (M, K), m in [0, rho_max], of vehicles ``ids`` (``None``: all N) at poses
        ``eta`` (M, 5|3) in ``scene`` (M vehicles), at ``step`` (M,) of their episodes ``episode``
        (M,); ``magnitudes`` (M, 7): those vehicles' episodes' sensor error magnitudes (with
        ``disturbance.sensors``)."""
        dim, rho_max = self.dim, self.cfg.sensing.rho_max
        pose = eta.unbind(-1)
        attitude = Attitude.of(pose[3] if dim == 3 else None, pose[-1])
        body, error = self.body, None
        if self.errors_on:
            keys = self.keys if ids is None else self.keys[ids]
            error = beam_errors(
                self.cfg.disturbance.sensors, dim, keys, episode, step, magnitudes, self.num_beams, eta.dtype
            )
            if "alpha" in error:  # each beam reads along the direction it really points at
                alpha = self.alpha + error["alpha"]
                beta = None if dim == 2 else (self.beta + error["beta"]).clamp(-torch.pi / 2, torch.pi / 2)
                body = beam_basis(alpha, beta)  # (M, K, d, d)
        ranges = true_ranges(
            eta[:, :dim],
            attitude,
            body,
            scene.obstacle_center,
            scene.obstacle_radius,
            scene.obstacle_active,
            self.walls,
        )
        if error is None:
            return ranges.clamp(max=rho_max)
        return sensed_ranges(ranges, error, rho_max)
