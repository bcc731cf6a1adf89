"""A* on an occupancy grid: 8-connected in 2D, 26-connected in 3D, with the octile heuristic.

Step costs are the Euclidean lengths of the moves (1, sqrt 2(, sqrt 3) cells). The heuristic is the
octile distance (its 3D form for 26 neighbours), the exact cost of the shortest move sequence on an
empty grid: admissible and consistent, so the path found is a shortest grid path. Ties in f are
broken towards the smaller heuristic (deeper nodes first), which keeps the open list small on open
ground. Pure Python over flat indices of a grid padded with one ring of blocked cells (no bounds
checks in the loop); fast enough for 40,000 cells (2D, 0.25 m) in milliseconds to a fraction of a
second and 10^6 cells (3D, 0.5 m) in seconds.
"""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np

SQRT2, SQRT3 = math.sqrt(2.0), math.sqrt(3.0)


def octile_distance(delta: np.ndarray) -> np.ndarray:
    """The octile distance of cell offsets ``delta`` (..., d), in cells: the length of the shortest
    path of 8 (2D) or 26 (3D) neighbour moves on an empty grid."""
    a = np.sort(np.abs(delta), axis=-1)  # ascending
    if a.shape[-1] == 2:
        return a[..., 1] + (SQRT2 - 1.0) * a[..., 0]
    return a[..., 2] + (SQRT2 - 1.0) * a[..., 1] + (SQRT3 - SQRT2) * a[..., 0]


def astar(blocked: np.ndarray, start: tuple[int, ...], goal: tuple[int, ...]) -> list[tuple[int, ...]] | None:
    """A shortest path of free cells from ``start`` to ``goal``, both included, or ``None``.

    Args:
        blocked: (n_x, n_y) or (n_x, n_y, n_z) bool grid. start, goal: cell indices.

    Returns:
        The cells of the path in order (a list of index tuples), or ``None`` when the start or the
        goal is blocked or no path joins them.
    """
    dim = blocked.ndim
    if blocked[start] or blocked[goal]:
        return None
    padded = np.pad(blocked, 1, constant_values=True)
    shape = padded.shape
    strides = [int(np.prod(shape[a + 1 :])) for a in range(dim)]
    moves = []
    for offset in itertools.product((-1, 0, 1), repeat=dim):
        if any(offset):
            flat = sum(o * s for o, s in zip(offset, strides))
            moves.append((flat, math.sqrt(sum(o * o for o in offset))))
    # The heuristic of every cell at once (numpy), then plain lists for the loop.
    grid_index = np.indices(shape).reshape(dim, -1).T  # padded coordinates
    goal_padded = np.array(goal) + 1
    heuristic = octile_distance(grid_index - goal_padded).tolist()
    closed = bytearray(padded.reshape(-1).astype(np.uint8).tobytes())  # blocked cells count as closed
    g = [math.inf] * len(closed)
    parent = [-1] * len(closed)
    source = sum((c + 1) * s for c, s in zip(start, strides))
    target = sum((c + 1) * s for c, s in zip(goal, strides))
    g[source] = 0.0
    heap = [(heuristic[source], heuristic[source], source)]
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        _, _, current = pop(heap)
        if closed[current]:
            continue
        if current == target:
            break
        closed[current] = 1
        g_current = g[current]
        for flat, cost in moves:
            neighbour = current + flat
            if closed[neighbour]:
                continue
            candidate = g_current + cost
            if candidate < g[neighbour]:
                g[neighbour] = candidate
                parent[neighbour] = current
                h = heuristic[neighbour]
                push(heap, (candidate + h, h, neighbour))
    else:
        return None
    cells = []
    node = target
    while node != -1:
        cells.append(tuple(int(c) - 1 for c in np.unravel_index(node, shape)))
        node = parent[node]
    return cells[::-1]
