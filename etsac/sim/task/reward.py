"""The reward of Eq. (26)-(32), r = r_o + r_b + r_e + r_f, returned with its components.

Pure function of (N,) tensors; angles in rad. In 2D the beta terms are dropped (Sec. 4: "remove the items
related to the z-axis").
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config.scenario import ObstacleTerm, RewardConfig
from etsac.sim.sensing.geometry import Bearing

# Every term of r that ``reward_components`` returns, in the order the logs list them: each goes to
# ``info["reward_components"]`` and is logged as ``env/<term>`` (train.csv, TensorBoard).
REWARD_TERMS = ("r_o", "r_b", "r_e", "r_f", "r_p")


def terminal_reward(flags_a: torch.Tensor, cfg: RewardConfig) -> torch.Tensor:
    """r_f of Eq. (31) from the terminal flags A (N, 2) of Table 1 (float 0/1); shape (N,)."""
    a0, a1 = flags_a[:, 0], flags_a[:, 1]
    running = (1 - a0) * (1 - a1) * cfg.r_running  # A = [0, 0]
    timeout = (1 - a0) * a1 * cfg.r_timeout  # A = [0, 1]
    failure = a0 * (1 - a1) * cfg.r_failure  # A = [1, 0]
    success = a0 * a1 * cfg.r_success  # A = [1, 1]
    return running + timeout + failure + success  # Eq. (31)


def reward_components(
    e_r: torch.Tensor,
    rho_bar_o: torch.Tensor,
    obstacle: Bearing,
    rho_bar_b: torch.Tensor,
    target: Bearing,
    action: torch.Tensor,
    flags_a: torch.Tensor,
    cfg: RewardConfig,
    progress: torch.Tensor | None = None,
    clearance: torch.Tensor | None = None,
    unsafe: tuple[float, float] | None = None,
) -> dict[str, torch.Tensor]:
    """All reward terms for one step.

    Args:
        e_r: (N,) unsafe-area flag of Eq. (26). rho_bar_o: (N,) Eq. (20); obstacle: the
            event-triggered bearing (alpha_o, beta_o of Eq. (18)-(19)). rho_bar_b: (N,) Eq. (22);
            target: the target's bearing (alpha_b, beta_b). action: (N, 3) or (N, 2) normalised
            action tau / tau_max in [-1, 1]. flags_a: (N, 2) terminal flags A.
        progress: (N,) metres moved towards the target centre in this step, for the optional
            progress term r_p (``cfg.progress_weight``; not in the paper, 0 by default).
        clearance: (N,) the nearest obstacle's surface distance rho - phi_o, m, and ``unsafe`` the
            collision radius and safe distance (rho_c, rho_s), m: for ``cfg.obstacle_term=clearance``
            (not in the paper), whose r_o replaces Eq. (27)-(28).

    Returns:
        dict of (N,) tensors ``r_o``, ``r_b``, ``r_e``, ``r_f``, ``r_p`` and their sum ``reward``.
    """
    zeta_oe = cfg.zeta_os + e_r * cfg.zeta_ou  # Eq. (27)
    obstacle_sum = (1 - rho_bar_o) + (1 - obstacle.alpha.abs() / math.pi)
    target_sum = rho_bar_b + target.alpha.abs() / math.pi
    if obstacle.beta is not None:
        obstacle_sum = obstacle_sum + (1 - 2 * obstacle.beta.abs() / math.pi)
        target_sum = target_sum + 2 * target.beta.abs() / math.pi
    r_o = -zeta_oe * obstacle_sum  # Eq. (28); 0 when nothing is detected
    if cfg.obstacle_term == ObstacleTerm.clearance:  # etsac's ablation, not the paper's: no event trigger
        rho_c, rho_s = unsafe
        depth = ((rho_c + rho_s - clearance) / rho_s).clamp(0.0, 1.0)  # 0 at the unsafe area's edge, 1 at rho_c
        r_o = -cfg.zeta_clearance * depth
    r_b = -cfg.zeta_b * target_sum  # Eq. (29)
    r_e = -cfg.zeta_e * (action * action).sum(dim=-1)  # Eq. (30)
    r_f = terminal_reward(flags_a, cfg)  # Eq. (31)
    reward = r_o + r_b + r_e + r_f  # Eq. (32)
    r_p = torch.zeros_like(reward)
    if cfg.progress_weight != 0.0 and progress is not None:
        r_p = cfg.progress_weight * progress  # etsac's optional extension, not the paper's
        reward = reward + r_p
    return {"r_o": r_o, "r_b": r_b, "r_e": r_e, "r_f": r_f, "r_p": r_p, "reward": reward}
