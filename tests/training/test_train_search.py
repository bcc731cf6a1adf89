"""A Hydra-native search: ``main`` returns the objective, ``+search=fast`` runs Optuna over it."""

from __future__ import annotations

import csv

import pytest
import yaml

from etsac.train import objective

from .conftest import TINY, train_here


def test_objective_is_the_final_selection_success_else_the_last_evaluation():
    assert objective({"success_rate": 0.3, "selection_success_rate": 0.75}) == 0.75
    assert objective({"success_rate": 0.3}) == 0.3  # select_episodes=0


@pytest.mark.slow  # a search of a few tiny trials through Hydra's Optuna sweeper (about 10 s)
def test_optuna_search_over_the_fast_space_maximises_what_main_returns(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_optuna_sweeper")
    sweep = tmp_path / "sweep"
    done = train_here(  # Hydra's Optuna sweeper in this process: the multirun's subprocess is test_train_cli's
        [
            "-m",
            "preset=fast",
            "+search=fast",
            "hydra.sweeper.n_trials=2",
            "hydra.sweeper.n_jobs=1",
            *TINY,
            "max_minutes=0",
            "num_envs=4",
            "agent.learning_starts=256",
            "total_steps=400",
            "select_episodes=8",
            f"hydra.sweep.dir={sweep}",
        ],
        tmp_path,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    finals = []
    for trial in ("0", "1"):
        with open(sweep / trial / "selection.csv", newline="") as handle:
            rows = list(csv.DictReader(handle))
        assert int(rows[-1]["step"]) == 400 and rows[-1]["episodes"] == "8"
        finals.append(float(rows[-1]["success_rate"]))
        overrides = yaml.safe_load((sweep / trial / ".hydra" / "overrides.yaml").read_text())
        assert any(o.startswith("agent.tau=") for o in overrides)  # the search space was sampled
    results = yaml.safe_load((sweep / "optimization_results.yaml").read_text())
    assert results["best_value"] == pytest.approx(max(finals))
    assert set(results["best_params"]) == {
        "agent.actor_lr",
        "agent.critic_lr",
        "agent.tau",
        "agent.updates_per_step",
        "agent.init_alpha",
    }
