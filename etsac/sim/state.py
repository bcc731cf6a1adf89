"""The state of Eq. (11)-(24): 26 values in 3D, 17 in 2D, in exactly the order of SPEC section 3.

3D order: v_x, v_y, v_z, q, r, x, y, z (normalised), sin/cos theta, sin/cos psi, E_d, E_r, rho_o,
sin/cos beta_o, sin/cos alpha_o, rho_b, sin/cos beta_b, sin/cos alpha_b, A_0, A_1.
2D order: v_x, v_y, r, x, y, sin/cos psi, E_d, E_r, rho_o, sin/cos alpha_o, rho_b,
sin/cos alpha_b, A_0, A_1.

Pure functions of tensors of shape (N,) unless stated; distances in m, angles in rad.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config import SensingConfig

STATE_NAMES_3D = (
    "v_x", "v_y", "v_z", "q", "r", "x", "y", "z", "sin_theta", "cos_theta", "sin_psi", "cos_psi",
    "E_d", "E_r", "rho_o", "sin_beta_o", "cos_beta_o", "sin_alpha_o", "cos_alpha_o",
    "rho_b", "sin_beta_b", "cos_beta_b", "sin_alpha_b", "cos_alpha_b", "A_0", "A_1",
)  # fmt: skip
STATE_NAMES_2D = (
    "v_x", "v_y", "r", "x", "y", "sin_psi", "cos_psi", "E_d", "E_r", "rho_o",
    "sin_alpha_o", "cos_alpha_o", "rho_b", "sin_alpha_b", "cos_alpha_b", "A_0", "A_1",
)  # fmt: skip


def state_names(dim: int) -> tuple[str, ...]:
    """Names of the state entries, in order, for ``dim`` = 2 or 3."""
    return STATE_NAMES_3D if dim == 3 else STATE_NAMES_2D


def event_flags(surface_nearest: torch.Tensor, sensing: SensingConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """E_d of Eq. (16) and E_r of Eq. (26) from the nearest obstacle's surface distance rho - phi_o.

    Returns two float tensors of 0/1 values, shape (N,).
    """
    e_d = (surface_nearest <= sensing.rho_max).to(surface_nearest.dtype)  # Eq. (16)
    e_r = (surface_nearest - sensing.rho_c <= sensing.rho_s).to(surface_nearest.dtype)  # Eq. (26)
    return e_d, e_r


def obstacle_terms(
    e_d: torch.Tensor,
    surface_nearest: torch.Tensor,
    beta: torch.Tensor | None,
    alpha: torch.Tensor,
    sensing: SensingConfig,
) -> tuple[torch.Tensor, torch.Tensor | None, torch.Tensor]:
    """Event-triggered obstacle terms, Eq. (17)-(20).

    Args:
        e_d: (N,) detection flag (0/1). surface_nearest: (N,) rho - phi_o of the nearest obstacle
            (+inf when there is none); beta (or ``None`` in 2D), alpha: its bearings, rad.

    Returns:
        ``(rho_bar_o, beta_o, alpha_o)``: Eq. (20) normalised distance and Eq. (18)-(19) angles.
    """
    undetected_distance = sensing.rho_max - sensing.rho_c
    detected = e_d > 0
    # Eq. (17): rho_o = E_d (rho - phi_o - rho_c) + (1 - E_d)(rho_max - rho_c); where() keeps an
    # undetected +inf distance out of the product.
    rho_o = torch.where(detected, surface_nearest - sensing.rho_c, torch.full_like(e_d, undetected_distance))
    rho_bar_o = rho_o / undetected_distance  # Eq. (20)
    alpha_o = torch.where(detected, alpha, torch.full_like(alpha, math.pi))  # Eq. (19)
    beta_o = None
    if beta is not None:
        beta_o = torch.where(detected, beta, torch.full_like(beta, math.pi / 2))  # Eq. (18)
    return rho_bar_o, beta_o, alpha_o


def target_distance_scale(area_max: tuple[float, ...], target_radius: torch.Tensor) -> torch.Tensor:
    """Denominator of Eq. (22): sqrt(x_max^2 + y_max^2 (+ z_max^2)) - phi_b, shape (N,), m.

    The typesetting of Eq. (22) puts phi_b under the root; etsac reads it outside (SPEC section 3).
    """
    diagonal = math.sqrt(sum(m * m for m in area_max))
    return diagonal - target_radius


def assemble_state(
    dim: int,
    eta: torch.Tensor,
    nu: torch.Tensor,
    v_max: float,
    q_max: float,
    r_max: float,
    area_max: tuple[float, ...],
    e_d: torch.Tensor,
    e_r: torch.Tensor,
    rho_bar_o: torch.Tensor,
    beta_o: torch.Tensor | None,
    alpha_o: torch.Tensor,
    rho_bar_b: torch.Tensor,
    beta_b: torch.Tensor | None,
    alpha_b: torch.Tensor,
    flags_a: torch.Tensor,
) -> torch.Tensor:
    """Eq. (24): the state vector, shape (N, 26) in 3D or (N, 17) in 2D.

    Args:
        eta: (N, 5) or (N, 3) pose; nu: (N, 5) or (N, 3) body velocity.
        flags_a: (N, 2) terminal flags A of Table 1 (float 0/1).
        The other tensors are (N,) (``None`` for the beta terms in 2D).
    """
    if dim == 3:
        x, y, z, theta, psi = eta.unbind(-1)
        u, v, w, q, r = nu.unbind(-1)
        ct, st, cp, sp = torch.cos(theta), torch.sin(theta), torch.cos(psi), torch.sin(psi)
        columns = (
            (ct * cp * u - sp * v + st * cp * w) / v_max,  # Eq. (11)-(12)
            (ct * sp * u + cp * v + st * sp * w) / v_max,
            (-st * u + ct * w) / v_max,
            q / q_max,  # Eq. (13)
            r / r_max,
            x / area_max[0],  # Eq. (14)
            y / area_max[1],
            z / area_max[2],
            st, ct, sp, cp,  # Eq. (15)
            e_d, e_r, rho_bar_o,  # Eq. (16), (26), (20)
            torch.sin(beta_o), torch.cos(beta_o), torch.sin(alpha_o), torch.cos(alpha_o),  # Eq. (21)
            rho_bar_b,  # Eq. (22)
            torch.sin(beta_b), torch.cos(beta_b), torch.sin(alpha_b), torch.cos(alpha_b),  # Eq. (23)
            flags_a[:, 0], flags_a[:, 1],  # Table 1
        )  # fmt: skip
    else:
        x, y, psi = eta.unbind(-1)
        u, v, r = nu.unbind(-1)
        cp, sp = torch.cos(psi), torch.sin(psi)
        columns = (
            (cp * u - sp * v) / v_max,  # Eq. (11)-(12), theta = w = 0
            (sp * u + cp * v) / v_max,
            r / r_max,  # Eq. (13)
            x / area_max[0],  # Eq. (14)
            y / area_max[1],
            sp, cp,  # Eq. (15)
            e_d, e_r, rho_bar_o,  # Eq. (16), (26), (20)
            torch.sin(alpha_o), torch.cos(alpha_o),  # Eq. (21)
            rho_bar_b,  # Eq. (22)
            torch.sin(alpha_b), torch.cos(alpha_b),  # Eq. (23)
            flags_a[:, 0], flags_a[:, 1],  # Table 1
        )  # fmt: skip
    return torch.stack(columns, dim=-1)  # Eq. (24)
