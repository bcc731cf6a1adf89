"""The oracle's path follower: the pursuit controller driving the simulator's own vehicle model.

Batched in torch over vehicles (one layout and one path each). Every control period the controller
(``etsac.sim.planning.pursuit.PursuitController``: pure pursuit, the speed law, Eq. (3) inverted)
gives the actions, then the step runs in the environment's order: obstacles move
(``move_obstacles``), Eq. (1)-(3) are integrated over the control period (``integrate``, the
scenario's scheme and limits).

A vehicle stops when it reaches the target disc (rho_b <= phi_b after a step, as in
``etsac.sim.task.terminal``), comes closer than the required clearance to an obstacle surface along
the straight chord of a step (the relative motion over the step taken as linear), leaves the area,
or spends its step budget.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.layout import Layout
from etsac.sim.layouts.scene import scene_from_layouts
from etsac.sim.physics.integrators import integrate, velocity_limits
from etsac.sim.planning.config import OracleConfig
from etsac.sim.planning.pursuit import PursuitController
from etsac.sim.task.obstacle_motion import move_obstacles

REACHED, TOO_CLOSE, LEFT_AREA, TIMED_OUT = "reached", "too close", "left the area", "timed out"


@dataclass
class FollowResult:
    """One vehicle's drive along its path.

    Attributes:
        outcome: ``reached``, ``too close``, ``left the area`` or ``timed out``.
        steps: control periods driven. driven_length: the length of the positions' polyline, m.
        min_clearance: the least distance from the vehicle to an obstacle surface, m (along the
            steps' chords; inf without obstacles).
        waited_steps: steps in which a mover made the follower slow below its free speed.
        positions: (steps + 1, d) m. actions: (steps, action_dim) normalised, in [-1, 1].
        obstacle_centres: (steps + 1, K, d) m, the obstacles over time (``None`` without movers).
    """

    outcome: str
    steps: int
    driven_length: float
    min_clearance: float
    waited_steps: int
    positions: np.ndarray
    actions: np.ndarray
    obstacle_centres: np.ndarray | None = None

    @property
    def reached(self) -> bool:
        return self.outcome == REACHED


def _chord_clearance(p0, p1, c0, c1, radius, active) -> torch.Tensor:
    """(N,) least surface distance over a step: vehicle p0 -> p1 (N, d), obstacles c0 -> c1 (N, K, d),
    the relative motion linear; radius (N, K); inactive slots (N, K) bool False give inf."""
    r0 = p0[:, None] - c0
    dr = (p1[:, None] - c1) - r0
    t = (-(r0 * dr).sum(-1) / (dr * dr).sum(-1).clamp_min(1e-12)).clamp(0.0, 1.0)
    distance = torch.linalg.vector_norm(r0 + t[..., None] * dr, dim=-1) - radius
    return torch.where(active, distance, torch.full_like(distance, math.inf)).amin(dim=1)


def follow_paths(
    cfg: ScenarioConfig,
    layouts: list[Layout],
    waypoints: list[np.ndarray],
    budgets: list[int],
    oracle: OracleConfig | None = None,
    dtype=torch.float64,
) -> list[FollowResult]:
    """Drive vehicle i of ``layouts[i]`` along ``waypoints[i]`` (W_i, d) for at most ``budgets[i]`` steps.

    cfg: the scenario (vehicle, integration, area, rho_c); oracle: the follower's settings. Returns
    one ``FollowResult`` per layout.
    """
    oracle = (oracle or OracleConfig()).validate()
    n, dim = len(layouts), cfg.dim
    p = cfg.vehicle
    period = cfg.integration.control_period
    required = cfg.sensing.rho_c + oracle.margin
    slots = max(1, max(len(lay.obstacles) for lay in layouts))
    scene = scene_from_layouts(layouts, slots, cfg.area_max, "cpu", dtype)
    eta, nu = scene.start_eta.contiguous().clone(), torch.zeros_like(scene.start_eta).contiguous()
    centre = scene.obstacle_center.contiguous().clone()
    velocity = scene.obstacle_velocity.contiguous().clone()
    radius, active_slot = scene.obstacle_radius.contiguous(), scene.obstacle_active.contiguous()
    moving_slots = scene.obstacle_moving.any(dim=0).nonzero()[:, 0].tolist()
    target, target_radius = scene.target_center.contiguous(), scene.target_radius.contiguous()
    area = torch.tensor(cfg.area_max, dtype=dtype)
    nu_max = velocity_limits(p, dim)
    tau_max = torch.tensor(p.tau_max if dim == 3 else (p.tau_max[0], p.tau_max[2]), dtype=dtype)
    controller = PursuitController(cfg, waypoints, oracle, dtype)
    budget = torch.tensor(budgets, dtype=torch.int64)

    running = torch.ones(n, dtype=torch.bool)
    steps = torch.zeros(n, dtype=torch.int64)
    waited = torch.zeros(n, dtype=torch.int64)
    outcome = [TIMED_OUT] * n
    position = eta[:, :dim].clone()
    start_gap = torch.linalg.vector_norm(position[:, None] - centre, dim=-1) - radius
    min_clearance = torch.where(active_slot, start_gap, torch.full_like(start_gap, math.inf)).amin(dim=1)
    positions, actions, centres = [position.clone()], [], [centre.clone()]
    while bool(running.any()):
        action, slowed = controller.act(eta, nu, centre, velocity, radius, moving_slots, running)
        waited += (running & slowed).to(torch.int64)
        action = torch.where(running[:, None], action, torch.zeros_like(action))
        # The environment's order: obstacles move, then the vehicle (etsac.sim.environment).
        previous_centre = centre.clone()
        for k in moving_slots:
            centre[:, k], velocity[:, k] = move_obstacles(centre[:, k], velocity[:, k], radius[:, k], area, period)
        new_eta, new_nu = integrate(eta, nu, action * tau_max, p, cfg.integration, nu_max)
        eta = torch.where(running[:, None], new_eta, eta)
        nu = torch.where(running[:, None], new_nu, nu)
        new_position = eta[:, :dim].clone()
        clearance = _chord_clearance(position, new_position, previous_centre, centre, radius, active_slot)
        min_clearance = torch.where(running, torch.minimum(min_clearance, clearance), min_clearance)
        steps += running.to(torch.int64)
        reached = torch.linalg.vector_norm(new_position - target, dim=-1) <= target_radius
        outside = ((new_position < 0) | (new_position > area)).any(dim=-1)
        too_close = clearance < required
        for i in (running & (too_close | outside | reached)).nonzero()[:, 0].tolist():
            if too_close[i]:
                outcome[i] = TOO_CLOSE
            elif outside[i]:
                outcome[i] = LEFT_AREA
            elif reached[i]:
                outcome[i] = REACHED
        running = running & ~(too_close | outside | reached) & (steps < budget)
        position = new_position
        positions.append(position.clone())
        actions.append(action)
        centres.append(centre.clone())
    trajectory = torch.stack(positions, dim=1).numpy()  # (N, T + 1, d)
    all_actions = torch.stack(actions, dim=1).numpy()
    all_centres = torch.stack(centres, dim=1).numpy() if moving_slots else None
    results = []
    for i in range(n):
        count = int(steps[i])
        driven = trajectory[i, : count + 1]
        results.append(
            FollowResult(
                outcome=outcome[i],
                steps=count,
                driven_length=float(np.linalg.norm(np.diff(driven, axis=0), axis=1).sum()),
                min_clearance=float(min_clearance[i]),
                waited_steps=int(waited[i]),
                positions=driven,
                actions=all_actions[i, :count],
                obstacle_centres=None
                if all_centres is None
                else all_centres[i, : count + 1, : len(layouts[i].obstacles)],
            )
        )
    return results
