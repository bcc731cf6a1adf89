"""The oracle: A* on the true map, a path follower on the vehicle model, and difficulty metrics.

Pure functions over ``etsac.sim.layouts.layout.Layout`` (docs/environment.md, "The oracle"):
``plan_path`` (occupancy grid, A*, string pulling); ``PursuitController`` (the control law, usable
as a policy) and ``follow_paths`` (it driving Eq. (1)-(3), batched over vehicles); ``oracle_check``
(plan, drive, accept: ``OracleRecord``); ``step_limit``; ``difficulty_metrics`` and ``trap_depth``; and
``clearance_field`` (the torch distance field of many layouts).
"""

from etsac.sim.planning.astar import astar, octile_distance
from etsac.sim.planning.config import OracleConfig, step_limit
from etsac.sim.planning.distance_field import clearance_field, wall_distance
from etsac.sim.planning.follower import FollowResult, follow_paths
from etsac.sim.planning.metrics import DifficultyMetrics, difficulty_metrics, difficulty_score
from etsac.sim.planning.occupancy import OccupancyGrid, occupancy_grid
from etsac.sim.planning.oracle import OracleCheck, oracle_check
from etsac.sim.planning.planner import PlannedPath, plan_path
from etsac.sim.planning.pursuit import PursuitController
from etsac.sim.planning.record import OracleRecord
from etsac.sim.planning.trap import trap_depth

__all__ = [
    "DifficultyMetrics",
    "FollowResult",
    "OccupancyGrid",
    "OracleCheck",
    "OracleConfig",
    "OracleRecord",
    "PlannedPath",
    "PursuitController",
    "astar",
    "clearance_field",
    "difficulty_metrics",
    "difficulty_score",
    "follow_paths",
    "occupancy_grid",
    "octile_distance",
    "oracle_check",
    "plan_path",
    "step_limit",
    "trap_depth",
    "wall_distance",
]
