"""Outputs that cannot be written or drawn are refused before any work, with one sentence naming them:
``evaluate out=``, ``plot out=`` / ``gif=`` and ``plot dpi=``; the probe behind them leaves nothing."""

from __future__ import annotations

import pytest

from etsac.atomic import output_problem
from etsac.command_line import run_cli
from etsac.evaluate import main as evaluate_main
from etsac.plot import main as plot_main
from etsac.plotting.figure_limits import LARGEST_FIGURE_INCHES, dpi_problem, max_dpi


def one_error(main, argv, capsys):
    assert run_cli(main, argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    return err


def test_output_problem_by_what_is_in_the_way(tmp_path):
    (tmp_path / "file").write_text("x")
    assert output_problem(tmp_path / "new" / "deeper", folder=True) is None
    assert output_problem(tmp_path / "file", folder=True) == f"'{tmp_path / 'file'}' is a file, not a folder"
    assert output_problem(tmp_path / "file" / "a.png") == f"'{tmp_path / 'file'}' is a file, not a folder"
    assert output_problem(tmp_path) == f"'{tmp_path}' is a folder, not a file"
    assert output_problem("/proc/etsac/x", folder=True).startswith("no file can be created in '/proc'")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]  # the probe is gone, nothing created


@pytest.fixture()
def no_episodes(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("episodes ran before the output was checked")

    monkeypatch.setattr("etsac.evaluation.policy_evaluation.iter_episodes", refuse)
    monkeypatch.setattr("etsac.evaluation.grid_evaluation.iter_episodes", refuse)


def test_evaluate_refuses_an_unusable_out_before_the_episodes(tmp_path, capsys, no_episodes):
    (tmp_path / "taken").write_text("x")
    base = ["policy=apf", "scenario=static2d", "episodes=2"]
    err = one_error(evaluate_main, base + [f"out={tmp_path / 'taken'}"], capsys)
    assert err == (
        f"error: out={tmp_path / 'taken'} cannot be written: '{tmp_path / 'taken'}' is a file, not a folder; "
        "give another out=<folder>.\n"
    )
    err = one_error(evaluate_main, base + ["out=/proc/etsac"], capsys)
    assert "out=/proc/etsac cannot be written: no file can be created in '/proc'" in err
    grid = base + ["grid.scenario.sensing.rho_max=4,6", f"out={tmp_path / 'taken' / 'g'}"]
    assert "is a file, not a folder" in one_error(evaluate_main, grid, capsys)


def test_a_sweep_refuses_an_unusable_out(tmp_path, capsys):
    (tmp_path / "taken").write_text("x")
    err = one_error(evaluate_main, [f"sweep={tmp_path}", f"out={tmp_path / 'taken'}"], capsys)
    assert "cannot be written: " in err and "is a file, not a folder" in err


def test_plot_refuses_unusable_files_formats_and_resolutions(run_dir, tmp_path, capsys):
    err = one_error(plot_main, ["curves", str(run_dir), "out=/proc/etsac.png"], capsys)
    assert "out=/proc/etsac.png cannot be written: no file can be created in '/proc'" in err
    err = one_error(plot_main, ["curves", str(run_dir), f"out={tmp_path}"], capsys)
    assert f"'{tmp_path}' is a folder, not a file; give another out=<file>." in err
    err = one_error(plot_main, ["curves", str(run_dir), f"out={tmp_path / 'c.docx'}"], capsys)
    assert "has suffix '.docx'; a figure is written as one of" in err and ".png" in err
    err = one_error(plot_main, ["curves", str(run_dir), "dpi=100000", f"out={tmp_path / 'c.png'}"], capsys)
    assert "dpi=100000 is more than fits" in err and "at most dpi=" in err and "GiB of memory available" in err
    assert "dpi must be at least 1, got 0." in one_error(plot_main, ["training", str(run_dir), "dpi=0"], capsys)
    err = one_error(plot_main, ["trajectory", "policy=apf", "scenario=static2d", "gif=/proc/a.gif"], capsys)
    assert "gif=/proc/a.gif cannot be written" in err
    assert list(tmp_path.iterdir()) == []


def test_the_dpi_bound_is_what_fits_in_memory():
    width, height = LARGEST_FIGURE_INCHES
    memory = 4 * 2**30  # 4 GiB: sqrt(4 GiB / (4 B * 13 * 8.5 in^2)) = 3117 dpi
    assert max_dpi(memory) == int((memory / (4 * width * height)) ** 0.5) == 3117
    assert dpi_problem(3117, memory) is None and "at most dpi=3117 fits in the 4.0 GiB" in dpi_problem(3118, memory)
    assert max_dpi(2**60) == int((2**23 - 1) / width)  # Agg's side limit where memory is no bound


def test_outputs_with_no_run_go_under_the_ignored_outputs_folder(run_dir, tmp_path, capsys, monkeypatch):
    from pathlib import Path

    ignored = (Path(__file__).resolve().parents[2] / ".gitignore").read_text().split()
    assert "outputs/" in ignored
    monkeypatch.chdir(tmp_path)
    assert run_cli(evaluate_main, ["policy=apf", "scenario=static2d", "episodes=2", "scenario.max_steps=40"]) == 0
    summary = tmp_path / "outputs" / "evaluation" / "apf-static2d"
    assert [p.name for p in summary.iterdir()][0].startswith("2ep-seed0-o")  # the override's digest
    other = tmp_path / "other_run"
    other.mkdir()
    (other / "eval.csv").write_text((run_dir / "eval.csv").read_text())
    assert run_cli(plot_main, ["curves", str(run_dir), str(other)]) == 0
    assert (tmp_path / "outputs" / "figures" / "learning_curves.png").is_file()
    assert run_cli(plot_main, ["curves", str(other)]) == 0  # one run: its own figures/ folder
    assert (other / "figures" / "learning_curves.png").is_file()
    capsys.readouterr()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["other_run", "outputs"]  # nothing in the current folder
