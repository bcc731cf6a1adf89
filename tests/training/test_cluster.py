"""Studies on a cluster: Hydra's submitit launcher, and a job stopped by submitit's signal that is requeued.

On Slurm, submitit has SIGUSR2 sent before a job's time limit and can requeue the job,
which then runs again with the same overrides in the same directory. ``resume=auto`` makes that
second start continue the run; the signal makes the first one write a checkpoint before it stops.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time

import pytest

from etsac.checkpoint import read_checkpoint
from etsac.run_directory import read_study_checkpoint

from .conftest import TINY, run_train, train_env, train_here


def _wait_for_checkpoint(read, process, timeout=240) -> int:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and process.poll() is None:
        try:
            step = read()
            if step >= 200:
                return step
        except Exception:
            pass
        time.sleep(0.2)
    raise AssertionError(
        f"no checkpoint in time: {process.communicate()[1][-2000:] if process.poll() is not None else ''}"
    )


@pytest.mark.parametrize("study", [pytest.param(False, marks=pytest.mark.slow), True])  # a study: the wider case
def test_sigusr2_writes_a_checkpoint_and_the_requeued_job_continues_with_resume_auto(tmp_path, study):
    run_dir = tmp_path / "job"
    base = TINY + (["seeds=[0,1]"] if study else []) + ["resume=auto", f"hydra.run.dir={run_dir}"]
    args = base + ["total_steps=100000"]
    if study:

        def step():
            return read_study_checkpoint(run_dir)["learners"][0]["counters"]["step"]
    else:

        def step():
            return read_checkpoint(run_dir / "checkpoints" / "latest.pt")["counters"]["step"]

    process = subprocess.Popen(
        [sys.executable, "-m", "etsac.train", *args],
        cwd=tmp_path,
        env=train_env(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_checkpoint(step, process)
    process.send_signal(signal.SIGUSR2)
    out, err = process.communicate(timeout=120)
    assert process.returncode == 128 + signal.SIGUSR2, err[-2000:]
    stopped = step()
    assert "stopped by SIGUSR2" in out + err and f"resume={run_dir}" in out + err
    requeued = train_here(base + [f"total_steps={stopped + 100}"], tmp_path)  # the same job again (in this process)
    assert requeued.returncode == 0, requeued.stderr[-2000:]
    assert step() == stopped + 100  # continued from the signal's checkpoint, not started afresh
    assert "resume=auto" in requeued.stdout + requeued.stderr
    assert "holds a run; continuing it" in requeued.stdout + requeued.stderr


@pytest.mark.slow  # a command of its own; the requeue above keeps the default tier's signal path
def test_the_signal_is_handed_on_to_the_handler_that_was_there_before(tmp_path):
    """submitit installs its own SIGUSR2 handler (checkpoint and requeue); etsac's runs it once the
    checkpoint is written."""
    marker, run_dir = tmp_path / "requeued", tmp_path / "run"
    wrapper = textwrap.dedent(f"""
        import runpy, signal, sys
        from pathlib import Path
        from etsac.checkpoint import read_checkpoint
        def requeue(signum, frame):
            step = read_checkpoint(Path({str(run_dir)!r}) / "checkpoints" / "latest.pt")["counters"]["step"]
            Path({str(marker)!r}).write_text(f"requeued at C = {{step}}")
        signal.signal(signal.SIGUSR2, requeue)
        sys.argv = ["etsac.train", *{TINY + ["total_steps=100000", f"hydra.run.dir={run_dir}"]!r}]
        runpy.run_module("etsac.train", run_name="__main__")
    """)
    process = subprocess.Popen(
        [sys.executable, "-c", wrapper],
        cwd=tmp_path,
        env=train_env(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    stopped = _wait_for_checkpoint(
        lambda: read_checkpoint(run_dir / "checkpoints" / "latest.pt")["counters"]["step"], process
    )
    process.send_signal(signal.SIGUSR2)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 128 + signal.SIGUSR2, err[-2000:]
    final = read_checkpoint(run_dir / "checkpoints" / "latest.pt")["counters"]["step"]
    assert final >= stopped and marker.read_text() == f"requeued at C = {final}"


@pytest.mark.slow  # two submitit jobs, each a process of its own, like the joblib sweep
def test_a_two_job_study_sweep_runs_through_the_submitit_launcher(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    sweep = tmp_path / "sweep"
    done = run_train(
        [
            "-m",
            "hydra/launcher=submitit_local",
            "hydra.launcher.timeout_min=10",
            *TINY,
            "total_steps=100",
            "agent.learning_starts=50",
            "eval_every=50",
            "seeds=[0,1]",
            "scenario=static2d,dynamic2d",
            "resume=auto",
            f"hydra.sweep.dir={sweep}",
        ],
        tmp_path,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    for job in ("0", "1"):
        for seed in (0, 1):
            saved = read_checkpoint(sweep / job / f"seed{seed}" / "checkpoints" / "latest.pt")
            assert saved["counters"]["step"] == 100 and saved["config"]["seed"] == seed
