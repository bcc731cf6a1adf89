"""The training loop (etsac.training.loop on a SingleRun): Algorithm 1's learning start, counters,
evaluation schedule, outputs, NaN guard."""

from __future__ import annotations

import csv

import pytest
import torch

from etsac.checkpoint import read_checkpoint
from etsac.sim import SCENARIOS
from etsac.training.diverged import TrainingDiverged
from etsac.training.logger import EVAL_COLUMNS, TRAIN_COLUMNS
from etsac.training.single_run import SingleRun

from .conftest import tiny_config


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_every_scenario_trains_a_few_hundred_steps(tmp_path, scenario):
    cfg = tiny_config(f"scenario={scenario}")
    run = SingleRun(cfg, tmp_path)
    final = run.train()
    assert run.counters.step == 300 and run.counters.env_steps == 300
    # learning starts at |D| == B = 256, then one update per step: steps 256..300
    assert run.counters.updates == 300 - 256 + 1
    assert len(run.buffer) == 256 and run.buffer.full
    rows = read_csv(tmp_path / "eval.csv")
    assert list(rows[0]) == list(EVAL_COLUMNS)
    assert [int(r["step"]) for r in rows] == [0, 100, 200, 300]  # also at step 0
    assert [r["learning_started"] for r in rows] == ["0", "0", "0", "1"]
    for row in rows:
        rates = sum(float(row[k]) for k in ("success_rate", "collision_rate", "out_of_area_rate", "timeout_rate"))
        assert rates == pytest.approx(1.0)
        assert float(row["return_min"]) <= float(row["return_mean"]) <= float(row["return_max"])
    assert final["return_mean"] == pytest.approx(float(rows[-1]["return_mean"]))
    train_rows = read_csv(tmp_path / "train.csv")
    assert list(train_rows[0]) == list(TRAIN_COLUMNS)
    assert [int(r["step"]) for r in train_rows] == [100, 200, 300]
    assert train_rows[1]["loss/critic"] == "" and float(train_rows[2]["loss/critic"]) >= 0
    assert (tmp_path / "config.yaml").read_text().startswith("scenario:")
    assert list((tmp_path / "tb").glob("events.out.tfevents.*"))
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    episodes = int(float(train_rows[-1]["train/episodes"]))  # 50-step limit: at least 5 episodes in 300 steps
    assert episodes >= 5
    assert latest["counters"] == {"step": 300, "env_steps": 300, "updates": 45, "episodes": episodes}
    assert latest["config"]["scenario"]["name"] == scenario
    assert "buffer" not in latest  # save_buffer=false
    assert (tmp_path / "checkpoints" / "best.pt").is_file()


def test_no_update_before_the_buffer_is_full(tmp_path):
    """Algorithm 1, lines 26-27 under the paper preset: updates == 0 while |D| < B."""
    cfg = tiny_config()
    run = SingleRun(cfg, tmp_path)
    capacity = cfg.agent.buffer_capacity
    for _ in range(capacity - 1):
        run.collect_and_learn()
        assert run.counters.updates == 0
        assert not run.learning_started()
    run.collect_and_learn()  # the B-th transition: |D| == B, the first update follows at once
    assert len(run.buffer) == capacity and run.counters.updates == 1
    for extra in range(1, 5):
        run.collect_and_learn()
        assert run.counters.updates == 1 + extra  # then one update per environment step
    assert run.counters.step == capacity + 4


def test_vector_steps_count_vehicle_steps_and_updates_per_step(tmp_path):
    cfg = tiny_config("preset=fast", "agent.learning_starts=64", "num_envs=8", "agent.updates_per_step=3")
    run = SingleRun(cfg, tmp_path)
    for vector_step in range(1, 13):
        run.collect_and_learn()
        assert run.counters.step == 8 * vector_step  # C grows by N per vector step
        assert run.counters.env_steps == vector_step
        assert run.counters.updates == 3 * max(0, vector_step - 7)  # |D| reaches 64 at the 8th vector step
    assert run.env.num_envs == 8


def test_fast_preset_run_evaluates_on_crossing_multiples(tmp_path):
    cfg = tiny_config("preset=fast", "agent.learning_starts=128", "num_envs=24", "total_steps=250")
    run = SingleRun(cfg, tmp_path)
    run.train()
    steps = [int(r["step"]) for r in read_csv(tmp_path / "eval.csv")]
    assert steps == [0, 120, 216, 264]  # first C >= 100, >= 200, and the final C (>= 250)
    assert run.counters.step == 264


def test_divergence_stops_with_a_message_and_keeps_the_last_good_checkpoint(tmp_path):
    cfg = tiny_config("agent.critic_lr=1e30", "total_steps=800", "checkpoint_every=100")
    run = SingleRun(cfg, tmp_path)
    with pytest.raises(TrainingDiverged) as info:
        run.train()
    message = str(info.value)
    assert message.startswith("training diverged at C = ") and "NaN/inf" in message
    assert f"the last good checkpoint is {tmp_path / 'checkpoints' / 'latest.pt'} (C = 200)" in message
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    assert latest["counters"]["step"] == 200
    for network in ("actor", "critic", "critic_target"):
        for tensor in latest["agent"][network].values():
            assert torch.isfinite(tensor).all()


def test_divergence_is_caught_at_a_log_interval(tmp_path):
    """A NaN loss (with finite actions) is found at the next log interval, not later."""
    cfg = tiny_config("total_steps=400")
    run = SingleRun(cfg, tmp_path)
    update = run.agent.update

    def poisoned(batch):
        metrics = update(batch)
        if run.counters.step > 280:
            metrics["loss/critic"] = torch.tensor(float("nan"))
        return metrics

    run.agent.update = poisoned
    with pytest.raises(TrainingDiverged, match=r"at C = 300: loss/critic is nan"):
        run.train()
    assert read_checkpoint(tmp_path / "checkpoints" / "latest.pt")["counters"]["step"] == 200


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_cuda_device_threads_through_env_buffer_and_agent(tmp_path):
    run = SingleRun(tiny_config("device=cuda", "save_buffer=true"), tmp_path)
    run.train()
    assert run.env.eta.is_cuda and run.env.scene.obstacle_center.is_cuda
    assert run.buffer.storage["state"].is_cuda
    assert all(p.is_cuda for p in run.agent.actor.parameters())
    assert run.counters.updates == 45
    # a CUDA checkpoint resumes on the CPU
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    resumed = SingleRun(tiny_config("device=cpu", "total_steps=400"), tmp_path, checkpoint=latest)
    resumed.train()
    assert resumed.counters.step == 400 and resumed.counters.updates == 145


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_cuda_graph_update_trains_and_resumes(tmp_path):
    run = SingleRun(tiny_config("device=cuda", "agent.cuda_graph=true"), tmp_path)
    run.train()
    assert run.counters.updates == 45 and run.agent.graphed_update.graph is not None
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    resumed = SingleRun(
        tiny_config("device=cuda", "agent.cuda_graph=true", "total_steps=400"), tmp_path, checkpoint=latest
    )
    resumed.train()
    assert resumed.counters.step == 400 and resumed.counters.updates == 145


def test_compile_env_hands_the_step_to_torch_compile(tmp_path):
    eager = SingleRun(tiny_config("total_steps=10", "agent.learning_starts=5"), tmp_path / "eager")
    compiled = SingleRun(
        tiny_config("total_steps=10", "agent.learning_starts=5", "compile_env=true"), tmp_path / "compiled"
    )
    assert eager.env.advance == eager.env.advance_vehicles  # the readable path, as is
    assert compiled.env.advance != compiled.env.advance_vehicles  # the torch.compile wrapper of it


def test_cpu_device_threads_through_env_buffer_and_agent(tmp_path):
    run = SingleRun(tiny_config("total_steps=10", "agent.learning_starts=5"), tmp_path)
    assert run.env.eta.device.type == "cpu"
    assert run.buffer.storage["state"].device.type == "cpu"
    assert all(p.device.type == "cpu" for p in run.agent.critic.parameters())


def test_the_wall_clock_budget_stops_the_run_with_a_final_evaluation_and_checkpoint(tmp_path, monkeypatch):
    import etsac.training.counters as counters_module

    # Every call of the monotonic clock: 30 s later, from the real clock's reading (the run's start
    # time may have been read before the patch; a fake clock from 0 would run for the machine's uptime).
    start = int(counters_module.time.monotonic())
    clock = iter(range(start, start + 10_000_000, 30))
    monkeypatch.setattr(counters_module.time, "monotonic", lambda: float(next(clock)))
    cfg = tiny_config("total_steps=100000", "max_minutes=1", "eval_every=50", "log_every=50", "checkpoint_every=100000")
    run = SingleRun(cfg, tmp_path)
    run.train()
    assert 0 < run.counters.step < 100_000  # stopped by the budget, long before C_max
    latest = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    assert latest["counters"]["step"] == run.counters.step and run.counters.last_eval_step == run.counters.step
