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
* ``moving``: in dynamic scenes, the share of first entries into a moving obstacle's unsafe area
  (the entered obstacle is the nearest one at the entry);
* ``speed``: the vehicle's speed over ground over the entering step, m/s;
* ``depth``: the episode's smallest clearance (surface distance - rho_c), against rho_s: a shallow
  clip lies just below rho_s;
* ``near target``: the entry happens within 6 m of the target's surface.

Three properties of the layouts bound what any policy can do (2D only):

* ``safe path``: a path from the start to the target disc that never enters an unsafe area exists
  (a point on a grid of ``--grid`` m; the vehicle's dynamics are ignored, so this is an upper
  bound; moving obstacles are taken at their start positions, so for dynamic scenes it is only
  indicative);
* ``target meets unsafe``: part of the target disc lies inside an unsafe area;
* ``detour``: the shortest path from the start to the target disc that stays outside every
  unsafe area, over the shortest one that only avoids collisions (outside rho_c), both on the
  grid (16 neighbours per cell: at most 2.75% longer than the straight line): 1 when safety costs no
  extra way, large when the only safe way goes round a group of obstacles. The outcomes are
  printed per band of it, which shows whether a policy's unsafe successes and timeouts are the
  layouts where being safe needs a detour.

``--safe-distance`` judges the unsafe area by that rho_s (m) instead of the run's own
``sensing.rho_s``, as ``python -m etsac.evaluate safe_distance=`` does.

    pip install -e '.[stats]'     # scipy, for the safe-path test
    python experiments/diagnose/unsafe.py runs/paper2d/3 --which latest --episodes 1000
    python experiments/diagnose/unsafe.py apf:static2d --episodes 1000 --detour   # APF with its default gains

Prints the outcomes, then the summary of the unsafe successes.
"""

from __future__ import annotations

import argparse
import statistics

import torch

from etsac.baselines.apf import APFPolicy
from etsac.evaluation.metrics import unsafe_steps
from etsac.evaluation.rollout import run_episodes
from etsac.policy import load_policy
from etsac.sim import scenario_config
from etsac.sim.task.terminal import Outcome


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


# Grid moves of ``shortest_paths``: 4 straight, 4 diagonal and 8 knight moves (half of each set;
# the graph is undirected). A knight move also needs the two cells it passes between free.
_MOVES = ((1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2))


def shortest_paths(start, target, target_radius, centres, radii, active, clearances, area, cell):
    """(M, len(clearances)) float: for each clearance c, the shortest grid path (m) from the start to
    the target disc through cells whose centre is farther than c from every obstacle's surface
    (``inf`` where none exists). Args as ``safe_path_exists``; ``clearances`` a tuple of m.

    The start cell is the free cell among the start's 3x3 nearest to it (the start lies on or just
    outside an unsafe boundary); moves are those of ``_MOVES``, weighted by their length.
    """
    try:
        import numpy as np
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import dijkstra
    except ImportError:
        raise SystemExit("diagnose_unsafe.py needs scipy: pip install -e '.[stats]'") from None
    nx, ny = int(area[0] / cell), int(area[1] / cell)
    xs = (np.arange(nx) + 0.5) * cell
    ys = (np.arange(ny) + 0.5) * cell
    gx, gy = np.meshgrid(xs, ys, indexing="ij")  # (nx, ny)
    index = np.arange(nx * ny).reshape(nx, ny)
    result = np.full((start.shape[0], len(clearances)), np.inf)
    for m in range(start.shape[0]):
        surface = np.full((nx, ny), np.inf)
        for k in torch.nonzero(active[m]).flatten().tolist():
            cx, cy = float(centres[m, k, 0]), float(centres[m, k, 1])
            surface = np.minimum(surface, np.hypot(gx - cx, gy - cy) - float(radii[m, k]))
        tx, ty = float(target[m, 0]), float(target[m, 1])
        goal = np.hypot(gx - tx, gy - ty) <= float(target_radius[m])
        sx, sy = float(start[m, 0]), float(start[m, 1])
        i0, j0 = int(sx / cell), int(sy / cell)
        for c, clearance in enumerate(clearances):
            free = surface > clearance
            rows, cols, weights = [], [], []
            for di, dj in _MOVES:
                lo_i, hi_i, lo_j, hi_j = max(0, -di), nx - max(0, di), max(0, -dj), ny - max(0, dj)

                def shifted(array, oi, oj):  # array[i + oi, j + oj] over the move's source cells (i, j)
                    return array[lo_i + oi : hi_i + oi, lo_j + oj : hi_j + oj]

                ok = shifted(free, 0, 0) & shifted(free, di, dj)
                if abs(di) == 2:  # a knight move: the two cells its line passes between
                    ok &= shifted(free, di // 2, 0) & shifted(free, di // 2, dj)
                elif abs(dj) == 2:
                    ok &= shifted(free, 0, dj // 2) & shifted(free, di, dj // 2)
                rows.append(shifted(index, 0, 0)[ok])
                cols.append(shifted(index, di, dj)[ok])
                weights.append(np.full(int(ok.sum()), cell * (di * di + dj * dj) ** 0.5))
            graph = coo_matrix(
                (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(nx * ny, nx * ny)
            ).tocsr()
            near = [
                (i, j)
                for i in range(max(i0 - 1, 0), min(i0 + 2, nx))
                for j in range(max(j0 - 1, 0), min(j0 + 2, ny))
                if free[i, j]
            ]
            if not near or not (goal & free).any():
                continue
            i, j = min(near, key=lambda ij: (xs[ij[0]] - sx) ** 2 + (ys[ij[1]] - sy) ** 2)
            distance = dijkstra(graph, directed=False, indices=int(index[i, j]))
            result[m, c] = float(distance[index[goal & free]].min())
    return torch.from_numpy(result)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a run directory written by etsac.train, or apf:<scenario> for APF's default gains")
    parser.add_argument("--which", default="latest", choices=("best", "latest"))
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0, help="evaluation seed, as etsac.evaluate's seed=")
    parser.add_argument(
        "--safe-distance", type=float, default=None, help="rho_s (m) of the unsafe area; default the run's"
    )
    parser.add_argument("--grid", type=float, default=0.25, help="grid spacing (m) of the safe-path test")
    parser.add_argument(
        "--detour",
        action="store_true",
        help="also the shortest safe and collision-free paths, and the outcomes per band of their ratio",
    )
    args = parser.parse_args()
    torch.set_num_threads(1)

    if args.run.startswith("apf:"):
        try:
            cfg = scenario_config(args.run.removeprefix("apf:"))
        except ValueError as err:
            parser.error(str(err))
        policy = APFPolicy(cfg)
    else:
        policy = load_policy(args.run, which=args.which)
        cfg = policy.scenario
    if args.detour and cfg.dim != 2:
        parser.error(f"--detour measures 2D layouts only; {cfg.name} is {cfg.dim}D.")
    rho_c = cfg.sensing.rho_c
    rho_s = cfg.sensing.rho_s if args.safe_distance is None else args.safe_distance
    batches = run_episodes(cfg, lambda env: policy, args.episodes, args.seed, record_obstacles=True)
    outcomes = torch.cat([b.outcome for b in batches])
    name = args.run if args.run.startswith("apf:") else f"{args.run} ({args.which}.pt)"
    print(f"{name}, {cfg.name}, {args.episodes} held-out episodes, unsafe: clearance - rho_c <= {rho_s:g} m")
    print(
        "outcomes: " + ", ".join(f"{o.name} {int((outcomes == int(o)).sum())}" for o in Outcome if o != Outcome.running)
    )

    detected_before, entered_seen, speeds, depths, steps_inside, near_target = [], [], [], [], [], []
    entered_moving = []  # the first entered unsafe area is a moving obstacle's
    successes = unsafe_successes = 0
    feasible, target_meets, unsafe_flags, success_flags, paths, outcome_codes = [], [], [], [], [], []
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
            entered_moving.append(bool(ep.obstacle_moving[m, nearest[first, m]]))
            step = position[first + 1, m] - position[first, m]
            speeds.append(float(step.norm()) / cfg.integration.control_period)
            depths.append(float(ep.clearance[: int(ep.length[m]), m].min()) - rho_c)
            steps_inside.append(int(unsafe[:, m].sum()))
            gap = float((position[first + 1, m] - ep.target_center[m]).norm() - ep.target_radius[m])
            near_target.append(gap < 6.0)
        if cfg.dim == 2:
            centres = ep.obstacle_center[0]
            feasible.append(
                safe_path_exists(
                    position[0],
                    ep.target_center,
                    ep.target_radius,
                    centres,
                    ep.obstacle_radius,
                    ep.obstacle_active,
                    rho_c + rho_s,
                    cfg.area_max,
                    args.grid,
                )
            )
            gap = (ep.target_center[:, None] - centres).norm(dim=-1) - ep.obstacle_radius - ep.target_radius[:, None]
            target_meets.append(((gap <= rho_c + rho_s) & ep.obstacle_active).any(dim=1))
            unsafe_flags.append(ever)
            success_flags.append(success)
            outcome_codes.append(ep.outcome)
            if args.detour:
                paths.append(
                    shortest_paths(
                        position[0],
                        ep.target_center,
                        ep.target_radius,
                        centres,
                        ep.obstacle_radius,
                        ep.obstacle_active,
                        (rho_c, rho_c + rho_s),
                        cfg.area_max,
                        args.grid,
                    )
                )

    n = len(detected_before)
    print(
        f"successes {successes}, of which entered an unsafe area {unsafe_successes} "
        f"(safe share of successes {1 - unsafe_successes / max(successes, 1):.1%})"
    )
    if n:
        share = lambda cond: sum(cond) / n  # noqa: E731
        print(
            f"first entry: detected before 0 steps {share(k == 0 for k in detected_before):.1%}, "
            f"1 step {share(k == 1 for k in detected_before):.1%}, 2 steps "
            f"{share(k == 2 for k in detected_before):.1%}, "
            f">= 3 steps {share(k >= 3 for k in detected_before):.1%} (median {statistics.median(detected_before):g})"
        )
        print(
            f"first entry: the entered obstacle in the state before 0 steps {share(k == 0 for k in entered_seen):.1%}, "
            f"1 step {share(k == 1 for k in entered_seen):.1%}, 2 steps {share(k == 2 for k in entered_seen):.1%}, "
            f">= 3 steps {share(k >= 3 for k in entered_seen):.1%} (median {statistics.median(entered_seen):g}); "
            f"fewer steps than any obstacle was detected "
            f"{share(j < k for j, k in zip(entered_seen, detected_before)):.1%}"
        )
        if bool(batches[0].obstacle_moving.any()):
            print(
                f"first entry: the entered obstacle moving {share(entered_moving):.1%}, static "
                f"{1 - share(entered_moving):.1%}"
            )
        q = statistics.quantiles(speeds, n=10)
        print(
            f"speed over the entering step: median {statistics.median(speeds):.2f} m/s (10%-90%: "
            f"{q[0]:.2f}-{q[-1]:.2f})"
        )
        q = statistics.quantiles(depths, n=10)
        print(
            f"smallest clearance - rho_c: median {statistics.median(depths):.2f} m (10%-90%: {q[0]:.2f}-{q[-1]:.2f}; "
            f"unsafe below {rho_s:g}), within 1 m of the boundary {share(d > rho_s - 1 for d in depths):.1%}"
        )
        print(
            f"unsafe steps per unsafe success: median {statistics.median(steps_inside):g}, mean "
            f"{statistics.mean(steps_inside):.2f}; "
            f"first entry within 6 m of the target {share(near_target):.1%}"
        )
    if feasible:
        feasible, target_meets = torch.cat(feasible), torch.cat(target_meets)
        unsafe_flags, success_flags = torch.cat(unsafe_flags), torch.cat(success_flags)
        print(
            f"layouts with a safe path (point vehicle, {args.grid:g} m grid): {float(feasible.float().mean()):.1%}; "
            f"target disc meets an unsafe area: {float(target_meets.float().mean()):.1%}"
        )
        for label, sel in (("target disc clear", ~target_meets), ("target disc meets", target_meets)):
            s = success_flags & sel
            if int(s.sum()):
                print(
                    f"  safe share of successes, {label}: "
                    f"{1 - float(unsafe_flags[s].float().mean()):.1%} of {int(s.sum())}"
                )
    if paths:
        print_detour_bands(torch.cat(paths), torch.cat(outcome_codes), unsafe_flags)


DETOUR_BANDS = ((1.0, 1.02), (1.02, 1.05), (1.05, 1.1), (1.1, 1.2), (1.2, float("inf")))


def print_detour_bands(paths: torch.Tensor, outcome: torch.Tensor, unsafe: torch.Tensor) -> None:
    """The outcomes per band of the detour (shortest safe path / shortest collision-free path, from
    ``shortest_paths`` (M, 2)), with the layouts that have no safe path as a band of their own."""
    detour = paths[:, 1] / paths[:, 0]
    success = outcome == int(Outcome.success)
    timeout = outcome == int(Outcome.timeout)
    bands = [(f"[{lo:g}, {hi:g})", (detour >= lo) & (detour < hi)) for lo, hi in DETOUR_BANDS]
    bands.append(("no safe path", ~torch.isfinite(paths[:, 1]) & torch.isfinite(paths[:, 0])))
    print(
        f"detour = shortest safe path / shortest collision-free path (grid, point vehicle): median "
        f"{float(detour[torch.isfinite(detour)].median()):.3f}"
    )
    print("  detour band     layouts  safe success  unsafe success  timeout  other failure")
    for label, sel in bands:
        n = int(sel.sum())
        if not n:
            continue
        share = lambda flag: float((flag & sel).sum()) / n  # noqa: E731
        print(
            f"  {label:<14} {n:>8}  {share(success & ~unsafe):>12.1%}  {share(success & unsafe):>14.1%}  "
            f"{share(timeout):>7.1%}  {share(~success & ~timeout):>13.1%}"
        )


if __name__ == "__main__":
    main()
