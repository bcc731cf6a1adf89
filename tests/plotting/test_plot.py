"""Figures render headless to real PNG/GIF files; the curve aggregation and the drawn elements
are what docs/evaluation.md says."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from etsac.baselines import APFPolicy
from etsac.command_line import run_cli
from etsac.evaluation.rollout import evaluation_env, rollout
from etsac.plot import main
from etsac.plotting.curves import aggregate, learning_start, read_eval_csv
from etsac.plotting.trajectory import trajectory_figure
from etsac.sim import scenario_config
from tests.run_files import write_eval_csv

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def assert_png(path, min_bytes=10_000):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > min_bytes, (path, len(data))


def plot(argv, capsys):
    code = run_cli(main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_curves_of_one_run(run_dir, tmp_path, capsys):
    code, out, _ = plot(["curves", str(run_dir), "--out", str(tmp_path / "c.png")], capsys)
    assert code == 0 and "wrote" in out
    assert_png(tmp_path / "c.png")


def test_curves_of_several_runs_aggregated_and_separate(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    write_eval_csv(a / "eval.csv", [0, 10, 20, 30], [-3.0, -2.0, -1.0, -0.5], spread=0.5, learning_from=10)
    write_eval_csv(b / "eval.csv", [0, 10, 20], [-2.0, -2.5, -0.8], spread=1.0, learning_from=20)
    agg = aggregate([read_eval_csv(a), read_eval_csv(b)])
    assert agg["step"].tolist() == [0, 10, 20]  # the steps both runs evaluated
    assert np.allclose(agg["return_mean"], [-2.5, -2.25, -0.9])
    assert np.allclose(agg["return_low"], [-3.5, -3.5, -1.8])  # min over runs of return_min
    assert np.allclose(agg["return_high"], [-1.0, -1.5, 0.2])  # max over runs of return_max
    assert learning_start(read_eval_csv(a)) == 10 and learning_start(read_eval_csv(b)) == 20
    for extra in ([], ["--separate", "labels=seed0,seed1"]):
        out = tmp_path / f"agg{len(extra)}.png"
        assert plot(["curves", str(a), str(b), f"out={out}", *extra], capsys)[0] == 0
        assert_png(out)


def test_curves_errors(tmp_path, capsys):
    code, _, err = plot(["curves", str(tmp_path), "--out", str(tmp_path / "x.png")], capsys)
    assert code == 2 and "eval.csv" in err and "does not exist" in err
    code, _, err = plot(["curves", "--out", str(tmp_path / "x.png")], capsys)
    assert code == 2 and "at least one run directory" in err
    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    write_eval_csv(tmp_path / "a" / "eval.csv", [0, 10], [-1, -1])
    write_eval_csv(tmp_path / "b" / "eval.csv", [5, 15], [-1, -1])
    code, _, err = plot(["curves", str(tmp_path / "a"), str(tmp_path / "b")], capsys)
    assert code == 2 and "share no evaluation step" in err
    assert plot(["bars"], capsys)[0] == 2


def test_curves_refuse_mixed_scenarios_and_mismatched_labels(tmp_path, capsys):
    for name, scenario in (("s", "static2d"), ("d", "dynamic2d")):
        (tmp_path / name).mkdir()
        write_eval_csv(tmp_path / name / "eval.csv", [0, 10], [-1, -1])
        (tmp_path / name / "config.yaml").write_text(f"scenario:\n  name: {scenario}\n")
    s, d, out = str(tmp_path / "s"), str(tmp_path / "d"), f"out={tmp_path / 'x.png'}"
    code, _, err = plot(["curves", s, d, out], capsys)
    assert code == 2 and "different scenarios (dynamic2d, static2d)" in err and err.count("\n") == 1
    assert plot(["curves", s, d, out, "--separate"], capsys)[0] == 0  # one curve each: allowed
    code, _, err = plot(["curves", s, out, "labels=a,b"], capsys)
    assert code == 2 and "labels has 2 names for 1 curve(s)" in err
    code, _, err = plot(["curves", s, d, out, "--separate", "labels=a"], capsys)
    assert code == 2 and "1 names for 2 curve(s)" in err


def _legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_curves_are_labelled_by_scenario_seed_and_preset(tmp_path):
    from etsac.plotting.curves import learning_curves_figure

    runs = []
    for seed in (0, 1):
        run = tmp_path / "12-53-15" / str(seed)  # a time folder says nothing; the config does
        run.mkdir(parents=True)
        write_eval_csv(run / "eval.csv", [0, 10], [-1.0, -0.5])
        (run / "config.yaml").write_text(f"seed: {seed}\npreset: safe\nscenario:\n  name: dynamic2d\n")
        runs.append(run)
    fig = learning_curves_figure(runs)
    ax = fig.axes[0]
    assert ax.get_title() == "dynamic2d: evaluation return during training"
    assert _legend_texts(ax)[0] == "dynamic2d, seeds 0, 1, preset=safe: mean return"
    fig = learning_curves_figure(runs, separate=True)
    assert [t for t in _legend_texts(fig.axes[0]) if t.endswith("mean return")] == [
        "dynamic2d, seed 0, preset=safe: mean return",
        "dynamic2d, seed 1, preset=safe: mean return",
    ]
    bare = tmp_path / "run_a"
    bare.mkdir()
    write_eval_csv(bare / "eval.csv", [0, 10], [-1.0, -0.5])
    fig = learning_curves_figure([bare])  # no config.yaml: the directory name, a plain title
    assert _legend_texts(fig.axes[0])[0] == "run_a: mean return"
    assert fig.axes[0].get_title() == "Evaluation return during training"
    twins = [tmp_path / "x" / "a", tmp_path / "x" / "b"]
    for run in twins:  # the same scenario, seed and preset: the folder names tell them apart
        run.mkdir(parents=True)
        write_eval_csv(run / "eval.csv", [0, 10], [-1.0, -0.5])
        (run / "config.yaml").write_text("seed: 0\nscenario:\n  name: static2d\n")
    texts = _legend_texts(learning_curves_figure(twins, separate=True).axes[0])
    assert "static2d, seed 0 (a): mean return" in texts and "static2d, seed 0 (b): mean return" in texts


def test_trajectory_legend_below_the_axes_title_names_the_policy(run_dir):
    from etsac.evaluation.sources import policy_source
    from etsac.plot import policy_name
    from etsac.policy import load_policy

    cfg = scenario_config("dynamic2d", max_steps=30)
    episodes = rollout(evaluation_env(cfg, 1, seed=1), APFPolicy(cfg), record_obstacles=True)
    fig = trajectory_figure(episodes, cfg, policy="APF")
    assert fig.axes[0].get_legend() is None and len(fig.legends) == 1  # outside the axes, off the path
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert r"detection range $\rho_{\max}$" in texts and r"unsafe area $\rho_c + \rho_s$" in texts
    assert not any("rho_max" in t for t in texts)
    assert fig.get_suptitle().startswith("APF on dynamic2d / random-0:\n")
    assert trajectory_figure(episodes, cfg).get_suptitle().startswith("dynamic2d / random-0: ")  # no policy: one line

    def name(*argv, apf=None):
        values = {
            "run": None,
            "checkpoint": None,
            "which": "latest",
            "policy": None,
            "model": None,
            "scenario": None,
            "disturbance": None,
        }
        values.update(a.split("=", 1) for a in argv)
        return policy_name(policy_source(values, set(), {}, apf or {}, load=load_policy), apf)

    assert name("policy=apf", "scenario=static2d") == "APF"
    assert name("policy=apf", "scenario=static2d", apf={"repulsion": 2}) == "APF (repulsion=2)"
    assert name("policy=random", "scenario=static2d") == "random policy"
    assert name(f"run={run_dir}") == f"SAC {run_dir.parent.name}/{run_dir.name} latest.pt"
    assert name(f"run={run_dir}", "which=best").endswith(" best.pt")


def test_trajectory_of_a_sweep_directory_points_to_one_of_its_runs(tmp_path, capsys):
    from tests.run_files import write_checkpoint

    sweep = tmp_path / "multirun"
    write_checkpoint(sweep / "0" / "checkpoints" / "latest.pt", "static2d")
    (sweep / "0" / "config.yaml").write_text("seed: 0\n")
    code, _, err = plot(["trajectory", f"run={sweep}"], capsys)
    assert code == 2 and f"'{sweep}' is a sweep directory (1 run below it)" in err and f"run={sweep / '0'}" in err
    assert "sweep=" not in err  # etsac.plot has no sweep=


def test_trajectory_2d_with_gif(tmp_path, capsys):
    png, gif = tmp_path / "t.png", tmp_path / "t.gif"
    code, out, _ = plot(
        ["trajectory", "policy=apf", "scenario=dynamic2d", "seed=1", "--out", str(png), "--gif", str(gif), "frames=6"],
        capsys,
    )
    assert code == 0 and "apf on dynamic2d / seed-1" in out
    assert_png(png)
    data = gif.read_bytes()
    assert data[:6] == b"GIF89a" and len(data) > 5_000


def test_trajectory_3d_of_a_run_and_of_a_layout(run_dir, tmp_path, capsys):
    png = tmp_path / "t3.png"
    assert (
        plot(["trajectory", "policy=random", "scenario=static3d", "scenario.max_steps=40", f"out={png}"], capsys)[0]
        == 0
    )
    assert_png(png)
    png = tmp_path / "run.png"
    assert plot(["trajectory", f"run={run_dir}", "scenario.max_steps=40", f"out={png}"], capsys)[0] == 0
    assert_png(png)
    suite = tmp_path / "s.yaml"
    suite.write_text(
        "layouts:\n  - {name: one, dim: 2, start: {position: [10, 25], heading: 0}, target: {center: [40, 25]},"
        " obstacles: [{center: [25, 25], radius: 3}]}\n"
    )
    code, out, _ = plot(
        [
            "trajectory",
            "policy=apf",
            "scenario=static2d",
            f"layouts={suite}",
            "layout=one",
            f"out={tmp_path / 'l.png'}",
        ],
        capsys,
    )
    assert code == 0 and "static2d / one: success" in out
    code, _, err = plot(["trajectory", "policy=apf", "scenario=static2d", f"layouts={suite}", "layout=two"], capsys)
    assert code == 2 and "layout 'two' is not in" in err


def test_trajectory_figure_draws_the_paper_elements():
    cfg = scenario_config("dynamic2d")
    episodes = rollout(evaluation_env(cfg, 1, seed=1), APFPolicy(cfg), record_obstacles=True)
    fig = trajectory_figure(episodes, cfg, markers=5)
    ax = fig.axes[0]
    green = [p for p in ax.patches if p.get_edgecolor()[:3] == (0.0, 0.5019607843137255, 0.0) and not p.get_fill()]
    assert len(green) == 5 and all(p.radius == cfg.sensing.rho_max for p in green)  # detection range
    unsafe = [p for p in ax.patches if getattr(p, "radius", None) == cfg.sensing.rho_c + cfg.sensing.rho_s]
    assert len(unsafe) == 5
    arrows = [p for p in ax.patches if type(p).__name__ == "FancyArrowPatch"]
    assert len(arrows) == cfg.layout.num_moving  # one direction arrow per moving obstacle
    cfg3 = scenario_config("static3d", max_steps=20)
    fig3 = trajectory_figure(rollout(evaluation_env(cfg3, 1), APFPolicy(cfg3), record_obstacles=True), cfg3)
    assert [a.name for a in fig3.axes] == ["3d", "3d"]  # two viewpoints
    assert fig3.axes[0].elev != fig3.axes[1].elev


def test_plot_module_runs_as_a_program(run_dir, tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "etsac.plot", "curves", str(run_dir), "--out", "c.png"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    assert_png(tmp_path / "c.png")


@pytest.mark.parametrize("argv", [["trajectory"], ["trajectory", "policy=apf", "scenario=static2d", "layout=x"]])
def test_trajectory_usage_errors(argv, capsys):
    code, _, err = plot(argv, capsys)
    assert code == 2 and err.startswith("error: ")


def _train_csv(run, rows):
    """A train.csv with the columns ``plot training`` reads (others left out) and a config.yaml."""
    from etsac.plotting.training import COLUMNS

    run.mkdir(parents=True, exist_ok=True)
    lines = [",".join(COLUMNS)]
    for step, started, success, alpha, entropy, q in rows:
        values = [step, started, success, 1 - success, 0.0, 0.0, alpha, entropy, q]
        lines.append(",".join("" if v is None else str(v) for v in values))
    (run / "train.csv").write_text("\n".join(lines) + "\n")
    (run / "config.yaml").write_text("agent:\n  target_entropy: -0.5\n")


def test_training_signals_of_two_runs(tmp_path, capsys):
    from etsac.plotting.training import read_train_csv

    a, b = tmp_path / "a", tmp_path / "b"
    _train_csv(a, [(100, 0, 0.0, None, None, None), (200, 1, 0.2, 0.01, 1.2, -0.1), (300, 1, 0.8, 0.005, -0.5, 0.3)])
    _train_csv(b, [(100, 0, 0.0, None, None, None), (200, 1, 0.5, 0.02, 0.9, 0.0)])
    data = read_train_csv(a)
    assert np.isnan(data["sac/alpha"][0]) and data["sac/alpha"][2] == 0.005  # no update yet: empty cells
    out = tmp_path / "signals.png"
    assert run_cli(main, ["training", str(a), str(b), "labels=x,y", f"--out={out}"]) == 0
    assert out.stat().st_size > 10_000 and "wrote" in capsys.readouterr().out


def test_training_signals_errors(tmp_path, capsys):
    a = tmp_path / "a"
    _train_csv(a, [(100, 1, 0.5, 0.01, 0.1, 0.0)])
    for argv, needle in (
        (["training"], "at least one run"),
        (["training", str(tmp_path / "none")], "does not exist"),
        (["training", str(a), "labels=x,y"], "2 names for 1 runs"),
        (["training", str(tmp_path)], "train.csv"),
    ):
        assert run_cli(main, argv) == 2
        assert needle in capsys.readouterr().err
