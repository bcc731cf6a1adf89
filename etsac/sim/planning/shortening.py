"""Shortening a grid path into a few waypoints: string pulling with exact line-of-sight tests.

From each waypoint the next one is the farthest point of the grid path that a straight segment
reaches without coming closer than ``inflation`` to any static obstacle's surface (exact
segment-circle / segment-sphere distance, not the grid). Segments between free points inside the
box shrunk by the wall margin stay inside it (the box is convex), so the walls need no test.
"""

from __future__ import annotations

import numpy as np


def segment_point_distance(a: np.ndarray, b: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance from segments a -> b to points.

    Args:
        a, b: (S, d) segment ends, m. points: (K, d), m.

    Returns:
        (S, K) the smallest distance from each segment to each point, m.
    """
    ab = b - a  # (S, d)
    length2 = np.einsum("sd,sd->s", ab, ab)  # (S,)
    ap = points[None, :, :] - a[:, None, :]  # (S, K, d)
    t = np.einsum("skd,sd->sk", ap, ab) / np.where(length2 > 0, length2, 1.0)[:, None]
    t = np.clip(t, 0.0, 1.0)
    nearest = a[:, None, :] + t[..., None] * ab[:, None, :]
    return np.linalg.norm(points[None, :, :] - nearest, axis=-1)


def segments_clear(
    a: np.ndarray, b: np.ndarray, centres: np.ndarray, radii: np.ndarray, inflation: float
) -> np.ndarray:
    """(S,) bool: segment a -> b keeps at least ``inflation`` m from every obstacle surface.

    a, b: (S, d); centres: (K, d); radii: (K,), m.
    """
    if len(radii) == 0:
        return np.ones(len(a), dtype=bool)
    return (segment_point_distance(a, b, centres) - radii[None, :] >= inflation).all(axis=1)


def shorten_path(
    points: np.ndarray, centres: np.ndarray, radii: np.ndarray, inflation: float, max_slope: float | None = None
) -> np.ndarray:
    """The waypoints (W, d) of a path of points (P, d): its first and last point and, between them,
    the farthest points reachable in straight lines (see the module docstring). Where no further point
    is in sight (a grid path can graze an inflated surface) the next point is taken. ``max_slope``
    (3D): a shortcut may rise or fall at most this many metres per horizontal metre."""
    waypoints = [0]
    current, last = 0, len(points) - 1
    while current < last:
        candidates = np.arange(current + 1, last + 1)
        clear = segments_clear(
            np.repeat(points[current][None, :], len(candidates), axis=0), points[candidates], centres, radii, inflation
        )
        if max_slope is not None:
            delta = points[candidates] - points[current]
            clear &= np.abs(delta[:, -1]) <= max_slope * np.linalg.norm(delta[:, :-1], axis=1) + 1e-9
        visible = candidates[clear]
        current = int(visible.max()) if len(visible) else current + 1
        waypoints.append(current)
    return points[waypoints]


def path_length(waypoints: np.ndarray) -> float:
    """Length of the polyline through waypoints (W, d), m."""
    return float(np.linalg.norm(np.diff(waypoints, axis=0), axis=1).sum())


def centre_waypoints(
    waypoints: np.ndarray,
    centres: np.ndarray,
    radii: np.ndarray,
    inflation: float,
    reach: float,
    step: float,
    max_slope: float | None = None,
) -> np.ndarray:
    """Move each interior waypoint, in order, up to ``reach`` m to where its clearance is largest.

    A shortened path touches the inflated surfaces at its corners; a follower cutting a corner then
    comes closer than the inflation. Each interior waypoint is moved to the candidate of a grid of
    spacing ``step`` m within ``reach`` m whose distance to the nearest obstacle surface is largest
    (counted up to ``inflation + reach``; ties go to the candidate nearest the original point), keeping
    both of its segments clear at ``inflation`` (and no steeper than ``max_slope`` in 3D). In a narrow
    gap this puts the corner in the middle of the gap. waypoints: (W, d) m; centres (K, d), radii (K,).
    """
    if len(radii) == 0 or len(waypoints) < 3:
        return waypoints
    dim = waypoints.shape[1]
    ticks = np.arange(-reach, reach + 1e-9, step)
    offsets = np.stack(np.meshgrid(*([ticks] * dim), indexing="ij"), axis=-1).reshape(-1, dim)
    offsets = offsets[np.linalg.norm(offsets, axis=1) <= reach + 1e-9]
    moved = waypoints.copy()
    for w in range(1, len(moved) - 1):
        candidates = moved[w] + offsets
        gap = (np.linalg.norm(candidates[:, None] - centres[None], axis=-1) - radii).min(axis=1)
        ok = segments_clear(np.repeat(moved[w - 1 : w], len(candidates), 0), candidates, centres, radii, inflation)
        ok &= segments_clear(candidates, np.repeat(moved[w + 1 : w + 2], len(candidates), 0), centres, radii, inflation)
        if max_slope is not None:
            for end in (moved[w - 1], moved[w + 1]):
                delta = candidates - end
                ok &= np.abs(delta[:, -1]) <= max_slope * np.linalg.norm(delta[:, :-1], axis=1) + 1e-9
        if not ok.any():
            continue
        worth = np.minimum(gap, inflation + reach) - 1e-6 * np.linalg.norm(offsets, axis=1)
        moved[w] = candidates[np.where(ok, worth, -np.inf).argmax()]
    return moved
