"""Spearman's rank correlation in numpy (scipy is not a dependency of etsac).

Ties take the mean of the ranks they span (``average_ranks``: the standard "fractional" ranking), and
rho is Pearson's correlation of the two rank vectors, which is what ``scipy.stats.spearmanr`` returns
with ties. Without ties it equals 1 - 6 sum d^2 / (n (n^2 - 1)).
"""

from __future__ import annotations

import math

import numpy as np


def average_ranks(values) -> np.ndarray:
    """Ranks 1..n of ``values`` (n,), ascending; tied values share the mean of their ranks."""
    values = np.asarray(values, dtype=np.float64)
    order = np.argsort(values, kind="mergesort")
    ranks = np.empty(len(values))
    ranks[order] = np.arange(1, len(values) + 1)
    _, group, counts = np.unique(values, return_inverse=True, return_counts=True)
    sums = np.bincount(group, weights=ranks)
    return sums[group] / counts[group]


def spearman(x, y) -> float:
    """Spearman's rho of the paired samples ``x`` and ``y`` (n,), n >= 2; NaN when either is constant."""
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if x.shape != y.shape or x.ndim != 1 or len(x) < 2:
        raise ValueError(f"spearman needs two samples of the same length >= 2, got {x.shape} and {y.shape}.")
    rx, ry = average_ranks(x) - (len(x) + 1) / 2, average_ranks(y) - (len(y) + 1) / 2
    norm = math.sqrt(float((rx * rx).sum() * (ry * ry).sum()))
    return float((rx * ry).sum() / norm) if norm > 0 else math.nan
