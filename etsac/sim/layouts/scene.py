"""The world of a batch of vehicles as tensors, and its construction from explicit layouts."""

from __future__ import annotations

from dataclasses import dataclass

import torch

from etsac.sim.layouts.layout import Layout, Obstacle


@dataclass
class Scene:
    """World tensors of M vehicles (one layout each); d = 2 or 3, K obstacle slots.

    Attributes:
        start_eta: (M, 5) [x, y, z, theta, psi] or (M, 3) [x, y, psi], m and rad.
        target_center: (M, d), m. target_radius: (M,), m.
        obstacle_center: (M, K, d), m. obstacle_radius: (M, K), m (0 in empty slots).
        obstacle_velocity: (M, K, d), m/s. obstacle_active, obstacle_moving: (M, K) bool.
        step_limit: (M,) int64, the episode's step limit (the scenario's ``max_steps``, or a layout's
            own ``step_limit``: the benchmark's families and splits).
    """

    start_eta: torch.Tensor
    target_center: torch.Tensor
    target_radius: torch.Tensor
    obstacle_center: torch.Tensor
    obstacle_radius: torch.Tensor
    obstacle_velocity: torch.Tensor
    obstacle_active: torch.Tensor
    obstacle_moving: torch.Tensor
    step_limit: torch.Tensor


NO_LIMIT = 2**62  # the step limit of a scene built without a scenario's max_steps and without its own


def column_major(tensor: torch.Tensor) -> torch.Tensor:
    """The same values with the vehicle dimension N innermost in memory (dimensions reversed).

    A (N, K, d) tensor so stored makes ``t[:, k, i]`` a contiguous (N,) column, which keeps the
    per-obstacle loops of the step fast; shapes and values are unchanged.
    """
    order = tuple(range(tensor.dim() - 1, -1, -1))
    return tensor.permute(order).contiguous().permute(order)


def scene_from_layouts(
    layouts: list[Layout], slots: int, area_max: tuple[float, ...], device, dtype=torch.float32, max_steps: int = 0
) -> Scene:
    """Stack explicit layouts into a ``Scene`` with ``slots`` obstacle slots (empty slots padded).

    Layouts must already have passed ``etsac.sim.layouts.layout.check_layout``. A layout's step limit
    is its own ``step_limit`` where it has one, at most ``max_steps`` (the scenario's), else
    ``max_steps``; with ``max_steps`` 0 (no scenario given) its own, or ``NO_LIMIT``.
    """
    m, dim = len(layouts), layouts[0].dim
    centre_of_area = [a / 2 for a in area_max]
    start, target, target_radius, limits = [], [], [], []
    center = [[centre_of_area] * slots for _ in range(m)]
    radius = [[0.0] * slots for _ in range(m)]
    velocity = [[[0.0] * dim] * slots for _ in range(m)]
    active = [[False] * slots for _ in range(m)]
    moving = [[False] * slots for _ in range(m)]
    for i, lay in enumerate(layouts):
        pose = list(lay.start_position)
        pose += [lay.start_pitch, lay.start_heading] if dim == 3 else [lay.start_heading]
        start.append(pose)
        own = lay.step_limit if lay.step_limit is not None else (max_steps if max_steps > 0 else NO_LIMIT)
        limits.append(min(own, max_steps) if max_steps > 0 else own)
        target.append(list(lay.target_center))
        target_radius.append(lay.target_radius)
        for k, o in enumerate(lay.obstacles):
            center[i][k] = list(o.center)
            radius[i][k] = o.radius
            velocity[i][k] = list(o.velocity) if o.velocity is not None else [0.0] * dim
            active[i][k] = True
            moving[i][k] = o.moving

    def as_tensor(values, kind=dtype):
        return column_major(torch.tensor(values, dtype=kind, device=device))

    return Scene(
        start_eta=as_tensor(start),
        target_center=as_tensor(target),
        target_radius=as_tensor(target_radius),
        obstacle_center=as_tensor(center),
        obstacle_radius=as_tensor(radius),
        obstacle_velocity=as_tensor(velocity),
        obstacle_active=as_tensor(active, torch.bool),
        obstacle_moving=as_tensor(moving, torch.bool),
        step_limit=torch.tensor(limits, dtype=torch.int64, device=device),
    )


def layouts_from_scene(scene: Scene, names: list[str]) -> list[Layout]:
    """The explicit ``Layout`` of each of the M rows of ``scene`` (its active obstacles, its step
    limit), named ``names`` (M strings): the inverse of ``scene_from_layouts``."""
    dim = scene.target_center.shape[1]
    out = []
    for i, name in enumerate(names):
        pose = scene.start_eta[i].tolist()
        obstacles = [
            Obstacle(
                scene.obstacle_center[i, k].tolist(),
                float(scene.obstacle_radius[i, k]),
                scene.obstacle_velocity[i, k].tolist() if bool(scene.obstacle_moving[i, k]) else None,
            )
            for k in scene.obstacle_active[i].nonzero()[:, 0].tolist()
        ]
        out.append(
            Layout(
                name=name,
                dim=dim,
                start_position=pose[:dim],
                start_heading=pose[-1],
                start_pitch=pose[3] if dim == 3 else 0.0,
                target_center=scene.target_center[i].tolist(),
                target_radius=float(scene.target_radius[i]),
                obstacles=obstacles,
                step_limit=int(scene.step_limit[i]),
            )
        )
    return out
