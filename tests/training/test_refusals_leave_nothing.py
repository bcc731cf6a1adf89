"""A refused training says why in one sentence and leaves nothing it created; a folder that existed stays."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
import yaml

from etsac import run_directory as files
from etsac.train import check_overrides, run_training
from etsac.training import fits
from etsac.training.config import ConfigError
from etsac.training.made_folders import only_hydra_files, outermost_new, remove_made

from .conftest import TINY, run_train, tiny_config, train_env, train_here

OLD_STUDY = Path(__file__).parent / "data" / "study-41ceac3.pt"  # a finished study at C = 80 of total_steps=80


def listing(root: Path) -> dict[str, bytes]:
    """Every file under ``root`` with its bytes, and every folder (as b"")."""
    return {str(p.relative_to(root)): (p.read_bytes() if p.is_file() else b"") for p in sorted(root.rglob("*"))}


@pytest.mark.parametrize(
    "argv, sentence",
    [
        (["agent.gamma=1.5"], "agent: gamma must be in (0, 1], got 1.5."),
        (["seeds=[]"], "seeds must list at least one seed"),
        (["max_minutes=-1"], "max_minutes must be 0 (no budget) or a positive number of minutes, got -1.0."),
        (["seed=-1"], "seed must be a non-negative integer, got -1."),
        (["seeds=0"], "seeds: expected a list, got 0 (write a list, e.g. seeds=[0], or seed=0 for one run)"),
        (["scenario.layout.num_static=100000"], "at most 198 static ones fit beside the moving ones"),
        (
            ["agent.buffer_capacity=100000000000", "agent.learning_starts=1000"],
            "replay buffer(s) of agent.buffer_capacity=100,000,000,000",
        ),
        (["hydra.run.dir=/proc/x"], "hydra.run.dir=/proc/x cannot hold the run: no file can be created in '/proc'"),
        (["-m", "seed=0,1", "hydra.sweep.dir=/proc/x"], "hydra.sweep.dir=/proc/x cannot hold the run"),
    ],
)
def test_a_refusal_before_hydra_starts_is_one_sentence_and_makes_nothing(tmp_path, monkeypatch, argv, sentence):
    monkeypatch.chdir(tmp_path)
    problem = check_overrides(argv)
    assert problem is not None and sentence in problem, problem
    assert problem.startswith("etsac.train: ") and len(problem.splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_cuda_without_a_device_and_a_file_as_run_directory_are_refused_up_front(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert check_overrides(["device=cuda"]) == (
        "etsac.train: device=cuda was asked for but torch sees no CUDA device; use device=cpu."
    )
    (tmp_path / "a-file").write_text("mine")
    assert check_overrides(["hydra.run.dir=a-file"]) == (
        "etsac.train: hydra.run.dir=a-file cannot hold the run: 'a-file' is a file, not a folder; give a folder "
        "you can write to (hydra.run.dir=<folder>)."
    )
    assert listing(tmp_path) == {"a-file": b"mine"}


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_a_refused_run_and_a_refused_sweep_leave_no_folder(tmp_path):
    done = run_train(["agent.gamma=1.5"], tmp_path)
    assert done.returncode == 1 and done.stderr.strip() == "etsac.train: agent: gamma must be in (0, 1], got 1.5."
    assert list(tmp_path.iterdir()) == []
    # a sweep is composed job by job inside Hydra: each refused job's folder goes, then the empty sweep folder
    done = run_train(["-m", "agent.gamma=1.5,2"], tmp_path)
    assert done.returncode == 1 and "etsac.train: agent: gamma must be in (0, 1], got 1.5." in done.stderr
    assert list(tmp_path.iterdir()) == []
    # a sweep folder that existed stays, with what it held; only the refused jobs' folders go
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("kept")
    done = run_train(["-m", "agent.gamma=1.5,2", f"hydra.sweep.dir={mine}"], tmp_path)
    assert done.returncode == 1
    assert {p: v for p, v in listing(tmp_path).items() if p != "mine/multirun.yaml"} == {
        "mine": b"",
        "mine/notes.txt": b"kept",
    }


def old_study(root: Path) -> Path:
    study = root / "study"
    (study / "checkpoints").mkdir(parents=True)
    shutil.copy(OLD_STUDY, files.study_checkpoint(study))
    record = {"format": files.STUDY_FORMAT, "seeds": [0, 1], "learners": ["seed0", "seed1"]}
    (study / files.STUDY_FILE).write_text(yaml.safe_dump(record, sort_keys=False))
    return study


def test_a_refused_resume_and_a_resume_with_nothing_left_leave_the_run_as_it_was(tmp_path):
    study = old_study(tmp_path)
    before = listing(tmp_path)
    # refused inside Hydra (the checkpoint's config decides): the resume's Hydra files and log go again
    done = train_here([f"resume={study}", "agent.gamma=0.5"], tmp_path)
    assert done.returncode == 1
    assert done.stderr.strip() == (
        f"etsac.train: agent.gamma cannot be changed when resuming {study} (it would change what is learnt); only "
        "total_steps, max_minutes, checkpoint_every, select_episodes, select_metric, save_buffer, torch_threads, "
        "compile_env, device, tensorboard, figure_every, progress, progress_interval_s can. Start a new run to "
        "change it."
    )
    assert listing(tmp_path) == before
    # its budget is spent: said in one sentence, exit 0, nothing written (not 16 more steps)
    done = train_here([f"resume={study}"], tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stderr.strip() == (
        f"etsac.train: {study} has nothing left to train: it reached total_steps=80 at C = 80; nothing was "
        f"written (raise total_steps or max_minutes to train further, e.g. resume={study} total_steps=160)."
    )
    assert listing(tmp_path) == before


@pytest.mark.slow
def test_ctrl_c_while_layouts_are_sampled_stops_within_two_seconds_and_keeps_nothing(tmp_path):
    # no layout can be drawn (every obstacle would lie at the segment's middle, within the start
    # clearance), and the sampler would try for 10^8 rounds
    layout = [
        "scenario.layout.placement=corridor",
        "scenario.layout.corridor_halfwidth=0",
        "scenario.layout.corridor_span=[0.5,0.5]",
        "scenario.layout.start_clearance=20",
        "scenario.layout.max_attempts=100000000",
    ]
    process = subprocess.Popen(
        [sys.executable, "-m", "etsac.train", *TINY, *layout],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=train_env(),
    )
    deadline = time.monotonic() + 120
    while not list(tmp_path.glob("outputs/*/*/train.log")) and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(2.0)  # well inside the sampling by now
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert time.monotonic() - sent < 2.0
    assert process.returncode == 130
    assert err.strip() == "etsac.train: stopped by SIGINT while the run was being built; nothing was trained or kept."
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "overrides, run_dir, sentence",
    [
        ("a string", None, "overrides must be a list of key=value strings, got the string 'a string'; write ['a', "),
        ([1, 2], None, "overrides must be a list of key=value strings such as ['scenario=dynamic2d'], got [1, 2]."),
        (TINY, 5, "run_dir must be a path (a str or a pathlib.Path), got int 5."),
        (TINY, "a-file/run", "cannot hold the run: 'a-file' is a file, not a folder; give a folder you can write to."),
        (TINY, "/proc/x", "run_dir='/proc/x' cannot hold the run: no file can be created in '/proc'"),
        (TINY + ["agent.gamma=1.5"], "run", "agent: gamma must be in (0, 1], got 1.5."),
    ],
)
def test_run_training_refuses_unusable_arguments_before_any_work(tmp_path, monkeypatch, overrides, run_dir, sentence):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a-file").write_text("mine")
    with pytest.raises(ConfigError) as refused:
        run_training(overrides, run_dir=run_dir)
    assert sentence in str(refused.value)
    assert listing(tmp_path) == {"a-file": b"mine"}


def test_made_folders_are_removed_up_to_the_first_that_existed(tmp_path):
    run_dir = tmp_path / "outputs" / "day" / "time"
    outermost = outermost_new(run_dir)
    assert outermost == tmp_path / "outputs"
    (run_dir / ".hydra").mkdir(parents=True)
    (run_dir / "train.log").write_text("")
    other = tmp_path / "outputs" / "day" / "another-run"
    other.mkdir()
    remove_made(run_dir, outermost)
    assert not run_dir.exists() and other.is_dir()  # the day's folder holds another run: it stays
    remove_made(other, outermost_new(tmp_path / "outputs" / "x"))  # outputs/ existed by then: it stays
    assert sorted(p.name for p in tmp_path.iterdir()) == ["outputs"] and not list((tmp_path / "outputs").rglob("*x"))
    assert outermost_new(tmp_path) is None
    remove_made(tmp_path, None)  # an existing folder is never removed
    assert tmp_path.is_dir()


def test_only_a_job_folder_of_hydra_files_counts_as_refused(tmp_path):
    job = tmp_path / "0"
    (job / ".hydra").mkdir(parents=True)
    for name in ("config.yaml", "hydra.yaml", "overrides.yaml"):
        (job / ".hydra" / name).write_text("")
    (job / "train.log").write_text("")
    assert only_hydra_files(job, "train.log")
    (job / "eval.csv").write_text("step\n")
    assert not only_hydra_files(job, "train.log")


def test_a_run_that_cannot_fit_in_memory_is_refused_with_the_bound(monkeypatch):
    cfg = tiny_config("num_envs=4", "agent.buffer_capacity=1000", "agent.learning_starts=100")
    row = 4 * (2 * 17 + 2 + 1) + 2  # s, s' (17 floats each in 2D), a (2), r, and the two flags
    assert fits.buffer_bytes(cfg) == 1000 * row
    assert fits.simulator_bytes(cfg) == 4 * 6 * fits.SIM_BYTES_PER_PAIR
    monkeypatch.setattr(fits, "free_memory", lambda device: fits.buffer_bytes(cfg) + fits.simulator_bytes(cfg))
    assert fits.memory_problem(cfg) is None
    monkeypatch.setattr(fits, "free_memory", lambda device: 2**30)
    study = tiny_config("agent.buffer_capacity=10000000", "agent.learning_starts=100", "seeds=[0,1,2]")
    assert fits.buffer_bytes(study) == 3 * 10_000_000 * row
    assert fits.memory_problem(study) == (
        "the run needs about 4.2 GiB on cpu (4.2 GiB for 3 replay buffer(s) of agent.buffer_capacity=10,000,000, "
        "0.0 GiB for num_envs=1 vehicle(s) x 6 obstacle slot(s)) but 1.0 GiB is free; lower "
        "agent.buffer_capacity, num_envs or the number of obstacles."
    )
