"""What a split stores per layout from the oracle: its path, times, step limit and difficulty."""

from __future__ import annotations

from dataclasses import dataclass

from etsac.sim.planning.metrics import DifficultyMetrics

_DECIMALS = 4  # stored values are rounded to 0.1 mm / 0.1 ms


@dataclass
class OracleRecord:
    """The oracle's results for one layout, as plain values (``to_dict`` / ``from_dict``).

    Attributes:
        waypoints: the planned path, a list of W points [x, y(, z)] m from the start to the target centre.
        planned_length: its length, m. driven_length: the follower's driven path length, m.
        optimal_time: OT = driven_length / v_max, s. step_limit: ceil(factor * OT / control period).
        oracle_steps: control periods the follower took. min_clearance: its least distance to an
            obstacle surface, m. buffer: the planner's extra inflation that passed, m. swept: whether the
        plan went round the movers' sweeps (``etsac.sim.planning.sweeps``) rather than the static map.
        metrics: the difficulty metrics and score along the planned path.
    """

    waypoints: list[list[float]]
    planned_length: float
    driven_length: float
    optimal_time: float
    step_limit: int
    oracle_steps: int
    min_clearance: float
    buffer: float
    swept: bool
    metrics: DifficultyMetrics

    @property
    def score(self) -> float:
        return self.metrics.score

    def to_dict(self) -> dict:
        """Plain lists, floats and ints (YAML- and JSON-safe; an obstacle-free min_clearance is ``.inf``)."""
        return {
            "waypoints": [[round(float(c), _DECIMALS) for c in point] for point in self.waypoints],
            "planned_length": round(float(self.planned_length), _DECIMALS),
            "driven_length": round(float(self.driven_length), _DECIMALS),
            "optimal_time": round(float(self.optimal_time), _DECIMALS),
            "step_limit": int(self.step_limit),
            "oracle_steps": int(self.oracle_steps),
            "min_clearance": round(float(self.min_clearance), _DECIMALS),
            "buffer": round(float(self.buffer), _DECIMALS),
            "swept": bool(self.swept),
            "metrics": self.metrics.to_dict(),
        }

    @classmethod
    def from_dict(cls, values: dict, where: str = "oracle") -> OracleRecord:
        """Parse ``to_dict``'s mapping; raises ``ValueError`` naming the bad key."""
        keys = {
            "waypoints",
            "planned_length",
            "driven_length",
            "optimal_time",
            "step_limit",
            "oracle_steps",
            "min_clearance",
            "buffer",
            "swept",
            "metrics",
        }
        if not isinstance(values, dict):
            raise ValueError(f"{where} must be a mapping, got {values!r}.")
        if set(values) != keys:
            missing, unknown = sorted(keys - set(values)), sorted(set(values) - keys)
            raise ValueError(f"{where} must have the keys {sorted(keys)}; missing {missing}, unknown {unknown}.")
        points = values["waypoints"]
        if (
            not isinstance(points, list)
            or len(points) < 2
            or any(not isinstance(p, list) or len(p) not in (2, 3) or len(p) != len(points[0]) for p in points)
        ):
            raise ValueError(f"{where}: waypoints must be a list of at least 2 points of 2 or 3 numbers each.")
        try:
            waypoints = [[float(c) for c in p] for p in points]
            floats = {
                k: float(values[k])
                for k in ("planned_length", "driven_length", "optimal_time", "min_clearance", "buffer")
            }
            ints = {k: int(values[k]) for k in ("step_limit", "oracle_steps")}
        except (TypeError, ValueError):
            raise ValueError(
                f"{where}: lengths, times, clearance and buffer must be numbers, steps integers."
            ) from None
        if not isinstance(values["swept"], bool):
            raise ValueError(f"{where}: swept must be true or false, got {values['swept']!r}.")
        if ints["step_limit"] < 1:
            raise ValueError(f"{where}: step_limit must be at least 1, got {ints['step_limit']}.")
        metrics = DifficultyMetrics.from_dict(values["metrics"], f"{where}: metrics")
        return cls(waypoints=waypoints, metrics=metrics, swept=values["swept"], **floats, **ints)
