"""The evaluation functions behind ``python -m etsac.evaluate``, called from Python: one policy, a
grid, a sweep, the metadata builder and the default folder; each equals what the command writes."""

from __future__ import annotations

import json

import pytest

import etsac
from etsac.command_line import UsageError, run_cli
from etsac.evaluate import main
from etsac.evaluation.grid_evaluation import evaluate_grid, grid_plan
from etsac.evaluation.metadata import etsac_version, evaluation_metadata
from etsac.evaluation.output_folder import default_out, evaluation_name
from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.sources import policy_source
from etsac.evaluation.sweep_evaluation import evaluate_sweep
from etsac.policy import load_policy
from tests.evaluation.test_aggregate import fake_run

SHORT = {"max_steps": 120}


def apf(overrides=None):
    return policy_source({"policy": "apf", "scenario": "static2d"}, set(), overrides or dict(SHORT), {})


def test_evaluate_policy_from_python_matches_the_command(tmp_path, capsys):
    lines = []
    evaluation = evaluate_policy(apf(), tmp_path / "py", episodes=5, seed=3, log=lines.append)
    assert [p.name for p in evaluation.paths] == ["summary.json", "summary.csv", "episodes.csv"]
    assert lines[0] == "policy: apf   scenario: static2d   seed: 3" and lines[-1].startswith("wrote ")
    argv = ["policy=apf", "scenario=static2d", "episodes=5", "seed=3", "scenario.max_steps=120"]
    assert run_cli(main, argv + [f"out={tmp_path / 'cli'}"]) == 0
    capsys.readouterr()
    py, cli = (json.loads((tmp_path / d / "summary.json").read_text()) for d in ("py", "cli"))
    assert py["results"] == cli["results"] and py["results"][0]["metrics"]["episodes"] == 5
    assert set(py) == set(cli) and cli["command"] == "python -m etsac.evaluate " + " ".join(
        argv + [f"out={tmp_path / 'cli'}"]
    )


def test_evaluate_policy_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    evaluation = evaluate_policy(apf(), None, episodes=2, log=lambda line: None)
    assert evaluation.paths == [] and list(tmp_path.iterdir()) == []
    assert len(evaluation.episodes) == 2 and evaluation.meta["random_episodes"] == 2


def test_one_metadata_builder_for_a_run_and_a_grid():
    source = apf()
    meta = evaluation_metadata(source, "cmd", 4, {"episodes": 9}, 3.0, arguments={"a": 1}, intervals={"x": "y"})
    assert list(meta)[:3] == ["etsac_version", "command", "arguments"]
    assert meta["etsac_version"] == etsac.__version__ == etsac_version()
    assert meta["seed"] == 4 and meta["episodes"] == 9 and meta["safe_distance"] == 3.0 and meta["x"] == "y"
    assert meta["policy_kind"] == "apf" and meta["deterministic_policy"] is False and "gains" in meta
    assert "arguments" not in evaluation_metadata(source, "cmd", 0, {})


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_a_grid_from_python(tmp_path):
    plan = grid_plan(apf, {"scenario.sensing.rho_max": "4,6"}, dict(SHORT))
    assert [s.scenario.sensing.rho_max for s in plan.sources] == [4.0, 6.0]
    rows = evaluate_grid(plan, tmp_path / "g", episodes=2, log=lambda line: None)
    assert len(rows) == 2 and (tmp_path / "g" / "robustness.csv").is_file()
    meta = json.loads((tmp_path / "g" / "robustness.json").read_text())
    assert meta["episodes"] == 2 and meta["rate_interval"] == "wilson"
    with pytest.raises(UsageError, match=r"grid point .*max_steps"):
        grid_plan(apf, {"scenario.max_steps": "10,0"}, {})


def test_a_sweep_from_python_records_each_run_as_the_command_would(tmp_path):
    root = tmp_path / "multirun"
    for job, seed in enumerate((0, 1)):
        fake_run(root / str(job), "static2d", seed, ["scenario=static2d", f"seed={seed}"])
    lines = []
    rows = evaluate_sweep(root, load_policy, episodes=2, log=lines.append)
    assert [r["group"] for r in rows] == ["scenario=static2d"] and sum("evaluating" in x for x in lines) == 2
    summary = json.loads((root / "0" / "evaluation" / "latest-2ep-seed0" / "summary.json").read_text())
    assert summary["command"] == (
        f"python -m etsac.evaluate run={root / '0'} which=latest episodes=2 seed=0 "
        f"out={root / '0' / 'evaluation' / 'latest-2ep-seed0'} batch=1000 device=cpu threads=1"
    )
    with pytest.raises(UsageError, match="is not a directory"):
        evaluate_sweep(tmp_path / "none", load_policy)


def test_the_default_folder_is_named_by_the_evaluation(run_dir):
    source = policy_source({"run": str(run_dir), "which": "best"}, set(), {}, {}, load=load_policy)
    assert evaluation_name(source, "best", 10, 2, safe_distance=3.0) == "best-10ep-seed2-safe3"
    assert default_out(source, "best", 10, 2) == run_dir / "evaluation" / "best-10ep-seed2"
    assert default_out(apf(), "latest", 10, 2).parts[:3] == ("outputs", "evaluation", "apf-static2d")
