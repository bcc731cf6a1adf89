"""Robustness grids: ``python -m etsac.evaluate ... grid.scenario.<field>=v1,v2`` and
``python -m etsac.plot robustness``. Each grid point is the plain evaluation with
``scenario.<field>=<v>`` on the same episodes; the rules and refusals of docs/evaluation.md
("Robustness sweeps"). Tiny: 8 episodes per point, short episodes."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field

import pytest
import torch

from etsac.command_line import UsageError, run_cli
from etsac.evaluate import main
from etsac.evaluation.metrics import mean_interval
from etsac.evaluation.robustness import METRICS, grid_points, is_range_field, parse_grid
from etsac.plot import main as plot_main
from etsac.sim import scenario_config

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
APF = ["policy=apf", "scenario=static2d", "batch=4", "episodes=8"]
FAST = ("scenario.max_steps=120", "scenario.integration.physics_dt=0.5")  # short episodes, one RK4 step a period


def evaluate(argv, capsys):
    code = run_cli(main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def plot(argv, capsys):
    code = run_cli(plot_main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def plain_metrics(argv, out, capsys):
    """The random-layout metrics of a plain ``etsac.evaluate`` (summary.json)."""
    code, _, err = evaluate([*argv, f"out={out}"], capsys)
    assert code == 0, err
    return json.loads((out / "summary.json").read_text())["results"][0]["metrics"]


def test_one_key_grid_matches_plain_evaluations(tmp_path, capsys):
    out = tmp_path / "grid"
    code, stdout, err = evaluate([*APF, *FAST, "grid.scenario.sensing.rho_max=4.5,7", f"out={out}"], capsys)
    assert code == 0, err
    assert "[2/2] sensing.rho_max=7" in stdout
    table = read_csv(out / "robustness.csv")
    header, rows = table[0], table[1:]
    expected = ["scenario.sensing.rho_max", "policy", "scenario", "episodes"]
    for metric in (
        "success_rate",
        "collision_rate",
        "out_of_area_rate",
        "timeout_rate",
        "unsafe_episode_rate",
        "safe_success_rate",
        "path_ratio_mean",
        "return_mean",
    ):
        expected += [metric, f"{metric}_ci_low", f"{metric}_ci_high"]
    assert header == expected
    assert [r[:4] for r in rows] == [["4.5", "apf", "static2d", "8"], ["7", "apf", "static2d", "8"]]
    document = json.loads((out / "robustness.json").read_text())
    assert document["format"] == "etsac-robustness-v1" and document["policy"] == "apf" and document["episodes"] == 8
    assert document["arguments"]["grid"] == {"scenario.sensing.rho_max": "4.5,7"}
    assert document["arguments"]["scenario"] == {"max_steps": 120, "integration": {"physics_dt": 0.5}}
    for value, entry in zip(("4.5", "7"), document["rows"]):
        plain = plain_metrics([*APF, *FAST, f"scenario.sensing.rho_max={value}"], tmp_path / f"plain{value}", capsys)
        assert entry["overrides"] == {"sensing": {"rho_max": float(value)}}
        for key in (
            "success_rate",
            "collision_rate",
            "timeout_rate",
            "unsafe_episode_rate",
            "return_mean",
            "path_ratio_mean",
            "success_rate_ci_low",
            "success_rate_ci_high",
        ):
            assert entry[key] == plain[key], key  # the same episodes: exactly the same numbers
        rates = sum(entry[f"{k}_rate"] for k in ("success", "collision", "out_of_area", "timeout"))
        assert rates == pytest.approx(1.0)
        for metric in METRICS:
            low, value_, high = entry[f"{metric}_ci_low"], entry[metric], entry[f"{metric}_ci_high"]
            assert low is None or low <= value_ <= high, metric


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_two_key_grid_is_the_cartesian_product_and_each_point_applies(tmp_path, capsys):
    out = tmp_path / "grid2"
    slots = "scenario.max_obstacles=6"  # a fixed override beside the grid: room for 0 to 6 obstacles
    argv = [*APF, slots, "grid.scenario.max_steps=5,120", "grid.scenario.layout.num_static=0,6", f"out={out}"]
    code, _, err = evaluate(argv, capsys)
    assert code == 0, err
    table = read_csv(out / "robustness.csv")
    header, rows = table[0], [dict(zip(table[0], r)) for r in table[1:]]
    assert header[:2] == ["scenario.max_steps", "scenario.layout.num_static"]
    assert [(r["scenario.max_steps"], r["scenario.layout.num_static"]) for r in rows] == [
        ("5", "0"),
        ("5", "6"),
        ("120", "0"),
        ("120", "6"),
    ]  # the first key outermost
    assert all(float(r["timeout_rate"]) == 1.0 for r in rows[:2])  # 5 steps (2.5 s) cannot reach a target 30 m away
    assert float(rows[2]["unsafe_episode_rate"]) == 0.0  # no obstacle, never unsafe
    plain = plain_metrics(
        [*APF, slots, "scenario.max_steps=120", "scenario.layout.num_static=6"], tmp_path / "p", capsys
    )
    last = json.loads((out / "robustness.json").read_text())["rows"][3]
    assert last["success_rate"] == plain["success_rate"] and last["return_mean"] == plain["return_mean"]
    assert last["unsafe_episode_rate"] == plain["unsafe_episode_rate"]


def test_a_scalar_on_a_range_field_means_the_fixed_range(tmp_path, capsys):
    base = ["policy=apf", "scenario=dynamic2d", "episodes=8", "batch=8", "scenario.max_steps=60"]
    out = tmp_path / "speed"
    code, _, err = evaluate([*base, "grid.scenario.layout.moving_speed=0.5,[0.3, 1.0]", f"out={out}"], capsys)
    assert code == 0, err
    document = json.loads((out / "robustness.json").read_text())
    assert [r["overrides"] for r in document["rows"]] == [
        {"layout": {"moving_speed": [0.5, 0.5]}},
        {"layout": {"moving_speed": [0.3, 1.0]}},
    ]
    assert [r["scenario.layout.moving_speed"] for r in document["rows"]] == ["0.5", "[0.3, 1.0]"]
    assert document["grid"][0]["is_range"] is True
    fixed = plain_metrics([*base, "scenario.layout.moving_speed=[0.5,0.5]"], tmp_path / "fixed", capsys)
    assert document["rows"][0]["return_mean"] == fixed["return_mean"]
    assert document["rows"][0]["success_rate"] == fixed["success_rate"]
    # a plain scenario.<field>= override has no such rule: a number is not a range there
    assert evaluate([*base, "scenario.layout.moving_speed=0.5"], capsys)[0] == 2


def test_the_range_rule_and_the_field_check_follow_the_scenario():
    scenario = scenario_config("dynamic2d")
    axes = parse_grid({"scenario.layout.moving_speed": "0.2,0.4", "scenario.layout.num_moving": "1,2"}, scenario)
    assert [a.is_range for a in axes] == [True, False]
    points = grid_points(axes)
    assert len(points) == 4 and points[1].overrides == {"layout": {"moving_speed": [0.2, 0.2], "num_moving": 2}}
    for point in points:  # every point is a valid scenario with the override in place
        merged = scenario_config(scenario, **point.overrides)
        assert merged.layout.moving_speed[0] == merged.layout.moving_speed[1]
    with pytest.raises(UsageError, match="vehicle has no 'mass'"):
        parse_grid({"scenario.vehicle.mass": "1,2"}, scenario)
    assert [a.is_range for a in parse_grid({"scenario.vehicle.f_u": "[1,2,3]"}, scenario)] == [False]  # a 3-tuple


def test_a_range_is_a_declared_pair_not_any_two_numbers():
    @dataclass
    class Section:
        pair: tuple[float, float] = (0.0, 1.0)
        steps: tuple[int, int] = (0, 2)
        vector: list[float] = field(default_factory=lambda: [1.0, 0.5])  # per-input factors: not a range
        triple: tuple[float, float, float] = (1.0, 2.0, 3.0)
        speed: float = 1.0

    section = Section()
    assert [is_range_field(section, n) for n in ("pair", "steps", "vector", "triple", "speed")] == [
        True,
        True,
        False,
        False,
        False,
    ]


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_default_folder_names_the_grid_and_never_overwrites(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for argv in (
        [*FAST, "grid.scenario.sensing.rho_max=5,7"],
        [*FAST, "grid.scenario.sensing.rho_max=5,7"],
        [*FAST, "grid.scenario.sensing.rho_max=4,7"],
        [*FAST],
    ):
        assert evaluate([*APF[:3], "episodes=2", *argv], capsys)[0] == 0  # APF without its episodes=
    names = sorted(p.name for p in (tmp_path / "outputs" / "evaluation" / "apf-static2d").iterdir())
    grids = [n for n in names if "-grid-rho_max-g" in n]
    assert len(grids) == 3 and len({n.split("-g")[-1].split("-")[0] for n in grids}) == 2  # two grids, one taken twice
    assert sum(n.endswith("-2") for n in grids) == 1
    assert all((tmp_path / "outputs" / "evaluation" / "apf-static2d" / n / "robustness.csv").is_file() for n in grids)
    plain = [n for n in names if n not in grids]
    assert (
        len(plain) == 1 and (tmp_path / "outputs" / "evaluation" / "apf-static2d" / plain[0] / "summary.json").is_file()
    )


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["grid.scenario.sensing.rho_mx=3,5"],
            "grid.scenario.sensing.rho_mx is not a scenario field (scenario.sensing has no 'rho_mx'",
        ),
        (["grid.scenario.sensing=3,5"], "grid.scenario.sensing is a section of the scenario, not a field"),
        (["grid.scenario.max_steps.limit=3"], "scenario.max_steps is a value, not a section"),
        (["grid.apf.repulsion=1,2"], "grid.apf.repulsion is not a scenario field"),
        (
            ["grid.scenario.sensing.rho_max=0.5,5"],
            "grid point scenario.sensing.rho_max=0.5: scenario 'static2d': sensing.rho_max (0.5)",
        ),
        (
            ["grid.scenario.layout.num_static=2,lots"],
            "grid point scenario.layout.num_static=lots: invalid scenario configuration",
        ),
        (["grid.scenario.layout.num_static=2,,3"], "has an empty value"),
        (["grid.scenario.layout.moving_speed=[0.3,1.0"], "unbalanced brackets"),
        (["grid.scenario.max_steps=5,5"], "grid.scenario.max_steps lists 5 more than once"),
        (
            ["grid.scenario.max_steps=5", "grid.scenario.layout.num_static=1", "grid.scenario.sensing.rho_s=1"],
            "a grid has at most 2 keys",
        ),
        (["grid.scenario.max_steps=5", "grid.scenario.max_steps=6"], "grid.scenario.max_steps is given twice"),
        (["scenario.max_steps=50", "grid.scenario.max_steps=5,6"], "scenario.max_steps is both fixed"),
        (["grid.scenario.max_steps=5,6", "layouts=suite:static2d"], "cannot be combined with layouts="),
        (["grid.scenario.max_steps=5,6", "episodes=0"], "a grid needs episodes of at least 1"),
    ],
)
def test_grid_refusals_are_one_line_before_anything_runs(argv, message, tmp_path, capsys):
    base = APF[:3] if any(a.startswith("episodes=") for a in argv) else APF
    code, stdout, err = evaluate([*base, *argv, f"out={tmp_path / 'x'}"], capsys)
    assert code == 2 and err.startswith("error: ") and message in err and err.count("\n") == 1, err
    assert "[1/" not in stdout and not (tmp_path / "x").exists()  # nothing ran, nothing written


def test_grid_with_sweep_is_refused(tmp_path, capsys):
    code, _, err = evaluate([f"sweep={tmp_path}", "grid.scenario.max_steps=5,6"], capsys)
    assert code == 2 and "cannot be combined with sweep=" in err and err.count("\n") == 1


def test_grid_on_a_checkpoint_keeps_its_dimension(run_dir, tmp_path, capsys):
    out = tmp_path / "sac"
    code, _, err = evaluate(
        [f"run={run_dir}", "episodes=3", "scenario.max_steps=20", "grid.scenario.layout.num_static=1,3", f"out={out}"],
        capsys,
    )
    assert code == 0, err
    rows = json.loads((out / "robustness.json").read_text())["rows"]
    assert [r["policy"].startswith("sac:") and r["policy"].endswith("latest.pt") for r in rows] == [True, True]
    code, _, err = evaluate([f"run={run_dir}", "episodes=3", "grid.scenario.dim=2,3"], capsys)
    assert code == 2 and "grid point scenario.dim=3: scenario overrides change dim to 3" in err


def test_mean_interval_is_the_normal_approximation():
    values = torch.tensor([1.0, 2.0, 3.0, 4.0])
    low, high = mean_interval(values)
    half = 1.959964 * math.sqrt(5 / 3) / 2  # sample std sqrt(5/3), n = 4
    assert low == pytest.approx(2.5 - half, rel=1e-6) and high == pytest.approx(2.5 + half, rel=1e-6)
    assert all(math.isnan(v) for v in mean_interval(torch.tensor([1.0])))
    assert mean_interval(torch.full((5,), 2.0)) == (2.0, 2.0)


@pytest.fixture(scope="module")
def two_tables(tmp_path_factory):
    """robustness.csv of APF and of the random policy on the same one-key grid, and a two-key grid."""
    root = tmp_path_factory.mktemp("robustness")
    for policy in ("apf", "random"):
        assert (
            run_cli(
                main,
                [
                    f"policy={policy}",
                    "scenario=static2d",
                    "episodes=4",
                    *FAST,
                    "grid.scenario.sensing.rho_max=4,7",
                    f"out={root / policy}",
                ],
            )
            == 0
        )
    assert (
        run_cli(
            main,
            [
                "policy=apf",
                "scenario=static2d",
                "episodes=4",
                *FAST,
                "grid.scenario.sensing.rho_max=4,7",
                "grid.scenario.layout.num_static=1,6",
                f"out={root / 'two'}",
            ],
        )
        == 0
    )
    return root


def test_plot_two_files_writes_a_png(two_tables, tmp_path, capsys):
    out = tmp_path / "r.png"
    code, stdout, err = plot(
        [
            "robustness",
            str(two_tables / "apf" / "robustness.csv"),
            str(two_tables / "random"),
            "--labels",
            "apf,random",
            "--metric",
            "success_rate",
            "--out",
            str(out),
        ],
        capsys,
    )
    assert code == 0, err
    assert "wrote" in stdout
    data = out.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000
    for metric in ("path_ratio_mean", "return_mean"):  # the random policy's path ratio is empty: a gap, no error
        assert (
            plot(
                [
                    "robustness",
                    str(two_tables / "apf"),
                    str(two_tables / "random"),
                    f"metric={metric}",
                    f"out={tmp_path / (metric + '.png')}",
                ],
                capsys,
            )[0]
            == 0
        )


def test_plot_a_two_key_file_draws_one_line_per_second_value(two_tables, tmp_path, capsys):
    from etsac.plotting.robustness import read_robustness_csv, robustness_figure

    fig = robustness_figure([read_robustness_csv(two_tables / "two")])
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert labels == ["apf, layout.num_static=1", "apf, layout.num_static=6"]
    assert [list(line.get_xdata()) for line in fig.axes[0].get_lines()] == [[4.0, 7.0], [4.0, 7.0]]
    assert plot(["robustness", str(two_tables / "two"), f"out={tmp_path / 't.png'}"], capsys)[0] == 0


@pytest.mark.parametrize(
    "files, extra, message",
    [
        (["apf", "two"], [], "has the grid column(s) scenario.sensing.rho_max, scenario.layout.num_static but"),
        (["two", "two"], [], "plot one two-key file at a time"),
        (["apf", "random"], ["labels=a"], "labels has 1 names for 2 file(s)"),
        (["apf"], ["metric=energy_mean"], "metric must be one of"),
        (["nowhere"], [], "does not exist"),
        ([], [], "robustness needs at least one robustness.csv"),
    ],
)
def test_plot_refusals(files, extra, message, two_tables, tmp_path, capsys):
    code, _, err = plot(
        ["robustness", *[str(two_tables / f) for f in files], *extra, f"out={tmp_path / 'x.png'}"], capsys
    )
    assert code == 2 and message in err and err.count("\n") == 1, err
    assert not (tmp_path / "x.png").exists()
