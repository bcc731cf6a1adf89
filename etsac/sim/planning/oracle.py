"""The oracle check of layouts: plan, drive and accept, and the record a split keeps.

A layout passes when the follower, on a path planned at clearance rho_c + margin + buffer for one
of the ``buffers`` (tried in order), reaches the target disc at no less than rho_c + margin from
every obstacle surface and within the benchmark's step limit ceil(step_limit_factor * OT /
control period), OT = driven path length / v_max. Layouts are planned one by one (numpy) and
driven together (one batch per buffer).

Moving obstacles are first left to the follower's speed choice (it slows or waits). A layout with
movers that still fails at every buffer is planned again around the regions its movers sweep while
the vehicle would drive the static plan at ``cruise_speed`` (``etsac.sim.planning.sweeps``), buffer
by buffer: a mover coming head-on along the path is then passed at the side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.layout import Layout, check_layout
from etsac.sim.planning.config import OracleConfig, step_limit
from etsac.sim.planning.follower import LEFT_AREA, TOO_CLOSE, FollowResult, follow_paths
from etsac.sim.planning.metrics import DifficultyMetrics, difficulty_metrics
from etsac.sim.planning.planner import PlannedPath, plan_path
from etsac.sim.planning.record import OracleRecord
from etsac.sim.planning.sweeps import swept_layout
from etsac.sim.planning.trap import trap_depth

NO_PATH, BUDGET, OVER_LIMIT = "no path", "budget", "step limit"  # besides the follower's TOO_CLOSE, LEFT_AREA
NO_PATH_REASON = (
    "no path at the required clearance: the start or the target centre lies within it of an obstacle or a wall, "
    "or no passage is wide enough"
)


@dataclass
class OracleCheck:
    """The verdict on one layout: ``passed``; when not, ``failure`` (one of ``NO_PATH``, ``TOO_CLOSE``,
    ``LEFT_AREA``, ``BUDGET``, ``OVER_LIMIT``) and a one-line ``reason``; the ``record`` when it passed;
    and the last plan and drive tried (``None`` if no path was found)."""

    passed: bool
    failure: str
    reason: str
    record: OracleRecord | None
    plan: PlannedPath | None
    follow: FollowResult | None


def _verdict(follow: FollowResult, limit: int, required: float) -> tuple[str, str]:
    """(failure code, reason) of a drive, or ("", "") when it passes."""
    if follow.outcome == TOO_CLOSE:
        return (
            TOO_CLOSE,
            f"the follower came within {follow.min_clearance:.2f} m of an obstacle (needs {required:.2f} m)",
        )
    if follow.outcome == LEFT_AREA:
        return LEFT_AREA, "the follower left the mission area"
    if not follow.reached:
        return BUDGET, f"the follower did not reach the target within its budget of {follow.steps} steps"
    if follow.steps > limit:
        return OVER_LIMIT, f"the follower took {follow.steps} steps, over the step limit of {limit}"
    return "", ""


def oracle_check(layouts: list[Layout], cfg: ScenarioConfig, oracle: OracleConfig | None = None) -> list[OracleCheck]:
    """Plan, drive and judge every layout (module docstring); one ``OracleCheck`` per layout.

    cfg: the scenario the layouts are for (area, rho_c, rho_max, vehicle, control period). Raises
    ``LayoutError`` (before any work) for a layout the scenario cannot run.
    """
    oracle = (oracle or OracleConfig()).validate()
    for lay in layouts:
        check_layout(lay, cfg.dim, cfg.area_max, cfg.sensing.rho_c, max(1, len(lay.obstacles)))
    required = cfg.sensing.rho_c + oracle.margin
    v_max, period = cfg.vehicle.v_max, cfg.integration.control_period
    checks: list[OracleCheck | None] = [None] * len(layouts)
    last: dict[int, tuple[str, str, PlannedPath | None, FollowResult | None]] = {}
    with_movers = {i for i, lay in enumerate(layouts) if any(o.moving for o in lay.obstacles)}
    # First around the static obstacles (movers met by the speed choice), then, for layouts with
    # movers still failing, around the movers' sweeps as well.
    attempts = [(False, b) for b in oracle.buffers] + [(True, b) for b in oracle.buffers]
    sweep_time: dict[int, float] = {}
    for swept, buffer in attempts:
        pending = [i for i in range(len(layouts)) if checks[i] is None and (not swept or i in with_movers)]
        if not pending:
            continue
        plans = {}
        for i in pending:
            planning = layouts[i]
            if swept:
                if i not in sweep_time:  # the time to drive the static plan (or the straight line)
                    static_plan = plan_path(planning, cfg, oracle, 0.0)
                    straight = math.dist(planning.start_position, planning.target_center)
                    sweep_time[i] = (static_plan.length if static_plan else straight) / oracle.cruise_speed
                planning = swept_layout(planning, cfg.area_max, sweep_time[i], required + buffer)
            plans[i] = plan_path(planning, cfg, oracle, buffer)
            if plans[i] is None and i not in last:
                last[i] = (NO_PATH, NO_PATH_REASON, None, None)
        planned = [i for i in pending if plans[i] is not None]
        if not planned:
            continue
        budgets = [2 * math.ceil(oracle.step_limit_factor * plans[i].length / (v_max * period)) + 20 for i in planned]
        follows = follow_paths(
            cfg, [layouts[i] for i in planned], [plans[i].waypoints for i in planned], budgets, oracle
        )
        for i, follow in zip(planned, follows):
            limit = step_limit(follow.driven_length, v_max, period, oracle.step_limit_factor)
            failure, reason = _verdict(follow, limit, required)
            if failure:
                last[i] = (failure, reason, plans[i], follow)
                continue
            record = _record(layouts[i], cfg, oracle, plans[i], follow, limit, buffer, required, swept)
            checks[i] = OracleCheck(True, "", "", record, plans[i], follow)
    for i, check in enumerate(checks):
        if check is None:
            failure, reason, plan, follow = last[i]
            checks[i] = OracleCheck(False, failure, reason, None, plan, follow)
    return checks


def layout_metrics(
    layout: Layout, cfg: ScenarioConfig, waypoints: np.ndarray, follow: FollowResult, clearance: float
) -> DifficultyMetrics:
    """The difficulty metrics of ``layout`` along the planned ``waypoints`` (W, d) m, its movers seen
    where ``follow`` (the drive of that plan) met them, and its trap depth at ``clearance`` (m)."""
    centres = np.array([o.center for o in layout.obstacles], dtype=np.float64).reshape(-1, layout.dim)
    radii = np.array([o.radius for o in layout.obstacles], dtype=np.float64)
    track = (follow.positions, follow.obstacle_centres) if follow.obstacle_centres is not None else None
    depth = trap_depth(layout, cfg.area_max, clearance)
    return difficulty_metrics(
        waypoints, centres, radii, cfg.area_max, cfg.sensing.rho_max, clearance, track=track, trap_depth=depth
    )


def _record(layout, cfg, oracle, plan, follow, limit, buffer, required, swept) -> OracleRecord:
    metrics = layout_metrics(layout, cfg, plan.waypoints, follow, required)
    return OracleRecord(
        waypoints=plan.waypoints.tolist(),
        planned_length=plan.length,
        driven_length=follow.driven_length,
        optimal_time=follow.driven_length / cfg.vehicle.v_max,
        step_limit=limit,
        oracle_steps=follow.steps,
        min_clearance=follow.min_clearance,
        buffer=buffer,
        swept=swept,
        metrics=metrics,
    )
