"""``python -m etsac.evaluate sweep=<multirun>``: runs found, grouped by what differs, evaluated
once, aggregated across seeds (hand-checked means), and the files written; the pure helpers on
hand-made inputs."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys

import pytest
import torch
import yaml

from etsac.command_line import run_cli
from etsac.evaluate import main
from etsac.evaluation import aggregate
from tests.run_files import write_checkpoint, write_eval_csv


def fake_run(path, scenario, seed, overrides):
    """A run folder as etsac.train writes it: config.yaml, checkpoints/, eval.csv, .hydra/overrides.yaml."""
    write_checkpoint(path / "checkpoints" / "latest.pt", scenario, seed=seed)
    checkpoint = torch.load(path / "checkpoints" / "latest.pt", weights_only=False)
    checkpoint["config"]["total_steps"] = checkpoint["counters"]["step"]  # a run that reached its C_max
    torch.save(checkpoint, path / "checkpoints" / "latest.pt")
    (path / "config.yaml").write_text(yaml.safe_dump({"seed": seed, "scenario": {"name": scenario}}))
    (path / ".hydra").mkdir(parents=True, exist_ok=True)
    (path / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    write_eval_csv(path / "eval.csv", [0, 100, 200], [-2.0 - seed, -1.5, -0.5 + 0.1 * seed])


@pytest.fixture()
def sweep(tmp_path):
    root = tmp_path / "multirun"
    for job, (scenario, seed) in enumerate([("static2d", 0), ("static2d", 1), ("dynamic2d", 0), ("dynamic2d", 1)]):
        fake_run(root / str(job), scenario, seed, [f"scenario={scenario}", f"seed={seed}", "total_steps=300"])
    (root / "multirun.yaml").write_text("not a run\n")
    return root


def test_find_runs_in_job_order_and_group_labels_drop_shared_overrides(sweep):
    runs = aggregate.find_runs(sweep)
    assert [r.name for r in runs] == ["0", "1", "2", "3"]
    overrides = [["scenario=static2d", "total_steps=300", "agent.tau=0.01"], ["scenario=static2d", "total_steps=300"]]
    assert aggregate.group_labels(overrides) == ["scenario=static2d agent.tau=0.01", "scenario=static2d"]


def test_find_runs_follows_links_so_a_folder_of_links_gathers_several_sweeps(sweep, tmp_path):
    gathered = tmp_path / "gathered"
    gathered.mkdir()
    for name, job in (("a", "0"), ("b", "3")):
        (gathered / name).symlink_to(sweep / job, target_is_directory=True)
    assert [r.name for r in aggregate.find_runs(gathered)] == ["a", "b"]


def test_across_seeds_ignores_nan_and_counts():
    assert aggregate.across_seeds([0.5, math.nan, 1.0]) == {"mean": 0.75, "min": 0.5, "max": 1.0, "n": 2}
    assert math.isnan(aggregate.across_seeds([math.nan])["mean"])


def test_sweep_evaluates_each_run_once_and_aggregates_per_scenario(sweep, capsys):
    code = run_cli(main, [f"sweep={sweep}", "episodes=6"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert out.count("evaluating") == 4
    rows = json.loads((sweep / "aggregate" / "aggregate.json").read_text())
    assert rows["format"] == "etsac-aggregate-v1" and rows["which"] == "latest" and rows["episodes"] == 6
    groups = {g["group"]: g for g in rows["groups"]}
    assert set(groups) == {"scenario=static2d", "scenario=dynamic2d"}  # total_steps=300 is shared: not a label
    for group in groups.values():
        assert group["seeds"] == [0, 1]
        per_run = []
        for run in group["runs"]:
            summary = json.loads(
                (sweep / run.split("/")[-1] / "evaluation" / "latest-6ep-seed0" / "summary.json").read_text()
            )
            per_run.append(summary["results"][0]["metrics"]["success_rate"])
        assert group["success_rate"]["mean"] == pytest.approx(sum(per_run) / 2)
        assert group["return_at_start"]["mean"] == pytest.approx(-2.5)  # eval.csv's first rows: -2, -3
        assert group["return_last_eval"]["min"] == pytest.approx(-0.5)
    for name in ("aggregate.md", "aggregate.csv", "aggregate.png"):
        assert (sweep / "aggregate" / name).is_file()
    md = (sweep / "aggregate" / "aggregate.md").read_text()
    successes = groups["scenario=static2d"]["success_rate"]["count"]
    assert groups["scenario=static2d"]["success_rate"]["of"] == 12 and "% [" in md and f"({successes}/12)" in md
    with open(sweep / "aggregate" / "aggregate.csv", newline="") as f:
        assert [r["group"] for r in csv.DictReader(f)] == ["scenario=static2d", "scenario=dynamic2d"]
    # A second call reuses the evaluations.
    assert run_cli(main, [f"sweep={sweep}", "episodes=6"]) == 0
    out = capsys.readouterr().out
    assert out.count("reusing") == 4 and "evaluating" not in out
    # Another safe_distance is another evaluation, in a folder of its own.
    assert run_cli(main, [f"sweep={sweep}", "episodes=6", "safe_distance=5"]) == 0
    out = capsys.readouterr().out
    assert out.count("evaluating") == 4 and "reusing" not in out
    assert len(list(sweep.glob("*/evaluation/latest-6ep-seed0-safe5/summary.json"))) == 4
    assert json.loads((sweep / "aggregate" / "aggregate.json").read_text())["safe_distance"] == 5.0


def test_rliable_intervals_when_installed(sweep, capsys):
    pytest.importorskip("rliable")
    fake_run(sweep / "4", "static2d", 2, ["scenario=static2d", "seed=2", "total_steps=300"])
    assert run_cli(main, [f"sweep={sweep}", "episodes=4"]) == 0
    capsys.readouterr()
    groups = {g["group"]: g for g in json.loads((sweep / "aggregate" / "aggregate.json").read_text())["groups"]}
    stat = groups["scenario=static2d"]["return_at_start"]  # seeds 0, 1, 2: -2, -3, -4
    assert stat["iqm"] == pytest.approx(-3.0) and stat["low"] <= stat["iqm"] <= stat["high"]
    assert groups["scenario=dynamic2d"]["return_at_start"]["iqm"] is None  # two seeds: no IQM


@pytest.mark.parametrize(
    "argv, message",
    [
        (["sweep=/no/such/dir"], "is not a directory"),
        (["policy=apf"], "drop policy"),
    ],
)
def test_sweep_errors_are_one_sentence(tmp_path, capsys, argv, message):
    argv = [a if not a.startswith("policy") else a for a in argv]
    if argv[0].startswith("policy"):
        argv = [f"sweep={tmp_path}", *argv]
    assert run_cli(main, argv) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_unfinished_runs_are_skipped_unless_asked_for(sweep, capsys):
    checkpoint = torch.load(sweep / "0" / "checkpoints" / "latest.pt", weights_only=False)
    checkpoint["config"]["total_steps"] = 10**6  # still training
    checkpoint["workspace"] = {"finished": False}
    torch.save(checkpoint, sweep / "0" / "checkpoints" / "latest.pt")
    assert run_cli(main, [f"sweep={sweep}", "episodes=2"]) == 0
    out = capsys.readouterr().out
    assert f"skipping {sweep / '0'}: still training or stopped at C = 1,000 of 1,000,000" in out
    group = json.loads((sweep / "aggregate" / "aggregate.json").read_text())["groups"][0]
    assert group["group"] == "scenario=static2d" and group["seeds"] == [1]
    assert run_cli(main, [f"sweep={sweep}", "episodes=2", "unfinished=true"]) == 0
    group = json.loads((sweep / "aggregate" / "aggregate.json").read_text())["groups"][0]
    assert group["seeds"] == [0, 1]


def test_a_folder_without_runs_is_refused(tmp_path, capsys):
    assert run_cli(main, [f"sweep={tmp_path}"]) == 2
    assert "no training run" in capsys.readouterr().err


def test_markdown_table_shows_percentages_with_the_counts_they_rest_on():
    def record(seed, successes, safe, episodes=18):
        metrics = {
            "episodes": episodes,
            "success_count": successes,
            "success_rate": successes / episodes,
            "safe_success_count": safe,
            "safe_share_of_successes": safe / successes if successes else math.nan,
            "collision_count": episodes - successes,
            "collision_rate": 1 - successes / episodes,
            "out_of_area_count": 0,
            "out_of_area_rate": 0.0,
            "timeout_count": 0,
            "timeout_rate": 0.0,
        }
        return aggregate.RunRecord(f"run{seed}", "scenario=static2d", "static2d", seed, metrics)

    rows = aggregate.aggregate([record(0, 1, 1), record(1, 0, 0)])
    success, safe = rows[0]["success_rate"], rows[0]["safe_share_of_successes"]
    assert success["mean"] == pytest.approx(1 / 36) and (success["count"], success["of"]) == (1, 36)
    assert (safe["count"], safe["of"]) == (1, 1) and "count" not in rows[0]["return_mean"]  # a mean has no counts
    table = aggregate.markdown_table(rows)
    line = table.splitlines()[2]
    assert "| 2.8% [0.0%, 5.6%] (1/36) |" in line  # success: 1 of the 36 episodes of both seeds
    assert "| 100.0% [100.0%, 100.0%] (1/1) |" in line  # safe share: one seed had a success, and it was safe
    assert "| 97.2% [94.4%, 100.0%] (35/36) |" in line  # collision
    assert "counts summed over the seeds" in table
    old = aggregate.RunRecord("old", "g", "static2d", 0, {"success_rate": 0.5})  # a summary without counts
    assert "| 50.0% [50.0%, 50.0%] |" in aggregate.markdown_table(aggregate.aggregate([old]))


def test_the_aggregate_figure_says_what_it_shows():
    def record(seed, success):
        metrics = {key: 0.5 for key, _, _ in aggregate.METRICS}
        metrics.update(success_rate=success, success_count=int(100 * success), episodes=100)
        metrics.update(safe_success_count=int(50 * success), collision_count=0, out_of_area_count=0, timeout_count=0)
        return aggregate.RunRecord(f"runs/{seed}", "scenario=static2d", "static2d", seed, metrics)

    records = [record(0, 0.9), record(1, 0.7)]
    rows = aggregate.aggregate(records, reps=10)
    fig = aggregate.aggregate_figure(rows, records, {"which": "latest", "episodes": 100, "seed": 0})
    assert fig.get_suptitle() == "2 runs in 1 group: latest.pt of each on 100 held-out episodes (evaluation seed 0)"
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["scenario=static2d\n2 seeds, 200 ep"]
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert set(legend[:2]) == {"mean over seeds", "one seed"}
    (bar,) = ax.patches
    assert bar.get_height() == pytest.approx(80.0)  # the bar is the mean of the seeds' 90% and 70%


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_baselines_beside_the_trained_runs_on_the_same_episodes(sweep, capsys):
    assert run_cli(main, [f"sweep={sweep}", "episodes=6", "baselines=apf"]) == 0
    out = capsys.readouterr().out
    assert out.count("evaluating the apf baseline") == 2
    result = json.loads((sweep / "aggregate" / "aggregate.json").read_text())
    assert result["baselines"] == ["apf"]
    assert [g["group"] for g in result["groups"]] == [
        "scenario=static2d",
        "apf baseline: scenario=static2d",
        "scenario=dynamic2d",
        "apf baseline: scenario=dynamic2d",
    ]
    folder = next((sweep / "aggregate" / "baselines").glob("apf-static2d-*")) / "6ep-seed0"
    baseline = read_rows(folder / "episodes.csv")
    trained = read_rows(sweep / "0" / "evaluation" / "latest-6ep-seed0" / "episodes.csv")
    assert [r["name"] for r in baseline] == [r["name"] for r in trained]
    assert [r["straight_distance"] for r in baseline] == [r["straight_distance"] for r in trained]  # same layouts
    plain = json.loads((folder / "summary.json").read_text())["results"][0]["metrics"]
    apf_group = result["groups"][1]
    assert apf_group["success_rate"]["mean"] == pytest.approx(plain["success_rate"])
    assert "apf baseline: scenario=static2d" in (sweep / "aggregate" / "aggregate.md").read_text()
    assert run_cli(main, [f"sweep={sweep}", "episodes=6", "baselines=apf"]) == 0
    assert capsys.readouterr().out.count("reusing") == 6  # four runs, two baselines
    assert run_cli(main, [f"sweep={sweep}", "baselines=sac"]) == 2
    assert (
        "baselines must name some of apf, dwa, bug, oracle, random (comma-separated), got 'sac'"
        in capsys.readouterr().err
    )
    assert run_cli(main, ["policy=apf", "scenario=static2d", "baselines=apf"]) == 2
    assert "give sweep=<dir> too" in capsys.readouterr().err


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_rliable_is_imported_so_that_a_later_logging_config_closes_no_redirected_stream():
    """absl (rliable imports it) closes, at the next ``logging.shutdown``, the stderr it saw at import: a
    redirection then (a test's capture) must not be it. A fresh process: the import happens once."""
    pytest.importorskip("rliable")
    code = (
        "import contextlib, io, logging.config\n"
        "from etsac.evaluation.aggregate import iqm_intervals\n"
        "redirected = io.StringIO()\n"
        "with contextlib.redirect_stderr(redirected):\n"
        "    assert iqm_intervals({'a': [0.1, 0.2, 0.3]}, reps=10) is not None\n"
        "logging.config.dictConfig({'version': 1})  # as Hydra configures a job's logging\n"
        "print('closed' if redirected.closed else 'open')\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.strip() == "open", done.stderr
