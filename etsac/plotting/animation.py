"""An animated GIF of one recorded episode: a top view (x-y; 3D scenes are projected) in which
the obstacles move, the vehicle leaves a trail, and its detection range (green circle, rho_max)
and unsafe area (yellow disc, rho_c + rho_s) travel with it. Frames are written with matplotlib's
``PillowWriter`` (needs only pillow, a matplotlib dependency); no display is needed. The title
names the policy and the episode, a legend below the axes says what each mark is.
"""

from __future__ import annotations

from pathlib import Path

from matplotlib.animation import PillowWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Rectangle

from etsac.atomic import atomic_write
from etsac.evaluation.episodes import Episodes
from etsac.plotting.trajectory import episode_arrays, marker_steps
from etsac.sim.config.scenario import ScenarioConfig


def gif_legend_handles(has_moving: bool) -> list:
    """What the GIF draws, for its legend: the trail, the vehicle, the obstacles, the two circles, the target."""
    handles = [
        Line2D([], [], color="tab:blue", lw=1.6, label="path so far"),
        Line2D([], [], marker="o", color="tab:blue", ls="none", label="vehicle"),
        Patch(facecolor="0.55", label="static obstacle"),
        Patch(facecolor="none", edgecolor="green", label=r"detection range $\rho_{\max}$"),
        Patch(facecolor="gold", alpha=0.35, label=r"unsafe area $\rho_c + \rho_s$"),
        Patch(facecolor="tab:green", alpha=0.5, label="target"),
    ]
    if has_moving:
        handles.insert(3, Patch(facecolor="tab:purple", alpha=0.8, label="moving obstacle (dotted: its track)"))
    return handles


def gif_title(ep: dict, scenario: ScenarioConfig, policy: str | None = None) -> str:
    """``<policy> on <scenario> / <episode>: <outcome>`` (without a policy, the scenario first)."""
    where = f"{scenario.name} / {ep['name']}"
    return (f"{policy} on " if policy else "") + f"{where}: {ep['outcome'].name}"


def save_episode_gif(
    episodes: Episodes,
    scenario: ScenarioConfig,
    path: str | Path,
    index: int = 0,
    frames: int = 40,
    fps: int = 8,
    dpi: int = 80,
    policy: str | None = None,
) -> Path:
    """Write episode ``index`` as a GIF of about ``frames`` frames (poses spread evenly in time); the
    title names ``policy`` (e.g. ``etsac.plot``'s ``policy_name``), a legend below the axes what is drawn."""
    if frames < 2:
        raise ValueError(f"a GIF needs at least 2 frames, got {frames}.")
    fig, animate = gif_frames(episodes, scenario, index, policy)
    steps = marker_steps(int(episodes.length[index]), frames)

    def write(temporary: str) -> None:
        writer = PillowWriter(fps=fps)
        with writer.saving(fig, temporary, dpi):
            for t in steps:
                animate(t)
                writer.grab_frame()

    return atomic_write(path, write)


def gif_frames(episodes: Episodes, scenario: ScenarioConfig, index: int = 0, policy: str | None = None):
    """The GIF's figure and ``animate(t)``, which moves everything to pose index t (0 .. length)."""
    ep = episode_arrays(episodes, index)
    s = scenario.sensing
    xy = ep["position"][:, :2]
    track = ep["obstacle_track"][..., :2]
    x_max, y_max = scenario.area_max[0], scenario.area_max[1]
    fig = Figure(figsize=(5.5, 6.3), layout="constrained")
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
    ax.set_title(gif_title(ep, scenario, policy), fontsize=9)
    has_moving = bool(ep["moving"].any()) if len(ep["moving"]) else False
    ax.legend(
        handles=gif_legend_handles(has_moving), loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=7
    )

    def animate(t: int) -> None:
        for k, patch in enumerate(obstacles):
            patch.set_center(track[t, k])
        unsafe.set_center(xy[t])
        detection.set_center(xy[t])
        trail.set_data(xy[: t + 1, 0], xy[: t + 1, 1])
        vehicle.set_data([xy[t, 0]], [xy[t, 1]])
        flags = "E_r = 1" if t > 0 and ep["e_r"][t - 1] else ("E_d = 1" if t > 0 and ep["e_d"][t - 1] else "")
        clock.set_text(f"t = {t * scenario.integration.control_period:5.1f} s  {flags}")

    return fig, animate
