"""An animated GIF of one recorded episode: a top view (x-y; 3D scenes are projected) in which
the obstacles move, the vehicle leaves a trail, and its detection range (green circle, rho_max)
and unsafe area (yellow disc, rho_c + rho_s) travel with it. Frames are written with matplotlib's
``PillowWriter`` (needs only pillow, a matplotlib dependency); no display is needed.
"""

from __future__ import annotations

from pathlib import Path

from matplotlib.animation import PillowWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from etsac.atomic import atomic_write
from etsac.evaluation.episodes import Episodes
from etsac.plotting.trajectory import episode_arrays, marker_steps
from etsac.sim.config.scenario import ScenarioConfig


def save_episode_gif(
    episodes: Episodes,
    scenario: ScenarioConfig,
    path: str | Path,
    index: int = 0,
    frames: int = 40,
    fps: int = 8,
    dpi: int = 80,
) -> Path:
    """Write episode ``index`` as a GIF of about ``frames`` frames (poses spread evenly in time)."""
    if frames < 2:
        raise ValueError(f"a GIF needs at least 2 frames, got {frames}.")
    ep = episode_arrays(episodes, index)
    s = scenario.sensing
    xy = ep["position"][:, :2]
    track = ep["obstacle_track"][..., :2]
    x_max, y_max = scenario.area_max[0], scenario.area_max[1]
    fig = Figure(figsize=(5.5, 5.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.add_patch(Rectangle((0, 0), x_max, y_max, fill=False, ec="black", lw=1.0))
    ax.add_patch(Circle(ep["target_center"][:2], ep["target_radius"], fc="tab:green", alpha=0.5, ec="darkgreen"))
    obstacles = []
    for k, radius in enumerate(ep["radius"]):
        color = "tab:purple" if ep["moving"][k] else "0.55"
        obstacles.append(ax.add_patch(Circle(track[0, k], radius, fc=color, alpha=0.8, zorder=3)))
        if ep["moving"][k]:
            ax.plot(track[:, k, 0], track[:, k, 1], ls=":", color="tab:purple", lw=0.8)
    unsafe = ax.add_patch(Circle(xy[0], s.rho_c + s.rho_s, fc="gold", ec="goldenrod", alpha=0.35, zorder=2))
    detection = ax.add_patch(Circle(xy[0], s.rho_max, fill=False, ec="green", lw=1.0, zorder=2))
    (trail,) = ax.plot([], [], color="tab:blue", lw=1.6, zorder=5)
    (vehicle,) = ax.plot([], [], marker="o", color="tab:blue", ms=6, zorder=6)
    clock = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=9)
    ax.set_xlim(-1, x_max + 1)
    ax.set_ylim(-1, y_max + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{scenario.name} / {ep['name']}: {ep['outcome'].name}", fontsize=9)

    def write(temporary: str) -> None:
        writer = PillowWriter(fps=fps)
        with writer.saving(fig, temporary, dpi):
            for t in marker_steps(ep["length"], frames):
                for k, patch in enumerate(obstacles):
                    patch.set_center(track[t, k])
                unsafe.set_center(xy[t])
                detection.set_center(xy[t])
                trail.set_data(xy[: t + 1, 0], xy[: t + 1, 1])
                vehicle.set_data([xy[t, 0]], [xy[t, 1]])
                flags = "E_r = 1" if t > 0 and ep["e_r"][t - 1] else ("E_d = 1" if t > 0 and ep["e_d"][t - 1] else "")
                clock.set_text(f"t = {t * scenario.integration.control_period:5.1f} s  {flags}")
                writer.grab_frame()

    return atomic_write(path, write)
