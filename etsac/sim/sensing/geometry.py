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
    slots = center.shape[1]
    inf = torch.tensor(float("inf"), dtype=center.dtype, device=center.device)
    # Every slot at once (K may be ~100 for the benchmark's walls): (N, K) surfaces, (N, K, d) offsets.
    delta = center - torch.stack(position, dim=-1)[:, None, :]
    rho = torch.sqrt((delta * delta).sum(dim=-1))  # Eq. (6)
    surface = torch.where(active, rho - radius, inf)
    colliding = surface <= rho_c  # rho <= phi_o + rho_c
    hit_moving = (colliding & moving).any(dim=1)
    hit_static = (colliding & ~moving).any(dim=1)
    best, best_index = _first_minimum(surface)
    seen, best_radius = _slot_bearing(best, best_index, radius, delta, attitude)
    runner, detected_static = None, None
    if second:
        others = torch.where(_slot_is(best_index, slots), inf, surface)
        if known is not None:  # the memory's second: detected now or known, other than the nearest
            detected_static = (surface <= rho_max) & ~moving
            recalled = known | detected_static
            eligible = (recalled | (surface <= rho_max)) & (~_slot_is(best_index, slots) | (best > rho_max)[:, None])
            memory = torch.where(eligible, surface, inf)
            memory_best, memory_index = _first_minimum(memory)
            plain_best, plain_index = _first_minimum(others)
            found = memory_best < inf
            second_best = torch.where(found, memory_best, plain_best)
            second_index = torch.where(found, memory_index, plain_index)
        else:
            second_best, second_index = _first_minimum(others)
        seen_second, second_radius = _slot_bearing(second_best, second_index, radius, delta, attitude)
        runner = NearestObstacle(second_best, second_radius, second_index, seen_second, hit_static, hit_moving)
    return NearestObstacle(best, best_radius, best_index, seen, hit_static, hit_moving, runner, detected_static)


def _slot_is(index: torch.Tensor, slots: int) -> torch.Tensor:
    """(N, K) bool: slot k is ``index`` (N,)."""
    return torch.arange(slots, device=index.device)[None, :] == index[:, None]


def _first_minimum(surface: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The smallest of each row of ``surface`` (N, K) and its first slot; slot 0 where every entry is
    +inf (no obstacle), as a scan over the slots with a strict ``<`` would give."""
    value, index = surface.min(dim=1)  # the first of equal minima
    return value, torch.where(value < float("inf"), index, torch.zeros_like(index))


def _slot_bearing(surface, index, radius, delta, attitude) -> tuple[Bearing, torch.Tensor]:
    """Eq. (5)-(8) of slot ``index`` (N,) whose surface distance is ``surface`` (N,), and its radius
    phi_o; offset and radius 0 where ``surface`` is +inf (no such obstacle)."""
    found = surface < float("inf")
    chosen_radius = torch.where(found, radius.gather(1, index[:, None])[:, 0], torch.zeros_like(surface))
    chosen = delta.gather(1, index[:, None, None].expand(-1, 1, delta.shape[2]))[:, 0]  # (N, d)
    chosen = torch.where(found[:, None], chosen, torch.zeros_like(chosen))
    return bearing(to_body_frame(tuple(chosen.unbind(-1)), attitude), surface + chosen_radius), chosen_radius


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
