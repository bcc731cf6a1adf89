"""The oracle check of layouts: plan, drive and accept, and the record a split keeps.

A layout passes when the follower, on a path planned at clearance rho_c + margin + buffer for one
of the ``buffers`` (tried in order), reaches the target disc at no less than rho_c + margin from
every obstacle surface and within the benchmark's step limit ceil(step_limit_factor * OT /
control period), OT = driven path length / v_max. Layouts are planned one by one (numpy) and
driven together (one batch per buffer).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.layout import Layout, check_layout
from etsac.sim.planning.config import OracleConfig, step_limit
from etsac.sim.planning.follower import FollowResult, follow_paths
from etsac.sim.planning.metrics import difficulty_metrics
from etsac.sim.planning.planner import PlannedPath, plan_path
from etsac.sim.planning.record import OracleRecord

NO_PATH = "no path at the required clearance"


@dataclass
class OracleCheck:
    """The verdict on one layout: ``passed``, a one-line ``reason`` when not, the ``record`` when it
    passed, and the last plan and drive tried (``None`` if no path was found)."""

    passed: bool
    reason: str
    record: OracleRecord | None
    plan: PlannedPath | None
    follow: FollowResult | None


def _verdict(follow: FollowResult, limit: int, required: float) -> str:
    if follow.outcome == "too close":
        return f"the follower came within {follow.min_clearance:.2f} m of an obstacle (needs {required:.2f} m)"
    if follow.outcome == "left the area":
        return "the follower left the mission area"
    if not follow.reached:
        return f"the follower did not reach the target within its budget of {follow.steps} steps"
    if follow.steps > limit:
        return f"the follower took {follow.steps} steps, over the step limit of {limit}"
    return ""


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
    last: dict[int, tuple[str, PlannedPath | None, FollowResult | None]] = {}
    pending = list(range(len(layouts)))
    for buffer in oracle.buffers:
        plans = {i: plan_path(layouts[i], cfg, oracle, buffer) for i in pending}
        for i, plan in plans.items():
            if plan is None and i not in last:
                last[i] = (NO_PATH, None, None)
        planned = [i for i in pending if plans[i] is not None]
        if not planned:
            continue
        budgets = [2 * math.ceil(oracle.step_limit_factor * plans[i].length / (v_max * period)) + 20 for i in planned]
        follows = follow_paths(
            cfg, [layouts[i] for i in planned], [plans[i].waypoints for i in planned], budgets, oracle
        )
        for i, follow in zip(planned, follows):
            limit = step_limit(follow.driven_length, v_max, period, oracle.step_limit_factor)
            reason = _verdict(follow, limit, required)
            if reason:
                last[i] = (reason, plans[i], follow)
                continue
            record = _record(layouts[i], cfg, oracle, plans[i], follow, limit, buffer, required)
            checks[i] = OracleCheck(True, "", record, plans[i], follow)
        pending = [i for i in pending if checks[i] is None]
        if not pending:
            break
    for i in pending:
        reason, plan, follow = last[i]
        checks[i] = OracleCheck(False, reason, None, plan, follow)
    return checks


def _record(layout, cfg, oracle, plan, follow, limit, buffer, required) -> OracleRecord:
    centres = np.array([o.center for o in layout.obstacles], dtype=np.float64).reshape(-1, layout.dim)
    radii = np.array([o.radius for o in layout.obstacles], dtype=np.float64)
    track = (follow.positions, follow.obstacle_centres) if follow.obstacle_centres is not None else None
    metrics = difficulty_metrics(
        plan.waypoints, centres, radii, cfg.area_max, cfg.sensing.rho_max, required, track=track
    )
    return OracleRecord(
        waypoints=plan.waypoints.tolist(),
        planned_length=plan.length,
        driven_length=follow.driven_length,
        optimal_time=follow.driven_length / cfg.vehicle.v_max,
        step_limit=limit,
        oracle_steps=follow.steps,
        min_clearance=follow.min_clearance,
        buffer=buffer,
        metrics=metrics,
    )
