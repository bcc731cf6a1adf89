"""One observation of M vehicles (pure function): geometry, event flags, terminal flags, the state s
(Eq. (24)) and the reward r (Eq. (32)), Algorithm 1, lines 14-25."""

from __future__ import annotations

from typing import NamedTuple

import torch

from etsac.sim.config.scenario import ProgressCredit, ScenarioConfig, StateChoice
from etsac.sim.layouts.scene import Scene
from etsac.sim.sensing.geometry import Attitude, nearest_obstacle, nearest_wall, relative_geometry
from etsac.sim.sensing.sensor_errors import SensedPose, SensedView, sensed_view
from etsac.sim.sensing.state_vector import (
    MEMORY_RHO_BAR_MAX,
    assemble_state,
    boundary_terms,
    detection_flag,
    event_flags,
    obstacle_terms,
    obstacle_velocity_terms,
    second_obstacle_terms,
    target_distance_scale,
)
from etsac.sim.task.reward import reward_components
from etsac.sim.task.terminal import left_area, terminal_flags


class Observation(NamedTuple):
    """What ``observe`` returns for M vehicles.

    Attributes:
        state: (M, state_dim) the state s (sensed with ``disturbance.sensors``).
        flags: (M, 2) [E_d, E_r] (latched where ``sensing.event_flags`` is latched).
        clearance: (M,) the nearest obstacle's rho - phi_o, m.
        outcome: (M,) int64 ``Outcome`` codes.
        flags_a: (M, 2) the terminal flags A.
        components: dict of (M,) reward terms (``reward_components``), or ``None`` without an action.
        rho_target: (M,) the distance to the target that the optional r_p measures progress along, m:
            to its centre, or along the free path with ``reward.progress_distance=path``; with
            ``reward.progress_credit=record`` the least such distance of the episode so far.
        known: (M, K) bool, the static obstacles known after this step with ``sensing.obstacle_memory``,
            else ``None``.
        tau: (M, action_dim) the force and torques that acted in the step (set by the environment's
            step; ``None`` from ``observe``).
        beams: (M, K) the beam range readings, m, with ``sensing.beams.enabled`` (set by the
            environment's step, ``etsac.sim.sensing.beam_sensor``; ``None`` from ``observe``).
    """

    state: torch.Tensor
    flags: torch.Tensor
    clearance: torch.Tensor
    outcome: torch.Tensor
    flags_a: torch.Tensor
    components: dict | None
    rho_target: torch.Tensor
    known: torch.Tensor | None = None
    tau: torch.Tensor | None = None
    beams: torch.Tensor | None = None


def observe(
    cfg: ScenarioConfig,
    eta: torch.Tensor,
    nu: torch.Tensor,
    scene: Scene,
    step_count: torch.Tensor,
    action: torch.Tensor | None,
    latched: torch.Tensor | None = None,
    initial: bool = False,
    previous_rho_target: torch.Tensor | None = None,
    sensor_error: dict | None = None,
    known: torch.Tensor | None = None,
    beams: torch.Tensor | None = None,
    path_distance: torch.Tensor | None = None,
) -> Observation:
    """Compose geometry, flags, terminal states, state and reward for M vehicles (pure function).

    Args:
        cfg: the scenario. eta, nu: (M, 5|3) pose and velocity. scene: the M vehicles' world.
        step_count: (M,) steps taken. action: (M, action_dim) normalised action of this step
            (``None`` at a reset: no reward). latched: (M, 2) flags so far in latched mode, else
            ``None``. initial: a first state (A = [0, 0], no reward). previous_rho_target: (M,)
            distance to the target centre before this step, m (for the optional r_p; with
            ``reward.progress_credit=record`` the least distance of the episode before this step).
            sensor_error: this step's sensor errors (``etsac.sim.sensing.sensor_errors.errors``) when
            ``disturbance.sensors`` is on: the state is then the sensed view, while the reward,
            the terminal flags and every other output keep the true geometry.
            known: (M, K) bool, the static obstacles detected earlier in the episode
            (``sensing.obstacle_memory``; ``None`` at a first state: nothing known yet).
            beams: (M, K) the beam readings at ``eta``, m (``etsac.sim.sensing.beam_sensor``; sensed
            with ``disturbance.sensors``), needed with ``sensing.state`` = ``beams`` or ``both``.
            path_distance: (M,) the distance to the target along the free path at ``eta``, m
            (``etsac.sim.task.path_distance``), with ``reward.progress_distance=path``: r_p then
            measures progress along it (``previous_rho_target`` is then that distance before the step).

    Returns:
        an ``Observation``; ``known`` is set with ``sensing.obstacle_memory`` only.
    """
    dim, sensing = cfg.dim, cfg.sensing
    memory = sensing.obstacle_memory
    if memory and known is None:
        known = torch.zeros_like(scene.obstacle_active)
    elif not memory:
        known = None
    pose = eta.unbind(-1)
    position = pose[:dim]
    attitude = Attitude.of(pose[3] if dim == 3 else None, pose[-1])
    nearest = nearest_obstacle(
        position,
        attitude,
        scene.obstacle_center,
        scene.obstacle_radius,
        scene.obstacle_active,
        scene.obstacle_moving,
        sensing.rho_c,
        second=sensing.second_obstacle,
        known=known,
        rho_max=sensing.rho_max,
    )
    recalled = known | nearest.detected_static if memory else None  # (M, K) known after this step
    e_d, e_r = event_flags(nearest.surface, sensing)  # Eq. (16), (26)
    flags = torch.stack((e_d, e_r), dim=-1)
    if latched is not None:
        flags = torch.maximum(flags, latched)  # Algorithm 1, lines 18-23: flags only ever set to 1
        e_d, e_r = flags[:, 0], flags[:, 1]
    rho_bar_o, obstacle = obstacle_terms(e_d, nearest, sensing)  # Eq. (17)-(21)
    target = relative_geometry(position, attitude, scene.target_center.unbind(-1))  # Eq. (5)-(8)
    rho_bar_b = target.rho / target_distance_scale(cfg.area_max, scene.target_radius)  # Eq. (22)
    if initial:
        flags_a = torch.zeros(eta.shape[0], 2, dtype=eta.dtype, device=eta.device)  # Algorithm 1, line 9
        outcome = torch.zeros_like(step_count)
    else:
        flags_a, outcome = terminal_flags(
            nearest.hit_static,
            nearest.hit_moving,
            left_area(position, cfg.area_max),
            target.rho <= scene.target_radius,
            step_count >= scene.step_limit,  # the scenario's max_steps, or the layout's own limit
            eta.dtype,
        )
    # The state: what the vehicle knows. The truth, or with sensor errors the sensed view.
    if sensor_error is None:
        seen = SensedView(
            SensedPose(eta, position, attitude), e_d, e_r, rho_bar_o, obstacle, e_d, target, rho_bar_b, nearest.second
        )
    else:
        seen = sensed_view(
            cfg, eta, nearest, scene.target_center, scene.target_radius, sensor_error, (target, rho_bar_b)
        )
    extra = ()  # etsac's optional sensing blocks, not the paper's state
    if sensing.sense_boundary:
        extra += boundary_terms(*nearest_wall(seen.pose.position, cfg.area_max), seen.pose.attitude, sensing)
    if memory:  # the second block: detected now, or a static obstacle detected before
        e_d2 = torch.maximum(
            detection_flag(seen.second.surface, sensing),
            recalled.gather(1, seen.second.index[:, None])[:, 0].to(eta.dtype),
        )
        extra += second_obstacle_terms(seen.second, sensing, e_d2, rho_bar_max=MEMORY_RHO_BAR_MAX)
    elif sensing.second_obstacle:
        extra += second_obstacle_terms(seen.second, sensing, seen.e_d2)
    v = cfg.vehicle
    if sensing.obstacle_velocity:
        index = nearest.index[:, None, None].expand(-1, 1, dim)
        velocity = scene.obstacle_velocity.gather(1, index)[:, 0]  # (M, d) of the nearest obstacle
        extra += obstacle_velocity_terms(seen.real, velocity, attitude, v.v_max)  # the sonar's body frame
    state = assemble_state(
        dim,
        seen.pose.eta,
        nu,
        v.v_max,
        v.q_max,
        v.r_max,
        cfg.area_max,
        seen.e_d,
        seen.e_r,
        seen.rho_bar_o,
        seen.obstacle,
        seen.rho_bar_b,
        seen.target,
        flags_a,
        seen.pose.attitude,
        extra,
        obstacle_block=sensing.state != StateChoice.beams,
        beam_ranges=None if sensing.state == StateChoice.paper else beams / sensing.rho_max,
    )
    rho_progress = target.rho if path_distance is None else path_distance  # what r_p measures along
    components = None
    record = cfg.reward.progress_credit == ProgressCredit.record and previous_rho_target is not None
    if action is not None:
        progress = None if previous_rho_target is None else previous_rho_target - rho_progress
        if record:  # only the metres below the episode's best distance so far; a metre lost costs nothing
            progress = progress.clamp(min=0.0)
        components = reward_components(
            e_r,
            rho_bar_o,
            obstacle,
            rho_bar_b,
            target,
            action,
            flags_a,
            cfg.reward,
            progress,
            nearest.surface,
            (sensing.rho_c, sensing.rho_s),
        )
    return Observation(
        state=state,
        flags=flags,
        clearance=nearest.surface,
        outcome=outcome,
        flags_a=flags_a,
        components=components,
        rho_target=torch.minimum(previous_rho_target, rho_progress) if record else rho_progress,
        known=recalled if memory else None,
    )
