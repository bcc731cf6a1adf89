"""Difficulty metrics of a layout along the oracle's path (after BARN, Perille et al. 2020).

The path (waypoints from the start to the target centre) is sampled every ``spacing`` m. From each
sample a fan of rays is cast against the obstacles (at the time the oracle's follower passed there,
for moving ones) and the area's walls; a ray's free range is capped at the sonar range rho_max.
In 2D the fan is 16 rays, 22.5 deg apart; in 3D it is three such rings, in the x-y, x-z and y-z
planes. Over the samples:

* ``closest_obstacle``: the least distance to an obstacle surface, m (capped at rho_max);
* ``average_visibility``: the mean free range of the fan's rays, m;
* ``dispersion``: the mean number of switches between free (no hit within rho_max) and blocked rays
  going once round a ring (3D: the mean over the three rings);
* ``characteristic_dimension``: the least free width along any of the fan's axes (the free ranges
  of a ray and its opposite added, so at most 2 rho_max), m;
* ``tortuosity``: the path's length over the straight start-target distance (1 for a straight path);

and, not BARN's, a term that sees the local minima of a goal-seeking field, which BARN's metrics
along the path do not (a cup facing the start scores no higher than a random layout on them):

* ``trap_depth``: how far a greedy descent towards the target from the start must climb to get out of
  the dead end it runs into, m (``etsac.sim.planning.trap``; 0 when it reaches the target).

``difficulty_score`` combines them into one number in [0, 1], higher = harder (``score_terms``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

RAYS = 16  # rays of a ring (BARN's dispersion fan)
SCORE_WEIGHTS = {
    "closest_obstacle": 1.0,
    "average_visibility": 1.0,
    "dispersion": 1.0,
    "characteristic_dimension": 1.0,
    "tortuosity": 1.0,
    "trap_depth": 1.0,
}


@dataclass
class DifficultyMetrics:
    """BARN's five metrics of one layout, the trap depth (module docstring) and the combined score."""

    closest_obstacle: float
    average_visibility: float
    dispersion: float
    characteristic_dimension: float
    tortuosity: float
    trap_depth: float
    score: float

    def to_dict(self) -> dict:
        return {k: round(float(v), 4) for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, values: dict, where: str = "metrics") -> DifficultyMetrics:
        names = [f for f in cls.__dataclass_fields__]
        if not isinstance(values, dict) or set(values) != set(names):
            raise ValueError(f"{where} must be a mapping with exactly the keys {names}, got {values!r}.")
        try:
            return cls(**{k: float(values[k]) for k in names})
        except (TypeError, ValueError):
            raise ValueError(f"{where} must hold numbers, got {values!r}.") from None


def ring_directions(dim: int, rays: int = RAYS) -> np.ndarray:
    """Unit ray directions (G, rays, d): one ring in 2D, three orthogonal rings in 3D."""
    angle = 2 * math.pi * np.arange(rays) / rays
    c, s, z = np.cos(angle), np.sin(angle), np.zeros(rays)
    if dim == 2:
        return np.stack((c, s), axis=-1)[None]
    return np.stack((np.stack((c, s, z), -1), np.stack((c, z, s), -1), np.stack((z, c, s), -1)))


def sample_path(waypoints: np.ndarray, spacing: float) -> np.ndarray:
    """Points (P, d) every ``spacing`` m along the polyline through waypoints (W, d), both ends included."""
    segments = np.diff(waypoints, axis=0)
    lengths = np.linalg.norm(segments, axis=1)
    total = float(lengths.sum())
    count = max(2, int(math.ceil(total / spacing)) + 1)
    s = np.linspace(0.0, total, count)
    cumulative = np.concatenate(([0.0], np.cumsum(lengths)))
    index = np.clip(np.searchsorted(cumulative, s, side="right") - 1, 0, len(lengths) - 1)
    fraction = np.where(
        lengths[index] > 0, (s - cumulative[index]) / np.where(lengths[index] > 0, lengths[index], 1), 0
    )
    return waypoints[index] + fraction[:, None] * segments[index]


def free_ranges(
    points: np.ndarray,
    directions: np.ndarray,
    centres: np.ndarray,
    radii: np.ndarray,
    area_max: tuple[float, ...],
    cap: float,
) -> np.ndarray:
    """Free range of rays, m: the distance to the first obstacle surface or wall, capped at ``cap``.

    Args:
        points: (P, d) ray origins, m. directions: (R, d) unit vectors.
        centres: (P, K, d) obstacle centres seen from each point (or (K, d) for all), m. radii: (K,) m.
        area_max: the area's upper corner (lower corner 0). cap: m.

    Returns:
        (P, R); 0 for a point inside an obstacle.
    """
    p, dim = points.shape
    upper = np.asarray(area_max, dtype=np.float64)
    with np.errstate(divide="ignore"):
        to_wall = np.where(directions[None] > 0, (upper - points[:, None]) / directions[None], np.inf)
        to_wall = np.minimum(to_wall, np.where(directions[None] < 0, -points[:, None] / directions[None], np.inf))
    ranges = np.minimum(to_wall.min(axis=-1), cap)  # (P, R)
    if len(radii):
        centres = np.broadcast_to(centres, (p, len(radii), dim))
        offset = centres - points[:, None]  # (P, K, d)
        along = np.einsum("rd,pkd->prk", directions, offset)  # (P, R, K)
        outside = (offset * offset).sum(-1) - radii**2  # (P, K): > 0 outside the circle
        disc = along**2 - outside[:, None]
        hit = (disc >= 0) & (along > 0)
        distance = np.where(hit, along - np.sqrt(np.clip(disc, 0, None)), np.inf)
        distance = np.where(outside[:, None] <= 0, 0.0, distance)
        ranges = np.minimum(ranges, distance.min(axis=-1))
    return ranges


def score_terms(metrics: dict, clearance: float, rho_max: float, rays: int = RAYS) -> dict:
    """Each metric mapped to [0, 1], 1 = hardest: closest obstacle 1 - (d - c) / (rho_max - c); visibility
    1 - v / rho_max; dispersion D / (rays / 2); characteristic dimension 1 - (w - 2c) / (2 rho_max - 2c);
    tortuosity 1 - 1 / T; trap depth t / rho_max (a trap as deep as the sonar range counts fully);
    each clipped to [0, 1] (c: the required clearance rho_c + margin)."""

    def unit(x: float) -> float:
        return float(min(max(x, 0.0), 1.0))

    return {
        "closest_obstacle": 1 - unit((metrics["closest_obstacle"] - clearance) / (rho_max - clearance)),
        "average_visibility": 1 - unit(metrics["average_visibility"] / rho_max),
        "dispersion": unit(metrics["dispersion"] / (rays / 2)),
        "characteristic_dimension": 1
        - unit((metrics["characteristic_dimension"] - 2 * clearance) / (2 * rho_max - 2 * clearance)),
        "tortuosity": unit(1 - 1 / metrics["tortuosity"]),
        "trap_depth": unit(metrics["trap_depth"] / rho_max),
    }


def difficulty_score(metrics: dict, clearance: float, rho_max: float, weights: dict | None = None) -> float:
    """The weighted mean of ``score_terms`` (``SCORE_WEIGHTS`` by default): in [0, 1], higher = harder."""
    weights = SCORE_WEIGHTS if weights is None else weights
    terms = score_terms(metrics, clearance, rho_max)
    return sum(weights[k] * terms[k] for k in weights) / sum(weights.values())


def difficulty_metrics(
    waypoints: np.ndarray,
    centres: np.ndarray,
    radii: np.ndarray,
    area_max: tuple[float, ...],
    rho_max: float,
    clearance: float,
    spacing: float = 0.25,
    track: tuple[np.ndarray, np.ndarray] | None = None,
    trap_depth: float = 0.0,
) -> DifficultyMetrics:
    """BARN's metrics along a path, the trap depth and the score (module docstring).

    Args:
        waypoints: (W, d) the path from the start to the target centre, m.
        centres: (K, d) obstacle centres, m (their initial positions). radii: (K,) m.
        area_max: the area's upper corner. rho_max: the sonar range, m. clearance: rho_c + margin, m.
        spacing: sample spacing along the path, m.
        track: for moving obstacles, ``(positions (T, d), obstacle_centres (T, K, d))`` of the
            follower's drive: each sample sees the obstacles where they were when the follower was
            nearest to it.
        trap_depth: the layout's trap depth, m (``etsac.sim.planning.trap.trap_depth``, from the map,
            not the path); 0: no trap.
    """
    points = sample_path(np.asarray(waypoints, dtype=np.float64), spacing)
    radii = np.asarray(radii, dtype=np.float64)
    seen = np.asarray(centres, dtype=np.float64).reshape(len(radii), points.shape[1])
    if track is not None and len(radii):
        positions, over_time = track
        nearest = np.linalg.norm(points[:, None] - positions[None], axis=-1).argmin(axis=1)
        seen = over_time[nearest]  # (P, K, d)
    rings = ring_directions(points.shape[1])
    ranges = free_ranges(points, rings.reshape(-1, points.shape[1]), seen, radii, area_max, rho_max)
    ranges = ranges.reshape(len(points), rings.shape[0], rings.shape[1])  # (P, G, R)
    if len(radii):
        gap = np.linalg.norm(np.broadcast_to(seen, (len(points),) + seen.shape[-2:]) - points[:, None], axis=-1) - radii
        closest = float(min(gap.min(), rho_max))
    else:
        closest = float(rho_max)
    blocked = ranges < rho_max
    switches = (blocked != np.roll(blocked, 1, axis=-1)).sum(axis=-1)  # (P, G)
    half = rings.shape[1] // 2
    widths = ranges[..., :half] + ranges[..., half:]  # a ray and its opposite
    straight = float(np.linalg.norm(waypoints[-1] - waypoints[0]))
    length = float(np.linalg.norm(np.diff(waypoints, axis=0), axis=1).sum())
    values = {
        "closest_obstacle": closest,
        "average_visibility": float(ranges.mean()),
        "dispersion": float(switches.mean()),
        "characteristic_dimension": float(widths.min()),
        "tortuosity": length / straight if straight > 0 else 1.0,
        "trap_depth": float(trap_depth),
    }
    return DifficultyMetrics(**values, score=difficulty_score(values, clearance, rho_max))
