"""experiments/reproduce/benchmark.py on a tiny subset: it writes its section between the page's two
markers and nothing else, caches each method's evaluation (a rerun evaluates nothing again, one more
``--run`` only that run), reads a learned row's command back from its recorded overrides, and refuses
mistakes in one sentence before any work; the section's rules on hand-made pages."""

from __future__ import annotations

import json
import os
import shutil
import sys
from pathlib import Path

import pytest
import yaml

from tests.evaluation.test_aggregate import fake_run

from .scripts import run_script

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "experiments" / "reproduce" / "benchmark.py"
sys.path.insert(0, str(SCRIPT.parent))
from benchmark import best_entry, learned_entries, scenario_section, training_extent  # noqa: E402
from leaderboard import (  # noqa: E402,E501
    END,
    START,
    Result,
    Row,
    SectionError,
    method_colors,
    replace_section,
    success_table,
    whole_table,
)

PAGE = "# A page\n\nSomeone's prose.\n\n## Leaderboard\n\n{start}\nold table\n{end}\n\n## After\n\nMore prose.\n"


def tiny(tmp_path: Path, *extra: str, methods=("apf", "oracle")) -> list[str]:
    return [
        "--scenarios", "static2d", "--families", "cup", "--episodes-per-cell", "1", "--methods", *methods,
        "--doc", str(tmp_path / "page.md"), "--figures", str(tmp_path / "figures"), "--out", str(tmp_path / "cache"),
        *extra,
    ]  # fmt: skip


def page(tmp_path: Path) -> Path:
    path = tmp_path / "page.md"
    path.write_text(PAGE.format(start=START, end=END))
    return path


def split(text: str) -> tuple[str, str, str]:
    before, rest = text.split(START + "\n")
    inside, after = rest.split(END)
    return before, inside, after


def test_the_section_between_the_markers_and_a_cached_rerun(tmp_path):
    doc = page(tmp_path)
    done = run_script(SCRIPT, *tiny(tmp_path, "--no-gifs"))
    assert done.returncode == 0, done.stderr
    before, inside, after = split(doc.read_text())
    old_before, _, old_after = split(PAGE.format(start=START, end=END))
    assert (before, after) == (old_before, old_after)  # nothing outside the markers changed
    assert "old table" not in inside and "### static2d" in inside
    assert "| `apf` | " in inside and "| `oracle` | 100 / 100 / 100 | 100.0 |" in inside
    assert "`python -m etsac.evaluate policy=apf scenario=static2d layouts=bench:static2d`" in inside
    assert "| `cup/hard` |" in inside and "leaderboard-static2d.png" in inside
    assert (tmp_path / "figures" / "leaderboard-static2d.png").stat().st_size > 1000
    assert "static2d apf: 3 episodes" in done.stdout
    first = doc.read_text()
    again = run_script(SCRIPT, *tiny(tmp_path, "--no-gifs"))
    assert again.returncode == 0, again.stderr
    assert "static2d apf: cached" in again.stdout and "static2d oracle: cached" in again.stdout
    assert "episodes," not in again.stdout  # nothing evaluated again
    assert doc.read_text() == first


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--run", "nolabel"], "must be LABEL=PATH"),
        (["--run", "apf=/nowhere"], "must be new"),
        (["--run", "mine=/nowhere"], "no such directory"),
        (["--episodes-per-cell", "0"], "--episodes-per-cell must be between 1 and 50"),
        (["--families", "convoy"], "--families convoy: not in the splits of static2d"),
    ],
)
def test_mistakes_are_one_sentence_before_any_work(tmp_path, extra, message):
    page(tmp_path)
    done = run_script(SCRIPT, *tiny(tmp_path, *extra))
    assert done.returncode == 2 and message in done.stderr and done.stderr.count("\n") == 1
    assert not (tmp_path / "cache").exists()


def test_a_run_of_another_scenario_or_without_the_checkpoint_is_refused(tmp_path):
    page(tmp_path)
    fake_run(tmp_path / "run3d", "static3d", 0, ["scenario=static3d"])
    done = run_script(SCRIPT, *tiny(tmp_path, "--run", f"mine={tmp_path / 'run3d'}"))
    assert done.returncode == 2 and "was trained on static3d, which is not among --scenarios" in done.stderr
    fake_run(tmp_path / "run2d", "static2d", 0, ["scenario=static2d"])
    done = run_script(SCRIPT, *tiny(tmp_path, "--which", "best", "--run", f"mine={tmp_path / 'run2d'}"))
    assert done.returncode == 2 and "has no checkpoints/best.pt (--which best)" in done.stderr


def test_a_label_names_one_row_per_scenario(tmp_path):
    page(tmp_path)
    fake_run(tmp_path / "a", "static2d", 0, ["scenario=static2d"])
    fake_run(tmp_path / "b", "static2d", 1, ["scenario=static2d"])
    fake_run(tmp_path / "c", "static3d", 0, ["scenario=static3d"])
    twice = ["--run", f"mine={tmp_path / 'a'}", "--run", f"mine={tmp_path / 'b'}"]
    done = run_script(SCRIPT, *tiny(tmp_path, *twice))
    assert done.returncode == 2 and "--run label 'mine' names two rows of static2d" in done.stderr
    entries = learned_entries([f"mine={tmp_path / 'a'}", f"mine={tmp_path / 'c'}"], ["static2d", "static3d"])
    assert [(e["label"], e["scenario"]) for e in entries] == [("mine", "static2d"), ("mine", "static3d")]


def test_section_rules():
    text = PAGE.format(start=START, end=END)
    assert replace_section(text, "new\n") == text.replace("old table", "new")
    bare = "# A page\n\nProse.\n"
    appended = replace_section(bare, "body")
    assert appended.startswith(bare) and appended.endswith(f"## Leaderboard\n\n{START}\nbody\n{END}\n")
    with pytest.raises(SectionError, match="once"):
        replace_section(text + START + "\n", "x")
    with pytest.raises(SectionError, match="once"):
        replace_section(f"{END}\n{START}\n", "x")


def fake_study(path: Path, seeds: list[int]) -> None:
    overrides = ["scenario=static2d", f"seeds=[{','.join(map(str, seeds))}]", "total_steps=300"]
    for seed in seeds:
        fake_run(path / f"seed{seed}", "static2d", seed, [o for o in overrides if not o.startswith("seeds=")])
    (path / "study.yaml").write_text(
        yaml.safe_dump({"format": "etsac-study-v1", "seeds": seeds, "learners": [f"seed{s}" for s in seeds]})
    )
    (path / ".hydra").mkdir()
    (path / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))


@pytest.mark.slow
def test_learned_rows_across_seeds_one_more_run_and_the_gifs(tmp_path):
    """A study of three seeds is one row, its command its recorded overrides; a second ``--run`` later
    evaluates only that run; with GIFs the best entry is drawn (a subprocess: the one smoke run)."""
    doc = page(tmp_path)
    fake_study(tmp_path / "study", [0, 1, 2])
    first = run_script(SCRIPT, *tiny(tmp_path, "--no-gifs", "--run", f"paper={tmp_path / 'study'}"))
    assert first.returncode == 0, first.stderr
    inside = split(doc.read_text())[1]
    assert "| `paper` (3 seeds) |" in inside
    assert "`python -m etsac.train scenario=static2d 'seeds=[0,1,2]' total_steps=300`" in inside
    row = next(line for line in inside.splitlines() if line.startswith("| `paper` | "))
    assert row.count("[") >= 6  # mean [min, max] across seeds in every metric with a value
    assert "`paper`: each seed evaluated as `python -m etsac.evaluate run=<its run> which=latest" in " ".join(
        inside.split()
    )
    fake_run(tmp_path / "single", "static2d", 7, ["scenario=static2d", "seed=7"])
    done = run_script(
        SCRIPT, *tiny(tmp_path, "--run", f"paper={tmp_path / 'study'}", "--run", f"one={tmp_path / 'single'}")
    )
    assert done.returncode == 0, done.stderr
    evaluated = [line for line in done.stdout.splitlines() if "episodes," in line]
    assert evaluated == [line for line in evaluated if line.startswith("static2d one:")] and evaluated
    inside = split(doc.read_text())[1]
    assert "`python -m etsac.train scenario=static2d seed=7`" in inside
    assert "- `paper`: **" in inside and "- `one`: **" in inside  # the goal, cell by cell
    assert "### The best entry per family" in inside and "python -m etsac.plot trajectory" in inside
    from_root = Path(os.path.relpath((tmp_path / "figures" / "leaderboard-cup.gif").resolve(), ROOT)).as_posix()
    assert f"gif={from_root} " in inside or f"gif={from_root}`" in inside  # the command as run from the root
    gif = tmp_path / "figures" / "leaderboard-cup.gif"
    assert gif.stat().st_size > 1000 and "figures/leaderboard-cup.gif" in inside
    shutil.rmtree(tmp_path / "cache")


def result(name: str, success: float, score: float) -> Result:
    metrics = {"success_rate": success, "barn_score_mean": score, "collision_rate": 0.0, "timeout_rate": 1 - success}
    return Result(name, {"cup/easy": metrics, "cup/medium": metrics, "cup/hard": metrics}, metrics)


def test_learned_rows_are_the_mean_over_seeds_with_their_range():
    cells = ["cup/easy", "cup/medium", "cup/hard"]
    learned = Row(
        "mine", True, "python -m etsac.train", [result(f"seed{i}", s, s / 2) for i, s in enumerate((0.2, 0.4, 0.9))]
    )
    apf = Row("apf", False, "python -m etsac.evaluate policy=apf", [result("apf", 0.3, 0.1)])
    table = success_table([apf, learned], cells)
    assert "| `mine` (3 seeds) | 50 / 50 / 50 | 50.0 |" in table and "| `apf` | 30 / 30 / 30 | 30.0 |" in table
    whole = whole_table([apf, learned], reps=200)
    mine = next(line for line in whole.splitlines() if line.startswith("| `mine` |"))
    assert "50.0% [20.0, 90.0]" in mine and "0.250 [0.100, 0.450]" in mine
    oracle = Row("oracle", False, "", [result("oracle", 1.0, 0.5)])
    best, seed = best_entry([apf, learned, oracle], "cup")  # the oracle is a reference, never the best
    assert best is learned and learned.results[seed].name == "seed2"


def test_a_scenario_with_a_learned_row_says_how_many_cells_meet_the_goal(tmp_path):
    cells = ["cup/easy", "cup/medium", "cup/hard"]
    apf = Row("apf", False, "python -m etsac.evaluate policy=apf", [result("apf", 0.3, 0.1)])
    learned = Row("mine", True, "python -m etsac.train", [result("seed0", 0.9, 0.5)], source="run=x which=latest")
    text = scenario_section("static2d", [apf, learned], cells, tmp_path / "f.png", tmp_path / "page.md", 1)
    assert "- `mine`: **3 of 3** cells meet the goal" in text  # 90% >= 55% (easy, medium) and 80% (hard)
    assert "| `cup/hard` | `apf`: 30 · - | 80 | 90 · - ✓ |" in text
    assert "meet the goal" not in scenario_section("static2d", [apf], cells, tmp_path / "f.png", tmp_path / "p.md", 1)


def test_a_folder_of_runs_is_one_row_and_its_command_a_multirun(tmp_path):
    for seed in (0, 1):
        fake_run(
            tmp_path / "multirun" / str(seed),
            "static2d",
            seed,
            ["scenario=static2d", "total_steps=300", f"seed={seed}"],
        )
    (entry,) = learned_entries([f"mine={tmp_path / 'multirun'}"], ["static2d"])
    assert [r.name for r in entry["runs"]] == ["0", "1"] and entry["scenario"] == "static2d"
    assert entry["command"] == "python -m etsac.train -m scenario=static2d total_steps=300 seed=0,1"


def test_a_resumed_study_s_command_is_its_start_then_each_resume(tmp_path):
    study = tmp_path / "study"
    fake_study(study, [0, 1])
    for stamp, more in (("2026-01-02_00-00-00", ["max_minutes=90"]), ("2026-01-01_00-00-00", ["total_steps=600"])):
        resume = study / ".hydra_resume" / stamp
        resume.mkdir(parents=True)
        (resume / "overrides.yaml").write_text(yaml.safe_dump([f"resume=/elsewhere/{study.name}", *more, "hydra.x=1"]))
    (entry,) = learned_entries([f"mine={study}"], ["static2d"])
    assert entry["command"] == (
        "python -m etsac.train scenario=static2d 'seeds=[0,1]' total_steps=300; "
        f"python -m etsac.train resume={study} total_steps=600; python -m etsac.train resume={study} max_minutes=90"
    )


@pytest.mark.parametrize("count", [1, 5, 10, 11, 12, 20, 23])
def test_every_method_of_the_figure_has_a_colour_of_its_own(count):
    colors = method_colors(count)
    assert len(colors) == count and len(set(colors)) == count


def test_a_learned_rows_note_says_how_far_each_run_trained(tmp_path):
    """C of C_max and the wall time of all its processes, from checkpoints/latest.pt; nothing if unreadable."""
    import torch

    fake_run(tmp_path / "run", "static2d", 0, ["scenario=static2d"])
    latest = tmp_path / "run" / "checkpoints" / "latest.pt"
    checkpoint = torch.load(latest, weights_only=False)
    step = checkpoint["counters"]["step"]
    checkpoint["config"]["total_steps"] = 4 * step
    checkpoint.setdefault("workspace", {})["elapsed"] = 2043.1
    torch.save(checkpoint, latest)
    assert training_extent(tmp_path / "run") == f"C = {step:,} of {4 * step:,} steps in 34 min"
    del checkpoint["workspace"]["elapsed"]
    torch.save(checkpoint, latest)
    assert training_extent(tmp_path / "run") == f"C = {step:,} of {4 * step:,} steps"
    latest.write_bytes(b"torn")
    assert training_extent(tmp_path / "run") == ""
    assert training_extent(tmp_path / "nowhere") == ""


def test_from_three_seeds_rliable_adds_the_iqm_interval():
    pytest.importorskip("rliable")
    learned = Row("mine", True, "cmd", [result(f"seed{i}", s, s / 2) for i, s in enumerate((0.2, 0.4, 0.9, 0.5))])
    mine = whole_table([learned], reps=200).splitlines()[-1]
    assert "50.0% [20.0, 90.0]; IQM 45.0% [" in mine  # the IQM of 4 seeds: the mean of the middle two
    two = Row("two", True, "cmd", [result(f"seed{i}", s, s / 2) for i, s in enumerate((0.2, 0.4))])
    assert "IQM" not in whole_table([two], reps=200)  # fewer than three seeds: no interval


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_keep_adds_rows_beside_the_recorded_ones_without_their_runs(tmp_path):
    """Every run records its rows beside the figure; ``--keep`` keeps the recorded rows it does not
    evaluate (a learned row whose runs are gone included) with their numbers and note, and refuses
    records of other layouts before any work. In-process: the baselines' evaluations are cached."""
    from benchmark import Problem, main

    doc = page(tmp_path)
    records = tmp_path / "figures" / "leaderboard-static2d.json"
    assert main(tiny(tmp_path, "--no-gifs")) == 0
    written = json.loads(records.read_text())
    assert [r["label"] for r in written["rows"]] == ["apf", "oracle"] and written["cells"] == [
        "cup/easy",
        "cup/medium",
        "cup/hard",
    ]
    oracle_line = next(line for line in split(doc.read_text())[1].splitlines() if line.startswith("| `oracle` | 100"))
    gone = {
        **written["rows"][0],
        **{"label": "gone", "learned": True, "command": "python -m etsac.train scenario=static2d"},
        **{"source": "run=/nowhere/seed0 which=latest", "note": "`gone`: its runs `/nowhere/seed0`."},
        "written": "2026-01-01",
    }
    written["rows"].append(gone)
    records.write_text(json.dumps(written))
    assert main(tiny(tmp_path, "--no-gifs", "--keep", methods=("apf",))) == 0
    inside = split(doc.read_text())[1]
    assert oracle_line in inside and "| `gone` | " in inside  # kept as they were: numbers and rows
    flat = " ".join(inside.split())
    assert "`gone`: its runs `/nowhere/seed0`. Kept from the evaluation of 2026-01-01 (`--keep`)." in flat
    assert "Kept (`--keep`) from earlier runs of this script" in flat and "`gone` (2026-01-01)" in flat
    again = json.loads(records.read_text())
    assert [r["label"] for r in again["rows"]] == ["apf", "oracle", "gone"] and again["rows"][2] == gone
    cache = sorted(p.name for p in (tmp_path / "cache").iterdir())
    with pytest.raises(Problem, match=r"^--keep: the rows recorded in .*leaderboard-static2d\.json were evaluated on "):
        main(tiny(tmp_path, "--no-gifs", "--keep", "--episodes-per-cell", "2"))
    assert sorted(p.name for p in (tmp_path / "cache").iterdir()) == cache  # nothing evaluated
    assert main(tiny(tmp_path, "--no-gifs", methods=("apf",))) == 0  # without --keep: this command's rows alone
    inside = split(doc.read_text())[1]
    assert "| `gone` |" not in inside and "| `oracle` |" not in inside
    assert [r["label"] for r in json.loads(records.read_text())["rows"]] == ["apf"]


def test_a_recorded_gif_stays_while_its_row_is_the_family_s_best(tmp_path):
    from leaderboard import Row
    from row_records import kept_gifs, recorded_row, row_record

    kept = recorded_row({**row_record(Row("mine", True, "c", [result("s0", 0.9, 0.5)]), "n"), "written": "2026-01-01"})
    (tmp_path / "leaderboard-cup.gif").write_bytes(b"GIF")
    records = {"gifs": [{"family": "cup", "row": "mine", "seed": "s0", "layout": "cup-hard-000", "outcome": "success",
                         "gif": "leaderboard-cup.gif", "command": "python -m etsac.plot ..."},
                        {"family": "bay", "row": "mine", "gif": "leaderboard-bay.gif"}]}  # fmt: skip
    gifs = kept_gifs(records, [kept], tmp_path)
    assert list(gifs) == ["cup"] and gifs["cup"]["row"] is kept  # the bay's file is gone
    assert gifs["cup"]["gif"] == tmp_path / "leaderboard-cup.gif" and kept.kept == "2026-01-01"
    assert kept_gifs(records, [Row("mine", True, "c", [])], tmp_path) == {}  # evaluated now: drawn again


@pytest.mark.slow  # draws a GIF
def test_keep_keeps_a_family_s_recorded_gif_while_its_kept_row_is_the_best(tmp_path):
    from benchmark import main

    doc = page(tmp_path)
    records = tmp_path / "figures" / "leaderboard-static2d.json"
    assert main(tiny(tmp_path)) == 0  # apf's GIF of the cup (the oracle is never the best)
    written = json.loads(records.read_text())
    assert [(g["family"], g["row"]) for g in written["gifs"]] == [("cup", "apf")]
    oracle = next(r for r in written["rows"] if r["label"] == "oracle")
    best = {**oracle, "label": "best", "learned": True, "source": "run=/nowhere which=latest", "note": "n."}
    written["rows"].append(best)  # the best entry now, its runs gone
    records.write_text(json.dumps(written))
    assert main(tiny(tmp_path, "--keep")) == 0
    assert "### The best entry per family" not in doc.read_text()  # no GIF of a kept row is drawn
    assert json.loads(records.read_text())["gifs"] == []
    written["gifs"] = [{**written["gifs"][0], "row": "best"}]  # as if drawn when it was evaluated
    records.write_text(json.dumps(written))
    assert main(tiny(tmp_path, "--keep")) == 0
    inside = split(doc.read_text())[1]
    assert "`cup`: `best (apf)` on `cup-hard-000`" in inside and "leaderboard-cup.gif" in inside
