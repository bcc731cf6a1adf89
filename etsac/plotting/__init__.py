"""Figures: learning curves (Figs. 6, 9, 10, 13), trajectories (Figs. 7, 8, 11, 12) and GIFs.

Everything renders headless through matplotlib's object API and the Agg backend. The command
line is ``python -m etsac.plot`` (docs/evaluation.md).
"""

from etsac.plotting.animation import save_episode_gif
from etsac.plotting.curves import CurveError, learning_curves_figure, read_eval_csv
from etsac.plotting.trajectory import trajectory_figure

__all__ = ["CurveError", "learning_curves_figure", "read_eval_csv", "save_episode_gif", "trajectory_figure"]
