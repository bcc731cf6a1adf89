"""``python -m etsac.evaluate``: every source of a policy, the output files, and each user error
as one line with exit status 2. Runs in-process (run_cli) except one real subprocess."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from dataclasses import fields

import pytest
import yaml

from etsac.baselines import APFGains
from etsac.command_line import run_cli
from etsac.evaluate import main

FAST = ["scenario.max_steps=120", "scenario.integration.physics_dt=0.5"]  # short episodes, one RK4 step a period


def evaluate(argv, capsys):
    code = run_cli(main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_suite(path, layouts):
    path.write_text(yaml.safe_dump({"layouts": layouts}, sort_keys=False))
    return path


SUITE = [
    {
        "name": "open",
        "dim": 2,
        "start": {"position": [10.0, 10.0], "heading": 0.0},
        "target": {"center": [40.0, 10.0], "radius": 2.0},
    },
    {
        "name": "blocked",
        "dim": 2,
        "start": {"position": [10.0, 25.0], "heading": 0.0},
        "target": {"center": [40.0, 25.0]},
        "obstacles": [{"center": [25.0, 25.0], "radius": 3.0}],
    },
]


def test_apf_writes_json_and_csv(tmp_path, capsys):
    out = tmp_path / "apf"
    code, stdout, _ = evaluate(["policy=apf", "scenario=static2d", "episodes=8", f"out={out}", *FAST], capsys)
    assert code == 0
    assert "success" in stdout and "collision" in stdout and "wrote" in stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["format"] == "etsac-evaluation-v1" and summary["policy"] == "apf"
    metrics = summary["results"][0]["metrics"]
    assert summary["results"][0]["set"] == "random_layouts" and metrics["episodes"] == 8
    episodes = read_csv(out / "episodes.csv")
    assert len(episodes) == 8 and episodes[0]["name"] == "seed-0"
    successes = sum(row["outcome"] == "success" for row in episodes)
    assert metrics["success_count"] == successes and metrics["success_rate"] == pytest.approx(successes / 8)
    rates = sum(metrics[f"{k}_rate"] for k in ("success", "collision", "out_of_area", "timeout"))
    assert rates == pytest.approx(1.0)
    assert metrics["success_rate_ci_low"] <= metrics["success_rate"] <= metrics["success_rate_ci_high"]
    row = read_csv(out / "summary.csv")[0]
    assert row["set"] == "random_layouts" and float(row["success_rate"]) == pytest.approx(metrics["success_rate"])
    assert summary["gains"] == {f.name: getattr(APFGains(), f.name) for f in fields(APFGains)}
    assert summary["disturbance"] == {} and "disturbance: none (the paper's simulator)" in stdout


def test_the_summary_records_the_conditions_of_the_evaluation(tmp_path, capsys):
    out = tmp_path / "noisy"
    code, stdout, _ = evaluate(
        [
            "policy=apf",
            "scenario=static2d",
            "episodes=4",
            f"out={out}",
            "scenario.disturbance.sensors.range_noise_std=[0.3,0.3]",
            "scenario.disturbance.actuator.delay_steps=[1,1]",
            *FAST,
        ],
        capsys,
    )
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["disturbance"] == {"actuator.delay_steps": [1, 1], "sensors.range_noise_std": [0.3, 0.3]}
    assert "disturbance: actuator.delay_steps=[1, 1], sensors.range_noise_std=[0.3, 0.3]" in stdout


def test_disturbance_picks_the_conditions_of_the_episodes(run_dir, tmp_path, capsys):
    code, stdout, _ = evaluate(
        ["policy=apf", "scenario=static2d", "episodes=3", "disturbance=current", f"out={tmp_path / 'apf'}", *FAST],
        capsys,
    )
    assert code == 0 and "disturbance: current.speed=[0.5, 0.5]" in stdout
    code, _, _ = evaluate([f"run={run_dir}", "episodes=3", "disturbance=sonar"], capsys)
    assert code == 0
    folder = next((run_dir / "evaluation").glob("latest-3ep-seed0-dist-sonar*"))
    changed = json.loads((folder / "summary.json").read_text())["disturbance"]
    assert changed["sensors.range_noise_std"] == [0.3, 0.3] and all(k.startswith("sensors.") for k in changed)
    code, _, stderr = evaluate(["policy=apf", "scenario=static2d", "disturbance=storm"], capsys)
    assert code == 2 and "unknown disturbance set 'storm'; choose one of" in stderr


def test_safe_distance_judges_safety_by_the_clearances(tmp_path, capsys):
    base = ["policy=apf", "scenario=static2d", "episodes=6", *FAST]
    code, _, _ = evaluate(base + [f"out={tmp_path / 'own'}"], capsys)
    assert code == 0
    code, stdout, _ = evaluate(base + [f"out={tmp_path / 'same'}", "safe_distance=3"], capsys)
    assert code == 0 and "clearance - rho_c <= 3 m (safe_distance)" in stdout
    own, same = (json.loads((tmp_path / d / "summary.json").read_text()) for d in ("own", "same"))
    assert same["safe_distance"] == 3.0 and own["safe_distance"] is None
    assert same["results"][0]["metrics"] == own["results"][0]["metrics"]  # rho_s = 3 is the scenario's: as E_r
    code, _, _ = evaluate(base + [f"out={tmp_path / 'wide'}", "safe_distance=6"], capsys)
    wide = json.loads((tmp_path / "wide" / "summary.json").read_text())["results"][0]["metrics"]
    rows = read_csv(tmp_path / "wide" / "episodes.csv")
    expected = sum(r["outcome"] == "success" and float(r["min_clearance"]) > 6 for r in rows)
    assert code == 0 and wide["safe_success_count"] == expected
    assert wide["unsafe_step_fraction_mean"] >= own["results"][0]["metrics"]["unsafe_step_fraction_mean"]


def test_random_policy_and_apf_gain_override(tmp_path, capsys):
    code, _, _ = evaluate(
        [
            "policy=random",
            "scenario=dynamic3d",
            "episodes=4",
            "scenario.max_steps=30",
            "seed=9",
            f"--out={tmp_path / 'r'}",
        ],
        capsys,
    )
    assert code == 0
    episodes = read_csv(tmp_path / "r" / "episodes.csv")
    assert [e["name"] for e in episodes] == ["seed-9", "seed-10", "seed-11", "seed-12"]
    code, _, _ = evaluate(
        ["policy=apf", "scenario=static2d", "episodes=2", "apf.repulsion=2.5", "--out", str(tmp_path / "g"), *FAST],
        capsys,
    )
    assert code == 0
    assert json.loads((tmp_path / "g" / "summary.json").read_text())["gains"]["repulsion"] == 2.5


def test_run_dir_defaults_to_latest_in_its_evaluation_folder(run_dir, capsys):
    code, stdout, _ = evaluate([f"run={run_dir}", "episodes=3"], capsys)
    assert code == 0 and "sac:" in stdout
    summary = json.loads((run_dir / "evaluation" / "latest-3ep-seed0" / "summary.json").read_text())
    assert summary["policy_kind"] == "sac" and summary["checkpoint"].endswith("latest.pt")  # as sweep= takes
    assert summary["deterministic_policy"] is True
    code, _, _ = evaluate([f"run={run_dir}", "episodes=3", "which=best"], capsys)
    summary = json.loads((run_dir / "evaluation" / "best-3ep-seed0" / "summary.json").read_text())
    assert code == 0 and summary["checkpoint"].endswith("best.pt")


def test_one_episode_is_not_episodes(tmp_path, capsys):
    code, stdout, _ = evaluate(
        ["policy=apf", "scenario=static2d", "episodes=1", f"out={tmp_path / 'one'}", *FAST], capsys
    )
    assert code == 0 and "(1 episode)" in stdout and "episodes)" not in stdout


def test_a_sweep_directory_as_run_points_to_sweep(tmp_path, capsys):
    from tests.run_files import write_checkpoint

    sweep = tmp_path / "multirun"
    for job in ("0", "1"):
        write_checkpoint(sweep / job / "checkpoints" / "latest.pt", "static2d")
        (sweep / job / "config.yaml").write_text("seed: 0\nscenario:\n  name: static2d\n")
    for which in ([], ["which=best"]):
        code, _, err = evaluate([f"run={sweep}", *which], capsys)
        assert code == 2 and err.count("\n") == 1 and "which=" not in err  # no advice to try the other checkpoint
        assert f"'{sweep}' is a sweep directory (2 runs below it)" in err and f"sweep={sweep}" in err
        assert f"run={sweep / '0'}" in err
    code, _, err = evaluate([f"run={tmp_path / 'multirun' / '0' / 'checkpoints'}"], capsys)
    assert code == 2 and "has no checkpoints/ folder" in err and "which=" not in err


def test_evaluations_never_overwrite_each_other(tmp_path, capsys):
    from tests.run_files import write_checkpoint

    run = tmp_path / "run"
    write_checkpoint(run / "checkpoints" / "latest.pt", "static2d")
    folder = run / "evaluation"
    for argv in (["episodes=2"], ["episodes=2"], ["episodes=2", "seed=5"], ["episodes=2", *FAST]):
        assert evaluate([f"run={run}", *argv], capsys)[0] == 0
    names = {p.name for p in folder.iterdir()}
    digest = {n for n in names if n.startswith("latest-2ep-seed0-o")}  # scenario overrides: a digest of them
    assert names - digest == {"latest-2ep-seed0", "latest-2ep-seed0-2", "latest-2ep-seed5"} and len(digest) == 1
    suite = write_suite(tmp_path / "suite.yaml", SUITE)
    assert evaluate([f"run={run}", f"layouts={suite}"], capsys)[0] == 0
    assert (folder / "latest-0ep-seed0-suite" / "summary.json").is_file()  # a suite has a folder of its own


def test_checkpoint_on_a_layout_suite(run_dir, tmp_path, capsys):
    suite = write_suite(tmp_path / "suite.yaml", SUITE)
    out = tmp_path / "suite_out"
    code, stdout, _ = evaluate(
        [
            f"checkpoint={run_dir / 'checkpoints' / 'latest.pt'}",
            f"layouts={suite}",
            "episodes_per_layout=2",
            f"out={out}",
            *FAST,
        ],
        capsys,
    )
    assert code == 0
    results = json.loads((out / "summary.json").read_text())["results"]
    assert [(r["set"], r["name"], r["metrics"]["episodes"]) for r in results] == [
        ("layout", "open", 2),
        ("layout", "blocked", 2),
        ("suite", "suite", 4),
    ]  # no random episodes unless episodes= is given
    assert [e["name"] for e in read_csv(out / "episodes.csv")] == ["open", "blocked", "open", "blocked"]


def test_apf_solves_the_blocked_layout_through_the_cli(tmp_path, capsys):
    suite = write_suite(tmp_path / "suite.yaml", SUITE)
    code, _, _ = evaluate(["policy=apf", "scenario=static2d", f"layouts={suite}", f"out={tmp_path / 'o'}"], capsys)
    assert code == 0
    rows = {e["name"]: e for e in read_csv(tmp_path / "o" / "episodes.csv")}
    assert rows["open"]["outcome"] == "success" and rows["blocked"]["outcome"] == "success"
    assert float(rows["blocked"]["min_clearance"]) > 0


def test_shipped_suite_by_name(tmp_path, capsys):
    from etsac.sim import load_layouts
    from etsac.sim.layouts.suite import suite_path

    out = tmp_path / "shipped"
    code, _, _ = evaluate(["policy=apf", "scenario=dynamic2d", "layouts=suite:dynamic2d", f"out={out}", *FAST], capsys)
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    names = [lay.name for lay in load_layouts(suite_path("dynamic2d"))]
    assert [r["name"] for r in summary["results"]] == names + ["dynamic2d"]
    code, _, err = evaluate(["policy=apf", "scenario=dynamic2d", "layouts=suite:moon"], capsys)
    assert code == 2 and "no shipped layout suite 'moon'" in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["run=/no/such/run"], "run directory '/no/such/run' does not exist"),
        (["checkpoint=/no/such.pt"], "checkpoint file '/no/such.pt' does not exist"),
        (["policy=apf"], "policy=apf needs scenario="),
        (["policy=apf", "scenario=static9d"], "unknown scenario 'static9d'"),
        (["policy=fancy", "scenario=static2d"], "policy must be one of"),
        (["policy=apf", "scenario=static2d", "episodes=lots"], "episodes must be an integer"),
        (["policy=apf", "scenario=static2d", "colour=red"], "unknown argument 'colour'"),
        (["policy=apf", "scenario=static2d", "apf.stiffness=3"], "unknown APF gain"),
        (["policy=random", "scenario=static2d", "apf.repulsion=3"], "only apply to policy=apf"),
        (["policy=apf", "scenario=static2d", "episodes=0"], "nothing to evaluate"),
        (["policy=apf", "scenario=static2d", "scenario.max_steps=0"], "max_steps must be at least 1"),
        (["policy=apf", "scenario=static2d", "safe_distance=-1"], "safe_distance must be a distance of at least 0 m"),
        ([], "say what to evaluate"),
    ],
)
def test_user_errors_are_one_line_and_exit_2(argv, message, capsys):
    code, _, err = evaluate(argv, capsys)
    assert code == 2
    assert err.startswith("error: ") and message in err and err.count("\n") == 1


def test_checkpoint_errors(run_dir, tmp_path, capsys):
    code, _, err = evaluate([f"run={run_dir}", "scenario=dynamic2d"], capsys)
    assert code == 2 and "trained on scenario 'static2d' but scenario=dynamic2d" in err
    code, _, err = evaluate([f"run={run_dir}", f"checkpoint={run_dir / 'checkpoints' / 'best.pt'}"], capsys)
    assert code == 2 and "not both" in err
    code, _, err = evaluate([f"run={run_dir}", "policy=apf"], capsys)
    assert code == 2 and "takes no run=" in err
    (tmp_path / "checkpoints").mkdir()
    code, _, err = evaluate([f"run={tmp_path}"], capsys)
    assert code == 2 and "no checkpoints/latest.pt; pass which=best" in err


def test_layout_file_errors(tmp_path, capsys):
    broken = tmp_path / "broken.yaml"
    broken.write_text("layouts:\n  - name: a\n    dim: 2\n")
    code, _, err = evaluate(["policy=apf", "scenario=static2d", f"layouts={broken}"], capsys)
    assert code == 2 and "missing key(s) ['start', 'target']" in err and err.count("\n") == 1
    (tmp_path / "bad.yaml").write_text("layouts: [unclosed")
    code, _, err = evaluate(["policy=apf", "scenario=static2d", f"layouts={tmp_path / 'bad.yaml'}"], capsys)
    assert code == 2 and "not valid YAML" in err and err.count("\n") == 1
    code, _, err = evaluate(
        ["policy=apf", "scenario=static3d", f"layouts={write_suite(tmp_path / 's.yaml', SUITE)}"], capsys
    )
    assert code == 2 and "is 2D but the scenario is 3D" in err
    code, _, err = evaluate(["policy=apf", "scenario=static2d", f"layouts={tmp_path / 'none.yaml'}"], capsys)
    assert code == 2 and "does not exist" in err


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_real_process_exit_status_and_help(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "etsac.evaluate", "run=/no/such/run"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 2
    assert result.stderr.strip() == "error: run directory '/no/such/run' does not exist."
    assert run_cli(main, ["--help"]) == 0


def test_the_printed_table_has_the_safe_success_share(run_dir, capsys):
    code, stdout, _ = evaluate([f"run={run_dir}", "episodes=4", *FAST, "safe_distance=1"], capsys)
    assert code == 0
    folder = next((run_dir / "evaluation").glob("latest-4ep-seed0-safe1-o*"))
    m = json.loads((folder / "summary.json").read_text())["results"][0]["metrics"]
    (line,) = [x for x in stdout.splitlines() if x.strip().startswith("safe success")]
    assert f"({m['safe_success_count']} of the {m['success_count']} successes, " in line
    assert line.endswith("never entered an unsafe area)") and f"{100 * m['safe_success_rate']:5.1f}%" in line
