"""One rule per kind of value across etsac.evaluate, etsac.plot, make_env and the Python functions:
seeds non-negative, counts and threads bounded, APF gains finite and named as the gain."""

from __future__ import annotations

import math

import numpy as np
import pytest

from etsac.baselines import APFGains
from etsac.command_line import UsageError, run_cli
from etsac.evaluate import main as evaluate_main
from etsac.evaluation.argument_rules import check_seed, check_threads, usable_cores
from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.sources import policy_source
from etsac.plot import main as plot_main
from etsac.sim import make_env

APF = ["policy=apf", "scenario=static2d"]


def error_of(main, argv, capsys):
    assert run_cli(main, argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    return err[len("error: ") : -1]


@pytest.mark.parametrize(
    "main, argv, message",
    [
        (evaluate_main, [*APF, "seed=-1"], "seed must be a non-negative integer, got -1."),
        (evaluate_main, [*APF, "threads=0"], "threads must be an integer of at least 1, got 0."),
        (evaluate_main, [*APF, "apf.repulsion=inf"], "apf.repulsion must be a finite number, got inf."),
        (evaluate_main, [*APF, "apf.influence=nan"], "apf.influence must be a finite number, got nan."),
        (evaluate_main, [*APF, "apf.repulsion=-1"], "apf.repulsion must be non-negative, got -1.0."),
        (plot_main, ["trajectory", *APF, "seed=-1"], "seed must be a non-negative integer, got -1."),
        (plot_main, ["trajectory", *APF, "markers=-3"], "markers must be an integer of at least 1, got -3."),
        (plot_main, ["trajectory", *APF, "frames=1"], "frames must be an integer of at least 2, got 1."),
        (
            plot_main,
            ["trajectory", *APF, "markers=500"],
            "markers=500 is more than the 101 poses of a static2d episode (max_steps 100 + 1); "
            "give at most markers=101.",
        ),
    ],
)
def test_each_value_is_refused_by_one_sentence(main, argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert error_of(main, argv, capsys) == message
    assert list(tmp_path.iterdir()) == []


def test_threads_are_bounded_by_the_usable_cores(capsys):
    cores = usable_cores()
    assert check_threads(cores) == cores
    message = error_of(evaluate_main, [*APF, f"threads={cores + 1}"], capsys)
    assert message.endswith(f"give at most threads={cores}.") and f"the {cores} core" in message


def test_the_python_api_follows_the_same_rules():
    with pytest.raises(ValueError, match=r"^seed must be a non-negative integer, got -1\.$"):
        make_env("static2d", 2, seed=-1)
    assert make_env("static2d", 2, seed=np.int64(3)).seed == 3  # numpy integers are integers
    with pytest.raises(ValueError, match="seed must be a non-negative integer, got 1.5"):
        make_env("static2d", 2, seed=1.5)
    with pytest.raises(ValueError, match=r"^APFGains.repulsion must be a finite number, got inf\.$"):
        APFGains(repulsion=math.inf).validate()
    apf = policy_source({"policy": "apf", "scenario": "static2d"}, set(), {}, {})
    with pytest.raises(UsageError, match="seed must be a non-negative integer, got -1"):
        evaluate_policy(apf, None, episodes=2, seed=-1)
    with pytest.raises(UsageError, match="batch must be an integer of at least 1, got 0"):
        evaluate_policy(apf, None, episodes=2, batch=0)
    with pytest.raises(UsageError, match="must be a non-negative integer, got True"):
        check_seed(True)
