"""Why does a trained policy collide? For each collision: how long the obstacle was seen, and where.

Runs a run directory's deterministic policy on N fresh random layouts at once (one episode per
vehicle, the first episode of each) and, for every episode that ends in a collision, looks at the
obstacle that was hit (the obstacle of the collision's kind, static or moving, with the smallest
surface distance at the step before) over the steps before it:

* ``seen``: steps between its first detection (surface distance <= rho_max, Eq. (16)) and the
  collision; ``seen as nearest``: the last steps in a row in which it was the nearest obstacle
  (the one in the paper's state); with ``sensing.second_obstacle`` the second nearest is in the
  state too;
* ``rank``: its rank by surface distance at 10, 5 and 1 steps before the collision (1 = nearest);
* ``closing``: how fast its surface distance shrank over the last 5 steps, m/s.

    python experiments/diagnose/collisions.py runs/dynamic2d --which latest --episodes 1000

Prints the outcomes, one line per collision and a summary. Works in 2D and 3D.
"""

from __future__ import annotations

import argparse
import statistics
from collections import Counter

import torch

from etsac.policy import load_policy
from etsac.sim import make_env
from etsac.sim.task.terminal import Outcome

COLLISIONS = {int(Outcome.collision_static): False, int(Outcome.collision_moving): True}  # code -> moving?


def surface_distances(env) -> torch.Tensor:
    """(N, K) surface distance rho - phi_o of every obstacle slot from every vehicle, m (+inf in empty slots)."""
    scene = env.scene
    position = env.eta[:, : env.dim]
    surface = (scene.obstacle_center - position[:, None]).norm(dim=-1) - scene.obstacle_radius
    return torch.where(scene.obstacle_active, surface, torch.full_like(surface, float("inf")))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="a run directory written by etsac.train, or a checkpoint")
    parser.add_argument("--which", default="latest", choices=["latest", "best"])
    parser.add_argument("--episodes", type=int, default=1000, help="vehicles, one episode each")
    parser.add_argument("--seed", type=int, default=777_000_000, help="layout seed of vehicle 0")
    args = parser.parse_args()
    torch.set_num_threads(1)
    policy = load_policy(args.run, which=args.which)
    env = make_env(policy.scenario, args.episodes, seed=args.seed)
    period = env.cfg.integration.control_period
    rho_max = env.cfg.sensing.rho_max
    state = env.reset()
    running = torch.ones(args.episodes, dtype=torch.bool)
    outcome = torch.zeros(args.episodes, dtype=torch.int64)
    last_step = torch.zeros(args.episodes, dtype=torch.int64)
    surfaces, moving = [], []  # per step before it: (N, K) surface distances and moving flags
    for t in range(env.cfg.max_steps):
        surfaces.append(surface_distances(env))
        moving.append(env.scene.obstacle_moving.clone())
        with torch.no_grad():
            state, _, terminated, truncated, info = env.step(policy(state))
        finished = (terminated | truncated) & running
        outcome[finished] = info["outcome"][finished]
        last_step[finished] = t
        running &= ~finished
        if not running.any():
            break
    print(f"# {args.run} ({args.which}), {args.episodes} fresh layouts of {policy.scenario.name}")
    print(
        "outcomes:",
        ", ".join(f"{Outcome(code).name} {count}" for code, count in sorted(Counter(outcome.tolist()).items())),
    )
    rows = []
    for i in torch.isin(outcome, torch.tensor(list(COLLISIONS))).nonzero()[:, 0].tolist():
        end = int(last_step[i])
        kind_moving = COLLISIONS[int(outcome[i])]
        candidates = torch.where(moving[end][i] == kind_moving, surfaces[end][i], torch.tensor(float("inf")))
        k = int(candidates.argmin())
        history = torch.stack([surfaces[t][i] for t in range(end + 1)])  # (T, K)
        ranks = history.argsort(dim=1).argsort(dim=1)[:, k] + 1  # 1 = nearest
        detected = (history[:, k] <= rho_max).nonzero()[:, 0]
        seen = end - int(detected[0]) + 1 if detected.numel() else 0
        nearest_run = 0
        while nearest_run <= end and ranks[end - nearest_run] == 1:
            nearest_run += 1
        back = min(5, end)
        closing = float(history[end - back, k] - history[end, k]) / (back * period) if back else float("nan")
        rank_at = [int(ranks[end - b]) if end - b >= 0 else 0 for b in (10, 5, 1)]
        rows.append((int(outcome[i]), seen, nearest_run, rank_at, closing))
        print(
            f"episode {i}: {Outcome(int(outcome[i])).name} at step {end + 1}; seen {seen} steps, "
            f"as nearest the last {nearest_run}; rank 10/5/1 steps before {rank_at}; closing {closing:.2f} m/s"
        )
    for code, name in ((int(Outcome.collision_moving), "moving"), (int(Outcome.collision_static), "static")):
        group = [r for r in rows if r[0] == code]
        if not group:
            continue
        print(
            f"{name} collisions: {len(group)}; median seen {statistics.median(r[1] for r in group) * period:.1f} s, "
            f"median as nearest {statistics.median(r[2] for r in group) * period:.1f} s; "
            f"not the nearest 10 steps before: {sum(r[3][0] > 1 for r in group)}; "
            f"median closing speed {statistics.median(r[4] for r in group):.2f} m/s"
        )


if __name__ == "__main__":
    main()
