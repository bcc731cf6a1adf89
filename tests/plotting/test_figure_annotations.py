"""The figures say what they show, checked by their data: the learning-start line at the step
train.log names, resume marks, the n and the Wilson interval of each evaluation."""

from __future__ import annotations

import numpy as np
import pytest

from etsac.evaluation.metrics import wilson_interval
from etsac.plotting.curves import learning_curves_figure
from etsac.plotting.run_log import evaluation_episodes, learning_start_step, resume_steps
from tests.run_files import write_eval_csv

CONFIG = "seed: 0\nnum_envs: 16\neval_episodes: 10\nagent:\n  learning_starts: 5000\nscenario:\n  name: static2d\n"
LOG = (
    "[2026-01-01 12:00:00,000][etsac.training.workspace][INFO] - learning starts once D holds 5000 transitions\n"
    "[2026-01-01 12:01:00,000][etsac.training.workspace][INFO] - learning started at C = 5024 (|D| = 5024): 1\n"
    "[2026-01-01 12:02:00,000][etsac.train][INFO] - resuming outputs/x at C = 12000\n"
)


def make_run(folder, log=LOG):
    folder.mkdir(parents=True)
    steps = [0, 5000, 10000, 15000, 20000]
    write_eval_csv(
        folder / "eval.csv", steps, [-2, -1.5, -1, -0.5, -0.2], learning_from=10000, success=[0, 0, 0.3, 0.7, 1]
    )
    (folder / "config.yaml").write_text(CONFIG)
    if log is not None:
        (folder / "train.log").write_text(log)
    return folder


def vertical_lines(ax):
    return {(line.get_xdata()[0], line.get_color(), line.get_linestyle()): line.get_label() for line in ax.lines[1:]}


def test_the_run_log_is_read_for_start_resumes_and_n(tmp_path):
    run = make_run(tmp_path / "run")
    assert learning_start_step(run) == 5024 and resume_steps(run) == [12000] and evaluation_episodes(run) == 10
    bare = make_run(tmp_path / "no_log", log=None)  # config.yaml: ceil(5000 / 16) * 16 vehicle-steps
    assert learning_start_step(bare) == 5008 and resume_steps(bare) == []


def test_the_learning_start_line_is_where_the_log_says_not_at_the_next_evaluation(tmp_path):
    fig = learning_curves_figure([make_run(tmp_path / "run")])
    ax_return, ax_success = fig.axes
    lines = vertical_lines(ax_return)
    assert lines[(5024, "red", "-")] == "learning starts (C = 5,024)"  # eval.csv's first learning row is 10,000
    assert lines[(12000, "0.35", "--")] == "resumed"
    assert {x for x, _, _ in vertical_lines(ax_success)} == {5024, 12000}


def test_the_success_panel_gives_n_and_each_evaluations_wilson_interval(tmp_path):
    fig = learning_curves_figure([make_run(tmp_path / "run")])
    ax_success = fig.axes[1]
    assert "n = 10 episodes each" in ax_success.get_ylabel()
    (band,) = [c for c in ax_success.collections if c.get_label() == "95% Wilson interval"]
    vertices = band.get_paths()[0].vertices
    at_15000 = sorted(y for x, y in vertices if x == 15000)
    assert at_15000 == pytest.approx(sorted(wilson_interval(7, 10)))
    assert "95% Wilson interval" in [t.get_text() for t in ax_success.get_legend().get_texts()]


def test_across_runs_the_band_is_said_to_be_the_runs_spread(tmp_path):
    runs = [make_run(tmp_path / "a"), make_run(tmp_path / "b")]
    fig = learning_curves_figure(runs)
    labels = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert labels[-1] == "min-max over runs" and "n = 10" in fig.axes[1].get_ylabel()
    assert np.isclose(sorted(vertical_lines(fig.axes[0]))[0][0], 5024)


def test_the_gif_has_a_legend_and_names_the_policy(tmp_path):
    from etsac.baselines import APFGains, APFPolicy
    from etsac.evaluation.rollout import evaluation_env, rollout
    from etsac.plotting.animation import gif_frames, save_episode_gif
    from etsac.sim import scenario_config

    scenario = scenario_config("dynamic2d", max_steps=30)
    env = evaluation_env(scenario, 1, seed=2)
    episodes = rollout(env, APFPolicy(env.cfg, APFGains()), record_obstacles=True, names=["seed-2"])
    fig, animate = gif_frames(episodes, scenario, 0, policy="APF")
    ax = fig.axes[0]
    assert ax.get_title().startswith("APF on dynamic2d / seed-2: ")
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[:2] == ["path so far", "vehicle"] and "target" in labels and "static obstacle" in labels
    assert any(label.startswith("moving obstacle") for label in labels)  # dynamic2d has moving obstacles
    animate(int(episodes.length[0]))
    path = save_episode_gif(episodes, scenario, tmp_path / "e.gif", frames=3, policy="APF")
    assert path.read_bytes()[:6] in (b"GIF87a", b"GIF89a")


def test_the_training_figure_puts_its_lines_where_the_curves_do(tmp_path):
    from etsac.plotting.training import training_signals_figure
    from tests.plotting.test_plot import _train_csv

    run = tmp_path / "run"
    _train_csv(run, [(100, 0, 0.0, None, None, None), (200, 1, 0.2, 0.01, 1.2, -0.1), (300, 1, 0.8, 0.005, -0.5, 0.3)])
    (run / "train.log").write_text("learning started at C = 160 (|D| = 160)\nresuming outputs/run at C = 250\n")
    fig = training_signals_figure([run])
    lines = {(line.get_xdata()[0], line.get_color(), line.get_linestyle()) for line in fig.axes[0].lines[3:]}
    assert lines == {(160, "red", "-"), (250, "0.35", "--")}
    (run / "train.log").unlink()  # no log: the first train.csv row with learning_started = 1
    assert {line.get_xdata()[0] for line in training_signals_figure([run]).axes[0].lines[3:]} == {200}
