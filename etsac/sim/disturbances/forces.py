"""The disturbance terms d of Eq. (3) (the paper sets them to zero): bounded and time-varying.

d_j(t) = s * A_j * mean_k sin(omega_jk t + phi_jk) + clip(g_j(t), -3 sigma_j, 3 sigma_j), with g_j a
first-order Gauss-Markov noise (``etsac.sim.disturbances.episode_draws.gauss_markov``); j runs over u, v, r (2D) or
u, v, w, q, r (3D). d is evaluated at the start of each control period and held over it, like the
action.
"""

from __future__ import annotations

import functools

import torch


def disturbance_force(
    time_s: torch.Tensor,
    amplitude: torch.Tensor,
    scale: torch.Tensor,
    frequency: torch.Tensor,
    phase: torch.Tensor,
    noise: torch.Tensor,
    noise_std: torch.Tensor,
) -> torch.Tensor:
    """d at time ``time_s`` (M,) s: (M, D) in N (u, v, w) and N*m (q, r).

    Args:
        amplitude: (D,) A_j. scale: (M,) s. frequency, phase: (M, D, F) rad/s and rad.
        noise: (M, D) the Gauss-Markov state g. noise_std: (D,) sigma_j (the clip is 3 sigma_j).
    """
    waves = torch.sin(frequency * time_s[:, None, None] + phase)  # (M, D, F)
    # The mean over the F sinusoids as a sum of F (M, D) slices: a reduction over the last,
    # strided dimension of the packed (vehicles innermost) layout costs several times more.
    waves = functools.reduce(torch.add, waves.unbind(-1)) / waves.shape[-1]  # (M, D)
    bound = 3.0 * noise_std
    return scale[:, None] * amplitude * waves + torch.maximum(torch.minimum(noise, bound), -bound)
