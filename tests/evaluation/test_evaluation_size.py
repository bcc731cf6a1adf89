"""Evaluations too large to be meant are refused before any episode runs, with the bound that fits
in memory; the episodes are summarised batch by batch; Ctrl-C stops an evaluation at once."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from etsac.command_line import INTERRUPTED, run_cli
from etsac.evaluate import main
from etsac.evaluation import rollout
from etsac.evaluation.evaluation_size import EPISODE_BYTES, batch_problem, episodes_problem, vehicle_bytes
from etsac.memory import available_memory
from etsac.sim import scenario_config
from tests.evaluation.test_aggregate import fake_run


def test_the_bounds_are_what_fits():
    memory = 2**30
    assert episodes_problem(memory // EPISODE_BYTES, memory) is None
    message = episodes_problem(memory // EPISODE_BYTES + 1, memory)
    assert message.startswith("episodes=262145 is more than fits") and "at most episodes=262144 fits" in message
    static2d = scenario_config("static2d")
    per_vehicle = vehicle_bytes(static2d)  # 101 stored poses of 3 + actions of 2 + 4 per-step values, twice
    assert per_vehicle == 2 * 101 * (4 * 9 + 1) + 4 * (8 * 17 + 6 * 10)
    most = memory // 2 // per_vehicle
    assert batch_problem(most, 10**9, static2d, memory) is None
    assert f"at most batch={most} fits in half the 1.0 GiB" in batch_problem(most + 1, 10**9, static2d, memory)
    assert batch_problem(most + 1, most, static2d, memory) is None  # a batch is never larger than the episodes


def test_evaluate_refuses_more_episodes_than_fit_before_any_work(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(rollout, "evaluation_env", lambda *a, **k: pytest.fail("an environment was built"))
    out = tmp_path / "e"
    assert run_cli(main, ["policy=apf", "scenario=static2d", "episodes=100000000000", f"out={out}"]) == 2
    err = capsys.readouterr().err
    most = available_memory() // EPISODE_BYTES
    assert err.startswith("error: episodes=100000000000 is more than fits") and err.count("\n") == 1
    named = int(err.split("at most episodes=")[1].split()[0])
    assert most / 2 < named < 2 * most  # the memory free now (other processes move it a little)
    assert run_cli(main, ["policy=apf", "scenario=static2d", "batch=1000000000", "episodes=2000000000"]) == 2
    assert "batch=1000000000 is more than fits" in capsys.readouterr().err
    fake_run(tmp_path / "sweep" / "0", "static2d", 0, ["seed=0"])
    assert run_cli(main, [f"sweep={tmp_path / 'sweep'}", "episodes=100000000000"]) == 2  # before any run
    assert "episodes=100000000000 is more than fits" in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "sweep" / "0" / "evaluation").exists()


def test_batches_are_rolled_out_one_at_a_time():
    static2d = scenario_config("static2d", max_steps=20)
    from etsac.baselines import RandomPolicy

    made = []

    def factory(env):
        made.append(env.num_envs)
        return RandomPolicy(env.action_dim, seed=env.seed)

    batches = rollout.iter_episodes(static2d, factory, 5, vehicles_per_batch=2)
    assert made == []  # nothing runs before it is asked for
    assert next(batches).num_episodes == 2 and made == [2]
    assert [b.num_episodes for b in batches] == [2, 1] and made == [2, 2, 1]


def test_ctrl_c_in_an_evaluation_returns_130_and_writes_nothing(tmp_path, capsys, monkeypatch):
    calls = []

    def interrupted(*args, **kwargs):
        calls.append(1)
        raise KeyboardInterrupt

    monkeypatch.setattr("etsac.evaluation.policy_evaluation.iter_episodes", interrupted)
    out = tmp_path / "e"
    assert run_cli(main, ["policy=apf", "scenario=static2d", "episodes=50", f"out={out}"]) == 130
    assert capsys.readouterr().err == INTERRUPTED + "\n" and calls and not out.exists()


@pytest.mark.slow
def test_sigint_stops_a_long_evaluation_within_two_seconds(tmp_path):
    out = tmp_path / "e"
    command = [sys.executable, "-m", "etsac.evaluate", "policy=random", "scenario=static2d", "episodes=3000000"]
    process = subprocess.Popen([*command, f"out={out}"], stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    time.sleep(8)  # the start-up and the first batches
    assert process.poll() is None, process.stderr.read()
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=30)
    assert time.monotonic() - sent < 2.0 and process.returncode == 130
    assert err.strip() == INTERRUPTED and not out.exists()
