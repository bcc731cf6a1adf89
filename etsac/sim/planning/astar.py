"""A* on an occupancy grid: 8-connected in 2D, 26-connected in 3D, with the octile heuristic.

Step costs are the Euclidean lengths of the moves (1, sqrt 2(, sqrt 3) cells). The heuristic is the
octile distance (its 3D form for 26 neighbours), the exact cost of the shortest move sequence on an
empty grid: admissible and consistent. The open list is ordered by f + 1e-6 h: among paths of equal
cost (on open ground there are many) the node nearer the goal comes first, whatever the rounding of
the sums of sqrt 2 and sqrt 3; the path found is a shortest grid path to within a factor 1 + 1e-6.

Pure Python over flat indices of a grid padded with one ring of blocked cells (no bounds checks in
the loop): 40,000 cells (2D, 0.25 m) plan in milliseconds to a fraction of a second, 10^6 cells
(3D, 0.5 m) in a fraction of a second to seconds. Without any path, A* would
explore every reachable cell (seconds in 3D); after ``CHECK_AFTER`` expansions a flood fill in numpy
(``connected``) settles whether a path exists, and the search stops if none does.
"""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np

SQRT2, SQRT3 = math.sqrt(2.0), math.sqrt(3.0)
CHECK_AFTER = 20_000  # expansions after which A* asks ``connected`` whether a path exists at all
TIE_BREAK = 1e-6  # f = g + (1 + TIE_BREAK) h: equal-cost ties go to the node nearer the goal


def octile_distance(delta: np.ndarray) -> np.ndarray:
    """The octile distance of cell offsets ``delta`` (..., d), in cells: the length of the shortest
    path of 8 (2D) or 26 (3D) neighbour moves on an empty grid."""
    a = np.abs(delta)
    high, low = a.max(axis=-1), a.min(axis=-1)
    if a.shape[-1] == 2:
        return high + (SQRT2 - 1.0) * low
    middle = a.sum(axis=-1) - high - low
    return high + (SQRT2 - 1.0) * middle + (SQRT3 - SQRT2) * low


def _octile_to(shape: tuple[int, ...], goal: list[int]) -> np.ndarray:
    """``octile_distance`` from every cell of a grid of ``shape`` to cell ``goal``, (shape) float64,
    from broadcast per-axis offsets (no (cells, d) array)."""
    offsets = []
    for axis, (n, g) in enumerate(zip(shape, goal)):
        view = [1] * len(shape)
        view[axis] = n
        offsets.append(np.abs(np.arange(n, dtype=np.float64) - g).reshape(view))
    high = np.maximum.reduce(np.broadcast_arrays(*offsets))
    low = np.minimum.reduce(np.broadcast_arrays(*offsets))
    if len(shape) == 2:
        return high + (SQRT2 - 1.0) * low
    middle = sum(np.broadcast_arrays(*offsets)) - high - low
    return high + (SQRT2 - 1.0) * middle + (SQRT3 - SQRT2) * low


def connected(blocked: np.ndarray, start: tuple[int, ...], goal: tuple[int, ...]) -> bool:
    """Whether free cells join ``start`` to ``goal`` with the moves of ``astar`` (8 / 26 neighbours).

    A flood fill: the reached set is dilated by the 3 x 3 (x 3) block, one axis at a time (the block
    is the sum of three segments), and masked by the free cells; eight dilations between checks.
    """
    free = ~blocked
    reached = np.zeros_like(free)
    reached[start] = True
    count = 1
    while True:
        for _ in range(8):
            for axis in range(blocked.ndim):
                grown = reached.copy()
                lower = [slice(None)] * blocked.ndim
                upper = [slice(None)] * blocked.ndim
                lower[axis], upper[axis] = slice(1, None), slice(None, -1)
                grown[tuple(lower)] |= reached[tuple(upper)]
                grown[tuple(upper)] |= reached[tuple(lower)]
                reached = grown
            reached &= free
        if reached[goal]:
            return True
        new_count = int(np.count_nonzero(reached))
        if new_count == count:
            return False
        count = new_count


def astar(
    blocked: np.ndarray, start: tuple[int, ...], goal: tuple[int, ...], vertical_moves: bool = True
) -> list[tuple[int, ...]] | None:
    """A shortest path of free cells from ``start`` to ``goal``, both included, or ``None``.

    Args:
        blocked: (n_x, n_y) or (n_x, n_y, n_z) bool grid. start, goal: cell indices.
        vertical_moves: in 3D, ``False`` leaves out the two moves along the last axis alone (straight up
            and down): no single move climbs or dives at more than 45 deg.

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
        if any(offset) and (vertical_moves or dim == 2 or any(offset[:-1])):
            flat = sum(o * s for o, s in zip(offset, strides))
            moves.append((flat, math.sqrt(sum(o * o for o in offset))))
    # The heuristic of every cell at once (numpy), then plain lists for the loop.
    heuristic = _octile_to(shape, [g + 1 for g in goal]).reshape(-1).tolist()
    closed = bytearray(padded.reshape(-1).astype(np.uint8).tobytes())  # blocked cells count as closed
    g = [math.inf] * len(closed)
    parent = [-1] * len(closed)
    source = sum((c + 1) * s for c, s in zip(start, strides))
    target = sum((c + 1) * s for c, s in zip(goal, strides))
    g[source] = 0.0
    tie = 1.0 + TIE_BREAK
    heap = [(heuristic[source] * tie, source)]
    push, pop = heapq.heappush, heapq.heappop
    expanded = 0
    while heap:
        _, current = pop(heap)
        if closed[current]:
            continue
        if current == target:
            break
        closed[current] = 1
        expanded += 1
        if expanded == CHECK_AFTER and not connected(blocked, start, goal):
            return None
        g_current = g[current]
        for flat, cost in moves:
            neighbour = current + flat
            if closed[neighbour]:
                continue
            candidate = g_current + cost
            if candidate < g[neighbour]:
                g[neighbour] = candidate
                parent[neighbour] = current
                push(heap, (candidate + heuristic[neighbour] * tie, neighbour))
    else:
        return None
    cells = []
    node = target
    while node != -1:
        cells.append(tuple(int(c) - 1 for c in np.unravel_index(node, shape)))
        node = parent[node]
    return cells[::-1]
