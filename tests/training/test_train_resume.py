"""Checkpoints and resume: exact continuation, SIGKILL, SIGINT, refused changes, atomic writes."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

import etsac.atomic
from etsac import checkpoint as ckpt
from etsac.agent import UPDATE_METRICS
from etsac.checkpoint import CheckpointError, read_checkpoint, save_checkpoint
from etsac.sim import make_env
from etsac.train import ResumeError, resumed_config
from etsac.training.config import config_to_dict
from etsac.training.single_run import SingleRun

from .conftest import TINY, tiny_config, train_env, train_here

LOSS_COLUMNS = (
    *UPDATE_METRICS,
    "env/reward",
    "train/episode_return",
    "train/episodes",
    "updates",
)


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


@pytest.mark.parametrize(
    "disturbance", ["none", pytest.param("randomised", marks=pytest.mark.slow)]
)  # the disturbances: slow tier
def test_resumed_run_reproduces_the_uninterrupted_losses_exactly(tmp_path, disturbance):
    """1,000 steps in one go vs 500 + resume to 1,000 with the buffer saved (4 vehicles,
    moving obstacles, episodes cut mid-way); also under randomised disturbances (their per-vehicle
    conditions, Gauss-Markov states and delay lines travel in the checkpoint)."""
    schedule = (
        "scenario=dynamic2d",
        "num_envs=4",
        "save_buffer=true",
        "eval_every=500",
        "log_every=100",
        "checkpoint_every=500",
        f"disturbance={disturbance}",
    )
    whole = SingleRun(tiny_config(*schedule, "total_steps=1000"), tmp_path / "whole")
    whole.train()
    first = SingleRun(tiny_config(*schedule, "total_steps=500"), tmp_path / "split")
    first.train()
    saved = read_checkpoint(tmp_path / "split" / "checkpoints" / "latest.pt")
    assert saved["counters"]["step"] == 500 and "buffer" in saved
    resumed_cfg = tiny_config(*schedule, "total_steps=1000")
    second = SingleRun(resumed_cfg, tmp_path / "split", checkpoint=saved)
    second.train()
    rows_whole = read_csv(tmp_path / "whole" / "train.csv")
    rows_split = read_csv(tmp_path / "split" / "train.csv")
    assert [r["step"] for r in rows_split] == [r["step"] for r in rows_whole] == [str(s) for s in range(100, 1001, 100)]
    assert float(rows_whole[-1]["loss/critic"]) > 0 and int(rows_whole[-1]["updates"]) > 0
    for a, b in zip(rows_whole, rows_split):
        assert {k: a[k] for k in LOSS_COLUMNS} == {k: b[k] for k in LOSS_COLUMNS}

    def evals(run):
        return [
            {k: r[k] for k in ("step", "return_mean", "success_rate")} for r in read_csv(tmp_path / run / "eval.csv")
        ]

    assert evals("whole") == evals("split")
    for name, tensor in whole.agent.actor.state_dict().items():
        assert torch.equal(tensor, second.agent.actor.state_dict()[name]), name
    assert torch.equal(whole.env.eta, second.env.eta)
    assert torch.equal(whole.buffer.storage["state"], second.buffer.storage["state"])


def test_env_state_round_trip_continues_mid_episode_exactly():
    env = make_env("dynamic2d", num_envs=3, seed=5, max_steps=40)
    env.reset()
    generator = torch.Generator().manual_seed(0)
    actions = [torch.rand(60, 3, 2, generator=generator)[i] * 2 - 1 for i in range(60)]
    for a in actions[:25]:
        env.step(a)
    saved = env.state_dict()

    def trace(environment, action):
        state, reward, _, _, info = environment.step(action)
        return state.clone(), reward.clone(), info["final_state"].clone(), environment.scene.obstacle_center.clone()

    expected = [trace(env, a) for a in actions[25:]]  # crosses an auto-reset (max_steps 40)
    fresh = make_env("dynamic2d", num_envs=3, seed=5, max_steps=40)
    state = fresh.load_state_dict(saved)
    assert torch.equal(state, saved["tensors"]["state"])
    for a, want in zip(actions[25:], expected):
        got = trace(fresh, a)
        assert all(torch.equal(x, y) for x, y in zip(got, want))  # states, rewards and moving obstacles
    with pytest.raises(ValueError, match="num_envs"):
        make_env("dynamic2d", num_envs=2, seed=5).load_state_dict(saved)


def test_save_checkpoint_leaves_the_old_file_when_writing_fails(tmp_path, monkeypatch):
    target = tmp_path / "checkpoints" / "latest.pt"
    save_checkpoint({"format": ckpt.FORMAT, "value": 1}, target)

    def broken_save(obj, path):
        Path(path).write_bytes(b"half a checkpoint")
        raise OSError("disk full")

    monkeypatch.setattr(etsac.atomic.torch, "save", broken_save)
    with pytest.raises(OSError, match="disk full"):
        save_checkpoint({"format": ckpt.FORMAT, "value": 2}, target)
    monkeypatch.undo()
    assert read_checkpoint(target)["value"] == 1
    assert [p.name for p in target.parent.iterdir()] == ["latest.pt"]  # no temporary left behind


def test_read_checkpoint_rejects_missing_and_foreign_files(tmp_path):
    with pytest.raises(CheckpointError, match="no checkpoint at"):
        read_checkpoint(tmp_path / "nothing.pt")
    torch.save({"format": "something-else"}, tmp_path / "foreign.pt")
    with pytest.raises(CheckpointError, match="not an etsac-checkpoint-v1 checkpoint"):
        read_checkpoint(tmp_path / "foreign.pt")


def test_checkpoint_holds_the_contract_keys(tmp_path):
    cfg = tiny_config("total_steps=100", "agent.learning_starts=100", "save_buffer=true")
    SingleRun(cfg, tmp_path).train()
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    assert latest["format"] == "etsac-checkpoint-v1"
    assert set(latest["counters"]) == {"step", "env_steps", "updates", "episodes"}
    assert {"torch", "numpy"} <= set(latest["rng"])
    assert latest["config"] == config_to_dict(cfg)
    assert set(latest["config"]) >= {"scenario", "agent", "seed", "total_steps"}
    assert {"actor", "critic", "critic_target", "log_alpha", "actor_optimizer"} <= set(latest["agent"])
    assert len(latest["buffer"]["state"]) == 100
    assert set(latest["metrics"]) >= {"return_mean", "success_rate"}
    best = read_checkpoint(tmp_path / "checkpoints" / "best.pt")
    assert "buffer" not in best


def _wait_for(predicate, timeout: float, process: subprocess.Popen) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        if process.poll() is not None:
            raise AssertionError(f"training exited early: {process.communicate()}")
        time.sleep(0.2)
    process.kill()
    raise AssertionError("timed out waiting for the training subprocess")


def _start(args: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "etsac.train", *args],
        cwd=cwd,
        env=train_env(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _checkpoint_step(path: Path) -> int:
    try:
        return read_checkpoint(path)["counters"]["step"]
    except CheckpointError:
        return -1


def test_sigkill_then_resume_continues_from_the_last_checkpoint(tmp_path):
    run_dir = tmp_path / "run"
    latest = run_dir / "checkpoints" / "latest.pt"
    process = _start(TINY + ["total_steps=100000", "save_buffer=true", f"hydra.run.dir={run_dir}"], tmp_path)
    _wait_for(lambda: latest.is_file() and _checkpoint_step(latest) >= 200, 120, process)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    assert process.returncode == -signal.SIGKILL
    step = _checkpoint_step(latest)
    assert step >= 200 and step % 100 == 0

    done = train_here([f"resume={run_dir}", f"total_steps={step + 200}"], tmp_path)  # the kill needed a process
    assert done.returncode == 0, done.stderr
    final = read_checkpoint(latest)
    assert final["counters"]["step"] == step + 200
    assert final["config"]["total_steps"] == step + 200
    eval_steps = [int(r["step"]) for r in read_csv(run_dir / "eval.csv")]
    assert eval_steps == list(range(0, step + 201, 100))  # each step once: rows after the checkpoint dropped
    train_steps = [int(r["step"]) for r in read_csv(run_dir / "train.csv")]
    assert train_steps == sorted(set(train_steps)) and train_steps[-1] == step + 200
    assert (run_dir / ".hydra" / "overrides.yaml").read_text().count("total_steps=100000") == 1  # original kept
    assert list((run_dir / ".hydra_resume").glob("*/overrides.yaml"))  # the resume's Hydra files beside it


def test_sigint_writes_a_checkpoint_and_exits_130(tmp_path):
    run_dir = tmp_path / "run"
    process = _start(
        TINY + ["total_steps=100000", "checkpoint_every=1000000", "log_every=50", f"hydra.run.dir={run_dir}"], tmp_path
    )
    _wait_for(lambda: (run_dir / "train.csv").is_file() and len(read_csv(run_dir / "train.csv")) >= 2, 120, process)
    assert not (run_dir / "checkpoints" / "latest.pt").exists()  # no periodic checkpoint so far
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "SIGINT received: writing a checkpoint and stopping" in out + err
    assert "Traceback" not in err
    step = _checkpoint_step(run_dir / "checkpoints" / "latest.pt")
    assert step >= 100
    assert (
        f"stopped by SIGINT at C = {step}: checkpoint {run_dir / 'checkpoints' / 'latest.pt'} written without "
        f"the replay buffer (save_buffer=false); continue with: python -m etsac.train resume={run_dir}"
    ) in out + err
    hparams = EventAccumulator(str(run_dir / "tb")).Reload()
    assert "hparams/return_mean" in hparams.Tags()["scalars"]  # written at the stop as well


def test_resume_refuses_changes_that_alter_learning(tmp_path):
    saved = config_to_dict(tiny_config("scenario=dynamic2d"))
    composed = tiny_config("total_steps=5000", "checkpoint_every=500")
    with pytest.raises(ResumeError) as info:
        resumed_config(saved, composed, [f"resume={tmp_path}", "scenario=static3d"], tmp_path)
    assert str(info.value) == (
        f"{tmp_path} was trained on scenario 'dynamic2d' and cannot be resumed with "
        "scenario=static3d; drop the scenario override or start a new run."
    )
    with pytest.raises(ResumeError, match="agent.gamma cannot be changed when resuming"):
        resumed_config(saved, tiny_config("agent.gamma=0.5"), ["agent.gamma=0.5"], tmp_path)
    with pytest.raises(ResumeError, match="preset cannot be changed when resuming"):
        resumed_config(saved, tiny_config("preset=fast", "agent.learning_starts=100"), ["preset=fast"], tmp_path)
    # the run's own value given again (a requeued job repeats its overrides): accepted
    again = resumed_config(saved, tiny_config("scenario=dynamic2d", "agent.gamma=0.99"), ["agent.gamma=0.99"], tmp_path)
    assert again.agent.gamma == 0.99
    # the scenario comes from the checkpoint, not from conf/config.yaml's default
    kept = resumed_config(
        saved, composed, [f"resume={tmp_path}", "total_steps=5000", "scenario=dynamic2d", "hydra.run.dir=x"], tmp_path
    )
    assert kept.scenario.name == "dynamic2d" and kept.total_steps == 5000
    assert kept.checkpoint_every == saved["checkpoint_every"]  # not given on the command line: unchanged


def test_resume_of_a_missing_directory_is_refused_and_creates_nothing(tmp_path):
    target = tmp_path / "no-such-run"
    done = train_here([f"resume={target}"], tmp_path)
    assert done.returncode == 1
    assert done.stderr.strip().splitlines() == [
        f"etsac.train: resume={target}: no checkpoint at {target}/checkpoints/latest.pt; resume needs a run "
        "directory written by etsac.train."
    ]
    assert not target.exists() and sorted(p.name for p in tmp_path.iterdir()) == []


def test_resumed_logger_trims_later_events_and_tensorboard_reads_them_without_warning(tmp_path, caplog):
    from torch.utils.tensorboard import SummaryWriter

    from etsac.training.logger import Logger, trim_events_after

    writer = SummaryWriter(log_dir=str(tmp_path / "tb"))  # the killed process: steps 0..10
    for step in range(11):
        writer.add_scalar("train/episode_return", float(step), step)
    writer.close()
    (events_file,) = (tmp_path / "tb").glob("events.out.tfevents.*")
    with open(events_file, "ab") as handle:
        handle.write(b"\x12\x00\x00")  # a record cut short by SIGKILL
    logger = Logger(tmp_path, purge_step=5)  # resumed from the checkpoint at C = 5
    for step in (6, 7, 8):
        logger.log_train(step, {"train/episode_return": 100.0 + step})
    logger.close()

    caplog.set_level("WARNING", logger="tensorboard")
    accumulator = EventAccumulator(str(tmp_path / "tb"))
    accumulator.Reload()
    scalars = accumulator.Scalars("train/episode_return")
    assert [event.step for event in scalars] == [0, 1, 2, 3, 4, 5, 6, 7, 8]
    assert [event.value for event in scalars][5:] == [5.0, 106.0, 107.0, 108.0]
    assert not [record for record in caplog.records if "out of order" in record.getMessage()]
    assert trim_events_after(tmp_path / "tb", 8) == 0  # nothing left to trim: files untouched
