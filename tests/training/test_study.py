"""A study (seeds=[...]): S learners in one process, each the single run of its seed."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys
import time

import pytest
import torch

from etsac.agent import UPDATE_METRICS
from etsac.checkpoint import read_checkpoint
from etsac.run_directory import STUDY_FILE, read_study_checkpoint
from etsac.train import run_training
from etsac.training.single_run import SingleRun
from etsac.training.study import Study

from .conftest import TINY, copy_of, tiny_config, train_env, train_here

# 100 filling steps, then 80 updates; two moving obstacles; evaluations and a selection.
EARLY = (
    "scenario=dynamic2d",
    "agent.learning_starts=100",
    "total_steps=180",
    "eval_every=90",
    "checkpoint_every=90",
    "select_episodes=6",
    "log_every=45",
    "tensorboard=false",
)
COMPARED = (
    *UPDATE_METRICS,
    "env/reward",
    "train/episode_return",
    "train/episodes",
    "updates",
    "env/E_r_rate",
)


def rows(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def assert_close_rows(a, b, tol=1e-4):
    assert [r["step"] for r in a] == [r["step"] for r in b]
    for x, y in zip(a, b):
        for key in x:
            if key == "wall_time" or key.startswith("perf/") or x[key] == y[key]:
                continue
            assert float(x[key]) == pytest.approx(float(y[key]), rel=tol, abs=tol), (x["step"], key)


@pytest.mark.parametrize(
    "seeds, extra",
    [
        ([0, 3], ()),
        pytest.param([2], (), marks=pytest.mark.slow),  # the default tier keeps the case above
        pytest.param(
            [1, 0],
            ("num_envs=2", "agent.updates_per_step=2", "agent.actor_average=0.01", "agent.fused_critic=false"),
            marks=pytest.mark.slow,
        ),
        pytest.param([0, 1], ("preset=fast", "agent.learning_starts=100", "max_minutes=0"), marks=pytest.mark.slow),
        pytest.param([0, 1], ("preset=safe",), marks=pytest.mark.slow),
    ],
)
def test_learner_k_of_a_study_is_the_single_run_of_seed_k(tmp_path, seeds, extra):
    """The first 80 updates: losses, alpha, entropy, Q, rewards, episodes, evaluations, selections
    and the networks of every learner agree with its own run to float tolerance."""
    study = Study(tiny_config(*EARLY, *extra, f"seeds=[{','.join(map(str, seeds))}]"), tmp_path / "study")
    study.train()
    assert (tmp_path / "study" / STUDY_FILE).is_file()
    for _k, seed in enumerate(seeds):
        single = SingleRun(tiny_config(*EARLY, *extra, f"seed={seed}"), tmp_path / f"single{seed}")
        single.train()
        mine, theirs = tmp_path / "study" / f"seed{seed}", tmp_path / f"single{seed}"
        for table in ("train.csv", "eval.csv", "selection.csv"):
            assert_close_rows(rows(mine / table), rows(theirs / table))
        assert float(rows(theirs / "train.csv")[-1]["updates"]) >= 20  # the comparison covers updates
        a, b = (
            read_checkpoint(mine / "checkpoints" / "latest.pt"),
            read_checkpoint(theirs / "checkpoints" / "latest.pt"),
        )
        assert a["config"] == b["config"]  # its config is the single run's, seed and all
        assert a["counters"] == b["counters"]
        for key in ("actor", "critic", "critic_target"):
            for name, value in b["agent"][key].items():
                assert torch.allclose(a["agent"][key][name], value, atol=1e-4), (key, name)
        assert torch.allclose(a["agent"]["log_alpha"], b["agent"]["log_alpha"], atol=1e-6)
        assert torch.allclose(a["env"]["tensors"]["eta"], b["env"]["tensors"]["eta"], atol=1e-3)
        assert torch.equal(a["env"]["tensors"]["episode"], b["env"]["tensors"]["episode"])


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_a_study_resumed_after_sigkill_equals_the_uninterrupted_study(tmp_path):
    """The killed study needs a process of its own; the uninterrupted one and the resume run the
    command in this process."""
    common = TINY + ["scenario=dynamic2d", "seeds=[0,1]", "save_buffer=true", "tensorboard=false", "total_steps=500"]
    whole = tmp_path / "whole"
    done = train_here(common + [f"hydra.run.dir={whole}"], tmp_path)
    assert done.returncode == 0, done.stderr
    split = tmp_path / "split"
    process = subprocess.Popen(
        [sys.executable, "-m", "etsac.train", *common, f"hydra.run.dir={split}"],
        cwd=tmp_path,
        env=train_env(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 300

    def step() -> int:
        try:
            return read_study_checkpoint(split)["learners"][0]["counters"]["step"]
        except Exception:
            return -1

    while step() < 300 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.2)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    assert process.returncode == -signal.SIGKILL, "the study ended before it could be killed"
    stopped = step()
    assert 300 <= stopped < 500
    resumed = train_here([f"resume={split}"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    assert read_study_checkpoint(split)["learners"][0]["counters"]["step"] == 500
    for seed in (0, 1):
        a = read_checkpoint(whole / f"seed{seed}" / "checkpoints" / "latest.pt")
        b = read_checkpoint(split / f"seed{seed}" / "checkpoints" / "latest.pt")
        for key in ("actor", "critic", "critic_target"):
            for name, value in a["agent"][key].items():
                assert torch.equal(value, b["agent"][key][name]), (seed, key, name)
        assert torch.equal(a["buffer"]["state"], b["buffer"]["state"])
        keep = ("step", "loss/critic", "loss/actor", "sac/alpha", "env/reward", "train/episodes")
        steps = [r["step"] for r in rows(split / f"seed{seed}" / "train.csv")]
        assert steps == sorted(set(steps), key=int)  # each step once: the rows after the checkpoint were dropped
        assert [{k: r[k] for k in keep} for r in rows(whole / f"seed{seed}" / "train.csv")] == [
            {k: r[k] for k in keep} for r in rows(split / f"seed{seed}" / "train.csv") if int(r["step"]) % 100 == 0
        ]
        assert [r["return_mean"] for r in rows(whole / f"seed{seed}" / "eval.csv")] == [
            r["return_mean"] for r in rows(split / f"seed{seed}" / "eval.csv")
        ]


@pytest.mark.parametrize(
    "seeds, message",
    [
        ("seeds=[]", "seeds must list at least one seed"),
        ("seeds=[1,2,1]", "seeds lists 1 more than once"),
        ("seeds=[a,b]", "seeds"),
        ("seeds=[-1,2]", "seeds must be non-negative integers"),
    ],
)
def test_a_bad_seeds_value_is_one_clear_error(tmp_path, seeds, message):
    done = train_here(TINY + [seeds], tmp_path)
    assert done.returncode == 1
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert "Traceback" not in done.stderr


def test_seed_and_seeds_together_are_refused(tmp_path):
    done = train_here(TINY + ["seeds=[0,1]", "seed=3"], tmp_path)
    assert done.returncode == 1 and "seed and seeds cannot be combined" in done.stderr, done.stderr
    with pytest.raises(ValueError, match="seed and seeds cannot be combined"):
        run_training(TINY + ["seeds=[0,1]", "seed=3"], run_dir=tmp_path / "api")


def test_a_learner_directory_is_a_run_for_every_command(tiny_study, tmp_path, capsys):
    """load_policy, evaluate sweep=, plot curves, resume= and init_from= on a study's learners."""
    import etsac
    from etsac import evaluate, plot

    study = copy_of(tiny_study, tmp_path)
    first = (study / "train.log").read_text().splitlines()[0]  # the first line says how many learners it trains
    assert "training a study of 2 learners (seeds 4, 5) on static2d (paper preset) in " in first, first
    policy = etsac.load_policy(study / "seed5")
    assert policy(torch.zeros(3, policy.state_dim)).shape == (3, policy.action_dim)
    assert evaluate.main([f"sweep={study}", "episodes=4"]) == 0, capsys.readouterr().err
    aggregated = list(csv.DictReader(open(study / "aggregate" / "aggregate.csv", newline="")))
    assert len(aggregated) == 1 and "static2d" in str(aggregated[0])  # the two learners: one group of two seeds
    assert plot.main(["curves", f"{study}/seed4", f"{study}/seed5", f"out={tmp_path}/curves.png"]) == 0
    assert (tmp_path / "curves.png").is_file()
    resumed = train_here([f"resume={study}/seed4", "total_steps=400"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    assert read_checkpoint(study / "seed4" / "checkpoints" / "latest.pt")["counters"]["step"] == 400
    tuned = train_here(TINY + [f"init_from={study}/seed5", f"hydra.run.dir={tmp_path}/tuned"], tmp_path)
    assert tuned.returncode == 0, tuned.stderr


def test_a_study_started_from_a_study_takes_each_learner_from_the_learner_of_its_seed(tiny_study, tmp_path):
    from etsac.training.start import start

    cfg = tiny_config("scenario=static2d", "seeds=[5,4]", f"init_from={tiny_study}", "scenario.reward.zeta_ou=0.1")
    tuned = start(cfg, tmp_path / "tuned")
    assert isinstance(tuned, Study) and tuned.counters.step == 0  # a new study: C = 0, empty buffers
    for k, seed in enumerate((5, 4)):
        saved = read_checkpoint(tiny_study / f"seed{seed}" / "checkpoints" / "latest.pt")["agent"]
        mine = tuned.agent.learner_state_dict(k)
        for name in ("actor", "critic", "critic_target"):
            assert all(torch.equal(mine[name][key], saved[name][key]) for key in saved[name]), (seed, name)
        assert torch.equal(mine["log_alpha"], saved["log_alpha"]), seed
    first, second = (tuned.agent.learner_state_dict(k)["actor"] for k in (0, 1))
    assert any(not torch.equal(first[key], second[key]) for key in first)  # two learners, two sources


def test_a_study_source_is_refused_for_a_single_run_or_a_seed_it_lacks(tiny_study, tmp_path):
    single = train_here(
        [*TINY, "scenario=static2d", f"init_from={tiny_study}", f"hydra.run.dir={tmp_path}/a"], tmp_path
    )
    assert single.returncode == 1
    assert single.stderr.strip().splitlines() == [
        f"etsac.train: init_from={tiny_study} is a study: start a study from it with seeds among its own ([4, 5]), "
        f"each learner from the learner of its seed, or name one learner, e.g. init_from={tiny_study}/seed4."
    ]
    lacking = train_here(
        [*TINY, "scenario=static2d", "seeds=[4,6]", f"init_from={tiny_study}", f"hydra.run.dir={tmp_path}/b"], tmp_path
    )
    assert lacking.returncode == 1
    assert lacking.stderr.strip().splitlines() == [
        f"etsac.train: init_from={tiny_study} holds no learner of seed 6: a study started from a study takes "
        "each learner from the learner of its seed, so give seeds among [4, 5]."
    ]
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()
