"""Evaluation metrics as pure functions of per-step tensors (definitions: docs/evaluation.md).

Shapes: T steps, M episodes, d = 2 or 3 position axes, A action entries. ``valid`` (T, M) marks
the steps that belong to each episode; every function ignores the padding after an episode's end.
Nothing here runs a simulator, so every metric can be checked on hand-built episodes.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import torch

from etsac.evaluation.episodes import Episodes
from etsac.sim.task.terminal import Outcome

RATE_OUTCOMES = {
    "success": (Outcome.success,),
    "collision": (Outcome.collision_static, Outcome.collision_moving),
    "collision_static": (Outcome.collision_static,),
    "collision_moving": (Outcome.collision_moving,),
    "out_of_area": (Outcome.out_of_area,),
    "timeout": (Outcome.timeout,),
}
"""Episode-outcome rates reported with a Wilson interval: name -> the outcomes it counts."""


# ----------------------------------------------------------------------------- per episode
def episode_return(reward: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Undiscounted return sum_t r_t of each episode. reward, valid: (T, M) -> (M,)."""
    return torch.where(valid, reward, torch.zeros_like(reward)).sum(dim=0)


def path_length(position: torch.Tensor, length: torch.Tensor) -> torch.Tensor:
    """Length of the polyline p_0, p_1, ..., p_L of each episode, m.

    Args:
        position: (T+1, M, d) positions, m; p_0 is the start. length: (M,) steps L per episode.

    Returns:
        (M,) sum_{t < L} ||p_{t+1} - p_t||.
    """
    segments = torch.linalg.vector_norm(position[1:] - position[:-1], dim=-1)  # (T, M)
    t = torch.arange(segments.shape[0], device=segments.device)[:, None]
    return torch.where(t < length[None, :], segments, torch.zeros_like(segments)).sum(dim=0)


def straight_line_distance(start: torch.Tensor, target_center: torch.Tensor) -> torch.Tensor:
    """||target centre - start position|| of each episode, (M, d), (M, d) -> (M,), m."""
    return torch.linalg.vector_norm(target_center - start, dim=-1)


def masked_min(values: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Minimum over each episode's valid steps; (T, M) -> (M,) (+inf for an empty episode)."""
    return torch.where(valid, values, torch.full_like(values, math.inf)).min(dim=0).values


def step_fraction(flag: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Fraction of an episode's steps where a 0/1 flag is 1; (T, M) -> (M,) in [0, 1]."""
    on = torch.where(valid, flag.to(torch.float64), 0.0).sum(dim=0)
    return on / valid.sum(dim=0).clamp_min(1)


def ever(flag: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Whether a 0/1 flag was 1 at any step of each episode; (T, M) -> (M,) bool."""
    return ((flag > 0) & valid).any(dim=0)


def control_energy(action: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """sum_t sum_i (tau_i / tau_i,max)^2 over each episode; action (T, M, A), valid (T, M) -> (M,).

    ``action`` is the normalised action a = tau / tau_max, so this is the sum of Eq. (30)'s
    bracket over the episode (r_e = -zeta_e times the per-step term).
    """
    per_step = (action.to(torch.float64) ** 2).sum(dim=-1)
    return torch.where(valid, per_step, torch.zeros_like(per_step)).sum(dim=0)


def unsafe_steps(clearance: torch.Tensor, rho_c: float, rho_s: float) -> torch.Tensor:
    """Eq. (26)'s unsafe test on recorded clearances: rho - phi_o - rho_c <= rho_s; (T, M) -> (T, M) 0/1.

    ``clearance`` is the nearest obstacle's surface distance rho - phi_o (m) after each step.
    """
    return (clearance - rho_c <= rho_s).to(torch.int64)  # Eq. (26)


def episode_metrics(
    episodes: Episodes, rho_c: float, control_period: float, safe_distance: float | None = None
) -> dict[str, torch.Tensor]:
    """Every per-episode metric of docs/evaluation.md, each an (M,) tensor.

    Args:
        episodes: the record of M finished episodes.
        rho_c: collision radius, m (Eq. (17)); clearance is reported to the collision boundary.
        control_period: seconds per environment step.
        safe_distance: ``None`` to count the unsafe steps by the environment's E_r (the scenario's
            own rho_s and flag rule); a distance rho_s in m to count them by Eq. (26) on the
            recorded clearances instead, e.g. the paper's 3 m for a policy trained with another
            ``sensing.rho_s``.

    Returns:
        dict with ``return``, ``length`` (steps), ``outcome``, ``min_clearance`` (m, min over the
        steps of clearance - rho_c), ``unsafe_step_fraction`` (E_r), ``detected_step_fraction``
        (E_d), ``ever_unsafe`` / ``ever_detected`` (bool), ``path_length`` (m),
        ``straight_distance`` (m), ``path_ratio``, ``time`` (s) and ``energy``.
    """
    valid, length = episodes.valid, episodes.length
    position = episodes.position
    e_r = episodes.e_r if safe_distance is None else unsafe_steps(episodes.clearance, rho_c, safe_distance)
    travelled = path_length(position, length)
    straight = straight_line_distance(position[0], episodes.target_center)
    return {
        "return": episode_return(episodes.reward, valid),
        "length": length,
        "outcome": episodes.outcome,
        "min_clearance": masked_min(episodes.clearance, valid) - rho_c,
        "unsafe_step_fraction": step_fraction(e_r, valid),
        "detected_step_fraction": step_fraction(episodes.e_d, valid),
        "ever_unsafe": ever(e_r, valid),
        "ever_detected": ever(episodes.e_d, valid),
        "path_length": travelled,
        "straight_distance": straight,
        "path_ratio": travelled / straight,
        "time": length.to(torch.float64) * control_period,
        "energy": control_energy(episodes.action, valid),
    }


def barn_score(success: torch.Tensor, time: torch.Tensor, optimal_time: torch.Tensor) -> torch.Tensor:
    """BARN's time-normalised score of each episode: 1[success] * OT / clip(T, 2 OT, 8 OT).

    Args:
        success: (M,) bool. time: (M,) the episode's time T, s. optimal_time: (M,) the oracle's OT =
            its driven path length / v_max, s; nan where the layout stores no oracle record.

    Returns:
        (M,) in [0, 0.5]: 0.5 for a success within 2 OT, OT / T up to 8 OT, 0.125 beyond, 0 for a
        failure; nan where OT is nan.
    """
    ot = optimal_time.to(torch.float64)
    clipped = torch.minimum(torch.maximum(time.to(torch.float64), 2 * ot), 8 * ot)
    score = torch.where(success, ot / clipped, torch.zeros_like(ot))
    return torch.where(torch.isnan(ot), ot, score)


def benchmark_metrics(
    per_episode: dict[str, torch.Tensor], optimal_time: torch.Tensor, oracle_length: torch.Tensor
) -> dict[str, torch.Tensor]:
    """The per-episode metrics against the oracle's record of each episode's layout (the benchmark's
    splits): ``barn_score`` (``barn_score``) and ``oracle_path_ratio`` = path length / the oracle's
    driven length. ``per_episode``: ``episode_metrics``' output for M episodes; ``optimal_time`` (s) and
    ``oracle_length`` (m): (M,), nan where a layout stores no record (both results are nan there)."""
    success = per_episode["outcome"] == int(Outcome.success)
    return {
        "barn_score": barn_score(success, per_episode["time"], optimal_time),
        "oracle_path_ratio": per_episode["path_length"].to(torch.float64) / oracle_length.to(torch.float64),
    }


# ----------------------------------------------------------------------------- summaries
def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion k / n.

    With z the two-sided normal quantile of ``confidence`` and p = k / n::

        centre = (p + z^2 / (2n)) / (1 + z^2 / n)
        half   = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / (4 n^2))

    Returns ``(centre - half, centre + half)`` clipped to [0, 1]; ``(nan, nan)`` when n = 0.
    """
    if trials < 0 or not 0 <= successes <= trials:
        raise ValueError(f"wilson_interval needs 0 <= successes <= trials, got {successes} of {trials}.")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}.")
    if trials == 0:
        return math.nan, math.nan
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    n, p = trials, successes / trials
    denominator = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z / denominator * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def mean_interval(values: torch.Tensor, confidence: float = 0.95) -> tuple[float, float]:
    """Normal-approximation interval for the mean of n values (M,) -> (low, high).

    With m the mean, s the sample standard deviation (n - 1 in the denominator) and z the
    two-sided normal quantile of ``confidence``: ``(m - z s / sqrt(n), m + z s / sqrt(n))``.
    ``(nan, nan)`` for fewer than two values. Below about 30 values it is narrower than the
    Student-t interval it approximates (z = 1.96 against t = 2.36 at n = 8).
    """
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}.")
    n = int(values.numel())
    if n < 2:
        return math.nan, math.nan
    x = values.to(torch.float64)
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    mean, half = float(x.mean()), z * float(x.std(unbiased=True)) / math.sqrt(n)
    return mean - half, mean + half


def _mean(x: torch.Tensor) -> float:
    return float(x.to(torch.float64).mean()) if x.numel() else math.nan


def _min(x: torch.Tensor) -> float:
    return float(x.min()) if x.numel() else math.nan


def _max(x: torch.Tensor) -> float:
    return float(x.max()) if x.numel() else math.nan


def summarize(per_episode: dict[str, torch.Tensor], confidence: float = 0.95) -> dict[str, float | int]:
    """Aggregate ``episode_metrics`` over the M episodes into one flat mapping of numbers.

    Rates (``<name>_rate`` with ``_ci_low`` / ``_ci_high``, Wilson interval at ``confidence``)
    for every entry of ``RATE_OUTCOMES`` and for ``detected_episode`` / ``unsafe_episode`` (an
    episode with E_d resp. E_r = 1 at some step) and ``safe_success`` (a success with E_r = 0 at every
    step), with ``safe_share_of_successes`` = safe successes / successes. Means over all episodes: return (with min,
    max and the population standard deviation), length, energy, the E_d / E_r step fractions.
    ``min_clearance_mean`` / ``_min`` over
    episodes with at least one obstacle. ``path_ratio_mean``, ``time_to_goal_mean`` (s) and
    ``unsafe_step_fraction_success_mean`` over successful episodes only (nan when there is none).
    Against the oracle (``benchmark_metrics``' keys in ``per_episode``; nan without them):
    ``barn_score_mean`` over all episodes, ``oracle_path_ratio_mean`` over the successes; the layouts'
    stored difficulty score (``difficulty`` in ``per_episode``) as ``difficulty_mean``.
    """
    outcome = per_episode["outcome"]
    n = int(outcome.numel())
    summary: dict[str, float | int] = {"episodes": n}

    def rate(name: str, hits: torch.Tensor) -> None:
        k = int(hits.sum())
        low, high = wilson_interval(k, n, confidence)
        summary[f"{name}_rate"] = k / n if n else math.nan
        summary[f"{name}_rate_ci_low"] = low
        summary[f"{name}_rate_ci_high"] = high
        summary[f"{name}_count"] = k

    for name, codes in RATE_OUTCOMES.items():
        hits = torch.zeros_like(outcome, dtype=torch.bool)
        for code in codes:
            hits |= outcome == int(code)
        rate(name, hits)
    rate("detected_episode", per_episode["ever_detected"])
    rate("unsafe_episode", per_episode["ever_unsafe"])
    # The paper's "safe" (Sec. 4.1): the target reached without a step inside any unsafe area.
    success = outcome == int(Outcome.success)
    rate("safe_success", success & ~per_episode["ever_unsafe"])
    summary["safe_share_of_successes"] = (
        summary["safe_success_count"] / summary["success_count"] if summary["success_count"] else math.nan
    )

    returns = per_episode["return"]
    summary["return_mean"] = _mean(returns)
    summary["return_min"] = _min(returns)
    summary["return_max"] = _max(returns)
    summary["return_std"] = float(returns.to(torch.float64).std(unbiased=False)) if returns.numel() else math.nan
    summary["length_mean"] = _mean(per_episode["length"])
    summary["unsafe_step_fraction_mean"] = _mean(per_episode["unsafe_step_fraction"])
    summary["detected_step_fraction_mean"] = _mean(per_episode["detected_step_fraction"])
    clearance = per_episode["min_clearance"]
    clearance = clearance[torch.isfinite(clearance)]  # +inf: a layout without obstacles
    summary["min_clearance_mean"] = _mean(clearance)
    summary["min_clearance_min"] = _min(clearance)
    summary["energy_mean"] = _mean(per_episode["energy"])
    summary["path_ratio_mean"] = _mean(per_episode["path_ratio"][success])
    summary["path_ratio_max"] = _max(per_episode["path_ratio"][success])
    summary["time_to_goal_mean"] = _mean(per_episode["time"][success])
    summary["time_to_goal_max"] = _max(per_episode["time"][success])
    summary["unsafe_step_fraction_success_mean"] = _mean(per_episode["unsafe_step_fraction"][success])
    nothing = torch.full_like(outcome, math.nan, dtype=torch.float64)  # without the oracle's records
    summary["barn_score_mean"] = _mean(per_episode.get("barn_score", nothing))
    summary["oracle_path_ratio_mean"] = _mean(per_episode.get("oracle_path_ratio", nothing)[success])
    summary["difficulty_mean"] = _mean(per_episode.get("difficulty", nothing))  # the layouts' stored score
    return summary
