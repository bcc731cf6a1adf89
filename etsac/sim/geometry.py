"""Relative geometry of the paper's Sec. 2.2, Eq. (4)-(8): distance, pitch and yaw of a point
(an obstacle centre or the target centre) as seen from the vehicle's body frame.

Pure, batched functions. Positions are in the earth-fixed frame, metres; angles in radians.
"""

from __future__ import annotations

import torch


def to_body_frame(delta: torch.Tensor, theta: torch.Tensor | None, psi: torch.Tensor) -> torch.Tensor:
    """Rotate earth-frame offsets into the body frame: Eq. (5), [x_r, y_r, z_r] = T1^T [dx, dy, dz].

    Args:
        delta: (N, ..., 3) offsets p - [x, y, z] in 3D, or (N, ..., 2) offsets in 2D; m.
        theta: (N,) pitch (rad), or ``None`` in 2D (theta = 0).
        psi: (N,) yaw, rad.

    Returns:
        Offsets in the body frame, same shape as ``delta``.
    """
    extra = delta.dim() - 2  # broadcast the (N,) angles over the middle dimensions
    shape = (-1,) + (1,) * extra
    cp, sp = torch.cos(psi).view(shape), torch.sin(psi).view(shape)
    if theta is None:
        dx, dy = delta.unbind(-1)
        x_r = cp * dx + sp * dy  # Eq. (5) with theta = 0
        y_r = -sp * dx + cp * dy
        return torch.stack((x_r, y_r), dim=-1)
    ct, st = torch.cos(theta).view(shape), torch.sin(theta).view(shape)
    dx, dy, dz = delta.unbind(-1)
    x_r = ct * cp * dx + ct * sp * dy - st * dz  # Eq. (5): first column of T1
    y_r = -sp * dx + cp * dy  # second column of T1
    z_r = st * cp * dx + st * sp * dy + ct * dz  # third column of T1
    return torch.stack((x_r, y_r, z_r), dim=-1)


def bearing_angles(body: torch.Tensor) -> tuple[torch.Tensor | None, torch.Tensor]:
    """Relative pitch and yaw of body-frame offsets, Eq. (7)-(8).

    Args:
        body: (..., 3) body-frame offsets [x_r, y_r, z_r], or (..., 2) in 2D; m.

    Returns:
        ``(beta, alpha)``, each of shape (...) in rad; ``beta`` is ``None`` in 2D.
        alpha = atan2(y_r, x_r) lies in (-pi, pi], beta = atan2(z_r, sqrt(x_r^2 + y_r^2)) in
        [-pi/2, pi/2].
    """
    x_r, y_r = body[..., 0], body[..., 1]
    alpha = torch.atan2(y_r, x_r)  # Eq. (8)
    if body.shape[-1] == 2:
        return None, alpha
    beta = torch.atan2(body[..., 2], torch.sqrt(x_r * x_r + y_r * y_r))  # Eq. (7)
    return beta, alpha


def relative_geometry(
    position: torch.Tensor, theta: torch.Tensor | None, psi: torch.Tensor, point: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor | None, torch.Tensor]:
    """(rho, beta, alpha) of ``point`` seen from the vehicle, Eq. (5)-(8).

    Args:
        position: (N, d) vehicle position [x, y(, z)], m (d = 3 in 3D, 2 in 2D).
        theta: (N,) pitch or ``None`` in 2D; psi: (N,) yaw; rad.
        point: (N, d) or (N, K, d) points, m.

    Returns:
        rho (distance, Eq. (6), m), beta (``None`` in 2D) and alpha, each of shape point.shape[:-1].
    """
    delta = point - (position if point.dim() == 2 else position[:, None, :])
    rho = torch.linalg.vector_norm(delta, dim=-1)  # Eq. (6): rotation keeps the norm
    beta, alpha = bearing_angles(to_body_frame(delta, theta, psi))
    return rho, beta, alpha


def nearest_obstacle(
    position: torch.Tensor,
    theta: torch.Tensor | None,
    psi: torch.Tensor,
    center: torch.Tensor,
    radius: torch.Tensor,
    active: torch.Tensor,
) -> dict[str, torch.Tensor | None]:
    """The obstacle nearest to the vehicle by surface distance rho - phi_o, and its Eq. (5)-(8).

    Only this obstacle enters the state (Sec. 3.1 (2)). Nearest by surface distance is etsac's
    reading of "the nearest obstacle that can be detected" (SPEC section 3, open point): Eq. (16)
    detects an obstacle when rho - phi_o <= rho_max, so the nearest by surface is detected first.

    Args:
        position: (N, d) vehicle position, m; theta: (N,) or ``None`` (2D); psi: (N,), rad.
        center: (N, K, d) obstacle centres, m; radius: (N, K) radii phi_o, m.
        active: (N, K) bool, which obstacle slots hold an obstacle.

    Returns:
        dict with ``surface`` (N, K) surface distances rho - phi_o (+inf for empty slots),
        ``rho`` (N,), ``phi`` (N,), ``beta`` (N,) or ``None``, ``alpha`` (N,) of the nearest one,
        and ``index`` (N,) its slot.
    """
    delta = center - position[:, None, :]  # (N, K, d)
    rho_all = torch.linalg.vector_norm(delta, dim=-1)  # Eq. (6) for every obstacle
    surface = torch.where(active, rho_all - radius, torch.full_like(rho_all, float("inf")))
    surface_nearest, index = surface.min(dim=1)
    take = index[:, None]
    phi = radius.gather(1, take)[:, 0]
    rho = rho_all.gather(1, take)[:, 0]
    delta_nearest = delta.gather(1, take[:, :, None].expand(-1, 1, delta.shape[-1]))[:, 0]
    beta, alpha = bearing_angles(to_body_frame(delta_nearest, theta, psi))
    return {
        "surface": surface,
        "surface_nearest": surface_nearest,
        "rho": rho,
        "phi": phi,
        "beta": beta,
        "alpha": alpha,
        "index": index,
    }
