"""How large an evaluation can be: its episodes' records must fit in the memory free now.

An evaluation keeps, for each episode, its metrics, its row of episodes.csv and that row's text
(about 1.6 KB measured with ``etsac.evaluation.report``; ``EPISODE_BYTES`` allows 2.5 times that),
and for each vehicle of the batch being stepped its per-step record (``Episodes``: pose, action,
reward, flags, clearance for every step up to ``max_steps``, kept twice while they are stacked).
``check_size`` refuses, before any episode runs, a count whose records would not fit, naming the
largest that does; the batches are summarised one by one, so only one batch of records is held.
"""

from __future__ import annotations

from etsac.command_line import UsageError
from etsac.memory import available_memory, gib
from etsac.sim.config.scenario import ScenarioConfig

EPISODE_BYTES = 4096  # kept per episode until the files are written (1.6 KB measured, x 2.5)
FLOAT_BYTES = 4


def vehicle_bytes(scenario: ScenarioConfig) -> int:
    """Bytes one vehicle of a rollout batch holds: its per-step record (twice: the step list and the
    stacked tensor) and its environment (state, obstacles)."""
    pose = 3 if scenario.dim == 2 else 5
    per_step = FLOAT_BYTES * (pose + scenario.action_dim + 4) + 1  # + reward, E_d, E_r, clearance; valid
    environment = FLOAT_BYTES * (8 * scenario.state_dim + scenario.obstacle_slots * (3 * scenario.dim + 4))
    return 2 * (scenario.max_steps + 1) * per_step + environment


def batch_problem(batch: int, episodes: int, scenario: ScenarioConfig, memory: int) -> str | None:
    """Why ``batch`` vehicles of ``scenario`` stepped together do not fit in half of ``memory`` bytes; or ``None``."""
    per_vehicle = vehicle_bytes(scenario)
    vehicles = min(batch, episodes)
    if vehicles * per_vehicle > memory // 2:
        return (
            f"batch={batch} is more than fits: {vehicles} vehicles of {scenario.name} stepped together hold "
            f"{gib(vehicles * per_vehicle)} of episode records; at most batch={max(1, memory // 2 // per_vehicle)} "
            f"fits in half the {gib(memory)} of memory available."
        )
    return None


def episodes_problem(episodes: int, memory: int, what: str = "episodes") -> str | None:
    """Why ``episodes`` episodes' records do not fit in ``memory`` bytes, naming the most that do; or ``None``."""
    if episodes * EPISODE_BYTES > memory:
        return (
            f"{what}={episodes} is more than fits: the evaluation keeps about {EPISODE_BYTES} bytes per "
            f"episode ({gib(episodes * EPISODE_BYTES)}); at most {what}={memory // EPISODE_BYTES} fits in "
            f"the {gib(memory)} of memory available."
        )
    return None


def check_size(
    episodes: int, batch: int | None = None, scenario: ScenarioConfig | None = None, what: str = "episodes"
) -> None:
    """Refuse (``UsageError``) ``episodes`` episodes, and ``batch`` vehicles of ``scenario`` at a time, that
    do not fit in the memory free now: the batch's records take up to half, the episodes' the rest."""
    memory = available_memory()
    problem = None
    if batch is not None and scenario is not None:
        problem = batch_problem(batch, episodes, scenario, memory)
        memory -= min(batch, episodes) * vehicle_bytes(scenario)
    problem = problem or episodes_problem(episodes, memory, what)
    if problem is not None:
        raise UsageError(problem)
