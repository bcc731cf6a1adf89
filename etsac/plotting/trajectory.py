"""Trajectory figures like the paper's Figs. 7, 8, 11 and 12, from a recorded episode.

2D: a top view. 3D: two subplots, the same scene from two viewpoints (Figs. 8 and 11). Drawn:
the mission area; static obstacles (grey) with their collision boundary phi_o + rho_c (dotted);
moving obstacles at the start (light) and the end (dark), their centre tracks (dashed) and a
black arrow along each one's initial velocity; the target (green, radius phi_b); the path, with
the steps in the unsafe area (E_r = 1) in orange; and at a few points along the path the
detection range (green circle, radius rho_max around the vehicle: an obstacle surface inside it
is detected, Eq. (16)) and the unsafe area (yellow disc, radius rho_c + rho_s: an obstacle surface
inside it sets E_r = 1, Eq. (26)). In 3D these circles are drawn horizontally at the vehicle's
depth. The legend sits below the axes, off the path; the title names the policy (when given), the
scenario, the episode and its outcome. Built with matplotlib's object API (no pyplot), so it renders headless.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrowPatch, Patch, Rectangle

from etsac.evaluation.episodes import Episodes
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.task.terminal import Outcome

VIEWS_3D = ((28.0, -60.0), (12.0, 35.0))  # (elevation, azimuth) of the two 3D subplots, degrees
ARROW_SECONDS = 8.0  # an obstacle's velocity arrow is this many seconds of its motion long


def episode_arrays(episodes: Episodes, index: int) -> dict:
    """One episode as numpy arrays, trimmed to its length (positions (L+1, d), flags (L,))."""
    n = int(episodes.length[index])
    out = {
        "length": n,
        "position": episodes.position[: n + 1, index].cpu().numpy(),
        "e_r": episodes.e_r[:n, index].cpu().numpy() > 0.5,
        "e_d": episodes.e_d[:n, index].cpu().numpy() > 0.5,
        "outcome": Outcome(int(episodes.outcome[index])),
        "return": float(episodes.reward[:n, index].sum()),
        "target_center": episodes.target_center[index].cpu().numpy(),
        "target_radius": float(episodes.target_radius[index]),
        "name": episodes.names[index] if episodes.names else f"episode {index}",
    }
    if episodes.obstacle_radius is not None:
        active = episodes.obstacle_active[index].cpu().numpy()
        out["radius"] = episodes.obstacle_radius[index].cpu().numpy()[active]
        out["moving"] = episodes.obstacle_moving[index].cpu().numpy()[active]
        out["velocity"] = episodes.obstacle_velocity[index].cpu().numpy()[active]
        if episodes.obstacle_center is None:
            raise ValueError("trajectory figures need a rollout with record_obstacles=True.")
        out["obstacle_track"] = episodes.obstacle_center[: n + 1, index].cpu().numpy()[:, active]
    return out


def marker_steps(length: int, count: int) -> np.ndarray:
    """``count`` pose indices spread evenly over an episode of ``length`` steps (start and end included)."""
    return np.unique(np.linspace(0, length, max(2, count)).round().astype(int))


def _title(ep: dict, scenario: ScenarioConfig, policy: str | None = None) -> str:
    seconds = ep["length"] * scenario.integration.control_period
    where = f"{scenario.name} / {ep['name']}" if policy is None else f"{policy} on {scenario.name} / {ep['name']}:\n"
    outcome = f"{ep['outcome'].name}, {ep['length']} steps ({seconds:.1f} s), return {ep['return']:.3f}"
    return f"{where}{'' if policy else ': '}{outcome}"


def _path_segments(ax, xy_or_xyz: np.ndarray, unsafe: np.ndarray) -> None:
    """The path as a line, with the unsafe steps (E_r = 1 after the step) drawn over it in orange."""
    p = xy_or_xyz
    ax.plot(*p.T, color="tab:blue", lw=1.8, zorder=5)
    steps = np.nonzero(unsafe)[0]
    if steps.size:  # segment t joins poses t and t+1; NaN rows break the line between segments
        gap = np.full((steps.size, p.shape[1]), np.nan)
        pieces = np.stack((p[steps], p[steps + 1], gap), axis=1).reshape(-1, p.shape[1])
        ax.plot(*pieces.T, color="tab:orange", lw=2.6, zorder=6)


def _legend_handles(has_moving: bool) -> list:
    handles = [
        Line2D([], [], color="tab:blue", lw=1.8, label="path"),
        Line2D([], [], color="tab:orange", lw=2.6, label=r"path with $E_r = 1$"),
        Patch(facecolor="0.55", label="static obstacle"),
        Patch(facecolor="none", edgecolor="green", label=r"detection range $\rho_{\max}$"),
        Patch(facecolor="gold", alpha=0.35, label=r"unsafe area $\rho_c + \rho_s$"),
        Patch(facecolor="tab:green", alpha=0.5, label="target"),
        Line2D([], [], marker="o", color="tab:blue", ls="none", label="start"),
    ]
    if has_moving:
        handles.insert(3, Patch(facecolor="tab:purple", alpha=0.7, label="moving obstacle (start light, end dark)"))
    return handles


def draw_top_view(ax, ep: dict, scenario: ScenarioConfig, markers: int = 6) -> None:
    """Draw the 2D (or x-y projected 3D) scene of one episode on a 2D Axes."""
    s = scenario.sensing
    xy = ep["position"][:, :2]
    x_max, y_max = scenario.area_max[0], scenario.area_max[1]
    ax.add_patch(Rectangle((0, 0), x_max, y_max, fill=False, ec="black", lw=1.0))
    for t in marker_steps(ep["length"], markers):
        ax.add_patch(Circle(xy[t], s.rho_c + s.rho_s, fc="gold", ec="goldenrod", alpha=0.3, lw=0.6, zorder=2))
        ax.add_patch(Circle(xy[t], s.rho_max, fill=False, ec="green", lw=0.9, zorder=3))
    track = ep.get("obstacle_track")
    if track is not None:
        for k, radius in enumerate(ep["radius"]):
            start, end = track[0, k, :2], track[-1, k, :2]
            if ep["moving"][k]:
                ax.add_patch(Circle(start, radius, fc="tab:purple", alpha=0.25, zorder=4))
                ax.add_patch(Circle(end, radius, fc="tab:purple", alpha=0.75, zorder=4))
                ax.plot(track[:, k, 0], track[:, k, 1], ls="--", color="tab:purple", lw=1.0, zorder=4)
                tip = start + ep["velocity"][k, :2] * ARROW_SECONDS
                ax.add_patch(
                    FancyArrowPatch(start, tip, arrowstyle="-|>", mutation_scale=14, color="black", lw=1.4, zorder=7)
                )
            else:
                ax.add_patch(Circle(end, radius, fc="0.55", ec="0.3", zorder=4))
            ax.add_patch(Circle(end, radius + s.rho_c, fill=False, ec="0.3", ls=":", lw=0.8, zorder=4))
    target = ep["target_center"][:2]
    ax.add_patch(Circle(target, ep["target_radius"], fc="tab:green", alpha=0.5, ec="darkgreen", zorder=4))
    ax.plot(*target, marker="*", color="darkgreen", ms=12, zorder=8)
    _path_segments(ax, xy, ep["e_r"])
    ax.plot(*xy[0], marker="o", color="tab:blue", ms=7, zorder=8)
    if ep["outcome"] != Outcome.success:
        ax.plot(*xy[-1], marker="X", color="red", ms=10, zorder=9)
    ax.set_xlim(-1, x_max + 1)
    ax.set_ylim(-1, y_max + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _sphere(ax, center, radius, **style) -> None:
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 18), np.linspace(0, np.pi, 10))
    ax.plot_surface(
        center[0] + radius * np.cos(u) * np.sin(v),
        center[1] + radius * np.sin(u) * np.sin(v),
        center[2] + radius * np.cos(v),
        linewidth=0,
        shade=True,
        **style,
    )


def _ring(ax, center, radius, **style) -> None:
    a = np.linspace(0, 2 * np.pi, 48)
    ax.plot(center[0] + radius * np.cos(a), center[1] + radius * np.sin(a), np.full_like(a, center[2]), **style)


def draw_3d_view(ax, ep: dict, scenario: ScenarioConfig, markers: int = 6, obstacle_alpha: float = 0.45) -> None:
    """Draw the 3D scene of one episode on a 3D Axes."""
    s = scenario.sensing
    p = ep["position"][:, :3]
    for t in marker_steps(ep["length"], markers):
        _ring(ax, p[t], s.rho_max, color="green", lw=0.8)
        _ring(ax, p[t], s.rho_c + s.rho_s, color="goldenrod", lw=1.2)
    track = ep.get("obstacle_track")
    if track is not None:
        for k, radius in enumerate(ep["radius"]):
            if ep["moving"][k]:
                _sphere(ax, track[0, k], radius, color="tab:purple", alpha=obstacle_alpha / 3)
                _sphere(ax, track[-1, k], radius, color="tab:purple", alpha=obstacle_alpha)
                ax.plot(*track[:, k].T, ls="--", color="tab:purple", lw=1.0)
                v = ep["velocity"][k] * ARROW_SECONDS
                ax.quiver(*track[0, k], *v, color="black", lw=1.5, arrow_length_ratio=0.25)
            else:
                _sphere(ax, track[-1, k], radius, color="0.55", alpha=obstacle_alpha)
    _sphere(ax, ep["target_center"], ep["target_radius"], color="tab:green", alpha=0.5)
    _path_segments(ax, p, ep["e_r"])
    ax.scatter(*p[0], color="tab:blue", s=30)
    if ep["outcome"] != Outcome.success:
        ax.scatter(*p[-1], color="red", marker="X", s=60)
    x_max, y_max, z_max = scenario.area_max
    ax.set_xlim(0, x_max)
    ax.set_ylim(0, y_max)
    ax.set_zlim(0, z_max)
    ax.set_box_aspect((x_max, y_max, z_max))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def trajectory_figure(
    episodes: Episodes,
    scenario: ScenarioConfig,
    index: int = 0,
    markers: int = 6,
    title_prefix: str = "",
    policy: str | None = None,
) -> Figure:
    """The figure of episode ``index`` (2D top view, or 3D from the two ``VIEWS_3D``), the legend below.

    The title starts with ``title_prefix`` and names ``policy`` when given (e.g.
    ``SAC 2026-01-01/12-00-00 latest.pt``, ``APF``): ``<policy> on <scenario> / <episode>:``, then on a
    second line ``<outcome>, <steps> steps (<s> s), return <R>``.
    """
    ep = episode_arrays(episodes, index)
    has_moving = bool(ep.get("moving") is not None and ep["moving"].any())
    if scenario.dim == 2:
        fig = Figure(figsize=(7.5, 7.3), layout="constrained")
        ax = fig.add_subplot()
        draw_top_view(ax, ep, scenario, markers)
        fig.legend(handles=_legend_handles(has_moving), loc="outside lower center", ncol=3, fontsize=8)
    else:
        fig = Figure(figsize=(13.0, 6.2), layout="constrained")
        for i, (elev, azim) in enumerate(VIEWS_3D):
            ax = fig.add_subplot(1, 2, i + 1, projection="3d")
            draw_3d_view(ax, ep, scenario, markers)
            ax.view_init(elev=elev, azim=azim)
        fig.legend(handles=_legend_handles(has_moving), loc="outside lower center", ncol=4, fontsize=8)
    fig.suptitle(title_prefix + _title(ep, scenario, policy), fontsize=10)
    return fig


def figure_image(figure: Figure, dpi: int = 60) -> np.ndarray:
    """Render a figure on an Agg canvas: an (H, W, 3) uint8 RGB array (for TensorBoard images)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    figure.set_dpi(dpi)
    canvas = FigureCanvasAgg(figure)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[:, :, :3].copy()
