"""Run a policy on a batch of vehicles, each through exactly its first episode, and record it.

A *policy* here is any callable from states (N, state_dim) to normalised actions (N, action_dim)
in [-1, 1] on the environment's device: ``etsac.load_policy(...)``, ``RandomPolicy``,
``APFPolicy``; one that ``needs`` readings beside the state (the sonar's beams), keeps memory
within an episode (``reset``) or reads what explicit layouts store (``first_layouts``) follows
``etsac.evaluation.policy_protocol``. The rollout only steps and records; the metrics live in
``etsac.evaluation.metrics``.

Evaluation seeds: vehicle i of an evaluation batch draws its random layout from the simulator's
stream of seed ``EVAL_SEED_OFFSET + seed + i``, episode 0. Training uses seeds below 2**32, whose
streams differ from these (``etsac.sim.rng.stream_keys`` mixes the high 32 bits of the seed).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import torch

from etsac.evaluation.episodes import Episodes
from etsac.evaluation.policy_protocol import act, policy_needs, prepare, start_episodes, tell_layouts
from etsac.sim import AUVEnv, Layout, make_env
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.task.obstacle_motion import move_obstacles

EVAL_SEED_OFFSET = 1 << 32
"""Evaluation vehicle i uses simulator seed EVAL_SEED_OFFSET + seed + i (distinct from training)."""

PolicyFn = Callable[[torch.Tensor], torch.Tensor]
"""What a rollout calls: states (N, S) -> normalised actions (N, A) in [-1, 1] (``etsac.policy.Policy`` is one)."""


def evaluation_env(
    scenario: ScenarioConfig, num_episodes: int, seed: int = 0, device="cpu", dtype=torch.float32
) -> AUVEnv:
    """An environment of ``num_episodes`` vehicles on the evaluation seed stream."""
    return make_env(scenario, num_envs=num_episodes, device=device, seed=EVAL_SEED_OFFSET + seed, dtype=dtype)


def pose_from_state(state: torch.Tensor, names: Sequence[str], area_max: Sequence[float]) -> torch.Tensor:
    """Recover poses from states, Eq. (14)-(15) inverted: (M, S) -> (M, 3) or (M, 5).

    Used for vehicles that finished in a step: ``env.eta`` already holds their next episode's
    start, while ``info["final_state"]`` still holds the pose they ended in.
    """
    column = {name: i for i, name in enumerate(names)}
    axes = ("x", "y", "z")[: len(area_max)]
    position = [state[:, column[a]] * m for a, m in zip(axes, area_max)]
    psi = torch.atan2(state[:, column["sin_psi"]], state[:, column["cos_psi"]])
    if len(area_max) == 3:
        theta = torch.atan2(state[:, column["sin_theta"]], state[:, column["cos_theta"]])
        return torch.stack(position + [theta, psi], dim=-1)
    return torch.stack(position + [psi], dim=-1)


@torch.no_grad()
def rollout(
    env: AUVEnv,
    policy: PolicyFn,
    layouts: Sequence[Layout] | None = None,
    record_obstacles: bool = False,
    names: Sequence[str] | None = None,
) -> Episodes:
    """Reset every vehicle of ``env`` once and step until each has finished that first episode.

    Args:
        env: an un-reset or reset environment of N vehicles (``evaluation_env``).
        policy: states (N, S) -> actions (N, A) in [-1, 1] (with the optional ``needs`` and ``reset``
            of ``etsac.evaluation.policy_protocol``).
        layouts: ``None`` for the random layouts of the env's seed stream, or one layout per
            vehicle (or one for all), passed to ``env.reset(layouts=...)``.
        record_obstacles: also keep the obstacle centres at every step (for trajectory figures).
        names: a label per vehicle; default the layout names or "random-<i>".

    Returns:
        ``Episodes`` of the N first episodes. Vehicles that finish early keep being stepped (the
        batch moves together) but what they do afterwards is not recorded.
    """
    cfg = env.cfg
    n = env.num_envs
    needs = policy_needs(policy)
    prepare(env, needs)
    state = env.reset(layouts=layouts)
    if layouts is not None:  # one per vehicle (a single layout stands for all, as in env.reset)
        tell_layouts(policy, list(layouts) * n if len(layouts) == 1 else layouts)
    start_episodes(policy, torch.ones(n, dtype=torch.bool, device=env.device))
    scene = env.scene
    area = torch.tensor(cfg.area_max, dtype=env.dtype, device=env.device)
    dt = cfg.integration.control_period
    target_center, target_radius = scene.target_center.clone(), scene.target_radius.clone()
    obstacle_static = (
        scene.obstacle_radius.clone(),
        scene.obstacle_active.clone(),
        scene.obstacle_moving.clone(),
        scene.obstacle_velocity.clone(),
    )
    poses, obstacles = [env.eta.clone()], [scene.obstacle_center.clone()] if record_obstacles else None
    actions, rewards, e_d, e_r, clearance, valid = [], [], [], [], [], []
    running = torch.ones(n, dtype=torch.bool, device=env.device)
    length = torch.zeros(n, dtype=torch.int64, device=env.device)
    outcome = torch.zeros(n, dtype=torch.int64, device=env.device)
    for _ in range(cfg.max_steps):  # every episode ends by the step limit at the latest
        action = act(policy, env, state, needs)
        if record_obstacles:
            before = (scene.obstacle_center.clone(), scene.obstacle_velocity.clone(), scene.obstacle_radius.clone())
        state, reward, terminated, truncated, info = env.step(action)
        done = terminated | truncated
        if bool(done.any()):  # the auto-reset started new episodes there
            start_episodes(policy, done)
        pose = env.eta.clone()
        if bool(done.any()):  # env.eta of a finished vehicle is already its next start
            pose[done] = pose_from_state(info["final_state"][done], env.state_names, cfg.area_max)
        if record_obstacles:
            centre = scene.obstacle_center.clone()
            if bool(done.any()):  # the finished vehicles' obstacles were re-drawn: move the old ones
                moved, _ = move_obstacles(before[0][done], before[1][done], before[2][done], area, dt)
                centre[done] = moved
        # Pad finished episodes: repeat their last pose and obstacle positions.
        previous = poses[-1]
        poses.append(torch.where(running[:, None], pose, previous))
        if record_obstacles:
            obstacles.append(torch.where(running[:, None, None], centre, obstacles[-1]))
        actions.append(action.to(env.dtype))
        rewards.append(reward)
        e_d.append(info["E_d"])
        e_r.append(info["E_r"])
        clearance.append(info["clearance"])
        valid.append(running.clone())
        finishing = running & done
        length = torch.where(running, length + 1, length)
        outcome = torch.where(finishing, info["outcome"], outcome)
        running = running & ~done
        if not bool(running.any()):
            break
    if bool(running.any()):
        raise RuntimeError("rollout: some episodes did not end within max_steps; the step limit is broken.")
    if names is None:
        names = (
            [lay.name for lay in layouts]
            if layouts is not None and len(layouts) == n
            else [f"random-{i}" for i in range(n)]
        )
    radius, active, moving, velocity = obstacle_static
    return Episodes(
        dim=cfg.dim,
        pose=torch.stack(poses),
        action=torch.stack(actions),
        reward=torch.stack(rewards),
        e_d=torch.stack(e_d),
        e_r=torch.stack(e_r),
        clearance=torch.stack(clearance),
        valid=torch.stack(valid),
        length=length,
        outcome=outcome,
        target_center=target_center,
        target_radius=target_radius,
        obstacle_center=torch.stack(obstacles) if record_obstacles else None,
        obstacle_radius=radius,
        obstacle_active=active,
        obstacle_moving=moving,
        obstacle_velocity=velocity,
        names=list(names),
    )


def iter_episodes(
    scenario: ScenarioConfig,
    policy_factory: Callable[[AUVEnv], PolicyFn],
    num_episodes: int,
    seed: int = 0,
    layouts: Sequence[Layout] | None = None,
    vehicles_per_batch: int = 1000,
    device="cpu",
    record_obstacles: bool = False,
) -> Iterator[Episodes]:
    """``run_episodes``' batches one at a time, each rolled out when asked for: a caller that
    summarises each batch before the next holds the records of one batch only."""
    if num_episodes < 1:
        raise ValueError(f"the number of episodes must be at least 1, got {num_episodes}.")
    if vehicles_per_batch < 1:
        raise ValueError(f"vehicles_per_batch must be at least 1, got {vehicles_per_batch}.")
    for first in range(0, num_episodes, vehicles_per_batch):
        count = min(vehicles_per_batch, num_episodes - first)
        env = evaluation_env(scenario, count, seed=seed + first, device=device)
        batch_layouts = None
        if layouts is not None:
            batch_layouts = [layouts[(first + j) % len(layouts)] for j in range(count)]
        names = None if layouts is not None else [f"random-{seed + first + j}" for j in range(count)]
        yield rollout(env, policy_factory(env), batch_layouts, record_obstacles, names)


def run_episodes(
    scenario: ScenarioConfig,
    policy_factory: Callable[[AUVEnv], PolicyFn],
    num_episodes: int,
    seed: int = 0,
    layouts: Sequence[Layout] | None = None,
    vehicles_per_batch: int = 1000,
    device="cpu",
    record_obstacles: bool = False,
) -> list[Episodes]:
    """``num_episodes`` first episodes, in batches of at most ``vehicles_per_batch`` vehicles.

    With ``layouts`` the episodes cycle through the layouts (episode j uses layout j mod L);
    otherwise episode j is the first random episode of evaluation seed ``seed + j``, whatever the
    batching. ``policy_factory(env)`` builds the policy for each batch's environment.
    """
    return list(
        iter_episodes(
            scenario, policy_factory, num_episodes, seed, layouts, vehicles_per_batch, device, record_obstacles
        )
    )
