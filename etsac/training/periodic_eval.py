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

from etsac.evaluation.episodes import Episodes
from etsac.evaluation.metrics import episode_metrics, summarize
from etsac.evaluation.rollout import PolicyFn, run_episodes
from etsac.sim.config import ScenarioConfig

# The columns of a run's eval.csv, one row per evaluation (docs/logging.md); read by etsac.plot and
# etsac.evaluate sweep=, written by the training app and by experiments/compare_sb3.py.
EVAL_COLUMNS = (
    "step", "env_steps", "wall_time", "return_mean", "return_min", "return_max", "success_rate",
    "collision_rate", "out_of_area_rate", "timeout_rate", "learning_started",
)  # fmt: skip

# What TensorBoard's eval/ and a checkpoint's "metrics" hold, eval.csv's returns and rates among them.
IN_TRAINING_METRICS = (
    "return_mean", "return_min", "return_max", "return_std", "success_rate", "collision_rate",
    "collision_static_rate", "collision_moving_rate", "out_of_area_rate", "timeout_rate",
)  # fmt: skip


def periodic_evaluation(policy: PolicyFn, scenario: ScenarioConfig, num_episodes: int, seed: int, device="cpu",
                    record_obstacles: bool = False) -> tuple[dict[str, float], Episodes]:  # fmt: skip
    """E = ``num_episodes`` deterministic episodes as one batch; (summary, their record).

    Args:
        policy: states (E, S) -> actions (E, A) in [-1, 1], e.g. ``lambda s: agent.act(s, deterministic=True)``.
        scenario: the training scenario. seed: the evaluation seed (see the module docstring).
        record_obstacles: keep the obstacle centres at every step (for a trajectory figure).
    """
    (episodes,) = run_episodes(scenario, lambda env: policy, num_episodes, seed=seed, vehicles_per_batch=num_episodes,
                               device=device, record_obstacles=record_obstacles)  # fmt: skip
    metrics = summarize(episode_metrics(episodes, scenario.sensing.rho_c, scenario.integration.control_period))
    summary = {key: float(metrics[key]) for key in IN_TRAINING_METRICS}
    summary["episode_length"] = float(metrics["length_mean"])
    summary["safe_success_rate"] = float(metrics["safe_success_rate"])  # reached the target, E_r = 0 throughout
    return summary, episodes
