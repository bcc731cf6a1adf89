"""A top view (x-y plane) of one evaluation episode: path, obstacles, target, start.

Drawn with matplotlib's object API on an Agg canvas (no pyplot, no display needed) and returned
as an (H, W, 3) uint8 array for TensorBoard. In 3D the spheres are shown as circles of their true
radius at their centres' x-y positions (a projection; z is not shown). Moving obstacles are drawn
where the episode started, with a dashed line along the path they then followed.
"""

from __future__ import annotations

from typing import Optional

import numpy as np


def trajectory_image(
    path: np.ndarray,
    obstacle_center: np.ndarray,
    obstacle_radius: np.ndarray,
    obstacle_moving: np.ndarray,
    target_center: np.ndarray,
    target_radius: float,
    area_max: tuple[float, ...],
    title: str = "",
    obstacle_path: Optional[np.ndarray] = None,
    detection_range: Optional[float] = None,
) -> np.ndarray:
    """Render one episode.

    Args:
        path: (T, d) vehicle positions in m (d = 2 or 3; only x, y are drawn), start first.
        obstacle_center: (K, d) centres at the start, m. obstacle_radius: (K,) m (0: empty slot).
        obstacle_moving: (K,) bool. target_center: (d,) m. target_radius: m.
        area_max: (x_max, y_max, ...) of the mission area, m. title: figure title.
        obstacle_path: optional (T, K, d) obstacle centres over the episode.
        detection_range: optional rho_max: drawn as a faint ring around each obstacle.

    Returns:
        (H, W, 3) uint8 RGB image.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # imported here: matplotlib is slow to load
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle

    figure = Figure(figsize=(4.8, 4.8), dpi=80)
    canvas = FigureCanvasAgg(figure)
    axes = figure.add_subplot(1, 1, 1)
    for k in range(len(obstacle_radius)):
        radius = float(obstacle_radius[k])
        if radius <= 0:
            continue
        x, y = obstacle_center[k][:2]
        color = "tab:orange" if obstacle_moving[k] else "tab:gray"
        axes.add_patch(Circle((x, y), radius, color=color, alpha=0.7))
        if detection_range is not None:
            axes.add_patch(Circle((x, y), radius + detection_range, fill=False, color="tab:green", alpha=0.3))
        if obstacle_path is not None and obstacle_moving[k]:
            axes.plot(obstacle_path[:, k, 0], obstacle_path[:, k, 1], "--", color=color, linewidth=1)
    axes.add_patch(Circle(tuple(target_center[:2]), target_radius, color="tab:red", alpha=0.6, label="target"))
    axes.plot(path[:, 0], path[:, 1], "-", color="tab:blue", linewidth=1.5, label="AUV")
    axes.plot(path[0, 0], path[0, 1], "o", color="tab:blue", markersize=5)
    axes.set_xlim(0, area_max[0])
    axes.set_ylim(0, area_max[1])
    axes.set_aspect("equal")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    if title:
        axes.set_title(title, fontsize=9)
    axes.legend(loc="upper right", fontsize=7)
    figure.tight_layout()
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba())[:, :, :3].copy()
    return image
