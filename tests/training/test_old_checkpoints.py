"""Checkpoints written by an earlier version of the training app still load, resume and evaluate.

``data/study-41ceac3.pt`` is the ``checkpoints/study.pt`` of a two-learner study written by commit
41ceac3 (before the loop, the records and the collectors were split), with::

    python -m etsac.train 'seeds=[0,1]' total_steps=80 agent.buffer_capacity=64 agent.batch_size=8
        agent.actor_hidden=[8,8] agent.critic_hidden=[8,8] scenario.max_steps=20 eval_every=40
        log_every=40 checkpoint_every=40 eval_episodes=2 select_episodes=2 save_buffer=true
        progress=false figure_every=0 tensorboard=false compile_env=false

Its learners' entries are single-run checkpoints (``etsac-checkpoint-v1``) of that version, so the
file checks both formats: the study resumes from it, learner k's entry resumes as a single run,
and the two continuations agree update by update.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import torch
import yaml

from etsac import run_directory as files
from etsac.checkpoint import read_checkpoint, save_checkpoint
from etsac.command_line import run_cli
from etsac.evaluate import main as evaluate_main
from etsac.policy import load_policy
from etsac.training.config import train_config
from etsac.training.single_run import SingleRun
from etsac.training.start import resume
from etsac.training.study import Study

from .conftest import compose_config

FIXTURE = Path(__file__).parent / "data" / "study-41ceac3.pt"


def old_study(tmp_path: Path) -> Path:
    study = tmp_path / "study"
    (study / "checkpoints").mkdir(parents=True)
    shutil.copy(FIXTURE, files.study_checkpoint(study))
    record = {"format": files.STUDY_FORMAT, "seeds": [0, 1], "learners": ["seed0", "seed1"]}
    (study / files.STUDY_FILE).write_text(yaml.safe_dump(record, sort_keys=False))
    return study


def resumed(run_dir: Path, total_steps: int):
    overrides = [f"resume={run_dir}", f"total_steps={total_steps}"]
    return resume(run_dir, train_config(compose_config(overrides)), overrides)


def test_an_old_study_and_its_learners_resume_and_agree(tmp_path):
    study_dir = old_study(tmp_path)
    saved = files.read_study_checkpoint(study_dir)
    assert saved["seeds"] == [0, 1] and saved["learners"][0]["counters"]["step"] == 80
    study = resumed(study_dir, 120)
    assert isinstance(study, Study) and study.counters.step == 80 and study.learning_started()
    study.train()
    assert files.read_study_checkpoint(study_dir)["learners"][0]["counters"]["step"] == 120
    for k, seed in enumerate((0, 1)):
        single_dir = tmp_path / f"single{seed}"
        save_checkpoint(saved["learners"][k], files.checkpoints_dir(single_dir) / files.LATEST)
        single = resumed(single_dir, 120)
        assert isinstance(single, SingleRun) and single.cfg.seed == seed
        single.train()
        a = read_checkpoint(files.checkpoint_of(study_dir / files.learner_folder(seed)))
        b = read_checkpoint(files.checkpoint_of(single_dir))
        assert a["counters"] == b["counters"] and a["counters"]["updates"] > saved["learners"][k]["counters"]["updates"]
        for key in ("actor", "critic", "critic_target"):
            for name, value in b["agent"][key].items():
                assert torch.allclose(a["agent"][key][name], value, atol=1e-4), (seed, key, name)
        assert files.finished(single_dir) and files.finished(study_dir / files.learner_folder(seed))


def test_an_old_learner_checkpoint_loads_as_a_policy_and_evaluates(tmp_path, capsys):
    learner = files.read_study_checkpoint(old_study(tmp_path))["learners"][1]
    run_dir = tmp_path / "old"
    save_checkpoint(learner, files.checkpoints_dir(run_dir) / files.LATEST)
    policy = load_policy(run_dir)  # latest.pt, the default
    assert policy.counters["step"] == 80 and policy(torch.zeros(3, policy.state_dim)).shape == (3, 2)
    out = tmp_path / "evaluation"
    assert run_cli(evaluate_main, [f"checkpoint={files.checkpoint_of(run_dir)}", "episodes=2", f"out={out}"]) == 0
    assert (out / "summary.json").is_file()
