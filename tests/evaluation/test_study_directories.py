"""A study directory is taken wherever a run directory is: ``evaluate run=<study>`` says in one
sentence to use ``sweep=`` (or one learner), ``sweep=<study>`` evaluates its learners, ``plot
curves <study>`` draws them."""

from __future__ import annotations

import json

import yaml

from etsac.command_line import run_cli
from etsac.evaluate import main as evaluate_main
from etsac.evaluation.aggregate import find_runs
from etsac.plot import main as plot_main
from etsac.run_directory import study_learners
from tests.evaluation.test_aggregate import fake_run


def make_study(folder, seeds=(0, 1)):
    folder.mkdir(parents=True)
    learners = [f"seed{s}" for s in seeds]
    (folder / "study.yaml").write_text(
        yaml.safe_dump({"format": "etsac-study-v1", "seeds": list(seeds), "learners": learners})
    )
    (folder / "checkpoints").mkdir()
    (folder / "checkpoints" / "study.pt").write_bytes(b"")
    (folder / "config.yaml").write_text("seeds: [0, 1]\nscenario:\n  name: static2d\n")
    for seed, name in zip(seeds, learners):
        fake_run(folder / name, "static2d", seed, ["scenario=static2d", f"seed={seed}"])
    return folder


def test_the_learners_are_found_through_study_yaml(tmp_path):
    study = make_study(tmp_path / "study")
    assert study_learners(study) == [study / "seed0", study / "seed1"]
    assert study_learners(tmp_path) is None
    assert find_runs(tmp_path) == [study / "seed0", study / "seed1"]  # the study itself is no run


def test_evaluate_run_of_a_study_points_to_sweep_in_one_sentence(tmp_path, capsys):
    study = make_study(tmp_path / "study")
    for which in ([], ["which=best"]):
        assert run_cli(evaluate_main, [f"run={study}", *which]) == 2
        err = capsys.readouterr().err
        assert err == (
            f"error: '{study}' is a study directory (2 learners: seed0, seed1), not a run directory: "
            f"evaluate every learner with sweep={study}, or one with run={study / 'seed0'}.\n"
        )
    assert run_cli(plot_main, ["trajectory", f"run={study}"]) == 2
    assert f"pick one with run={study / 'seed0'}." in capsys.readouterr().err


def test_a_sweep_of_a_study_evaluates_its_learners(tmp_path, capsys):
    study = make_study(tmp_path / "study")
    assert run_cli(evaluate_main, [f"sweep={study}", "episodes=2"]) == 0
    out = capsys.readouterr().out
    assert out.count("evaluating") == 2 and "skipping" not in out
    groups = json.loads((study / "aggregate" / "aggregate.json").read_text())["groups"]
    assert [(g["group"], g["seeds"]) for g in groups] == [("scenario=static2d", [0, 1])]


def test_plot_curves_of_a_study_draws_its_learners(tmp_path, capsys):
    study = make_study(tmp_path / "study")
    assert run_cli(plot_main, ["curves", str(study)]) == 0
    assert (study / "figures" / "learning_curves.png").is_file()
    from etsac.plotting.curves import learning_curves_figure

    fig = learning_curves_figure(study_learners(study))
    assert fig.axes[0].get_legend().get_texts()[0].get_text().startswith("static2d, seeds 0, 1")
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "study.yaml").write_text("learners: [seed0]\n")
    assert run_cli(plot_main, ["curves", str(empty), f"out={tmp_path / 'e.png'}"]) == 2
    assert "has no learner folder yet" in capsys.readouterr().err
