"""Smoke runs of the benchmark scripts in experiments/bench/ with tiny sizes: they start, time
what they say and print their table (the figures themselves belong in docs/performance.md)."""

from __future__ import annotations

import importlib.util
import itertools
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from .scripts import run_script

BENCH = Path(__file__).resolve().parents[2] / "experiments" / "bench"


def run(script: str, *args: str) -> str:
    """``python experiments/bench/<script> <args>`` in a subprocess: its stdout."""
    result = subprocess.run([sys.executable, str(BENCH / script), *args], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


def run_here(script: str, *args: str) -> str:
    """The same in this process (tests/experiments/scripts.py): for a script's tests past its first."""
    result = run_script(BENCH / script, *args)
    assert result.returncode == 0, result.stderr
    return result.stdout


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_env_steps_prints_a_rate_per_scenario_and_size():
    out = run(
        "env_steps.py", "--scenarios", "static2d", "dynamic3d", "--sizes", "1", "8", "--steps", "2", "--repeats", "1"
    )
    lines = [line for line in out.splitlines() if not line.startswith("#")]
    assert sum("static2d" in line for line in lines) >= 2 and sum("dynamic3d" in line for line in lines) >= 2


def test_env_steps_times_disturbance_sets_side_by_side_with_a_ratio():
    out = run_here(
        "env_steps.py",
        "--scenarios",
        "static2d",
        "--sizes",
        "8",
        "--steps",
        "2",
        "--repeats",
        "1",
        "--disturbances",
        "none",
        "harsh",
    )
    rows = [line.split() for line in out.splitlines() if line.startswith("static2d")]
    assert [row[1] for row in rows] == ["none", "harsh"]
    assert rows[0][-1] == "1.00" and float(rows[1][-1]) > 0


def test_env_steps_split_parts_add_up_to_at_most_the_step():
    out = run_here(
        "env_steps.py",
        "--scenarios",
        "static2d",
        "--sizes",
        "32",
        "--steps",
        "4",
        "--repeats",
        "2",
        "--disturbances",
        "none",
        "harsh",
        "--split",
    )
    header = next(line for line in out.splitlines() if line.startswith("scenario"))
    assert header.split()[-3:] == ["advance", "resets", "ended/step"]
    rows = [line.split() for line in out.splitlines() if line.startswith("static2d")]
    assert [row[1] for row in rows] == ["none", "harsh"]
    for row in rows:
        step, advance, resets, ended = (float(row[i]) for i in (5, 8, 9, 10))
        assert advance > 0 and resets >= 0 and ended >= 0
        assert advance + resets <= 1.5 * step  # the parts are means, the step a median: near, not equal


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_env_ops_counts_a_steps_calls_by_part_and_the_disturbances_add_some():
    out = run(
        "env_ops.py", "--scenarios", "static2d", "--disturbances", "none", "harsh", "--num-envs", "16", "--steps", "2"
    )
    lines = [line for line in out.splitlines() if line.startswith("static2d")]
    assert len(lines) == 2 and "(1.00x)" in lines[0] and "integrate" in lines[0]
    assert "sensor_error" in lines[1] and "step_normals" in lines[1]
    assert float(lines[1].split("calls/step (")[1].split("x)")[0]) > 1.0


def test_env_ops_takes_sensing_fields_and_refuses_unknown_ones():
    plain = run_here(
        "env_ops.py",
        "--scenarios",
        "static2d",
        "--disturbances",
        "none",
        "--num-envs",
        "16",
        "--steps",
        "2",
        "--sensing",
        "second_obstacle=true",
    )
    memory = run_here(
        "env_ops.py",
        "--scenarios",
        "static2d",
        "--disturbances",
        "none",
        "--num-envs",
        "16",
        "--steps",
        "2",
        "--sensing",
        "second_obstacle=true",
        "obstacle_memory=true",
    )

    def calls(out: str) -> float:
        return float(next(line for line in out.splitlines() if line.startswith("static2d")).split()[2])

    assert calls(memory) > calls(plain)  # the memory's second pass over the obstacle slots
    bad = run_script(
        BENCH / "env_ops.py",
        "--scenarios",
        "static2d",
        "--num-envs",
        "4",
        "--steps",
        "1",
        "--sensing",
        "no_such_field=1",
    )
    assert bad.returncode != 0 and "scenario.sensing has no field 'no_such_field'" in bad.stderr


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_updates_times_every_switch_at_each_batch_size():
    out = run("updates.py", "--rounds", "1", "--updates", "1", "--batch-sizes", "16", "32")
    for variant in ("reference", "fused critic", "fused adam", "fused both"):
        for dim, batch in itertools.product(("2d", "3d"), (16, 32)):
            assert re.search(rf"^{dim} b{batch}\s+{variant}\s", out, re.MULTILINE), (dim, batch, variant)


def test_update_floor_replays_the_update_and_its_matrix_products():
    out = run_here("update_floor.py", "--rounds", "1", "--updates", "1")
    assert out.count("44 matrix products") == 2  # 2D and 3D: the same 44 products per update
    # By hand, multiply-adds per sample: twin critic C = 2 (in*320 + 320*320 + 320*160 + 160*80 + 80),
    # actor P = S*320 + 320*320 + 320*160 + 160*2A; an update is 3P + 5C (forwards, weight and input
    # gradients) plus the input gradients past the first layer: (C - 2*in*320) + (P - S*320).
    # 2D (S=17, A=2, in=19, batch 64): 2,691,840 x 2 x 64 = 344.6 MFLOP; 3D (S=26, A=3, in=29,
    # batch 128): 2,733,760 x 2 x 128 = 699.8 MFLOP.
    assert "345 MFLOP" in out and "700 MFLOP" in out
    rows = [line.strip() for line in out.splitlines() if line.startswith("  ")]
    for row in ("update ", "all ops replayed", "matrix products replayed", "FLOP floor"):
        assert sum(line.startswith(row) for line in rows) == 2, row


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
@pytest.mark.skipif(importlib.util.find_spec("stable_baselines3") is None, reason="needs stable-baselines3")
def test_sb3_updates_compares_both_libraries():
    out = run("sb3_updates.py", "--rounds", "1", "--updates", "1")
    assert "2d batch 64" in out and "3d batch 128" in out and "of SB3's time" in out


@pytest.mark.skipif(importlib.util.find_spec("stable_baselines3") is None, reason="needs stable-baselines3")
def test_update_floor_with_sb3_reports_both_ratios():
    out = run_here("update_floor.py", "--rounds", "1", "--updates", "1", "--sb3")
    assert out.count("Stable-Baselines3 update") == 2 and out.count("matrix products alone / SB3") == 2


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_time_to_success_trains_evaluates_and_tabulates(tmp_path):
    out = run(
        "time_to_success.py",
        "--scenarios",
        "static2d",
        "--minutes",
        "2",
        "--episodes",
        "4",
        "--eval-every",
        "100",
        "--total-steps",
        "300",
        "--threshold",
        "0.95",
        "--final-episodes",
        "3",
        "--out",
        str(tmp_path),
        "--",
        "num_envs=4",
        "agent.learning_starts=100",
        "agent.batch_size=16",
        "checkpoint_every=1000",
        "tensorboard=false",
        "figure_every=0",
        "compile_env=false",  # the script's tabulation is checked here, the compiled step in tests/sim
        "select_episodes=0",  # best.pt by the periodic return: no 200-episode selection evaluation
        "agent.actor_hidden=[32,32]",  # the tabulation does not depend on the networks' sizes
        "agent.critic_hidden=[32,32]",
    )
    table = (tmp_path / "time_to_success.md").read_text()
    assert "| static2d | 2 min | 0 |" in table and table in out
    (report,) = tmp_path.glob("static2d-fast-*/report.json")
    assert (report.parent / "seed0" / "eval.csv").is_file()
    final = json.loads(report.read_text())["runs"]["0"]["final"]
    for which in ("latest", "best"):  # each checkpoint re-evaluated on 3 fresh layouts
        assert final[which]["episodes"] == 3 and 0.0 <= final[which]["success_rate"] <= 1.0


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_learning_speed_reports_a_training_run_that_failed(tmp_path):
    script = BENCH / "learning_speed.py"
    result = subprocess.run(
        [
            sys.executable,
            str(script),
            "--scenario",
            "static2d",
            "--minutes",
            "1",
            "--out",
            str(tmp_path),
            "--",
            "agent.batch_size=0",
        ],  # refused at start-up
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode != 0
    assert "seed 0: training failed with exit code" in result.stdout and "training failed (exit code" in result.stdout
    assert "1 of 1 training runs failed" in result.stderr
    (report,) = tmp_path.glob("static2d-fast-*/report.json")
    assert list(json.loads(report.read_text())["failed"]) == ["0"]


@pytest.mark.slow
@pytest.mark.parametrize("flags", [(), ("--cpp-wrapper",)])
def test_compiled_loss_checks_the_gradients_and_times_both_paths(flags):
    out = run("compiled_loss.py", "--dims", "2d", "--rounds", "1", "--steps", "2", *flags)
    assert re.search(r"^2d b64: eager [\d.]+ ms, compiled [\d.]+ ms \(compiled / eager [\d.]+;", out, flags=re.M)


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_evaluation_cost_prints_a_time_per_scenario():
    out = run("evaluation_cost.py", "--scenarios", "static2d", "--episodes", "2", "--repeats", "1")
    assert re.search(r"^static2d\s+2\s+[\d.]+\s+[\d.]+$", out, re.MULTILINE), out


@pytest.mark.slow
def test_evaluation_cost_compile_times_the_compiled_rollout_beside_the_eager_one():
    out = run("evaluation_cost.py", "--scenarios", "static2d", "--episodes", "2", "--repeats", "1", "--compile")
    row = re.search(r"^static2d\s+2\s+[\d.]+\s+[\d.]+\s+([\d.]+)\s+([\d.]+)\s+(\S+)$", out, re.MULTILINE)
    assert row, out
    assert float(row.group(3)) < 1e-3  # the compiled rollout's poses are the eager one's, to float tolerance


@pytest.mark.slow
def test_compile_cost_times_a_cold_and_a_warm_first_step():
    script = str(BENCH / "compile_cost.py")
    # two fresh processes, one compiling on an empty cache: minutes on a busy machine
    done = subprocess.run(
        [sys.executable, script, "--scenarios", "static2d", "--num-envs", "2"],
        capture_output=True,
        text=True,
        timeout=1200,
    )
    assert done.returncode == 0, done.stderr
    out = done.stdout
    row = re.search(r"^static2d\s+2\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$", out, re.MULTILINE)
    assert row, out
    cold, warm, step_ms = (float(v) for v in row.groups())
    assert cold > warm > step_ms / 1000  # the cache saves most of a compile; a compiled step is far shorter


def test_compile_cost_refuses_an_unknown_scenario():
    done = run_script(BENCH / "compile_cost.py", "--scenarios", "nope")
    assert done.returncode == 2 and "invalid choice: 'nope'" in done.stderr


def test_path_grid_compares_each_cell_side_with_the_first():
    out = run_here(
        "path_grid.py", "--scenarios", "static2d", "--resolutions", "1", "2", "--layouts", "4", "--repeats", "1"
    )
    rows = [
        [cell.strip() for cell in line.strip("|").split("|")]
        for line in out.splitlines()
        if line.startswith("| static2d")
    ]
    assert [row[1] for row in rows] == ["1", "2"]
    assert rows[0][4] == "1.000 / 1.000 / 1.000" and rows[0][5] == "0"  # the first grid against itself
    assert all(float(row[2]) > 0 and int(row[3]) == 0 for row in rows)  # every sampled layout is solvable
    least, largest = (float(v) for v in rows[1][4].split(" / ")[1:])
    assert 0.8 < least <= largest < 1.2  # a coarser grid bends the same ways


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_path_cost_times_both_progress_distances_and_the_field():
    out = run_here("path_cost.py", "--scenarios", "dynamic2d", "--steps", "3", "--repeats", "1")
    steps = [
        [c.strip() for c in line.strip("|").split("|")]
        for line in out.splitlines()
        if line.startswith("| dynamic2d, eager")
    ]
    assert len(steps) == 1 and steps[0][1] == "16"
    straight, path, ratio = (float(v) for v in steps[0][2:])
    assert straight > 0 and path > 0 and ratio == pytest.approx(path / straight, rel=0.05, abs=0.02)
    fields = [
        [c.strip() for c in line.strip("|").split("|")] for line in out.splitlines() if line.startswith("| dynamic2d |")
    ]
    assert [row[1] for row in fields] == ["1", "16", "128"] and all(float(row[2]) > 0 for row in fields)
