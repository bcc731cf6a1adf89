"""etsac.run_directory: the run directory's names, what a run and a study are, which checkpoint a
run stands for, and the study checkpoint's reader (no training here: files written by hand)."""

from __future__ import annotations

import pytest
import torch
import yaml

from etsac import run_directory as files
from etsac.checkpoint import CheckpointError


def make_run(path, checkpoints=("latest.pt", "best.pt")):
    (path / "checkpoints").mkdir(parents=True)
    (path / "config.yaml").write_text("seed: 0\n")
    for name in checkpoints:
        torch.save({"format": "etsac-checkpoint-v1", "counters": {"step": 10}}, path / "checkpoints" / name)
    return path


def test_the_names_are_the_files_a_run_writes():
    assert (files.CHECKPOINTS, files.LATEST, files.BEST) == ("checkpoints", "latest.pt", "best.pt")
    assert (files.CONFIG, files.EVAL_CSV, files.TRAIN_CSV, files.SELECTION_CSV) == (
        "config.yaml",
        "eval.csv",
        "train.csv",
        "selection.csv",
    )
    assert (files.STUDY_FILE, files.STUDY_CHECKPOINT, files.learner_folder(3)) == ("study.yaml", "study.pt", "seed3")


def test_checkpoint_of_a_run_is_its_latest_unless_best_is_asked_for(tmp_path):
    run = make_run(tmp_path / "run")
    assert files.checkpoint_of(run) == run / "checkpoints" / "latest.pt"
    assert files.checkpoint_of(run, "best") == run / "checkpoints" / "best.pt"
    loose = run / "checkpoints" / "best.pt"
    assert files.checkpoint_of(loose) == loose and files.checkpoint_of(loose, "latest") == loose  # a file is itself
    assert files.run_of_checkpoint(loose) == run.resolve()
    assert files.run_of_checkpoint(tmp_path / "elsewhere.pt") is None
    with pytest.raises(ValueError, match="which must be 'best' or 'latest', got 'final'"):
        files.checkpoint_of(run, "final")


def test_what_a_run_and_a_study_are(tmp_path):
    run = make_run(tmp_path / "run")
    assert files.is_run(run) and files.holds_run(run) and not files.is_study(run)
    started = tmp_path / "started"  # an eval.csv before the first checkpoint: not a run yet, but taken
    started.mkdir()
    (started / "eval.csv").write_text("step\n0\n")
    assert not files.is_run(started) and files.holds_run(started)
    assert not files.holds_run(tmp_path / "empty")
    study = tmp_path / "study"
    study.mkdir()
    record = {"format": "etsac-study-v1", "seeds": [4, 2], "learners": ["seed4", "seed2"]}
    (study / "study.yaml").write_text(yaml.safe_dump(record))
    assert files.is_study(study) and files.holds_run(study) and not files.is_run(study)
    assert files.learner_dirs(study) == [study / "seed4", study / "seed2"]
    assert files.resume_checkpoint(study) == study / "checkpoints" / "study.pt"
    assert files.resume_checkpoint(run) == run / "checkpoints" / "latest.pt"
    assert files.resume_checkpoint(tmp_path / "missing") == tmp_path / "missing" / "checkpoints" / "latest.pt"


def test_the_study_checkpoint_is_read_by_the_one_reader(tmp_path):
    with pytest.raises(CheckpointError, match="no study checkpoint at .*study.pt; resume needs a study directory"):
        files.read_study_checkpoint(tmp_path)
    path = tmp_path / "checkpoints" / "study.pt"
    path.parent.mkdir()
    torch.save({"format": "etsac-checkpoint-v1"}, path)
    with pytest.raises(CheckpointError, match="is not an etsac-study-v1 checkpoint"):
        files.read_study_checkpoint(tmp_path)
    path.write_bytes(b"torn")
    with pytest.raises(CheckpointError, match="cannot be read"):
        files.read_study_checkpoint(tmp_path)
    torch.save({"format": "etsac-study-v1", "seeds": [0]}, path)
    with pytest.raises(CheckpointError, match="has no 'learners' entry"):
        files.read_study_checkpoint(tmp_path)
    torch.save({"format": "etsac-study-v1", "seeds": [0], "learners": [{"step": 1}]}, path)
    assert files.read_study_checkpoint(tmp_path)["learners"] == [{"step": 1}]


def test_an_unreadable_latest_checkpoint_is_a_reason_not_an_error(tmp_path):
    run = make_run(tmp_path / "run", checkpoints=())
    assert files.run_state(run) == "no checkpoints/latest.pt yet"
    (run / "checkpoints" / "latest.pt").write_bytes(b"torn")
    assert files.run_state(run).startswith("checkpoint ") and "cannot be read" in files.run_state(run)
    assert not files.finished(run)
