"""``etsac.evaluate`` on the benchmark: ``layouts=bench:...`` names the frozen splits, their own step
limits hold, results come per family and tier; random episodes of ``layout.families`` too."""

from __future__ import annotations

import csv
import json

from etsac.command_line import run_cli
from etsac.evaluate import main
from etsac.sim.layouts.families.splits import SPLIT_SIZE, split_layouts
from etsac.sim.layouts.make_splits import main as make_splits


def evaluate(argv, capsys):
    code = run_cli(main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_split_by_name_reports_per_family_and_tier(tmp_path, capsys):
    out = tmp_path / "cup"
    argv = ["policy=apf", "scenario=static2d", "layouts=bench:static2d/cup/easy", f"out={out}"]
    code, printed, _ = evaluate(argv, capsys)
    assert code == 0
    assert "== per family and tier" in printed and "cup/easy" in printed
    summary = json.loads((out / "summary.json").read_text())
    family = [r for r in summary["results"] if r["set"] == "family"]
    assert [r["name"] for r in family] == ["cup/easy"] and family[0]["metrics"]["episodes"] == SPLIT_SIZE
    with open(out / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert {"set": "family", "name": "cup/easy"}.items() <= rows[-1].items()
    limits = {lay.name: lay.step_limit for lay in split_layouts("static2d/cup/easy")}
    with open(out / "episodes.csv", newline="") as f:
        episodes = list(csv.DictReader(f))
    assert {(row["family"], row["tier"]) for row in episodes} == {("cup", "easy")}
    timeouts = [(row["name"], int(row["length"])) for row in episodes if row["outcome"] == "timeout"]
    assert timeouts, "APF times out in cups"
    assert all(length == limits[name] for name, length in timeouts)  # each layout's own step limit


def test_a_wrong_split_name_exits_with_one_line(capsys):
    code, _, err = evaluate(["policy=random", "scenario=static2d", "layouts=bench:static2d/convoy"], capsys)
    assert code == 2 and "static2d's benchmark has no family 'convoy'" in err
    assert err.strip().count("\n") == 0


def test_random_episodes_of_the_families_report_per_cell(tmp_path, capsys):
    out = tmp_path / "random"
    argv = [
        "policy=random",
        "scenario=static2d",
        "scenario.layout.families=[cup,forest]",
        "scenario.layout.tier=hard",
        "scenario.max_steps=400",
        "episodes=12",
        f"out={out}",
    ]
    code, printed, _ = evaluate(argv, capsys)
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    cells = {r["name"]: r["metrics"]["episodes"] for r in summary["results"] if r["set"] == "family"}
    assert set(cells) <= {"cup/hard", "forest/hard"} and sum(cells.values()) == 12
    with open(out / "episodes.csv", newline="") as f:
        labels = [f"{row['family']}/{row['tier']}" for row in csv.DictReader(f)]
    assert {name: labels.count(name) for name in cells} == cells


def test_make_splits_writes_a_split_that_evaluate_reads(tmp_path, capsys):
    assert make_splits(["--family", "v_pocket", "--tier", "easy", "--size", "2", "--out", str(tmp_path)]) == 0
    path = tmp_path / "v_pocket-easy.yaml"
    code, _, _ = evaluate(["policy=random", "scenario=static2d", f"layouts={path}", f"out={tmp_path / 'e'}"], capsys)
    assert code == 0
