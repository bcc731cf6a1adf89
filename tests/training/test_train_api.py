"""etsac.train.run_training: the example of docs/configuration.md runs as written, and its refusals."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from etsac.train import run_training
from etsac.training.config import ConfigError

DOC = Path(__file__).resolve().parents[2] / "docs" / "configuration.md"


def documented_example() -> str:
    section = DOC.read_text().split("## Training from Python", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.DOTALL).group(1)


def test_the_documented_example_trains_and_returns_its_run(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(documented_example(), namespace)  # noqa: S102 - our own documentation
    result = namespace["result"]
    assert result.run_dir == Path("runs/api-demo")
    assert (tmp_path / "runs/api-demo/checkpoints/latest.pt").is_file() and (
        tmp_path / "runs/api-demo/eval.csv"
    ).is_file()
    assert set(result.metrics) >= {"return_mean", "success_rate", "timeout_rate"}
    assert "runs/api-demo" in capsys.readouterr().out
    with pytest.raises(ConfigError, match="already holds a run"):
        run_training(["total_steps=10"], run_dir="runs/api-demo")


@pytest.mark.parametrize(
    "overrides, match",
    [
        (["agent.gamma=1.5"], "gamma must be in"),
        (["scenario=nowhere"], "Could not find 'scenario/nowhere'"),
        (["resume=outputs/x"], "resume it from the command line|resume one with"),
    ],
)
def test_bad_overrides_are_one_sentence(tmp_path, overrides, match):
    with pytest.raises(ConfigError, match=match):
        run_training(overrides, run_dir=tmp_path / "run")
    assert not (tmp_path / "run").exists()
