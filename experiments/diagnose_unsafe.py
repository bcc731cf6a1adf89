"""Why does a trained policy's success enter an unsafe area? How, how deep, and could it have not?

Runs a run directory's deterministic policy on the N held-out random episodes of
``python -m etsac.evaluate`` (the same evaluation seed stream, first episode of each vehicle) and,
for every successful episode with a step inside an unsafe area (Eq. (26): an obstacle surface
within rho_c + rho_s), looks at its first entry:

* ``detected before``: the steps in a row just before the entry in which an obstacle was detected
  (E_d = 1, Eq. (16)): 0 means the entry came with the first sight, >= 2 that the policy had
  seen the obstacle for a second (at 0.5 s) and went on;
* ``entered obstacle in the state before``: the same count for the obstacle whose unsafe area is
  entered: the steps in a row just before the entry in which it was the nearest obstacle and
  detected, i.e. the one the paper's state describes (only the nearest is in it). Fewer steps than
  ``detected before`` mean the policy had been looking at another obstacle;
* ``speed``: the vehicle's speed over ground over the entering step, m/s;
* ``depth``: the episode's smallest clearance (surface distance - rho_c), against rho_s: a shallow
  clip lies just below rho_s;
* ``near target``: the entry happens within 6 m of the target's surface.

Two properties of the layouts bound what any policy can do (2D only):

* ``safe path``: a path from the start to the target disc that never enters an unsafe area exists
  (a point on a grid of ``--grid`` m; the vehicle's dynamics are ignored, so this is an upper
  bound; moving obstacles are taken at their start positions, so for dynamic scenes it is only
  indicative);
* ``target meets unsafe``: part of the target disc lies inside an unsafe area.

``--safe-distance`` judges the unsafe area by that rho_s (m) instead of the run's own
``sensing.rho_s``, as ``python -m etsac.evaluate safe_distance=`` does.

    pip install -e '.[stats]'     # scipy, for the safe-path test
    python experiments/diagnose_unsafe.py runs/paper2d/3 --which latest --episodes 1000

Prints the outcomes, then the summary of the unsafe successes.
"""

from __future__ import annotations

import argparse
import statistics

import torch

from etsac.evaluation.metrics import unsafe_steps
from etsac.evaluation.rollout import run_episodes
from etsac.policy import load_policy
from etsac.sim.terminal import Outcome


def sightings_before(detected: list[bool], nearest: list[int], first: int) -> tuple[int, int]:
    """Steps in a row just before step ``first`` (the entry) in which an obstacle was detected, and
    in which the entered obstacle (``nearest[first]``) was the nearest and detected, from one
    episode's per-step ``detected`` (E_d) and ``nearest`` obstacle slot."""
    k = 0
    while first - 1 - k >= 0 and detected[first - 1 - k]:
        k += 1
    j = 0
    while j < k and nearest[first - 1 - j] == nearest[first]:
        j += 1
    return k, j


def safe_path_exists(start, target, target_radius, centres, radii, active, unsafe_radius_extra, area, cell):
    """(M,) bool: a path of 4-neighbour grid cells from the start to the target disc outside every unsafe disc.

    Args: start (M, 2), target (M, 2), target_radius (M,), centres (M, K, 2), radii (M, K),
    active (M, K) bool, all m; ``unsafe_radius_extra`` = rho_c + rho_s (m, beyond an obstacle's
    surface); ``area`` (x_max, y_max) m; ``cell`` the grid spacing, m. A cell is free when its
    centre lies outside every unsafe disc; connected components from ``scipy.ndimage.label``.
    """
    try:
        from scipy import ndimage
    except ImportError:
        raise SystemExit("diagnose_unsafe.py needs scipy: pip install -e '.[stats]'") from None
    nx, ny = int(area[0] / cell), int(area[1] / cell)
    xs = (torch.arange(nx, dtype=torch.float32) + 0.5) * cell
    ys = (torch.arange(ny, dtype=torch.float32) + 0.5) * cell
    grid = torch.stack(torch.meshgrid(xs, ys, indexing="ij"), dim=-1)  # (nx, ny, 2)
    result = torch.zeros(start.shape[0], dtype=torch.bool)
    for m in range(start.shape[0]):
        free = torch.ones(nx, ny, dtype=torch.bool)
        for k in torch.nonzero(active[m]).flatten().tolist():
            free &= (grid - centres[m, k]).norm(dim=-1) > radii[m, k] + unsafe_radius_extra
        labels, _ = ndimage.label(free.numpy())
        labels = torch.from_numpy(labels)
        # The start lies on or just outside an unsafe boundary (layout.start_clearance): its 3x3 cells.
        i, j = int(start[m, 0] / cell), int(start[m, 1] / cell)
        around = labels[max(i - 1, 0) : i + 2, max(j - 1, 0) : j + 2]
        own = set(around[around > 0].tolist())
        goal = (grid - target[m]).norm(dim=-1) <= target_radius[m]
        result[m] = bool(own) and any(label in own for label in set(labels[goal].tolist()))
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a run directory written by etsac.train")
    parser.add_argument("--which", default="latest", choices=("best", "latest"))
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0, help="evaluation seed, as etsac.evaluate's seed=")
    parser.add_argument("--safe-distance", type=float, default=None, help="rho_s (m) of the unsafe area; default the run's")
    parser.add_argument("--grid", type=float, default=0.25, help="grid spacing (m) of the safe-path test")
    args = parser.parse_args()
    torch.set_num_threads(1)

    policy = load_policy(args.run, which=args.which)
    cfg = policy.scenario
    rho_c = cfg.sensing.rho_c
    rho_s = cfg.sensing.rho_s if args.safe_distance is None else args.safe_distance
    batches = run_episodes(cfg, lambda env: policy, args.episodes, args.seed, record_obstacles=True)
    outcomes = torch.cat([b.outcome for b in batches])
    print(f"{args.run} ({args.which}.pt), {cfg.name}, {args.episodes} held-out episodes, unsafe: clearance - rho_c <= {rho_s:g} m")
    print("outcomes: " + ", ".join(f"{o.name} {int((outcomes == int(o)).sum())}" for o in Outcome if o != Outcome.running))

    detected_before, entered_seen, speeds, depths, steps_inside, near_target = [], [], [], [], [], []
    successes = unsafe_successes = 0
    feasible, target_meets, unsafe_flags, success_flags = [], [], [], []
    for ep in batches:
        unsafe = unsafe_steps(ep.clearance, rho_c, rho_s).bool() & ep.valid  # (T, M)
        detected = (ep.e_d > 0) & ep.valid
        success = ep.outcome == int(Outcome.success)
        ever = unsafe.any(dim=0)
        successes += int(success.sum())
        unsafe_successes += int((success & ever).sum())
        position = ep.position
        # The nearest obstacle after every step t (surface distance, the true geometry), (T, M): the
        # one whose terms the paper's state carries when it is detected.
        surface = (position[1:, :, None, :] - ep.obstacle_center[1:]).norm(dim=-1) - ep.obstacle_radius
        nearest = surface.masked_fill(~ep.obstacle_active, float("inf")).argmin(dim=-1)
        for m in torch.nonzero(success & ever).flatten().tolist():
            first = int(torch.nonzero(unsafe[:, m])[0])
            k, j = sightings_before(detected[:, m].tolist(), nearest[:, m].tolist(), first)
            detected_before.append(k)
            entered_seen.append(j)
            step = position[first + 1, m] - position[first, m]
            speeds.append(float(step.norm()) / cfg.integration.control_period)
            depths.append(float(ep.clearance[: int(ep.length[m]), m].min()) - rho_c)
            steps_inside.append(int(unsafe[:, m].sum()))
            gap = float((position[first + 1, m] - ep.target_center[m]).norm() - ep.target_radius[m])
            near_target.append(gap < 6.0)
        if cfg.dim == 2:
            centres = ep.obstacle_center[0]
            feasible.append(safe_path_exists(position[0], ep.target_center, ep.target_radius, centres, ep.obstacle_radius,
                                             ep.obstacle_active, rho_c + rho_s, cfg.area_max, args.grid))  # fmt: skip
            gap = (ep.target_center[:, None] - centres).norm(dim=-1) - ep.obstacle_radius - ep.target_radius[:, None]
            target_meets.append(((gap <= rho_c + rho_s) & ep.obstacle_active).any(dim=1))
            unsafe_flags.append(ever)
            success_flags.append(success)

    n = len(detected_before)
    print(f"successes {successes}, of which entered an unsafe area {unsafe_successes} "
          f"(safe share of successes {1 - unsafe_successes / max(successes, 1):.1%})")  # fmt: skip
    if n:
        share = lambda cond: sum(cond) / n  # noqa: E731
        print(f"first entry: detected before 0 steps {share(k == 0 for k in detected_before):.1%}, "
              f"1 step {share(k == 1 for k in detected_before):.1%}, 2 steps {share(k == 2 for k in detected_before):.1%}, "
              f">= 3 steps {share(k >= 3 for k in detected_before):.1%} (median {statistics.median(detected_before):g})")  # fmt: skip
        print(f"first entry: the entered obstacle in the state before 0 steps {share(k == 0 for k in entered_seen):.1%}, "
              f"1 step {share(k == 1 for k in entered_seen):.1%}, 2 steps {share(k == 2 for k in entered_seen):.1%}, "
              f">= 3 steps {share(k >= 3 for k in entered_seen):.1%} (median {statistics.median(entered_seen):g}); "
              f"fewer steps than any obstacle was detected {share(j < k for j, k in zip(entered_seen, detected_before)):.1%}")  # fmt: skip
        q = statistics.quantiles(speeds, n=10)
        print(f"speed over the entering step: median {statistics.median(speeds):.2f} m/s (10%-90%: {q[0]:.2f}-{q[-1]:.2f})")
        q = statistics.quantiles(depths, n=10)
        print(f"smallest clearance - rho_c: median {statistics.median(depths):.2f} m (10%-90%: {q[0]:.2f}-{q[-1]:.2f}; "
              f"unsafe below {rho_s:g}), within 1 m of the boundary {share(d > rho_s - 1 for d in depths):.1%}")  # fmt: skip
        print(f"unsafe steps per unsafe success: median {statistics.median(steps_inside):g}, mean {statistics.mean(steps_inside):.2f}; "
              f"first entry within 6 m of the target {share(near_target):.1%}")  # fmt: skip
    if feasible:
        feasible, target_meets = torch.cat(feasible), torch.cat(target_meets)
        unsafe_flags, success_flags = torch.cat(unsafe_flags), torch.cat(success_flags)
        print(f"layouts with a safe path (point vehicle, {args.grid:g} m grid): {float(feasible.float().mean()):.1%}; "
              f"target disc meets an unsafe area: {float(target_meets.float().mean()):.1%}")  # fmt: skip
        for label, sel in (("target disc clear", ~target_meets), ("target disc meets", target_meets)):
            s = success_flags & sel
            if int(s.sum()):
                print(f"  safe share of successes, {label}: {1 - float(unsafe_flags[s].float().mean()):.1%} of {int(s.sum())}")


if __name__ == "__main__":
    main()
