"""The in-training evaluation of Sec. 4, through the same rollout and metrics as ``etsac.evaluate``.

``periodic_evaluation`` runs E first episodes of a deterministic policy on evaluation seed ``seed``
(episode j: simulator seed 2**32 + seed + j, ``etsac.evaluation.rollout``) and returns the numbers
the training app logs: the keys of ``IN_TRAINING_METRICS`` from
``etsac.evaluation.metrics.summarize``, plus ``episode_length`` (its ``length_mean``) and
``safe_success_rate`` (the share that reached the target without a step in an unsafe area). The training
app passes ``seed = eval_seed_offset + training seed``, so every evaluation of a run faces the same
E layouts, and none of them is among the held-out episodes ``etsac.evaluate`` runs by default.
"""

from __future__ import annotations

from collections.abc import Sequence

from etsac.evaluation.episodes import Episodes
from etsac.evaluation.metrics import episode_metrics, summarize
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, PolicyFn, rollout, run_episodes
from etsac.sim import make_env
from etsac.sim.config.scenario import ScenarioConfig

# What TensorBoard's eval/ and a checkpoint's "metrics" hold, eval.csv's returns and rates among them.
IN_TRAINING_METRICS = (
    "return_mean",
    "return_min",
    "return_max",
    "return_std",
    "success_rate",
    "collision_rate",
    "collision_static_rate",
    "collision_moving_rate",
    "out_of_area_rate",
    "timeout_rate",
)


def periodic_evaluation(
    policy: PolicyFn,
    scenario: ScenarioConfig,
    num_episodes: int,
    seed: int,
    device="cpu",
    record_obstacles: bool = False,
) -> tuple[dict[str, float], Episodes]:
    """E = ``num_episodes`` deterministic episodes as one batch; (summary, their record).

    Args:
        policy: states (E, S) -> actions (E, A) in [-1, 1], e.g. ``lambda s: agent.act(s, deterministic=True)``.
        scenario: the training scenario. seed: the evaluation seed (see the module docstring).
        record_obstacles: keep the obstacle centres at every step (for a trajectory figure).
    """
    (episodes,) = run_episodes(
        scenario,
        lambda env: policy,
        num_episodes,
        seed=seed,
        vehicles_per_batch=num_episodes,
        device=device,
        record_obstacles=record_obstacles,
    )
    return evaluation_summary(episodes, scenario), episodes


def evaluation_summary(episodes: Episodes, scenario: ScenarioConfig) -> dict[str, float]:
    """The numbers the training app logs of an evaluation's ``episodes`` (see the module docstring)."""
    metrics = summarize(episode_metrics(episodes, scenario.sensing.rho_c, scenario.integration.control_period))
    summary = {key: float(metrics[key]) for key in IN_TRAINING_METRICS}
    summary["episode_length"] = float(metrics["length_mean"])
    summary["safe_success_rate"] = float(metrics["safe_success_rate"])  # reached the target, E_r = 0 throughout
    return summary


def periodic_evaluations(
    policy: PolicyFn,
    scenario: ScenarioConfig,
    num_episodes: int,
    seeds: Sequence[int],
    device="cpu",
    record_obstacles: bool = False,
) -> list[tuple[dict[str, float], Episodes]]:
    """``periodic_evaluation`` of S learners at once: learner k's E episodes on evaluation seed
    ``seeds[k]``, all S x E in one batch; (summary, episodes) per learner, each equal to what
    ``periodic_evaluation(policy_k, scenario, E, seeds[k])`` gives.

    Args:
        policy: states (S * E, S_dim) -> actions (S * E, A), rows k * E .. (k + 1) * E - 1 being
            learner k's vehicles.
    """
    count = len(seeds) * num_episodes
    vehicle_seeds = [EVAL_SEED_OFFSET + seed + j for seed in seeds for j in range(num_episodes)]
    env = make_env(scenario, count, device=device, seed=vehicle_seeds[0], seeds=vehicle_seeds)
    names = [f"random-{seed + j}" for seed in seeds for j in range(num_episodes)]
    everything = rollout(env, policy, record_obstacles=record_obstacles, names=names)
    out = []
    for k in range(len(seeds)):
        episodes = everything.select(list(range(k * num_episodes, (k + 1) * num_episodes)))
        out.append((evaluation_summary(episodes, scenario), episodes))
    return out
