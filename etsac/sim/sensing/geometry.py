"""Relative geometry of the paper's Sec. 2.2, Eq. (4)-(8): distance, pitch and yaw of a point
(an obstacle centre or the target centre) as seen from the vehicle's body frame.

Pure, batched functions on (N,) columns. Positions are in the earth-fixed frame, metres; angles
in radians. The state only needs sin and cos of the bearings (Eq. (21), (23)), which follow from
the body-frame offsets without any trigonometry; the reward needs |alpha| and |beta|.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass
class Attitude:
    """Cosines and sines of the vehicle's pitch and yaw, each (N,); computed once per step.

    In 2D ``cos_theta``/``sin_theta`` are ``None`` (theta = 0).
    """

    cos_psi: torch.Tensor
    sin_psi: torch.Tensor
    cos_theta: torch.Tensor | None = None
    sin_theta: torch.Tensor | None = None

    @classmethod
    def of(cls, theta: torch.Tensor | None, psi: torch.Tensor) -> Attitude:
        """From pitch (N,) (``None`` in 2D) and yaw (N,), rad."""
        if theta is None:
            return cls(torch.cos(psi), torch.sin(psi))
        return cls(torch.cos(psi), torch.sin(psi), torch.cos(theta), torch.sin(theta))


@dataclass
class Bearing:
    """A point seen from the vehicle: Eq. (6)-(8) and the sines and cosines of Eq. (21)/(23).

    Every field is an (N,) tensor. ``rho`` is the distance (m); ``alpha`` the relative yaw in
    (-pi, pi]; ``beta`` the relative pitch in [-pi/2, pi/2] (``None`` in 2D, as are its sin/cos).
    """

    rho: torch.Tensor
    alpha: torch.Tensor
    sin_alpha: torch.Tensor
    cos_alpha: torch.Tensor
    beta: torch.Tensor | None = None
    sin_beta: torch.Tensor | None = None
    cos_beta: torch.Tensor | None = None


def to_body_frame(delta: tuple[torch.Tensor, ...], attitude: Attitude):
    """Eq. (5): [x_r, y_r, z_r] = T1(theta, psi)^T [dx, dy, dz].

    Args:
        delta: earth-frame offsets p - [x, y, z] as columns (dx, dy, dz) in 3D or (dx, dy) in 2D,
            each (N,), m.
        attitude: the vehicle's pitch and yaw (theta = 0 in 2D).

    Returns:
        The body-frame offsets as a tuple of (N,) columns, m.
    """
    cp, sp = attitude.cos_psi, attitude.sin_psi
    if len(delta) == 2:
        dx, dy = delta
        return (cp * dx + sp * dy, cp * dy - sp * dx)  # Eq. (5) with theta = 0
    dx, dy, dz = delta
    ct, st = attitude.cos_theta, attitude.sin_theta
    horizontal = cp * dx + sp * dy
    x_r = ct * horizontal - st * dz  # first column of T1
    y_r = cp * dy - sp * dx  # second column of T1
    z_r = st * horizontal + ct * dz  # third column of T1
    return (x_r, y_r, z_r)


def bearing(body: tuple[torch.Tensor, ...], rho: torch.Tensor) -> Bearing:
    """Eq. (6)-(8) from body-frame offsets (x_r, y_r(, z_r)), each (N,), and their norm rho (N,).

    alpha = atan2(y_r, x_r) (Eq. (8)); beta = atan2(z_r, sqrt(x_r^2 + y_r^2)) (Eq. (7)). Their
    sines and cosines are the ratios of the offsets (with the paper's atan2(0, 0) = 0).
    """
    x_r, y_r = body[0], body[1]
    horizontal = torch.sqrt(x_r * x_r + y_r * y_r)
    safe_h = torch.where(horizontal > 0, horizontal, torch.ones_like(horizontal))
    flat = horizontal > 0
    sin_alpha = torch.where(flat, y_r / safe_h, torch.zeros_like(x_r))
    cos_alpha = torch.where(flat, x_r / safe_h, torch.ones_like(x_r))
    alpha = torch.atan2(y_r, x_r)  # Eq. (8)
    if len(body) == 2:
        return Bearing(rho, alpha, sin_alpha, cos_alpha)
    z_r = body[2]
    beta = torch.atan2(z_r, horizontal)  # Eq. (7)
    safe_rho = torch.where(rho > 0, rho, torch.ones_like(rho))
    sin_beta = torch.where(rho > 0, z_r / safe_rho, torch.zeros_like(rho))
    cos_beta = torch.where(rho > 0, horizontal / safe_rho, torch.ones_like(rho))
    return Bearing(rho, alpha, sin_alpha, cos_alpha, beta, sin_beta, cos_beta)


def relative_geometry(
    position: tuple[torch.Tensor, ...], attitude: Attitude, point: tuple[torch.Tensor, ...]
) -> Bearing:
    """The ``Bearing`` of ``point`` seen from the vehicle, Eq. (5)-(8).

    Args:
        position: vehicle position columns (x, y(, z)), each (N,), m.
        attitude: the vehicle's pitch and yaw.
        point: point columns, each (N,), m.
    """
    delta = tuple(p - x for p, x in zip(point, position))
    rho = torch.sqrt(sum(d * d for d in delta))  # Eq. (6): a rotation keeps the norm
    return bearing(to_body_frame(delta, attitude), rho)


@dataclass
class NearestObstacle:
    """The obstacle nearest by surface distance, and the collision tests against all of them.

    Fields are (N,) tensors: ``surface`` = rho - phi_o of the nearest (+inf when a vehicle has no
    obstacle), ``radius`` its phi_o, ``index`` its slot, ``bearing`` its Eq. (5)-(8), and
    ``hit_static`` / ``hit_moving`` (bool) whether any static / moving obstacle is within the
    collision radius, rho <= phi_o + rho_c.
    """

    surface: torch.Tensor
    radius: torch.Tensor
    index: torch.Tensor
    bearing: Bearing
    hit_static: torch.Tensor
    hit_moving: torch.Tensor
    second: NearestObstacle | None = None  # the second nearest (``second=True``), same fields
    detected_static: torch.Tensor | None = None  # (N, K) bool with ``known``: static slots detected now


def nearest_obstacle(
    position: tuple[torch.Tensor, ...],
    attitude: Attitude,
    center: torch.Tensor,
    radius: torch.Tensor,
    active: torch.Tensor,
    moving: torch.Tensor,
    rho_c: float,
    second: bool = False,
    known: torch.Tensor | None = None,
    rho_max: float = float("inf"),
) -> NearestObstacle:
    """Find each vehicle's nearest obstacle by surface distance rho - phi_o and test collisions.

    Only the nearest obstacle enters the state (Sec. 3.1 (2)). Nearest by surface distance is
    etsac's reading of "the nearest obstacle that can be detected" (an open point: docs/environment.md):
    Eq. (16) detects an obstacle when rho - phi_o <= rho_max, so the nearest by surface is the
    first to be detected.

    Args:
        position: vehicle position columns, each (N,), m; attitude: pitch and yaw.
        center: (N, K, d) obstacle centres, m. radius: (N, K) radii phi_o, m.
        active: (N, K) bool, slots that hold an obstacle. moving: (N, K) bool.
        rho_c: collision radius, m.
        second: also find the second nearest by surface distance (``sensing.second_obstacle``, not
            in the paper); it is returned in the ``second`` field (its surface is +inf when a
            vehicle has fewer than two obstacles; its collision fields repeat the nearest's).
        known: (N, K) bool, the slots the vehicle remembers (``sensing.obstacle_memory``, not in the
            paper; with ``second``): the second is then the nearest obstacle that is within
            ``rho_max`` of its surface (detected, Eq. (16)) or known, other than the nearest where
            that one is detected (it fills the first block), and the plain second nearest where there
            is none; ``detected_static`` (N, K), the static slots detected now, is returned with it.
    """
    dim, ref = len(position), position[0]
    inf = torch.full_like(ref, float("inf"))
    best = inf
    best_radius = torch.zeros_like(ref)
    best_index = torch.zeros(ref.shape, dtype=torch.int64, device=ref.device)
    best_delta = [torch.zeros_like(ref) for _ in range(dim)]
    hit_static = torch.zeros(ref.shape, dtype=torch.bool, device=ref.device)
    hit_moving = torch.zeros_like(hit_static)
    if second:
        second_best, second_radius = inf, torch.zeros_like(ref)
        second_index = torch.zeros_like(best_index)
        second_delta = [torch.zeros_like(ref) for _ in range(dim)]
    surfaces, deltas = [], []  # per slot, kept for the memory's second pass
    for k in range(center.shape[1]):  # K is small (a handful of obstacles): loop over slots
        delta = [center[:, k, i] - position[i] for i in range(dim)]
        rho = torch.sqrt(sum(d * d for d in delta))  # Eq. (6)
        surface = torch.where(active[:, k], rho - radius[:, k], inf)
        if known is not None:
            surfaces.append(surface)
            deltas.append(delta)
        colliding = surface <= rho_c  # rho <= phi_o + rho_c
        hit_moving = hit_moving | (colliding & moving[:, k])
        hit_static = hit_static | (colliding & ~moving[:, k])
        closer = surface < best
        if second:  # the old nearest moves down to second, or slot k takes second place
            runner_up = ~closer & (surface < second_best)
            second_best = torch.where(closer, best, torch.where(runner_up, surface, second_best))
            second_radius = torch.where(closer, best_radius, torch.where(runner_up, radius[:, k], second_radius))
            second_index = torch.where(closer, best_index, torch.where(runner_up, k, second_index))
            second_delta = [
                torch.where(closer, b, torch.where(runner_up, d, s2))
                for d, b, s2 in zip(delta, best_delta, second_delta)
            ]
        best = torch.where(closer, surface, best)
        best_radius = torch.where(closer, radius[:, k], best_radius)
        best_index = torch.where(closer, k, best_index)
        best_delta = [torch.where(closer, d, b) for d, b in zip(delta, best_delta)]
    rho_nearest = best + best_radius
    seen = bearing(to_body_frame(tuple(best_delta), attitude), rho_nearest)  # Eq. (5)-(8)
    runner, detected_static = None, None
    if second and known is not None:  # the memory's second: detected now or known, other than the nearest
        detected_static = torch.stack([(sk <= rho_max) & ~moving[:, k] for k, sk in enumerate(surfaces)], dim=1)
        recalled = known | detected_static
        memory_best = inf
        for k, (surface, delta) in enumerate(zip(surfaces, deltas)):
            eligible = (recalled[:, k] | (surface <= rho_max)) & ((best_index != k) | (best > rho_max))
            closer = eligible & (surface < memory_best)
            memory_best = torch.where(closer, surface, memory_best)
            second_radius = torch.where(closer, radius[:, k], second_radius)
            second_index = torch.where(closer, k, second_index)
            second_delta = [torch.where(closer, d, s2) for d, s2 in zip(delta, second_delta)]
        second_best = torch.where(memory_best < inf, memory_best, second_best)
    if second:
        seen_second = bearing(to_body_frame(tuple(second_delta), attitude), second_best + second_radius)
        runner = NearestObstacle(second_best, second_radius, second_index, seen_second, hit_static, hit_moving)
    return NearestObstacle(best, best_radius, best_index, seen, hit_static, hit_moving, runner, detected_static)


def detected_static_slots(
    position: tuple[torch.Tensor, ...],
    center: torch.Tensor,
    radius: torch.Tensor,
    active: torch.Tensor,
    moving: torch.Tensor,
    rho_max: float,
) -> torch.Tensor:
    """(N, K) bool: the static obstacles within ``rho_max`` of their surface (detected, Eq. (16)) from
    ``position`` (columns, each (N,), m); ``center`` (N, K, d) m, ``radius``, ``active``, ``moving`` (N, K).
    What ``sensing.obstacle_memory`` knows at an episode's first state."""
    delta = center - torch.stack(position, dim=-1)[:, None, :]
    surface = torch.linalg.vector_norm(delta, dim=-1) - radius  # Eq. (6), rho - phi_o
    return (surface <= rho_max) & active & ~moving


def nearest_wall(
    position: tuple[torch.Tensor, ...], area_max: tuple[float, ...]
) -> tuple[torch.Tensor, tuple[torch.Tensor, ...]]:
    """The nearest point of the mission area's boundary, for vehicles inside the box [0, area_max].

    Not in the paper (``sensing.sense_boundary``). The nearest boundary point of a point inside a
    box is its projection onto the nearest face, so the offset to it lies along one axis.

    Args:
        position: vehicle position columns (x, y(, z)), each (N,), m, earth frame.
        area_max: the box's upper corner (x_max, y_max(, z_max)), m.

    Returns:
        ``(distance, delta)``: (N,) distance to the nearest face (m, 0 on or outside the boundary)
        and the earth-frame offset columns from the vehicle to that face's nearest point, each (N,).
    """
    best = torch.full_like(position[0], float("inf"))
    best_axis = torch.zeros(best.shape, dtype=torch.int64, device=best.device)
    best_sign = torch.zeros_like(best)
    for axis, (coordinate, upper) in enumerate(zip(position, area_max)):
        for sign, gap in ((-1.0, coordinate), (1.0, upper - coordinate)):  # the lower face, then the upper
            gap = gap.clamp(min=0.0)
            closer = gap < best  # ties keep the earlier face
            best = torch.where(closer, gap, best)
            best_axis = torch.where(closer, axis, best_axis)
            best_sign = torch.where(closer, sign, best_sign)
    delta = tuple(
        torch.where(best_axis == axis, best_sign * best, torch.zeros_like(best)) for axis in range(len(position))
    )
    return best, delta
